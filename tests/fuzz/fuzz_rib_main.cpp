// libFuzzer entry: RIB text through the reader and the tessellator (fuzz_targets.h).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    shadetree::fuzz::ribInput(data, size);
    return 0;
}

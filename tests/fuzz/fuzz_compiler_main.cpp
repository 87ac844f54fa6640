// libFuzzer entry: shader source through the whole compiler (fuzz_targets.h).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    shadetree::fuzz::compilerInput(data, size);
    return 0;
}

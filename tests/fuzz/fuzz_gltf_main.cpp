// libFuzzer entry: a glTF model through the model reader and the tessellator (fuzz_targets.h).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    shadetree::fuzz::gltfInput(data, size);
    return 0;
}

// A compute kernel for testing prelude functions on the GPU: each invocation
// reads four vec4 arguments (a, b, c, d), runs a GLSL body that calls prelude
// functions, and writes four vec4 results (r0..r3). The tests of each family
// (math, geometry, color, ...) build their kernels with it and compare the
// results with a double-precision C++ reference.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "compiler/backend/prelude.h"
#include "compiler/glsl_abi.h"
#include "runtime/vk/compute.h"

namespace shadetree::vk::test {

struct KernelInput {
    std::array<float, 4> a{}, b{}, c{}, d{};
};
struct KernelOutput {
    std::array<float, 4> r0{}, r1{}, r2{}, r3{};
};

struct KernelSource {
    // Prelude items by family, with what they require (preludeFunctions).
    std::vector<std::pair<sl::BuiltinFamily, std::vector<std::string>>> items;
    // GLSL placed before the prelude: the stage hooks a family needs
    // (rsl_toCurrent, ...), written by the test.
    std::string hooks;
    // The body of main(): reads vec4 a, b, c, d; assigns vec4 r0..r3 (zero by default).
    std::string body;
};

inline std::string kernelGlsl(const KernelSource& k) {
    std::string s =
        "#version 450\nlayout(local_size_x = 64) in;\n"
        "struct KernelInput { vec4 a; vec4 b; vec4 c; vec4 d; };\n"
        "struct KernelOutput { vec4 r0; vec4 r1; vec4 r2; vec4 r3; };\n"
        "layout(std430, binding = 0) readonly buffer Inputs { KernelInput inputs[]; };\n"
        "layout(std430, binding = 1) writeonly buffer Outputs { KernelOutput outputs[]; };\n";
    s += sl::glslAbiPrologue();
    s += k.hooks;
    for (const auto& [family, names] : k.items) s += sl::preludeFunctions(family, names);
    s += "void main()\n{\n    uint i = gl_GlobalInvocationID.x;\n"
         "    vec4 a = inputs[i].a, b = inputs[i].b, c = inputs[i].c, d = inputs[i].d;\n"
         "    vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0), r3 = vec4(0.0);\n";
    s += k.body;
    s += "\n    outputs[i] = KernelOutput(r0, r1, r2, r3);\n}\n";
    return s;
}

inline ComputeArrayResult<KernelOutput> runKernel(const Device& device, const KernelSource& k,
                                                  const std::vector<KernelInput>& inputs) {
    return runComputeArray<KernelOutput>(device, kernelGlsl(k), inputs);
}

}  // namespace shadetree::vk::test

// Compute pipelines and the run-a-shader-over-buffers helper, on whatever
// device exists (lavapipe in CI), with the validation layer on.
#include <cmath>
#include <cstring>
#include <vector>

#include "compiler/spirv.h"
#include "runtime/vk/compute.h"
#include "runtime/vk/pipelines.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

using test::VkFixture;

const char* kDouble = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer In { float x[]; } src;
layout(std430, set = 0, binding = 1) writeonly buffer Out { float y[]; } dst;
void main() {
    uint i = gl_GlobalInvocationID.x;
    dst.y[i] = 2.0 * src.x[i];
}
)";

std::vector<uint32_t> compile(const char* glsl) {
    sl::SpirvResult r = sl::compileGlslToSpirv(glsl, sl::ShaderStage::Compute);
    EXPECT_TRUE(r.ok) << r.log;
    return r.words;
}

class VkCompute : public VkFixture {};

TEST_F(VkCompute, Doubles1024Floats) {
    std::vector<float> input(1024);
    for (size_t i = 0; i < input.size(); ++i) input[i] = static_cast<float>(i) * 0.25f - 100.0f;
    ComputeArrayResult<float> r = runComputeArray<float>(device, kDouble, input);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.values.size(), input.size());
    for (size_t i = 0; i < input.size(); ++i) ASSERT_EQ(r.values[i], 2.0f * input[i]) << i;
    EXPECT_EQ(validationMessageCount(device), 0u) << test::joined(validationMessages(device));
}

TEST_F(VkCompute, CountsThatAreNotAWholeNumberOfGroups) {
    for (size_t n : {size_t(1), size_t(63), size_t(65), size_t(1000)}) {
        std::vector<float> input(n, 1.5f);
        ComputeArrayResult<float> r = runComputeArray<float>(device, kDouble, input);
        ASSERT_TRUE(r.ok) << r.error;
        ASSERT_EQ(r.values.size(), n);
        for (float v : r.values) EXPECT_EQ(v, 3.0f);
    }
    ComputeArrayResult<float> empty = runComputeArray<float>(device, kDouble, std::vector<float>{});
    EXPECT_TRUE(empty.ok) << empty.error;
    EXPECT_TRUE(empty.values.empty());
}

TEST_F(VkCompute, Std430VectorElements) {
    struct Vec4 {
        float x, y, z, w;
    };
    const char* glsl = R"(#version 450
layout(local_size_x = 32) in;
layout(std430, binding = 0) readonly buffer In { vec4 v[]; };
layout(std430, binding = 1) writeonly buffer Out { float len[]; };
void main() { len[gl_GlobalInvocationID.x] = length(v[gl_GlobalInvocationID.x].xyz); }
)";
    std::vector<Vec4> input = {{3, 4, 0, 9}, {0, 0, 0, 1}, {1, 2, 2, 0}};
    ComputeArrayResult<float> r = runComputeArray<float>(device, glsl, input);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FLOAT_EQ(r.values[0], 5.0f);
    EXPECT_FLOAT_EQ(r.values[1], 0.0f);
    EXPECT_FLOAT_EQ(r.values[2], 3.0f);
}

TEST_F(VkCompute, SeveralInputsAndOutputs) {
    const char* glsl = R"(#version 450
layout(local_size_x = 16) in;
layout(std430, binding = 0) readonly buffer A { int a[]; };
layout(std430, binding = 1) readonly buffer B { int b[]; };
layout(std430, binding = 2) writeonly buffer Sum { int sum[]; };
layout(std430, binding = 3) writeonly buffer Product { int product[]; };
void main() {
    uint i = gl_GlobalInvocationID.x;
    sum[i] = a[i] + b[i];
    product[i] = a[i] * b[i];
}
)";
    std::vector<int32_t> a(32), b(32);
    for (int i = 0; i < 32; ++i) a[i] = i, b[i] = 3 - i;
    ComputeJob job;
    job.inputs = {std::as_bytes(std::span(a)), std::as_bytes(std::span(b))};
    job.outputSizes = {32 * sizeof(int32_t), 32 * sizeof(int32_t)};
    job.groupCount = {2, 1, 1};
    ComputeResult r = runComputeGlsl(device, glsl, job);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.outputs.size(), 2u);
    std::vector<int32_t> sum(32), product(32);
    std::memcpy(sum.data(), r.outputs[0].data(), r.outputs[0].size());
    std::memcpy(product.data(), r.outputs[1].data(), r.outputs[1].size());
    for (int i = 0; i < 32; ++i) {
        EXPECT_EQ(sum[i], 3);
        EXPECT_EQ(product[i], i * (3 - i));
    }
}

TEST_F(VkCompute, GlslErrorsComeBackAsMessages) {
    const char* glsl = "#version 450\nlayout(local_size_x = 1) in;\nvoid main() {\n    int i = 1.5;\n}\n";
    ComputeArrayResult<float> r = runComputeArray<float>(device, glsl, std::vector<float>(4));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("does not compile"), std::string::npos) << r.error;
    ASSERT_FALSE(r.messages.empty());
    EXPECT_EQ(r.messages[0].line, 4);
}

TEST_F(VkCompute, TwoDimensionalGroupsAreRefusedElementWise) {
    const char* glsl = R"(#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 0) readonly buffer In { float x[]; };
layout(std430, binding = 1) writeonly buffer Out { float y[]; };
void main() { y[gl_LocalInvocationIndex] = x[gl_LocalInvocationIndex]; }
)";
    ComputeArrayResult<float> r = runComputeArray<float>(device, glsl, std::vector<float>(4));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("1-D"), std::string::npos) << r.error;
}

TEST_F(VkCompute, TooManyGroupsIsAnError) {
    ComputeJob job;
    std::vector<uint32_t> words = compile(kDouble);
    job.spirv = words;
    std::vector<float> data(64);
    job.inputs = {std::as_bytes(std::span(data))};
    job.outputSizes = {data.size() * sizeof(float)};
    // Go one past the limit of a dimension whose limit leaves room (devices
    // have at least one: y and z are 65535 on most).
    const uint32_t* limits = device.properties.limits.maxComputeWorkGroupCount;
    int axis = 0;
    while (axis < 3 && limits[axis] == UINT32_MAX) ++axis;
    ASSERT_LT(axis, 3) << "every group-count limit is the largest uint32";
    job.groupCount = {1, 1, 1};
    job.groupCount[axis] = limits[axis] + 1u;
    ComputeResult r = runCompute(device, job);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("exceeds"), std::string::npos) << r.error;
}

class VkPipelines : public VkFixture {};

TEST_F(VkPipelines, ReadsTheWorkGroupSize) {
    std::vector<uint32_t> words = compile(R"(#version 450
layout(local_size_x = 32, local_size_y = 2, local_size_z = 3) in;
void main() {}
)");
    EXPECT_EQ(computeLocalSize(words), (std::array<uint32_t, 3>{32, 2, 3}));
    EXPECT_EQ(computeLocalSize({}), (std::array<uint32_t, 3>{1, 1, 1}));
    ComputePipeline pipeline;
    std::string error;
    ASSERT_TRUE(createComputePipeline(device, words, 0, pipeline, error)) << error;
    EXPECT_EQ(pipeline.localSize, (std::array<uint32_t, 3>{32, 2, 3}));
    destroyComputePipeline(device, pipeline);
}

TEST_F(VkPipelines, InvalidSpirvIsACleanError) {
    std::vector<uint32_t> valid = compile(kDouble);
    ASSERT_FALSE(valid.empty());
    std::vector<std::vector<uint32_t>> bad = {
        {},
        {0xdeadbeef},
        {0x07230203, 0x00010500, 0, 100, 0, 0xffffffff, 0x12345678},
        std::vector<uint32_t>(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(valid.size() / 2)),
    };
    std::vector<uint32_t> corrupted = valid;
    corrupted[corrupted.size() / 2] ^= 0x00ff00ffu;
    bad.push_back(corrupted);
    std::vector<uint32_t> wrongMagic = valid;
    wrongMagic[0] = 0x03022307;
    bad.push_back(wrongMagic);

    for (const std::vector<uint32_t>& words : bad) {
        VkShaderModule module = VK_NULL_HANDLE;
        std::string error;
        EXPECT_FALSE(createShaderModule(device, words, module, error));
        EXPECT_EQ(module, VK_NULL_HANDLE);
        EXPECT_NE(error.find("invalid SPIR-V"), std::string::npos) << error;

        ComputePipeline pipeline;
        EXPECT_FALSE(createComputePipeline(device, words, 2, pipeline, error));
        EXPECT_EQ(pipeline.pipeline, VK_NULL_HANDLE);

        ComputeJob job;
        job.spirv = words;
        std::vector<float> data(64);
        job.inputs = {std::as_bytes(std::span(data))};
        job.outputSizes = {256};
        ComputeResult r = runCompute(device, job);
        EXPECT_FALSE(r.ok);
        EXPECT_NE(r.error.find("invalid SPIR-V"), std::string::npos) << r.error;
    }
}

TEST_F(VkPipelines, AVertexShaderIsNotACompute) {
    sl::SpirvResult vert = sl::compileGlslToSpirv("#version 450\nvoid main() { gl_Position = vec4(0); }\n",
                                                  sl::ShaderStage::Vertex);
    ASSERT_TRUE(vert.ok) << vert.log;
    ComputePipeline pipeline;
    std::string error;
    EXPECT_FALSE(createComputePipeline(device, vert.words, 0, pipeline, error));
    EXPECT_NE(error.find("no compute entry point"), std::string::npos) << error;
    EXPECT_FALSE(createComputePipeline(device, compile(kDouble), 2, pipeline, error, "other"));
    EXPECT_NE(error.find("'other'"), std::string::npos) << error;
}

TEST_F(VkPipelines, BindingsTheLayoutLacksAreErrors) {
    std::vector<uint32_t> words = compile(kDouble);  // bindings 0 and 1
    ComputePipeline pipeline;
    std::string error;
    EXPECT_FALSE(createComputePipeline(device, words, 1, pipeline, error));
    EXPECT_NE(error.find("binding 1"), std::string::npos) << error;

    std::vector<uint32_t> otherSet = compile(R"(#version 450
layout(local_size_x = 1) in;
layout(std430, set = 1, binding = 0) buffer B { float x[]; };
void main() { x[0] = 1.0; }
)");
    EXPECT_FALSE(createComputePipeline(device, otherSet, 4, pipeline, error));
    EXPECT_NE(error.find("set 1"), std::string::npos) << error;

    std::vector<uint32_t> uniformBlock = compile(R"(#version 450
layout(local_size_x = 1) in;
layout(std140, binding = 0) uniform U { float k; };
layout(std430, binding = 1) buffer B { float x[]; };
void main() { x[0] = k; }
)");
    EXPECT_FALSE(createComputePipeline(device, uniformBlock, 2, pipeline, error));
    EXPECT_NE(error.find("not a storage buffer"), std::string::npos) << error;

    std::vector<uint32_t> pushConstants = compile(R"(#version 450
layout(local_size_x = 1) in;
layout(push_constant) uniform P { float k; };
layout(std430, binding = 0) buffer B { float x[]; };
void main() { x[0] = k; }
)");
    EXPECT_FALSE(createComputePipeline(device, pushConstants, 1, pipeline, error));
    EXPECT_NE(error.find("push constants"), std::string::npos) << error;
}

TEST_F(VkPipelines, DescriptorSetNeedsOneBufferPerBinding) {
    std::vector<uint32_t> words = compile(kDouble);
    ComputePipeline pipeline;
    std::string error;
    ASSERT_TRUE(createComputePipeline(device, words, 2, pipeline, error)) << error;
    Buffer buffer;
    ASSERT_TRUE(createBuffer(device, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, buffer, error)) << error;
    DescriptorSet set;
    const Buffer* one[] = {&buffer};
    EXPECT_FALSE(createStorageBufferSet(device, pipeline, one, set, error));
    const Buffer* withNull[] = {&buffer, nullptr};
    EXPECT_FALSE(createStorageBufferSet(device, pipeline, withNull, set, error));
    const Buffer* two[] = {&buffer, &buffer};
    EXPECT_TRUE(createStorageBufferSet(device, pipeline, two, set, error)) << error;
    EXPECT_NE(set.set, VK_NULL_HANDLE);
    destroyDescriptorSet(device, set);
    destroyBuffer(device, buffer);
    destroyComputePipeline(device, pipeline);
}

// A uniform block at set 1, binding 0 and push constants (the default harness of sl2glsl's stages).
TEST_F(VkCompute, UniformBlockAndPushConstants) {
    std::vector<uint32_t> words = compile(R"(#version 450
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer In { float x[]; } src;
layout(std430, set = 0, binding = 1) writeonly buffer Out { float y[]; } dst;
layout(std140, set = 1, binding = 0) uniform U { float scale; vec3 offset; } u;
layout(push_constant) uniform P { int width; int count; } push;
void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= push.count) return;
    dst.y[i] = u.scale * src.x[i] + u.offset.y + float(push.width);
}
)");
    std::vector<float> input(100);
    for (size_t i = 0; i < input.size(); ++i) input[i] = float(i);
    ComputeJob job;
    job.spirv = words;
    job.inputs = {std::as_bytes(std::span(input))};
    job.outputSizes = {128 * sizeof(float)};
    job.groupCount = {2, 1, 1};
    const float block[8] = {3.0f, 0, 0, 0, 0.5f, 0.25f, 0.125f, 0};  // scale at 0, offset at 16
    job.uniformBlock.resize(sizeof block);
    std::memcpy(job.uniformBlock.data(), block, sizeof block);
    const int32_t push[2] = {1000, 90};
    job.pushConstants.resize(sizeof push);
    std::memcpy(job.pushConstants.data(), push, sizeof push);
    ComputeResult r = runCompute(device, job);
    ASSERT_TRUE(r.ok) << r.error;
    std::vector<float> out(128);
    std::memcpy(out.data(), r.outputs[0].data(), out.size() * sizeof(float));
    for (size_t i = 0; i < out.size(); ++i)
        ASSERT_EQ(out[i], i < 90 ? 3.0f * float(i) + 0.25f + 1000.0f : 0.0f) << i;

    // Without them the pipeline refuses the shader.
    ComputeJob bare = job;
    bare.uniformBlock.clear();
    EXPECT_FALSE(runCompute(device, bare).ok);
    bare = job;
    bare.pushConstants.clear();
    ComputeResult noPush = runCompute(device, bare);
    EXPECT_FALSE(noPush.ok);
    EXPECT_NE(noPush.error.find("push constants"), std::string::npos) << noPush.error;
}

// A uniform block only (no storage buffers): set 0 is empty, set 1 bound.
TEST_F(VkPipelines, UniformBufferSetAndItsChecks) {
    std::vector<uint32_t> words = compile(R"(#version 450
layout(local_size_x = 1) in;
layout(std140, set = 1, binding = 0) uniform U { float k; };
layout(std430, set = 0, binding = 0) buffer B { float x[]; };
void main() { x[0] = k; }
)");
    ComputeLayout layout(1);
    layout.uniformBuffer = true;
    ComputePipeline pipeline;
    std::string error;
    ASSERT_TRUE(createComputePipeline(device, words, layout, pipeline, error)) << error;
    Buffer storage, uniform;
    ASSERT_TRUE(createBuffer(device, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, storage, error)) << error;
    ASSERT_TRUE(createBuffer(device, 16, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, uniform, error)) << error;
    const Buffer* one[] = {&storage};
    DescriptorSet set;
    EXPECT_FALSE(createStorageBufferSet(device, pipeline, one, set, error));  // the uniform buffer is missing
    EXPECT_NE(error.find("uniform buffer"), std::string::npos) << error;
    ASSERT_TRUE(createStorageBufferSet(device, pipeline, one, set, error, &uniform)) << error;
    EXPECT_NE(set.set, VK_NULL_HANDLE);
    EXPECT_NE(set.uniformSet, VK_NULL_HANDLE);
    destroyDescriptorSet(device, set);
    destroyComputePipeline(device, pipeline);

    // A uniform block elsewhere than set 1, binding 0 is an error.
    std::vector<uint32_t> elsewhere = compile(R"(#version 450
layout(local_size_x = 1) in;
layout(std140, set = 1, binding = 2) uniform U { float k; };
layout(std430, set = 0, binding = 0) buffer B { float x[]; };
void main() { x[0] = k; }
)");
    EXPECT_FALSE(createComputePipeline(device, elsewhere, layout, pipeline, error));
    EXPECT_NE(error.find("set 1, binding 2"), std::string::npos) << error;
    destroyBuffer(device, uniform);
    destroyBuffer(device, storage);
}

// Texel views: storage buffers read as uniform texel buffers at set 0 after the storage
// buffers, one format each; the counts and formats are checked.
TEST_F(VkPipelines, TexelViewsReadTheirBuffers) {
    std::vector<uint32_t> words = compile(R"(#version 450
layout(local_size_x = 8) in;
layout(std430, set = 0, binding = 0) buffer Out { vec4 y[]; };
layout(set = 0, binding = 1) uniform samplerBuffer colours;
layout(set = 0, binding = 2) uniform isamplerBuffer order;
void main() {
    int i = int(gl_GlobalInvocationID.x);
    y[i] = texelFetch(colours, texelFetch(order, i).x) + vec4(float(i));
}
)");
    ComputeLayout layout(1);
    layout.texelViewCount = 2;
    ComputePipeline pipeline;
    std::string error;
    ASSERT_TRUE(createComputePipeline(device, words, layout, pipeline, error)) << error;
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
    Buffer out, colours, order;
    ASSERT_TRUE(createBuffer(device, 8 * 16, usage, out, error)) << error;
    ASSERT_TRUE(createBuffer(device, 8 * 16, usage, colours, error)) << error;
    ASSERT_TRUE(createBuffer(device, 8 * 4, usage, order, error)) << error;
    std::vector<float> c(32);
    std::vector<int32_t> o(8);
    for (int i = 0; i < 32; ++i) c[i] = 0.5f * float(i);
    for (int i = 0; i < 8; ++i) o[i] = 7 - i;
    ASSERT_TRUE(uploadBuffer(colours, c.data(), c.size() * 4, error)) << error;
    ASSERT_TRUE(uploadBuffer(order, o.data(), o.size() * 4, error)) << error;
    const Buffer* storage[] = {&out};
    DescriptorSet set;
    const TexelView one[] = {{&colours, VK_FORMAT_R32G32B32A32_SFLOAT}};
    EXPECT_FALSE(createStorageBufferSet(device, pipeline, storage, set, error, nullptr, {}, {}, one));
    EXPECT_NE(error.find("2 texel views, not 1"), std::string::npos) << error;
    const TexelView badFormat[] = {{&colours, VK_FORMAT_R8G8B8A8_UNORM}, {&order, VK_FORMAT_R32_SINT}};
    EXPECT_FALSE(createStorageBufferSet(device, pipeline, storage, set, error, nullptr, {}, {}, badFormat));
    EXPECT_NE(error.find("format"), std::string::npos) << error;
    const TexelView views[] = {{&colours, VK_FORMAT_R32G32B32A32_SFLOAT}, {&order, VK_FORMAT_R32_SINT}};
    ASSERT_TRUE(createStorageBufferSet(device, pipeline, storage, set, error, nullptr, {}, {}, views)) << error;
    EXPECT_EQ(set.texelViews.size(), 2u);
    ASSERT_TRUE(submitAndWait(device, [&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout, 0, 1, &set.set, 0, nullptr);
        vkCmdDispatch(cmd, 1, 1, 1);
        shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    }, error)) << error;
    std::vector<float> y(32);
    ASSERT_TRUE(readbackBuffer(out, y.data(), y.size() * 4, error)) << error;
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 4; ++k) EXPECT_EQ(y[4 * i + k], 0.5f * float(4 * (7 - i) + k) + float(i)) << i << " " << k;
    destroyDescriptorSet(device, set);
    destroyComputePipeline(device, pipeline);

    // A texel buffer past the layout's texel views is an error.
    std::vector<uint32_t> beyond = compile(R"(#version 450
layout(local_size_x = 1) in;
layout(std430, set = 0, binding = 0) buffer Out { vec4 y[]; };
layout(set = 0, binding = 3) uniform samplerBuffer colours;
void main() { y[0] = texelFetch(colours, 0); }
)");
    EXPECT_FALSE(createComputePipeline(device, beyond, layout, pipeline, error));
    EXPECT_NE(error.find("set 0, binding 3"), std::string::npos) << error;
    destroyBuffer(device, order);
    destroyBuffer(device, colours);
    destroyBuffer(device, out);
}

}  // namespace
}  // namespace shadetree::vk

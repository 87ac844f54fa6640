#include "compute.h"

#include <algorithm>

#include "pipelines.h"
#include "resources.h"

namespace shadetree::vk {

namespace {

// Everything one run creates, freed in reverse order whatever happens.
struct RunObjects {
    const Device& device;
    ComputePipeline pipeline;
    std::vector<Buffer> buffers;
    Buffer uniformBuffer;
    DescriptorSet set;

    explicit RunObjects(const Device& d) : device(d) {}
    ~RunObjects() {
        destroyDescriptorSet(device, set);
        for (Buffer& b : buffers) destroyBuffer(device, b);
        destroyBuffer(device, uniformBuffer);
        destroyComputePipeline(device, pipeline);
    }
    RunObjects(const RunObjects&) = delete;
    RunObjects& operator=(const RunObjects&) = delete;
};

ComputeResult failure(std::string error, std::vector<sl::GlslMessage> messages = {}) {
    ComputeResult r;
    r.error = std::move(error);
    r.messages = std::move(messages);
    return r;
}

std::string firstErrors(const std::vector<sl::GlslMessage>& messages) {
    std::string s;
    for (const sl::GlslMessage& m : messages)
        if (m.severity == sl::GlslSeverity::Error)
            s += "\n  " + (m.line ? m.file + ":" + std::to_string(m.line) + ": " : std::string()) + m.message;
    return s;
}

}  // namespace

ComputeResult runCompute(const Device& device, const ComputeJob& job) {
    if (!device.device) return failure("no Vulkan device");
    const auto& maxGroups = device.properties.limits.maxComputeWorkGroupCount;
    for (int i = 0; i < 3; ++i)
        if (job.groupCount[i] > maxGroups[i])
            return failure("a dispatch of " + std::to_string(job.groupCount[i]) + " groups exceeds this device's " +
                           std::to_string(maxGroups[i]));

    RunObjects objects(device);
    std::string error;
    const size_t bindingCount = job.inputs.size() + job.outputSizes.size();
    ComputeLayout layout(static_cast<uint32_t>(bindingCount));
    layout.uniformBuffer = !job.uniformBlock.empty();
    layout.pushConstantSize = static_cast<uint32_t>(job.pushConstants.size());
    if (!createComputePipeline(device, job.spirv, layout, objects.pipeline, error)) return failure(error);

    objects.buffers.resize(bindingCount);
    for (size_t i = 0; i < bindingCount; ++i) {
        const bool isInput = i < job.inputs.size();
        const size_t size = isInput ? job.inputs[i].size() : job.outputSizes[i - job.inputs.size()];
        // Vulkan has no empty buffers; a shader that reads an empty input reads nothing.
        if (!createBuffer(device, std::max<size_t>(size, 4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, objects.buffers[i],
                          error))
            return failure(error);
        std::memset(objects.buffers[i].mapped, 0, objects.buffers[i].size);
        if (isInput && !uploadBuffer(objects.buffers[i], job.inputs[i].data(), size, error)) return failure(error);
    }
    std::vector<const Buffer*> bound;
    for (const Buffer& b : objects.buffers) bound.push_back(&b);
    if (!job.uniformBlock.empty()) {
        if (!createBuffer(device, job.uniformBlock.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, objects.uniformBuffer,
                          error) ||
            !uploadBuffer(objects.uniformBuffer, job.uniformBlock.data(), job.uniformBlock.size(), error))
            return failure(error);
    }
    if (!createStorageBufferSet(device, objects.pipeline, bound, objects.set, error,
                                job.uniformBlock.empty() ? nullptr : &objects.uniformBuffer))
        return failure(error);

    const bool submitted = submitAndWait(
        device,
        [&](VkCommandBuffer cmd) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, objects.pipeline.pipeline);
            if (objects.set.set) {
                const VkDescriptorSet sets[2] = {objects.set.set, objects.set.uniformSet};
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, objects.pipeline.layout, 0,
                                        objects.set.uniformSet ? 2 : 1, sets, 0, nullptr);
            }
            if (!job.pushConstants.empty())
                vkCmdPushConstants(cmd, objects.pipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                                   static_cast<uint32_t>(job.pushConstants.size()), job.pushConstants.data());
            vkCmdDispatch(cmd, job.groupCount[0], job.groupCount[1], job.groupCount[2]);
            shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
        },
        error);
    if (!submitted) return failure(error);

    ComputeResult result;
    for (size_t o = 0; o < job.outputSizes.size(); ++o) {
        std::vector<std::byte> bytes(job.outputSizes[o]);
        if (!readbackBuffer(objects.buffers[job.inputs.size() + o], bytes.data(), bytes.size(), error))
            return failure(error);
        result.outputs.push_back(std::move(bytes));
    }
    result.ok = true;
    return result;
}

ComputeResult runComputeGlsl(const Device& device, std::string_view glsl, const ComputeJob& job) {
    sl::SpirvResult compiled = sl::compileGlslToSpirv(glsl, sl::ShaderStage::Compute);
    if (!compiled.ok) return failure("the compute shader does not compile:" + firstErrors(compiled.messages),
                                     std::move(compiled.messages));
    ComputeJob withSpirv = job;
    withSpirv.spirv = compiled.words;
    ComputeResult result = runCompute(device, withSpirv);
    result.messages = std::move(compiled.messages);
    return result;
}

ComputeResult runComputeElements(const Device& device, std::string_view glsl, std::span<const std::byte> input,
                                 size_t inputStride, size_t count, size_t outputStride) {
    if (input.size() != count * inputStride)
        return failure("the input holds " + std::to_string(input.size()) + " bytes, not " + std::to_string(count) +
                       " elements of " + std::to_string(inputStride));
    if (outputStride == 0) return failure("the output element size is zero");
    sl::SpirvResult compiled = sl::compileGlslToSpirv(glsl, sl::ShaderStage::Compute);
    if (!compiled.ok) return failure("the compute shader does not compile:" + firstErrors(compiled.messages),
                                     std::move(compiled.messages));
    const std::array<uint32_t, 3> local = computeLocalSize(compiled.words);
    if (local[1] != 1 || local[2] != 1)
        return failure("an element-wise shader needs a 1-D work group (local_size_y and _z of 1)");
    const uint64_t groups = (uint64_t(count) + local[0] - 1) / local[0];
    if (groups > device.properties.limits.maxComputeWorkGroupCount[0])
        return failure(std::to_string(count) + " elements need more work groups than this device allows");
    const size_t padded = static_cast<size_t>(groups * local[0]);

    std::vector<std::byte> paddedInput(std::max<size_t>(padded, 1) * inputStride);
    if (!input.empty()) std::memcpy(paddedInput.data(), input.data(), input.size());
    ComputeJob job;
    job.spirv = compiled.words;
    job.inputs = {paddedInput};
    job.outputSizes = {padded * outputStride};
    job.groupCount = {static_cast<uint32_t>(groups), 1, 1};
    ComputeResult result = runCompute(device, job);
    result.messages = std::move(compiled.messages);
    if (result.ok) result.outputs[0].resize(count * outputStride);
    return result;
}

}  // namespace shadetree::vk

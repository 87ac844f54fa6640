#include "pipelines.h"

#include <algorithm>
#include <map>
#include <vector>

#include "compiler/spirv.h"

namespace shadetree::vk {

namespace {

// SPIR-V enumerants this file reads (from the SPIR-V specification).
constexpr uint32_t kOpCapability = 17, kOpEntryPoint = 15, kOpExecutionMode = 16, kOpDecorate = 71,
                   kOpVariable = 59;
constexpr uint32_t kExecutionModelGLCompute = 5, kExecutionModeLocalSize = 17;
constexpr uint32_t kDecorationBinding = 33, kDecorationDescriptorSet = 34;
constexpr uint32_t kStorageClassUniformConstant = 0, kStorageClassUniform = 2, kStorageClassPushConstant = 9,
                   kStorageClassStorageBuffer = 12;
constexpr uint32_t kCapabilityFloat64 = 10, kCapabilityInt64 = 11;

struct Resource {
    uint32_t set = 0;
    uint32_t binding = 0;
    bool hasSet = false;
    bool hasBinding = false;
    uint32_t storageClass = 0;
    bool isVariable = false;
};

// What a compute module declares, read from its (already validated) words.
struct ComputeInterface {
    bool hasEntryPoint = false;
    uint32_t entryId = 0;
    std::array<uint32_t, 3> localSize{1, 1, 1};
    bool usesPushConstants = false;
    bool needsFloat64 = false;
    bool needsInt64 = false;
    std::map<uint32_t, Resource> resources;  // by id
};

std::string literalString(std::span<const uint32_t> words) {
    std::string s;
    for (uint32_t w : words)
        for (int b = 0; b < 4; ++b) {
            char c = static_cast<char>((w >> (8 * b)) & 0xff);
            if (c == '\0') return s;
            s += c;
        }
    return s;
}

ComputeInterface readInterface(std::span<const uint32_t> words, const char* entryPoint) {
    ComputeInterface iface;
    std::vector<std::pair<uint32_t, std::array<uint32_t, 3>>> localSizes;
    for (size_t at = 5; at < words.size();) {
        const uint32_t count = words[at] >> 16, opcode = words[at] & 0xffff;
        if (count == 0 || at + count > words.size()) break;
        std::span<const uint32_t> op = words.subspan(at, count);
        at += count;
        if (opcode == kOpCapability && count >= 2) {
            iface.needsFloat64 |= op[1] == kCapabilityFloat64;
            iface.needsInt64 |= op[1] == kCapabilityInt64;
        } else if (opcode == kOpEntryPoint && count >= 4) {
            if (op[1] == kExecutionModelGLCompute && literalString(op.subspan(3)) == entryPoint) {
                iface.hasEntryPoint = true;
                iface.entryId = op[2];
            }
        } else if (opcode == kOpExecutionMode && count >= 6 && op[2] == kExecutionModeLocalSize) {
            localSizes.push_back({op[1], {op[3], op[4], op[5]}});
        } else if (opcode == kOpDecorate && count >= 4) {
            if (op[2] == kDecorationDescriptorSet) {
                iface.resources[op[1]].set = op[3];
                iface.resources[op[1]].hasSet = true;
            } else if (op[2] == kDecorationBinding) {
                iface.resources[op[1]].binding = op[3];
                iface.resources[op[1]].hasBinding = true;
            }
        } else if (opcode == kOpVariable && count >= 4) {
            if (op[3] == kStorageClassPushConstant) iface.usesPushConstants = true;
            auto it = iface.resources.find(op[2]);
            if (it != iface.resources.end()) {
                it->second.isVariable = true;
                it->second.storageClass = op[3];
            }
        }
    }
    for (const auto& [id, size] : localSizes)
        if (id == iface.entryId) iface.localSize = size;
    return iface;
}

// The checks a driver would otherwise meet as undefined behaviour.
bool checkInterface(const Device& device, const ComputeInterface& iface, const ComputeLayout& layout,
                    const char* entryPoint, std::string& error) {
    if (!iface.hasEntryPoint) {
        error = std::string("the module has no compute entry point named '") + entryPoint + "'";
        return false;
    }
    if (iface.usesPushConstants && layout.pushConstantSize == 0) {
        error = "the shader uses push constants, which this pipeline does not provide";
        return false;
    }
    if (iface.needsFloat64 && !device.enabledFeatures.shaderFloat64) {
        error = "the shader uses double precision, which this device lacks";
        return false;
    }
    if (iface.needsInt64 && !device.enabledFeatures.shaderInt64) {
        error = "the shader uses 64-bit integers, which this device lacks";
        return false;
    }
    for (const auto& [id, r] : iface.resources) {
        if (!r.isVariable || !(r.hasSet || r.hasBinding)) continue;
        const std::string where = "set " + std::to_string(r.set) + ", binding " + std::to_string(r.binding);
        if (r.storageClass == kStorageClassUniform && (layout.uniformBuffer || layout.uniformViewCount > 0)) {
            const uint32_t first = layout.uniformBuffer ? 0 : 1;
            if (r.set != 1 || r.binding < first || r.binding > layout.uniformViewCount) {
                error = "the shader declares a uniform block at " + where +
                        ", but the pipeline's uniform buffers are at set 1, bindings " + std::to_string(first) + ".." +
                        std::to_string(layout.uniformViewCount);
                return false;
            }
            continue;
        }
        if (r.storageClass == kStorageClassUniformConstant && r.set == 0 && layout.texelViewCount > 0) {
            if (r.binding < layout.storageBufferCount || r.binding >= layout.storageBufferCount + layout.texelViewCount) {
                error = "the shader declares a texel buffer at " + where + ", but the pipeline's texel views are at set 0, bindings " +
                        std::to_string(layout.storageBufferCount) + ".." +
                        std::to_string(layout.storageBufferCount + layout.texelViewCount - 1);
                return false;
            }
            continue;
        }
        if (r.storageClass == kStorageClassUniformConstant && layout.sampledImageCount > 0) {
            if (r.set != 2 || r.binding != 0) {
                error = "the shader declares an image or sampler at " + where +
                        ", but the pipeline's sampled images are at set 2, binding 0";
                return false;
            }
            continue;
        }
        if (r.storageClass != kStorageClassStorageBuffer) {
            error = "the shader declares a resource at " + where + " that is not a storage buffer" +
                    (r.storageClass == kStorageClassUniform || r.storageClass == kStorageClassUniformConstant
                         ? " (uniform blocks, images and samplers are not bound by this pipeline)"
                         : "");
            return false;
        }
        if (r.set != 0 || r.binding >= layout.storageBufferCount) {
            error = "the shader uses " + where + ", but the pipeline has storage buffers at set 0, bindings 0.." +
                    std::to_string(static_cast<int>(layout.storageBufferCount) - 1);
            return false;
        }
    }
    if (layout.pushConstantSize % 4 != 0 || layout.pushConstantSize > device.properties.limits.maxPushConstantsSize) {
        error = "push constants of " + std::to_string(layout.pushConstantSize) +
                " bytes are not a multiple of 4 or exceed this device's limit of " +
                std::to_string(device.properties.limits.maxPushConstantsSize);
        return false;
    }
    const VkPhysicalDeviceLimits& limits = device.properties.limits;
    const auto& size = iface.localSize;
    const uint64_t invocations = uint64_t(size[0]) * size[1] * size[2];
    if (size[0] > limits.maxComputeWorkGroupSize[0] || size[1] > limits.maxComputeWorkGroupSize[1] ||
        size[2] > limits.maxComputeWorkGroupSize[2] || invocations > limits.maxComputeWorkGroupInvocations) {
        error = "the work group size " + std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" +
                std::to_string(size[2]) + " exceeds this device's limits";
        return false;
    }
    return true;
}

}  // namespace

std::array<uint32_t, 3> computeLocalSize(std::span<const uint32_t> words, const char* entryPoint) {
    return readInterface(words, entryPoint).localSize;
}

bool createShaderModule(const Device& device, std::span<const uint32_t> words, VkShaderModule& module,
                        std::string& error, SpirvCheck check) {
    module = VK_NULL_HANDLE;
    std::vector<sl::GlslMessage> messages;
    if (words.empty() || (check == SpirvCheck::Validate && !sl::validateSpirv(words, &messages))) {
        error = "invalid SPIR-V";
        for (const sl::GlslMessage& m : messages)
            if (m.severity == sl::GlslSeverity::Error) error += ": " + m.message;
        return false;
    }
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size() * sizeof(uint32_t);
    info.pCode = words.data();
    if (VkResult r = vkCreateShaderModule(device.device, &info, nullptr, &module); r != VK_SUCCESS) {
        module = VK_NULL_HANDLE;
        error = std::string("vkCreateShaderModule failed: ") + resultName(r);
        return false;
    }
    return true;
}

void destroyShaderModule(const Device& device, VkShaderModule& module) {
    if (module) vkDestroyShaderModule(device.device, module, nullptr);
    module = VK_NULL_HANDLE;
}

namespace {

// Whether a pipeline of this layout has set 1 (its uniform buffer and views; an
// empty one when only set 2 has bindings, since a layout with set 2 has set 1 too).
bool hasUniformSet(const ComputeLayout& layout) { return layout.uniformBuffer || layout.uniformViewCount > 0; }

// Set 1's bindings: the uniform buffer at 0, the views at 1..uniformViewCount.
std::vector<VkDescriptorSetLayoutBinding> uniformSetBindings(const ComputeLayout& layout, VkShaderStageFlags stages) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = layout.uniformBuffer ? 0 : 1; b <= layout.uniformViewCount; ++b)
        bindings.push_back({b, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr});
    return bindings;
}

}  // namespace

// The descriptor set layouts and pipeline layout of a ComputeLayout, for the
// given stages: set 0 holds the storage buffers, set 1 (when there is one)
// the uniform buffer and views, set 2 the sampled images. Shared by compute
// and graphics pipelines.
VkResult createPipelineLayout(const Device& device, const ComputeLayout& layout, VkShaderStageFlags stages,
                              ComputePipeline& pipeline, std::string& error) {
    pipeline.storageBufferCount = layout.storageBufferCount;
    pipeline.uniformBuffer = layout.uniformBuffer;
    pipeline.uniformViewCount = layout.uniformViewCount;
    pipeline.texelViewCount = layout.texelViewCount;
    pipeline.pushConstantSize = layout.pushConstantSize;
    pipeline.sampledImageCount = layout.sampledImageCount;
    std::vector<VkDescriptorSetLayoutBinding> storage;
    for (uint32_t b = 0; b < layout.storageBufferCount; ++b)
        storage.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr});
    for (uint32_t b = 0; b < layout.texelViewCount; ++b)
        storage.push_back({layout.storageBufferCount + b, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1, stages, nullptr});
    const std::vector<VkDescriptorSetLayoutBinding> uniform = uniformSetBindings(layout, stages);
    const VkDescriptorSetLayoutBinding image{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, layout.sampledImageCount,
                                             stages, nullptr};
    const bool images = layout.sampledImageCount > 0;
    const uint32_t setCount = images ? 3u : hasUniformSet(layout) ? 2u : 1u;
    const std::span<const VkDescriptorSetLayoutBinding> setBindings[3] = {storage, uniform, {&image, 1}};
    VkDescriptorSetLayout* setLayouts[3] = {&pipeline.setLayout, &pipeline.uniformSetLayout, &pipeline.imageSetLayout};
    VkResult r = VK_SUCCESS;
    for (uint32_t s = 0; s < setCount && r == VK_SUCCESS; ++s) {
        VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        setInfo.bindingCount = uint32_t(setBindings[s].size());
        setInfo.pBindings = setBindings[s].empty() ? nullptr : setBindings[s].data();
        r = vkCreateDescriptorSetLayout(device.device, &setInfo, nullptr, setLayouts[s]);
        if (r != VK_SUCCESS) {
            *setLayouts[s] = VK_NULL_HANDLE;
            error = std::string("vkCreateDescriptorSetLayout failed: ") + resultName(r);
        }
    }
    if (r == VK_SUCCESS) {
        const VkDescriptorSetLayout layouts[3] = {pipeline.setLayout, pipeline.uniformSetLayout, pipeline.imageSetLayout};
        const VkPushConstantRange push{stages, 0, layout.pushConstantSize};
        VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layoutInfo.setLayoutCount = setCount;
        layoutInfo.pSetLayouts = layouts;
        layoutInfo.pushConstantRangeCount = layout.pushConstantSize ? 1 : 0;
        layoutInfo.pPushConstantRanges = &push;
        r = vkCreatePipelineLayout(device.device, &layoutInfo, nullptr, &pipeline.layout);
        if (r != VK_SUCCESS) {
            pipeline.layout = VK_NULL_HANDLE;
            error = std::string("vkCreatePipelineLayout failed: ") + resultName(r);
        }
    }
    return r;
}

bool createComputePipeline(const Device& device, std::span<const uint32_t> words, const ComputeLayout& layout,
                           ComputePipeline& pipeline, std::string& error, const char* entryPoint,
                           VkPipelineCache cache, SpirvCheck check) {
    pipeline = ComputePipeline{};
    VkShaderModule module = VK_NULL_HANDLE;
    if (!createShaderModule(device, words, module, error, check)) return false;
    const ComputeInterface iface = readInterface(words, entryPoint);
    if (!checkInterface(device, iface, layout, entryPoint, error)) {
        destroyShaderModule(device, module);
        return false;
    }
    VkResult r = createPipelineLayout(device, layout, VK_SHADER_STAGE_COMPUTE_BIT, pipeline, error);
    pipeline.localSize = iface.localSize;

    if (r == VK_SUCCESS) {
        VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
        info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        info.stage.module = module;
        info.stage.pName = entryPoint;
        info.layout = pipeline.layout;
        r = vkCreateComputePipelines(device.device, cache, 1, &info, nullptr, &pipeline.pipeline);
        if (r != VK_SUCCESS) {
            pipeline.pipeline = VK_NULL_HANDLE;
            error = std::string("vkCreateComputePipelines failed: ") + resultName(r);
        }
    }

    destroyShaderModule(device, module);  // the pipeline keeps what it needs
    if (r != VK_SUCCESS) destroyComputePipeline(device, pipeline);
    return r == VK_SUCCESS;
}

void destroyComputePipeline(const Device& device, ComputePipeline& pipeline) {
    if (pipeline.pipeline) vkDestroyPipeline(device.device, pipeline.pipeline, nullptr);
    if (pipeline.layout) vkDestroyPipelineLayout(device.device, pipeline.layout, nullptr);
    if (pipeline.setLayout) vkDestroyDescriptorSetLayout(device.device, pipeline.setLayout, nullptr);
    if (pipeline.uniformSetLayout) vkDestroyDescriptorSetLayout(device.device, pipeline.uniformSetLayout, nullptr);
    if (pipeline.imageSetLayout) vkDestroyDescriptorSetLayout(device.device, pipeline.imageSetLayout, nullptr);
    pipeline = ComputePipeline{};
}

namespace {

// The bytes of a texel of the formats texel views take; 0 for any other.
VkDeviceSize texelBytes(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R32_SFLOAT: case VK_FORMAT_R32_SINT: case VK_FORMAT_R32_UINT: return 4;
        case VK_FORMAT_R32G32_SFLOAT: case VK_FORMAT_R32G32_SINT: case VK_FORMAT_R32G32_UINT: return 8;
        case VK_FORMAT_R32G32B32A32_SFLOAT: case VK_FORMAT_R32G32B32A32_SINT: case VK_FORMAT_R32G32B32A32_UINT: return 16;
        default: return 0;
    }
}

// What createStorageBufferSet needs of its inputs: one of each kind the pipeline takes, within the device's limits.
bool checkSetInputs(const Device& device, const ComputePipeline& pipeline, std::span<const Buffer* const> buffers,
                    const Buffer* uniformBuffer, std::span<const SampledImage* const> images,
                    std::span<const Buffer* const> views, std::span<const TexelView> texelViews, std::string& error) {
    auto count = [&](size_t given, uint32_t takes, const char* what) {
        if (given == takes) return true;
        error = "the pipeline takes " + std::to_string(takes) + " " + what + ", not " + std::to_string(given);
        return false;
    };
    if (!count(images.size(), pipeline.sampledImageCount, "sampled images") ||
        !count(buffers.size(), pipeline.storageBufferCount, "storage buffers") ||
        !count(views.size(), pipeline.uniformViewCount, "uniform views") ||
        !count(texelViews.size(), pipeline.texelViewCount, "texel views"))
        return false;
    for (const SampledImage* im : images)
        if (!im || !im->view || !im->sampler) {
            error = "a sampled image is missing";
            return false;
        }
    if ((uniformBuffer != nullptr) != pipeline.uniformBuffer) {
        error = pipeline.uniformBuffer ? "the pipeline takes a uniform buffer, and none was given"
                                       : "a uniform buffer was given to a pipeline without one";
        return false;
    }
    auto fits = [&](const Buffer* b, const char* what, VkDeviceSize limit) {
        if (!b || !b->buffer) {
            error = std::string("a ") + what + " is missing";
            return false;
        }
        if (b->size <= limit) return true;
        error = std::string("a ") + what + " of " + std::to_string(b->size) + " bytes exceeds this device's limit of " +
                std::to_string(limit);
        return false;
    };
    const VkPhysicalDeviceLimits& limits = device.properties.limits;
    for (const Buffer* b : buffers)
        if (!fits(b, "storage buffer", limits.maxStorageBufferRange)) return false;
    for (const Buffer* b : views)
        if (!fits(b, "uniform view", VK_WHOLE_SIZE)) return false;  // bound up to maxUniformBufferRange
    for (const TexelView& t : texelViews) {
        const VkDeviceSize bytes = texelBytes(t.format);
        if (bytes == 0) {
            error = "a texel view has a format it cannot take (VkFormat " + std::to_string(int(t.format)) + ")";
            return false;
        }
        if (!fits(t.buffer, "texel view", VkDeviceSize(limits.maxTexelBufferElements) * bytes)) return false;
    }
    return !uniformBuffer || fits(uniformBuffer, "uniform buffer", limits.maxUniformBufferRange);
}

// One descriptor write per buffer binding of `set`; `infos` holds what they point to.
std::vector<VkWriteDescriptorSet> bufferWrites(const Device& device, const DescriptorSet& set,
                                               std::span<const Buffer* const> buffers, const Buffer* uniformBuffer,
                                               std::span<const Buffer* const> views,
                                               std::vector<VkDescriptorBufferInfo>& infos) {
    struct Binding {
        VkDescriptorSet set;
        uint32_t binding;
        VkDescriptorType type;
        const Buffer* buffer;
        VkDeviceSize range;
    };
    std::vector<Binding> bindings;
    for (size_t i = 0; i < buffers.size(); ++i)
        bindings.push_back({set.set, uint32_t(i), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffers[i], VK_WHOLE_SIZE});
    if (uniformBuffer) bindings.push_back({set.uniformSet, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniformBuffer, VK_WHOLE_SIZE});
    const VkDeviceSize viewRange = device.properties.limits.maxUniformBufferRange;
    for (size_t i = 0; i < views.size(); ++i)
        bindings.push_back({set.uniformSet, uint32_t(1 + i), VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, views[i],
                            std::min(views[i]->size, viewRange)});
    infos.resize(bindings.size());
    std::vector<VkWriteDescriptorSet> writes(bindings.size());
    for (size_t i = 0; i < bindings.size(); ++i) {
        infos[i] = {bindings[i].buffer->buffer, 0, bindings[i].range};
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = bindings[i].set;
        writes[i].dstBinding = bindings[i].binding;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = bindings[i].type;
        writes[i].pBufferInfo = &infos[i];
    }
    return writes;
}

}  // namespace

bool createStorageBufferSet(const Device& device, const ComputePipeline& pipeline,
                            std::span<const Buffer* const> buffers, DescriptorSet& set, std::string& error,
                            const Buffer* uniformBuffer, std::span<const SampledImage* const> images,
                            std::span<const Buffer* const> views, std::span<const TexelView> texelViews) {
    set = DescriptorSet{};
    if (!checkSetInputs(device, pipeline, buffers, uniformBuffer, images, views, texelViews, error)) return false;
    const bool uniformSet = uniformBuffer || !views.empty();
    if (buffers.empty() && texelViews.empty() && !uniformSet && images.empty())
        return true;  // nothing to bind; vkCmdBindDescriptorSets is skipped too

    // One pool for the sets; set 0 (and set 1) is allocated empty when only a later set has
    // bindings, since a pipeline layout with set N has the sets before it too.
    std::vector<VkDescriptorPoolSize> poolSizes;
    if (!buffers.empty()) poolSizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, pipeline.storageBufferCount});
    if (!texelViews.empty()) poolSizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, pipeline.texelViewCount});
    if (uniformSet) poolSizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uint32_t(views.size()) + (uniformBuffer ? 1 : 0)});
    if (!images.empty()) poolSizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, uint32_t(images.size())});
    const uint32_t setCount = !images.empty() ? 3 : uniformSet ? 2 : 1;
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = setCount;
    poolInfo.poolSizeCount = static_cast<uint32_t>(poolSizes.size());
    poolInfo.pPoolSizes = poolSizes.data();
    if (VkResult r = vkCreateDescriptorPool(device.device, &poolInfo, nullptr, &set.pool); r != VK_SUCCESS) {
        set.pool = VK_NULL_HANDLE;
        error = std::string("vkCreateDescriptorPool failed: ") + resultName(r);
        return false;
    }
    const VkDescriptorSetLayout layouts[3] = {pipeline.setLayout, pipeline.uniformSetLayout, pipeline.imageSetLayout};
    VkDescriptorSet sets[3] = {VK_NULL_HANDLE, VK_NULL_HANDLE, VK_NULL_HANDLE};
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = set.pool;
    alloc.descriptorSetCount = setCount;
    alloc.pSetLayouts = layouts;
    if (VkResult r = vkAllocateDescriptorSets(device.device, &alloc, sets); r != VK_SUCCESS) {
        error = std::string("vkAllocateDescriptorSets failed: ") + resultName(r);
        destroyDescriptorSet(device, set);
        return false;
    }
    set.set = sets[0];
    set.uniformSet = sets[1];
    set.imageSet = sets[2];

    std::vector<VkDescriptorBufferInfo> infos;
    std::vector<VkWriteDescriptorSet> writes = bufferWrites(device, set, buffers, uniformBuffer, views, infos);
    for (size_t i = 0; i < texelViews.size(); ++i) {
        VkBufferViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
        viewInfo.buffer = texelViews[i].buffer->buffer;
        viewInfo.format = texelViews[i].format;
        viewInfo.range = VK_WHOLE_SIZE;
        VkBufferView view = VK_NULL_HANDLE;
        if (VkResult r = vkCreateBufferView(device.device, &viewInfo, nullptr, &view); r != VK_SUCCESS) {
            error = std::string("vkCreateBufferView failed: ") + resultName(r);
            destroyDescriptorSet(device, set);
            return false;
        }
        set.texelViews.push_back(view);
    }
    for (size_t i = 0; i < texelViews.size(); ++i) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = set.set;
        w.dstBinding = pipeline.storageBufferCount + uint32_t(i);
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
        w.pTexelBufferView = &set.texelViews[i];
        writes.push_back(w);
    }
    std::vector<VkDescriptorImageInfo> imageInfos;
    for (const SampledImage* im : images)
        imageInfos.push_back({im->sampler, im->view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    if (!images.empty()) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = set.imageSet;
        w.dstBinding = 0;
        w.descriptorCount = uint32_t(imageInfos.size());
        w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w.pImageInfo = imageInfos.data();
        writes.push_back(w);
    }
    vkUpdateDescriptorSets(device.device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
    return true;
}

void destroyDescriptorSet(const Device& device, DescriptorSet& set) {
    if (set.pool) vkDestroyDescriptorPool(device.device, set.pool, nullptr);  // frees the set
    for (VkBufferView view : set.texelViews) vkDestroyBufferView(device.device, view, nullptr);
    set = DescriptorSet{};
}


bool createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc, GraphicsPipeline& pipeline,
                            std::string& error) {
    pipeline = GraphicsPipeline{};
    const bool tessellated = !desc.tessControl.empty() && !desc.tessEvaluation.empty();
    if (tessellated && !device.enabledFeatures.tessellationShader) {
        error = "the device has no tessellation shaders, which displacement needs";
        return false;
    }
    struct StageCode {
        VkShaderStageFlagBits stage;
        std::span<const uint32_t> words;
    };
    std::vector<StageCode> code = {{VK_SHADER_STAGE_VERTEX_BIT, desc.vertex}};
    if (tessellated) {
        code.push_back({VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT, desc.tessControl});
        code.push_back({VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT, desc.tessEvaluation});
    }
    if (!desc.fragment.empty()) code.push_back({VK_SHADER_STAGE_FRAGMENT_BIT, desc.fragment});
    std::vector<VkShaderModule> modules(code.size(), VK_NULL_HANDLE);
    std::vector<VkPipelineShaderStageCreateInfo> stages(code.size(), {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO});
    auto destroyModules = [&] {
        for (VkShaderModule m : modules)
            if (m) destroyShaderModule(device, m);
    };
    for (size_t k = 0; k < code.size(); ++k) {
        if (!createShaderModule(device, code[k].words, modules[k], error, desc.check)) {
            destroyModules();
            return false;
        }
        stages[k].stage = code[k].stage;
        stages[k].module = modules[k];
        stages[k].pName = "main";
        pipeline.stages |= code[k].stage;
    }
    // A depth-only pipeline's layout still names the fragment stage: its descriptor sets and push
    // constants are then those of the same pass's pipelines with one.
    pipeline.stages |= VK_SHADER_STAGE_FRAGMENT_BIT;
    VkResult r = createPipelineLayout(device, desc.layout, pipeline.stages, pipeline, error);
    if (r == VK_SUCCESS) {
        // Vertices are pulled from storage buffers: no vertex input state.
        VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
        VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
        assembly.topology = tessellated ? VK_PRIMITIVE_TOPOLOGY_PATCH_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        VkPipelineTessellationStateCreateInfo tessellation{VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_STATE_CREATE_INFO};
        tessellation.patchControlPoints = 3;
        VkViewport viewport{0, 0, float(desc.width), float(desc.height), 0, 1};
        VkRect2D scissor{{0, 0}, {desc.width, desc.height}};
        VkPipelineViewportStateCreateInfo viewportState{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
        viewportState.viewportCount = 1;
        viewportState.pViewports = &viewport;
        viewportState.scissorCount = 1;
        viewportState.pScissors = &scissor;
        VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
        raster.polygonMode = VK_POLYGON_MODE_FILL;
        raster.cullMode = desc.cullBackFaces ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
        raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        raster.lineWidth = 1.0f;
        VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
        depth.depthTestEnable = VK_TRUE;
        depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
        depth.depthCompareOp = desc.depthCompare;
        VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
        VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
        info.stageCount = uint32_t(stages.size());
        info.pStages = stages.data();
        info.pTessellationState = tessellated ? &tessellation : nullptr;
        info.pVertexInputState = &vertexInput;
        info.pInputAssemblyState = &assembly;
        info.pViewportState = &viewportState;
        info.pRasterizationState = &raster;
        info.pMultisampleState = &multisample;
        info.pDepthStencilState = &depth;
        info.pColorBlendState = &blend;
        info.layout = pipeline.layout;
        info.renderPass = desc.renderPass;
        r = vkCreateGraphicsPipelines(device.device, desc.cache, 1, &info, nullptr, &pipeline.pipeline);
        if (r != VK_SUCCESS) {
            pipeline.pipeline = VK_NULL_HANDLE;
            error = std::string("vkCreateGraphicsPipelines failed: ") + resultName(r);
        }
    }
    destroyModules();
    if (r != VK_SUCCESS) destroyComputePipeline(device, pipeline);
    return r == VK_SUCCESS;
}

}  // namespace shadetree::vk

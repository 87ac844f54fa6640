// Shader modules and pipelines. Every SPIR-V module is validated (Vulkan 1.2
// rules) and its interface checked against the pipeline layout before a
// driver sees it: drivers may crash on invalid SPIR-V or on a shader that
// uses a binding the layout lacks, and that must be an error instead.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "device.h"
#include "resources.h"

namespace shadetree::vk {

// What a compute pipeline's layout provides: storage buffers at set 0,
// bindings 0 .. storageBufferCount-1; optionally one uniform buffer at set 1,
// binding 0; optionally push constants (bytes 0 .. pushConstantSize-1).
// Converts from a storage buffer count, the common case.
struct ComputeLayout {
    ComputeLayout(uint32_t storageBuffers = 0) : storageBufferCount(storageBuffers) {}  // NOLINT: implicit on purpose
    uint32_t storageBufferCount = 0;
    bool uniformBuffer = false;
    // Further uniform buffers at set 1, bindings 1..uniformViewCount: read-only views of
    // storage buffers, for reads that must hold in every invocation (helper invocations
    // included) and that a driver can make once per draw when the index is uniform.
    uint32_t uniformViewCount = 0;
    // Uniform texel buffers at set 0, bindings storageBufferCount .. storageBufferCount +
    // texelViewCount - 1: read-only views of storage buffers for reads whose index differs
    // between invocations, which a driver can gather as texels (llvmpipe loads a storage
    // buffer one invocation at a time, behind a branch each).
    uint32_t texelViewCount = 0;
    uint32_t pushConstantSize = 0;  // a multiple of 4; 0: no push constants
    // Combined image samplers at set 2, binding 0, an array of this many
    // (`uniform sampler2D x[N]`); 0: no set 2. Set 1 exists (empty when
    // there is no uniform buffer) whenever set 2 does.
    uint32_t sampledImageCount = 0;
};

// A compute pipeline with the descriptor sets of its ComputeLayout.
struct ComputePipeline {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;         // set 0: the storage buffers
    VkDescriptorSetLayout uniformSetLayout = VK_NULL_HANDLE;  // set 1, when the layout has a uniform buffer (or images)
    VkDescriptorSetLayout imageSetLayout = VK_NULL_HANDLE;    // set 2, when the layout has sampled images
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    uint32_t storageBufferCount = 0;
    bool uniformBuffer = false;
    uint32_t uniformViewCount = 0;
    uint32_t texelViewCount = 0;
    uint32_t pushConstantSize = 0;
    uint32_t sampledImageCount = 0;
    std::array<uint32_t, 3> localSize{1, 1, 1};  // from the module's LocalSize execution mode
};

// The descriptor sets for one use of a ComputePipeline, with their own pool.
struct DescriptorSet {
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;         // set 0 (null when the pipeline has no storage buffers)
    VkDescriptorSet uniformSet = VK_NULL_HANDLE;  // set 1 (null when the pipeline has no uniform buffer or view)
    VkDescriptorSet imageSet = VK_NULL_HANDLE;    // set 2 (null when the pipeline has no sampled images)
    std::vector<VkBufferView> texelViews;         // the views its texel view bindings name
};

// A storage buffer read as texels of one format (ComputeLayout::texelViewCount).
struct TexelView {
    const Buffer* buffer = nullptr;
    VkFormat format = VK_FORMAT_UNDEFINED;
};

// Whether a module's words go through spirv-val before the driver sees them (a driver may crash on
// invalid SPIR-V), or the caller vouches that they passed it where they were made.
enum class SpirvCheck { Validate, AlreadyValidated };

bool createShaderModule(const Device& device, std::span<const uint32_t> words, VkShaderModule& module,
                        std::string& error, SpirvCheck check = SpirvCheck::Validate);
void destroyShaderModule(const Device& device, VkShaderModule& module);

bool createComputePipeline(const Device& device, std::span<const uint32_t> words, const ComputeLayout& layout,
                           ComputePipeline& pipeline, std::string& error, const char* entryPoint = "main",
                           VkPipelineCache cache = VK_NULL_HANDLE, SpirvCheck check = SpirvCheck::Validate);
void destroyComputePipeline(const Device& device, ComputePipeline& pipeline);

// The work group size a compute module declares (LocalSize), {1, 1, 1}
// when it declares none or when the words cannot be read.
std::array<uint32_t, 3> computeLocalSize(std::span<const uint32_t> words, const char* entryPoint = "main");

// A graphics pipeline for the renderer's geometry passes: vertices pulled
// from storage buffers (no vertex input), triangles, a depth attachment and
// no colour attachment (outputs go to storage buffers), the resources of a
// ComputeLayout visible to both stages. Descriptor sets and destruction are
// those of a ComputePipeline.
struct GraphicsPipeline : ComputePipeline {
    VkShaderStageFlags stages = 0;  // its shader stages: what push constants and descriptors are visible to
};

struct GraphicsPipelineDesc {
    std::span<const uint32_t> vertex, fragment;  // SPIR-V; no fragment: a depth-only pipeline
    // Both or neither: tessellation of triangle patches (3 control points).
    std::span<const uint32_t> tessControl, tessEvaluation;
    ComputeLayout layout;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    uint32_t width = 1, height = 1;  // the viewport
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool cullBackFaces = false;
    VkPipelineCache cache = VK_NULL_HANDLE;
    SpirvCheck check = SpirvCheck::Validate;  // of every stage's words
};

bool createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc, GraphicsPipeline& pipeline,
                            std::string& error);

// Binds `buffers[i]` (whole) at binding i; needs exactly storageBufferCount buffers,
// and `uniformBuffer` (whole, at set 1, binding 0) exactly when the pipeline has one,
// and exactly sampledImageCount `images` (set 2, binding 0, element i), and exactly
// uniformViewCount `views` (set 1, binding 1 + i: their first maxUniformBufferRange bytes), and
// exactly texelViewCount `texelViews` (set 0, binding storageBufferCount + i: their whole buffer,
// at most maxTexelBufferElements texels).
bool createStorageBufferSet(const Device& device, const ComputePipeline& pipeline,
                            std::span<const Buffer* const> buffers, DescriptorSet& set, std::string& error,
                            const Buffer* uniformBuffer = nullptr, std::span<const SampledImage* const> images = {},
                            std::span<const Buffer* const> views = {}, std::span<const TexelView> texelViews = {});
void destroyDescriptorSet(const Device& device, DescriptorSet& set);

}  // namespace shadetree::vk

// Buffers. For now every buffer lives in host-visible, coherent memory and
// stays mapped: upload and readback are memcpy, which is what tests and
// small per-frame data need. Device-local buffers with staging come with
// the renderer's geometry.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>
#include <string>

#include "device.h"

namespace shadetree::vk {

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
};

// `size` must be above zero. On failure returns false with `error` set and
// `buffer` left empty.
bool createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, Buffer& buffer,
                  std::string& error);
// Safe on an empty Buffer. The GPU must be done with it.
void destroyBuffer(const Device& device, Buffer& buffer);

// Copies host data in or out at `offset`; false (with `error`) when the range
// does not fit the buffer. Call readback only after the GPU work that wrote
// the buffer has finished and been made visible to the host.
bool uploadBuffer(const Buffer& buffer, const void* data, size_t size, std::string& error, size_t offset = 0);
bool readbackBuffer(const Buffer& buffer, void* data, size_t size, std::string& error, size_t offset = 0);

// A depth image (32-bit float) with the two render passes the geometry
// passes use: one that clears it (the depth pre-pass) and one that keeps it
// (the G-buffer pass tests against it), each with its framebuffer. No colour
// attachments: the passes write storage buffers.
struct DepthTarget {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkRenderPass clearPass = VK_NULL_HANDLE, loadPass = VK_NULL_HANDLE;
    VkFramebuffer clearFramebuffer = VK_NULL_HANDLE, loadFramebuffer = VK_NULL_HANDLE;
    uint32_t width = 0, height = 0;
};

bool createDepthTarget(const Device& device, uint32_t width, uint32_t height, DepthTarget& target, std::string& error);
// Copies the target's depths (after a render pass that stored them) into `buffer` (4 bytes a texel,
// rows top first), or from it back into the target before a render pass that loads them: the
// nearest opaque depths kept across depth-peeling layers instead of drawn again.
void copyDepthToBuffer(VkCommandBuffer cmd, const DepthTarget& target, const Buffer& buffer);
void copyBufferToDepth(VkCommandBuffer cmd, const Buffer& buffer, const DepthTarget& target);
void destroyDepthTarget(const Device& device, DepthTarget& target);

// A 2-D sampled image with its mip chain, view and sampler (linear within
// and between levels where the format allows, else nearest), for textures.
// Texels are RGBA float, level 0 first, each level's rows top first.
struct SampledImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;
    uint32_t width = 0, height = 0, levels = 0;
};

struct ImageLevel {
    uint32_t width = 0, height = 0;
    const float* rgba = nullptr;  // width * height * 4 floats
};

// Uploads `levels` (each half the size of the one before, at least 1) through a
// staging buffer and leaves the image ready for sampling in any shader stage.
bool createSampledImage(const Device& device, std::span<const ImageLevel> levels, VkSamplerAddressMode wrapS,
                        VkSamplerAddressMode wrapT, SampledImage& image, std::string& error);
void destroySampledImage(const Device& device, SampledImage& image);

// A memory type with all of `required` (and, where one exists, `preferred`) among `typeBits`.
bool findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                    VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred, uint32_t& typeIndex);

}  // namespace shadetree::vk

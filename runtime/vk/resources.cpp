#include "resources.h"

#include <cstring>
#include <vector>

namespace shadetree::vk {

namespace {

bool rangeFits(const Buffer& buffer, size_t size, size_t offset, std::string& error) {
    if (!buffer.mapped) {
        error = "the buffer is not mapped";
        return false;
    }
    if (offset > buffer.size || size > buffer.size - offset) {
        error = "range " + std::to_string(offset) + "+" + std::to_string(size) + " exceeds the buffer's " +
                std::to_string(buffer.size) + " bytes";
        return false;
    }
    return true;
}

}  // namespace

bool findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits, VkMemoryPropertyFlags required,
                    VkMemoryPropertyFlags preferred, uint32_t& typeIndex) {
    for (VkMemoryPropertyFlags wanted : {required | preferred, required}) {
        for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
            if ((typeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & wanted) == wanted) {
                typeIndex = i;
                return true;
            }
        }
    }
    return false;
}

bool createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, Buffer& buffer,
                  std::string& error) {
    buffer = Buffer{};
    if (size == 0) {
        error = "a buffer cannot be empty";
        return false;
    }
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (VkResult r = vkCreateBuffer(device.device, &info, nullptr, &buffer.buffer); r != VK_SUCCESS) {
        buffer.buffer = VK_NULL_HANDLE;
        error = std::string("vkCreateBuffer failed: ") + resultName(r);
        return false;
    }

    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device.device, buffer.buffer, &requirements);
    // Every implementation has a host-visible coherent type; cached makes readback fast on discrete GPUs.
    uint32_t typeIndex = 0;
    if (!findMemoryType(device.memoryProperties, requirements.memoryTypeBits,
                        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                        VK_MEMORY_PROPERTY_HOST_CACHED_BIT, typeIndex)) {
        error = "no host-visible coherent memory type for the buffer";
        destroyBuffer(device, buffer);
        return false;
    }
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex = typeIndex;
    if (VkResult r = vkAllocateMemory(device.device, &alloc, nullptr, &buffer.memory); r != VK_SUCCESS) {
        buffer.memory = VK_NULL_HANDLE;
        error = std::string("vkAllocateMemory failed: ") + resultName(r);
        destroyBuffer(device, buffer);
        return false;
    }
    if (VkResult r = vkBindBufferMemory(device.device, buffer.buffer, buffer.memory, 0); r != VK_SUCCESS) {
        error = std::string("vkBindBufferMemory failed: ") + resultName(r);
        destroyBuffer(device, buffer);
        return false;
    }
    if (VkResult r = vkMapMemory(device.device, buffer.memory, 0, VK_WHOLE_SIZE, 0, &buffer.mapped); r != VK_SUCCESS) {
        buffer.mapped = nullptr;
        error = std::string("vkMapMemory failed: ") + resultName(r);
        destroyBuffer(device, buffer);
        return false;
    }
    buffer.size = size;
    return true;
}

void destroyBuffer(const Device& device, Buffer& buffer) {
    if (buffer.buffer) vkDestroyBuffer(device.device, buffer.buffer, nullptr);
    if (buffer.memory) vkFreeMemory(device.device, buffer.memory, nullptr);  // unmaps too
    buffer = Buffer{};
}

bool uploadBuffer(const Buffer& buffer, const void* data, size_t size, std::string& error, size_t offset) {
    if (!rangeFits(buffer, size, offset, error)) return false;
    if (size) std::memcpy(static_cast<std::byte*>(buffer.mapped) + offset, data, size);
    return true;
}

bool readbackBuffer(const Buffer& buffer, void* data, size_t size, std::string& error, size_t offset) {
    if (!rangeFits(buffer, size, offset, error)) return false;
    if (size) std::memcpy(data, static_cast<const std::byte*>(buffer.mapped) + offset, size);
    return true;
}


namespace {

// A 2-D image with its own device memory (device-local where there is
// such memory): the one place images are made. On failure the caller
// destroys what was made.
bool createImage2D(const Device& device, VkFormat format, uint32_t width, uint32_t height, uint32_t levels,
                   VkImageUsageFlags usage, VkImage& image, VkDeviceMemory& memory, std::string& error) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = levels;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (VkResult r = vkCreateImage(device.device, &info, nullptr, &image); r != VK_SUCCESS) {
        image = VK_NULL_HANDLE;
        error = std::string("vkCreateImage failed: ") + resultName(r);
        return false;
    }
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device.device, image, &req);
    uint32_t type = 0;
    if (!findMemoryType(device.memoryProperties, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, type) &&
        !findMemoryType(device.memoryProperties, req.memoryTypeBits, 0, 0, type)) {
        error = "no memory type for an image";
        return false;
    }
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    if (VkResult r = vkAllocateMemory(device.device, &alloc, nullptr, &memory); r != VK_SUCCESS) {
        memory = VK_NULL_HANDLE;
        error = std::string("vkAllocateMemory failed: ") + resultName(r);
        return false;
    }
    vkBindImageMemory(device.device, image, memory, 0);
    return true;
}

}  // namespace

bool createDepthTarget(const Device& device, uint32_t width, uint32_t height, DepthTarget& t, std::string& error) {
    t = DepthTarget{};
    t.width = width;
    t.height = height;
    auto fail = [&](const char* what, VkResult r) {
        error = std::string(what) + " failed: " + resultName(r);
        destroyDepthTarget(device, t);
        return false;
    };
    if (!createImage2D(device, VK_FORMAT_D32_SFLOAT, width, height, 1,
                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                           VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                       t.image, t.memory,
                       error)) {
        destroyDepthTarget(device, t);
        return false;
    }
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = t.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = VK_FORMAT_D32_SFLOAT;
    view.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    if (VkResult r = vkCreateImageView(device.device, &view, nullptr, &t.view); r != VK_SUCCESS) {
        t.view = VK_NULL_HANDLE;
        return fail("vkCreateImageView", r);
    }
    for (int k = 0; k < 2; ++k) {
        const bool clear = k == 0;
        VkAttachmentDescription depth{};
        depth.format = VK_FORMAT_D32_SFLOAT;
        depth.samples = VK_SAMPLE_COUNT_1_BIT;
        depth.loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        depth.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depth.initialLayout = clear ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        depth.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
        VkSubpassDescription subpass{};
        subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
        subpass.pDepthStencilAttachment = &ref;
        // Earlier depth writes and shader writes are done before this pass tests or writes.
        VkSubpassDependency dep{};
        dep.srcSubpass = VK_SUBPASS_EXTERNAL;
        dep.dstSubpass = 0;
        dep.srcStageMask = VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT |
                           VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
        dep.dstStageMask = VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                           VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
        dep.srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                            VK_ACCESS_TRANSFER_WRITE_BIT;
        dep.dstAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                            VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
        VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
        rp.attachmentCount = 1;
        rp.pAttachments = &depth;
        rp.subpassCount = 1;
        rp.pSubpasses = &subpass;
        rp.dependencyCount = 1;
        rp.pDependencies = &dep;
        VkRenderPass& pass = clear ? t.clearPass : t.loadPass;
        if (VkResult r = vkCreateRenderPass(device.device, &rp, nullptr, &pass); r != VK_SUCCESS) {
            pass = VK_NULL_HANDLE;
            return fail("vkCreateRenderPass", r);
        }
        VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fb.renderPass = pass;
        fb.attachmentCount = 1;
        fb.pAttachments = &t.view;
        fb.width = width;
        fb.height = height;
        fb.layers = 1;
        VkFramebuffer& framebuffer = clear ? t.clearFramebuffer : t.loadFramebuffer;
        if (VkResult r = vkCreateFramebuffer(device.device, &fb, nullptr, &framebuffer); r != VK_SUCCESS) {
            framebuffer = VK_NULL_HANDLE;
            return fail("vkCreateFramebuffer", r);
        }
    }
    return true;
}

namespace {

// The depth image from `from` to `to`, with the barrier that orders a render pass's depth writes
// and tests against a copy's.
void depthLayout(VkCommandBuffer cmd, const DepthTarget& target, VkImageLayout from, VkImageLayout to) {
    constexpr VkPipelineStageFlags tests =
        VkPipelineStageFlags(VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT) | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    const bool toCopy = to != VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    constexpr VkAccessFlags depthAccess =
        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    constexpr VkAccessFlags copyAccess = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    barrier.srcAccessMask = toCopy ? VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT : VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = toCopy ? copyAccess : depthAccess;
    barrier.oldLayout = from;
    barrier.newLayout = to;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = target.image;
    barrier.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    // Before a copy, an earlier copy's writes (the kept depths' buffer) are visible to it too.
    VkMemoryBarrier copies{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    copies.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    copies.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    const VkPipelineStageFlags copy = VK_PIPELINE_STAGE_TRANSFER_BIT;
    const VkPipelineStageFlags waits = toCopy ? tests | copy : copy;
    vkCmdPipelineBarrier(cmd, waits, toCopy ? copy : tests, 0, toCopy ? 1 : 0, &copies, 0, nullptr, 1, &barrier);
}

VkBufferImageCopy depthRegion(const DepthTarget& target) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    region.imageExtent = {target.width, target.height, 1};
    return region;
}

}  // namespace

void copyDepthToBuffer(VkCommandBuffer cmd, const DepthTarget& target, const Buffer& buffer) {
    depthLayout(cmd, target, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    const VkBufferImageCopy region = depthRegion(target);
    vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer, 1, &region);
    depthLayout(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
}

void copyBufferToDepth(VkCommandBuffer cmd, const Buffer& buffer, const DepthTarget& target) {
    depthLayout(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    const VkBufferImageCopy region = depthRegion(target);
    vkCmdCopyBufferToImage(cmd, buffer.buffer, target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    depthLayout(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
}

void destroyDepthTarget(const Device& device, DepthTarget& t) {
    if (t.clearFramebuffer) vkDestroyFramebuffer(device.device, t.clearFramebuffer, nullptr);
    if (t.loadFramebuffer) vkDestroyFramebuffer(device.device, t.loadFramebuffer, nullptr);
    if (t.clearPass) vkDestroyRenderPass(device.device, t.clearPass, nullptr);
    if (t.loadPass) vkDestroyRenderPass(device.device, t.loadPass, nullptr);
    if (t.view) vkDestroyImageView(device.device, t.view, nullptr);
    if (t.image) vkDestroyImage(device.device, t.image, nullptr);
    if (t.memory) vkFreeMemory(device.device, t.memory, nullptr);
    t = DepthTarget{};
}

}  // namespace shadetree::vk

namespace shadetree::vk {

bool createSampledImage(const Device& device, std::span<const ImageLevel> levels, VkSamplerAddressMode wrapS,
                        VkSamplerAddressMode wrapT, SampledImage& im, std::string& error) {
    im = SampledImage{};
    if (levels.empty() || levels[0].width == 0 || levels[0].height == 0) {
        error = "an image needs at least one level of at least one texel";
        return false;
    }
    auto fail = [&](const char* what, VkResult r) {
        error = std::string(what) + " failed: " + resultName(r);
        destroySampledImage(device, im);
        return false;
    };
    const VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(device.physicalDevice, format, &props);
    if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)) {
        error = "this device cannot sample RGBA float images";
        return false;
    }
    const bool linear = props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    im.width = levels[0].width;
    im.height = levels[0].height;
    im.levels = uint32_t(levels.size());

    if (!createImage2D(device, format, im.width, im.height, im.levels,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, im.image, im.memory, error)) {
        destroySampledImage(device, im);
        return false;
    }

    // The texels, level after level, through one staging buffer.
    std::vector<VkBufferImageCopy> copies;
    VkDeviceSize total = 0;
    for (uint32_t l = 0; l < im.levels; ++l) {
        VkBufferImageCopy c{};
        c.bufferOffset = total;
        c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
        c.imageExtent = {levels[l].width, levels[l].height, 1};
        copies.push_back(c);
        total += VkDeviceSize(levels[l].width) * levels[l].height * 16;
    }
    Buffer staging;
    if (!createBuffer(device, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, staging, error)) {
        destroySampledImage(device, im);
        return false;
    }
    for (uint32_t l = 0; l < im.levels; ++l)
        std::memcpy(static_cast<std::byte*>(staging.mapped) + copies[l].bufferOffset, levels[l].rgba,
                    size_t(levels[l].width) * levels[l].height * 16);
    const bool ok = submitAndWait(device, [&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
        b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = im.image;
        b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, im.levels, 0, 1};
        b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                             nullptr, 1, &b);
        vkCmdCopyBufferToImage(cmd, staging.buffer, im.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               uint32_t(copies.size()), copies.data());
        b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        b.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr,
                             0, nullptr, 1, &b);
    }, error);
    destroyBuffer(device, staging);
    if (!ok) {
        destroySampledImage(device, im);
        return false;
    }

    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = im.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, im.levels, 0, 1};
    if (VkResult r = vkCreateImageView(device.device, &view, nullptr, &im.view); r != VK_SUCCESS) {
        im.view = VK_NULL_HANDLE;
        return fail("vkCreateImageView", r);
    }
    VkSamplerCreateInfo s{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    s.magFilter = s.minFilter = linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    s.mipmapMode = linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    s.addressModeU = wrapS;
    s.addressModeV = wrapT;
    s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    s.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    s.minLod = 0.0f;
    s.maxLod = float(im.levels);
    if (VkResult r = vkCreateSampler(device.device, &s, nullptr, &im.sampler); r != VK_SUCCESS) {
        im.sampler = VK_NULL_HANDLE;
        return fail("vkCreateSampler", r);
    }
    return true;
}

void destroySampledImage(const Device& device, SampledImage& im) {
    if (im.sampler) vkDestroySampler(device.device, im.sampler, nullptr);
    if (im.view) vkDestroyImageView(device.device, im.view, nullptr);
    if (im.image) vkDestroyImage(device.device, im.image, nullptr);
    if (im.memory) vkFreeMemory(device.device, im.memory, nullptr);
    im = SampledImage{};
}

}  // namespace shadetree::vk

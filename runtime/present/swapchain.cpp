#include "swapchain.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace shadetree::present {

namespace {

std::string fail(const char* what, VkResult r) { return std::string(what) + " failed: " + vk::resultName(r); }

// An 8-bit UNORM or SRGB format the surface offers, preferring BGRA (what window systems use):
// the host encodes sRGB itself and copies bytes, so both kinds show the same.
bool chooseFormat(VkPhysicalDevice physical, VkSurfaceKHR surface, VkSurfaceFormatKHR& chosen, std::string& error) {
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, formats.data());
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_SRGB})
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
                chosen = f;
                return true;
            }
    error = "the window's surface offers no 8-bit RGBA or BGRA format in the sRGB colour space";
    return false;
}

void imageLayout(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags srcAccess,
                 VkAccessFlags dstAccess, VkPipelineStageFlags srcStage, VkPipelineStageFlags dstStage) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    b.oldLayout = from;
    b.newLayout = to;
    b.srcAccessMask = srcAccess;
    b.dstAccessMask = dstAccess;
    vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

uint8_t srgbByte(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float e = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(e * 255.0f));
}

}  // namespace

Swapchain::~Swapchain() {
    if (!device_) return;
    vkDeviceWaitIdle(device_->device);
    destroyChain();
    vk::destroyBuffer(*device_, staging_);
    vk::destroyBuffer(*device_, readback_);
    if (acquired_) vkDestroySemaphore(device_->device, acquired_, nullptr);
    if (drawn_) vkDestroySemaphore(device_->device, drawn_, nullptr);
    if (renderPass_) vkDestroyRenderPass(device_->device, renderPass_, nullptr);
    if (surface_) vkDestroySurfaceKHR(device_->instance, surface_, nullptr);
}

bool Swapchain::create(const vk::Device& device, VkSurfaceKHR surface, uint32_t width, uint32_t height, std::string& error) {
    device_ = &device;
    surface_ = surface;
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    if (VkResult r = vkCreateSemaphore(device.device, &info, nullptr, &acquired_); r != VK_SUCCESS) {
        acquired_ = VK_NULL_HANDLE;
        error = fail("vkCreateSemaphore", r);
        return false;
    }
    if (VkResult r = vkCreateSemaphore(device.device, &info, nullptr, &drawn_); r != VK_SUCCESS) {
        drawn_ = VK_NULL_HANDLE;
        error = fail("vkCreateSemaphore", r);
        return false;
    }
    return build(width, height, VK_NULL_HANDLE, error);
}

bool Swapchain::recreate(uint32_t width, uint32_t height, std::string& error) {
    vkDeviceWaitIdle(device_->device);
    for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(device_->device, f, nullptr);
    for (VkImageView v : views_) vkDestroyImageView(device_->device, v, nullptr);
    framebuffers_.clear();
    views_.clear();
    VkSwapchainKHR old = swapchain_;
    swapchain_ = VK_NULL_HANDLE;
    const bool ok = build(width, height, old, error);
    if (old) vkDestroySwapchainKHR(device_->device, old, nullptr);
    return ok;
}

void Swapchain::destroyChain() {
    for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(device_->device, f, nullptr);
    for (VkImageView v : views_) vkDestroyImageView(device_->device, v, nullptr);
    framebuffers_.clear();
    views_.clear();
    if (swapchain_) vkDestroySwapchainKHR(device_->device, swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
    images_.clear();
}

// The overlay's pass: it loads the copied frame and leaves the image for the copies after it.
bool Swapchain::createFramebuffers(std::string& error) {
    if (!renderPass_) {
        VkAttachmentDescription color{};
        color.format = format_;
        color.samples = VK_SAMPLE_COUNT_1_BIT;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
        VkSubpassDescription subpass{};
        subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
        subpass.colorAttachmentCount = 1;
        subpass.pColorAttachments = &ref;
        VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
        info.attachmentCount = 1;
        info.pAttachments = &color;
        info.subpassCount = 1;
        info.pSubpasses = &subpass;
        if (VkResult r = vkCreateRenderPass(device_->device, &info, nullptr, &renderPass_); r != VK_SUCCESS) {
            renderPass_ = VK_NULL_HANDLE;
            error = fail("vkCreateRenderPass", r);
            return false;
        }
    }
    for (VkImage image : images_) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format_;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        views_.push_back(VK_NULL_HANDLE);
        if (VkResult r = vkCreateImageView(device_->device, &view, nullptr, &views_.back()); r != VK_SUCCESS) {
            views_.pop_back();
            error = fail("vkCreateImageView", r);
            return false;
        }
        VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fb.renderPass = renderPass_;
        fb.attachmentCount = 1;
        fb.pAttachments = &views_.back();
        fb.width = extent_.width;
        fb.height = extent_.height;
        fb.layers = 1;
        framebuffers_.push_back(VK_NULL_HANDLE);
        if (VkResult r = vkCreateFramebuffer(device_->device, &fb, nullptr, &framebuffers_.back()); r != VK_SUCCESS) {
            framebuffers_.pop_back();
            error = fail("vkCreateFramebuffer", r);
            return false;
        }
    }
    return true;
}

bool Swapchain::build(uint32_t width, uint32_t height, VkSwapchainKHR old, std::string& error) {
    const VkPhysicalDevice physical = device_->physicalDevice;
    VkBool32 supported = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(physical, device_->queueFamily, surface_, &supported);
    if (!supported) {
        error = "the device's queue cannot present to this window";
        return false;
    }
    VkSurfaceCapabilitiesKHR caps{};
    if (VkResult r = vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical, surface_, &caps); r != VK_SUCCESS) {
        error = fail("vkGetPhysicalDeviceSurfaceCapabilitiesKHR", r);
        return false;
    }
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if ((caps.supportedUsageFlags & usage) != usage) {
        error = "the window's swapchain images cannot be copied to and from and drawn into";
        return false;
    }
    VkSurfaceFormatKHR format{};
    if (!chooseFormat(physical, surface_, format, error)) return false;
    format_ = format.format;
    bgra_ = format_ == VK_FORMAT_B8G8R8A8_UNORM || format_ == VK_FORMAT_B8G8R8A8_SRGB;
    extent_ = caps.currentExtent;
    if (extent_.width == UINT32_MAX) {
        extent_.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent_.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    minImageCount_ = std::max(2u, caps.minImageCount);
    info.minImageCount = caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount) : caps.minImageCount + 1;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = usage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always there
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    if (VkResult r = vkCreateSwapchainKHR(device_->device, &info, nullptr, &swapchain_); r != VK_SUCCESS) {
        swapchain_ = VK_NULL_HANDLE;
        error = fail("vkCreateSwapchainKHR", r);
        return false;
    }
    uint32_t count = 0;
    vkGetSwapchainImagesKHR(device_->device, swapchain_, &count, nullptr);
    images_.resize(count);
    vkGetSwapchainImagesKHR(device_->device, swapchain_, &count, images_.data());
    return createFramebuffers(error) && ensureBuffers(error);
}

bool Swapchain::ensureBuffers(std::string& error) {
    const VkDeviceSize bytes = VkDeviceSize(extent_.width) * extent_.height * 4;
    if (staging_.size == bytes) return true;
    vk::destroyBuffer(*device_, staging_);
    vk::destroyBuffer(*device_, readback_);
    return vk::createBuffer(*device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, staging_, error) &&
           vk::createBuffer(*device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, readback_, error);
}

void Swapchain::record(VkCommandBuffer cmd, uint32_t index, bool readBack, const Overlay& overlay) const {
    const VkImage image = images_[index];
    const VkPipelineStageFlags copy = VK_PIPELINE_STAGE_TRANSFER_BIT;
    imageLayout(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
                copy, copy);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyBufferToImage(cmd, staging_.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    VkImageLayout at = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    VkAccessFlags written = VK_ACCESS_TRANSFER_WRITE_BIT;
    VkPipelineStageFlags by = copy;
    if (overlay) {
        const VkPipelineStageFlags output = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        imageLayout(cmd, image, at, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, written,
                    VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, copy, output);
        VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        begin.renderPass = renderPass_;
        begin.framebuffer = framebuffers_[index];
        begin.renderArea = {{0, 0}, extent_};
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        overlay(cmd);
        vkCmdEndRenderPass(cmd);
        at = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        written = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        by = output;
    }
    if (readBack) {
        imageLayout(cmd, image, at, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, written, VK_ACCESS_TRANSFER_READ_BIT, by, copy);
        at = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        written = 0;
        by = copy;
        vkCmdCopyImageToBuffer(cmd, image, at, readback_.buffer, 1, &region);
        VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(cmd, copy, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0, nullptr, 0, nullptr);
    }
    imageLayout(cmd, image, at, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, written, 0, by, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

bool Swapchain::present(const Pixels8& frame, Pixels8* shown, bool& outOfDate, std::string& error, const Overlay& overlay) {
    outOfDate = false;
    uint32_t index = 0;
    VkResult r = vkAcquireNextImageKHR(device_->device, swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        outOfDate = true;
        return true;
    }
    if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) {
        error = fail("vkAcquireNextImageKHR", r);
        return false;
    }
    // The frame into the staging buffer in the image's byte order; black where it does not reach.
    auto* out = static_cast<uint8_t*>(staging_.mapped);
    std::memset(out, 0, size_t(staging_.size));
    const uint32_t w = std::min(frame.width, extent_.width), h = std::min(frame.height, extent_.height);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const uint8_t* s = &frame.rgba[(size_t(y) * frame.width + x) * 4];
            uint8_t* d = out + (size_t(y) * extent_.width + x) * 4;
            d[0] = bgra_ ? s[2] : s[0];
            d[1] = s[1];
            d[2] = bgra_ ? s[0] : s[2];
            d[3] = 255;
        }
    vk::SubmitSync sync;
    sync.wait = acquired_;
    sync.waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    sync.signal = drawn_;
    if (!vk::submitAndWait(*device_, [&](VkCommandBuffer cmd) { record(cmd, index, shown != nullptr, overlay); }, error, sync))
        return false;
    if (shown) {
        shown->width = extent_.width;
        shown->height = extent_.height;
        shown->rgba.resize(size_t(readback_.size));
        const auto* in = static_cast<const uint8_t*>(readback_.mapped);
        for (size_t p = 0; p < shown->rgba.size(); p += 4) {
            shown->rgba[p] = in[p + (bgra_ ? 2 : 0)];
            shown->rgba[p + 1] = in[p + 1];
            shown->rgba[p + 2] = in[p + (bgra_ ? 0 : 2)];
            shown->rgba[p + 3] = in[p + 3];
        }
    }
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &drawn_;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &index;
    r = vkQueuePresentKHR(device_->queue, &info);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
        outOfDate = true;
        return true;
    }
    if (r != VK_SUCCESS) {
        error = fail("vkQueuePresentKHR", r);
        return false;
    }
    return true;
}

Pixels8 encode8(const float* rgba, uint32_t width, uint32_t height, bool srgb) {
    Pixels8 p;
    p.width = width;
    p.height = height;
    p.rgba.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < size_t(width) * height; ++i) {
        for (int c = 0; c < 3; ++c)  // premultiplied: over black
            p.rgba[i * 4 + c] = srgb ? srgbByte(rgba[i * 4 + c]) : uint8_t(std::lround(std::clamp(rgba[i * 4 + c], 0.0f, 1.0f) * 255.0f));
        p.rgba[i * 4 + 3] = uint8_t(std::lround(std::clamp(rgba[i * 4 + 3], 0.0f, 1.0f) * 255.0f));
    }
    return p;
}

Pixels8 enlarge(const Pixels8& image, uint32_t width, uint32_t height) {
    if (image.width == width && image.height == height) return image;
    Pixels8 p;
    p.width = width;
    p.height = height;
    p.rgba.resize(size_t(width) * height * 4);
    for (uint32_t y = 0; y < height; ++y) {
        const uint32_t sy = std::min(image.height - 1, uint32_t(uint64_t(y) * image.height / height));
        for (uint32_t x = 0; x < width; ++x) {
            const uint32_t sx = std::min(image.width - 1, uint32_t(uint64_t(x) * image.width / width));
            std::memcpy(&p.rgba[(size_t(y) * width + x) * 4], &image.rgba[(size_t(sy) * image.width + sx) * 4], 4);
        }
    }
    return p;
}

}  // namespace shadetree::present

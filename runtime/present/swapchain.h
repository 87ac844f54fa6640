// The window's swapchain: shows frames the renderer made (8-bit sRGB-encoded
// RGBA from the host, copied into the acquired image) and can read back what
// it showed, for screenshots and tests.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runtime/vk/device.h"
#include "runtime/vk/resources.h"

namespace shadetree::present {

// Rows top first, 4 bytes a pixel in R, G, B, A order.
struct Pixels8 {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

class Swapchain {
public:
    Swapchain() = default;
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // `surface` is the swapchain's from now on (destroyed with it). `width`/`height`: the
    // window's framebuffer, used where the surface leaves the extent to the application.
    bool create(const vk::Device& device, VkSurfaceKHR surface, uint32_t width, uint32_t height, std::string& error);
    // After a resize: a new swapchain of the surface's extent now.
    bool recreate(uint32_t width, uint32_t height, std::string& error);
    VkExtent2D extent() const { return extent_; }
    VkFormat format() const { return format_; }

    // Shows `frame` (its top-left part where the window is smaller; black around it where
    // larger), with what `overlay` records drawn over it inside renderPass() (the panel);
    // `shown`, when given, receives the image as presented. False with `error` on failure;
    // `outOfDate` set (and nothing shown) when the surface changed: recreate, draw again.
    using Overlay = std::function<void(VkCommandBuffer)>;
    bool present(const Pixels8& frame, Pixels8* shown, bool& outOfDate, std::string& error, const Overlay& overlay = {});
    // A pass over the acquired image that keeps the frame copied into it, for the overlay.
    VkRenderPass renderPass() const { return renderPass_; }
    uint32_t imageCount() const { return uint32_t(images_.size()); }
    uint32_t minImageCount() const { return minImageCount_; }

private:
    const vk::Device* device_ = nullptr;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkFramebuffer> framebuffers_;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    uint32_t minImageCount_ = 2;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    bool bgra_ = true;  // the format's byte order
    VkExtent2D extent_{};
    VkSemaphore acquired_ = VK_NULL_HANDLE, drawn_ = VK_NULL_HANDLE;
    vk::Buffer staging_, readback_;

    bool build(uint32_t width, uint32_t height, VkSwapchainKHR old, std::string& error);
    bool ensureBuffers(std::string& error);
    bool createFramebuffers(std::string& error);
    void record(VkCommandBuffer cmd, uint32_t index, bool readBack, const Overlay& overlay) const;
    void destroyChain();
};

// Linear, premultiplied RGBA floats (the renderer's image) to 8-bit sRGB-encoded bytes over
// black, as an 8-bit framebuffer display shows them; `srgb` false: the values as they are
// (a G-buffer channel, data rather than colour), clamped to [0, 1].
Pixels8 encode8(const float* rgba, uint32_t width, uint32_t height, bool srgb = true);
// `image` scaled up by whole pixels (nearest) to `width`x`height`: a preview frame rendered at a
// fraction of the window's size.
Pixels8 enlarge(const Pixels8& image, uint32_t width, uint32_t height);

}  // namespace shadetree::present

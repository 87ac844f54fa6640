// The viewer's panel: Dear ImGui over the window (its GLFW backend, which
// chains the window's own input callbacks) and drawn into the swapchain's
// overlay pass (its Vulkan backend). What the panel holds is the viewer's:
// it builds it between beginFrame() and the swapchain's present.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "runtime/present/swapchain.h"
#include "runtime/present/window.h"
#include "runtime/vk/device.h"

namespace shadetree::present {

class Panel {
public:
    Panel() = default;
    ~Panel();
    Panel(const Panel&) = delete;
    Panel& operator=(const Panel&) = delete;

    bool create(Window& window, const vk::Device& device, const Swapchain& swapchain, std::string& error);
    // After the swapchain was made again (a resize).
    void swapchainChanged(const Swapchain& swapchain);
    // Starts the panel's frame: ImGui calls may follow until the overlay records it.
    void beginFrame();
    // Ends the frame and records its draw data (the swapchain's Overlay).
    void record(VkCommandBuffer cmd);
    // The user is over the panel or typing into it: the camera leaves mouse and keys alone.
    bool wantsMouse() const;
    bool wantsKeyboard() const;

private:
    const vk::Device* device_ = nullptr;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    bool context_ = false, glfw_ = false, vulkan_ = false;
};

}  // namespace shadetree::present

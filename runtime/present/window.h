// A window of the window system (GLFW) that a Vulkan swapchain presents to,
// and what the user does in it. Only the viewer links this; slrender stays
// headless.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "runtime/vk/device.h"

struct GLFWwindow;

namespace shadetree::present {

// What happened since the last frame: keys pressed (GLFW key codes), the
// wheel's turn, the cursor's travel with each button held.
struct Input {
    std::vector<int> keysPressed;
    bool shiftHeld = false;
    double scroll = 0;
    double dragLeftX = 0, dragLeftY = 0;      // pixels
    double dragMiddleX = 0, dragMiddleY = 0;
    double dragRightX = 0, dragRightY = 0;
    bool any() const;
};

class Window {
public:
    Window() = default;
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Initialises the window system once (false, with `error`, where there is no display) and
    // opens a window without a client API (Vulkan draws into it).
    bool open(int width, int height, const std::string& title, std::string& error);
    // What the device needs to present to this window's surfaces.
    vk::DeviceOptions::Presentation presentation() const;
    bool createSurface(VkInstance instance, VkSurfaceKHR& surface, std::string& error) const;

    bool closeRequested() const;
    void requestClose();
    // Waits up to `seconds` for an event (0: none), then returns what happened since the last call.
    Input poll(double seconds);
    void framebufferSize(int& width, int& height) const;
    bool held(int key) const;  // a key held down now (GLFW key code)
    void setTitle(const std::string& title);
    void resize(int width, int height);  // as the user would (scripts and tests)
    GLFWwindow* handle() const { return window_; }  // for the panel's GLFW backend

private:
    GLFWwindow* window_ = nullptr;
    double lastX_ = 0, lastY_ = 0;
    Input pending_;
    static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void onScroll(GLFWwindow* w, double dx, double dy);
};

}  // namespace shadetree::present

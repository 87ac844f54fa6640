#include "window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <mutex>

namespace shadetree::present {

namespace {

std::string glfwLastError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text ? text : "unknown error";
}

// glfwInit once per process; glfwTerminate at exit.
bool initializeWindowSystem(std::string& error) {
    static std::once_flag once;
    static bool ok = false;
    static std::string why;
    std::call_once(once, [] {
        ok = glfwInit() == GLFW_TRUE;
        if (!ok) why = "cannot open the window system (" + glfwLastError() + "); is DISPLAY set (or run under xvfb-run)?";
        else std::atexit(glfwTerminate);
    });
    if (!ok) error = why;
    return ok;
}

}  // namespace

bool Input::any() const {
    return !keysPressed.empty() || scroll != 0 || dragLeftX != 0 || dragLeftY != 0 || dragMiddleX != 0 ||
           dragMiddleY != 0 || dragRightX != 0 || dragRightY != 0;
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
}

bool Window::open(int width, int height, const std::string& title, std::string& error) {
    if (!initializeWindowSystem(error)) return false;
    if (!glfwVulkanSupported()) {
        error = "the window system has no Vulkan loader or driver to present with";
        return false;
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        error = "cannot open a window of " + std::to_string(width) + "x" + std::to_string(height) + ": " + glfwLastError();
        return false;
    }
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, onKey);
    glfwSetScrollCallback(window_, onScroll);
    glfwGetCursorPos(window_, &lastX_, &lastY_);
    return true;
}

vk::DeviceOptions::Presentation Window::presentation() const {
    vk::DeviceOptions::Presentation p;
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    for (uint32_t i = 0; names && i < count; ++i) p.instanceExtensions.push_back(names[i]);
    p.queueCanPresent = [](VkInstance instance, VkPhysicalDevice physical, uint32_t family) {
        return glfwGetPhysicalDevicePresentationSupport(instance, physical, family) == GLFW_TRUE;
    };
    return p;
}

bool Window::createSurface(VkInstance instance, VkSurfaceKHR& surface, std::string& error) const {
    if (VkResult r = glfwCreateWindowSurface(instance, window_, nullptr, &surface); r != VK_SUCCESS) {
        surface = VK_NULL_HANDLE;
        error = std::string("glfwCreateWindowSurface failed: ") + vk::resultName(r);
        return false;
    }
    return true;
}

bool Window::closeRequested() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

Input Window::poll(double seconds) {
    if (seconds > 0) glfwWaitEventsTimeout(seconds);
    else glfwPollEvents();
    double x = 0, y = 0;
    glfwGetCursorPos(window_, &x, &y);
    const double dx = x - lastX_, dy = y - lastY_;
    lastX_ = x;
    lastY_ = y;
    Input in = std::move(pending_);
    pending_ = Input{};
    auto pressed = [&](int button) { return glfwGetMouseButton(window_, button) == GLFW_PRESS; };
    if (pressed(GLFW_MOUSE_BUTTON_LEFT)) in.dragLeftX = dx, in.dragLeftY = dy;
    if (pressed(GLFW_MOUSE_BUTTON_MIDDLE)) in.dragMiddleX = dx, in.dragMiddleY = dy;
    if (pressed(GLFW_MOUSE_BUTTON_RIGHT)) in.dragRightX = dx, in.dragRightY = dy;
    in.shiftHeld = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT);
    return in;
}

void Window::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

bool Window::held(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }

void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void Window::resize(int width, int height) {
    glfwSetWindowSize(window_, width, height);
    // The window system answers asynchronously: wait (a moment at most) until the framebuffer has the size.
    for (int k = 0; k < 100; ++k) {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window_, &w, &h);
        if (w == width && h == height) return;
        glfwWaitEventsTimeout(0.01);
    }
}

void Window::onKey(GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_PRESS) static_cast<Window*>(glfwGetWindowUserPointer(w))->pending_.keysPressed.push_back(key);
}

void Window::onScroll(GLFWwindow* w, double, double dy) { static_cast<Window*>(glfwGetWindowUserPointer(w))->pending_.scroll += dy; }

}  // namespace shadetree::present

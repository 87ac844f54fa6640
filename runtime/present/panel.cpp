#include "panel.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

namespace shadetree::present {

namespace {

void checkResult(VkResult r) {
    if (r < 0) std::fprintf(stderr, "slview: panel: Vulkan call failed: %s\n", vk::resultName(r));
}

}  // namespace

Panel::~Panel() {
    if (device_) vkDeviceWaitIdle(device_->device);
    if (vulkan_) ImGui_ImplVulkan_Shutdown();
    if (glfw_) ImGui_ImplGlfw_Shutdown();
    if (context_) ImGui::DestroyContext();
    if (pool_) vkDestroyDescriptorPool(device_->device, pool_, nullptr);
}

bool Panel::create(Window& window, const vk::Device& device, const Swapchain& swapchain, std::string& error) {
    device_ = &device;
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    context_ = true;
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the scene
    ImGui::StyleColorsDark();
    glfw_ = ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
    if (!glfw_) {
        error = "the panel cannot read the window's input";
        return false;
    }
    // The font texture's descriptor set: the one set the Vulkan backend allocates.
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    if (VkResult r = vkCreateDescriptorPool(device.device, &poolInfo, nullptr, &pool_); r != VK_SUCCESS) {
        pool_ = VK_NULL_HANDLE;
        error = std::string("vkCreateDescriptorPool failed: ") + vk::resultName(r);
        return false;
    }
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = device.instance;
    info.PhysicalDevice = device.physicalDevice;
    info.Device = device.device;
    info.QueueFamily = device.queueFamily;
    info.Queue = device.queue;
    info.DescriptorPool = pool_;
    info.MinImageCount = swapchain.minImageCount();
    info.ImageCount = swapchain.imageCount();
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkResult;
    vulkan_ = ImGui_ImplVulkan_Init(&info, swapchain.renderPass());
    if (!vulkan_) {
        error = "the panel's Vulkan backend cannot start";
        return false;
    }
    const bool fonts = vk::submitAndWait(device, [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); }, error);
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    return fonts;
}

void Panel::swapchainChanged(const Swapchain& swapchain) { ImGui_ImplVulkan_SetMinImageCount(swapchain.minImageCount()); }

void Panel::beginFrame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void Panel::record(VkCommandBuffer cmd) {
    ImGui::Render();
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

bool Panel::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Panel::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace shadetree::present

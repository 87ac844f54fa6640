// The Vulkan instance, the physical device the renderer runs on, one queue,
// and one-shot command submission.
//
// Headless unless DeviceOptions::presentation asks for a window system's
// surface extensions (runtime/present). With SHADETREE_VALIDATE=1 in the
// environment (or DeviceOptions::validation) the Khronos validation layer is
// on and every message it sends is collected; the caller treats any
// collected message as an error.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace shadetree::vk {

struct DeviceOptions {
    // Index in vkEnumeratePhysicalDevices order; unset: a discrete GPU,
    // then an integrated or virtual one, then a CPU device (lavapipe).
    std::optional<uint32_t> physicalDeviceIndex;
    // Unset: on when the environment has SHADETREE_VALIDATE=1.
    std::optional<bool> validation;
    // For a window: the instance extensions its surfaces need, and whether a queue family of a
    // physical device can present to them. Only devices with VK_KHR_swapchain and such a
    // family are chosen, and the device enables VK_KHR_swapchain.
    struct Presentation {
        std::vector<std::string> instanceExtensions;
        std::function<bool(VkInstance, VkPhysicalDevice, uint32_t queueFamily)> queueCanPresent;
    };
    std::optional<Presentation> presentation;
};

// What the debug messenger has received. Shared with the callback, which
// may run on any thread, hence the lock.
struct ValidationLog {
    std::mutex mutex;
    std::vector<std::string> messages;
};

struct Device {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    uint32_t physicalDeviceIndex = 0;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memoryProperties{};
    VkPhysicalDeviceFeatures enabledFeatures{};
    uint32_t queueFamily = 0;
    bool queueHasGraphics = false;
    uint32_t timestampValidBits = 0;  // of `queue`'s family: 0 when it has no timestamps
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE;  // for submitAndWait, on `queue`'s family
    bool validation = false;
    bool presentation = false;  // VK_KHR_swapchain is enabled and `queue` can present
    std::unique_ptr<ValidationLog> validationLog;  // set when validation is on; stable for the callback
};

struct PhysicalDeviceInfo {
    uint32_t index = 0;
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t apiVersion = 0;
    bool usable = false;  // Vulkan 1.2 and a compute queue (that can present, when presentation is asked for)
};

// The environment asks for validation (SHADETREE_VALIDATE=1).
bool validationRequestedByEnvironment();

// On failure returns false with `error` set and `device` left empty. A
// Device is moved, never copied, and destroyed once.
bool createDevice(const DeviceOptions& options, Device& device, std::string& error);
// Waits for the device to be idle; safe on a partly created or empty Device.
// Destruction is when the layer reports leaked objects: `lastMessages`, when
// given, receives every validation message not yet read.
void destroyDevice(Device& device, std::vector<std::string>* lastMessages = nullptr);

// The devices createDevice chooses from, for --device and error messages.
bool listPhysicalDevices(std::vector<PhysicalDeviceInfo>& devices, std::string& error);
const char* physicalDeviceTypeName(VkPhysicalDeviceType type);

// Messages the validation layer has sent so far (none when validation is off).
size_t validationMessageCount(const Device& device);
std::vector<std::string> validationMessages(const Device& device);
void clearValidationMessages(const Device& device);

// SHADETREE_GPU_TIMEOUT (seconds; 0: no limit), else kDefaultGpuTimeLimitSeconds.
inline constexpr double kDefaultGpuTimeLimitSeconds = 600;
double gpuTimeLimitSeconds();

// What a submission waits for before it runs (at `waitStage`) and signals when done:
// presentation's semaphores.
struct SubmitSync {
    VkSemaphore wait = VK_NULL_HANDLE;
    VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
    VkSemaphore signal = VK_NULL_HANDLE;
};

// Records commands into a fresh primary command buffer, submits it and waits
// until it has finished. Work still running cannot be abandoned (the caller
// frees what it uses on return), so when it runs past gpuTimeLimitSeconds()
// the process ends with status 1 and a message; a hung GPU may also come back
// from the driver as VK_ERROR_DEVICE_LOST, an error. Not for concurrent use
// on one Device.
bool submitAndWait(const Device& device, const std::function<void(VkCommandBuffer)>& record, std::string& error,
                   const SubmitSync& sync = {});

// The GPU's times at marks in a command buffer, from timestamp queries (a
// pool of `marks`). Where the queue has no timestamps the timer has no pool:
// it records nothing and reads 0 (`available()` says which).
struct GpuTimer {
    VkQueryPool pool = VK_NULL_HANDLE;
    uint32_t marks = 0;
    bool available() const { return pool != VK_NULL_HANDLE; }
};
bool createGpuTimer(const Device& device, uint32_t marks, GpuTimer& timer, std::string& error);
void destroyGpuTimer(const Device& device, GpuTimer& timer);
void resetGpuTimer(VkCommandBuffer cmd, const GpuTimer& timer);  // outside a render pass, before the first mark
void markGpuTimer(VkCommandBuffer cmd, const GpuTimer& timer, uint32_t mark);  // once every command before it is done
// Each of the first `marks` marks' time after mark 0, in ms, once the submission has finished.
std::vector<double> gpuTimerMarksMs(const Device& device, const GpuTimer& timer, uint32_t marks);

// What the draws between begin and end produce: how many samples pass the depth test (an
// occlusion query: whether a peeled transparent layer holds anything), or how many vertices
// the tessellation stages make (a pipeline statistics query). Without the device's support
// the counter has no pool (`available()`).
enum class DrawCount { Samples, TessellatedVertices };
struct DrawCounter {
    VkQueryPool pool = VK_NULL_HANDLE;
    bool available() const { return pool != VK_NULL_HANDLE; }
};
bool createDrawCounter(const Device& device, DrawCount what, DrawCounter& counter, std::string& error);
void destroyDrawCounter(const Device& device, DrawCounter& counter);
void resetDrawCounter(VkCommandBuffer cmd, const DrawCounter& counter);  // outside a render pass
void beginDrawCount(VkCommandBuffer cmd, const DrawCounter& counter);    // inside one, before the draws
void endDrawCount(VkCommandBuffer cmd, const DrawCounter& counter);
// Once the submission has finished; all ones where the result cannot be read.
uint64_t drawCount(const Device& device, const DrawCounter& counter);

// Records a barrier after which the writes of shaders at `stage` are visible
// to the host's reads once the submission's fence has signalled.
void shaderWritesToHost(VkCommandBuffer cmd, VkPipelineStageFlags stage);
// Makes the shader and transfer writes of the stages `from` visible to the shader reads and writes, and
// transfer writes, of the stages `to`.
void writesToShaders(VkCommandBuffer cmd, VkPipelineStageFlags from, VkPipelineStageFlags to);

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" and so on.
const char* resultName(VkResult result);

}  // namespace shadetree::vk

// The Vulkan device: validation on request, device choice (by preference and
// by index), buffers, one-shot submission.
#include <algorithm>
#include <cstring>
#include <vector>

#include "runtime/vk/device.h"
#include "runtime/vk/resources.h"
#include "vk_test_support.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHADETREE_HAS_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SHADETREE_HAS_ASAN 1
#endif
#ifdef SHADETREE_HAS_ASAN
#include <sanitizer/lsan_interface.h>
#endif

namespace shadetree::vk {
namespace {

using test::joined;
using test::VkFixture;

class VkDevice : public VkFixture {};

TEST_F(VkDevice, CreatesWithValidationAndAQueue) {
    EXPECT_NE(device.instance, VK_NULL_HANDLE);
    EXPECT_NE(device.messenger, VK_NULL_HANDLE);
    EXPECT_NE(device.device, VK_NULL_HANDLE);
    EXPECT_NE(device.queue, VK_NULL_HANDLE);
    EXPECT_NE(device.commandPool, VK_NULL_HANDLE);
    EXPECT_GE(device.properties.apiVersion, VK_API_VERSION_1_2);
    EXPECT_EQ(validationMessageCount(device), 0u) << joined(validationMessages(device));
}

// Proves the messenger is wired: a call that breaks a valid-usage rule
// (a buffer with no usage) is reported and collected.
TEST_F(VkDevice, ValidationMessagesAreCollected) {
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = 64;
    info.usage = 0;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkResult r = vkCreateBuffer(device.device, &info, nullptr, &buffer);
    if (r == VK_SUCCESS) vkDestroyBuffer(device.device, buffer, nullptr);
    ASSERT_GE(validationMessageCount(device), 1u);
    EXPECT_NE(joined(validationMessages(device)).find("VUID-VkBufferCreateInfo-usage"), std::string::npos)
        << joined(validationMessages(device));
    clearValidationMessages(device);
}

TEST_F(VkDevice, SubmitAndWaitRunsCommands) {
    Buffer buffer;
    std::string error;
    ASSERT_TRUE(createBuffer(device, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, buffer, error)) << error;
    ASSERT_TRUE(submitAndWait(
        device,
        [&](VkCommandBuffer cmd) {
            vkCmdFillBuffer(cmd, buffer.buffer, 0, VK_WHOLE_SIZE, 0x3f800000u);  // 1.0f
            VkMemoryBarrier barrier{};
            barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
            barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
            barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                                 nullptr, 0, nullptr);
        },
        error))
        << error;
    std::vector<float> values(64);
    ASSERT_TRUE(readbackBuffer(buffer, values.data(), 256, error)) << error;
    EXPECT_TRUE(std::all_of(values.begin(), values.end(), [](float v) { return v == 1.0f; }));
    destroyBuffer(device, buffer);
}

// Allocations made while one exists are not leaks to LeakSanitizer (when the
// build has it; otherwise it does nothing).
#ifdef SHADETREE_HAS_ASAN
struct LeakCheckDisabled {
    LeakCheckDisabled() { __lsan_disable(); }
    ~LeakCheckDisabled() { __lsan_enable(); }
};
#else
struct LeakCheckDisabled {
    LeakCheckDisabled() {}
};
#endif

TEST(VkDeviceLifetime, LeakedObjectsAreReportedAtDestruction) {
    setenv("SHADETREE_VALIDATE", "1", 1);
    Device device;
    std::string error;
    ASSERT_TRUE(createDevice({}, device, error)) << error;
    Buffer leaked;
    {
        // The leak is the point of the test: LeakSanitizer (tools/sanitize.sh) is told so.
        LeakCheckDisabled deliberate;
        ASSERT_TRUE(createBuffer(device, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, leaked, error)) << error;
    }
    EXPECT_EQ(validationMessageCount(device), 0u);
    std::vector<std::string> messages;
    destroyDevice(device, &messages);
    EXPECT_FALSE(messages.empty()) << "the layer reports the buffer and memory that were never freed";
    EXPECT_NE(joined(messages).find("VkBuffer"), std::string::npos) << joined(messages);
}

TEST(VkDeviceChoice, DefaultPrefersADiscreteGpu) {
    setenv("SHADETREE_VALIDATE", "1", 1);
    std::vector<PhysicalDeviceInfo> list;
    std::string error;
    ASSERT_TRUE(listPhysicalDevices(list, error)) << error;
    ASSERT_FALSE(list.empty());
    const PhysicalDeviceInfo* discrete = nullptr;
    for (const PhysicalDeviceInfo& d : list)
        if (d.usable && d.type == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU && !discrete) discrete = &d;

    Device device;
    ASSERT_TRUE(createDevice({}, device, error)) << error;
    if (discrete)
        EXPECT_EQ(device.physicalDeviceIndex, discrete->index);
    else
        EXPECT_NE(device.properties.deviceType, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    EXPECT_TRUE(list[device.physicalDeviceIndex].usable);
    std::vector<std::string> messages;
    destroyDevice(device, &messages);
    EXPECT_TRUE(messages.empty()) << joined(messages);
}

TEST(VkDeviceChoice, ByIndex) {
    setenv("SHADETREE_VALIDATE", "1", 1);
    std::vector<PhysicalDeviceInfo> list;
    std::string error;
    ASSERT_TRUE(listPhysicalDevices(list, error)) << error;
    int usable = 0;
    for (const PhysicalDeviceInfo& d : list) {
        if (!d.usable) continue;
        ++usable;
        Device device;
        DeviceOptions options;
        options.physicalDeviceIndex = d.index;
        ASSERT_TRUE(createDevice(options, device, error)) << error;
        EXPECT_EQ(device.physicalDeviceIndex, d.index);
        EXPECT_EQ(std::string(device.properties.deviceName), d.name);
        std::vector<std::string> messages;
        destroyDevice(device, &messages);
        EXPECT_TRUE(messages.empty()) << joined(messages);
    }
    EXPECT_GE(usable, 1) << "no usable Vulkan device (lavapipe: mesa-vulkan-drivers)";
}

TEST(VkDeviceChoice, IndexOutOfRangeIsAnError) {
    std::vector<PhysicalDeviceInfo> list;
    std::string error;
    ASSERT_TRUE(listPhysicalDevices(list, error)) << error;
    Device device;
    DeviceOptions options;
    options.physicalDeviceIndex = static_cast<uint32_t>(list.size());
    EXPECT_FALSE(createDevice(options, device, error));
    EXPECT_NE(error.find("no Vulkan device " + std::to_string(list.size())), std::string::npos) << error;
    EXPECT_NE(error.find(list[0].name), std::string::npos) << "the error lists the devices: " << error;
    EXPECT_EQ(device.instance, VK_NULL_HANDLE);
    EXPECT_EQ(device.device, VK_NULL_HANDLE);
    destroyDevice(device);  // harmless on an empty Device
}

TEST(VkDeviceChoice, ValidationFollowsTheEnvironmentUnlessOverridden) {
    std::string error;
    setenv("SHADETREE_VALIDATE", "0", 1);
    EXPECT_FALSE(validationRequestedByEnvironment());
    Device plain;
    ASSERT_TRUE(createDevice({}, plain, error)) << error;
    EXPECT_FALSE(plain.validation);
    EXPECT_EQ(plain.messenger, VK_NULL_HANDLE);
    destroyDevice(plain);

    DeviceOptions forced;
    forced.validation = true;
    Device validated;
    ASSERT_TRUE(createDevice(forced, validated, error)) << error;
    EXPECT_TRUE(validated.validation);
    EXPECT_NE(validated.messenger, VK_NULL_HANDLE);
    destroyDevice(validated);

    setenv("SHADETREE_VALIDATE", "1", 1);
    EXPECT_TRUE(validationRequestedByEnvironment());
}

class VkResources : public VkFixture {};

TEST_F(VkResources, UploadAndReadBack) {
    Buffer buffer;
    std::string error;
    ASSERT_TRUE(createBuffer(device, 1024, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, buffer, error)) << error;
    EXPECT_EQ(buffer.size, 1024u);
    ASSERT_NE(buffer.mapped, nullptr);
    std::vector<uint32_t> in(256), out(256);
    for (uint32_t i = 0; i < in.size(); ++i) in[i] = i * 2654435761u;
    ASSERT_TRUE(uploadBuffer(buffer, in.data(), 1024, error)) << error;
    ASSERT_TRUE(readbackBuffer(buffer, out.data(), 1024, error)) << error;
    EXPECT_EQ(in, out);
    uint32_t word = 0;
    ASSERT_TRUE(readbackBuffer(buffer, &word, 4, error, 1020)) << error;
    EXPECT_EQ(word, in[255]);
    destroyBuffer(device, buffer);
    EXPECT_EQ(buffer.buffer, VK_NULL_HANDLE);
    destroyBuffer(device, buffer);  // twice is harmless
}

TEST_F(VkResources, RangesOutsideTheBufferAreErrors) {
    Buffer buffer;
    std::string error;
    ASSERT_TRUE(createBuffer(device, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, buffer, error)) << error;
    std::vector<std::byte> bytes(32);
    EXPECT_FALSE(uploadBuffer(buffer, bytes.data(), 17, error));
    EXPECT_FALSE(readbackBuffer(buffer, bytes.data(), 8, error, 12));
    EXPECT_FALSE(readbackBuffer(buffer, bytes.data(), 1, error, SIZE_MAX));
    EXPECT_TRUE(uploadBuffer(buffer, bytes.data(), 0, error, 16));
    destroyBuffer(device, buffer);

    Buffer empty;
    EXPECT_FALSE(uploadBuffer(empty, bytes.data(), 1, error));
    EXPECT_FALSE(createBuffer(device, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, empty, error));
    EXPECT_EQ(empty.buffer, VK_NULL_HANDLE);
}

TEST_F(VkResources, MemoryTypeChoice) {
    VkPhysicalDeviceMemoryProperties memory{};
    memory.memoryTypeCount = 3;
    memory.memoryTypes[0].propertyFlags = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    memory.memoryTypes[1].propertyFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    memory.memoryTypes[2].propertyFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                                          VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t index = 99;
    ASSERT_TRUE(findMemoryType(memory, 0b111, host, VK_MEMORY_PROPERTY_HOST_CACHED_BIT, index));
    EXPECT_EQ(index, 2u);
    ASSERT_TRUE(findMemoryType(memory, 0b011, host, VK_MEMORY_PROPERTY_HOST_CACHED_BIT, index));
    EXPECT_EQ(index, 1u);
    EXPECT_FALSE(findMemoryType(memory, 0b001, host, 0, index));
}

}  // namespace
}  // namespace shadetree::vk

// The pipelines a Renderer keeps across frames: the viewer re-renders a scene
// many times a second, and a RIB's frames share shaders and the sample passes.
// A pipeline is found by a key of everything that made it (its SPIR-V, its
// layout, and for the geometry passes their fixed state), so a frame takes an
// earlier frame's pipeline only where making it again would give the same one.
// A pipeline no frame has used for kFramesKept frames is destroyed.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "runtime/vk/pipelines.h"

namespace shadetree::render {

class PipelineStore {
public:
    static constexpr uint64_t kFramesKept = 4;

    PipelineStore(const vk::Device& device, VkPipelineCache cache) : device_(device), cache_(cache) {}
    ~PipelineStore();
    PipelineStore(const PipelineStore&) = delete;
    PipelineStore& operator=(const PipelineStore&) = delete;

    // Starts a frame: forgets the pipelines unused for kFramesKept frames.
    void beginFrame();
    // The pipeline for this SPIR-V and layout (or description): kept from an
    // earlier frame, or made by the next makeRequested(). The SPIR-V the
    // description points to must live until then, and must come from
    // compileStage (frame_renderer.h), which has validated it.
    const vk::ComputePipeline* compute(const std::vector<uint32_t>& spirv, const vk::ComputeLayout& layout);
    const vk::GraphicsPipeline* graphics(const vk::GraphicsPipelineDesc& desc);
    // Makes the pipelines requested since the last call, on every core (lavapipe
    // compiles each one); false with the first error, and the failed ones are forgotten.
    bool makeRequested(std::string& error);
    // The same on a thread of its own while the caller goes on (pipeline creation may run beside
    // other Vulkan work); those pipelines must not be used before finishBackground(), which
    // waits for them. At most one batch is in the background at a time.
    void makeRequestedInBackground();
    bool finishBackground(std::string& error);

    int madeThisFrame() const { return madeThisFrame_; }
    int usedThisFrame() const { return usedThisFrame_; }

private:
    struct Entry {
        std::unique_ptr<vk::GraphicsPipeline> pipeline;  // a compute pipeline is one with no graphics stages
        uint64_t lastFrame = 0;
    };
    struct Batch {
        std::vector<std::function<bool(std::string&)>> jobs;
        std::vector<std::string> keys;
        std::vector<char> ok;
        std::vector<std::string> errors;
        std::thread thread;  // making them, for a background batch
    };
    Entry& find(const std::string& key);
    std::unique_ptr<Batch> takeRequested();
    static void make(Batch& batch);
    bool settle(Batch& batch, std::string& error);

    const vk::Device& device_;
    VkPipelineCache cache_;
    std::map<std::string, Entry> entries_;
    std::vector<std::function<bool(std::string&)>> requested_;
    std::vector<std::string> requestedKeys_;
    std::unique_ptr<Batch> background_;
    uint64_t frame_ = 0;
    int madeThisFrame_ = 0, usedThisFrame_ = 0;
};

}  // namespace shadetree::render

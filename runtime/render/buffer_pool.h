// The GPU buffers a Renderer keeps across frames: a frame that asks for a
// buffer of the size and use one of the previous frame's buffers had takes
// that buffer instead of a new one (the viewer re-renders a scene with buffers
// of the same sizes many times a second, and fresh host memory costs a page
// fault per page on lavapipe). What the previous frame had and the next one
// did not take is freed when that one ends, so at most two frames' buffers
// are held. A taken buffer holds what its last frame left: the frame writes
// or fills it before reading it, as it does a new one.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include <vector>

#include "runtime/vk/resources.h"

namespace shadetree::render {

class BufferPool {
public:
    explicit BufferPool(const vk::Device& device) : device_(device) {}
    ~BufferPool();
    BufferPool(const BufferPool&) = delete;
    BufferPool& operator=(const BufferPool&) = delete;

    // A buffer of at least `size` bytes (above zero) for `usage`: kept from the
    // previous frame, or made; false with `error` when it cannot be made.
    bool take(VkDeviceSize size, VkBufferUsageFlags usage, vk::Buffer& buffer, std::string& error);
    // Once the GPU is done with a frame: its buffers (taken with `keys`) come back
    // for the next frame, and those of the frame before that it did not take are freed.
    using Key = std::pair<VkDeviceSize, VkBufferUsageFlags>;  // size, usage
    void endFrame(const std::vector<std::pair<Key, vk::Buffer>>& buffers);

    int madeThisFrame() const { return made_; }
    int keptThisFrame() const { return kept_; }

private:
    const vk::Device& device_;
    std::multimap<Key, vk::Buffer> free_;  // the previous frame's buffers, not yet taken
    int made_ = 0, kept_ = 0;
};

}  // namespace shadetree::render

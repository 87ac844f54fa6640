#include "buffer_pool.h"

namespace shadetree::render {

BufferPool::~BufferPool() {
    for (auto& [key, b] : free_) vk::destroyBuffer(device_, b);
}

bool BufferPool::take(VkDeviceSize size, VkBufferUsageFlags usage, vk::Buffer& buffer, std::string& error) {
    if (auto it = free_.find({size, usage}); it != free_.end()) {
        buffer = it->second;
        free_.erase(it);
        ++kept_;
        return true;
    }
    if (!vk::createBuffer(device_, size, usage, buffer, error)) return false;
    ++made_;
    return true;
}

void BufferPool::endFrame(const std::vector<std::pair<Key, vk::Buffer>>& buffers) {
    for (auto& [key, b] : free_) vk::destroyBuffer(device_, b);
    free_.clear();
    for (const auto& [key, b] : buffers)
        if (b.buffer) free_.emplace(key, b);
    made_ = kept_ = 0;
}

}  // namespace shadetree::render

#include "pipeline_store.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

#include <algorithm>
#include <cstring>

#include "compiler/parallel.h"

namespace shadetree::render {

namespace {

// A key from the bytes of what makes a pipeline.
class KeyBuilder {
public:
    template <typename T>
    KeyBuilder& add(const T& value) {
        const auto* p = reinterpret_cast<const char*>(&value);
        bytes_.insert(bytes_.end(), p, p + sizeof value);
        return *this;
    }
    KeyBuilder& add(std::span<const uint32_t> words) {
        const XXH128_hash_t h = XXH3_128bits(words.data(), words.size_bytes());
        return add(h.high64).add(h.low64).add(words.size());
    }
    KeyBuilder& add(const vk::ComputeLayout& l) {
        return add(l.storageBufferCount).add(l.uniformBuffer).add(l.uniformViewCount).add(l.texelViewCount).add(l.pushConstantSize)
            .add(l.sampledImageCount);
    }
    std::string key() const { return std::string(bytes_.begin(), bytes_.end()); }

private:
    std::vector<char> bytes_;
};

}  // namespace

PipelineStore::~PipelineStore() {
    if (background_) background_->thread.join();
    for (auto& [key, e] : entries_) vk::destroyComputePipeline(device_, *e.pipeline);
}

void PipelineStore::beginFrame() {
    std::string ignored;  // a batch a failed frame left in the background
    finishBackground(ignored);
    ++frame_;
    madeThisFrame_ = usedThisFrame_ = 0;
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (it->second.lastFrame + kFramesKept < frame_) {
            vk::destroyComputePipeline(device_, *it->second.pipeline);
            it = entries_.erase(it);
        } else {
            ++it;
        }
    }
}

PipelineStore::Entry& PipelineStore::find(const std::string& key) {
    Entry& e = entries_[key];
    if (e.lastFrame != frame_) ++usedThisFrame_;
    e.lastFrame = frame_;
    return e;
}

const vk::ComputePipeline* PipelineStore::compute(const std::vector<uint32_t>& spirv, const vk::ComputeLayout& layout) {
    const std::string key = KeyBuilder().add('c').add(std::span<const uint32_t>(spirv)).add(layout).key();
    Entry& e = find(key);
    if (!e.pipeline) {
        e.pipeline = std::make_unique<vk::GraphicsPipeline>();
        vk::ComputePipeline* p = e.pipeline.get();
        requested_.push_back([this, p, &spirv, layout](std::string& error) {
            return vk::createComputePipeline(device_, spirv, layout, *p, error, "main", cache_,
                                             vk::SpirvCheck::AlreadyValidated);
        });
        requestedKeys_.push_back(key);
    }
    return e.pipeline.get();
}

const vk::GraphicsPipeline* PipelineStore::graphics(const vk::GraphicsPipelineDesc& desc) {
    // Render passes of the same formats are compatible: the pass itself is not part of the key.
    const std::string key = KeyBuilder()
                                .add('g')
                                .add(desc.vertex)
                                .add(desc.fragment)
                                .add(desc.tessControl)
                                .add(desc.tessEvaluation)
                                .add(desc.layout)
                                .add(desc.width)
                                .add(desc.height)
                                .add(desc.depthWrite)
                                .add(desc.depthCompare)
                                .add(desc.cullBackFaces)
                                .key();
    Entry& e = find(key);
    if (!e.pipeline) {
        e.pipeline = std::make_unique<vk::GraphicsPipeline>();
        vk::GraphicsPipeline* p = e.pipeline.get();
        vk::GraphicsPipelineDesc d = desc;
        d.cache = cache_;
        d.check = vk::SpirvCheck::AlreadyValidated;
        requested_.push_back([this, p, d](std::string& error) { return vk::createGraphicsPipeline(device_, d, *p, error); });
        requestedKeys_.push_back(key);
    }
    return e.pipeline.get();
}

std::unique_ptr<PipelineStore::Batch> PipelineStore::takeRequested() {
    auto batch = std::make_unique<Batch>();
    batch->jobs = std::move(requested_);
    batch->keys = std::move(requestedKeys_);
    requested_.clear();
    requestedKeys_.clear();
    batch->ok.assign(batch->jobs.size(), 0);
    batch->errors.resize(batch->jobs.size());
    return batch;
}

void PipelineStore::make(Batch& batch) {
    forEachOnEveryCore(batch.jobs.size(), [&](size_t k) { batch.ok[k] = batch.jobs[k](batch.errors[k]) ? 1 : 0; });
}

// Counts what a batch made and forgets what it could not make.
bool PipelineStore::settle(Batch& batch, std::string& error) {
    bool all = true;
    for (size_t k = 0; k < batch.jobs.size(); ++k) {
        if (batch.ok[k]) {
            ++madeThisFrame_;
            continue;
        }
        if (all) error = batch.errors[k];
        all = false;
        auto it = entries_.find(batch.keys[k]);
        vk::destroyComputePipeline(device_, *it->second.pipeline);  // what a failed creation left
        entries_.erase(it);
    }
    return all;
}

bool PipelineStore::makeRequested(std::string& error) {
    std::unique_ptr<Batch> batch = takeRequested();
    make(*batch);
    return settle(*batch, error);
}

void PipelineStore::makeRequestedInBackground() {
    background_ = takeRequested();
    Batch* batch = background_.get();
    batch->thread = std::thread([batch] { make(*batch); });
}

bool PipelineStore::finishBackground(std::string& error) {
    if (!background_) return true;
    background_->thread.join();
    const bool ok = settle(*background_, error);
    background_.reset();
    return ok;
}

}  // namespace shadetree::render

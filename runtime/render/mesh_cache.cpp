#include "mesh_cache.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

#include <string_view>
#include <vector>

namespace shadetree::render {

namespace {

// A field added to Primitive or Dicing must join the key below (a stale mesh
// would be drawn otherwise); these sizes say when one was.
static_assert(sizeof(scene::Primitive) == 728, "scene::Primitive changed: make primitiveKey hash its new fields");
static_assert(sizeof(geometry::Dicing) == 304, "geometry::Dicing changed: make primitiveKey hash its new fields");

class Hasher {
public:
    Hasher() { XXH3_128bits_reset(&state_); }
    template <typename T>
    void add(const T& value) {  // a value of a type without padding
        XXH3_128bits_update(&state_, &value, sizeof value);
    }
    template <typename T>
    void add(const std::vector<T>& values) {
        add(values.size());
        if (!values.empty()) XXH3_128bits_update(&state_, values.data(), values.size() * sizeof(T));
    }
    void add(std::string_view text) {
        add(text.size());
        XXH3_128bits_update(&state_, text.data(), text.size());
    }
    void add(const std::vector<std::string>& texts) {
        add(texts.size());
        for (const std::string& t : texts) add(std::string_view(t));
    }
    std::string key() {
        const XXH128_hash_t h = XXH3_128bits_digest(&state_);
        return std::string(reinterpret_cast<const char*>(&h), sizeof h);
    }

private:
    XXH3_state_t state_;
};

std::string primitiveKey(const scene::Primitive& p, const geometry::Dicing& d) {
    Hasher h;
    h.add(int(p.kind));
    h.add(p.quadric);
    h.add(int(p.bicubic) | int(p.uPeriodic) << 1 | int(p.vPeriodic) << 2);
    h.add(p.nu);
    h.add(p.nv);
    for (const scene::Basis& b : {p.uBasis, p.vBasis}) {
        h.add(b.matrix);
        h.add(b.step);
    }
    h.add(p.loopsPerFace);
    h.add(p.verticesPerLoop);
    h.add(p.vertexIndices);
    h.add(std::string_view(p.scheme));
    h.add(p.tags);
    h.add(p.tagIntArgs);
    h.add(p.tagFloatArgs);
    h.add(p.tagArgCounts);
    h.add(p.variables.size());
    for (const scene::Value& v : p.variables) {
        h.add(std::string_view(v.name));
        h.add(int(v.type) | int(v.storage) << 8);
        h.add(v.arraySize);
        h.add(v.numbers);
        h.add(v.strings);
    }
    h.add(p.objectToWorld);
    h.add(p.attributes && p.attributes->reverseOrientation);
    h.add(std::string_view(p.origin.prefix()));
    h.add(d.objectToCamera);
    h.add(d.cameraToRaster);
    h.add(d.maxChordError);
    h.add(d.maxSlideError);
    h.add(d.displaced);
    h.add(d.shadingRate);
    h.add(d.pixelsPerEdge);
    h.add(d.minSegments);
    h.add(d.maxSegments);
    return h.key();
}

}  // namespace

void MeshCache::beginFrame() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++frame_;
    kept_ = 0;
    for (auto it = entries_.begin(); it != entries_.end();)
        it = it->second.lastFrame + kFramesKept < frame_ ? entries_.erase(it) : std::next(it);
}

MeshCache::Mesh MeshCache::tessellate(const scene::Primitive& primitive, const geometry::Dicing& dicing) {
    const std::string key = primitiveKey(primitive, dicing);
    {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = entries_.find(key);
        if (it != entries_.end()) {
            if (it->second.lastFrame != frame_) ++kept_;
            it->second.lastFrame = frame_;
            return it->second.mesh;
        }
    }
    Mesh mesh = std::make_shared<const geometry::TessellationResult>(geometry::tessellate(primitive, dicing));
    std::lock_guard<std::mutex> lock(mutex_);
    entries_[key] = {mesh, frame_};
    return mesh;
}

}  // namespace shadetree::render

// The meshes a Renderer keeps across frames: a frame whose primitive and
// dicing are those of an earlier frame (the viewer re-rendering with other
// lights, shaders or parameters; a RIB's repeated frames) takes that frame's
// mesh instead of tessellating again. A mesh is found by a hash of everything
// geometry::tessellate() reads: every field of the scene::Primitive (its
// origin, for the messages, and its attributes' orientation) and of the
// geometry::Dicing. A mesh no frame has used for kFramesKept frames is dropped.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "runtime/geometry/mesh.h"

namespace shadetree::render {

class MeshCache {
public:
    static constexpr uint64_t kFramesKept = 4;
    using Mesh = std::shared_ptr<const geometry::TessellationResult>;

    // Starts a frame: drops the meshes unused for kFramesKept frames.
    void beginFrame();
    // The mesh of `primitive` diced so, tessellated now unless an earlier frame
    // made it. Safe to call from several threads at once.
    Mesh tessellate(const scene::Primitive& primitive, const geometry::Dicing& dicing);

    int keptThisFrame() const { return kept_; }

private:
    struct Entry {
        Mesh mesh;
        uint64_t lastFrame = 0;
    };
    std::mutex mutex_;
    std::map<std::string, Entry> entries_;
    uint64_t frame_ = 0;
    int kept_ = 0;
};

}  // namespace shadetree::render

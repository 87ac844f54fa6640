// Shadow maps that follow their light in the viewer. A RIB makes a shadow map
// in frames before the one it lights: a frame renders the light's view into a
// depth file, MakeShadow turns that into the map a light's shadow() reads. When
// the viewer moves or re-aims such a light, that frame is rendered again with
// its camera moved as the light moved, and the map made again, before the
// lit frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/render/renderer.h"
#include "runtime/scene/scene.h"

namespace shadetree::render {

// A shadow map a light of frame step `viewed` names in a string parameter, made by earlier steps:
// the last MakeShadow before `viewed` that writes it, and the last frame before that which
// writes the MakeShadow's depth file.
struct ShadowSource {
    std::string light;  // the LightSource handle
    std::string map;    // the shadow map, as the MakeShadow writes it
    size_t depthStep = 0, shadowStep = 0;
};
std::vector<ShadowSource> shadowSources(const scene::Scene& scene, size_t viewed);

// Where a light stands and looks, in world space: its point parameters "from" and "to" as the
// frame gives them, else the shader's defaults (`parameters`, the shader's reflection), both
// in the light's shader space. None when the shader has no such parameters.
struct LightAim {
    scene::Vec3 from{0.0}, to{0.0, 0.0, 1.0};
    bool operator==(const LightAim&) const = default;
};
std::optional<LightAim> lightAim(const scene::Light& light, const std::vector<ShaderParameter>& parameters);

// A depth frame's world-to-camera transform moved with its light: the rigid motion that takes
// the light's ray (from, toward to) as the RIB has it to the ray it has now, turning the
// direction the shortest way, so the camera keeps its place and roll relative to the light.
scene::Matrix followLight(const scene::Matrix& worldToCamera, const LightAim& rib, const LightAim& now);

}  // namespace shadetree::render

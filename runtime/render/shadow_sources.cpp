#include "runtime/render/shadow_sources.h"

#include <filesystem>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

namespace shadetree::render {

namespace {

bool sameFile(const std::string& a, const std::string& b) {
    namespace fs = std::filesystem;
    return !a.empty() && fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
}

// The last step before `before` that is a MakeShadow writing `map`; -1 when none.
int shadowStepFor(const scene::Scene& scene, size_t before, const std::string& map) {
    for (size_t i = before; i-- > 0;) {
        const std::optional<scene::TextureJob>& job = scene.steps[i].textureJob;
        if (job && job->kind == scene::TextureJob::Kind::Shadow && sameFile(job->output, map)) return int(i);
    }
    return -1;
}

// The last frame step before `before` with a display writing `file`; -1 when none.
int depthStepFor(const scene::Scene& scene, size_t before, const std::string& file) {
    for (size_t i = before; i-- > 0;) {
        if (!scene.steps[i].frame) continue;
        for (const scene::Display& d : scene.steps[i].frame->displays)
            if (sameFile(d.name, file)) return int(i);
    }
    return -1;
}

}  // namespace

std::vector<ShadowSource> shadowSources(const scene::Scene& scene, size_t viewed) {
    std::vector<ShadowSource> sources;
    if (viewed >= scene.steps.size() || !scene.steps[viewed].frame) return sources;
    for (const scene::Light& light : scene.steps[viewed].frame->lights)
        for (const scene::Value& v : light.shader.params) {
            if (v.type != scene::ValueType::String || v.strings.empty()) continue;
            const int shadow = shadowStepFor(scene, viewed, v.strings[0]);
            if (shadow < 0 || scene.steps[size_t(shadow)].textureJob->inputs.size() != 1) continue;
            const int depth = depthStepFor(scene, size_t(shadow), scene.steps[size_t(shadow)].textureJob->inputs[0]);
            if (depth >= 0) sources.push_back({light.handle, v.strings[0], size_t(depth), size_t(shadow)});
        }
    return sources;
}

std::optional<LightAim> lightAim(const scene::Light& light, const std::vector<ShaderParameter>& parameters) {
    // A point parameter's three numbers: the instance's, else the default's.
    auto point = [&](const char* name) -> std::optional<scene::Vec3> {
        for (const scene::Value& v : light.shader.params)
            if (v.name == name && v.type == scene::ValueType::Point && v.numbers.size() == 3)
                return scene::Vec3(v.numbers[0], v.numbers[1], v.numbers[2]);
        for (const ShaderParameter& p : parameters)
            if (p.name == name && p.type == scene::ValueType::Point && p.hasDefault && p.defaultNumbers.size() == 3)
                return scene::Vec3(p.defaultNumbers[0], p.defaultNumbers[1], p.defaultNumbers[2]);
        return std::nullopt;
    };
    const std::optional<scene::Vec3> from = point("from"), to = point("to");
    if (!from || !to) return std::nullopt;
    auto world = [&](const scene::Vec3& p) { return scene::Vec3(glm::dvec4(p, 1.0) * light.shader.shaderToWorld); };
    return LightAim{world(*from), world(*to)};
}

scene::Matrix followLight(const scene::Matrix& worldToCamera, const LightAim& rib, const LightAim& now) {
    const scene::Vec3 before = rib.to - rib.from, after = now.to - now.from;
    glm::dquat turn(1.0, 0.0, 0.0, 0.0);
    if (glm::length(before) > 0 && glm::length(after) > 0) turn = glm::rotation(glm::normalize(before), glm::normalize(after));
    // The motion on points as column vectors (p' = M p), then in the row-vector convention.
    const glm::dmat4 motion = glm::translate(glm::dmat4(1.0), now.from) * glm::toMat4(turn) *
                              glm::translate(glm::dmat4(1.0), -rib.from);
    // A point moved with the light is where the old camera saw the unmoved one.
    return glm::inverse(glm::transpose(motion)) * worldToCamera;
}

}  // namespace shadetree::render

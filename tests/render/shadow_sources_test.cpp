// Shadow maps that follow their light (shadow_sources.h): which steps make a
// light's map, and the depth frame's camera moved with the light.
#include "runtime/render/shadow_sources.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace shadetree::render {
namespace {

scene::Vec3 inCamera(const scene::Matrix& worldToCamera, const scene::Vec3& p) {
    return scene::Vec3(glm::dvec4(p, 1.0) * worldToCamera);
}

// A RenderMan camera (looking down +z) at `from` toward `to`, as a row-vector world-to-camera.
scene::Matrix lookingAt(const scene::Vec3& from, const scene::Vec3& to) {
    // glm's lookAt is right-handed (looks down -z): flip z for RenderMan's left-handed camera.
    const glm::dmat4 view = glm::scale(glm::dmat4(1.0), glm::dvec3(1, 1, -1)) * glm::lookAt(from, to, glm::dvec3(0, 1, 0));
    return glm::transpose(view);
}

TEST(ShadowSources, TheDepthCameraFollowsTheLight) {
    const LightAim rib{{-6, 6, 1.5}, {0.3, 0.3, 0.3}};
    const scene::Matrix camera = lookingAt(rib.from, rib.to);
    ASSERT_LT(glm::length(inCamera(camera, rib.from)), 1e-9);
    // Moved and turned: the light's new place is the camera's origin, its new target on the +z axis.
    const LightAim now{{-3, 7, -4}, {1, 0, 2}};
    const scene::Matrix moved = followLight(camera, rib, now);
    EXPECT_LT(glm::length(inCamera(moved, now.from)), 1e-9);
    const scene::Vec3 target = inCamera(moved, now.to);
    EXPECT_NEAR(target.x, 0.0, 1e-9);
    EXPECT_NEAR(target.y, 0.0, 1e-9);
    EXPECT_NEAR(target.z, glm::length(now.to - now.from), 1e-9);
    // Rigid: distances in the camera's view are the world's.
    const scene::Vec3 a{1, 2, 3}, b{-2, 0.5, 4};
    EXPECT_NEAR(glm::length(inCamera(moved, a) - inCamera(moved, b)), glm::length(a - b), 1e-9);
    // Not moved: the RIB's camera. Turned right round: it still looks at the light's target.
    EXPECT_EQ(followLight(camera, rib, rib), camera);
    const LightAim opposite{rib.from, rib.from - (rib.to - rib.from)};
    EXPECT_NEAR(inCamera(followLight(camera, rib, opposite), opposite.to).z, glm::length(rib.to - rib.from), 1e-9);
}

TEST(ShadowSources, FindsTheFrameAndMakeShadowOfALightsMap) {
    scene::Scene s;
    auto frameWriting = [](const std::string& file) {
        scene::Step step;
        step.frame.emplace();
        scene::Display d;
        d.name = file;
        step.frame->displays.push_back(d);
        return step;
    };
    scene::Step make;
    make.textureJob.emplace();
    make.textureJob->kind = scene::TextureJob::Kind::Shadow;
    make.textureJob->inputs = {"spot.z"};
    make.textureJob->output = "spot.shad";
    scene::Step lit = frameWriting("lit.exr");
    scene::Light spot;
    spot.handle = "key";
    spot.shader.name = "shadowspot";
    spot.shader.params.push_back({"shadowname", scene::ValueType::String, scene::StorageClass::Uniform, 1, {}, {"./spot.shad"}, {}});
    scene::Light other = spot;
    other.handle = "fill";
    other.shader.params[0].strings = {"elsewhere.shad"};
    lit.frame->lights = {spot, other};
    s.steps = {frameWriting("old.z"), frameWriting("spot.z"), make, lit};
    const std::vector<ShadowSource> found = shadowSources(s, 3);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].light, "key");
    EXPECT_EQ(found[0].depthStep, 1u);
    EXPECT_EQ(found[0].shadowStep, 2u);
    EXPECT_TRUE(shadowSources(s, 2).empty());  // no frame there
}

TEST(ShadowSources, TheAimIsInWorldSpaceWithTheShadersDefaults) {
    scene::Light l;
    l.shader.shaderToWorld = glm::transpose(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 5, 0)));
    l.shader.params.push_back({"from", scene::ValueType::Point, scene::StorageClass::Uniform, 1, {1, 0, 0}, {}, {}});
    ShaderParameter to{"to", scene::ValueType::Point, -1, true, false, true, {0, 0, 1}, {}};
    const std::optional<LightAim> aim = lightAim(l, {to});
    ASSERT_TRUE(aim);
    EXPECT_EQ(aim->from, scene::Vec3(1, 5, 0));
    EXPECT_EQ(aim->to, scene::Vec3(0, 5, 1));
    EXPECT_FALSE(lightAim(l, {}));  // no "to": nothing to follow
}

}  // namespace
}  // namespace shadetree::render

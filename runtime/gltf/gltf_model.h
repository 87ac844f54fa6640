// glTF 2.0 models (.gltf with its files, or .glb) read with tinygltf into the
// scene's terms: triangle meshes with their attributes as primitive
// variables, the node hierarchy's transforms, KHR_lights_punctual lights as
// our light shaders, the first camera, and materials as instances of
// shaders/gltf_pbr.sl with texture-making jobs for their images.
//
// glTF is right-handed, in metres, +Y up, and its cameras look down -Z;
// RenderMan's camera space is left-handed (+Z ahead). The model's space is
// carried into RenderMan's by one mirror, z reversed (gltfToRenderMan), so a
// model looks from its front (+Z) as a glTF viewer shows it: left stays left,
// up stays up.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/scene/scene.h"

namespace shadetree::gltf {

// glTF's axes in RenderMan's (row-vector convention, like every scene::Matrix).
scene::Matrix gltfToRenderMan();
// A glTF camera's camera-to-world (row-vector, glTF's world and camera axes) as RenderMan's
// world-to-camera in the converted world.
scene::Matrix renderManWorldToCamera(const scene::Matrix& gltfCameraToWorld);
// RenderMan's fov (over the shorter side) of a glTF perspective camera: yfov is over the
// height; a portrait image's shorter side is its width.
double renderManFov(double yfovRadians, double aspect);

struct ModelCamera {
    scene::Matrix worldToCamera{1.0};  // in the placed model's world
    bool perspective = true;
    double yfov = 0.7;                 // radians, over the image's height (renderManFov converts)
    std::optional<double> aspect;      // width over height, when the file gives it
    double xmag = 1.0, ymag = 1.0;     // orthographic half-sizes
    double nearClip = 0.01, farClip = 1e30;
};

// Where the model goes and what its primitives take from the placing RIB.
struct Placement {
    scene::Matrix modelToWorld{1.0};                  // the model's root (after gltfToRenderMan)
    std::shared_ptr<const scene::Attributes> attributes;  // the RIB's; null: the defaults
    std::string textureFolder;                        // where the made (mipmapped) textures go
};

struct Model {
    std::vector<scene::Primitive> primitives;
    std::vector<scene::Light> lights;  // ids and handles unset: the caller numbers them
    std::optional<ModelCamera> camera;
    std::vector<scene::TextureJob> textureJobs;  // to run before a frame draws the primitives
    scene::Vec3 boundsMin{0.0}, boundsMax{0.0};  // of every vertex, in the placed world
    std::vector<std::string> warnings;           // "file: path: message"
};

// Reads `path` (.gltf or .glb). With `placement.attributes` holding a surface shader, that shader
// replaces the model's materials, and each primitive carries its material's values as constant
// primitive variables named as gltf_pbr's parameters (docs/gltf.md). False with `error`:
// "file: meshes[2].primitives[0].attributes.NORMAL: what is wrong".
bool readModel(const std::string& path, const Placement& placement, Model& out, std::string& error);

}  // namespace shadetree::gltf

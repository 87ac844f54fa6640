// The scene files the tools open: a RIB, whose Geometry "gltf" requests are
// replaced by their models' primitives (with the jobs that make the models'
// textures run before the frame), or a glTF model (.gltf, .glb) on its own,
// as a one-frame scene with its camera and lights.
#pragma once

#include <string>

#include "runtime/rib/rib_reader.h"

namespace shadetree::gltf {

// Whether `path` names a glTF model by its extension (.gltf, .glb).
bool isModelFile(const std::string& path);

// Reads a RIB or a glTF model. Made textures go to `textureFolder` (empty: a folder of the
// system's temporary directory). Messages and ok as the RIB reader gives them.
rib::RibResult readSceneFile(const std::string& path, const std::string& textureFolder = "");

}  // namespace shadetree::gltf

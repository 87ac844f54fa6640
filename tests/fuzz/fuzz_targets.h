// The bodies of the fuzz targets (tools/fuzz.sh runs them under libFuzzer;
// fuzz_regression_test replays the inputs they found and their seeds).
// Each takes any bytes, must not crash or hang, and aborts when a property
// the project promises does not hold.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shadetree::fuzz {

// Shader source: preprocess, parse, check; a shader the front end accepts
// goes on through the back end to validated SPIR-V. Every error must be
// located in the source, and the back end must report no internal error.
void compilerInput(const uint8_t* data, size_t size);

// RIB text: the reader, then the tessellation of every primitive it gives.
// An error must name the RIB and a line.
void ribInput(const uint8_t* data, size_t size);

// A glTF model (a .glb when it starts with the GLB magic, else .gltf JSON) through the model
// reader, then the tessellation of its meshes. An error must name the file and a place in it.
void gltfInput(const uint8_t* data, size_t size);

}  // namespace shadetree::fuzz

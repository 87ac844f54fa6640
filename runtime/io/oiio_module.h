// OpenImageIO, loaded only when a request needs it: making textures
// (MakeTexture, MakeLatLongEnvironment, MakeCubeFaceEnvironment,
// MakeShadow) and reading image formats the project's own readers do not
// (a user's .exr, .png or .jpg given to texture()). Linking it would load
// some 260 shared libraries on every start; the module libshadetree_oiio.so
// is opened with dlopen on first use instead. It is looked for at
// $SHADETREE_OIIO_MODULE, then in ../lib beside the running program, then
// where the build put it.
#pragma once

#include <string>
#include <vector>

#include "runtime/io/image_file.h"

namespace shadetree::io {

struct MakeTextureRequest {
    enum class Mode { Texture, LatLongEnvironment, CubeFaces, Shadow } mode = Mode::Texture;
    std::vector<std::string> inputs;  // one, or six cube faces (px nx py ny pz nz)
    std::string output;               // written as a tiled, MIP-mapped TIFF
    std::string filter = "gaussian";  // the MIP filter
    std::string wrapModes;            // "s,t"
    double fov = 90.0;                // cube faces
    std::string description;          // the made file's ImageDescription
    bool fromSRGB = false;            // sRGB-encoded colours in, linear out (16 bits a channel)
    bool toRGBA = false;              // one, two (grey, alpha) or three channels in, RGBA out (alpha 1)
};

// The module's entry points. Both sides are built together, so C++ types
// cross; `abiVersion` guards against a stale module from another build.
struct OiioModule {
    int abiVersion;
    bool (*readImage)(const std::string& path, ImageFile& out, std::string& error);
    bool (*makeTexture)(const MakeTextureRequest& request, std::string& error);
};

constexpr int kOiioModuleAbiVersion = 2;

// The loaded module, or null with a message naming the file(s) tried.
const OiioModule* oiioModule(std::string& error);

// Whether this process has loaded the module (for --stats).
bool oiioModuleLoaded();

}  // namespace shadetree::io

// The one symbol the module exports.
extern "C" __attribute__((visibility("default"))) const shadetree::io::OiioModule* shadetree_oiio_module();

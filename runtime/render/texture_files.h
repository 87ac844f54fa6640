// Reading texture files for the renderer: every mip level of the first
// subimage as RGBA float (missing channels 0, one-channel maps replicated to
// nothing: channel k of the file is component k), rows top first, and the
// wrap modes the file records ("wrapmodes", as make_texture writes them).
// Shadow maps (textureformat "Shadow", as MakeShadow writes them) also give
// the camera they were rendered with: Pixar's "worldtocamera" and
// "worldtoscreen" (screen x, y in [-1, 1] over the image, y up).
// TIFFs are read with libtiff; other formats (a user's .exr, .png, .jpg)
// through OpenImageIO, whose module is loaded on the first such file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/scene/scene.h"

namespace shadetree::render {

struct TextureLevel {
    int width = 0, height = 0;
    std::vector<float> rgba;
};

struct TextureFile {
    std::vector<TextureLevel> levels;  // level 0 first
    int channels = 0;                  // in the file
    std::string wrapS = "black", wrapT = "black";
    bool shadow = false;  // textureformat "Shadow": depth, compared, never filtered between texels
    // The rendering camera, when the file records it (RenderMan's row-vector convention).
    std::optional<scene::Matrix> worldToCamera, worldToScreen;
};

bool readTextureFile(const std::string& path, TextureFile& out, std::string& error);

}  // namespace shadetree::render

#include "texture_files.h"

#include <algorithm>

#include "runtime/io/oiio_module.h"
#include "runtime/io/tiff_files.h"
#include "runtime/scene/files.h"

namespace shadetree::render {

namespace {

// A file's row-major matrix (points as row vectors) as a scene::Matrix,
// whose m[c][r] is its element (r, c).
std::optional<scene::Matrix> toSceneMatrix(const std::optional<io::Matrix44>& f) {
    if (!f) return std::nullopt;
    scene::Matrix m(1.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = (*f)[size_t(4 * r + c)];
    return m;
}

// TIFFs (what make_texture, MakeShadow and the tiff/zfile displays write)
// through libtiff; anything else through the OpenImageIO module.
bool readImageFile(const std::string& path, io::ImageFile& image, std::string& error) {
    switch (io::readTiff(path, image, error)) {
        case io::TiffRead::Ok: return true;
        case io::TiffRead::Failed: error = "'" + path + "': " + error; return false;
        case io::TiffRead::NotTiff:
        case io::TiffRead::Unsupported: break;
    }
    const io::OiioModule* oiio = io::oiioModule(error);
    return oiio && oiio->readImage(path, image, error);
}

}  // namespace

bool readTextureFile(const std::string& path, TextureFile& out, std::string& error) {
    out = TextureFile{};
    // Only a plain file is read: some of OpenImageIO's readers (libheif) take a
    // folder's size for a file's and try to allocate it, and a pipe would block.
    error = scene::notAPlainFile(path, "an image file");
    if (!error.empty()) return false;
    io::ImageFile image;
    if (!readImageFile(path, image, error)) return false;
    out.channels = image.channels;
    const std::string wrap = image.wrapModes.empty() ? "black,black" : image.wrapModes;
    const size_t comma = wrap.find(',');
    out.wrapS = wrap.substr(0, comma);
    out.wrapT = comma == std::string::npos ? out.wrapS : wrap.substr(comma + 1);
    out.shadow = image.textureFormat == "Shadow";
    out.worldToCamera = toSceneMatrix(image.worldToCamera);
    out.worldToScreen = toSceneMatrix(image.worldToScreen);
    const int nc = image.channels;
    for (const io::ImageLevel& level : image.levels) {
        // Vulkan wants each level half the one before (rounded down, at least 1).
        if (!out.levels.empty()) {
            const TextureLevel& prev = out.levels.back();
            if (level.width != std::max(1, prev.width / 2) || level.height != std::max(1, prev.height / 2)) break;
        }
        TextureLevel l;
        l.width = level.width;
        l.height = level.height;
        l.rgba.assign(size_t(level.width) * level.height * 4, 0.0f);
        for (size_t p = 0; p < size_t(level.width) * level.height; ++p)
            for (int c = 0; c < 4 && c < nc; ++c) l.rgba[p * 4 + c] = level.pixels[p * nc + c];
        out.levels.push_back(std::move(l));
    }
    if (out.levels.empty()) {
        error = "'" + path + "' has no readable 2-D image";
        return false;
    }
    return true;
}

}  // namespace shadetree::render

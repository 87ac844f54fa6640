#include "texture_files.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "runtime/scene/files.h"

namespace shadetree::render {

namespace {

// A TypeMatrix44 attribute (Imath's row-major M44f, points as row vectors)
// as a scene::Matrix, whose m[c][r] is its element (r, c).
std::optional<scene::Matrix> matrixAttribute(const OIIO::ImageSpec& spec, const char* name) {
    float f[16];
    if (!spec.getattribute(name, OIIO::TypeMatrix44, f)) return std::nullopt;
    scene::Matrix m(1.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = f[4 * r + c];
    return m;
}

}  // namespace

bool readTextureFile(const std::string& path, TextureFile& out, std::string& error) {
    out = TextureFile{};
    // Only a plain file goes to OpenImageIO: some of its readers (libheif) take a
    // folder's size for a file's and try to allocate it, and a pipe would block.
    error = scene::notAPlainFile(path, "an image file");
    if (!error.empty()) return false;
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        error = OIIO::geterror();
        if (error.empty()) error = "cannot open '" + path + "'";
        return false;
    }
    OIIO::ImageSpec spec = in->spec();
    out.channels = spec.nchannels;
    const std::string wrap = spec.get_string_attribute("wrapmodes", "black,black");
    const size_t comma = wrap.find(',');
    out.wrapS = wrap.substr(0, comma);
    out.wrapT = comma == std::string::npos ? out.wrapS : wrap.substr(comma + 1);
    out.shadow = spec.get_string_attribute("textureformat") == "Shadow";
    out.worldToCamera = matrixAttribute(spec, "worldtocamera");
    out.worldToScreen = matrixAttribute(spec, "worldtoscreen");
    for (int level = 0; in->seek_subimage(0, level); ++level) {
        const OIIO::ImageSpec& s = in->spec();
        if (s.width <= 0 || s.height <= 0 || s.depth > 1) break;
        const int nc = s.nchannels;
        std::vector<float> pixels(size_t(s.width) * s.height * nc);
        if (!in->read_image(0, level, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data())) {
            error = in->geterror();
            return false;
        }
        TextureLevel l;
        l.width = s.width;
        l.height = s.height;
        l.rgba.assign(size_t(s.width) * s.height * 4, 0.0f);
        for (size_t p = 0; p < size_t(s.width) * s.height; ++p)
            for (int c = 0; c < 4 && c < nc; ++c) l.rgba[p * 4 + c] = pixels[p * nc + c];
        // Vulkan wants each level half the one before (rounded down, at least 1).
        if (!out.levels.empty()) {
            const TextureLevel& prev = out.levels.back();
            if (l.width != std::max(1, prev.width / 2) || l.height != std::max(1, prev.height / 2)) break;
        }
        out.levels.push_back(std::move(l));
    }
    if (out.levels.empty()) {
        error = "'" + path + "' has no readable 2-D image";
        return false;
    }
    return true;
}

}  // namespace shadetree::render

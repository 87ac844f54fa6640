#include "image_output.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "runtime/render/camera.h"

namespace shadetree::render {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A deterministic dither in [-0.5, 0.5) per pixel and channel (renders are reproducible).
float ditherAt(size_t i) {
    uint32_t h = uint32_t(i) * 2654435761u;
    h ^= h >> 16;
    h *= 2246822519u;
    h ^= h >> 13;
    return float(h & 0xffffff) / float(1 << 24) - 0.5f;
}

// A scene::Matrix (m[c][r] is element (r, c) of RenderMan's row-vector
// matrix) as an Imath M44f attribute, row-major.
void putMatrixAttribute(OIIO::ImageSpec& spec, const char* name, const scene::Matrix& m) {
    float f[16];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) f[4 * r + c] = float(m[c][r]);
    spec.attribute(name, OIIO::TypeMatrix44, f);
}

// The camera the image was rendered with, as prman and OpenImageIO record it
// (a shadow map needs it to be looked up): world to camera, world to screen
// with x and y in [-1, 1] over the image (y up), world to NDC.
void recordCamera(OIIO::ImageSpec& spec, const scene::Camera& camera, int width, int height) {
    const Projection p = makeProjection(camera, width, height);
    const double l = p.screenWindow[0], r = p.screenWindow[1], b = p.screenWindow[2], t = p.screenWindow[3];
    scene::Matrix unit(1.0);  // the screen window onto [-1, 1]^2 (`v * M`: m[out][in])
    unit[0][0] = 2.0 / (r - l);
    unit[0][3] = -(r + l) / (r - l);
    unit[1][1] = 2.0 / (t - b);
    unit[1][3] = -(t + b) / (t - b);
    putMatrixAttribute(spec, "worldtocamera", camera.worldToCamera);
    putMatrixAttribute(spec, "worldtoscreen", camera.worldToCamera * p.cameraToScreen * unit);
    putMatrixAttribute(spec, "worldtoNDC", camera.worldToCamera * p.cameraToNdc);
}

// The channels of the display's mode that this renderer writes ("R", "G", "B",
// "A", "Z"), in the mode's order; none for a mode such as "N" or "foo".
std::vector<std::string> displayChannels(const scene::Display& display) {
    std::vector<std::string> channels;
    for (char c : lower(display.mode.empty() ? "rgba" : display.mode))
        if (c == 'r' || c == 'g' || c == 'b' || c == 'a' || c == 'z') channels.push_back(std::string(1, char(std::toupper(c))));
    return channels;
}

}  // namespace

bool checkDisplay(const scene::Display& display, const std::string& pathOverride, std::string& error) {
    // The RIB's place when the RIB names the file; none for the command line's -o.
    const std::string at = pathOverride.empty() ? display.origin.prefix() : std::string();
    const std::string path = pathOverride.empty() ? display.name : pathOverride;
    if (displayChannels(display).empty()) {
        error = at + "Display \"" + display.name + "\": the mode \"" + display.mode +
                "\" has no channel this renderer writes (rgb, rgba, z)";
        return false;
    }
    const fs::path folder = fs::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty() && !fs::is_directory(folder, ec)) {
        error = at + "cannot write '" + path + "': " +
                (fs::exists(folder, ec) ? "'" + folder.string() + "' is not a folder" : "there is no folder '" + folder.string() + "'");
        return false;
    }
    return true;
}

bool writeDisplay(const Image& image, const scene::Display& display, const scene::Camera& camera,
                  const std::string& pathOverride, std::string& error) {
    const std::string path = pathOverride.empty() ? display.name : pathOverride;
    const std::string mode = lower(display.mode.empty() ? "rgba" : display.mode);
    if (!checkDisplay(display, pathOverride, error)) return false;
    const std::vector<std::string> channels = displayChannels(display);
    const bool depth = mode == "z";
    const scene::Quantize& q = depth ? camera.quantizeZ : camera.quantizeRgba;
    const bool quantize = q.one != 0;
    const int nc = int(channels.size());
    const size_t npix = size_t(image.width) * image.height;
    std::vector<float> pixels(npix * nc);
    for (size_t p = 0; p < npix; ++p)
        for (int c = 0; c < nc; ++c) {
            float v;
            const std::string& ch = channels[c];
            if (ch == "Z") {
                v = image.z[p];
            } else if (ch == "A") {
                v = image.rgba[p * 4 + 3];
            } else {
                v = image.rgba[p * 4 + (ch == "R" ? 0 : ch == "G" ? 1 : 2)];
                // Exposure: gain, then gamma (RiExposure).
                v = float(std::pow(std::max(0.0, camera.exposureGain * v), 1.0 / camera.exposureGamma));
            }
            if (quantize) {
                v = std::round(float(q.one) * v + float(q.dither) * ditherAt(p * nc + c) * 2.0f);
                v = std::clamp(v, float(q.min), float(q.max));
            }
            pixels[p * nc + c] = v;
        }

    std::string ext = lower(fs::path(path).extension().string());
    std::string type = lower(display.type);
    std::string format = ext == ".exr" || type == "exr" || type == "openexr" ? "openexr"
                         : ext == ".png" || type == "png"                    ? "png"
                                                                             : "tiff";
    OIIO::TypeDesc pixelType = OIIO::TypeDesc::FLOAT;
    if (quantize) pixelType = q.max <= 255 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16;
    if (format == "png" && !quantize) pixelType = OIIO::TypeDesc::UINT16;  // PNG has no float
    std::vector<float> scaled = pixels;
    // OIIO converts from float in [0, 1] to the integer range.
    if (pixelType != OIIO::TypeDesc::FLOAT) {
        const float range = pixelType == OIIO::TypeDesc::UINT8 ? 255.0f : 65535.0f;
        for (float& v : scaled) v = quantize ? v / range : std::clamp(v, 0.0f, 1.0f);
    }
    OIIO::ImageSpec spec(image.width, image.height, nc, pixelType);
    spec.channelnames = channels;
    // No time stamp: the same scene gives the same bytes (OpenImageIO would write the current time).
    spec.attribute("DateTime", "");
    if (nc == 4 || (nc == 2 && channels[1] == "A")) spec.alpha_channel = nc - 1;
    if (depth) spec.z_channel = 0;
    recordCamera(spec, camera, image.width, image.height);
    for (const scene::Value& v : display.params)
        if (v.name == "exrpixeltype" && !v.strings.empty() && v.strings[0] == "half" && !quantize)
            spec.set_format(OIIO::TypeDesc::HALF);

    const fs::path target(path);
    fs::path tmp = target;
    tmp.replace_filename("." + target.filename().string() + ".tmp" + target.extension().string());
    auto out = OIIO::ImageOutput::create(format);
    if (!out) {
        error = "cannot write '" + path + "': " + OIIO::geterror();
        return false;
    }
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, scaled.data()) || !out->close()) {
        error = "cannot write '" + path + "': " + out->geterror();
        std::error_code ec;
        fs::remove(tmp, ec);
        return false;
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        error = "cannot write '" + path + "': " + ec.message();
        fs::remove(tmp, ec);
        return false;
    }
    return true;
}

}  // namespace shadetree::render

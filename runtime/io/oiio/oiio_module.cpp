// libshadetree_oiio.so: the project's uses of OpenImageIO behind the
// narrow interface of runtime/io/oiio_module.h.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/thread.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/glm.hpp>

#include "runtime/io/oiio_module.h"

namespace shadetree::io {

namespace {

std::optional<Matrix44> matrixAttribute(const OIIO::ImageSpec& spec, const char* name) {
    Matrix44 m;
    if (!spec.getattribute(name, OIIO::TypeMatrix44, m.data())) return std::nullopt;
    return m;
}

bool readImage(const std::string& path, ImageFile& out, std::string& error) {
    out = ImageFile{};
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        error = OIIO::geterror();
        if (error.empty()) error = "cannot open '" + path + "'";
        return false;
    }
    const OIIO::ImageSpec spec = in->spec();
    out.channels = spec.nchannels;
    out.wrapModes = spec.get_string_attribute("wrapmodes");
    out.textureFormat = spec.get_string_attribute("textureformat");
    out.worldToCamera = matrixAttribute(spec, "worldtocamera");
    out.worldToScreen = matrixAttribute(spec, "worldtoscreen");
    for (int level = 0; in->seek_subimage(0, level); ++level) {
        const OIIO::ImageSpec& s = in->spec();
        if (s.width <= 0 || s.height <= 0 || s.depth > 1 || s.nchannels != out.channels) break;
        ImageLevel l;
        l.width = s.width;
        l.height = s.height;
        l.pixels.resize(size_t(s.width) * s.height * s.nchannels);
        if (!in->read_image(0, level, 0, s.nchannels, OIIO::TypeDesc::FLOAT, l.pixels.data())) {
            error = in->geterror();
            return false;
        }
        out.levels.push_back(std::move(l));
    }
    return true;
}

// MakeCubeFaceEnvironment: the six views (px nx py ny pz nz, each seen from
// the origin with the request's fov) resampled into one lat-long map, which
// environment() reads like any other (OpenImageIO makes no cube maps). Each
// face's camera is the +z view turned to its axis: +x, -x and -z keep y up
// (their right is -z, +z and -x), +y has -z up, -y has +z up, both with x right.
bool cubeFacesToLatLong(const MakeTextureRequest& request, OIIO::ImageBuf& latlong, std::string& error) {
    std::vector<OIIO::ImageBuf> faces;
    for (const std::string& in : request.inputs) {
        faces.emplace_back(in);
        if (!faces.back().read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
            error = "cannot read '" + in + "': " + faces.back().geterror();
            return false;
        }
    }
    const int size = std::max(1, faces[0].spec().width);
    const int channels = std::min(4, faces[0].spec().nchannels);
    OIIO::ImageSpec spec(4 * size, 2 * size, channels, OIIO::TypeDesc::FLOAT);
    latlong.reset(spec);
    struct Axes {
        glm::dvec3 forward, right, up;
    };
    const Axes axes[6] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                          {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                          {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    const double halfWidth = std::tan(std::clamp(request.fov, 1.0, 179.0) * M_PI / 360.0);
    std::vector<float> pixel(size_t(std::max(channels, 1)));
    for (int j = 0; j < spec.height; ++j)
        for (int i = 0; i < spec.width; ++i) {
            // The lat-long convention of environment(): s = 0.5 + atan2(y, x) / 2pi, t = acos(z) / pi.
            const double phi = ((i + 0.5) / spec.width - 0.5) * 2 * M_PI, theta = (j + 0.5) / spec.height * M_PI;
            const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            int best = 0;
            for (int f = 1; f < 6; ++f)
                if (glm::dot(d, axes[f].forward) > glm::dot(d, axes[best].forward)) best = f;
            const double depth = glm::dot(d, axes[best].forward);
            const double x = glm::dot(d, axes[best].right) / (depth * halfWidth);
            const double y = glm::dot(d, axes[best].up) / (depth * halfWidth);
            faces[size_t(best)].interppixel_NDC(float(0.5 * (x + 1)), float(0.5 * (1 - y)), pixel.data(), OIIO::ImageBuf::WrapClamp);
            latlong.setpixel(i, j, pixel.data(), channels);
        }
    return true;
}

// The request's image made RGBA (grey to all three colours, alpha 1 where it has none) and its
// colours decoded from sRGB (IEC 61966-2-1's curve; alpha as it is), as it asks. The decoding
// is by hand: OpenImageIO's colour conversions need an OpenColorIO config, which a plain
// install does not have.
bool preparedImage(const MakeTextureRequest& request, OIIO::ImageBuf& out, std::string& error) {
    const std::string& path = request.inputs.at(0);
    OIIO::ImageBuf in(path);
    if (!in.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        error = "cannot read '" + path + "': " + in.geterror();
        return false;
    }
    const int n = in.nchannels();
    if (request.toRGBA && n < 4) {
        const bool grey = n <= 2;  // grey, or grey and alpha
        const int order[4] = {0, grey ? 0 : 1, grey ? 0 : 2, n == 2 ? 1 : -1};  // -1: values[3]
        const float values[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        if (!OIIO::ImageBufAlgo::channels(out, in, 4, order, values)) {
            error = "cannot make '" + path + "' RGBA: " + out.geterror();
            return false;
        }
    } else {
        out.copy(in, OIIO::TypeDesc::FLOAT);
    }
    if (!request.fromSRGB) return true;
    const int colours = std::min(3, out.nchannels());
    for (OIIO::ImageBuf::Iterator<float> p(out); !p.done(); ++p)
        for (int c = 0; c < colours; ++c) {
            const float v = p[c];
            p[c] = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
        }
    return true;
}

bool makeTexture(const MakeTextureRequest& request, std::string& error) {
    using Mode = MakeTextureRequest::Mode;
    OIIO::ImageBuf cube;
    if (request.mode == Mode::CubeFaces && !cubeFacesToLatLong(request, cube, error)) return false;
    OIIO::ImageSpec config;
    config.attribute("maketx:fileformatname", "tiff");
    config.attribute("maketx:filtername", request.filter);
    config.attribute("maketx:highlightcomp", 0);
    config.attribute("wrapmodes", request.wrapModes);
    if (!request.description.empty()) config.attribute("ImageDescription", request.description);
    OIIO::ImageBuf prepared;
    const bool prepare = request.fromSRGB || request.toRGBA;
    if (prepare && !preparedImage(request, prepared, error)) return false;
    if (request.fromSRGB) config.set_format(OIIO::TypeDesc::UINT16);  // linear darks need more than 8 bits
    OIIO::ImageBufAlgo::MakeTextureMode mode = OIIO::ImageBufAlgo::MakeTxTexture;
    if (request.mode == Mode::LatLongEnvironment || request.mode == Mode::CubeFaces) mode = OIIO::ImageBufAlgo::MakeTxEnvLatl;
    if (request.mode == Mode::Shadow) mode = OIIO::ImageBufAlgo::MakeTxShadow;
    std::ostringstream log;
    const bool ok = request.mode == Mode::CubeFaces ? OIIO::ImageBufAlgo::make_texture(mode, cube, request.output, config, &log)
                    : prepare ? OIIO::ImageBufAlgo::make_texture(mode, prepared, request.output, config, &log)
                                       : OIIO::ImageBufAlgo::make_texture(mode, request.inputs.at(0), request.output, config, &log);
    if (ok) return true;
    error = OIIO::geterror();
    if (error.empty()) error = log.str();
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    return false;
}

const OiioModule module{kOiioModuleAbiVersion, readImage, makeTexture};

}  // namespace

}  // namespace shadetree::io

extern "C" const shadetree::io::OiioModule* shadetree_oiio_module() {
    // OpenImageIO starts its worker threads on first use and joins them when the process
    // exits. Started as the module loads, they are joined after the exit handlers the
    // loader registers next (a sanitizer build's leak check): not while that check runs.
    OIIO::default_thread_pool();
    return &shadetree::io::module;
}

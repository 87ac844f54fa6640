#include "texture_jobs.h"

#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/glm.hpp>
#include <sstream>

#include "runtime/scene/files.h"

namespace shadetree::render {

namespace fs = std::filesystem;

namespace {

const char* requestName(scene::TextureJob::Kind k) {
    switch (k) {
        case scene::TextureJob::Kind::Texture: return "MakeTexture";
        case scene::TextureJob::Kind::LatLongEnvironment: return "MakeLatLongEnvironment";
        case scene::TextureJob::Kind::CubeFaceEnvironment: return "MakeCubeFaceEnvironment";
        case scene::TextureJob::Kind::Shadow: return "MakeShadow";
    }
    return "MakeTexture";
}

// RenderMan's wrap names are OpenImageIO's ("black", "clamp", "periodic"; also "mirror").
std::string wrapName(const std::string& w) {
    if (w == "black" || w == "clamp" || w == "periodic" || w == "mirror") return w;
    return "black";
}

// MakeCubeFaceEnvironment: the six views (px nx py ny pz nz, each seen from
// the origin with the job's fov) resampled into one lat-long map, which
// environment() reads like any other (OpenImageIO makes no cube maps). Each
// face's camera is the +z view turned to its axis: +x, -x and -z keep y up
// (their right is -z, +z and -x), +y has -z up, -y has +z up, both with x right.
bool cubeFacesToLatLong(const scene::TextureJob& job, OIIO::ImageBuf& latlong, std::string& error) {
    std::vector<OIIO::ImageBuf> faces;
    for (const std::string& in : job.inputs) {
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
    const double halfWidth = std::tan(std::clamp(job.fov, 1.0, 179.0) * M_PI / 360.0);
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

TextureJobResult makeTextureFile(const scene::TextureJob& job);

}  // namespace

// A MakeShadow that fails is a warning: the frames after it render, and
// lookups of a shadow map that cannot be read are lit (docs/renderer.md).
TextureJobResult runTextureJob(const scene::TextureJob& job) {
    TextureJobResult r = makeTextureFile(job);
    if (r.ok || job.kind != scene::TextureJob::Kind::Shadow) return r;
    const std::string at = job.origin.prefix();
    const std::string message = r.error.compare(0, at.size(), at) == 0 ? r.error.substr(at.size()) : r.error;
    r.warnings.push_back(at + "warning: " + message + "; '" + job.output + "' is not made");
    r.error.clear();
    r.ok = true;
    return r;
}

namespace {

TextureJobResult makeTextureFile(const scene::TextureJob& job) {
    TextureJobResult r;
    const std::string at = job.origin.prefix();
    const std::string request = requestName(job.kind);
    if (job.inputs.empty() || job.output.empty()) {
        r.error = at + request + ": no input or output file";
        return r;
    }
    for (const std::string& in : job.inputs)
        if (const std::string why = scene::notAPlainFile(in, "an image file"); !why.empty()) {
            r.error = at + request + ": cannot read '" + in + "': " + why;
            return r;
        }
    OIIO::ImageBuf cube;
    if (job.kind == scene::TextureJob::Kind::CubeFaceEnvironment) {
        std::string why;
        if (job.inputs.size() != 6) why = "it needs six face images, not " + std::to_string(job.inputs.size());
        else cubeFacesToLatLong(job, cube, why);
        if (!why.empty()) {
            r.error = at + request + ": " + why;
            return r;
        }
    }

    OIIO::ImageSpec config;
    config.attribute("maketx:fileformatname", "tiff");
    config.attribute("maketx:filtername", job.filter.name);
    config.attribute("maketx:highlightcomp", 0);
    std::string wrapS = wrapName(job.sWrap), wrapT = wrapName(job.tWrap);
    OIIO::ImageBufAlgo::MakeTextureMode mode = OIIO::ImageBufAlgo::MakeTxTexture;
    if (job.kind == scene::TextureJob::Kind::LatLongEnvironment || job.kind == scene::TextureJob::Kind::CubeFaceEnvironment) {
        mode = OIIO::ImageBufAlgo::MakeTxEnvLatl;
        wrapS = "periodic";  // around the horizon
        wrapT = "clamp";     // at the poles
    } else if (job.kind == scene::TextureJob::Kind::Shadow) {
        mode = OIIO::ImageBufAlgo::MakeTxShadow;  // the zfile's depth as a float map, not filtered between texels
        wrapS = wrapT = "clamp";
    }
    config.attribute("wrapmodes", wrapS + "," + wrapT);

    const fs::path target(job.output);
    fs::path tmp = target;
    tmp.replace_filename("." + target.filename().string() + ".tmp");
    std::ostringstream log;
    const bool ok = job.kind == scene::TextureJob::Kind::CubeFaceEnvironment
                        ? OIIO::ImageBufAlgo::make_texture(mode, cube, tmp.string(), config, &log)
                        : OIIO::ImageBufAlgo::make_texture(mode, job.inputs[0], tmp.string(), config, &log);
    std::error_code ec;
    if (!ok) {
        std::string why = OIIO::geterror();
        if (why.empty()) why = log.str();
        while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
        r.error = at + request + ": cannot make '" + job.output + "' from '" + job.inputs[0] + "': " + why;
        fs::remove(tmp, ec);
        return r;
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        r.error = at + request + ": cannot write '" + job.output + "': " + ec.message();
        fs::remove(tmp, ec);
        return r;
    }
    r.ok = true;
    return r;
}

}  // namespace

}  // namespace shadetree::render

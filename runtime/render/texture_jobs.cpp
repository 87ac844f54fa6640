#include "texture_jobs.h"

#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <sstream>

namespace shadetree::render {

namespace fs = std::filesystem;

namespace {

std::string where(const scene::Origin& o) {
    return o.file.empty() ? std::string() : o.file + ":" + std::to_string(o.line) + ": ";
}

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

TextureJobResult makeTextureFile(const scene::TextureJob& job);

}  // namespace

// A MakeShadow that fails is a warning: the frames after it render, and
// lookups of a shadow map that cannot be read are lit (docs/renderer.md).
TextureJobResult runTextureJob(const scene::TextureJob& job) {
    TextureJobResult r = makeTextureFile(job);
    if (r.ok || job.kind != scene::TextureJob::Kind::Shadow) return r;
    const std::string at = where(job.origin);
    const std::string message = r.error.compare(0, at.size(), at) == 0 ? r.error.substr(at.size()) : r.error;
    r.warnings.push_back(at + "warning: " + message + "; '" + job.output + "' is not made");
    r.error.clear();
    r.ok = true;
    return r;
}

namespace {

TextureJobResult makeTextureFile(const scene::TextureJob& job) {
    TextureJobResult r;
    const std::string at = where(job.origin);
    const std::string request = requestName(job.kind);
    if (job.inputs.empty() || job.output.empty()) {
        r.error = at + request + ": no input or output file";
        return r;
    }
    for (const std::string& in : job.inputs) {
        std::error_code ec;
        if (!fs::is_regular_file(in, ec)) {
            r.error = at + request + ": cannot read '" + in + "': no such file";
            return r;
        }
    }
    if (job.kind == scene::TextureJob::Kind::CubeFaceEnvironment) {
        r.ok = true;
        r.warnings.push_back(at + "warning: " + request + " is not supported yet; '" + job.output +
                             "' is not made, and lookups of it return the fill value");
        return r;
    }

    OIIO::ImageSpec config;
    config.attribute("maketx:fileformatname", "tiff");
    config.attribute("maketx:filtername", job.filter.name);
    config.attribute("maketx:highlightcomp", 0);
    std::string wrapS = wrapName(job.sWrap), wrapT = wrapName(job.tWrap);
    OIIO::ImageBufAlgo::MakeTextureMode mode = OIIO::ImageBufAlgo::MakeTxTexture;
    if (job.kind == scene::TextureJob::Kind::LatLongEnvironment) {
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
    const bool ok = OIIO::ImageBufAlgo::make_texture(mode, job.inputs[0], tmp.string(), config, &log);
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

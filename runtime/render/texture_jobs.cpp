#include "texture_jobs.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/io/oiio_module.h"
#include "runtime/io/tiff_files.h"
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

io::MakeTextureRequest requestFor(const scene::TextureJob& job) {
    using Kind = scene::TextureJob::Kind;
    using Mode = io::MakeTextureRequest::Mode;
    io::MakeTextureRequest request;
    request.inputs = job.inputs;
    request.filter = job.filter.name;
    request.fov = job.fov;
    request.fromSRGB = job.fromSRGB;
    request.toRGBA = job.toRGBA;
    std::string wrapS = wrapName(job.sWrap), wrapT = wrapName(job.tWrap);
    if (job.kind == Kind::LatLongEnvironment || job.kind == Kind::CubeFaceEnvironment) {
        request.mode = job.kind == Kind::CubeFaceEnvironment ? Mode::CubeFaces : Mode::LatLongEnvironment;
        wrapS = "periodic";  // around the horizon
        wrapT = "clamp";     // at the poles
    } else if (job.kind == Kind::Shadow) {
        request.mode = Mode::Shadow;  // the zfile's depth as a float map, not filtered between texels
        wrapS = wrapT = "clamp";
    }
    request.wrapModes = wrapS + "," + wrapT;
    return request;
}

// The made file records what it was made from: a hash of the inputs' bytes
// and of every option of the request, in its ImageDescription. The same key
// in the file there means the request would make the same file again.
constexpr const char* kKeyPrefix = "shadetree-make-key:";

bool hashFile(XXH3_state_t* state, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::vector<char> chunk(1 << 20);
    uint64_t size = 0;
    while (in.read(chunk.data(), std::streamsize(chunk.size())) || in.gcount() > 0) {
        XXH3_128bits_update(state, chunk.data(), size_t(in.gcount()));
        size += uint64_t(in.gcount());
    }
    XXH3_128bits_update(state, &size, sizeof size);  // where one input ends and the next begins
    return !in.bad();
}

std::string requestKey(const scene::TextureJob& job, const io::MakeTextureRequest& request) {
    std::ostringstream options;
    options << "v1 " << int(request.mode) << ' ' << request.filter << ' ' << job.filter.width << ' ' << job.filter.height
            << ' ' << request.wrapModes << ' ' << request.fov << ' ' << request.inputs.size() << (request.fromSRGB ? " srgb" : "")
            << (request.toRGBA ? " rgba" : "");
    for (const scene::Value& v : job.params) {
        options << " \"" << v.name << "\"";
        for (double d : v.numbers) options << ' ' << d;
        for (const std::string& s : v.strings) options << " \"" << s << '"';
    }
    XXH3_state_t* state = XXH3_createState();
    XXH3_128bits_reset(state);
    const std::string text = options.str();
    XXH3_128bits_update(state, text.data(), text.size());
    bool read = true;
    for (const std::string& in : request.inputs) read = hashFile(state, in) && read;
    const XXH128_hash_t h = XXH3_128bits_digest(state);
    XXH3_freeState(state);
    if (!read) return {};  // making it will say what is wrong with the input
    char hex[33];
    std::snprintf(hex, sizeof hex, "%016llx%016llx", (unsigned long long)h.high64, (unsigned long long)h.low64);
    return std::string(kKeyPrefix) + hex;
}

bool alreadyMade(const std::string& output, const std::string& key) {
    if (key.empty()) return false;
    std::error_code ec;
    if (!fs::is_regular_file(output, ec)) return false;
    return io::readTiffDescription(output).find(key) != std::string::npos;
}

// The disk cache's copy of a made file, by its key.
std::string cacheName(const std::string& key) { return "textures/" + key.substr(std::strlen(kKeyPrefix)) + ".tif"; }

// Writes `bytes` to `target` through a temporary file beside it; false (and
// nothing written) when that fails.
bool writeBeside(const fs::path& target, const std::vector<char>& bytes) {
    fs::path tmp = target;
    tmp.replace_filename("." + target.filename().string() + ".cached.tmp");
    std::error_code ec;
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out.write(bytes.data(), std::streamsize(bytes.size()))) {
            out.close();
            fs::remove(tmp, ec);
            return false;
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) fs::remove(tmp, ec);
    return !ec;
}

// Puts the cache's copy of the file `key` names at `output`; false when the
// cache has none (or a copy that is not what the key says).
bool restoreFromCache(const DiskCache& cache, const std::string& key, const std::string& output) {
    if (key.empty()) return false;
    const std::vector<char> bytes = cache.loadBlob(cacheName(key));
    if (bytes.empty() || !writeBeside(output, bytes)) return false;
    if (alreadyMade(output, key)) return true;
    std::error_code ec;
    fs::remove(output, ec);  // a damaged copy: make it again
    return false;
}

void storeInCache(const DiskCache& cache, const std::string& key, const std::string& output) {
    std::ifstream in(output, std::ios::binary);
    if (key.empty() || !in) return;
    cache.storeBlob(cacheName(key), std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

TextureJobResult makeTextureFile(const scene::TextureJob& job, const DiskCache& cache);

}  // namespace

// A MakeShadow that fails is a warning: the frames after it render, and
// lookups of a shadow map that cannot be read are lit (docs/renderer.md).
TextureJobResult runTextureJob(const scene::TextureJob& job, const DiskCache& cache) {
    TextureJobResult r = makeTextureFile(job, cache);
    if (r.ok || job.kind != scene::TextureJob::Kind::Shadow) return r;
    const std::string at = job.origin.prefix();
    const std::string message = r.error.compare(0, at.size(), at) == 0 ? r.error.substr(at.size()) : r.error;
    r.warnings.push_back(at + "warning: " + message + "; '" + job.output + "' is not made");
    r.error.clear();
    r.ok = true;
    return r;
}

namespace {

TextureJobResult makeTextureFile(const scene::TextureJob& job, const DiskCache& cache) {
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
    if (job.kind == scene::TextureJob::Kind::CubeFaceEnvironment && job.inputs.size() != 6) {
        r.error = at + request + ": it needs six face images, not " + std::to_string(job.inputs.size());
        return r;
    }
    io::MakeTextureRequest make = requestFor(job);
    make.description = requestKey(job, make);
    if (alreadyMade(job.output, make.description)) {
        r.ok = true;
        r.upToDate = true;
        return r;
    }
    if (restoreFromCache(cache, make.description, job.output)) {
        r.ok = r.upToDate = r.restored = true;
        return r;
    }

    std::string why;
    const io::OiioModule* oiio = io::oiioModule(why);
    if (!oiio) {
        r.error = at + request + ": " + why;
        return r;
    }
    const fs::path target(job.output);
    fs::path tmp = target;
    tmp.replace_filename("." + target.filename().string() + ".tmp");
    make.output = tmp.string();
    std::error_code ec;
    if (!oiio->makeTexture(make, why)) {
        r.error = at + request + ": " +
                  (job.kind == scene::TextureJob::Kind::CubeFaceEnvironment && why.rfind("cannot read", 0) == 0
                       ? why
                       : "cannot make '" + job.output + "' from '" + job.inputs[0] + "': " + why);
        fs::remove(tmp, ec);
        return r;
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        r.error = at + request + ": cannot write '" + job.output + "': " + ec.message();
        fs::remove(tmp, ec);
        return r;
    }
    storeInCache(cache, make.description, job.output);
    r.ok = true;
    return r;
}

}  // namespace

}  // namespace shadetree::render

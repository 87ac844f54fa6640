// slrender: renders RenderMan RIB scenes with the deferred Vulkan renderer.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <memory>
#include <set>
#include <string>

#include "runtime/io/oiio_module.h"
#include "runtime/render/image_output.h"
#include "runtime/render/renderer.h"
#include "runtime/render/texture_jobs.h"
#include "runtime/rib/rib_reader.h"
#include "runtime/vk/device.h"

namespace {

constexpr int kExitErrors = 1;  // the scene could not be rendered
constexpr int kExitUsage = 2;   // bad command line

void printStats(const shadetree::render::RenderStats& s, int frame) {
    std::printf("frame %d: %d materials, %d lights, %zu triangles, %dx%d samples per pixel\n", frame, s.materials,
                s.lights, s.triangles, s.samplesX, s.samplesY);
    std::printf("  G-buffer: %d bytes per sample:", s.gbufferFloatsPerSample * 4);
    for (const std::string& f : s.gbufferFields) std::printf(" %s", f.c_str());
    std::printf("\n  pipelines: %d graphics, %d compute (%d made, %d kept from earlier frames)\n", s.graphicsPipelines,
                s.computePipelines, s.pipelinesMade, s.pipelinesKept);
    std::printf("  meshes: %d tessellated, %d kept from earlier frames, %d out of sight\n", s.meshesMade, s.meshesKept,
                s.meshesCulled);
    std::printf("  buffers: %d made, %d kept from the frame before\n", s.buffersMade, s.buffersKept);
    std::printf("  depth layers: %d\n", s.layers);
    std::printf("  buckets: %d of %dx%d samples\n", s.buckets, s.bucketWidth, s.bucketHeight);
    std::printf("  shading points: %zu (%zu where cells refined)\n", s.shadingPoints, s.refinedPoints);
    std::printf("  displacement: %d primitives tessellated (%zu patches", s.tessellatedPrimitives, s.tessellatedPatches);
    if (s.tessellatedVertices >= 0) std::printf(" into %lld vertices", static_cast<long long>(s.tessellatedVertices));
    std::printf("), %d bump only\n", s.bumpedPrimitives);
    if (!s.screenPasses.empty()) {
        std::printf("  screen passes:");
        for (size_t k = 0; k < s.screenPasses.size(); ++k) std::printf("%s %s", k ? "," : "", s.screenPasses[k].c_str());
        std::printf("\n");
    }
    // The shadow maps shadow() looks up, and which shader does: a light without shadow() has none.
    std::printf("  shadow maps:");
    for (size_t k = 0; k < s.shadowMaps.size(); ++k) std::printf("%s %s", k ? "," : "", s.shadowMaps[k].c_str());
    std::printf("%s\n", s.shadowMaps.empty() ? " none" : "");
    std::printf("  times (ms): compile %.1f, setup %.1f, depth %.1f, G-buffer %.1f, sharing %.1f, lighting %.1f, "
                "atmosphere %.1f, resolve %.1f, imager %.1f\n",
                s.compileMs, s.setupMs, s.depthMs, s.gbufferMs, s.sharingMs, s.lightingMs, s.atmosphereMs, s.resolveMs,
                s.imagerMs);
    std::printf("  passes (ms):");
    for (size_t k = 0; k < s.passMs.size(); ++k) std::printf("%s %s %.1f", k ? "," : "", s.passMs[k].first.c_str(), s.passMs[k].second);
    std::printf("%s\n", s.passMs.empty() ? " none" : "");
    if (s.gpuTimestamps)
        std::printf("  pass times: GPU timestamps; submitting and waiting took %.1f ms more\n", s.submitMs);
    else
        std::printf("  pass times: the wall clock around each submission (the device has no timestamps)\n");
}

// The command line's size and quality for the frames that write the final
// images; the frames that write depth alone (shadow maps) keep the RIB's.
struct FinalImageOverrides {
    std::optional<int> width, height;
    std::vector<int> pixelSamples;  // empty, or X and Y
    std::optional<double> shadingRate;
};

// --width/--height as if they were the frame's Format request. The screen
// window derives from the new frame aspect (RISpec 3.2: the longer side
// spans -aspect..aspect) unless the RIB gives FrameAspectRatio or
// ScreenWindow, so a wider image shows more of the scene to the sides. One of
// the two alone keeps the RIB's aspect: the other side follows.
void overrideFormat(shadetree::scene::Frame& frame, const FinalImageOverrides& o, std::vector<std::string>& warnings) {
    shadetree::scene::Camera& cam = frame.camera;
    const double ribAspect = double(cam.xResolution) / double(cam.yResolution);
    const int w = o.width.value_or(std::max(1, int(std::lround(*o.height * ribAspect))));
    const int h = o.height.value_or(std::max(1, int(std::lround(*o.width / ribAspect))));
    cam.xResolution = w;
    cam.yResolution = h;
    // A framing the RIB fixed stays as it is, squeezed into an image of another aspect.
    std::optional<double> fixedAspect = cam.frameAspectRatio;
    if (!fixedAspect && cam.screenWindow) {
        const auto& sw = *cam.screenWindow;
        fixedAspect = std::abs((sw[1] - sw[0]) / (sw[3] - sw[2]));
    }
    const double newAspect = double(w) * cam.pixelAspectRatio / double(h);
    if (fixedAspect && std::abs(*fixedAspect / newAspect - 1.0) > 0.01) {
        char text[256];
        std::snprintf(text, sizeof text,
                      "%s--width/--height %dx%d (frame aspect %.3g) keep the RIB's %s (frame aspect %.3g): the image is "
                      "stretched",
                      frame.origin.prefix().c_str(), w, h, newAspect,
                      cam.frameAspectRatio ? "FrameAspectRatio" : "ScreenWindow", *fixedAspect);
        warnings.push_back(text);
    }
}

// Every primitive's ShadingRate: one new Attributes per distinct old one, so
// primitives that shared their attributes still do.
void overrideShadingRate(shadetree::scene::Frame& frame, double rate) {
    using shadetree::scene::Attributes;
    std::map<const Attributes*, std::shared_ptr<const Attributes>> replaced;
    for (shadetree::scene::Primitive& prim : frame.primitives) {
        std::shared_ptr<const Attributes>& copy = replaced[prim.attributes.get()];
        if (!copy) {
            auto changed = std::make_shared<Attributes>(prim.attributes ? *prim.attributes : Attributes{});
            changed->shadingRate = rate;
            copy = std::move(changed);
        }
        prim.attributes = copy;
    }
}

void applyOverrides(shadetree::scene::Frame& frame, const FinalImageOverrides& o, std::vector<std::string>& warnings) {
    if (shadetree::scene::writesDepthOnly(frame)) return;
    if (o.width || o.height) overrideFormat(frame, o, warnings);
    if (o.pixelSamples.size() == 2) {
        frame.camera.pixelSamplesX = o.pixelSamples[0];
        frame.camera.pixelSamplesY = o.pixelSamples[1];
    }
    if (o.shadingRate) overrideShadingRate(frame, *o.shadingRate);
}

// ShadingRate is an area in pixels: finite and above 0.
const CLI::Validator kPositiveFinite(
    [](const std::string& text) {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !(v > 0) || !std::isfinite(v))
            return "'" + text + "' is not a finite number above 0";
        return std::string();
    },
    "RATE>0");

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"slrender: renders RenderMan RIB scenes on Vulkan"};
    std::string input, output;
    FinalImageOverrides overrides;
    std::optional<uint32_t> deviceIndex;
    bool stats = false;
    std::vector<std::string> includes;
    app.add_option("scene", input, "the RIB file (ASCII, optionally gzip-compressed)")->required();
    app.add_option("-o", output, "write the last frame's first display to this file instead");
    app.add_option("--width", overrides.width, "final images' width (overrides Format; alone, the height follows)")
        ->check(CLI::Range(1, 16384));
    app.add_option("--height", overrides.height, "final images' height (overrides Format; alone, the width follows)")
        ->check(CLI::Range(1, 16384));
    app.add_option("--pixel-samples", overrides.pixelSamples, "final images' PixelSamples X Y (overrides the RIB's)")
        ->expected(2)
        ->check(CLI::Range(1, 16));
    app.add_option("--shading-rate", overrides.shadingRate, "every primitive's ShadingRate in the final images")
        ->check(kPositiveFinite);
    app.add_option("--device", deviceIndex, "Vulkan device index (default: a discrete GPU, else lavapipe)");
    app.add_flag("--stats", stats, "print pass times, G-buffer bytes per sample and pipeline counts");
    app.add_option("-I", includes, "a folder for shaders' #include")->allow_extra_args(false);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? 0 : kExitUsage;
    }

    shadetree::rib::RibResult rib = shadetree::rib::readRibFile(input);
    for (const auto& m : rib.messages) std::cerr << m.str() << "\n";
    if (!rib.ok) return kExitErrors;
    std::vector<std::string> overrideWarnings;
    for (shadetree::scene::Step& step : rib.scene.steps)
        if (step.frame) applyOverrides(*step.frame, overrides, overrideWarnings);
    for (const std::string& w : overrideWarnings) std::cerr << "warning: " << w << "\n";
    if (rib.scene.steps.empty()) {
        std::cerr << "slrender: error: " << input << ": nothing to render: no frame (WorldBegin ... WorldEnd) and no texture request\n";
        return kExitErrors;
    }

    int lastFrame = -1;
    for (size_t i = 0; i < rib.scene.steps.size(); ++i)
        if (rib.scene.steps[i].frame) lastFrame = int(i);
    // The files a frame writes: its displays, the last frame's first one going to
    // -o when given (or an rgba display of -o when that frame has none).
    struct Output {
        shadetree::scene::Display display;
        std::string path;  // overrides display.name when not empty
    };
    auto outputsOf = [&](size_t i) {
        const shadetree::scene::Frame& frame = *rib.scene.steps[i].frame;
        std::vector<Output> outputs;
        for (size_t d = 0; d < frame.displays.size(); ++d)
            outputs.push_back({frame.displays[d], int(i) == lastFrame && d == 0 ? output : std::string()});
        if (frame.displays.empty() && int(i) == lastFrame && !output.empty()) {
            shadetree::scene::Display display;
            display.name = output;
            display.mode = "rgba";
            outputs.push_back({display, std::string()});
        }
        return outputs;
    };
    // A file that cannot be written is an error before any frame renders, and
    // a display written other than it asks is said before too.
    for (size_t i = 0; i < rib.scene.steps.size(); ++i)
        if (rib.scene.steps[i].frame)
            for (const Output& o : outputsOf(i)) {
                if (std::string why; !shadetree::render::checkDisplay(o.display, o.path, why)) {
                    std::cerr << "slrender: error: " << why << "\n";
                    return kExitErrors;
                }
                if (std::string w = shadetree::render::displayWarning(o.display, o.path); !w.empty()) std::cerr << w << "\n";
            }

    shadetree::vk::DeviceOptions deviceOptions;
    deviceOptions.physicalDeviceIndex = deviceIndex;
    shadetree::vk::Device device;
    std::string error;
    if (!shadetree::vk::createDevice(deviceOptions, device, error)) {
        std::cerr << "slrender: error: " << error << "\n";
        return kExitErrors;
    }
    if (stats) {
        const VkPhysicalDeviceProperties& p = device.properties;
        std::printf("device: %s (Vulkan %u.%u.%u)\n", p.deviceName, VK_API_VERSION_MAJOR(p.apiVersion),
                    VK_API_VERSION_MINOR(p.apiVersion), VK_API_VERSION_PATCH(p.apiVersion));
    }
    shadetree::render::RenderOptions options;
    options.includeDirs = includes;
    options.projectShaderDir = SHADETREE_SHADER_DIR;
    // One renderer for every frame: shaders compile once, and it is gone before the device.
    auto renderer = std::make_unique<shadetree::render::Renderer>(device, options);

    const shadetree::render::DiskCache textureCache;  // made textures, by their inputs and options
    int status = 0;
    for (size_t i = 0; i < rib.scene.steps.size() && status == 0; ++i) {
        const shadetree::scene::Step& step = rib.scene.steps[i];
        if (step.textureJob) {
            // Texture making runs in scene order: a later frame may read what it makes.
            shadetree::render::TextureJobResult t = shadetree::render::runTextureJob(*step.textureJob, textureCache);
            for (const std::string& w : t.warnings) std::cerr << w << "\n";
            if (stats && t.upToDate)
                std::printf("%s'%s' is up to date (made from the same inputs and options%s)\n",
                            step.textureJob->origin.prefix().c_str(), step.textureJob->output.c_str(),
                            t.restored ? ", copied from the cache" : "");
            if (!t.ok) {
                std::cerr << "slrender: error: " << t.error << "\n";
                status = kExitErrors;
            }
            continue;
        }
        const shadetree::scene::Frame& frame = *step.frame;
        shadetree::render::FrameResult r = renderer->render(frame, rib.scene.baseDir);
        std::set<std::string> said;  // a warning about a shared thing (a shader, a texture) once
        for (const std::string& w : r.warnings)
            if (said.insert(w).second) std::cerr << "warning: " << w << "\n";
        if (!r.ok) {
            std::cerr << "slrender: error: " << r.error << "\n";
            status = kExitErrors;
            break;
        }
        if (stats) printStats(r.stats, frame.number);
        // A display of an output variable takes the frame rendered again with that value
        // for the colour (once per variable and pixel filter: a DisplayChannel may have its own).
        std::map<std::string, shadetree::render::FrameResult> variables;
        for (const Output& o : outputsOf(i)) {
            const std::string variable = shadetree::render::outputVariableOf(o.display);
            const shadetree::render::FrameResult* image = &r;
            const shadetree::scene::Camera camera = shadetree::render::displayCamera(frame.camera, o.display);
            if (!variable.empty()) {
                const shadetree::scene::PixelFilter& f = camera.filter;
                const std::string key = variable + " " + f.name + " " + std::to_string(f.width) + " " + std::to_string(f.height);
                auto it = variables.find(key);
                if (it == variables.end()) {
                    // A filter of the channel's own: the frame again with it (a copy only then).
                    std::optional<shadetree::scene::Frame> filtered;
                    if (o.display.channel.filter || o.display.channel.filterWidth) {
                        filtered = frame;
                        filtered->camera.filter = f;
                    }
                    it = variables.emplace(key, renderer->render(filtered ? *filtered : frame, rib.scene.baseDir, variable)).first;
                    for (const std::string& w : it->second.warnings)
                        if (said.insert(w).second) std::cerr << "warning: " << w << "\n";
                    if (!it->second.outputVariableKnown)
                        std::cerr << "warning: " << o.display.origin.prefix() << "the output variable '" << variable
                                  << "' is no global and no output parameter of a surface shader of the frame: "
                                     "its image is 0\n";
                    if (stats && it->second.ok) printStats(it->second.stats, frame.number);
                }
                image = &it->second;
                if (!image->ok) {
                    std::cerr << "slrender: error: " << image->error << "\n";
                    status = kExitErrors;
                    continue;
                }
            }
            if (!shadetree::render::writeDisplay(image->image, o.display, camera, o.path, error)) {
                std::cerr << "slrender: error: " << error << "\n";
                status = kExitErrors;
            }
        }
    }
    // Whether a request needed OpenImageIO (making a texture, reading a format other than TIFF).
    if (stats) std::printf("OpenImageIO: %s\n", shadetree::io::oiioModuleLoaded() ? "loaded" : "not loaded");
    renderer.reset();
    std::vector<std::string> messages;
    shadetree::vk::destroyDevice(device, &messages);
    for (const std::string& m : messages) std::cerr << "slrender: validation: " << m << "\n";
    if (!messages.empty() && shadetree::vk::validationRequestedByEnvironment()) status = kExitErrors;
    return status;
}

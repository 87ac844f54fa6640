// slrender: renders RenderMan RIB scenes with the deferred Vulkan renderer.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <memory>
#include <string>

#include "runtime/gltf/scene_files.h"
#include "runtime/io/oiio_module.h"
#include "runtime/render/renderer.h"
#include "runtime/render/scene_steps.h"
#include "runtime/rib/rib_reader.h"
#include "runtime/vk/device.h"

namespace {

constexpr int kExitErrors = 1;  // the scene could not be rendered
constexpr int kExitUsage = 2;   // bad command line

void printStats(const shadetree::render::RenderStats& s, int frame) {
    std::printf("frame %d: %d materials, %d lights, %zu triangles, %dx%d samples per pixel\n", frame, s.materials,
                s.lights, s.triangles, s.samplesX, s.samplesY);
    std::printf("  G-buffer: %d bytes per sample (%d used):", s.gbufferFloatsPerSample * 4, s.gbufferUsedFloatsPerSample * 4);
    for (const std::string& f : s.gbufferFields) std::printf(" %s", f.c_str());
    std::printf("\n  G-buffer of every global: %d bytes per sample", s.everyGlobalFloatsPerSample * 4);
    std::printf("\n  pipelines: %d graphics, %d compute (%d made, %d kept from earlier frames)\n", s.graphicsPipelines,
                s.computePipelines, s.pipelinesMade, s.pipelinesKept);
    std::printf("  meshes: %d tessellated, %d kept from earlier frames, %d out of sight\n", s.meshesMade, s.meshesKept,
                s.meshesCulled);
    std::printf("  buffers: %d made, %d kept from the frame before\n", s.buffersMade, s.buffersKept);
    std::printf("  textures: %d made, %d kept from the frame before\n", s.texturesMade, s.texturesKept);
    if (s.relit) std::printf("  relit: the previous frame's G-buffer, surfaces and shading points, lit again\n");
    std::printf("  depth layers: %d\n", s.layers);
    std::printf("  buckets: %d of %dx%d samples (%d with transparent layers, %d drawn without a depth pre-pass)\n", s.buckets,
                s.bucketWidth, s.bucketHeight, s.layeredBuckets, s.onePassBuckets);
    std::printf("  shading points: %zu (%zu where cells refined)\n", s.shadingPoints, s.refinedPoints);
    std::printf("  elect: %zu of %zu samples (where the draws reach)\n", s.electSamples, s.electOf);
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
    std::printf("  frame: %.1f ms (the renderer's whole work for it)\n", s.frameMs);
    if (s.gpuTimestamps)
        std::printf("  pass times: GPU timestamps; submitting and waiting took %.1f ms more\n", s.submitMs);
    else
        std::printf("  pass times: the wall clock around each submission (the device has no timestamps)\n");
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
    shadetree::render::FinalImageOverrides overrides;
    std::optional<uint32_t> deviceIndex;
    bool stats = false;
    std::vector<std::string> includes;
    app.add_option("scene", input, "the RIB file (ASCII, optionally gzip-compressed), or a glTF 2.0 model (.gltf, .glb)")->required();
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
    app.add_option("--bucket-size", overrides.bucketSize, "the buckets' pixels across and down (overrides Option \"limits\" \"bucketsize\")")
        ->expected(2)
        ->check(CLI::Range(1, 16384));
    app.add_option("--shadow-map-size", overrides.shadowMapSize,
                   "the shadow maps' frames (those writing depth alone): the longer side in pixels, the aspect kept")
        ->check(CLI::Range(1, 16384));
    app.add_option("--shadow-samples", overrides.shadowSamples, "every shadow() lookup's \"samples\" (the shaders' own otherwise)")
        ->check(CLI::Range(1, 256));
    app.add_option("--tessellation-error", overrides.tessellationError,
                   "pixels the mesh of a surface may lie from it (default 0.2; a displaced one half by its dice, half by its tessellation)")
        ->check(kPositiveFinite);
    app.add_option("--gbuffer-precision", overrides.gbufferPrecision,
                   "32, or 16: normals and colours as 16-bit floats in the G-buffer (default 32)")
        ->check(CLI::IsMember({16, 32}));
    app.add_flag("--uniform-dice", overrides.uniformDice,
                 "dice undisplaced surfaces into micropolygons of the shading rate, as Reyes does, not by geometric error");
    std::string quality;
    app.add_option("--quality", quality, "a preset of PixelSamples, ShadingRate and tessellation error for the final images (docs/speed_accuracy.md)")
        ->check(CLI::IsMember(shadetree::render::qualityPresetNames()));
    app.add_option("--device", deviceIndex, "Vulkan device index (default: a discrete GPU, else lavapipe)");
    app.add_flag("--stats", stats, "print pass times, G-buffer bytes per sample and pipeline counts");
    app.add_option("-I", includes, "a folder for shaders' #include")->allow_extra_args(false);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? 0 : kExitUsage;
    }

    // A preset stands where --pixel-samples and --shading-rate do not.
    if (!quality.empty()) {
        shadetree::render::FinalImageOverrides preset;
        shadetree::render::qualityPreset(quality, preset);
        if (overrides.pixelSamples.empty()) overrides.pixelSamples = preset.pixelSamples;
        if (!overrides.shadingRate) overrides.shadingRate = preset.shadingRate;
        if (!overrides.tessellationError) overrides.tessellationError = preset.tessellationError;
    }
    shadetree::rib::RibResult rib = shadetree::gltf::readSceneFile(input);
    for (const auto& m : rib.messages) std::cerr << m.str() << "\n";
    if (!rib.ok) return kExitErrors;
    std::vector<std::string> overrideWarnings;
    for (shadetree::scene::Step& step : rib.scene.steps)
        if (step.frame) shadetree::render::applyOverrides(*step.frame, overrides, overrideWarnings);
    for (const std::string& w : overrideWarnings) std::cerr << shadetree::render::warningLine(w) << "\n";
    if (rib.scene.steps.empty()) {
        std::cerr << "slrender: error: " << input << ": nothing to render: no frame (WorldBegin ... WorldEnd) and no texture request\n";
        return kExitErrors;
    }
    // A file that cannot be written is an error before any frame renders, and
    // a display written other than it asks is said before too.
    std::vector<std::string> displayWarnings;
    std::string error;
    if (!shadetree::render::checkFrameOutputs(rib.scene, output, displayWarnings, error)) {
        std::cerr << "slrender: error: " << error << "\n";
        return kExitErrors;
    }
    for (const std::string& w : displayWarnings) std::cerr << w << "\n";

    shadetree::vk::DeviceOptions deviceOptions;
    deviceOptions.physicalDeviceIndex = deviceIndex;
    shadetree::vk::Device device;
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
    shadetree::render::StepReport report;
    report.warning = [](const std::string& w) { std::cerr << w << "\n"; };
    if (stats) {
        report.stats = printStats;
        report.upToDate = [](const shadetree::scene::TextureJob& job, bool restored) {
            std::printf("%s'%s' is up to date (made from the same inputs and options%s)\n", job.origin.prefix().c_str(),
                        job.output.c_str(), restored ? ", copied from the cache" : "");
        };
    }
    int status = 0;
    for (size_t i = 0; i < rib.scene.steps.size() && status == 0; ++i) {
        const auto outputs = rib.scene.steps[i].frame ? shadetree::render::frameOutputs(rib.scene, i, output)
                                                      : std::vector<shadetree::render::FrameOutput>{};
        if (!shadetree::render::runStep(*renderer, textureCache, rib.scene, i, outputs, report, error)) {
            std::cerr << "slrender: error: " << error << "\n";
            status = kExitErrors;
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

// The deferred renderer: one scene::Frame to an image (docs/renderer.md).
//
//   depth pre-pass -> G-buffer pass (per surface shader: derivative sites,
//   the globals its lighting reads) -> per-sample pixel lists -> lighting
//   pass (per surface shader, over its samples only, with the scene's light
//   shaders linked in) -> atmosphere screen pass (per object's volume
//   shader, over the lit samples) -> reconstruction filter -> imager screen
//   pass -> exposure, quantize.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/scene/scene.h"
#include "runtime/vk/device.h"

namespace shadetree::render {

// The renderer's own knobs a frame carries as RIB options (Option "shadetree" "int shadowsamples" [4],
// or slrender's flags, scene_steps.h): the user options' names, "category:name" as the RIB reader
// stores them. Each one absent: the renderer's default.
inline constexpr const char* kOptionShadowSamples = "shadetree:shadowsamples";  // every shadow() lookup's "samples"
inline constexpr const char* kOptionTessellationError = "shadetree:tessellationerror";  // pixels (geometry::Dicing)
inline constexpr const char* kOptionGBufferPrecision = "shadetree:gbufferprecision";  // 32, or 16 where a field allows
// 1: undisplaced surfaces diced as Reyes dices, into micropolygons of the shading rate, not by
// geometric error (a comparison of what the error rule saves).
inline constexpr const char* kOptionUniformDice = "shadetree:uniformdice";
// 1: every bucket's opaque layer gets a depth pre-pass, even where one pass would draw the same
// (docs/renderer.md, "Passes").
inline constexpr const char* kOptionDepthPrepass = "shadetree:depthprepass";

struct RenderOptions {
    std::vector<std::string> includeDirs;   // -I for shaders' #include
    std::string projectShaderDir;           // the project's shaders/, searched after the scene's path
};

struct RenderStats {
    // sharing: the sample passes that pick, list and spread the shading points; resolve: compositing and the filter.
    double compileMs = 0, setupMs = 0, depthMs = 0, gbufferMs = 0, sharingMs = 0, lightingMs = 0, atmosphereMs = 0,
           resolveMs = 0, imagerMs = 0;
    // The pass times above are the GPU's, from timestamp queries (else the wall time around each
    // submission); submitMs: what submitting and waiting added to them.
    bool gpuTimestamps = false;
    double submitMs = 0;
    double frameMs = 0;  // the whole of render(), wall clock
    // Each pass's own time (the groups above, split: elect, scatter, contrast, ...), in the order they first ran.
    std::vector<std::pair<std::string, double>> passMs;
    int gbufferFloatsPerSample = 0;      // its stride (whole vec4s)
    int gbufferUsedFloatsPerSample = 0;  // the words its fields take
    int everyGlobalFloatsPerSample = 0;  // a G-buffer of every storable global (render_stages.h)
    std::vector<std::string> gbufferFields;  // what the G-buffer holds
    int graphicsPipelines = 0, computePipelines = 0;
    int pipelinesMade = 0;  // distinct pipelines made for this frame
    int pipelinesKept = 0;  // and those kept from earlier frames
    int meshesMade = 0, meshesKept = 0, meshesCulled = 0;  // culled: out of sight, not diced
    int meshesMoved = 0;  // a preview's meshes of an earlier camera, carried into this one's space
    int buffersMade = 0, buffersKept = 0;  // GPU buffers made for this frame, and kept from the previous one
    int texturesMade = 0, texturesKept = 0;  // sampled images uploaded for this frame, and kept from the previous one
    int samplesX = 0, samplesY = 0;          // the sample grid
    size_t triangles = 0;
    int tessellatedPrimitives = 0;  // true displacement: through the tessellation stages
    size_t tessellatedPatches = 0;  // their triangles before tessellation
    int64_t tessellatedVertices = -1;  // the vertices the tessellation stages made of them (-1: not counted)
    int bumpedPrimitives = 0;       // displacement that bends N only: no tessellation
    int materials = 0, lights = 0;
    bool relit = false;  // the previous frame's G-buffer lit again (only lights or lighting changed)
    int layers = 0;  // depth layers drawn: 1 (opaque) plus the peeled transparent ones (the most of any bucket)
    int buckets = 0, bucketWidth = 0, bucketHeight = 0;  // how many, and each one's sample grid
    int layeredBuckets = 0;  // of them, those a transparent surface reaches (the rest draw one layer)
    int onePassBuckets = 0;  // of them, those whose depth and records are drawn in one pass, without a pre-pass
    size_t shadingPoints = 0;  // samples the lighting pass shaded (the rest share their shading)
    size_t refinedPoints = 0;  // of them, those where cells refined (the shading changes fast there)
    // The samples elect looked at (the rectangles the layers' draws reach), of the buckets' samples in those layers.
    size_t electSamples = 0, electOf = 0;
    std::vector<std::string> screenPasses;  // "atmosphere 'fog'", "imager 'background'"
    std::vector<std::string> shadowMaps;     // what shadow() looks up: "spot.shad (light 'shadowspot')"
};

// A rendered image: premultiplied RGBA per pixel, top row first, and the
// camera-space depth of the nearest surface per pixel (infinity where none).
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgba;
    std::vector<float> z;
};

struct FrameResult {
    bool ok = false;
    std::string error;                  // "file:line: message" where the scene gives a place
    std::vector<std::string> warnings;
    Image image;                        // before exposure and quantization
    bool outputVariableKnown = true;    // render()'s output variable is a global or some surface's output
    RenderStats stats;
};

// What the caller knows of a frame beyond the scene: the viewer's moving previews may take
// meshes diced for an earlier camera (MeshCache::tessellate says when).
struct FrameHints {
    bool preview = false;
    // Lights may be switched off between frames (the viewer): the lighting stages test Illuminate
    // even where every light is on, so that a switch relights with the stages it has.
    bool lightSwitches = false;
    // The output variables the frame is also rendered for (its displays'): the globals among them
    // are stored in the G-buffer of every render of it, so that those renders light one kept
    // G-buffer again instead of drawing it each (docs/renderer.md, "Output variables").
    std::vector<std::string> outputVariables;
};

struct RendererState;
struct ShaderAttempt;
class ShaderLibrary;

// Live editing: a shader the renderer compiled whose files (the .sl or one it includes) changed
// on disk since, and the library (of its frame's shader search path) that holds it.
struct ShaderEdit {
    std::string name;
    ShaderLibrary* library = nullptr;
};

// A shader's parameter as the viewer's panel shows it: its declared type and its default
// (where the default is a constant expression; a computed one has `hasDefault` false).
struct ShaderParameter {
    std::string name;
    scene::ValueType type = scene::ValueType::Float;
    int arrayLength = -1;  // -1: not an array
    bool isUniform = true, isOutput = false;
    bool hasDefault = false;
    std::vector<double> defaultNumbers;
    std::vector<std::string> defaultStrings;
};

// Renders frames on one device, keeping what frames share: the compiled
// shaders (per shader search path), and the SPIR-V and pipeline caches on
// disk (written back when it is destroyed). One renders every frame of a RIB;
// the viewer re-renders from one.
class Renderer {
public:
    Renderer(const vk::Device& device, RenderOptions options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // `baseDir`: the RIB's folder, where relative names also resolve. With an
    // `outputVariable` (an arbitrary output variable, Display "+n.exr" "exr" "N"): a global
    // of the surfaces (N, P, s, Cs, Oi, ...) or a surface's output parameter, the frame's
    // image holds that value where it would hold the colour: each shading point's value
    // times its opacity, shared, composited and filtered as the colour is. A surface
    // without it gives 0 there.
    FrameResult render(const scene::Frame& frame, const std::string& baseDir, const std::string& outputVariable = "",
                       const FrameHints& hints = {});
    // The parameters of shader `name` as `frame` finds it (its search path, then the project's
    // shaders), compiled once as render() compiles it; false with `error` when it is not found.
    bool shaderParameters(const scene::Frame& frame, const std::string& baseDir, const std::string& name,
                          std::vector<ShaderParameter>& parameters, std::string& error);

    // Live editing. changedShaders() looks at the files' times and sizes (`saving`: a change is
    // too recent to be read yet, ShaderLibrary::changed); compileShader() reads only the
    // files, so another thread may run it while this one renders; installShader() puts a shader
    // that compiled in place of its old self (the next render() uses it) and returns "", or
    // returns the diagnostics of one that did not, whose old self stays in use. Either way the
    // shader is compiled again only once its files change again.
    std::vector<ShaderEdit> changedShaders(bool& saving);
    std::shared_ptr<ShaderAttempt> compileShader(const ShaderEdit& edit) const;
    std::string installShader(const ShaderEdit& edit, std::shared_ptr<ShaderAttempt> attempt);

private:
    std::unique_ptr<RendererState> state_;
};

}  // namespace shadetree::render

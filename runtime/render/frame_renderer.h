// The renderer's inside (not a public header): what a Renderer keeps across
// frames, and FrameRenderer, which renders one frame in phases along the
// pipeline (docs/renderer.md):
//
//   plan      the sample grid, the shaders the frame uses, the G-buffer layout
//             (renderer.cpp)
//   bind      parameters, spaces, string and light tables, textures
//             (frame_binding.cpp)
//   stages    the GLSL of every stage, to SPIR-V (renderer.cpp)
//   geometry  tessellation into meshes and their draws, the bucket plan
//             (frame_geometry.cpp)
//   GPU       buffers, images, pipelines, descriptor sets; then per bucket
//             the passes (frame_passes.cpp)
#pragma once

#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "compiler/bindtime.h"
#include "compiler/glsl_abi.h"
#include "compiler/spirv.h"
#include "runtime/geometry/mesh.h"
#include "runtime/render/buckets.h"
#include "runtime/render/buffer_pool.h"
#include "runtime/render/camera.h"
#include "runtime/render/disk_cache.h"
#include "runtime/render/mesh_cache.h"
#include "runtime/render/pipeline_store.h"
#include "runtime/render/pixel_filter.h"
#include "runtime/render/render_stages.h"
#include "runtime/render/renderer.h"
#include "runtime/render/sample_passes.h"
#include "runtime/render/shader_library.h"
#include "runtime/render/texture_files.h"
#include "runtime/vk/pipelines.h"
#include "runtime/vk/resources.h"

namespace shadetree::render {

using Clock = std::chrono::steady_clock;
inline double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Samples per pixel per direction at most (the sample grid's size stays within what a device holds).
constexpr int kMaxPixelSamples = 16;
// Transparent surfaces behind each other that a sample composites (depth peeling).
constexpr int kMaxTransparentLayers = 8;
// A bucket whose draws' bounds cover it at most this many times over is drawn without a depth
// pre-pass (FrameRenderer::drawsInOnePass): the bounds are rectangles, so a surface's own cover is
// less; records written and then hidden cost less there than rasterising everything twice.
constexpr double kOnePassOverdraw = 2.0;
// Tessellated patches per chunk: a displaced mesh's chunks are culled against each bucket by
// their bounds, so small chunks keep every bucket from tessellating what misses it.
constexpr int kPatchesPerChunk = 16;
// Tessellated patches per draw: lavapipe silently drops the patches of a draw beyond its budget
// of generated vertices (seen at 512 patches of level 16, the highest level the control stage
// sets; 256 drew whole). Consecutive chunks that reach a bucket are drawn as one draw up to this:
// each draw of patches costs lavapipe about a quarter of a millisecond of setup.
constexpr int kPatchesPerDraw = 128;
// Triangles per chunk: a mesh's chunks are culled against each bucket by their bounds, and the
// consecutive chunks a bucket draws are one draw (at 1920x1080 and 8x8 samples, quadrics' depth
// and G-buffer passes took 327 + 1004 ms in chunks of 4096, 292 + 931 in chunks of 1024).
constexpr int kTrianglesPerChunk = 1024;
// What a bucket's per-sample buffers may take together (docs/renderer.md, "Buckets").
constexpr size_t kBucketBudgetBytes = size_t(256) << 20;
// The most passes a submission times (the GPU timer's marks, less one).
constexpr uint32_t kMaxPassesPerSubmission = 16;

// What a Renderer keeps across frames.
struct RendererState {
    const vk::Device& device;
    RenderOptions options;
    DiskCache cache;  // from the environment
    std::string pipelineCacheName;
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;  // null when the driver has none
    std::vector<char> pipelineCacheRead;  // what the disk cache held: written back only if it changed
    std::map<std::vector<std::string>, std::unique_ptr<ShaderLibrary>> libraries;  // by search path
    std::set<const CompiledShader*> shadersWarned;  // whose compiler warnings were said
    // Texture files read, by path, read again only when the file changes (its time or size): a
    // frame again (the viewer's) reads none. `id` tells a frame's key one read from another.
    struct ReadTexture {
        std::filesystem::file_time_type written;
        uintmax_t size = 0;
        uint64_t id = 0;
        std::shared_ptr<const TextureFile> file;
    };
    std::map<std::string, ReadTexture> textureFiles;
    uint64_t texturesRead = 0;
    // The last frame's textures as sampled images, by ReadTexture::id (a changed file has a new
    // one): a frame makes only those the frame before did not have (FrameRenderer::createImages).
    std::map<uint64_t, vk::SampledImage> sampledImages;
    // The modules emitted of each compiled shader, by mode and prefix: emitted once per shader.
    std::map<std::tuple<const CompiledShader*, sl::EmitMode, std::string>, sl::EmittedShader> modules;
    std::unique_ptr<PipelineStore> pipelines;
    std::unique_ptr<BufferPool> buffers;
    MeshCache meshes;
    vk::GpuTimer gpuTimer;  // times each submission of the passes (no pool: the device has no timestamps)
    vk::DrawCounter peeledSamples;  // a peeled layer's depth pass: does the layer hold anything? (no pool: draw it)
    vk::DrawCounter tessellatedVertices;  // the opaque layer's depth pass: what displacement made (no pool: not counted)
    // The G-buffer of the last frame drawn in one bucket without transparent layers, and a key of
    // everything its depth, G-buffer and elect passes read: a frame with the same key (a light or
    // the lighting alone changed) lights it again instead of drawing it (docs/renderer.md, "Relighting").
    struct KeptGBuffer {
        std::string key;  // empty: none kept
        vk::Buffer gbuffer, surface, points;
        vk::Buffer lists;             // round 0's pixel lists (its first points): scatter's, kept as they are
        std::vector<int32_t> counts;  // the counts buffer as elect left it
    } kept;

    RendererState(const vk::Device& d, RenderOptions o) : device(d), options(std::move(o)) {
        pipelineCacheName = "pipelines-" + std::to_string(device.properties.vendorID) + "-" +
                            std::to_string(device.properties.deviceID) + "-" +
                            std::to_string(device.properties.driverVersion) + ".bin";
        pipelineCacheRead = cache.loadBlob(pipelineCacheName);
        VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
        info.initialDataSize = pipelineCacheRead.size();
        info.pInitialData = pipelineCacheRead.empty() ? nullptr : pipelineCacheRead.data();
        if (vkCreatePipelineCache(device.device, &info, nullptr, &pipelineCache) != VK_SUCCESS) {
            info.initialDataSize = 0;  // data the driver refuses: start empty
            info.pInitialData = nullptr;
            if (vkCreatePipelineCache(device.device, &info, nullptr, &pipelineCache) != VK_SUCCESS) pipelineCache = VK_NULL_HANDLE;
        }
        pipelines = std::make_unique<PipelineStore>(device, pipelineCache);
        buffers = std::make_unique<BufferPool>(device);
        std::string ignored;  // without a query pool the passes are timed by the wall clock
        vk::createGpuTimer(device, kMaxPassesPerSubmission + 1, gpuTimer, ignored);
        vk::createDrawCounter(device, vk::DrawCount::Samples, peeledSamples, ignored);
        vk::createDrawCounter(device, vk::DrawCount::TessellatedVertices, tessellatedVertices, ignored);
    }
    ~RendererState() {
        pipelines.reset();
        buffers.reset();
        vk::destroyGpuTimer(device, gpuTimer);
        vk::destroyDrawCounter(device, peeledSamples);
        vk::destroyDrawCounter(device, tessellatedVertices);
        for (vk::Buffer* b : {&kept.gbuffer, &kept.surface, &kept.points, &kept.lists}) vk::destroyBuffer(device, *b);
        for (auto& [id, image] : sampledImages) vk::destroySampledImage(device, image);
        if (!pipelineCache) return;
        size_t size = 0;
        if (vkGetPipelineCacheData(device.device, pipelineCache, &size, nullptr) == VK_SUCCESS && size) {
            std::vector<char> blob(size);
            if (vkGetPipelineCacheData(device.device, pipelineCache, &size, blob.data()) == VK_SUCCESS) {
                blob.resize(size);
                if (blob != pipelineCacheRead) cache.storeBlob(pipelineCacheName, blob);
            }
        }
        vkDestroyPipelineCache(device.device, pipelineCache, nullptr);
    }
    const sl::EmittedShader& module(const CompiledShader& shader, sl::EmitMode mode, const std::string& prefix = "") {
        auto [it, made] = modules.try_emplace({&shader, mode, prefix});
        if (made) it->second = emitModule(shader, mode, prefix);
        return it->second;
    }
    // The texture file at `path`, from textureFiles when it has not changed; null with `error`.
    const ReadTexture* texture(const std::string& path, std::string& error) {
        std::error_code ec;
        const std::filesystem::file_time_type written = std::filesystem::last_write_time(path, ec);
        const uintmax_t size = ec ? 0 : std::filesystem::file_size(path, ec);
        auto it = textureFiles.find(path);
        if (!ec && it != textureFiles.end() && it->second.written == written && it->second.size == size) return &it->second;
        auto file = std::make_shared<TextureFile>();
        if (!readTextureFile(path, *file, error)) return nullptr;
        ReadTexture& r = textureFiles[path];
        r = {written, size, ++texturesRead, std::move(file)};
        return &r;
    }
    ShaderLibrary& library(const std::vector<std::string>& searchPath) {
        std::unique_ptr<ShaderLibrary>& l = libraries[searchPath];
        if (!l) l = std::make_unique<ShaderLibrary>(searchPath, options.includeDirs);
        return *l;
    }
};

// A glm matrix (RenderMan's row-vector convention) as the GLSL mat4 the
// prelude uses with `v * M`: the same memory layout, in float.
void putMatrix(std::vector<float>& out, const scene::Matrix& m);

// GLSL of a stage to SPIR-V (optimised, through the disk cache); false with
// `error` naming `what` when it does not compile. The words have passed spirv-val:
// where they were compiled, or before they were cached (an entry is checked against
// its own hash when it is read).
bool compileStage(const std::string& glsl, sl::ShaderStage stage, const std::string& what, std::vector<uint32_t>& words,
                  std::string& error, const DiskCache& cache);

// One instance's parameters evaluated for the GPU: values by member, the
// rsl_defaults bits, and the bind-time string calls.
struct BoundParams {
    std::map<std::string, std::vector<float>> floats;  // by parameter (its RSL name)
    uint32_t defaultsMask = 0;
    std::vector<int> stringCalls;
};

// `overrides`: a primitive's constant variables named like the shader's
// uniform parameters, which take their place (RISpec 3.2 section 5: primitive
// variables bind to shader parameters of the same name). They are in object
// space: `objectToCamera` moves points, vectors and normals.
BoundParams bindParams(const CompiledShader& shader, const sl::EmittedShader& module,
                       const scene::ShaderInstance* instance, const scene::Matrix& worldToCamera,
                       sl::StringTable& strings, std::vector<std::string>& warnings,
                       const std::vector<scene::Value>& overrides = {}, const scene::Matrix& objectToCamera = scene::Matrix(1.0));

// A shader compiled for the renderer: modules, layout, SPIR-V and pipelines.
// A surface with its displacement (if any) is one program: the displacement
// runs in its G-buffer stage and, when it moves P, its tessellation stages.
struct SurfaceProgram {
    const CompiledShader* shader = nullptr;
    const CompiledShader* displacement = nullptr;
    bool displacementMovesP = false;  // true displacement: tessellated; else bump only
    sl::EmittedShader gbuffer, lighting;
    sl::EmittedShader displacementGBuffer, displacementTessellation;  // prefix "D_"
    MaterialLayout layout;
    std::vector<uint32_t> vertexSpirv, tessControlSpirv, tessEvaluationSpirv, depthSpirv, gbufferSpirv, lightingSpirv;
    // The byte ranges of an instance's uniform block that its G-buffer and tessellation stages read:
    // a change elsewhere in it (a parameter only the lighting reads) leaves the G-buffer as it was.
    std::vector<std::pair<uint32_t, uint32_t>> gbufferUniformRanges;
    const vk::GraphicsPipeline* depthPipeline = nullptr;  // kept in the renderer's PipelineStore
    // The depth pass without a fragment stage, for the draws that need no test of their own there
    // (two-sided, not peeled, not a cutout): the rasterizer tests and writes depth early.
    // depthSpirv is rendererDepthStage's, or a cutout's rendererCutoutDepthStage.
    const vk::GraphicsPipeline* depthOnlyPipeline = nullptr;
    const vk::GraphicsPipeline* gbufferPipeline = nullptr;
    const vk::GraphicsPipeline* gbufferOnePassPipeline = nullptr;  // depth tested and written: no pre-pass
    const vk::ComputePipeline* lightingPipeline = nullptr;
};

struct SurfaceInstance {
    int program = 0;
    const scene::ShaderInstance* instance = nullptr;
    const scene::ShaderInstance* displacement = nullptr;
    int displacementMatrix = 0, displacementTableBase = 0;
    // A primitive's constant variables that replace uniform parameters; such
    // a primitive gets an instance of its own.
    std::vector<scene::Value> overrides;
    scene::Matrix overridesToCamera{1.0};
    sl::StringTable strings;
    std::vector<std::byte> uniforms;
    int shaderMatrix = 0;
    int tableBase = 0;
    vk::Buffer ubo;
    std::vector<uint32_t> samples;  // the G-buffer samples it covers
};

struct LightProgram {
    const CompiledShader* shader = nullptr;
    sl::EmittedShader module;
    sl::StringTable strings;  // shared by its instances
    std::map<int, std::pair<std::string, std::string>> textureIds;  // names its instances look up (and where), by id
    std::set<int> shadowIds;  // those of them that shadow() looks up
    int tableBase = 0;
};

// A volume (atmosphere) or imager shader's screen pass, and its instances.
struct ScreenProgram {
    const CompiledShader* shader = nullptr;
    sl::EmittedShader module;
    std::vector<uint32_t> spirv;
    const vk::ComputePipeline* pipeline = nullptr;  // kept in the renderer's PipelineStore
};

// A module instance bound for the GPU: its uniform block, the index of its
// shader->camera matrix, its rows in the tables buffer.
struct BoundModule {
    sl::StringTable strings;
    std::vector<std::byte> uniforms;
    int shaderMatrix = 0, tableBase = 0;
};

struct ScreenInstance {
    int program = 0;
    const scene::ShaderInstance* instance = nullptr;
    BoundModule bound;
    vk::Buffer* ubo = nullptr;
    size_t set = 0;
};

// Every Vulkan object of a frame, freed in reverse whatever happens.
// Its buffers go back to the renderer's BufferPool.
struct FrameObjects {
    const vk::Device& device;
    BufferPool& pool;
    std::deque<std::pair<BufferPool::Key, vk::Buffer>> buffers;  // a deque: pointers to them stay valid as it grows
    std::deque<vk::DescriptorSet> sets;
    std::vector<const vk::SampledImage*> images;  // by texture slot, in RendererState::sampledImages
    vk::DepthTarget depth;
    FrameObjects(const vk::Device& d, BufferPool& p) : device(d), pool(p) {}
    ~FrameObjects() {
        for (vk::DescriptorSet& s : sets) vk::destroyDescriptorSet(device, s);
        pool.endFrame(std::vector<std::pair<BufferPool::Key, vk::Buffer>>(buffers.begin(), buffers.end()));
        vk::destroyDepthTarget(device, depth);
    }
};

// A rectangle of the frame's sample grid, in samples.
struct SampleBounds {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    static SampleBounds everywhere() { return {-1e30, -1e30, 1e30, 1e30}; }
    bool overlaps(double bx0, double by0, double bx1, double by1) const {
        return x0 <= bx1 && bx0 <= x1 && y0 <= by1 && by0 <= y1;
    }
};


// One primitive's chunk of triangles, drawn in the buckets its bounds reach.
struct Draw {
    int instance, object;
    int firstVertex, firstIndex, triangles;
    bool transparent;  // Opacity or a primitive's Os below 1: drawn in the peeled layers
    SampleBounds bounds;  // where its triangles land in the frame's sample grid
};

// A pass of a submission: the stat its GPU time adds to, its own name in
// RenderStats::passMs, and what it records.
struct TimedPass {
    double* into;
    const char* name;
    std::function<void(VkCommandBuffer)> record;
};

// The frame's GPU buffers (bindings: stage_abi.h, sample_passes.h).
struct FrameBuffers {
    vk::Buffer *vertices = nullptr, *indices = nullptr, *gbuffer = nullptr, *objects = nullptr, *matrices = nullptr,
               *tables = nullptr, *lights = nullptr, *lightParams = nullptr;
    // Per bucket sample (sample_passes.h names each).
    vk::Buffer *color = nullptr, *lists = nullptr, *peel = nullptr, *shaded = nullptr,
               *refine = nullptr, *refinedCells = nullptr, *surface = nullptr, *counts = nullptr, *cells = nullptr, *accum = nullptr,
               *opaque = nullptr, *nearestZ = nullptr, *weights = nullptr, *rows = nullptr, *rowDepths = nullptr,
               *pixels = nullptr, *pixelZ = nullptr, *points = nullptr;
    vk::Buffer* opaqueDepth = nullptr;  // the opaque layer's depth image, restored for each peeled layer
};

// The renderer's knobs of a frame (renderer.h's kOption names), their defaults where the frame
// has none, a value out of range a warning and the default.
struct FrameKnobs {
    int shadowSamples = 0;  // 0: each shadow() lookup's own
    double chordError = geometry::Dicing{}.maxChordError;
    bool uniformDice = false;
    int gbufferPrecision = 32;
    bool depthPrepass = false;  // every bucket's opaque layer gets a depth pre-pass
};
FrameKnobs frameKnobs(const scene::Frame& frame, std::vector<std::string>& warnings);

// Renders one frame: run() calls the phases in order, each of which may fail
// (with result.error set) and stop the frame.
class FrameRenderer {
public:
    FrameRenderer(RendererState& state, const scene::Frame& frame, const std::string& baseDir,
                  const std::string& outputVariable, const FrameHints& hints = {});
    FrameResult run();
    ~FrameRenderer();  // waits for the pipelines still being made for it

private:
    bool fail(std::string e);

    // plan (renderer.cpp)
    bool planSampleGrid();
    bool findShaders();
    bool findSurfaces();
    bool findLights();
    bool findScreenPrograms();
    const CompiledShader* findShader(const std::string& name, sl::ShaderType type, const scene::Origin& origin);
    int screenProgram(const scene::ShaderInstance& si, sl::ShaderType type);
    std::vector<std::string> storedOutputGlobals() const;
    bool outputVariableKnown() const;
    void layOutGBuffer();
    ViewedBuffers buffersInViews() const;
    bool compileStages();
    // bind (frame_binding.cpp)
    void bindInstances();
    void bindLights();
    void bindSurfaces();
    void bindScreenPasses();
    void bindShadowsAndObjects();
    int addSpace(const scene::Matrix& toCamera);
    int spaceRow(const sl::StringTable& strings);
    void textureNames(const CompiledShader& shader, const sl::EmittedShader& module, const scene::ShaderInstance* instance,
                      const BoundParams& b, sl::StringTable& strings, std::map<int, std::pair<std::string, std::string>>& ids,
                      std::set<int>& shadowIds);
    void textureRow(int base, const sl::StringTable& strings, const std::map<int, std::pair<std::string, std::string>>& ids,
                    const std::set<int>& shadowIds, const std::string& shaderName, const char* shaderKind);
    int textureSlotOf(const std::string& name, bool shadow, const std::string& at, const std::string& shaderName);
    BoundModule bindModule(const CompiledShader& shader, const sl::EmittedShader& module, const scene::ShaderInstance& instance,
                           const char* kind);
    // geometry (frame_geometry.cpp)
    void measureDisplacementBounds();
    bool outOfSight(size_t primitive) const;
    bool buildGeometry();
    void putVertexRecords(const geometry::Mesh& mesh, const SurfaceInstance& inst, const scene::Attributes* attr, float* rec);
    bool planFrameBuckets();
    // GPU (frame_passes.cpp)
    bool createBuffers();
    std::string gbufferKey() const;
    bool keepsGBuffer() const;
    void keepGBuffer();
    bool createImages();
    bool createPipelines();
    bool createDescriptorSets();
    bool createSampleSets(bool madeFirst);
    // The sample passes whose pipelines are made with the geometry passes' (the first submission
    // runs elect; a depth-only frame makes all of them at once), not in the background.
    bool madeBeforeDraws(SamplePass pass) const { return depthOnly || pass == SamplePass::Elect; }
    bool finishPipelines();
    bool createShadingSets();
    bool renderBuckets();
    bool renderLayer(int layer, int& layers, bool& more);
    bool drawLayer(int layer, bool& more);
    void setSampleRegion(int layer);
    // The rows of a per-sample buffer that may hold other than its fill value: the rows of the
    // sample regions written since its last fill (a layer writes only there), all of them at first
    // (a buffer from the pool holds anything).
    struct WrittenRows {
        int first = 0, last = std::numeric_limits<int>::max();
    };
    // Fills those rows of `b` (`bytesPerSample` a sample) with `value`, as the whole buffer would be:
    // the rest already holds it. The region's rows are the next to be written.
    void refill(VkCommandBuffer cmd, const vk::Buffer& b, size_t bytesPerSample, uint32_t value, WrittenRows& rows) const;
    // The draw's bounds reach the current bucket's samples.
    bool reachesBucket(const Draw& d) const {
        return d.bounds.overlaps(bucket->originX, bucket->originY, bucket->originX + plan.width, bucket->originY + plan.height);
    }
    bool resolveBucket(const Bucket& b);
    void resolvePasses(const Bucket& b, std::vector<TimedPass>& passes);
    // A separable filter: rows, then columns; else the one pass.
    bool resolvesInRowsAndColumns() const { return filterTable.separable; }
    void bindPipeline(VkCommandBuffer cmd, VkPipelineBindPoint point, const vk::ComputePipeline& pipe, size_t set);
    // `depthOnly`: the depth pre-pass (or a peeled layer's depth); `onePass`: the G-buffer pass of a
    // bucket with no pre-pass, which clears, tests and writes the depth itself.
    void recordDraws(VkCommandBuffer cmd, bool depthOnly, int layer, bool onePass = false);
    // The bucket's opaque layer needs no depth pre-pass: nothing reaching it is transparent, one-sided
    // or a cutout (their fragments are tested in the depth pass), and the bounds of its draws cover
    // it no more than kOnePassOverdraw times over (so the records written and then hidden cost less
    // than drawing its surfaces twice).
    bool drawsInOnePass(const Bucket& b) const;
    void samplePass(VkCommandBuffer cmd, SamplePass pass);
    void screenPass(VkCommandBuffer cmd, const ScreenInstance& si, const void* pushData, uint32_t pushSize, uint32_t groupsX,
                    uint32_t groupsY);
    void dispatchLighting(VkCommandBuffer cmd, int k, int first, int count);
    bool submitPasses(const std::vector<TimedPass>& passes);
    void addPassTime(const TimedPass& pass, double ms);

    RendererState& state;
    const vk::Device& device;
    const scene::Frame& frame;
    const scene::Camera& cam;
    const std::string& baseDir;
    const std::string outputVariable;  // Renderer::render's: empty for the colour
    const FrameHints hints;
    FrameResult result;
    RenderStats& stats;
    std::string error;
    Clock::time_point start, setupStart;
    double frontMs = 0, stageMs = 0;

    // The sample grid: pixels, samples per pixel, samples.
    int xres = 0, yres = 0, sx = 1, sy = 1, W = 0, H = 0;
    Projection proj;

    // Shaders: surface programs and their instances (per primitive), lights, screen passes.
    ShaderLibrary* library = nullptr;
    std::vector<SurfaceProgram> programs;
    std::vector<SurfaceInstance> instances;
    std::vector<int> primitiveInstance;
    std::vector<LightProgram> lightPrograms;
    std::vector<int> lightProgramOf;
    std::vector<const sl::EmittedShader*> lightModules;
    std::vector<ScreenProgram> screenPrograms;
    std::map<std::string, int> screenProgramByName;
    std::vector<ScreenInstance> atmospheres;
    std::vector<int> objectAtmosphere;
    std::optional<ScreenInstance> imager;
    std::vector<ScreenInstance*> screenInstances;  // the atmospheres, then the imager
    FrameKnobs knobs;  // the frame's options of the renderer's own
    GBufferLayout gbLayout;

    // Bound: matrices and tables (stage_abi.h), textures, light records and parameters.
    scene::Matrix worldToCamera{1.0}, cameraToWorld{1.0};
    std::vector<float> matrices;
    std::map<std::string, int> namedSpace;
    std::vector<int> tables;
    std::vector<std::shared_ptr<const TextureFile>> textures;
    std::vector<uint64_t> textureReads;  // per slot: its RendererState::ReadTexture::id
    std::vector<bool> gbufferTextures;   // per slot: read by a shader other than a light (gbufferKey)
    bool gbufferShadows = false;          // a shader other than a light makes shadow() lookups
    // Where the tables and matrices that only the lighting and screen passes read start (the
    // shadow row and its matrices, Illuminate, ambient and atmosphere rows): not in gbufferKey.
    size_t lightingTablesBegin = 0, lightingMatricesBegin = 0;
    std::map<std::string, int> textureSlot;  // by name; -1: unreadable
    std::set<std::pair<std::string, std::string>> shadowChecked;  // (map, shader), warned about once
    std::set<std::string> shadowStats;
    std::vector<float> lightRecords, lightParams;
    std::vector<std::string> lightCategories;
    int textureCount = 0, objectLightBase = 0, objectAtmosphereBase = 0, ambientLightBase = 0, ambientLightCount = 0;
    std::map<std::string, uint32_t> defaultsUsed;  // per module prefix: the rsl_defaults bits its instances set
    ViewedBuffers viewed;  // what the stages read through the uniform views (buffersInViews, once bound)

    // Geometry and buckets.
    std::vector<float> vertices, objects;
    std::vector<uint32_t> indices;
    std::vector<Draw> draws;
    bool anyTransparent = false;  // some draw is transparent: the frame peels layers
    // Every display writes depth alone (a shadow map's frame) and nothing is transparent: the
    // frame draws depth and the G-buffer's positions, and resolves only the nearest depth per pixel.
    bool depthOnly = false;
    std::vector<float> displacementBound;  // per object, in camera space
    FilterTable filterTable;
    std::vector<int32_t> cells;  // per object: shading cell width, height, smooth, its material
    bool anySmooth = false;      // an object's ShadingInterpolation is "smooth"
    BucketPlan plan;
    size_t bucketSamples = 0, bucketPixelColumns = 0, bucketPixels = 0;

    // GPU objects, and the passes' state.
    FrameObjects fo;
    FrameBuffers buf;
    std::vector<size_t> gbufferSet, lightingSet;  // per instance, in fo.sets
    std::map<SamplePass, std::pair<const vk::ComputePipeline*, size_t>> samplePipelines;  // pipeline, set
    // In a frame with layers, the resolve passes of one layer, for the buckets that no transparent
    // surface reaches (bucketLayered false): they resolve the spread colours as a frame of one layer.
    std::map<SamplePass, std::pair<const vk::ComputePipeline*, size_t>> oneLayerResolvePipelines;
    bool bucketLayered = false;  // the bucket peels layers: a transparent surface reaches it
    std::vector<char> bucketsInOnePass;  // per bucket of the plan: drawsInOnePass, decided once (createPipelines)
    bool bucketOnePass = false;  // the current bucket's
    WrittenRows surfaceRows, shadedRows;  // of buf.surface and buf.shaded
    std::deque<std::vector<uint32_t>> samplePassSpirv;
    bool pipelinesPending = false;  // the lighting and screen pipelines are being made in the background
    std::string keptKey;  // gbufferKey() where the frame may keep its G-buffer (keepsGBuffer), else empty
    bool relit = false;   // the G-buffer, surfaces and shading points are the kept frame's: not drawn again
    std::vector<int32_t> electedCounts;  // the counts buffer after elect, for the next frame to relight
    GBufferPush push{};
    SamplePassPush sp{};
    const Bucket* bucket = nullptr;
};

}  // namespace shadetree::render

#include "renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <thread>

#include "compiler/bindtime.h"
#include "compiler/glsl_abi.h"
#include "compiler/spirv.h"
#include "runtime/geometry/mesh.h"
#include "runtime/render/buckets.h"
#include "runtime/render/camera.h"
#include "runtime/render/disk_cache.h"
#include "runtime/render/pixel_filter.h"
#include "runtime/render/render_stages.h"
#include "runtime/render/sample_passes.h"
#include "runtime/render/shader_library.h"
#include "runtime/render/texture_files.h"
#include "runtime/vk/pipelines.h"
#include "runtime/vk/resources.h"

namespace shadetree::render {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// A glm matrix (RenderMan's row-vector convention) as the GLSL mat4 the
// prelude uses with `v * M`: the same memory layout, in float.
void putMatrix(std::vector<float>& out, const scene::Matrix& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out.push_back(static_cast<float>(m[c][r]));
}

// A parameter value as given in the RIB. Points, vectors and normals are in
// the shader's space there and reach the shader in current (camera) space,
// as the RISpec says of geometric parameters.
sl::BindValue bindValueOf(const scene::Value& v, const scene::Matrix& shaderToCamera) {
    auto one = [&](int i) -> sl::BindValue {
        const int c = v.components();
        switch (v.type) {
            case scene::ValueType::String: return sl::BindValue::ofString(i < int(v.strings.size()) ? v.strings[i] : "");
            case scene::ValueType::Color:
            case scene::ValueType::Point:
            case scene::ValueType::Vector:
            case scene::ValueType::Normal: {
                sl::BaseType b = v.type == scene::ValueType::Color   ? sl::BaseType::Color
                                 : v.type == scene::ValueType::Point ? sl::BaseType::Point
                                 : v.type == scene::ValueType::Vector ? sl::BaseType::Vector
                                                                      : sl::BaseType::Normal;
                auto at = [&](int k) { return size_t(i * c + k) < v.numbers.size() ? v.numbers[i * c + k] : 0.0; };
                glm::dvec3 x(at(0), at(1), at(2));
                if (v.type == scene::ValueType::Point) {
                    glm::dvec4 h = glm::dvec4(x, 1.0) * shaderToCamera;
                    x = glm::dvec3(h) / (h.w != 0 ? h.w : 1.0);
                } else if (v.type == scene::ValueType::Vector) {
                    x = x * glm::dmat3(shaderToCamera);
                } else if (v.type == scene::ValueType::Normal) {
                    x = x * glm::transpose(glm::inverse(glm::dmat3(shaderToCamera)));
                }
                return sl::BindValue::ofTriple(b, float(x.x), float(x.y), float(x.z));
            }
            case scene::ValueType::Matrix: {
                std::array<float, 16> m{};
                for (int k = 0; k < 16; ++k) m[k] = size_t(i * 16 + k) < v.numbers.size() ? float(v.numbers[i * 16 + k]) : 0.0f;
                return sl::BindValue::ofMatrix(m);
            }
            default: return sl::BindValue::ofFloat(size_t(i) < v.numbers.size() ? float(v.numbers[i]) : 0.0f);
        }
    };
    if (v.arraySize <= 1) return one(0);
    std::vector<sl::BindValue> elements;
    for (int i = 0; i < v.arraySize; ++i) elements.push_back(one(i));
    return sl::BindValue::ofArray(elements.front().type.base, elements);
}

sl::ParamValues givenValues(const scene::ShaderInstance* instance, const scene::Matrix& shaderToCamera) {
    sl::ParamValues values;
    if (instance)
        for (const scene::Value& v : instance->params) values[v.name] = bindValueOf(v, shaderToCamera);
    return values;
}

int componentsOf(sl::BaseType b) { return sl::gpuFloatCount(b); }

// The floats of one parameter value in GLSL order (matrices column-major);
// strings become their id in `strings`.
std::vector<float> glslFloats(const sl::BindValue& v, sl::BaseType base, sl::StringTable& strings) {
    std::vector<float> out;
    if (base == sl::BaseType::String) {
        for (const std::string& s : v.strings) out.push_back(float(strings.intern(s)));
        return out;
    }
    const int c = componentsOf(base);
    const size_t n = v.numbers.size() / std::max(c, 1);
    for (size_t e = 0; e < n; ++e) {
        if (c == 16)
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 4; ++row) out.push_back(v.numbers[e * 16 + row * 4 + col]);
        else
            for (int k = 0; k < c; ++k) out.push_back(v.numbers[e * c + k]);
    }
    return out;
}

// One instance's parameters evaluated for the GPU: values by member, the
// rsl_defaults bits, and the bind-time string calls.
struct BoundParams {
    std::map<std::string, std::vector<float>> floats;  // by Params member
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
                       const std::vector<scene::Value>& overrides = {}, const scene::Matrix& objectToCamera = scene::Matrix(1.0)) {
    BoundParams b;
    sl::ParamValues given =
        givenValues(instance, (instance ? instance->shaderToWorld : scene::Matrix(1.0)) * worldToCamera);
    for (const scene::Value& v : overrides) given[v.name] = bindValueOf(v, objectToCamera);
    const std::string origin = instance ? instance->origin.prefix() : std::string();
    if (instance)
        for (const scene::Value& v : instance->params)
            if (std::none_of(module.params.begin(), module.params.end(), [&](const sl::ParamMember& pm) { return pm.rslName == v.name; }))
                warnings.push_back(origin + "shader '" + shader.shader->name + "' has no parameter '" + v.name + "'; it is ignored");
    for (const sl::ParamMember& pm : module.params) {
        if (pm.hidden) continue;
        sl::BindValue v = sl::evaluateParameter(*shader.shader, pm.rslName, given);
        if (v.isError()) {
            if (pm.defaultBit >= 0 && !given.count(pm.rslName)) {
                b.defaultsMask |= 1u << pm.defaultBit;  // the shader computes it
            } else {
                warnings.push_back(origin + "parameter '" + pm.rslName + "' of shader '" + shader.shader->name +
                                   "': " + v.error + "; it is 0");
            }
            const int n = componentsOf(pm.type.base) * (pm.type.isArray() ? pm.type.arrayLength : 1);
            b.floats[pm.glslName] = std::vector<float>(n, 0.0f);
            continue;
        }
        b.floats[pm.glslName] = glslFloats(v, pm.type.base, strings);
    }
    sl::StringCallValues calls = sl::resolveStringCalls(module, *shader.shader, given, strings);
    for (const sl::BindError& e : calls.errors) warnings.push_back(origin + e.message);
    for (const sl::PrintfLine& p : calls.printed) warnings.push_back("printf: " + p.text);
    b.stringCalls = calls.values;
    return b;
}

// The std140 uniform block of a module's uniform members.
std::vector<std::byte> uniformBlockBytes(const sl::EmittedShader& module, const BoundParams& b) {
    std::vector<std::byte> bytes(std::max<uint32_t>(module.uniformBlockSize, 16));
    auto putFloat = [&](uint32_t at, float f) {
        if (at + 4 <= bytes.size()) std::memcpy(bytes.data() + at, &f, 4);
    };
    auto putInt = [&](uint32_t at, int32_t i) {
        if (at + 4 <= bytes.size()) std::memcpy(bytes.data() + at, &i, 4);
    };
    for (const sl::ParamMember& pm : module.params) {
        if (!pm.isUniform) continue;
        if (pm.glslName == "rsl_stringCall") {
            for (size_t k = 0; k < b.stringCalls.size(); ++k) putInt(pm.offset + 16 * uint32_t(k), b.stringCalls[k]);
            continue;
        }
        if (pm.glslName == "rsl_defaults") {
            putInt(pm.offset, int32_t(b.defaultsMask));
            continue;
        }
        auto it = b.floats.find(pm.glslName);
        if (it == b.floats.end()) continue;
        const std::vector<float>& f = it->second;
        const int c = componentsOf(pm.type.base);
        const int n = pm.type.isArray() ? pm.type.arrayLength : 1;
        // std140: arrays step by 16 bytes per element; a mat4 is 4 columns of 16.
        const uint32_t stride = pm.type.isArray() ? (c == 16 ? 64 : 16) : 0;
        for (int e = 0; e < n; ++e)
            for (int k = 0; k < c; ++k) {
                const size_t i = size_t(e * c + k);
                if (i >= f.size()) break;
                const uint32_t at = pm.offset + stride * uint32_t(e) + uint32_t(c == 16 ? (k / 4) * 16 + (k % 4) * 4 : k * 4);
                if (pm.type.base == sl::BaseType::String) putInt(at, int32_t(f[i]));
                else putFloat(at, f[i]);
            }
    }
    return bytes;
}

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
    vk::GraphicsPipeline depthPipeline, gbufferPipeline;
    vk::ComputePipeline lightingPipeline;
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
    vk::ComputePipeline pipeline;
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
struct FrameObjects {
    const vk::Device& device;
    std::deque<vk::Buffer> buffers;  // a deque: pointers to its buffers stay valid as it grows
    std::vector<vk::GraphicsPipeline*> graphics;
    std::vector<vk::ComputePipeline*> compute;
    std::deque<vk::ComputePipeline> ownPipelines;  // the frame's own (the rest live in its programs), listed in `compute`
    std::deque<vk::DescriptorSet> sets;
    std::vector<vk::SampledImage> images;
    vk::DepthTarget depth;
    explicit FrameObjects(const vk::Device& d) : device(d) {}
    ~FrameObjects() {
        for (vk::DescriptorSet& s : sets) vk::destroyDescriptorSet(device, s);
        for (vk::GraphicsPipeline* p : graphics) vk::destroyComputePipeline(device, *p);
        for (vk::ComputePipeline* p : compute) vk::destroyComputePipeline(device, *p);
        for (vk::Buffer& b : buffers) vk::destroyBuffer(device, b);
        for (vk::SampledImage& im : images) vk::destroySampledImage(device, im);
        vk::destroyDepthTarget(device, depth);
    }
};

bool compileStage(const std::string& glsl, sl::ShaderStage stage, const std::string& what, std::vector<uint32_t>& words,
                  std::string& error, const DiskCache& cache) {
    // For looking at and trying out stages: SHADETREE_DUMP_STAGES=folder writes
    // each stage's GLSL there, SHADETREE_DEBUG_REPLACE_STAGES=folder compiles a
    // file of the same name from there instead.
    std::string fileName = what;
    for (char& c : fileName)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    fileName += std::string(".") + sl::stageSuffix(stage) + ".glsl";
    if (const char* dir = std::getenv("SHADETREE_DUMP_STAGES")) std::ofstream(std::filesystem::path(dir) / fileName) << glsl;
    std::string text = glsl;
    if (const char* dir = std::getenv("SHADETREE_DEBUG_REPLACE_STAGES")) {
        std::ifstream in(std::filesystem::path(dir) / fileName);
        if (in) text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    // SPIR-V by the hash of what produced it (the format tag changes when the compiler's output would).
    const std::string key = DiskCache::hash(std::string("shadetree-spirv-2 optimized ") + sl::stageSuffix(stage) + "\n" + text);
    if (std::optional<std::vector<uint32_t>> cached = cache.loadSpirv(key)) {
        words = std::move(*cached);
        return true;
    }
    // Optimised once here, and cached: lavapipe spends three times as long
    // turning the unoptimised SPIR-V of a large stage into a pipeline, every run.
    sl::SpirvOptions options;
    options.optimize = true;
    sl::SpirvResult r = sl::compileGlslToSpirv(text, stage, options);
    if (r.ok) cache.storeSpirv(key, r.words);
    if (!r.ok) {
        error = "internal error: the " + what + " does not compile:";
        for (const sl::GlslMessage& m : r.messages) error += "\n  " + m.file + ":" + std::to_string(m.line) + ": " + m.message;
        if (r.messages.empty()) error += "\n" + r.log;
        return false;
    }
    words = std::move(r.words);
    return true;
}

constexpr int kPatchesPerDraw = 16;
// Samples per pixel per direction at most (the sample grid's size stays within what a device holds).
constexpr int kMaxPixelSamples = 16;
// Transparent surfaces behind each other that a sample composites (depth peeling).
constexpr int kMaxTransparentLayers = 8;

// Runs `jobs` on every core; false with the first failing job's error.
bool runOnEveryCore(std::vector<std::function<bool(std::string&)>>& jobs, std::string& error) {
    std::vector<std::string> errors(jobs.size());
    std::vector<char> ok(jobs.size(), 0);
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t k; (k = next++) < jobs.size();) ok[k] = jobs[k](errors[k]) ? 1 : 0;
    };
    const size_t threads = std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), jobs.size());
    std::vector<std::thread> helpers;
    for (size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
    for (std::thread& t : helpers) t.join();
    for (size_t k = 0; k < jobs.size(); ++k)
        if (!ok[k]) {
            error = errors[k];
            return false;
        }
    return true;
}

// Triangles per draw: a mesh's chunks are culled against each bucket by their bounds.
constexpr int kTrianglesPerChunk = 4096;
// What a bucket's per-sample buffers may take together (docs/renderer.md, "Buckets").
constexpr size_t kBucketBudgetBytes = size_t(256) << 20;

// A rectangle of the frame's sample grid, in samples.
struct SampleBounds {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    static SampleBounds everywhere() { return {-1e30, -1e30, 1e30, 1e30}; }
    bool overlaps(double bx0, double by0, double bx1, double by1) const {
        return x0 <= bx1 && bx0 <= x1 && y0 <= by1 && by0 <= y1;
    }
};

// The sample-grid bounds of the vertices `indices[first .. first + count)` name,
// a sample of slack around them; everywhere when one lies at or behind the eye.
// `reach`: how far (camera space) displacement may move them; the corners of
// their box grown by it are bounded instead.
SampleBounds sampleBounds(const geometry::Mesh& mesh, size_t first, size_t count, const Projection& proj, int sx, int sy,
                          double reach = 0) {
    std::vector<glm::dvec3> points;
    if (reach > 0) {
        glm::dvec3 lo(1e300), hi(-1e300);
        for (size_t k = first; k < first + count; ++k) {
            lo = glm::min(lo, glm::dvec3(mesh.P[mesh.indices[k]]));
            hi = glm::max(hi, glm::dvec3(mesh.P[mesh.indices[k]]));
        }
        lo -= reach;
        hi += reach;
        for (int c = 0; c < 8; ++c) points.emplace_back(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
    } else {
        for (size_t k = first; k < first + count; ++k) points.emplace_back(mesh.P[mesh.indices[k]]);
    }
    SampleBounds b{1e30, 1e30, -1e30, -1e30};
    for (const glm::dvec3& p : points) {
        if (p.z <= proj.nearClip * 0.5) return SampleBounds::everywhere();
        const glm::dvec4 r = glm::dvec4(p, 1.0) * proj.cameraToRaster;
        const double x = r.x / r.w * sx, y = r.y / r.w * sy;
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
    }
    b.x0 -= 1;
    b.y0 -= 1;
    b.x1 += 1;
    b.y1 += 1;
    return b;
}

// Camera -> the clip space of one bucket: the frame's clip space scaled and
// moved so that the bucket's sample grid spans [-1, 1].
glm::mat4 bucketClip(const glm::mat4& cameraToClip, int frameWidth, int frameHeight, const BucketPlan& plan, const Bucket& b) {
    glm::dmat4 t(1.0);
    t[0][0] = double(frameWidth) / plan.width;
    t[3][0] = double(frameWidth - 2 * b.originX - plan.width) / plan.width;
    t[1][1] = double(frameHeight) / plan.height;
    t[3][1] = double(frameHeight - 2 * b.originY - plan.height) / plan.height;
    return glm::mat4(t * glm::dmat4(cameraToClip));
}

}  // namespace

// What a Renderer keeps across frames.
struct RendererState {
    const vk::Device& device;
    RenderOptions options;
    DiskCache cache;  // from the environment
    std::string pipelineCacheName;
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;  // null when the driver has none
    std::map<std::vector<std::string>, std::unique_ptr<ShaderLibrary>> libraries;  // by search path

    RendererState(const vk::Device& d, RenderOptions o) : device(d), options(std::move(o)) {
        pipelineCacheName = "pipelines-" + std::to_string(device.properties.vendorID) + "-" +
                            std::to_string(device.properties.deviceID) + "-" +
                            std::to_string(device.properties.driverVersion) + ".bin";
        std::vector<char> blob = cache.loadBlob(pipelineCacheName);
        VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
        info.initialDataSize = blob.size();
        info.pInitialData = blob.empty() ? nullptr : blob.data();
        if (vkCreatePipelineCache(device.device, &info, nullptr, &pipelineCache) != VK_SUCCESS) {
            info.initialDataSize = 0;  // data the driver refuses: start empty
            info.pInitialData = nullptr;
            if (vkCreatePipelineCache(device.device, &info, nullptr, &pipelineCache) != VK_SUCCESS) pipelineCache = VK_NULL_HANDLE;
        }
    }
    ~RendererState() {
        if (!pipelineCache) return;
        size_t size = 0;
        if (vkGetPipelineCacheData(device.device, pipelineCache, &size, nullptr) == VK_SUCCESS && size) {
            std::vector<char> blob(size);
            if (vkGetPipelineCacheData(device.device, pipelineCache, &size, blob.data()) == VK_SUCCESS) {
                blob.resize(size);
                cache.storeBlob(pipelineCacheName, blob);
            }
        }
        vkDestroyPipelineCache(device.device, pipelineCache, nullptr);
    }
    ShaderLibrary& library(const std::vector<std::string>& searchPath) {
        std::unique_ptr<ShaderLibrary>& l = libraries[searchPath];
        if (!l) l = std::make_unique<ShaderLibrary>(searchPath, options.includeDirs);
        return *l;
    }
};

Renderer::Renderer(const vk::Device& device, RenderOptions options)
    : state_(std::make_unique<RendererState>(device, std::move(options))) {}
Renderer::~Renderer() = default;

namespace {

FrameResult renderFrame(RendererState& state, const scene::Frame& frame, const std::string& baseDir) {
    const vk::Device& device = state.device;
    const RenderOptions& options = state.options;
    FrameResult result;
    RenderStats& stats = result.stats;
    auto fail = [&](std::string e) {
        result.ok = false;
        result.error = std::move(e);
        return result;
    };
    const auto start = Clock::now();

    // ---- camera and sample grid
    const scene::Camera& cam = frame.camera;
    const int xres = cam.xResolution, yres = cam.yResolution;
    if (xres <= 0 || yres <= 0 || xres > 16384 || yres > 16384)
        return fail(frame.origin.prefix() + "image size " + std::to_string(xres) + "x" + std::to_string(yres) + " is not supported");
    const int sx = std::clamp(int(std::ceil(cam.pixelSamplesX)), 1, kMaxPixelSamples),
              sy = std::clamp(int(std::ceil(cam.pixelSamplesY)), 1, kMaxPixelSamples);
    if (cam.pixelSamplesX > kMaxPixelSamples || cam.pixelSamplesY > kMaxPixelSamples)
    {
        char text[160];
        std::snprintf(text, sizeof text, "PixelSamples %g %g is more than %d per direction; %d %d are used", cam.pixelSamplesX,
                      cam.pixelSamplesY, kMaxPixelSamples, sx, sy);
        result.warnings.push_back(frame.origin.prefix() + text);
    }
    const int W = xres * sx, H = yres * sy;
    stats.samplesX = sx;
    stats.samplesY = sy;
    const Projection proj = makeProjection(cam, xres, yres);

    // ---- shaders
    std::vector<std::string> searchPath;
    // Relative entries resolve from the working folder (RenderMan's rule: renders run where the
    // RIB's relative names make sense), then from the RIB's folder.
    for (const std::string& p : frame.options.shaderPath) {
        searchPath.push_back(p);
        if (!std::filesystem::path(p).is_absolute()) searchPath.push_back((std::filesystem::path(baseDir) / p).string());
    }
    searchPath.push_back(baseDir);
    if (!options.projectShaderDir.empty()) searchPath.push_back(options.projectShaderDir);
    ShaderLibrary& library = state.library(searchPath);

    std::string error;
    // NAME.sl along the search path, which must hold a shader of `type`; null with `error` set (at `origin`) if not.
    auto findShader = [&](const std::string& name, sl::ShaderType type, const scene::Origin& origin) -> const CompiledShader* {
        const CompiledShader* c = library.find(name, error);
        if (!c) {
            error = origin.prefix() + error;
            return nullptr;
        }
        if (c->shader->shaderType != type) {
            const std::string wanted = sl::shaderTypeName(type);
            error = origin.prefix() + "'" + name + "' is a " + sl::shaderTypeName(c->shader->shaderType) + " shader, not " +
                    (type == sl::ShaderType::Imager ? "an " : "a ") + wanted + " shader";
            return nullptr;
        }
        return c;
    };
    std::vector<SurfaceProgram> programs;
    std::map<std::string, int> programByName;
    std::vector<SurfaceInstance> instances;
    std::map<std::pair<const scene::ShaderInstance*, const scene::ShaderInstance*>, int> instanceOf;  // (surface, displacement)
    std::vector<int> primitiveInstance(frame.primitives.size(), -1);
    for (size_t i = 0; i < frame.primitives.size(); ++i) {
        const scene::Primitive& prim = frame.primitives[i];
        const scene::ShaderInstance* surf = prim.attributes ? prim.attributes->surface.get() : nullptr;
        const scene::ShaderInstance* disp = prim.attributes ? prim.attributes->displacement.get() : nullptr;
        const std::string surfaceName = surf ? surf->name : "defaultsurface";
        const std::string name = surfaceName + (disp ? "+" + disp->name : "");
        if (!programByName.count(name)) {
            const CompiledShader* c = findShader(surfaceName, sl::ShaderType::Surface, surf ? surf->origin : prim.origin);
            if (!c) return fail(error);
            SurfaceProgram p;
            p.shader = c;
            if (disp) {
                p.displacement = findShader(disp->name, sl::ShaderType::Displacement, disp->origin);
                if (!p.displacement) return fail(error);
                p.displacementMovesP = p.displacement->shader->globals.written.count("P") > 0;
                if (p.displacementMovesP && !device.enabledFeatures.tessellationShader) {
                    result.warnings.push_back(disp->origin.prefix() + "the device has no tessellation shaders: '" + disp->name +
                                              "' bends the normals only, the silhouette stays undisplaced");
                    p.displacementMovesP = false;
                }
            }
            programByName[name] = int(programs.size());
            programs.push_back(std::move(p));
        }
        // Constant (or single-face uniform) variables named like a uniform parameter override it.
        std::vector<scene::Value> overrides;
        const sl::FunctionDecl& decl = *programs[programByName[name]].shader->shader;
        for (const scene::Value& v : prim.variables) {
            const bool single = v.storage == scene::StorageClass::Constant ||
                                (v.storage == scene::StorageClass::Uniform && !v.numbers.empty() &&
                                 int(v.numbers.size()) == v.components() * std::max(v.arraySize, 1));
            if (!single) continue;
            for (const sl::VarDecl& param : decl.params)
                if (param.symbol->name == v.name && param.symbol->variability == sl::Variability::Uniform)
                    overrides.push_back(v);
        }
        if (!overrides.empty()) {
            SurfaceInstance inst;
            inst.program = programByName[name];
            inst.instance = surf;
            inst.displacement = disp;
            inst.overrides = std::move(overrides);
            inst.overridesToCamera = prim.objectToWorld * cam.worldToCamera;
            primitiveInstance[i] = int(instances.size());
            instances.push_back(std::move(inst));
            continue;
        }
        auto it = instanceOf.find({surf, disp});
        if (it == instanceOf.end()) {
            SurfaceInstance inst;
            inst.program = programByName[name];
            inst.instance = surf;
            inst.displacement = disp;
            it = instanceOf.emplace(std::make_pair(surf, disp), int(instances.size())).first;
            instances.push_back(std::move(inst));
        }
        primitiveInstance[i] = it->second;
    }

    // Interior and exterior volumes need the paths of rays a rasterizer does not trace.
    for (const scene::Primitive& prim : frame.primitives)
        if (prim.attributes && (prim.attributes->interior || prim.attributes->exterior)) {
            const scene::ShaderInstance& v = prim.attributes->interior ? *prim.attributes->interior : *prim.attributes->exterior;
            result.warnings.push_back(v.origin.prefix() + "interior and exterior volume shaders need ray paths, which this "
                                      "renderer does not trace; '" + v.name + "' is ignored");
            break;
        }

    std::vector<LightProgram> lightPrograms;
    std::map<std::string, int> lightProgramByName;
    std::vector<int> lightProgramOf;
    for (const scene::Light& l : frame.lights) {
        const std::string& name = l.shader.name;
        if (!lightProgramByName.count(name)) {
            const CompiledShader* c = findShader(name, sl::ShaderType::Light, l.shader.origin);
            if (!c) return fail(error);
            if (lightPrograms.size() >= size_t(kMaxLightModules))
                return fail(l.shader.origin.prefix() + "more than " + std::to_string(kMaxLightModules) +
                            " different light shaders in one frame are not supported");
            LightProgram lp;
            lp.shader = c;
            lp.module = emitModule(*c, sl::EmitMode::NoDerivatives, "L" + std::to_string(lightPrograms.size()) + "_");
            lp.strings = sl::StringTable(lp.module.strings);
            lightProgramByName[name] = int(lightPrograms.size());
            lightPrograms.push_back(std::move(lp));
        }
        lightProgramOf.push_back(lightProgramByName[name]);
    }
    std::vector<const sl::EmittedShader*> lightModules;
    for (const LightProgram& lp : lightPrograms) lightModules.push_back(&lp.module);

    // Screen passes: each object's atmosphere, then the frame's imager.
    std::vector<ScreenProgram> screenPrograms;
    std::map<std::string, int> screenProgramByName;
    auto screenProgram = [&](const scene::ShaderInstance& si, sl::ShaderType type) -> int {
        const CompiledShader* c = findShader(si.name, type, si.origin);
        if (!c) return -1;
        if (auto it = screenProgramByName.find(si.name); it != screenProgramByName.end()) return it->second;
        ScreenProgram sp;
        sp.shader = c;
        sp.module = emitModule(*c, sl::EmitMode::NoDerivatives);
        screenProgramByName[si.name] = int(screenPrograms.size());
        screenPrograms.push_back(std::move(sp));
        return int(screenPrograms.size()) - 1;
    };
    std::vector<ScreenInstance> atmospheres;
    std::map<const scene::ShaderInstance*, int> atmosphereOf;
    std::vector<int> objectAtmosphere(frame.primitives.size(), -1);
    for (size_t i = 0; i < frame.primitives.size(); ++i) {
        const scene::ShaderInstance* a = frame.primitives[i].attributes ? frame.primitives[i].attributes->atmosphere.get() : nullptr;
        if (!a) continue;
        auto it = atmosphereOf.find(a);
        if (it == atmosphereOf.end()) {
            ScreenInstance si;
            si.program = screenProgram(*a, sl::ShaderType::Volume);
            if (si.program < 0) return fail(error);
            si.instance = a;
            it = atmosphereOf.emplace(a, int(atmospheres.size())).first;
            atmospheres.push_back(std::move(si));
        }
        objectAtmosphere[i] = it->second;
    }
    std::optional<ScreenInstance> imager;
    if (frame.imager) {
        imager.emplace();
        imager->program = screenProgram(*frame.imager, sl::ShaderType::Imager);
        if (imager->program < 0) return fail(error);
        imager->instance = frame.imager.get();
    }

    // ---- layouts
    std::vector<std::string> gbufferGlobals;
    int maxExtras = 0;
    for (SurfaceProgram& p : programs) {
        p.gbuffer = emitModule(*p.shader, sl::EmitMode::Derivatives);
        p.lighting = emitModule(*p.shader, sl::EmitMode::NoDerivatives);
        if (p.displacement) {
            p.displacementGBuffer = emitModule(*p.displacement, sl::EmitMode::Derivatives, "D_");
            p.displacementTessellation = emitModule(*p.displacement, sl::EmitMode::NoDerivatives, "D_");
        }
        p.layout = materialLayout(p.gbuffer, p.lighting, p.displacement ? &p.displacementGBuffer : nullptr);
        maxExtras = std::max(maxExtras, p.layout.extras.stride);
        for (const std::string& g : render::gbufferGlobals(p.lighting))
            if (std::find(gbufferGlobals.begin(), gbufferGlobals.end(), g) == gbufferGlobals.end()) gbufferGlobals.push_back(g);
    }
    // The lights see the surface normal when any light reads N.
    for (const LightProgram& lp : lightPrograms)
        if (std::find(lp.module.globals.begin(), lp.module.globals.end(), "N") != lp.module.globals.end() &&
            std::find(gbufferGlobals.begin(), gbufferGlobals.end(), "N") == gbufferGlobals.end())
            gbufferGlobals.push_back("N");
    const GBufferLayout gbLayout = gbufferLayout(gbufferGlobals, maxExtras);
    stats.gbufferFloatsPerSample = gbLayout.stride();
    for (const sl::RecordField& f : gbLayout.common.fields) stats.gbufferFields.push_back(f.name);
    if (maxExtras) stats.gbufferFields.push_back("per-material (" + std::to_string(maxExtras) + " floats)");
    stats.materials = int(instances.size());
    stats.lights = int(frame.lights.size());

    const DiskCache& cache = state.cache;
    const auto setupStart = Clock::now();
    const double frontMs = msSince(start);  // parsing and emitting the modules
    // ---- matrices: the fixed rows (MatrixRow: world, screen, raster, NDC, each to current and back; the
    // frame's constants), then shaders and coordinate systems
    std::vector<float> matrices(16 * kFixedMatrixRows);
    auto setMatrix = [&](int row, const scene::Matrix& m) {
        std::vector<float> floats;
        putMatrix(floats, m);
        std::copy(floats.begin(), floats.end(), matrices.begin() + 16 * row);
    };
    const scene::Matrix worldToCamera = cam.worldToCamera, cameraToWorld = glm::inverse(cam.worldToCamera);
    setMatrix(kMatrixWorld, worldToCamera);
    setMatrix(kMatrixWorld + 1, cameraToWorld);
    const std::pair<int, scene::Matrix> screenLike[] = {
        {kMatrixScreen, proj.cameraToScreen}, {kMatrixRaster, proj.cameraToRaster}, {kMatrixNdc, proj.cameraToNdc}};
    for (const auto& [row, toScreenLike] : screenLike) {
        setMatrix(row, glm::inverse(toScreenLike));
        setMatrix(row + 1, toScreenLike);
    }
    {
        scene::Matrix constants(0.0);
        constants[0][0] = cam.nearClip;
        constants[0][1] = cam.farClip;
        setMatrix(kFrameConstants, constants);  // the GLSL mat4's column 0 is (near, far, 0, 0)
    }
    auto addSpace = [&](const scene::Matrix& toCamera) {
        int index = int(matrices.size() / 16);
        putMatrix(matrices, toCamera);
        putMatrix(matrices, glm::inverse(toCamera));
        return index;
    };
    std::map<std::string, int> namedSpace;
    for (const auto& [name, toWorld] : frame.coordinateSystems) namedSpace[name] = addSpace(toWorld * worldToCamera);

    // ---- instances: parameters, string tables
    std::vector<int> tables{-1};  // [kShadowRowEntry]: where the shadow row starts (set once the textures are read)
    // Each module's row is preceded by one int: where its texture row starts (-1: none yet).
    auto spaceRow = [&](const sl::StringTable& strings) {
        tables.push_back(-1);
        int base = int(tables.size());
        for (const std::string& s : strings.strings()) {
            auto it = namedSpace.find(s);
            tables.push_back(it == namedSpace.end() ? -1 : it->second);
        }
        return base;
    };
    // ---- textures: every name a shader instance looks up, read once per frame
    std::vector<TextureFile> textures;
    std::map<std::string, int> textureSlot;  // by name; -1: unreadable
    // The names (string id -> text) of `module`'s texture arguments: literals, or parameter values.
    auto textureNames = [&](const CompiledShader& shader, const sl::EmittedShader& module,
                            const scene::ShaderInstance* instance, const BoundParams& b, sl::StringTable& strings,
                            std::map<int, std::pair<std::string, std::string>>& ids, std::set<int>& shadowIds) {
        const std::string at = instance ? instance->origin.prefix() : std::string();
        for (const std::string& text : module.textures) {
            const bool shadow = std::find(module.shadows.begin(), module.shadows.end(), text) != module.shadows.end();
            if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
                const std::string name = text.substr(1, text.size() - 2);
                if (name.empty()) continue;
                ids.emplace(strings.intern(name), std::make_pair(name, at));
                if (shadow) shadowIds.insert(strings.intern(name));
                continue;
            }
            const sl::ParamMember* param = nullptr;
            for (const sl::ParamMember& pm : module.params)
                if (pm.rslName == text && pm.type.base == sl::BaseType::String) param = &pm;
            auto it = param ? b.floats.find(param->glslName) : b.floats.end();
            if (it == b.floats.end()) {
                result.warnings.push_back(at + "shader '" +
                                          shader.shader->name + "': the texture name '" + text +
                                          "' is not a literal or a string parameter; its lookups return the fill value");
                continue;
            }
            for (float id : it->second) {
                const std::string& name = strings.text(int(id));
                if (name.empty()) continue;
                ids.emplace(int(id), std::make_pair(name, at));
                if (shadow) shadowIds.insert(int(id));
            }
        }
    };
    // The module's texture row (string id -> slot), after its other rows.
    std::set<std::pair<std::string, std::string>> shadowChecked;  // (map, shader), warned about once
    std::set<std::string> shadowStats;
    auto textureRow = [&](int base, const sl::StringTable& strings,
                          const std::map<int, std::pair<std::string, std::string>>& ids, const std::set<int>& shadowIds,
                          const std::string& shaderName, const char* shaderKind) {
        tables[base - 1] = int(tables.size());
        const int row = int(tables.size());
        tables.resize(tables.size() + strings.size(), -1);
        for (const auto& [id, named] : ids) {
            const std::string& name = named.first;
            auto it = textureSlot.find(name);
            if (it == textureSlot.end()) {
                TextureFile file;
                std::string why;
                int slot = -1;
                // As given (from the working folder), then along Option "searchpath" "string texture",
                // then from the RIB's folder.
                std::string path = name;
                if (!fs::path(name).is_absolute() && !fs::exists(name)) {
                    std::vector<fs::path> candidates;
                    for (const std::string& dir : frame.options.texturePath) {
                        candidates.push_back(fs::path(dir) / name);
                        candidates.push_back(fs::path(baseDir) / dir / name);
                    }
                    candidates.push_back(fs::path(baseDir) / name);
                    for (const fs::path& c : candidates)
                        if (fs::exists(c)) {
                            path = c.string();
                            break;
                        }
                }
                if (readTextureFile(path, file, why)) {
                    slot = int(textures.size());
                    textures.push_back(std::move(file));
                } else if (shadowIds.count(id)) {
                    result.warnings.push_back(named.second + "shadow map '" + name + "' of shader '" + shaderName +
                                              "' cannot be read (" + why + "); its shadow() lookups are lit");
                } else {
                    result.warnings.push_back(named.second + "texture '" + name + "' of shader '" + shaderName +
                                              "' cannot be read (" + why + "); its lookups return the fill value");
                }
                it = textureSlot.emplace(name, slot).first;
            }
            if (id >= 0 && id < int(strings.size())) tables[row + id] = it->second;
            // shadow() of a texture that is no shadow map, or records no camera: lit (the stage's shadow row says -1).
            if (shadowIds.count(id) && it->second >= 0 && shadowChecked.insert({name, shaderName}).second) {
                const TextureFile& t = textures[size_t(it->second)];
                if (!t.shadow)
                    result.warnings.push_back(named.second + "'" + name + "', which shader '" + shaderName +
                                              "' looks up with shadow(), is not a shadow map (MakeShadow makes them); "
                                              "its shadow() lookups are lit");
                else if (!t.worldToCamera || !t.worldToScreen)
                    result.warnings.push_back(named.second + "shadow map '" + name + "' of shader '" + shaderName +
                                              "' records no camera (worldtocamera, worldtoscreen); its shadow() lookups are lit");
                else
                    shadowStats.insert(name + " (" + shaderKind + " '" + shaderName + "')");
            }
        }
    };

    // A displacement or screen-pass instance: its parameters in a uniform block, its
    // shader space, and its string (space) and texture rows.
    auto bindModule = [&](const CompiledShader& shader, const sl::EmittedShader& module, const scene::ShaderInstance& instance,
                          const char* kind) {
        BoundModule m;
        m.strings = sl::StringTable(module.strings);
        BoundParams b = bindParams(shader, module, &instance, worldToCamera, m.strings, result.warnings);
        std::map<int, std::pair<std::string, std::string>> textureIds;
        std::set<int> shadowIds;
        textureNames(shader, module, &instance, b, m.strings, textureIds, shadowIds);
        m.uniforms = uniformBlockBytes(module, b);
        m.shaderMatrix = addSpace(instance.shaderToWorld * worldToCamera);
        m.tableBase = spaceRow(m.strings);
        textureRow(m.tableBase, m.strings, textureIds, shadowIds, shader.shader->name, kind);
        return m;
    };

    // Light instances first: their strings (categories) feed the surfaces' category rows.
    std::vector<float> lightRecords, lightParams;
    std::vector<std::string> lightCategories;
    for (size_t i = 0; i < frame.lights.size(); ++i) {
        const scene::Light& l = frame.lights[i];
        LightProgram& lp = lightPrograms[lightProgramOf[i]];
        BoundParams b = bindParams(*lp.shader, lp.module, &l.shader, worldToCamera, lp.strings, result.warnings);
        textureNames(*lp.shader, lp.module, &l.shader, b, lp.strings, lp.textureIds, lp.shadowIds);
        const RecordLayout packed = packedParamLayout(lp.module);
        const int base = int(lightParams.size());
        lightParams.resize(lightParams.size() + std::max(packed.stride, 1), 0.0f);
        for (const sl::ParamMember& pm : lp.module.params) {
            const sl::RecordField* f = packed.find(pm.glslName);
            if (pm.glslName == "rsl_defaults") {
                float bits;
                std::memcpy(&bits, &b.defaultsMask, 4);
                lightParams[base + f->offset] = bits;
            } else if (pm.glslName == "rsl_stringCall") {
                for (size_t k = 0; k < b.stringCalls.size() && int(k) < f->components; ++k)
                    lightParams[base + f->offset + k] = float(b.stringCalls[k]);
            } else if (auto it = b.floats.find(pm.glslName); it != b.floats.end()) {
                for (size_t k = 0; k < it->second.size() && int(k) < f->components; ++k) lightParams[base + f->offset + k] = it->second[k];
            }
        }
        auto flag = [&](const char* name) {
            auto it = b.floats.find(name);
            return it != b.floats.end() && !it->second.empty() ? it->second[0] : 0.0f;
        };
        std::string category;
        if (auto it = b.floats.find("__category"); it != b.floats.end() && !it->second.empty())
            category = lp.strings.text(int(it->second[0]));
        lightCategories.push_back(category);
        const int shaderMatrix = addSpace(l.shader.shaderToWorld * worldToCamera);
        float* record = &*lightRecords.insert(lightRecords.end(), kLightRecordFloats, 0.0f);
        record[kLightModule] = float(lightProgramOf[i]);
        record[kLightParamBase] = float(base);
        record[kLightAmbient] = lp.module.hasIlluminate ? 0.0f : 1.0f;
        record[kLightNonDiffuse] = flag("__nondiffuse");
        record[kLightNonSpecular] = flag("__nonspecular");
        record[kLightShaderMatrix] = float(shaderMatrix);
    }
    for (LightProgram& lp : lightPrograms) lp.tableBase = spaceRow(lp.strings);
    for (LightProgram& lp : lightPrograms)
        textureRow(lp.tableBase, lp.strings, lp.textureIds, lp.shadowIds, lp.shader->shader->name, "light");

    for (SurfaceInstance& inst : instances) {
        SurfaceProgram& p = programs[inst.program];
        inst.strings = sl::StringTable(p.lighting.strings);
        BoundParams b = bindParams(*p.shader, p.lighting, inst.instance, worldToCamera, inst.strings, result.warnings,
                                   inst.overrides, inst.overridesToCamera);
        std::map<int, std::pair<std::string, std::string>> textureIds;
        std::set<int> shadowIds;
        textureNames(*p.shader, p.lighting, inst.instance, b, inst.strings, textureIds, shadowIds);
        textureNames(*p.shader, p.gbuffer, inst.instance, b, inst.strings, textureIds, shadowIds);
        inst.uniforms = uniformBlockBytes(p.lighting, b);
        if (p.displacement) {
            // The displacement's parameters follow the surface's in the block; its strings have a row of their own.
            BoundModule d = bindModule(*p.displacement, p.displacementGBuffer, *inst.displacement, "displacement");
            inst.uniforms.resize(displacementUniformOffset(p.lighting));
            inst.uniforms.insert(inst.uniforms.end(), d.uniforms.begin(), d.uniforms.end());
            inst.displacementMatrix = d.shaderMatrix;
            inst.displacementTableBase = d.tableBase;
        }
        inst.shaderMatrix = addSpace((inst.instance ? inst.instance->shaderToWorld : scene::Matrix(1.0)) * worldToCamera);
        inst.tableBase = spaceRow(inst.strings);
        // Category rows: light i is in category c when its __category lists c (RISpec 3.2 15.6).
        for (size_t li = 0; li < frame.lights.size(); ++li)
            for (const std::string& c : inst.strings.strings()) {
                bool in = c.empty();
                std::string list = lightCategories[li];
                size_t pos = 0;
                while (!in && pos <= list.size()) {
                    size_t comma = list.find(',', pos);
                    std::string item = list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
                    item.erase(0, item.find_first_not_of(' '));
                    item.erase(item.find_last_not_of(' ') + 1);
                    if (!item.empty() && item == c) in = true;
                    if (comma == std::string::npos) break;
                    pos = comma + 1;
                }
                if (!c.empty() && c[0] == '-') in = lightCategories[li].find(c.substr(1)) == std::string::npos;
                tables.push_back(in ? 1 : 0);
            }
        textureRow(inst.tableBase, inst.strings, textureIds, shadowIds, p.shader->shader->name, "surface");
    }
    // Screen-pass instances.
    std::vector<ScreenInstance*> screenInstances;
    for (ScreenInstance& si : atmospheres) screenInstances.push_back(&si);
    if (imager) screenInstances.push_back(&*imager);
    for (ScreenInstance* si : screenInstances) {
        const ScreenProgram& sp = screenPrograms[si->program];
        const char* kind = sp.shader->shader->shaderType == sl::ShaderType::Volume ? "atmosphere" : "imager";
        si->bound = bindModule(*sp.shader, sp.module, *si->instance, kind);
        stats.screenPasses.push_back(std::string(kind) + " '" + si->instance->name + "'");
    }
    const int textureCount = int(textures.size());
    // The shadow row (docs/renderer.md): per texture slot, the index of its current -> shadow-screen
    // matrix (the next one: current -> shadow camera), -1 for a texture that is no usable shadow map.
    tables[kShadowRowEntry] = int(tables.size());
    for (const TextureFile& t : textures) {
        if (!t.shadow || !t.worldToCamera || !t.worldToScreen) {
            tables.push_back(-1);
            continue;
        }
        tables.push_back(int(matrices.size() / 16));
        putMatrix(matrices, cameraToWorld * *t.worldToScreen);
        putMatrix(matrices, cameraToWorld * *t.worldToCamera);
    }
    stats.shadowMaps.assign(shadowStats.begin(), shadowStats.end());

    // Illuminate: which lights are on for each object (RISpec 4.2.1).
    const int objectLightBase = int(tables.size());
    for (const scene::Primitive& prim : frame.primitives)
        for (size_t li = 0; li < frame.lights.size(); ++li) {
            const scene::Attributes* a = prim.attributes.get();
            const bool on = a && li < a->lightsOn.size() ? bool(a->lightsOn[li]) : frame.lights[li].onByDefault;
            tables.push_back(on ? 1 : 0);
        }

    // Each object's atmosphere instance (-1: none).
    const int objectAtmosphereBase = int(tables.size());
    tables.insert(tables.end(), objectAtmosphere.begin(), objectAtmosphere.end());

    // ---- stages (after binding: they declare the frame's textures)
    const auto compileStart = Clock::now();
    for (SurfaceProgram& p : programs) {
        const int stride = p.layout.vertex.stride;
        if (!compileStage(rendererVertexStage(stride), sl::ShaderStage::Vertex,
                          "vertex stage of '" + p.shader->shader->name + "'", p.vertexSpirv, error, cache) ||
            !compileStage(rendererDepthStage(stride), sl::ShaderStage::Fragment,
                          "depth stage of '" + p.shader->shader->name + "'", p.depthSpirv, error, cache) ||
            !compileStage(rendererGBufferStage(p.gbuffer, p.layout, gbLayout, textureCount,
                                               p.displacement ? &p.displacementGBuffer : nullptr, p.displacementMovesP),
                          sl::ShaderStage::Fragment, "G-buffer stage of '" + p.shader->shader->name + "'", p.gbufferSpirv,
                          error, cache) ||
            !compileStage(rendererLightingStage(p.lighting, p.layout, gbLayout, lightModules, textureCount,
                                                                     int(frame.lights.size())), sl::ShaderStage::Compute,
                          "lighting stage of '" + p.shader->shader->name + "'", p.lightingSpirv, error, cache))
            return fail(error);
        if (p.displacementMovesP &&
            (!compileStage(rendererTessControlStage(stride), sl::ShaderStage::TessControl,
                           "tessellation control stage of '" + p.displacement->shader->name + "'", p.tessControlSpirv, error, cache) ||
             !compileStage(rendererTessEvaluationStage(p.displacementTessellation, p.lighting, p.layout, textureCount),
                           sl::ShaderStage::TessEvaluation, "tessellation evaluation stage of '" + p.displacement->shader->name + "'",
                           p.tessEvaluationSpirv, error, cache)))
            return fail(error);
    }

    for (ScreenProgram& sp : screenPrograms) {
        const bool volume = sp.shader->shader->shaderType == sl::ShaderType::Volume;
        const std::string glsl = volume ? rendererVolumeStage(sp.module, gbLayout, textureCount)
                                        : rendererImagerStage(sp.module, textureCount);
        if (!compileStage(glsl, sl::ShaderStage::Compute,
                          std::string(volume ? "atmosphere" : "imager") + " stage of '" + sp.shader->shader->name + "'",
                          sp.spirv, error, cache))
            return fail(error);
    }
    const double stageMs = msSince(compileStart);
    stats.compileMs = frontMs + stageMs;

    // ---- geometry
    std::vector<float> vertices, objects;
    std::vector<uint32_t> indices;
    struct Draw {
        int instance, object;
        int firstVertex, firstIndex, triangles;
        bool transparent;  // Opacity or a primitive's Os below 1: drawn in the peeled layers
        SampleBounds bounds;  // where its triangles land in the frame's sample grid
    };
    std::vector<Draw> draws;
    std::vector<float> displacementBound(frame.primitives.size(), 0.0f);  // per object, in camera space
    for (size_t i = 0; i < frame.primitives.size(); ++i) {
        const scene::Primitive& prim = frame.primitives[i];
        const scene::Matrix objectToCamera = prim.objectToWorld * worldToCamera;
        if (const scene::Attributes* a = prim.attributes.get(); a && a->displacementBound.sphere > 0) {
            // Attribute "displacementbound": a length in its coordinate system, scaled to camera space.
            const std::string& space = a->displacementBound.coordinateSystem;
            scene::Matrix toCamera = objectToCamera;
            if (space == "world") toCamera = worldToCamera;
            else if (space == "camera" || space == "current") toCamera = scene::Matrix(1.0);
            else if (space == "shader" && a->displacement) toCamera = a->displacement->shaderToWorld * worldToCamera;
            else if (auto it = frame.coordinateSystems.find(space); it != frame.coordinateSystems.end()) toCamera = it->second * worldToCamera;
            double scale = 0;
            for (int r = 0; r < 3; ++r)  // the image of each axis (p * M: rows)
                scale = std::max(scale, glm::length(glm::dvec3(toCamera[0][r], toCamera[1][r], toCamera[2][r])));
            displacementBound[i] = float(a->displacementBound.sphere * scale);
        }
        putMatrix(objects, objectToCamera);
        putMatrix(objects, glm::inverse(objectToCamera));
        geometry::Dicing dicing;
        dicing.objectToCamera = objectToCamera;
        dicing.cameraToRaster = proj.cameraToRaster;
        dicing.shadingRate = prim.attributes ? prim.attributes->shadingRate : 1.0;
        // A displaced primitive is diced by length (geometry::Dicing says why); the
        // tessellation stages cut its triangles to micropolygons of the shading rate.
        const SurfaceProgram& program = programs[instances[primitiveInstance[i]].program];
        dicing.displaced = program.displacementMovesP;
        geometry::TessellationResult t = geometry::tessellate(prim, dicing);
        for (const std::string& w : t.warnings) result.warnings.push_back(w);
        if (!t.ok) return fail(t.error);
        const geometry::Mesh& mesh = t.mesh;
        if (mesh.triangleCount() == 0) continue;
        const SurfaceInstance& inst = instances[primitiveInstance[i]];
        const SurfaceProgram& p = programs[inst.program];
        const RecordLayout& vl = p.layout.vertex;
        // Records start at a multiple of the stride, so a record index addresses them.
        while (vertices.size() % vl.stride) vertices.push_back(0.0f);
        const int firstVertex = int(vertices.size() / vl.stride);
        const size_t n = mesh.vertexCount();
        vertices.resize(vertices.size() + n * vl.stride, 0.0f);
        float* rec = vertices.data() + size_t(firstVertex) * vl.stride;
        const scene::Attributes* attr = prim.attributes.get();
        // The value of a varying parameter that no primitive variable gives: the instance's.
        BoundParams defaults;
        for (const sl::RecordField& f : vl.fields) {
            auto put3 = [&](const std::vector<glm::vec3>& src) {
                for (size_t v = 0; v < n && v < src.size(); ++v)
                    for (int k = 0; k < 3; ++k) rec[v * vl.stride + f.offset + k] = src[v][k];
            };
            auto put1 = [&](const std::vector<float>& src) {
                for (size_t v = 0; v < n && v < src.size(); ++v) rec[v * vl.stride + f.offset] = src[v];
            };
            auto variable = [&](const std::string& name) -> const geometry::MeshVariable* {
                for (const geometry::MeshVariable& mv : mesh.variables)
                    if (mv.name == name) return &mv;
                return nullptr;
            };
            auto putVariable = [&](const geometry::MeshVariable& mv) {
                const int c = mv.components * mv.arraySize;
                for (size_t v = 0; v < n; ++v)
                    for (int k = 0; k < c && k < f.components; ++k) rec[v * vl.stride + f.offset + k] = mv.values[v * c + k];
            };
            auto putConstant = [&](const std::vector<float>& value) {
                for (size_t v = 0; v < n; ++v)
                    for (int k = 0; k < f.components && k < int(value.size()); ++k) rec[v * vl.stride + f.offset + k] = value[k];
            };
            if (f.name == "P") put3(mesh.P);
            else if (f.name == "N") put3(mesh.N);
            else if (f.name == "Ng") put3(mesh.Ng);
            else if (f.name == "dPdu") put3(mesh.dPdu);
            else if (f.name == "dPdv") put3(mesh.dPdv);
            else if (f.name == "u") put1(mesh.u);
            else if (f.name == "v") put1(mesh.v);
            else if (f.name == "s") put1(mesh.s);
            else if (f.name == "t") put1(mesh.t);
            else if (f.name == "Cs" || f.name == "Os") {
                if (const geometry::MeshVariable* mv = variable(f.name)) putVariable(*mv);
                else {
                    glm::dvec3 c = attr ? (f.name == "Cs" ? attr->color : attr->opacity) : glm::dvec3(1.0);
                    putConstant({float(c.x), float(c.y), float(c.z)});
                }
            } else if (f.name.rfind("param:", 0) == 0) {
                const std::string name = f.name.substr(6);
                if (const geometry::MeshVariable* mv = variable(name)) {
                    putVariable(*mv);
                } else {
                    if (defaults.floats.empty()) {
                        sl::StringTable scratch(p.lighting.strings);
                        std::vector<std::string> ignored;
                        defaults = bindParams(*p.shader, p.lighting, inst.instance, worldToCamera, scratch, ignored);
                    }
                    auto it = defaults.floats.find(name);
                    if (it != defaults.floats.end()) putConstant(it->second);
                }
            }
        }
        const int firstIndex = int(indices.size());
        for (uint32_t idx : mesh.indices) indices.push_back(idx);
        bool transparent = attr && (attr->opacity.x < 1 || attr->opacity.y < 1 || attr->opacity.z < 1);
        for (const geometry::MeshVariable& mv : mesh.variables)
            if (mv.name == "Os")
                for (float o : mv.values) transparent = transparent || o < 1.0f;
        // Chunks of a mesh, each with its bounds, so that a bucket draws only what reaches it.
        // Displaced triangles move within their displacementbound; without one, anywhere.
        for (int first = 0; first < int(mesh.triangleCount()); first += kTrianglesPerChunk) {
            const int count = std::min(kTrianglesPerChunk, int(mesh.triangleCount()) - first);
            const bool unbounded = program.displacementMovesP && displacementBound[i] <= 0;
            const SampleBounds bounds =
                unbounded ? SampleBounds::everywhere()
                          : sampleBounds(mesh, size_t(first) * 3, size_t(count) * 3, proj, sx, sy,
                                         program.displacementMovesP ? displacementBound[i] : 0.0);
            draws.push_back({primitiveInstance[i], int(i), firstVertex, firstIndex + 3 * first, count, transparent, bounds});
        }
        stats.triangles += mesh.triangleCount();
        if (program.displacementMovesP) {
            ++stats.tessellatedPrimitives;
            stats.tessellatedPatches += mesh.triangleCount();
        } else if (program.displacement) {
            ++stats.bumpedPrimitives;
        }
    }

    // ---- buckets: the sample grid in rectangles whose per-sample buffers fit the budget
    const scene::PixelFilter& filter = cam.filter;
    const FilterTable filterTable = makeFilterTable(filter, sx, sy, frame.origin);
    if (!filterTable.warning.empty()) result.warnings.push_back(filterTable.warning);
    std::vector<int32_t> cells;  // per object: shading cell width, height, smooth, its material
    int largestCell = 1;
    bool anySmooth = false;
    for (size_t i = 0; i < frame.primitives.size(); ++i) {
        const scene::Primitive& prim = frame.primitives[i];
        const ShadingCell c = shadingCell(sx, sy, prim.attributes ? prim.attributes->shadingRate : 1.0);
        const bool smooth = prim.attributes && prim.attributes->smoothInterpolation;
        cells.insert(cells.end(), {c.width, c.height, smooth ? 1 : 0, primitiveInstance[i]});
        largestCell = std::max({largestCell, c.width, c.height});
        anySmooth = anySmooth || smooth;
    }
    const size_t gbufferBytesPerSample = size_t(gbLayout.stride()) * 4;
    // G-buffer, colour, shaded, accumulated, opaque, list, peel, representative, refine, surface, nearest z, depth.
    const size_t bytesPerSample = gbufferBytesPerSample + 4 * 16 + 7 * 4;
    const VkPhysicalDeviceLimits& limits = device.properties.limits;
    BucketPlanInput bucketInput;
    bucketInput.xres = xres;
    bucketInput.yres = yres;
    bucketInput.samplesX = sx;
    bucketInput.samplesY = sy;
    bucketInput.reachX = filterTable.reachX;
    bucketInput.reachY = filterTable.reachY;
    bucketInput.align = largestCell;
    bucketInput.guard = anySmooth ? largestCell : 0;
    bucketInput.bytesPerSample = bytesPerSample;
    bucketInput.budgetBytes = kBucketBudgetBytes;
    bucketInput.maxSamples = std::min({size_t(limits.maxStorageBufferRange) / std::max<size_t>(gbufferBytesPerSample, 16),
                                       size_t(limits.maxComputeWorkGroupCount[0]) * 64});
    bucketInput.maxWidth = int(std::min({limits.maxFramebufferWidth, limits.maxViewportDimensions[0], limits.maxImageDimension2D}));
    bucketInput.maxHeight = int(std::min({limits.maxFramebufferHeight, limits.maxViewportDimensions[1], limits.maxImageDimension2D}));
    if (auto it = frame.options.user.find("limits:bucketsize"); it != frame.options.user.end() && it->second.numbers.size() >= 2) {
        bucketInput.bucketWidth = int(it->second.numbers[0]);
        bucketInput.bucketHeight = int(it->second.numbers[1]);
    }
    const BucketPlan plan = planBuckets(bucketInput);
    const size_t bucketSamples = size_t(plan.width) * plan.height;
    if (bucketSamples > bucketInput.maxSamples || plan.width > bucketInput.maxWidth || plan.height > bucketInput.maxHeight)
        return fail(frame.origin.prefix() + "a bucket of " + std::to_string(plan.width) + "x" + std::to_string(plan.height) +
                    " samples exceeds this device's limits; use a smaller Option \"limits\" \"bucketsize\"");
    stats.buckets = int(plan.buckets.size());
    stats.bucketWidth = plan.width;
    stats.bucketHeight = plan.height;
    // A bucket's output pixels at most (its samples less the margins).
    const size_t bucketPixelColumns = size_t(plan.width - 2 * plan.marginX) / sx;
    const size_t bucketPixels = bucketPixelColumns * size_t((plan.height - 2 * plan.marginY) / sy);

    // ---- GPU resources
    FrameObjects fo(device);
    auto buffer = [&](size_t bytes, VkBufferUsageFlags usage, const void* data) -> vk::Buffer* {
        fo.buffers.emplace_back();
        vk::Buffer& b = fo.buffers.back();
        if (!vk::createBuffer(device, std::max<size_t>(bytes, 16), usage, b, error)) return nullptr;
        // Buffers without data are filled or written by the GPU before they are read.
        if (data) {
            std::memcpy(b.mapped, data, bytes);
            std::memset(static_cast<char*>(b.mapped) + bytes, 0, b.size - bytes);
        }
        return &b;
    };
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    vk::Buffer* vbuf = buffer(vertices.size() * 4, storage, vertices.data());
    vk::Buffer* ibuf = buffer(indices.size() * 4, storage, indices.data());
    vk::Buffer* gbuf = buffer(bucketSamples * gbufferBytesPerSample, storage, nullptr);
    vk::Buffer* obuf = buffer(objects.size() * 4, storage, objects.data());
    vk::Buffer* mbuf = buffer(matrices.size() * 4, storage, matrices.data());
    if (tables.empty()) tables.push_back(-1);
    vk::Buffer* tbuf = buffer(tables.size() * 4, storage, tables.data());
    vk::Buffer* lbuf = buffer(lightRecords.size() * 4, storage, lightRecords.data());
    vk::Buffer* lpbuf = buffer(lightParams.size() * 4, storage, lightParams.data());
    vk::Buffer* cbuf = buffer(bucketSamples * 16, storage, nullptr);
    vk::Buffer* listbuf = buffer(bucketSamples * 4, storage, nullptr);
    vk::Buffer* peelbuf = buffer(bucketSamples * 4, storage, nullptr);  // the depth of the last peeled layer
    vk::Buffer* shadedbuf = buffer(bucketSamples * 16, storage, nullptr);
    vk::Buffer* repbuf = buffer(bucketSamples * 4, storage, nullptr);
    vk::Buffer* refinebuf = buffer(bucketSamples * 4, storage, nullptr);
    vk::Buffer* surfacebuf = buffer(bucketSamples * 4, storage, nullptr);
    vk::Buffer* countbuf = buffer(instances.size() * 6 * 4, storage, nullptr);  // two rounds
    vk::Buffer* cellbuf = buffer(cells.size() * 4, storage, cells.data());
    vk::Buffer* accumbuf = buffer(bucketSamples * 16, storage, nullptr);
    vk::Buffer* opaquebuf = buffer(bucketSamples * 16, storage, nullptr);
    vk::Buffer* zbuf = buffer(bucketSamples * 4, storage, nullptr);
    std::vector<float> weights = filterTable.weights;  // the table, then its factors (sample_passes.h)
    weights.insert(weights.end(), filterTable.across.begin(), filterTable.across.end());
    weights.insert(weights.end(), filterTable.down.begin(), filterTable.down.end());
    vk::Buffer* weightbuf = buffer(weights.size() * 4, storage, weights.data());
    vk::Buffer* rowbuf = buffer(size_t(plan.height) * bucketPixelColumns * 16, storage, nullptr);
    vk::Buffer* rowextrabuf = buffer(size_t(plan.height) * bucketPixelColumns * 8, storage, nullptr);
    vk::Buffer* pixbuf = buffer(bucketPixels * 16, storage, nullptr);  // a bucket's filtered pixels
    vk::Buffer* pixzbuf = buffer(bucketPixels * 4, storage, nullptr);
    for (vk::Buffer* b : {vbuf, ibuf, gbuf, obuf, mbuf, tbuf, lbuf, lpbuf, cbuf, listbuf, peelbuf, shadedbuf, repbuf, refinebuf, surfacebuf, countbuf,
                          cellbuf, accumbuf, opaquebuf, zbuf, weightbuf, rowbuf, rowextrabuf, pixbuf, pixzbuf})
        if (!b) return fail(error);
    for (SurfaceInstance& inst : instances) {
        vk::Buffer* u = buffer(inst.uniforms.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, inst.uniforms.data());
        if (!u) return fail(error);
        inst.ubo = *u;
    }
    for (ScreenInstance* si : screenInstances) {
        si->ubo = buffer(si->bound.uniforms.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, si->bound.uniforms.data());
        if (!si->ubo) return fail(error);
    }
    if (!vk::createDepthTarget(device, uint32_t(plan.width), uint32_t(plan.height), fo.depth, error)) return fail(error);
    fo.images.reserve(textures.size());
    auto addressMode = [](const std::string& wrap) {
        if (wrap == "periodic") return VK_SAMPLER_ADDRESS_MODE_REPEAT;
        if (wrap == "clamp") return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        if (wrap == "mirror") return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;  // "black"
    };
    for (const TextureFile& t : textures) {
        std::vector<vk::ImageLevel> levels;
        for (const TextureLevel& l : t.levels) levels.push_back({uint32_t(l.width), uint32_t(l.height), l.rgba.data()});
        fo.images.emplace_back();
        if (!vk::createSampledImage(device, levels, addressMode(t.wrapS), addressMode(t.wrapT), fo.images.back(), error))
            return fail(error);
    }
    std::vector<const vk::SampledImage*> imagePtrs;
    for (const vk::SampledImage& im : fo.images) imagePtrs.push_back(&im);

    // ---- pipelines, through the device's pipeline cache (on disk)
    vk::ComputeLayout gbufferResources(kGBufferBindingCount);
    gbufferResources.uniformBuffer = true;
    gbufferResources.pushConstantSize = sizeof(GBufferPush);
    vk::ComputeLayout lightingResources(kLightingBindingCount);
    lightingResources.uniformBuffer = true;
    lightingResources.pushConstantSize = sizeof(LightingPush);
    gbufferResources.sampledImageCount = uint32_t(textureCount);  // set 2 only when the frame binds textures
    lightingResources.sampledImageCount = uint32_t(textureCount);
    // Pipelines compile on every core (lavapipe compiles each one with LLVM).
    std::vector<std::function<bool(std::string&)>> pipelineJobs;
    for (SurfaceProgram& p : programs) {
        vk::GraphicsPipelineDesc z;
        z.vertex = p.vertexSpirv;
        z.tessControl = p.tessControlSpirv;
        z.tessEvaluation = p.tessEvaluationSpirv;
        z.fragment = p.depthSpirv;
        z.layout = gbufferResources;
        z.renderPass = fo.depth.clearPass;
        z.width = uint32_t(plan.width);
        z.height = uint32_t(plan.height);
        z.depthCompare = VK_COMPARE_OP_GREATER;  // reversed depth: 1 at the near plane
        z.cache = state.pipelineCache;
        vk::GraphicsPipelineDesc d = z;
        d.fragment = p.gbufferSpirv;
        d.renderPass = fo.depth.loadPass;
        d.depthWrite = false;
        d.depthCompare = VK_COMPARE_OP_EQUAL;  // only the visible surface writes its record
        fo.graphics.push_back(&p.depthPipeline);
        fo.graphics.push_back(&p.gbufferPipeline);
        fo.compute.push_back(&p.lightingPipeline);
        pipelineJobs.push_back([&, z](std::string& e) { return vk::createGraphicsPipeline(device, z, p.depthPipeline, e); });
        pipelineJobs.push_back([&, d](std::string& e) { return vk::createGraphicsPipeline(device, d, p.gbufferPipeline, e); });
        pipelineJobs.push_back([&](std::string& e) {
            return vk::createComputePipeline(device, p.lightingSpirv, lightingResources, p.lightingPipeline, e, "main",
                                             state.pipelineCache);
        });
    }
    vk::ComputeLayout screenResources(kScreenBindingCount);
    screenResources.uniformBuffer = true;
    screenResources.pushConstantSize = uint32_t(std::max(sizeof(VolumePush), sizeof(ImagerPush)));
    screenResources.sampledImageCount = uint32_t(textureCount);
    for (ScreenProgram& sp : screenPrograms) {
        fo.compute.push_back(&sp.pipeline);
        pipelineJobs.push_back([&](std::string& e) {
            return vk::createComputePipeline(device, sp.spirv, screenResources, sp.pipeline, e, "main", state.pipelineCache);
        });
    }
    // The sample passes (sample_passes.h), each with its set (made with the other sets).
    std::map<SamplePass, vk::ComputePipeline*> samplePipelineOf;
    std::deque<std::vector<uint32_t>> samplePassSpirv;
    vk::ComputeLayout sampleResources(kSampleBindingCount);
    sampleResources.pushConstantSize = sizeof(SamplePassPush);
    for (SamplePass pass : kSamplePasses) {
        samplePassSpirv.emplace_back();
        if (!compileStage(samplePassGlsl(pass), sl::ShaderStage::Compute, std::string(samplePassName(pass)) + " pass",
                          samplePassSpirv.back(), error, cache))
            return fail(error);
        fo.ownPipelines.emplace_back();
        vk::ComputePipeline& pipe = fo.ownPipelines.back();
        const std::vector<uint32_t>& words = samplePassSpirv.back();
        fo.compute.push_back(&pipe);
        samplePipelineOf[pass] = &pipe;
        pipelineJobs.push_back([&](std::string& e) {
            return vk::createComputePipeline(device, words, sampleResources, pipe, e, "main", state.pipelineCache);
        });
    }
    if (!runOnEveryCore(pipelineJobs, error)) return fail(error);
    stats.graphicsPipelines = 2 * int(programs.size());
    stats.computePipelines = int(programs.size() + screenPrograms.size());

    // Descriptor sets: one per surface instance for each pass (its uniform block differs).
    const vk::Buffer* gbufferBindings[kGBufferBindingCount] = {};  // a binding left unfilled is reported missing
    gbufferBindings[kGBufferBindVertices] = vbuf;
    gbufferBindings[kGBufferBindIndices] = ibuf;
    gbufferBindings[kGBufferBindGBuffer] = gbuf;
    gbufferBindings[kGBufferBindObjects] = obuf;
    gbufferBindings[kGBufferBindMatrices] = mbuf;
    gbufferBindings[kGBufferBindTables] = tbuf;
    gbufferBindings[kGBufferBindPeel] = peelbuf;
    const vk::Buffer* lightingBindings[kLightingBindingCount] = {};
    lightingBindings[kLightingBindGBuffer] = gbuf;
    lightingBindings[kLightingBindLists] = listbuf;
    lightingBindings[kLightingBindColor] = cbuf;
    lightingBindings[kLightingBindObjects] = obuf;
    lightingBindings[kLightingBindMatrices] = mbuf;
    lightingBindings[kLightingBindTables] = tbuf;
    lightingBindings[kLightingBindLights] = lbuf;
    lightingBindings[kLightingBindLightParams] = lpbuf;
    std::vector<size_t> gbufferSet(instances.size()), lightingSet(instances.size());
    for (size_t k = 0; k < instances.size(); ++k) {
        const SurfaceProgram& p = programs[instances[k].program];
        fo.sets.emplace_back();
        if (!vk::createStorageBufferSet(device, p.gbufferPipeline, gbufferBindings, fo.sets.back(), error, &instances[k].ubo, imagePtrs))
            return fail(error);
        gbufferSet[k] = fo.sets.size() - 1;
        fo.sets.emplace_back();
        if (!vk::createStorageBufferSet(device, p.lightingPipeline, lightingBindings, fo.sets.back(), error, &instances[k].ubo, imagePtrs))
            return fail(error);
        lightingSet[k] = fo.sets.size() - 1;
    }
    for (ScreenInstance* si : screenInstances) {
        const bool volume = screenPrograms[si->program].shader->shader->shaderType == sl::ShaderType::Volume;
        // The screen passes share a layout: a binding a pass leaves unused gets any buffer.
        const vk::Buffer* atmosphereBindings[kScreenBindingCount];
        std::fill(std::begin(atmosphereBindings), std::end(atmosphereBindings), gbuf);
        atmosphereBindings[kAtmosphereBindGBuffer] = gbuf;
        atmosphereBindings[kAtmosphereBindColor] = shadedbuf;
        atmosphereBindings[kAtmosphereBindObjects] = obuf;
        atmosphereBindings[kAtmosphereBindMatrices] = mbuf;
        atmosphereBindings[kAtmosphereBindTables] = tbuf;
        const vk::Buffer* imagerBindings[kScreenBindingCount];
        std::fill(std::begin(imagerBindings), std::end(imagerBindings), pixbuf);
        imagerBindings[kImagerBindPixels] = pixbuf;
        imagerBindings[kImagerBindObjects] = obuf;
        imagerBindings[kImagerBindMatrices] = mbuf;
        imagerBindings[kImagerBindTables] = tbuf;
        fo.sets.emplace_back();
        if (!vk::createStorageBufferSet(device, screenPrograms[si->program].pipeline, volume ? atmosphereBindings : imagerBindings,
                                        fo.sets.back(), error, si->ubo, imagePtrs))
            return fail(error);
        si->set = fo.sets.size() - 1;
    }
    // The sample passes: one set of bindings for them all.
    const vk::Buffer* sampleBindings[kSampleBindingCount];
    sampleBindings[kBindGBuffer] = gbuf;
    sampleBindings[kBindColor] = cbuf;
    sampleBindings[kBindRepresentative] = repbuf;
    sampleBindings[kBindCounts] = countbuf;
    sampleBindings[kBindLists] = listbuf;
    sampleBindings[kBindCells] = cellbuf;
    sampleBindings[kBindAccum] = accumbuf;
    sampleBindings[kBindOpaque] = opaquebuf;
    sampleBindings[kBindNearestZ] = zbuf;
    sampleBindings[kBindWeights] = weightbuf;
    sampleBindings[kBindPixels] = pixbuf;
    sampleBindings[kBindPixelZ] = pixzbuf;
    sampleBindings[kBindShaded] = shadedbuf;
    sampleBindings[kBindRefine] = refinebuf;
    sampleBindings[kBindSurface] = surfacebuf;
    sampleBindings[kBindRows] = rowbuf;
    sampleBindings[kBindRowExtras] = rowextrabuf;
    std::map<SamplePass, std::pair<vk::ComputePipeline*, size_t>> samplePipelines;  // pipeline, set
    for (const auto& [pass, pipe] : samplePipelineOf) {
        fo.sets.emplace_back();
        if (!vk::createStorageBufferSet(device, *pipe, sampleBindings, fo.sets.back(), error)) return fail(error);
        samplePipelines[pass] = {pipe, fo.sets.size() - 1};
    }
    stats.computePipelines += int(fo.ownPipelines.size());
    stats.setupMs = msSince(setupStart) - stageMs;

    // ---- per bucket: depth pre-pass and G-buffer pass, shading, compositing, the filter
    GBufferPush push{};
    push.width = plan.width;
    push.height = plan.height;
    // A pipeline and its descriptor sets fo.sets[set] (set 2 only when the frame binds textures).
    auto bindPipeline = [&](VkCommandBuffer cmd, VkPipelineBindPoint point, const vk::ComputePipeline& pipe, size_t set) {
        vkCmdBindPipeline(cmd, point, pipe.pipeline);
        const vk::DescriptorSet& ds = fo.sets[set];
        const VkDescriptorSet sets[3] = {ds.set, ds.uniformSet, ds.imageSet};
        const uint32_t count = pipe.sampledImageCount ? 3 : pipe.uniformBuffer ? 2 : 1;
        vkCmdBindDescriptorSets(cmd, point, pipe.layout, 0, count, sets, 0, nullptr);
    };
    const Bucket* bucket = nullptr;
    auto recordDraws = [&](VkCommandBuffer cmd, bool depthOnly, int layer) {
        VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        begin.renderPass = depthOnly ? fo.depth.clearPass : fo.depth.loadPass;
        begin.framebuffer = depthOnly ? fo.depth.clearFramebuffer : fo.depth.loadFramebuffer;
        begin.renderArea = {{0, 0}, {uint32_t(plan.width), uint32_t(plan.height)}};
        VkClearValue clear{};
        clear.depthStencil = {0.0f, 0};
        begin.clearValueCount = 1;
        begin.pClearValues = &clear;
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        for (const Draw& d : draws) {
            // Transparent layers draw the opaque surfaces' depth (so nothing behind them is
            // peeled) and the transparent surfaces peeled against the layer before.
            if (layer == 0 ? d.transparent : !d.transparent && !depthOnly) continue;
            if (!d.bounds.overlaps(bucket->originX, bucket->originY, bucket->originX + plan.width, bucket->originY + plan.height))
                continue;
            const SurfaceInstance& inst = instances[d.instance];
            const SurfaceProgram& p = programs[inst.program];
            const vk::GraphicsPipeline& pipe = depthOnly ? p.depthPipeline : p.gbufferPipeline;
            bindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipe, gbufferSet[d.instance]);
            push.firstVertex = d.firstVertex;
            push.firstIndex = d.firstIndex;
            push.objectId = d.object;
            push.materialId = d.instance;
            push.vertexStride = p.layout.vertex.stride;
            push.shaderMatrix = inst.shaderMatrix;
            push.stringTableBase = inst.tableBase;
            const scene::Attributes* attr = frame.primitives[d.object].attributes.get();
            push.oneSided = attr && !attr->twoSided ? 1 : 0;
            push.tessellationScale = float(1.0 / (sx * std::sqrt(std::max(attr ? attr->shadingRate : 1.0, 1e-4))));
            push.displacementBound = displacementBound[d.object];
            push.displacementMatrix = inst.displacementMatrix;
            push.displacementTableBase = inst.displacementTableBase;
            push.peel = layer > 0 && d.transparent ? 1 : 0;
            vkCmdPushConstants(cmd, pipe.layout, pipe.stages, 0, sizeof push, &push);
            // Tessellated patches go in small batches: lavapipe silently drops the patches of a
            // draw beyond its budget of generated vertices (seen with 850 patches at level 16,
            // and 8 at level 64); docs/renderer.md.
            const int batch = p.displacementMovesP ? kPatchesPerDraw : d.triangles;
            for (int first = 0; first < d.triangles; first += batch)
                vkCmdDraw(cmd, uint32_t(3 * std::min(batch, d.triangles - first)), 1, uint32_t(3 * first), 0);
        }
        vkCmdEndRenderPass(cmd);
    };
    SamplePassPush sp{};
    sp.width = plan.width;
    sp.height = plan.height;
    sp.frameWidth = W;
    sp.frameHeight = H;
    sp.stride = gbLayout.stride();
    const sl::RecordField* pField = gbLayout.common.find("P");
    sp.zOffset = pField ? pField->offset + 2 : -1;
    sp.materials = int(instances.size());
    sp.samplesX = sx;
    sp.samplesY = sy;
    sp.reachX = filterTable.reachX;
    sp.reachY = filterTable.reachY;
    auto samplePass = [&](VkCommandBuffer cmd, SamplePass pass) {
        const auto& [pipe, set] = samplePipelines[pass];
        bindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, *pipe, set);
        vkCmdPushConstants(cmd, pipe->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof sp, &sp);
        unsigned groups[3];
        samplePassGroups(pass, sp, groups);
        vkCmdDispatch(cmd, groups[0], groups[1], groups[2]);
    };
    auto computeToCompute = [](VkCommandBuffer cmd) {
        vk::writesToShaders(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                            VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    };
    // One screen pass: instance `si` with its push constants over a grid of groups.
    auto screenPass = [&](VkCommandBuffer cmd, const ScreenInstance& si, const void* pushData, uint32_t pushSize,
                          uint32_t groupsX, uint32_t groupsY) {
        const vk::ComputePipeline& pipe = screenPrograms[si.program].pipeline;
        bindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe, si.set);
        vkCmdPushConstants(cmd, pipe.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushSize, pushData);
        vkCmdDispatch(cmd, groupsX, groupsY, 1);
    };
    auto bits = [](float f) {
        uint32_t u;
        std::memcpy(&u, &f, 4);
        return u;
    };
    // One submission, its time added to `into` (on lavapipe, what the GPU took). It starts by
    // making the writes of the submissions before it visible: the passes run one after another.
    auto timed = [&](double& into, const std::function<void(VkCommandBuffer)>& record) {
        constexpr VkPipelineStageFlags passes =
            VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
        const auto t0 = Clock::now();
        const bool ok = vk::submitAndWait(device, [&](VkCommandBuffer cmd) {
            vk::writesToShaders(cmd, passes, passes);
            record(cmd);
        }, error);
        into += msSince(t0);
        return ok;
    };
    // Instance k's lighting pass over `count` shading points of the lists from `first`.
    auto dispatchLighting = [&](VkCommandBuffer cmd, int k, int first, int count) {
        const SurfaceInstance& inst = instances[k];
        const SurfaceProgram& p = programs[inst.program];
        bindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.lightingPipeline, lightingSet[k]);
        LightingPush lp{};
        lp.listOffset = first;
        lp.count = count;
        lp.lightCount = int(frame.lights.size());
        lp.shaderMatrix = inst.shaderMatrix;
        lp.stringTableBase = inst.tableBase;
        lp.stringCount = int(inst.strings.size());
        lp.objectLightBase = objectLightBase;
        for (size_t m = 0; m < lightPrograms.size(); ++m) lp.lightModuleBase[m] = lightPrograms[m].tableBase;
        vkCmdPushConstants(cmd, p.lightingPipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof lp, &lp);
        vkCmdDispatch(cmd, uint32_t((count + 63) / 64), 1, 1);
    };
    const bool anyTransparent = std::any_of(draws.begin(), draws.end(), [](const Draw& d) { return d.transparent; });
    Image& img = result.image;
    img.width = xres;
    img.height = yres;
    img.rgba.assign(size_t(xres) * yres * 4, 0.0f);
    img.z.assign(size_t(xres) * yres, std::numeric_limits<float>::infinity());
    int32_t* counts = static_cast<int32_t*>(countbuf->mapped);
    const int materialCount = int(instances.size());
    for (const Bucket& b : plan.buckets) {
        bucket = &b;
        const glm::mat4 clip = bucketClip(proj.cameraToClip, W, H, plan, b);
        std::memcpy(push.cameraToClip, &clip[0][0], sizeof push.cameraToClip);
        sp.originX = b.originX;
        sp.originY = b.originY;
        sp.pixelX0 = b.pixelX0;
        sp.pixelY0 = b.pixelY0;
        sp.pixelsWide = b.pixelsWide;
        sp.pixelsHigh = b.pixelsHigh;
        int layers = 0;
        for (int layer = 0; layer <= (anyTransparent ? kMaxTransparentLayers : 0); ++layer) {
            sp.layer = layer;
            if (!timed(stats.depthMs, [&](VkCommandBuffer cmd) {
                    // Every sample starts as "no surface" (material -1).
                    vkCmdFillBuffer(cmd, gbuf->buffer, 0, VK_WHOLE_SIZE, bits(-1.0f));
                    if (layer == 0) {
                        // Reversed depth lies in [0, 1]: nothing is peeled yet.
                        vkCmdFillBuffer(cmd, peelbuf->buffer, 0, VK_WHOLE_SIZE, bits(2.0f));
                        vkCmdFillBuffer(cmd, zbuf->buffer, 0, VK_WHOLE_SIZE, bits(std::numeric_limits<float>::infinity()));
                        vkCmdFillBuffer(cmd, accumbuf->buffer, 0, VK_WHOLE_SIZE, 0);
                        vkCmdFillBuffer(cmd, opaquebuf->buffer, 0, VK_WHOLE_SIZE, 0);
                    }
                    vk::writesToShaders(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                        VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
                    recordDraws(cmd, true, layer);
                }))
                return fail(error);
            std::memset(counts, 0, size_t(materialCount) * 6 * 4);
            if (!timed(stats.gbufferMs, [&](VkCommandBuffer cmd) {
                    vkCmdFillBuffer(cmd, refinebuf->buffer, 0, VK_WHOLE_SIZE, 0);
                    recordDraws(cmd, false, layer);
                }) ||
                !timed(stats.sharingMs, [&](VkCommandBuffer cmd) {
                    samplePass(cmd, SamplePass::Surfaces);
                    computeToCompute(cmd);
                    samplePass(cmd, SamplePass::Elect);
                    vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
                }))
                return fail(error);

            // ---- pixel lists: each material's shading points, after those of the materials before it
            // (round 0: the cells' representatives; round 1: the refinement's, after them).
            int total = 0;
            std::vector<std::pair<int, int>> listRange(instances.size());
            auto lists = [&](int round) {
                int* c = counts + 3 * materialCount * round;
                for (int k = 0; k < materialCount; ++k) {
                    listRange[k] = {total, c[k]};
                    c[2 * materialCount + k] = total;
                    total += c[k];
                }
            };
            lists(0);
            if (layer > 0 && total == 0) break;  // nothing more to peel
            ++layers;
            // A round of shading points: scattered into the lists, then each material's lighting dispatch.
            auto shade = [&](int round) {
                sp.round = round;
                return timed(stats.sharingMs, [&](VkCommandBuffer cmd) { samplePass(cmd, SamplePass::Scatter); }) &&
                       timed(stats.lightingMs, [&](VkCommandBuffer cmd) {
                           for (int k = 0; k < materialCount; ++k)
                               if (listRange[k].second) dispatchLighting(cmd, k, listRange[k].first, listRange[k].second);
                       });
            };
            if (!shade(0) || !timed(stats.sharingMs, [&](VkCommandBuffer cmd) {
                    samplePass(cmd, SamplePass::Contrast);
                    computeToCompute(cmd);
                    samplePass(cmd, SamplePass::Refine);
                    vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
                }))
                return fail(error);
            const int cellPoints = total;
            lists(1);
            stats.refinedPoints += size_t(total - cellPoints);
            if (total > cellPoints && !shade(1)) return fail(error);
            stats.shadingPoints += size_t(total);

            // ---- every sample's colour, each object's atmosphere over it, then into the layers
            if (!timed(stats.sharingMs, [&](VkCommandBuffer cmd) { samplePass(cmd, SamplePass::Spread); }) ||
                !timed(stats.atmosphereMs, [&](VkCommandBuffer cmd) {
                    for (size_t k = 0; k < atmospheres.size(); ++k) {
                        const ScreenInstance& si = atmospheres[k];
                        VolumePush vp{plan.width * plan.height, objectAtmosphereBase, int(k), si.bound.tableBase,
                                      si.bound.shaderMatrix};
                        screenPass(cmd, si, &vp, sizeof vp, uint32_t((vp.count + 63) / 64), 1);
                        computeToCompute(cmd);
                    }
                }) ||
                !timed(stats.resolveMs, [&](VkCommandBuffer cmd) { samplePass(cmd, SamplePass::Composite); }))
                return fail(error);
        }
        stats.layers = std::max(stats.layers, layers);

        // ---- the pixel filter over the bucket's samples, then the frame's imager over its pixels
        if (!timed(stats.resolveMs, [&](VkCommandBuffer cmd) {
                if (filterTable.separable) {
                    samplePass(cmd, SamplePass::ResolveRows);
                    computeToCompute(cmd);
                    samplePass(cmd, SamplePass::ResolveColumns);
                } else {
                    samplePass(cmd, SamplePass::Resolve);
                }
                vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
            }))
            return fail(error);
        if (imager && !timed(stats.imagerMs, [&](VkCommandBuffer cmd) {
                ImagerPush ip{b.pixelsWide, b.pixelsHigh, imager->bound.tableBase, imager->bound.shaderMatrix,
                              b.pixelX0, b.pixelY0};
                screenPass(cmd, *imager, &ip, sizeof ip, uint32_t((b.pixelsWide + 7) / 8), uint32_t((b.pixelsHigh + 7) / 8));
                vk::shaderWritesToHost(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
            }))
            return fail(error);
        const auto t0 = Clock::now();
        const float* pixels = static_cast<const float*>(pixbuf->mapped);
        const float* pixelZ = static_cast<const float*>(pixzbuf->mapped);
        for (int y = 0; y < b.pixelsHigh; ++y) {
            const size_t to = size_t(b.pixelY0 + y) * xres + b.pixelX0, from = size_t(y) * b.pixelsWide;
            std::memcpy(&img.rgba[to * 4], pixels + from * 4, size_t(b.pixelsWide) * 16);
            std::memcpy(&img.z[to], pixelZ + from, size_t(b.pixelsWide) * 4);
        }
        stats.resolveMs += msSince(t0);
    }
    result.ok = true;
    return result;
}

}  // namespace

FrameResult Renderer::render(const scene::Frame& frame, const std::string& baseDir) {
    return renderFrame(*state_, frame, baseDir);
}

}  // namespace shadetree::render

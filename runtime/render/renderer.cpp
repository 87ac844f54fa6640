#include "renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "runtime/render/frame_renderer.h"

namespace shadetree::render {

void putMatrix(std::vector<float>& out, const scene::Matrix& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out.push_back(static_cast<float>(m[c][r]));
}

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
    // SPIR-V by what produced it: the tools, the options, the stage and the GLSL (the format tag
    // changes when our own compile step would give other words).
    const std::string source = "shadetree-spirv-3 optimized " + sl::spirvToolVersions() + "\n" +
                               sl::stageSuffix(stage) + "\n" + text;
    if (std::optional<std::vector<uint32_t>> cached = cache.loadSpirv(source)) {
        words = std::move(*cached);
        return true;
    }
    // Optimised once here, and cached: lavapipe spends three times as long
    // turning the unoptimised SPIR-V of a large stage into a pipeline, every run.
    sl::SpirvOptions options;
    options.optimize = true;
    sl::SpirvResult r = sl::compileGlslToSpirv(text, stage, options);
    if (r.ok) cache.storeSpirv(source, r.words);
    if (!r.ok) {
        error = "internal error: the " + what + " does not compile:";
        for (const sl::GlslMessage& m : r.messages) error += "\n  " + m.file + ":" + std::to_string(m.line) + ": " + m.message;
        if (r.messages.empty()) error += "\n" + r.log;
        return false;
    }
    words = std::move(r.words);
    return true;
}

Renderer::Renderer(const vk::Device& device, RenderOptions options)
    : state_(std::make_unique<RendererState>(device, std::move(options))) {}
Renderer::~Renderer() = default;

FrameResult Renderer::render(const scene::Frame& frame, const std::string& baseDir, const std::string& outputVariable,
                             const FrameHints& hints) {
    return FrameRenderer(*state_, frame, baseDir, outputVariable, hints).run();
}

namespace {

// Relative entries resolve from the working folder (RenderMan's rule: renders run where the
// RIB's relative names make sense), then from the RIB's folder; the project's shaders last.
std::vector<std::string> shaderSearchPath(const scene::Frame& frame, const std::string& baseDir, const std::string& projectDir) {
    std::vector<std::string> searchPath;
    for (const std::string& p : frame.options.shaderPath) {
        searchPath.push_back(p);
        if (!std::filesystem::path(p).is_absolute()) searchPath.push_back((std::filesystem::path(baseDir) / p).string());
    }
    searchPath.push_back(baseDir);
    if (!projectDir.empty()) searchPath.push_back(projectDir);
    return searchPath;
}

scene::ValueType valueTypeOf(sl::BaseType b) {
    switch (b) {
        case sl::BaseType::Color: return scene::ValueType::Color;
        case sl::BaseType::Point: return scene::ValueType::Point;
        case sl::BaseType::Vector: return scene::ValueType::Vector;
        case sl::BaseType::Normal: return scene::ValueType::Normal;
        case sl::BaseType::String: return scene::ValueType::String;
        case sl::BaseType::Matrix: return scene::ValueType::Matrix;
        default: return scene::ValueType::Float;
    }
}

}  // namespace

std::vector<ShaderEdit> Renderer::changedShaders(bool& saving) {
    std::vector<ShaderEdit> edits;
    saving = false;
    for (const auto& [searchPath, library] : state_->libraries) {
        const ShaderLibrary::Changes changes = library->changed();
        for (const std::string& name : changes.names) edits.push_back({name, library.get()});
        saving = saving || changes.saving;
    }
    return edits;
}

std::shared_ptr<ShaderAttempt> Renderer::compileShader(const ShaderEdit& edit) const {
    return std::make_shared<ShaderAttempt>(edit.library->compileAgain(edit.name));
}

std::string Renderer::installShader(const ShaderEdit& edit, std::shared_ptr<ShaderAttempt> attempt) {
    std::string error = attempt->shader ? std::string() : attempt->error;
    edit.library->install(edit.name, std::move(*attempt));
    return error;
}

bool Renderer::shaderParameters(const scene::Frame& frame, const std::string& baseDir, const std::string& name,
                                std::vector<ShaderParameter>& parameters, std::string& error) {
    ShaderLibrary& library = state_->library(shaderSearchPath(frame, baseDir, state_->options.projectShaderDir));
    const CompiledShader* c = library.find(name, error);
    if (!c) return false;
    parameters.clear();
    for (const sl::VarDecl& p : c->shader->params) {
        const sl::Symbol& sym = *p.symbol;
        ShaderParameter out;
        out.name = sym.name;
        out.type = valueTypeOf(sym.type.base);
        out.arrayLength = sym.type.arrayLength;
        out.isUniform = sym.variability == sl::Variability::Uniform;
        out.isOutput = sym.isOutput;
        const sl::BindValue v = sl::evaluateParameter(*c->shader, sym.name, {});
        out.hasDefault = !v.isError();
        out.defaultNumbers.assign(v.numbers.begin(), v.numbers.end());
        out.defaultStrings = v.strings;
        parameters.push_back(std::move(out));
    }
    return true;
}

FrameRenderer::FrameRenderer(RendererState& s, const scene::Frame& f, const std::string& dir, const std::string& aov,
                             const FrameHints& h)
    : state(s), device(s.device), frame(f), cam(f.camera), baseDir(dir), outputVariable(aov), hints(h), stats(result.stats),
      fo(s.device, *s.buffers) {}

FrameRenderer::~FrameRenderer() {
    std::string ignored;  // a frame that failed before it needed them
    if (pipelinesPending) state.pipelines->finishBackground(ignored);
}

bool FrameRenderer::fail(std::string e) {
    result.ok = false;
    result.error = std::move(e);
    return false;
}

FrameKnobs frameKnobs(const scene::Frame& frame, std::vector<std::string>& warnings) {
    FrameKnobs k;
    // The option's number when it is one and `valid` holds, else a warning and the default.
    auto number = [&](const char* name, auto valid, double fallback, const char* what) {
        auto it = frame.options.user.find(name);
        if (it == frame.options.user.end()) return fallback;
        const scene::Value& v = it->second;
        if (v.numbers.size() == 1 && std::isfinite(v.numbers[0]) && valid(v.numbers[0])) return v.numbers[0];
        char text[256];
        std::snprintf(text, sizeof text, "Option \"shadetree\" \"%s\" must be %s; the default (%g) is used",
                      std::strchr(name, ':') + 1, what, fallback);
        warnings.push_back((v.origin.file.empty() ? frame.origin : v.origin).prefix() + text);
        return fallback;
    };
    k.shadowSamples = int(number(kOptionShadowSamples, [](double x) { return x >= 1 && x <= 256 && x == std::floor(x); }, 0,
                                 "a whole number from 1 to 256"));
    k.chordError = number(kOptionTessellationError, [](double x) { return x > 0; }, k.chordError, "above 0 pixels");
    k.uniformDice = number(kOptionUniformDice, [](double x) { return x == 0 || x == 1; }, 0, "0 or 1") != 0;
    k.gbufferPrecision = int(number(kOptionGBufferPrecision, [](double x) { return x == 16 || x == 32; }, 32, "16 or 32"));
    k.depthPrepass = number(kOptionDepthPrepass, [](double x) { return x == 0 || x == 1; }, 0, "0 or 1") != 0;
    return k;
}

FrameResult FrameRenderer::run() {
    start = Clock::now();
    knobs = frameKnobs(frame, result.warnings);
    if (!planSampleGrid() || !findShaders()) return result;
    layOutGBuffer();
    setupStart = Clock::now();
    frontMs = msSince(start);  // parsing and emitting the modules
    bindInstances();
    if (!compileStages() || !buildGeometry() || !planFrameBuckets() || !createBuffers() || !createImages() ||
        !createPipelines() || !createDescriptorSets())
        return result;
    stats.setupMs = msSince(setupStart) - stageMs;
    if (!renderBuckets()) return result;
    keepGBuffer();
    stats.frameMs = msSince(start);
    result.ok = true;
    return std::move(result);
}

// The sample grid: pixels times PixelSamples (at most kMaxPixelSamples a side), and the projection.
bool FrameRenderer::planSampleGrid() {
    xres = cam.xResolution;
    yres = cam.yResolution;
    if (xres <= 0 || yres <= 0 || xres > 16384 || yres > 16384)
        return fail(frame.origin.prefix() + "image size " + std::to_string(xres) + "x" + std::to_string(yres) + " is not supported");
    sx = std::clamp(int(std::ceil(cam.pixelSamplesX)), 1, kMaxPixelSamples);
    sy = std::clamp(int(std::ceil(cam.pixelSamplesY)), 1, kMaxPixelSamples);
    if (cam.pixelSamplesX > kMaxPixelSamples || cam.pixelSamplesY > kMaxPixelSamples) {
        char text[160];
        std::snprintf(text, sizeof text, "PixelSamples %g %g is more than %d per direction; %d %d are used", cam.pixelSamplesX,
                      cam.pixelSamplesY, kMaxPixelSamples, sx, sy);
        result.warnings.push_back(frame.origin.prefix() + text);
    }
    W = xres * sx;
    H = yres * sy;
    stats.samplesX = sx;
    stats.samplesY = sy;
    proj = makeProjection(cam, xres, yres);
    return true;
}

// NAME.sl along the search path, which must hold a shader of `type`; null with `error` set (at `origin`) if not.
const CompiledShader* FrameRenderer::findShader(const std::string& name, sl::ShaderType type, const scene::Origin& origin) {
    const CompiledShader* c = library->find(name, error);
    if (!c) {
        error = origin.prefix() + error;
        return nullptr;
    }
    // The compiler's warnings, once per renderer (a shader is compiled once).
    if (state.shadersWarned.insert(c).second)
        result.warnings.insert(result.warnings.end(), c->warnings.begin(), c->warnings.end());
    if (c->shader->shaderType != type) {
        const std::string wanted = sl::shaderTypeName(type);
        error = origin.prefix() + "'" + name + "' is a " + sl::shaderTypeName(c->shader->shaderType) + " shader, not " +
                (type == sl::ShaderType::Imager ? "an " : "a ") + wanted + " shader";
        return nullptr;
    }
    return c;
}

// The screen program of `si`, made on first use; -1 (with `error` set) when its shader is not found.
int FrameRenderer::screenProgram(const scene::ShaderInstance& si, sl::ShaderType type) {
    const CompiledShader* c = findShader(si.name, type, si.origin);
    if (!c) return -1;
    if (auto it = screenProgramByName.find(si.name); it != screenProgramByName.end()) return it->second;
    ScreenProgram sp;
    sp.shader = c;
    sp.module = state.module(*c, sl::EmitMode::NoDerivatives);
    screenProgramByName[si.name] = int(screenPrograms.size());
    screenPrograms.push_back(std::move(sp));
    return int(screenPrograms.size()) - 1;
}

// The shaders the frame uses: a program per surface (with its displacement) and an instance per
// distinct parameter binding; the light programs; the atmosphere and imager screen programs.
bool FrameRenderer::findShaders() {
    library = &state.library(shaderSearchPath(frame, baseDir, state.options.projectShaderDir));
    return findSurfaces() && findLights() && findScreenPrograms();
}

// A program per surface (with its displacement) and an instance per distinct parameter binding.
bool FrameRenderer::findSurfaces() {
    std::map<std::string, int> programByName;
    std::map<std::pair<const scene::ShaderInstance*, const scene::ShaderInstance*>, int> instanceOf;  // (surface, displacement)
    primitiveInstance.assign(frame.primitives.size(), -1);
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
    return true;
}

// The light programs (at most 10 different light shaders), each emitted with its prefix.
bool FrameRenderer::findLights() {
    std::map<std::string, int> lightProgramByName;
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
            lp.module = state.module(*c, sl::EmitMode::NoDerivatives, "L" + std::to_string(lightPrograms.size()) + "_");
            lp.strings = sl::StringTable(lp.module.strings);
            lightProgramByName[name] = int(lightPrograms.size());
            lightPrograms.push_back(std::move(lp));
        }
        lightProgramOf.push_back(lightProgramByName[name]);
    }
    for (const LightProgram& lp : lightPrograms) lightModules.push_back(&lp.module);

    return true;
}

// The atmosphere and imager screen programs and their instances.
bool FrameRenderer::findScreenPrograms() {
    std::map<const scene::ShaderInstance*, int> atmosphereOf;
    objectAtmosphere.assign(frame.primitives.size(), -1);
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
    if (frame.imager) {
        imager.emplace();
        imager->program = screenProgram(*frame.imager, sl::ShaderType::Imager);
        if (imager->program < 0) return fail(error);
        imager->instance = frame.imager.get();
    }
    return true;
}

// Whether the output variable is a global or an output parameter of some surface of the frame
// (else its image is 0: a misspelt name, most likely).
bool FrameRenderer::outputVariableKnown() const {
    const std::string& v = outputVariable;
    if (v.empty() || v == "Ci" || v == "Oi" || storableGlobal(v)) return true;
    for (const SurfaceProgram& p : programs)
        for (const sl::ParamMember& pm : p.lighting.params)
            if (pm.rslName == v && pm.isOutput) return true;
    return false;
}

// The frame's output variables (this render's and those hints.outputVariables names) that are
// globals the G-buffer can hold (render_stages.h: storableGlobal), in one order whichever of them
// this render is for: Ci and Oi come from shading, a parameter from the lighting pass.
std::vector<std::string> FrameRenderer::storedOutputGlobals() const {
    std::vector<std::string> globals;
    for (const std::string& v : hints.outputVariables)
        if (storableGlobal(v)) globals.push_back(v);
    if (storableGlobal(outputVariable)) globals.push_back(outputVariable);
    std::sort(globals.begin(), globals.end());
    globals.erase(std::unique(globals.begin(), globals.end()), globals.end());
    return globals;
}

// Each program's modules and vertex/per-material layouts, and the frame's G-buffer: the globals some surface reads.
void FrameRenderer::layOutGBuffer() {
    const std::vector<std::string> storedOutputs = storedOutputGlobals();
    std::vector<std::string> gbufferGlobals;
    int maxExtras = 0;
    for (SurfaceProgram& p : programs) {
        p.gbuffer = state.module(*p.shader, sl::EmitMode::Derivatives);
        p.lighting = state.module(*p.shader, sl::EmitMode::NoDerivatives);
        if (p.displacement) {
            p.displacementGBuffer = state.module(*p.displacement, sl::EmitMode::Derivatives, "D_");
            p.displacementTessellation = state.module(*p.displacement, sl::EmitMode::NoDerivatives, "D_");
        }
        p.layout = materialLayout(p.gbuffer, p.lighting, p.displacement ? &p.displacementGBuffer : nullptr,
                                  storedOutputs);
        maxExtras = std::max(maxExtras, p.layout.extras.stride);
        for (const std::string& g : render::gbufferGlobals(p.lighting))
            if (std::find(gbufferGlobals.begin(), gbufferGlobals.end(), g) == gbufferGlobals.end()) gbufferGlobals.push_back(g);
    }
    // An output variable that is a global some surface does not read is stored for it.
    for (const std::string& g : storedOutputs)
        if (std::find(gbufferGlobals.begin(), gbufferGlobals.end(), g) == gbufferGlobals.end()) gbufferGlobals.push_back(g);
    // The lights see the surface normal when any light reads N.
    for (const LightProgram& lp : lightPrograms)
        if (std::find(lp.module.globals.begin(), lp.module.globals.end(), "N") != lp.module.globals.end() &&
            std::find(gbufferGlobals.begin(), gbufferGlobals.end(), "N") == gbufferGlobals.end())
            gbufferGlobals.push_back("N");
    result.outputVariableKnown = outputVariableKnown();
    gbLayout = gbufferLayout(gbufferGlobals, maxExtras, knobs.gbufferPrecision);
    stats.gbufferFloatsPerSample = gbLayout.stride();
    stats.gbufferUsedFloatsPerSample = gbLayout.usedFloats();
    stats.everyGlobalFloatsPerSample = everyGlobalFloats();
    for (const sl::RecordField& f : gbLayout.common.fields)
        stats.gbufferFields.push_back(f.name + (gbLayout.isHalf(f.name) ? " (16-bit)" : ""));
    if (maxExtras) stats.gbufferFields.push_back("per-material (" + std::to_string(maxExtras) + " floats)");
    stats.materials = int(instances.size());
    stats.lights = int(frame.lights.size());
}

// Which of the scene's buffers, as bound, fit in their uniform views (an object's matrices
// are 32 floats, its Illuminate rows are in the tables).
ViewedBuffers FrameRenderer::buffersInViews() const {
    auto fits = [](size_t floats) { return floats * 4 <= size_t(kUniformViewBytes); };
    return {fits(frame.primitives.size() * 32), fits(matrices.size()), fits(std::max<size_t>(tables.size(), 1)),
            fits(lightRecords.size()), fits(lightParams.size())};
}

namespace {

// The byte ranges of the instance uniform block (set kUniformSet, binding kUniformBinding) that any
// of `modules` reads, each from a member's offset to the next member's (the last to the end).
std::vector<std::pair<uint32_t, uint32_t>> uniformRangesRead(std::initializer_list<const std::vector<uint32_t>*> modules) {
    std::vector<std::pair<uint32_t, uint32_t>> ranges;
    for (const std::vector<uint32_t>* words : modules) {
        if (words->empty()) continue;
        const sl::UniformBlockUse use = sl::uniformBlockUse(*words, kUniformSet, kUniformBinding);
        if (use.all) return {{0, UINT32_MAX}};
        for (size_t m = 0; m < use.memberOffsets.size(); ++m)
            if (use.memberRead[m])
                ranges.emplace_back(use.memberOffsets[m], m + 1 < use.memberOffsets.size() ? use.memberOffsets[m + 1] : UINT32_MAX);
    }
    return ranges;
}

}  // namespace

// Every stage's GLSL to SPIR-V (after binding: the stages declare the frame's textures and
// read the buffers that fit in their views there).
bool FrameRenderer::compileStages() {
    const DiskCache& cache = state.cache;
    const auto compileStart = Clock::now();
    viewed = buffersInViews();
    const StageResources resources{textureCount, viewed, objectLightBase >= 0 || hints.lightSwitches, outputVariable, defaultsUsed,
                                   knobs.shadowSamples, device.enabledFeatures.shaderClipDistance == VK_TRUE};
    for (SurfaceProgram& p : programs) {
        const int stride = p.layout.vertex.stride;
        const sl::EmittedShader* displacement = p.displacement ? &p.displacementGBuffer : nullptr;
        const std::string depthStage = p.gbuffer.cutoutOpacity
                                           ? rendererCutoutDepthStage(p.gbuffer, p.layout, gbLayout, resources, displacement,
                                                                      p.displacementMovesP)
                                           : rendererDepthStage(stride);
        if (!compileStage(rendererVertexStage(stride, resources.clipsFar), sl::ShaderStage::Vertex,
                          "vertex stage of '" + p.shader->shader->name + "'", p.vertexSpirv, error, cache) ||
            !compileStage(depthStage, sl::ShaderStage::Fragment, "depth stage of '" + p.shader->shader->name + "'",
                          p.depthSpirv, error, cache) ||
            !compileStage(rendererGBufferStage(p.gbuffer, p.layout, gbLayout, resources, displacement, p.displacementMovesP),
                          sl::ShaderStage::Fragment, "G-buffer stage of '" + p.shader->shader->name + "'", p.gbufferSpirv,
                          error, cache) ||
            !compileStage(rendererLightingStage(p.lighting, p.layout, gbLayout, lightModules, resources),
                          sl::ShaderStage::Compute,
                          "lighting stage of '" + p.shader->shader->name + "'", p.lightingSpirv, error, cache))
            return fail(error);
        if (p.displacementMovesP &&
            (!compileStage(rendererTessControlStage(p.displacementTessellation, p.lighting, p.layout, resources), sl::ShaderStage::TessControl,
                           "tessellation control stage of '" + p.displacement->shader->name + "'", p.tessControlSpirv, error, cache) ||
             !compileStage(rendererTessEvaluationStage(p.displacementTessellation, p.lighting, p.layout, resources),
                           sl::ShaderStage::TessEvaluation, "tessellation evaluation stage of '" + p.displacement->shader->name + "'",
                           p.tessEvaluationSpirv, error, cache)))
            return fail(error);
    }

    for (SurfaceProgram& p : programs) p.gbufferUniformRanges = uniformRangesRead({&p.gbufferSpirv, &p.tessControlSpirv, &p.tessEvaluationSpirv});

    for (ScreenProgram& sp : screenPrograms) {
        const bool volume = sp.shader->shader->shaderType == sl::ShaderType::Volume;
        const std::string glsl = volume ? rendererVolumeStage(sp.module, gbLayout, resources)
                                        : rendererImagerStage(sp.module, resources);
        if (!compileStage(glsl, sl::ShaderStage::Compute,
                          std::string(volume ? "atmosphere" : "imager") + " stage of '" + sp.shader->shader->name + "'",
                          sp.spirv, error, cache))
            return fail(error);
    }
    stageMs = msSince(compileStart);
    stats.compileMs = frontMs + stageMs;
    return true;
}

}  // namespace shadetree::render

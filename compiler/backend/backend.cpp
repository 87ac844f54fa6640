#include "compiler/backend.h"

#include <stdexcept>

#include "compiler/backend/reflect.h"
#include "compiler/parallel.h"

namespace shadetree::sl {
namespace {

// A glslang or SPIRV-Tools message as an internal error at the .sl line the
// GLSL came from (the #line directives name the .sl file).
void reportInternal(Diagnostics& diags, const SourceManager& sources, const std::string& shaderName,
                    const std::string& stageFile, const GlslMessage& m) {
    std::string text = "internal compiler error: " + stageFile + " of shader '" + shaderName +
                       "' does not compile: " + m.message;
    SourceLoc loc;
    if (!m.file.empty() && m.file.front() != '<') {
        FileId f = sources.findLatest(m.file);
        if (f != kNoFile) loc = SourceLoc{f, static_cast<uint32_t>(m.line), 0, kNoExpansion};
    }
    Diagnostic& d = diags.error(loc, text);
    if (!loc.valid() && !m.file.empty())
        d.notes.push_back({SourceLoc{}, "in generated code: " + m.file + " line " + std::to_string(m.line)});
    d.notes.push_back({SourceLoc{}, "this is a bug in sl2glsl, not in the shader"});
}

// Every stage's GLSL to SPIR-V, the stages on every core (glslang compiles on several threads
// once its built-in tables are built); internal errors reported in stage order.
void compileStagesToSpirv(BackEndResult& result, const BackEndOptions& options, Diagnostics& diags,
                          const SourceManager& sources) {
    std::vector<std::pair<const ShaderOutput*, StageOutput*>> stages;
    for (ShaderOutput& shader : result.shaders)
        for (StageOutput& so : shader.stages) stages.push_back({&shader, &so});
    std::vector<SpirvResult> compiled(stages.size());
    SpirvOptions spirvOptions;
    spirvOptions.optimize = options.optimize;
    forEachOnEveryCore(stages.size(), [&](size_t k) {
        compiled[k] = compileGlslToSpirv(stages[k].second->glsl, stages[k].second->stage, spirvOptions);
    });
    for (size_t k = 0; k < stages.size(); ++k) {
        SpirvResult& r = compiled[k];
        if (r.ok) {
            stages[k].second->spirv = std::move(r.words);
            continue;
        }
        result.ok = false;
        result.internalError = true;
        reportInternalErrors(diags, sources, stages[k].first->shader->name, stages[k].second->fileName, r.messages, r.log);
    }
}

}  // namespace

void reportInternalErrors(Diagnostics& diags, const SourceManager& sources, const std::string& shaderName,
                          const std::string& stageFile, const std::vector<GlslMessage>& messages,
                          const std::string& log) {
    bool reported = false;
    for (const GlslMessage& m : messages)
        if (m.severity == GlslSeverity::Error) {
            reportInternal(diags, sources, shaderName, stageFile, m);
            reported = true;
        }
    if (!reported) reportInternal(diags, sources, shaderName, stageFile, {GlslSeverity::Error, "", 0, log});
}

BackEndResult compileBackEnd(FrontEndResult& fe, const BackEndOptions& options) {
    BackEndResult result;
    Diagnostics& diags = *fe.diagnostics;
    const int frontEndErrors = diags.errorCount();
    for (const auto& shader : fe.unit->shaders) {
        ShaderOutput out;
        out.shader = shader.get();
        try {
            out.assembled = assembleStandalone(*fe.unit, *shader, *fe.sources, diags);
        } catch (const std::exception& e) {
            diags.error(shader->loc, std::string("internal compiler error: ") + e.what())
                .notes.push_back({SourceLoc{}, "this is a bug in sl2glsl, not in the shader"});
            result.ok = false;
            result.internalError = true;
            continue;
        }
        for (AssembledStage& st : out.assembled.stages) {
            StageOutput so;
            so.fileName = shader->name + "." + stageSuffix(st.stage) + ".glsl";
            so.stage = st.stage;
            so.role = st.role;
            so.glsl = st.glsl;
            out.stages.push_back(std::move(so));
        }
        result.shaders.push_back(std::move(out));
    }
    if (options.spirv) compileStagesToSpirv(result, options, diags, *fe.sources);
    // An error the emitter reported (or one of its warnings under -Werror)
    // fails the compile as an internal one does.
    if (diags.errorCount() > frontEndErrors) result.ok = false;
    return result;
}

nlohmann::json reflectCompiledShader(const ShaderOutput& shader) {
    nlohmann::json j = reflectShader(*shader.shader);
    const EmittedShader& m = shader.assembled.module;
    // Uniform-block offsets of the parameters, and the compiler's own members.
    for (auto& p : j["parameters"])
        for (const ParamMember& pm : m.params)
            if (!pm.hidden && pm.rslName == p["name"]) {
                if (pm.isUniform) {
                    p["offset"] = pm.offset;
                    p["size"] = pm.size;
                }
                if (pm.defaultBit >= 0) p["defaultBit"] = pm.defaultBit;
            }
    nlohmann::json hidden = nlohmann::json::array();
    for (const ParamMember& pm : m.params)
        if (pm.hidden) hidden.push_back({{"name", pm.glslName}, {"glslType", pm.glslType}, {"offset", pm.offset}});
    j["uniformBlock"] = {{"size", m.uniformBlockSize}, {"compilerMembers", hidden}};
    j["strings"] = m.strings;
    j["textures"] = m.textures;
    j["coordinateSystems"] = m.spaces;
    nlohmann::json sites = nlohmann::json::array();
    for (const DerivativeSite& s : m.sites) {
        nlohmann::json x = {{"index", s.index}, {"type", baseTypeName(s.type.base)}, {"call", s.text},
                            {"stored", s.stored}};
        if (!s.stored) x["reason"] = s.reason;
        sites.push_back(x);
    }
    j["derivativeSites"] = sites;
    nlohmann::json calls = nlohmann::json::array();
    for (const StringCall& c : m.stringCalls) calls.push_back({{"index", c.index}, {"function", c.function}, {"call", c.text}});
    j["stringCalls"] = calls;
    j["glslGlobals"] = m.globals;
    j["usesLights"] = m.usesLights;
    if (shader.shader->shaderType == ShaderType::Surface) {
        j["computesOpacity"] = m.computesOpacity;
        j["cutoutOpacity"] = m.cutoutOpacity;
    }
    if (shader.shader->shaderType == ShaderType::Light) j["ambient"] = !m.hasIlluminate;
    nlohmann::json stages = nlohmann::json::array();
    for (size_t i = 0; i < shader.stages.size(); ++i) {
        const AssembledStage& st = shader.assembled.stages[i];
        nlohmann::json in = nlohmann::json::array(), outv = nlohmann::json::array();
        for (const RecordField& f : st.inputs) in.push_back({{"name", f.name}, {"offset", f.offset}, {"floats", f.components}});
        for (const RecordField& f : st.outputs) outv.push_back({{"name", f.name}, {"offset", f.offset}, {"floats", f.components}});
        stages.push_back({{"file", shader.stages[i].fileName}, {"stage", stageSuffix(st.stage)}, {"role", st.role},
                          {"harnessInputs", in}, {"harnessInputStride", st.inputStride},
                          {"harnessOutputs", outv}, {"harnessOutputStride", st.outputStride}});
    }
    j["stages"] = stages;
    return j;
}

}  // namespace shadetree::sl

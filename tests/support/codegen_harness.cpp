#include "codegen_harness.h"

#include <algorithm>
#include <cstring>
#include <optional>

#include "compiler/spirv.h"
#include "runtime/vk/compute.h"
#include "runtime/vk/pipelines.h"

namespace shadetree::test {
namespace {

using sl::BaseType;

int components(BaseType b) { return sl::gpuFloatCount(b); }

// RSL's row-major listing <-> the column-major floats GLSL's mat4 is made of
// (comp(m, r, c) is m[c][r]): the same permutation both ways.
std::vector<float> transposed(const std::vector<float>& m) {
    std::vector<float> t(16);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) t[4 * c + r] = m[4 * r + c];
    return t;
}

// The value of a constant default, as Values floats, or nothing when the
// shader computes it (or it is a string, handled by the caller).
std::optional<std::vector<float>> constantValue(const sl::Expr& e, sl::Type type) {
    const int n = components(type.base);
    if (auto* a = e.as<sl::ArrayInitExpr>()) {
        std::vector<float> all;
        for (const auto& x : a->elements) {
            auto v = constantValue(*x, type.element());
            if (!v) return std::nullopt;
            all.insert(all.end(), v->begin(), v->end());
        }
        return all;
    }
    if (auto* t = e.as<sl::TupleExpr>()) {
        std::vector<float> all;
        for (const auto& x : t->elements) {
            if (!x->isConstant || !x->type.isFloat()) return std::nullopt;
            all.push_back(static_cast<float>(x->constantValue));
        }
        if (static_cast<int>(all.size()) != n) return std::nullopt;
        return all;
    }
    const sl::Expr* scalar = &e;
    if (auto* c = e.as<sl::ConvertExpr>()) scalar = c->operand.get();
    if (!scalar->isConstant || !scalar->type.isFloat()) return std::nullopt;
    const float x = static_cast<float>(scalar->constantValue);
    if (type.base == BaseType::Matrix) {  // float -> matrix: x times the identity
        std::vector<float> m(16, 0.0f);
        for (int i = 0; i < 4; ++i) m[5 * i] = x;
        return m;
    }
    return std::vector<float>(n, x);
}

// Whether the emitter computes this parameter's default in the shader (a bit
// of rsl_defaults): the rule of Emitter::emitShaderFunction, repeated here.
bool computedInShader(const sl::VarDecl& p) {
    if (!p.init || p.init->isConstant) return false;
    if (p.init->as<sl::StringLiteralExpr>() || p.init->as<sl::TupleExpr>() || p.init->as<sl::ArrayInitExpr>()) {
        bool literal = true;
        if (auto* t = p.init->as<sl::TupleExpr>())
            for (auto& x : t->elements) literal = literal && x->isConstant;
        if (auto* a = p.init->as<sl::ArrayInitExpr>())
            for (auto& x : a->elements) literal = literal && x->isConstant;
        if (literal) return false;
    }
    if (auto* c = p.init->as<sl::ConvertExpr>(); c && c->operand->isConstant) return false;
    return true;
}

int stringId(std::vector<std::string>& table, const std::string& s) {
    auto it = std::find(table.begin(), table.end(), s);
    if (it != table.end()) return static_cast<int>(it - table.begin());
    table.push_back(s);
    return static_cast<int>(table.size() - 1);
}

void put(std::vector<std::byte>& block, uint32_t offset, const void* data, size_t size) {
    if (offset + size > block.size()) block.resize(offset + size);
    std::memcpy(block.data() + offset, data, size);
}

// Writes `values` (Values floats of member `m`) into the std140 block.
bool packUniform(std::vector<std::byte>& block, const sl::ParamMember& m, const std::vector<float>& values,
                 std::string& error) {
    const int n = components(m.type.base);
    const int count = m.type.isArray() ? m.type.arrayLength : 1;
    if (static_cast<int>(values.size()) != n * count) {
        error = "uniform '" + m.rslName + "' takes " + std::to_string(n * count) + " floats, not " +
                std::to_string(values.size());
        return false;
    }
    // std140: array elements are 16-byte aligned (a matrix is 64 bytes).
    const uint32_t stride = m.type.isArray() ? (n == 16 ? 64 : 16) : 0;
    for (int k = 0; k < count; ++k) {
        const uint32_t at = m.offset + k * stride;
        std::vector<float> v(values.begin() + k * n, values.begin() + (k + 1) * n);
        if (m.type.base == BaseType::String) {
            const int id = static_cast<int>(v[0]);
            put(block, at, &id, 4);
        } else {
            if (n == 16) v = transposed(v);
            put(block, at, v.data(), v.size() * 4);
        }
    }
    return true;
}

}  // namespace

CompiledRsl compileRsl(const std::string& rslSource, const std::string& displayPath) {
    CompiledRsl c;
    c.frontEnd = std::make_unique<sl::FrontEndResult>(sl::compileSource(displayPath, rslSource, {}));
    sl::FrontEndResult& fe = *c.frontEnd;
    if (fe.status != sl::FrontEndStatus::Ok || !fe.unit) {
        c.diagnostics = fe.diagnostics ? fe.diagnostics->renderAll() : fe.readError;
        return c;
    }
    sl::BackEndOptions options;
    options.spirv = true;
    c.backEnd = sl::compileBackEnd(fe, options);
    c.diagnostics = fe.diagnostics->renderAll();
    if (!c.backEnd.ok || fe.diagnostics->hasErrors()) return c;
    for (const sl::ShaderOutput& s : c.backEnd.shaders) c.reflections.push_back(sl::reflectCompiledShader(s));
    c.ok = true;
    return c;
}

StageRun runShaderStage(const vk::Device& device, const std::string& rslSource, const std::string& role,
                        const std::vector<Values>& samples, const StageRunOptions& options) {
    StageRun run;
    CompiledRsl c = compileRsl(rslSource);
    if (!c.ok) {
        run.error = "the shader does not compile:\n" + c.diagnostics;
        return run;
    }
    // The shader and its stage.
    const sl::ShaderOutput* shader = nullptr;
    size_t stageIndex = 0, shaderIndex = 0;
    for (size_t i = 0; i < c.backEnd.shaders.size() && !shader; ++i) {
        const sl::ShaderOutput& s = c.backEnd.shaders[i];
        if (!options.shader.empty() && s.shader->name != options.shader) continue;
        for (size_t k = 0; k < s.stages.size(); ++k)
            if (s.stages[k].role == role) {
                shader = &s;
                stageIndex = k;
                shaderIndex = i;
                break;
            }
    }
    if (!shader) {
        run.error = "no shader " + (options.shader.empty() ? std::string() : "'" + options.shader + "' ") +
                    "has a stage of role '" + role + "'";
        return run;
    }
    const sl::StageOutput& stage = shader->stages[stageIndex];
    const sl::AssembledStage& layout = shader->assembled.stages[stageIndex];
    const sl::EmittedShader& module = shader->assembled.module;
    run.glsl = stage.glsl;
    run.reflection = c.reflections[shaderIndex];
    run.strings = module.strings;
    if (stage.stage != sl::ShaderStage::Compute) {
        run.error = "the stage of role '" + role + "' is not a compute stage";
        return run;
    }

    // The uniform block: defaults, then the overrides.
    std::vector<std::byte> block(std::max<uint32_t>(module.uniformBlockSize, 16));
    uint32_t defaultsMask = 0;
    int bit = 0;
    std::map<std::string, int> bitOf;
    for (const sl::VarDecl& p : shader->shader->params)
        if (computedInShader(p) && bit < 32) bitOf[p.symbol->name] = bit++;
    for (const auto& [name, unused] : options.uniforms) {
        (void)unused;
        bool found = false;
        for (const sl::ParamMember& m : module.params) found |= !m.hidden && m.isUniform && m.rslName == name;
        if (!found) {
            run.error = "the shader has no uniform parameter '" + name + "'";
            return run;
        }
    }
    for (const auto& [name, unused] : options.strings) {
        (void)unused;
        bool found = false;
        for (const sl::ParamMember& m : module.params)
            found |= !m.hidden && m.isUniform && m.rslName == name && m.type.base == BaseType::String;
        if (!found) {
            run.error = "the shader has no uniform string parameter '" + name + "'";
            return run;
        }
    }
    for (const sl::ParamMember& m : module.params) {
        if (!m.isUniform) continue;
        if (m.hidden) {
            if (m.rslName == "rsl_stringCall") {
                for (int k = 0; k < m.type.arrayLength; ++k) {
                    int v = k < static_cast<int>(options.stringCalls.size()) ? options.stringCalls[k] : 0;
                    put(block, m.offset + 16 * k, &v, 4);
                }
            }
            continue;  // rsl_defaults: below
        }
        const sl::VarDecl* decl = nullptr;
        for (const sl::VarDecl& p : shader->shader->params)
            if (p.symbol->name == m.rslName) decl = &p;
        std::optional<std::vector<float>> value;
        if (auto it = options.uniforms.find(m.rslName); it != options.uniforms.end()) {
            value = it->second;
        } else if (auto s = options.strings.find(m.rslName); s != options.strings.end()) {
            value = std::vector<float>{static_cast<float>(stringId(run.strings, s->second))};
        } else if (decl && decl->init) {
            if (auto* lit = decl->init->as<sl::StringLiteralExpr>())
                value = std::vector<float>{static_cast<float>(stringId(run.strings, lit->value))};
            else if (auto* arr = decl->init->as<sl::ArrayInitExpr>(); arr && m.type.base == BaseType::String) {
                std::vector<float> ids;
                for (const auto& x : arr->elements)
                    if (auto* l = x->as<sl::StringLiteralExpr>())
                        ids.push_back(static_cast<float>(stringId(run.strings, l->value)));
                if (ids.size() == arr->elements.size()) value = ids;
            } else {
                value = constantValue(*decl->init, m.type);
            }
            if (!value) {
                auto b = bitOf.find(m.rslName);
                if (b == bitOf.end()) {
                    run.error = "the default of '" + m.rslName + "' is neither a constant nor computed by the shader";
                    return run;
                }
                defaultsMask |= 1u << b->second;
            }
        }
        if (value && !packUniform(block, m, *value, run.error)) return run;
    }
    for (const sl::ParamMember& m : module.params)
        if (m.hidden && m.rslName == "rsl_defaults") put(block, m.offset, &defaultsMask, 4);
    if (defaultsMask && std::none_of(module.params.begin(), module.params.end(),
                                     [](const sl::ParamMember& m) { return m.rslName == "rsl_defaults"; })) {
        run.error = "the harness expected an rsl_defaults member (a default computed in the shader), but there is none";
        return run;
    }

    // The records.
    const size_t count = samples.size();
    std::vector<float> records(std::max<size_t>(count, 1) * layout.inputStride, 0.0f);
    for (size_t i = 0; i < count; ++i) {
        for (const auto& [key, values] : samples[i]) {
            // A global by its name, a varying parameter by its RSL name (its input is "param:" and
            // its GLSL member name).
            std::string paramInput;
            for (const sl::ParamMember& m : module.params)
                if (m.rslName == key) paramInput = "param:" + m.glslName;
            const sl::RecordField* field = nullptr;
            for (const sl::RecordField& f : layout.inputs)
                if (f.name == key || (!paramInput.empty() && f.name == paramInput)) field = &f;
            if (!field) {
                run.error = "sample " + std::to_string(i) + ": the stage has no input '" + key + "'";
                return run;
            }
            if (static_cast<int>(values.size()) != field->components) {
                run.error = "sample " + std::to_string(i) + ": input '" + key + "' takes " +
                            std::to_string(field->components) + " floats, not " + std::to_string(values.size());
                return run;
            }
            std::vector<float> v = values;
            if (field->components == 16) v = transposed(v);
            std::copy(v.begin(), v.end(), records.begin() + i * layout.inputStride + field->offset);
        }
    }

    const std::array<uint32_t, 3> local = vk::computeLocalSize(stage.spirv);
    vk::ComputeJob job;
    job.spirv = stage.spirv;
    job.inputs = {std::as_bytes(std::span<const float>(records))};
    job.outputSizes = {std::max<size_t>(count, 1) * layout.outputStride * sizeof(float)};
    job.groupCount = {static_cast<uint32_t>((count + local[0] - 1) / local[0]), 1, 1};
    job.uniformBlock = block;
    const int32_t push[2] = {static_cast<int32_t>(count), static_cast<int32_t>(count)};  // width, count
    job.pushConstants.resize(sizeof push);
    std::memcpy(job.pushConstants.data(), push, sizeof push);
    if (count == 0) {  // nothing to run (a dispatch of no groups)
        run.ok = true;
        return run;
    }
    vk::ComputeResult r = vk::runCompute(device, job);
    if (!r.ok) {
        run.error = r.error;
        return run;
    }
    std::vector<float> out(std::max<size_t>(count, 1) * layout.outputStride);
    std::memcpy(out.data(), r.outputs[0].data(), out.size() * sizeof(float));
    for (size_t i = 0; i < count; ++i) {
        Values v;
        for (const sl::RecordField& f : layout.outputs) {
            auto begin = out.begin() + i * layout.outputStride + f.offset;
            std::vector<float> x(begin, begin + f.components);
            v[f.name] = f.components == 16 ? transposed(x) : x;
        }
        run.outputs.push_back(std::move(v));
    }
    run.ok = true;
    return run;
}

}  // namespace shadetree::test

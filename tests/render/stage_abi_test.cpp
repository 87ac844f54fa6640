// The renderer's stages and its C++ agree on the contract (stage_abi.h):
// each stage kind is written for real shaders and compiled to SPIR-V, and
// the SPIR-V's own decorations are read back. Every descriptor the module
// declares must be at a binding the pass's enum names, in the set the
// contract gives its kind; each pass's stages together declare every binding
// its enum names; and the push-constant block has the C++ struct's members,
// names and offsets (offsetof) and size. Either side changed alone fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "compiler/compiler.h"
#include "compiler/emit_glsl.h"
#include "compiler/spirv.h"
#include "runtime/render/render_stages.h"
#include "runtime/render/sample_passes.h"

namespace shadetree::render {
namespace {

using namespace sl;

// What a SPIR-V module declares: its descriptors and its push-constant block.
struct Reflection {
    struct Descriptor {
        uint32_t set = 0, binding = 0;
        uint32_t storageClass = 0;
        bool storageBuffer = false;  // a `buffer` block (StorageBuffer, or Uniform with BufferBlock)
        std::string name;            // the variable's or its block's
    };
    struct Member {
        std::string name;
        uint32_t offset = 0;
    };
    std::vector<Descriptor> descriptors;
    bool hasPush = false;
    std::vector<Member> pushMembers;
    uint32_t pushSize = 0;  // the end of its last member
};

// SPIR-V opcodes, decorations and storage classes (the SPIR-V specification, 3.x).
enum : uint32_t {
    kOpName = 5, kOpMemberName = 6, kOpTypeInt = 21, kOpTypeFloat = 22, kOpTypeVector = 23, kOpTypeMatrix = 24,
    kOpTypeArray = 28, kOpTypeStruct = 30, kOpTypePointer = 32, kOpConstant = 43, kOpVariable = 59, kOpDecorate = 71,
    kOpMemberDecorate = 72,
};
enum : uint32_t { kDecorationBlock = 2, kDecorationBufferBlock = 3, kDecorationArrayStride = 6, kDecorationBinding = 33,
                  kDecorationDescriptorSet = 34, kDecorationOffset = 35 };
enum : uint32_t { kStorageUniformConstant = 0, kStorageUniform = 2, kStoragePushConstant = 9, kStorageStorageBuffer = 12 };

std::string literalString(std::span<const uint32_t> words) {
    std::string s;
    for (uint32_t w : words)
        for (int k = 0; k < 4; ++k) {
            const char c = char((w >> (8 * k)) & 0xff);
            if (c == 0) return s;
            s += c;
        }
    return s;
}

Reflection reflect(const std::vector<uint32_t>& words) {
    struct Type {
        uint32_t op = 0;
        std::vector<uint32_t> operands;  // after the result id
    };
    std::map<uint32_t, Type> types;
    std::map<uint32_t, uint32_t> constants;
    std::map<uint32_t, std::string> names;
    std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames;
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> memberOffsets;
    std::map<uint32_t, std::map<uint32_t, uint32_t>> decorations;  // id -> decoration -> its first literal
    std::vector<std::pair<uint32_t, uint32_t>> variables;           // (pointer type, id)
    for (size_t at = 5; at < words.size();) {
        const uint32_t count = words[at] >> 16, op = words[at] & 0xffff;
        if (count == 0 || at + count > words.size()) break;
        std::span<const uint32_t> o(words.data() + at + 1, count - 1);
        if (op == kOpName) names[o[0]] = literalString(o.subspan(1));
        else if (op == kOpMemberName) memberNames[{o[0], o[1]}] = literalString(o.subspan(2));
        else if (op == kOpDecorate) decorations[o[0]][o[1]] = o.size() > 2 ? o[2] : 0;
        else if (op == kOpMemberDecorate && o[2] == kDecorationOffset) memberOffsets[{o[0], o[1]}] = o[3];
        else if (op == kOpConstant) constants[o[1]] = o[2];
        else if (op == kOpVariable) variables.push_back({o[0], o[1]});
        else if (op >= kOpTypeInt && op <= kOpTypePointer) types[o[0]] = {op, {o.begin() + 1, o.end()}};
        at += count;
    }
    // Sizes of the types push constants hold: scalars, vectors, matrices, arrays.
    std::function<uint32_t(uint32_t)> sizeOf = [&](uint32_t id) -> uint32_t {
        const Type& t = types.at(id);
        switch (t.op) {
            case kOpTypeInt:
            case kOpTypeFloat: return t.operands[0] / 8;
            case kOpTypeVector:
            case kOpTypeMatrix: return t.operands[1] * sizeOf(t.operands[0]);
            case kOpTypeArray: {
                const uint32_t length = constants.at(t.operands[1]);
                auto stride = decorations[id].find(kDecorationArrayStride);
                return length * (stride != decorations[id].end() ? stride->second : sizeOf(t.operands[0]));
            }
            default: ADD_FAILURE() << "a push-constant member of SPIR-V type op " << t.op; return 0;
        }
    };
    Reflection r;
    for (const auto& [pointerType, id] : variables) {
        const Type& pointer = types.at(pointerType);
        const uint32_t storageClass = pointer.operands[0], pointee = pointer.operands[1];
        if (storageClass == kStoragePushConstant) {
            r.hasPush = true;
            const Type& block = types.at(pointee);
            for (uint32_t m = 0; m < block.operands.size(); ++m) {
                r.pushMembers.push_back({memberNames[{pointee, m}], memberOffsets[{pointee, m}]});
                r.pushSize = std::max(r.pushSize, memberOffsets[{pointee, m}] + sizeOf(block.operands[m]));
            }
            continue;
        }
        const auto& d = decorations[id];
        if (!d.count(kDecorationDescriptorSet) && !d.count(kDecorationBinding)) continue;
        Reflection::Descriptor desc;
        desc.set = d.count(kDecorationDescriptorSet) ? d.at(kDecorationDescriptorSet) : 0;
        desc.binding = d.count(kDecorationBinding) ? d.at(kDecorationBinding) : 0;
        desc.storageClass = storageClass;
        desc.storageBuffer = storageClass == kStorageStorageBuffer ||
                             (storageClass == kStorageUniform && decorations[pointee].count(kDecorationBufferBlock));
        desc.name = names[id].empty() ? names[pointee] : names[id];
        r.descriptors.push_back(desc);
    }
    return r;
}

// One pass of the contract: its set-0 bindings, its uniform views and its push-constant block.
struct Pass {
    const char* name;
    std::span<const int> bindings;
    int bindingCount;  // the size of the renderer's binding array and pipeline layout
    int viewCount;     // uniform views at set 1, bindings 1..viewCount (UniformView)
    int texelViewCount;  // texel views at set 0, bindings bindingCount.. (LightingTexelView)
    std::span<const TexelViewRow> texelViews;  // each shows a storage binding, read through it alone
    std::span<const PushMember> push;
    size_t pushSize;  // sizeof the C++ struct
};
const Pass kGBufferPass{"G-buffer", kGBufferBindings, kGBufferBindingCount, kSceneViewCount, 0, {}, kGBufferPushMembers,
                        sizeof(GBufferPush)};
const Pass kLightingPass{"lighting", kLightingBindings, kLightingBindingCount, kLightingViewCount, kLightingTexelViewCount,
                         kLightingTexelViews, kLightingPushMembers, sizeof(LightingPush)};
const Pass kAtmospherePass{"atmosphere", kAtmosphereBindings, kScreenBindingCount, kSceneViewCount, 0, {}, kVolumePushMembers,
                           sizeof(VolumePush)};
const Pass kImagerPass{"imager", kImagerBindings, kScreenBindingCount, kSceneViewCount, 0, {}, kImagerPushMembers,
                       sizeof(ImagerPush)};
constexpr int kSampleBindings[] = {kBindColor,   kBindCounts, kBindLists,  kBindCells,  kBindAccum,     kBindOpaque,
                                   kBindNearestZ, kBindWeights, kBindPixels, kBindPixelZ, kBindShaded,    kBindRefine,
                                   kBindSurface, kBindRows,    kBindRowDepths, kBindPoints, kBindRefinedCells};
const Pass kSamplePass{"sample",          kSampleBindings,       kSampleBindingCount, 0, kSampleTexelViewCount,
                       kSampleTexelViews, kSamplePassPushMembers, sizeof(SamplePassPush)};
const Pass* const kPasses[] = {&kGBufferPass, &kLightingPass, &kAtmospherePass, &kImagerPass, &kSamplePass};

// The renderer fills an array of bindingCount buffers by the enum: each
// binding is distinct and lies within it.
TEST(StageAbiBindings, AreDistinctAndWithinTheirCount) {
    for (const Pass* pass : kPasses) {
        SCOPED_TRACE(pass->name);
        const std::set<int> distinct(pass->bindings.begin(), pass->bindings.end());
        EXPECT_EQ(distinct.size(), pass->bindings.size());
        for (int b : pass->bindings) {
            EXPECT_GE(b, 0);
            EXPECT_LT(b, pass->bindingCount);
        }
    }
}

// Checks one stage of `pass`; returns the set-0 bindings it declares.
std::set<int> checkStage(const Pass& pass, const char* stageName, const std::string& glsl, ShaderStage stage) {
    SCOPED_TRACE(std::string(pass.name) + " pass, " + stageName + " stage");
    SpirvResult compiled = compileGlslToSpirv(glsl, stage);
    EXPECT_TRUE(compiled.ok) << compiled.log;
    if (!compiled.ok) return {};
    const Reflection r = reflect(compiled.words);
    std::set<int> declared;
    for (const Reflection::Descriptor& d : r.descriptors) {
        SCOPED_TRACE(d.name);
        if (d.storageBuffer) {
            EXPECT_EQ(d.set, uint32_t(kBufferSet));
            EXPECT_TRUE(std::find(pass.bindings.begin(), pass.bindings.end(), int(d.binding)) != pass.bindings.end())
                << "binding " << d.binding << " is not one the pass's enum names";
            declared.insert(int(d.binding));
        } else if (d.storageClass == kStorageUniform) {
            EXPECT_EQ(d.set, uint32_t(kUniformSet));
            EXPECT_LE(d.binding, uint32_t(pass.viewCount)) << "the instance's block (binding 0) or a view the pass binds";
        } else if (d.storageClass == kStorageUniformConstant && d.set == uint32_t(kBufferSet)) {
            EXPECT_GE(d.binding, uint32_t(pass.bindingCount)) << "a texel view follows the storage buffers";
            EXPECT_LT(d.binding, uint32_t(pass.bindingCount + pass.texelViewCount)) << "a texel view the pass binds";
            declared.insert(int(d.binding));
        } else if (d.storageClass == kStorageUniformConstant) {
            EXPECT_EQ(d.set, uint32_t(kTextureSet));
            EXPECT_EQ(d.binding, uint32_t(kTextureBinding));
        } else {
            ADD_FAILURE() << "a descriptor of storage class " << d.storageClass;
        }
    }
    EXPECT_TRUE(r.hasPush);
    EXPECT_EQ(r.pushMembers.size(), pass.push.size()) << "members in the GLSL push-constant block";
    for (size_t k = 0; k < std::min(r.pushMembers.size(), pass.push.size()); ++k) {
        EXPECT_EQ(r.pushMembers[k].name, pass.push[k].name) << "push-constant member " << k;
        EXPECT_EQ(r.pushMembers[k].offset, pass.push[k].offset) << "offset of push-constant member " << pass.push[k].name;
    }
    EXPECT_EQ(r.pushSize, pass.pushSize) << "the push-constant block's size";
    return declared;
}

// The pass's stages together declare every binding its enum names, and every texel view in
// place of the storage buffer it shows.
void expectAllBindings(const Pass& pass, const std::set<int>& declared) {
    std::set<int> expected(pass.bindings.begin(), pass.bindings.end());
    for (int v = 0; v < pass.texelViewCount; ++v) {
        expected.erase(pass.texelViews[v].buffer);
        expected.insert(pass.bindingCount + v);
    }
    EXPECT_EQ(declared, expected) << pass.name << " pass";
}

struct Compiled {
    FrontEndResult frontEnd;
    const FunctionDecl* shader = nullptr;
};

class StageAbi : public ::testing::Test {
protected:
    EmittedShader emit(const std::string& file, EmitMode mode, const std::string& prefix = "") {
        auto c = std::make_unique<Compiled>();
        const std::string path = std::string(SHADETREE_SOURCE_DIR) + "/shaders/" + file;
        c->frontEnd = compileFile(path, {});
        EXPECT_EQ(c->frontEnd.status, FrontEndStatus::Ok) << path;
        if (c->frontEnd.status != FrontEndStatus::Ok) return {};
        c->shader = c->frontEnd.unit->shaders.at(0).get();
        EmitOptions o;
        o.mode = mode;
        o.prefix = prefix;
        EmittedShader e = emitShader(*c->frontEnd.unit, *c->shader, *c->frontEnd.sources, *c->frontEnd.diagnostics, o);
        units_.push_back(std::move(c));
        return e;
    }

private:
    std::vector<std::unique_ptr<Compiled>> units_;
};

// Textures bound in the frame: the stages with the texture prelude declare set 2.
constexpr int kTextures = 2;

TEST_F(StageAbi, GBufferPassStagesAgreeWithTheContract) {
    // paintedplastic reads a texture; bumpy is a displacement that reads one too.
    const EmittedShader surface = emit("paintedplastic.sl", EmitMode::Derivatives);
    const EmittedShader lighting = emit("paintedplastic.sl", EmitMode::NoDerivatives);
    const EmittedShader displacement = emit("bumpy.sl", EmitMode::Derivatives, "D_");
    const EmittedShader tessellated = emit("bumpy.sl", EmitMode::NoDerivatives, "D_");
    const MaterialLayout material = materialLayout(surface, lighting, &displacement);
    const GBufferLayout layout = gbufferLayout(gbufferGlobals(lighting), material.extras.stride);
    const int stride = material.vertex.stride;
    std::set<int> declared;
    auto add = [&](const std::set<int>& s) { declared.insert(s.begin(), s.end()); };
    add(checkStage(kGBufferPass, "vertex", rendererVertexStage(stride), ShaderStage::Vertex));
    add(checkStage(kGBufferPass, "depth", rendererDepthStage(stride), ShaderStage::Fragment));
    add(checkStage(kGBufferPass, "tessellation control", rendererTessControlStage(tessellated, lighting, material, {kTextures}), ShaderStage::TessControl));
    add(checkStage(kGBufferPass, "tessellation evaluation",
                   rendererTessEvaluationStage(tessellated, lighting, material, {kTextures}), ShaderStage::TessEvaluation));
    add(checkStage(kGBufferPass, "G-buffer fragment",
                   rendererGBufferStage(surface, material, layout, {kTextures}, &displacement, true), ShaderStage::Fragment));
    add(checkStage(kGBufferPass, "G-buffer fragment without textures", rendererGBufferStage(surface, material, layout),
                   ShaderStage::Fragment));
    add(checkStage(kGBufferPass, "cutout depth", rendererCutoutDepthStage(surface, material, layout, {kTextures}, &displacement, true),
                   ShaderStage::Fragment));
    expectAllBindings(kGBufferPass, declared);
}

TEST_F(StageAbi, LightingPassAgreesWithTheContract) {
    const EmittedShader surface = emit("paintedplastic.sl", EmitMode::Derivatives);
    const EmittedShader lighting = emit("paintedplastic.sl", EmitMode::NoDerivatives);
    const EmittedShader point = emit("pointlight.sl", EmitMode::NoDerivatives, "L0_");
    const EmittedShader spot = emit("spotlight.sl", EmitMode::NoDerivatives, "L1_");
    const MaterialLayout material = materialLayout(surface, lighting);
    const GBufferLayout layout = gbufferLayout(gbufferGlobals(lighting), material.extras.stride);
    expectAllBindings(kLightingPass, checkStage(kLightingPass, "lighting",
                                                rendererLightingStage(lighting, material, layout, {&point, &spot}, {kTextures}),
                                                ShaderStage::Compute));
}

TEST_F(StageAbi, ScreenPassesAgreeWithTheContract) {
    const EmittedShader fog = emit("fog.sl", EmitMode::NoDerivatives);
    const EmittedShader background = emit("background.sl", EmitMode::NoDerivatives);
    const GBufferLayout layout = gbufferLayout({"P", "N"}, 0);
    expectAllBindings(kAtmospherePass, checkStage(kAtmospherePass, "atmosphere", rendererVolumeStage(fog, layout, {kTextures}),
                                                  ShaderStage::Compute));
    expectAllBindings(kImagerPass, checkStage(kImagerPass, "imager", rendererImagerStage(background, {kTextures}),
                                              ShaderStage::Compute));
}

// Every sample pass (elect ... resolve) declares the bindings of SampleBinding and the push block of
// SamplePassPush, member for member. (They share one header of every buffer and view, so the
// pass-by-pass union the other passes are held to does not apply.)
TEST(StageAbiSamplePasses, AgreeWithTheContract) {
    // The separable resolve's passes take its factors as constants (those of a gaussian 2 at 2x2).
    const std::vector<float> factors = {0.05f, 0.2f, 0.5f, 0.2f, 0.05f};
    for (SamplePass pass : kSamplePasses)
        for (auto [layered, depthOnly] : {std::pair{false, false}, std::pair{true, false}, std::pair{false, true}}) {
            SamplePassVariant variant;
            variant.layered = layered;
            variant.depthOnly = depthOnly;
            variant.across = variant.down = factors;
            checkStage(kSamplePass, samplePassName(pass), samplePassGlsl(pass, variant), ShaderStage::Compute);
        }
}

// The reader above finds what it should: a hand-written module with known
// decorations (so a reader that saw nothing could not pass the tests above).
TEST(StageAbiReflection, ReadsBindingsAndPushOffsets) {
    SpirvResult c = compileGlslToSpirv(R"(#version 450
layout(local_size_x = 1) in;
layout(std430, set = 0, binding = 5) buffer B { float b[]; };
layout(std140, set = 1, binding = 0) uniform U { float u; };
layout(push_constant) uniform P { mat4 m; int k; float f[3]; } p;
void main() { b[0] = u + p.m[0][0] + float(p.k) + p.f[2]; }
)", ShaderStage::Compute);
    ASSERT_TRUE(c.ok) << c.log;
    const Reflection r = reflect(c.words);
    ASSERT_EQ(r.descriptors.size(), 2u);
    std::map<uint32_t, Reflection::Descriptor> bySet;
    for (const auto& d : r.descriptors) bySet[d.set] = d;
    EXPECT_TRUE(bySet[0].storageBuffer);
    EXPECT_EQ(bySet[0].binding, 5u);
    EXPECT_FALSE(bySet[1].storageBuffer);
    EXPECT_EQ(bySet[1].storageClass, uint32_t(kStorageUniform));
    ASSERT_TRUE(r.hasPush);
    ASSERT_EQ(r.pushMembers.size(), 3u);
    EXPECT_EQ(r.pushMembers[1].name, "k");
    EXPECT_EQ(r.pushMembers[1].offset, 64u);
    EXPECT_EQ(r.pushMembers[2].offset, 68u);
    EXPECT_EQ(r.pushSize, 80u);  // std430: float[3] at stride 4
}

}  // namespace
}  // namespace shadetree::render

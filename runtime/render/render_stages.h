// The renderer's stages (docs/abi.md, docs/renderer.md): the same emitted
// modules as sl2glsl's, with hooks that read the scene instead of the
// default harness. Their bindings, push constants and the fixed rows of the
// scene's buffers are stage_abi.h's.
//
// Data layout, all float records (std430 float arrays) so any set of fields fits:
//   vertex record   per mesh vertex, what the G-buffer stage interpolates (P first)
//   G-buffer record per pixel sample: material, object, the globals some
//                   surface of the scene reads, then a per-material part
//                   (stored derivative sites and varying parameters)
// The tables buffer (ints): rsl_table(kShadowRowEntry) is where the shadow row starts,
// one int per bound texture slot: the index in the matrices buffer of that
// shadow map's current -> shadow-screen matrix (screen x, y in [-1, 1] over
// the map, y up), followed by current -> shadow camera; -1 for a slot that
// holds no usable shadow map (shadow() of it is lit). The rest are the
// modules' rows (spaces, texture slots, light categories) and the objects'
// Illuminate rows, found through the push constants.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "compiler/emit_glsl.h"
#include "compiler/stages.h"
#include "runtime/render/stage_abi.h"

namespace shadetree::render {

struct RecordLayout {
    std::vector<sl::RecordField> fields;
    int stride = 0;
    const sl::RecordField* find(const std::string& name) const;
    void add(const std::string& name, int components);
};

// The G-buffer: `common` (material and object ids, then globals) and a
// per-material tail of `extraFloats` floats at `extraOffset`. In `halves`,
// the globals held as 16-bit floats, two to a word (a vec3 in two words).
struct GBufferLayout {
    RecordLayout common;
    int extraOffset = 0;
    int extraFloats = 0;
    std::vector<std::string> halves;
    // The words a sample's fields take, and its stride: whole vec4s, since the G-buffer stage
    // stores the record four words a store (lavapipe stores an SSBO write a component and an
    // invocation at a time: at 14 floats a record, vec4 stores took half as long as scalars).
    int usedFloats() const { return extraOffset + extraFloats; }
    int stride() const { return (usedFloats() + 3) / 4 * 4; }
    bool isHalf(const std::string& global) const;
};
// Common field `f`'s value (a GLSL expression of its global's type) from the words `fetch`
// reads ("rsl_gbufferAt", a function, or "rsl_gbuffer[", an array) at `base` plus its offset,
// and the statements that write `value` to the record's words (the G-buffer stage's
// kGBufferRecord array) there.
std::string gbufferRead(const GBufferLayout& layout, const sl::RecordField& f, const std::string& fetch,
                        const std::string& base);
std::string gbufferWrite(const GBufferLayout& layout, const sl::RecordField& f, const std::string& base,
                         const std::string& value);

struct MaterialLayout {
    RecordLayout vertex;  // what meshes with this material carry per vertex
    RecordLayout extras;  // this material's sites and varying parameters, offsets within the tail
};

// The vertex record's fields of the varying parameters: "param:" and the surface's GLSL member,
// kDisplacementParam and the displacement's.
constexpr const char* kSurfaceParam = "param:";
constexpr const char* kDisplacementParam = "displacement param:";

// The globals a surface's lighting module reads per sample (what the
// G-buffer must hold for it; I and E are derived from P).
std::vector<std::string> gbufferGlobals(const sl::EmittedShader& lighting);
// `displacement`: the G-buffer stage's displacement module, when the surface has one.
// `alsoGlobals`: globals the record holds though no module reads them (output variables).
MaterialLayout materialLayout(const sl::EmittedShader& gbuffer, const sl::EmittedShader& lighting,
                              const sl::EmittedShader* displacement = nullptr,
                              const std::vector<std::string>& alsoGlobals = {});
// Whether the G-buffer can hold global `g` for every surface (P, N, s, Cs, du, ...; not
// the outputs, the light loop's or those derived from P).
bool storableGlobal(const std::string& g);
// The floats per sample of a G-buffer that held every global a surface may read and the
// G-buffer can store, at 32 bits (what "only what the shaders read" is measured against).
int everyGlobalFloats();
// `precision` 16: the globals whose values 16-bit floats hold well enough (N and Ng, as
// directions; Cs and Os) take half the words; 32 (or anything else): every field is a float.
GBufferLayout gbufferLayout(const std::vector<std::string>& globals, int maxExtraFloats, int precision = 32);

// The packed float layout of a module's parameters in the light-parameter
// buffer: every member of its Params struct in order, strings as their id.
RecordLayout packedParamLayout(const sl::EmittedShader& module);

// Which of the scene's buffers fit in their uniform views (stage_abi.h: UniformView): the
// stages read those only there, and the others only from their storage buffers.
struct ViewedBuffers {
    bool objects = true, matrices = true, tables = true, lights = true, lightParams = true;
    bool operator==(const ViewedBuffers&) const = default;
};

// What a frame binds for its stages: `textureCount` bound textures, `uniform sampler2D
// rsl_textures[N]` at kTextureSet when above 0 (a stage with the texture prelude declares
// them), which scene buffers are read through views, and whether Illuminate rows exist.
struct StageResources {
    int textureCount = 0;
    ViewedBuffers viewed;
    bool lightsSwitchedOff = true;  // some object has a light switched off (Illuminate): the lights test it
    // An arbitrary output variable (renderer.h): the lighting pass writes it, times Oi, where
    // it writes the colour. Empty: the colour.
    std::string outputVariable;
    // Per module prefix: the rsl_defaults bits its instances set; the code of the other computed
    // defaults is left out of the stage. A module not named here keeps all of it.
    std::map<std::string, uint32_t> defaultsUsed;
    int shadowSamples = 0;  // > 0: every shadow() lookup's "samples" (kOptionShadowSamples)
    bool clipsFar = false;  // the device has clip distances: the last geometry stage clips at rsl_push.farClip
};

// The vertex stage of the depth pre-pass and the G-buffer pass for meshes
// of `vertexStride` floats per vertex record: pulls the record, projects P,
// passes the record on as varyings. And the pre-pass's fragment stage.
// `clipsFar`: it writes a clip distance for the far plane (StageResources::clipsFar).
std::string rendererVertexStage(int vertexStride, bool clipsFar = false);
std::string rendererDepthStage(int vertexStride);
// A surface's G-buffer fragment stage. A module's texture row (string id -> slot, -1 for none) starts at the table entry
// just before its space row says.
// `displacement` (prefix "D_", with derivatives) runs first; its uniform
// parameters follow the surface's in the block (displacementUniformOffset).
std::string rendererGBufferStage(const sl::EmittedShader& gbuffer, const MaterialLayout& material,
                                 const GBufferLayout& layout, const StageResources& resources = {},
                                 const sl::EmittedShader* displacement = nullptr, bool displacementMovesP = false);
// The depth pre-pass's fragment stage of a surface whose shader is a cutout
// (EmittedShader::cutoutOpacity): the G-buffer stage's code up to the shader, then the points
// of Oi 0 discarded (with the one-sided and peel tests of rendererDepthStage), nothing written.
std::string rendererCutoutDepthStage(const sl::EmittedShader& gbuffer, const MaterialLayout& material,
                                     const GBufferLayout& layout, const StageResources& resources = {},
                                     const sl::EmittedShader* displacement = nullptr, bool displacementMovesP = false);
// Where a displacement's uniform parameters start in the instance's block.
inline uint32_t displacementUniformOffset(const sl::EmittedShader& surface) { return std::max<uint32_t>(16, surface.uniformBlockSize); }
// The tessellation stages of displaced surfaces (displacement without derivatives).
std::string rendererTessControlStage(const sl::EmittedShader& displacement, const sl::EmittedShader& surface,
                                     const MaterialLayout& material, const StageResources& resources = {});
std::string rendererTessEvaluationStage(const sl::EmittedShader& displacement, const sl::EmittedShader& surface,
                                        const MaterialLayout& material, const StageResources& resources = {});
// A surface's lighting pass with the scene's light shaders linked in;
// lights[k] must have been emitted with prefix "L<k>_".
std::string rendererLightingStage(const sl::EmittedShader& lighting, const MaterialLayout& material,
                                  const GBufferLayout& layout, const std::vector<const sl::EmittedShader*>& lights,
                                  const StageResources& resources = {});

// The screen passes (docs/renderer.md).
// Atmosphere: a volume shader over the G-buffer samples whose object's entry
// (rsl_table(objectTableBase + object)) names this instance; P and I from
// the sample, Ci and Oi the lit colour (AtmosphereBinding).
std::string rendererVolumeStage(const sl::EmittedShader& volume, const GBufferLayout& layout,
                                const StageResources& resources = {});
// Imager: over the filtered pixels (kImagerBindPixels, premultiplied RGBA, a
// bucket's), P the pixel centre in raster space.
std::string rendererImagerStage(const sl::EmittedShader& imager, const StageResources& resources = {});

}  // namespace shadetree::render

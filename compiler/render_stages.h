// The renderer's stages (docs/abi.md, docs/renderer.md): the same emitted
// modules as sl2glsl's, with hooks that read the scene instead of the
// default harness.
//
// Data layout, all float records (std430 float arrays) so any set of fields fits:
//   vertex record   per mesh vertex, what the G-buffer stage interpolates (P first)
//   G-buffer record per pixel sample: material, object, the globals some
//                   surface of the scene reads, then a per-material part
//                   (stored derivative sites and varying parameters)
// Bindings, set 0 (set 1, binding 0 is the instance's uniform block):
//   G-buffer stage: 0 vertices, 1 indices, 2 G-buffer, 3 objects, 4 matrices, 5 tables
//   (set 2, binding 0: the frame's textures, in both stages, when it binds any)
//   lighting stage: 0 G-buffer, 1 pixel lists, 2 colour out, 3 objects, 4 matrices,
//                   5 tables, 6 lights, 7 light parameters
// The tables buffer (ints): rsl_tables[0] is where the shadow row starts,
// one int per bound texture slot: the index in the matrices buffer of that
// shadow map's current -> shadow-screen matrix (screen x, y in [-1, 1] over
// the map, y up), followed by current -> shadow camera; -1 for a slot that
// holds no usable shadow map (shadow() of it is lit). The rest are the
// modules' rows (spaces, texture slots, light categories) and the objects'
// Illuminate rows, found through the push constants.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "emit_glsl.h"
#include "stages.h"

namespace shadetree::sl {

struct RecordLayout {
    std::vector<RecordField> fields;
    int stride = 0;
    const RecordField* find(const std::string& name) const;
    void add(const std::string& name, int components);
};

// The G-buffer: `common` (material and object ids, then globals) and a
// per-material tail of `extraFloats` floats at `extraOffset`.
struct GBufferLayout {
    RecordLayout common;
    int extraOffset = 0;
    int extraFloats = 0;
    int stride() const { return extraOffset + extraFloats; }
};

struct MaterialLayout {
    RecordLayout vertex;  // what meshes with this material carry per vertex
    RecordLayout extras;  // this material's sites and varying parameters, offsets within the tail
};

// The globals a surface's lighting module reads per sample (what the
// G-buffer must hold for it; I and E are derived from P).
std::vector<std::string> gbufferGlobals(const EmittedShader& lighting);
// `displacement`: the G-buffer stage's displacement module, when the surface has one.
MaterialLayout materialLayout(const EmittedShader& gbuffer, const EmittedShader& lighting,
                              const EmittedShader* displacement = nullptr);
GBufferLayout gbufferLayout(const std::vector<std::string>& globals, int maxExtraFloats);

// Push constants of the G-buffer pipeline (vertex and fragment stages).
struct GBufferPush {
    float cameraToClip[16];  // column-major GLSL mat4, for `clip = M * vec4(P, 1)`
    int width;               // of the sample grid
    int firstVertex;         // in vertex records
    int firstIndex;          // in indices
    int objectId;
    int materialId;
    int vertexStride;        // floats per vertex record
    int shaderMatrix;        // index of the instance's shader->camera matrix (and +1 its inverse)
    int stringTableBase;     // the material's rows in the tables buffer
    int oneSided;            // Sides 1: fragments whose geometric normal faces away are dropped
    int height;              // of the sample grid
    float tessellationScale; // levels per sample of edge length: 1 / (samples per pixel * sqrt(ShadingRate))
    float displacementBound; // how far displacement may move P (camera space); 0: unbounded
    int displacementMatrix;  // the displacement instance's shader->camera matrix
    int displacementTableBase;  // its rows in the tables buffer
    int peel;                // a transparent layer: draw only behind the depth in the peel buffer (binding 6), and write it
};

// Push constants of the lighting pipeline.
struct LightingPush {
    int listOffset;       // into the pixel lists
    int count;            // samples of this material
    int lightCount;
    int shaderMatrix;     // index of the instance's shader->camera matrix (and +1 its inverse)
    int stringTableBase;  // the material's rows in the tables buffer: a space row, then categories
    int stringCount;      // strings in the material's table (the row length)
    int objectLightBase;  // rows of lightCount ints per object: 1 where the light is on for it (Illuminate)
    int lightModuleBase[10];  // per light module: its space row in the tables buffer
};

// The packed float layout of a module's parameters in the light-parameter
// buffer: every member of its Params struct in order, strings as their id.
RecordLayout packedParamLayout(const EmittedShader& module);

// The vertex stage of the depth pre-pass and the G-buffer pass for meshes
// of `vertexStride` floats per vertex record: pulls the record, projects P,
// passes the record on as varyings. And the pre-pass's fragment stage.
std::string rendererVertexStage(int vertexStride);
std::string rendererDepthStage(int vertexStride);
// A surface's G-buffer fragment stage. `textureCount`: the frame's bound
// textures, `layout(set = 2, binding = 0) uniform sampler2D rsl_textures[N]`
// when above 0 (a stage with the texture prelude declares them); a module's
// texture row (string id -> slot, -1 for none) starts at the table entry
// just before its space row says.
// `displacement` (prefix "D_", with derivatives) runs first; its uniform
// parameters follow the surface's in the block (displacementUniformOffset).
std::string rendererGBufferStage(const EmittedShader& gbuffer, const MaterialLayout& material,
                                 const GBufferLayout& layout, int textureCount = 0,
                                 const EmittedShader* displacement = nullptr, bool displacementMovesP = false);
// Where a displacement's uniform parameters start in the instance's block.
inline uint32_t displacementUniformOffset(const EmittedShader& surface) { return std::max<uint32_t>(16, surface.uniformBlockSize); }
// The tessellation stages of displaced surfaces (displacement without derivatives).
std::string rendererTessControlStage(int vertexStride);
std::string rendererTessEvaluationStage(const EmittedShader& displacement, const EmittedShader& surface,
                                        const MaterialLayout& material, int textureCount = 0);
// A surface's lighting pass with the scene's light shaders linked in;
// lights[k] must have been emitted with prefix "L<k>_".
// `cachedLights`: how many of the frame's lights keep their result at the
// shading point they last ran at (diffuse(), specular() and the illuminance
// loops of one point then run each light once); 0 for none.
std::string rendererLightingStage(const EmittedShader& lighting, const MaterialLayout& material,
                                  const GBufferLayout& layout, const std::vector<const EmittedShader*>& lights,
                                  int textureCount = 0, int cachedLights = 0);
// The most lights a lighting stage keeps results of (private memory per invocation).
inline constexpr int kMaxCachedLights = 256;

// The screen passes (docs/renderer.md).
// Atmosphere: a volume shader over the G-buffer samples whose object's entry
// (rsl_tables[objectTableBase + object]) names this instance; P and I from
// the sample, Ci and Oi the lit colour. Bindings: 0 G-buffer, 1 colour, 3-5 scene.
struct VolumePush {
    int count;            // samples
    int objectTableBase;  // per object: its atmosphere instance (-1: none)
    int instance;
    int stringTableBase;
    int shaderMatrix;
};
std::string rendererVolumeStage(const EmittedShader& volume, const GBufferLayout& layout, int textureCount = 0);
// Imager: over the filtered pixels (binding 0, premultiplied RGBA, a bucket's),
// P the pixel centre in raster space. Bindings 3-5: the scene buffers.
struct ImagerPush {
    int width, height;     // of the pixels in binding 0 (a bucket's)
    int stringTableBase;
    int shaderMatrix;
    int originX, originY;  // their first pixel in the image
};
std::string rendererImagerStage(const EmittedShader& imager, int textureCount = 0);

// rsl_matrices[kFrameConstants]: the frame's constants, column 0 (near, far clipping).
inline constexpr int kFrameConstants = 8;

// Light records in the lights buffer (vec4 pairs): see rendererLightingStage.
inline constexpr int kLightRecordFloats = 8;

}  // namespace shadetree::sl

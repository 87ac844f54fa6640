// The contract between the renderer's C++ and the GLSL of its stages
// (render_stages.h, docs/abi.md), defined once: the descriptor bindings of
// each pass, its push-constant block and the fixed rows of the scene's
// buffers. The stages' GLSL is written from these definitions, the renderer
// binds and fills its buffers by them, and tests/render/stage_abi_test.cpp
// checks the compiled SPIR-V against them.
#pragma once

#include <cstddef>
#include <iterator>
#include <span>
#include <string>
#include <string_view>

#include "compiler/glsl_abi.h"

namespace shadetree::render {

// Descriptor sets, as vk::ComputeLayout provides them: set 0 holds the pass's
// storage buffers (the binding enums below), set 1 the instance's uniform
// block (the compiler writes it), set 2 the frame's textures
// (`uniform sampler2D rsl_textures[N]`).
inline constexpr int kBufferSet = 0;
inline constexpr int kUniformSet = sl::kUniformBlockSet;
inline constexpr int kUniformBinding = sl::kUniformBlockBinding;
inline constexpr int kTextureSet = 2;
inline constexpr int kTextureBinding = 0;

// Uniform views of the scene's buffers (set 1, after the instance's uniform block at
// binding 0): their first kUniformViewBytes bytes, read through them wherever an index
// falls inside. Storage-buffer reads on lavapipe are gathered lane by lane and return 0
// in helper invocations (so screen-space derivatives of a value transformed by a space
// matrix came out wrong); a uniform block is read once per draw when the index is
// uniform, and in every invocation. Beyond the view, reads go to the storage buffer.
enum UniformView : int {
    kViewObjects = 1,      // kSceneBindObjects
    kViewMatrices = 2,     // kSceneBindMatrices
    kViewTables = 3,       // kSceneBindTables
    kViewLights = 4,       // kLightingBindLights (the lighting pass only)
    kViewLightParams = 5,  // kLightingBindLightParams (the lighting pass only)
};
inline constexpr int kSceneViewCount = 3;     // the views of every pass: objects, matrices, tables
inline constexpr int kLightingViewCount = 5;  // and the lights' two
inline constexpr int kUniformViewBytes = 65536;  // a device must allow uniform blocks this large
static_assert(kViewTables == kSceneViewCount && kViewLightParams == kLightingViewCount, "views are bound in this order");

// The scene's buffers, at the same bindings in every pass that reads them.
enum SceneBinding : int {
    kSceneBindObjects = 3,   // mat4 pairs per object: object -> camera, camera -> object
    kSceneBindMatrices = 4,  // mat4: the fixed rows (MatrixRow), then shader spaces, named spaces, shadow maps
    kSceneBindTables = 5,    // int: the tables (render_stages.h)
};

// Set 0 of the depth pre-pass and the G-buffer pass (every stage of their pipelines).
enum GBufferBinding : int {
    kGBufferBindVertices = 0,  // float: the vertex records
    kGBufferBindIndices = 1,   // uint
    kGBufferBindGBuffer = 2,   // float: a record per sample
    kGBufferBindObjects = kSceneBindObjects,
    kGBufferBindMatrices = kSceneBindMatrices,
    kGBufferBindTables = kSceneBindTables,
    kGBufferBindPeel = 6,      // float per sample: the depth of the layer in front (depth peeling)
    kGBufferBindSurface = 7,   // ivec2 per sample: the object drawn there (filled with -1: none) and the bits of
                               // its P.z (the resolve's depth, read without the record); the sample passes' too
    kGBufferBindingCount = 8,
};

// Set 0 of the lighting pass.
enum LightingBinding : int {
    kLightingBindGBuffer = 0,
    kLightingBindLists = 1,        // uint: the samples each material shades
    kLightingBindColor = 2,        // vec4 per sample: the lit colour
    kLightingBindObjects = kSceneBindObjects,
    kLightingBindMatrices = kSceneBindMatrices,
    kLightingBindTables = kSceneBindTables,
    kLightingBindLights = 6,       // the light records (LightRecordField)
    kLightingBindLightParams = 7,  // float: the lights' packed parameters (packedParamLayout)
    kLightingBindingCount = 8,
};
// A read-only texel view of one of a pass's storage buffers: a uniform texel buffer at set 0,
// after the storage buffers (binding storage count + its row's index). A pass reads a buffer
// through its view where the index differs between invocations and an earlier pass wrote it:
// llvmpipe reads a storage buffer one invocation at a time, behind a branch each, where a texel
// fetch is one gather.
struct TexelViewRow {
    int buffer;        // the storage binding it shows
    int channels;      // 32-bit channels a texel: 1, 2 or 4
    char kind;         // 'f' float, 'i' int, 'u' uint
    const char* name;  // the GLSL's
};
// Its GLSL declaration at `binding`.
inline std::string texelViewGlsl(int binding, const TexelViewRow& view) {
    const char* type = view.kind == 'f' ? "samplerBuffer" : view.kind == 'i' ? "isamplerBuffer" : "usamplerBuffer";
    return "layout(set = " + std::to_string(kBufferSet) + ", binding = " + std::to_string(binding) + ") uniform " + type +
           " " + view.name + ";\n";
}

// The lighting pass's texel views, for each shading point's own record and its list entry; it
// reads those two buffers only through them.
enum LightingTexelView : int {
    kLightingTexelGBuffer = kLightingBindingCount,
    kLightingTexelLists = kLightingBindingCount + 1,
};
inline constexpr TexelViewRow kLightingTexelViews[] = {
    {kLightingBindGBuffer, 1, 'f', "rsl_gbufferTexels"},
    {kLightingBindLists, 1, 'u', "rsl_listTexels"},
};
inline constexpr int kLightingTexelViewCount = 2;
static_assert(std::size(kLightingTexelViews) == kLightingTexelViewCount, "a row per LightingTexelView, in its order");

// Set 0 of the screen passes; the atmosphere and imager passes share one
// pipeline layout, so their counts are equal and a binding one of them
// leaves unused still gets a buffer.
enum AtmosphereBinding : int {
    kAtmosphereBindGBuffer = 0,
    kAtmosphereBindColor = 1,  // vec4 per sample: the lit colour (at the shading points), read and written
    kAtmosphereBindSurface = 2,  // ivec2 per sample: its object, -1 where none, and depth (kGBufferBindSurface)
    kAtmosphereBindObjects = kSceneBindObjects,
    kAtmosphereBindMatrices = kSceneBindMatrices,
    kAtmosphereBindTables = kSceneBindTables,
    kAtmosphereBindPoints = 6,  // uint per shading point: its sample (the lighting passes' lists, both rounds)
    kAtmosphereBindingCount = 7,
};
enum ImagerBinding : int {
    kImagerBindPixels = 0,  // vec4 per filtered pixel (a bucket's), premultiplied, read and written
    kImagerBindObjects = kSceneBindObjects,
    kImagerBindMatrices = kSceneBindMatrices,
    kImagerBindTables = kSceneBindTables,
    kImagerBindingCount = 7,
};
static_assert(int(kAtmosphereBindingCount) == int(kImagerBindingCount), "the screen passes share one pipeline layout");
inline constexpr int kScreenBindingCount = kAtmosphereBindingCount;

// The bindings each pass may declare, for checks over all of them (stage_abi_test).
inline constexpr int kGBufferBindings[] = {kGBufferBindVertices, kGBufferBindIndices, kGBufferBindGBuffer,
                                           kGBufferBindObjects,  kGBufferBindMatrices, kGBufferBindTables,
                                           kGBufferBindPeel,     kGBufferBindSurface};
inline constexpr int kLightingBindings[] = {kLightingBindGBuffer, kLightingBindLists,  kLightingBindColor,
                                            kLightingBindObjects, kLightingBindMatrices, kLightingBindTables,
                                            kLightingBindLights,  kLightingBindLightParams};
inline constexpr int kAtmosphereBindings[] = {kAtmosphereBindGBuffer, kAtmosphereBindColor,    kAtmosphereBindSurface,
                                              kAtmosphereBindObjects, kAtmosphereBindMatrices, kAtmosphereBindTables,
                                              kAtmosphereBindPoints};
inline constexpr int kImagerBindings[] = {kImagerBindPixels, kImagerBindObjects, kImagerBindMatrices, kImagerBindTables};

// The first rows of the matrices buffer: each fixed space to current, then
// back; then the frame's constants, column 0 (near, far clipping).
enum MatrixRow : int {
    kMatrixWorld = 0,
    kMatrixScreen = 2,
    kMatrixRaster = 4,
    kMatrixNdc = 6,
    kFrameConstants = 8,
    kFixedMatrixRows = 9,  // the shaders' and named spaces follow
};

// rsl_tables[kShadowRowEntry]: where the shadow row starts (render_stages.h).
inline constexpr int kShadowRowEntry = 0;

// A light's record in the lights buffer, kLightRecordFloats floats (a vec4 in GLSL). The light
// loop reads it for every light at every shading point, and lavapipe gathers each value read there
// lane by lane: the record is as few values as it can be.
enum LightRecordField : int {
    kLightKind = 0,          // its module of the lighting stage (its "L<k>_" prefix) and LightKindBit flags
    kLightParamBase = 1,     // where its parameters start in the light-parameter buffer
    kLightShaderMatrix = 2,  // its shader -> camera matrix (and +1 the inverse)
    kLightRecordFloats = 4,
};
// A light's kind: its module in the low bits, and flags above them (a small integer, held as a float).
enum LightKindBit : int {
    kLightModuleBits = 15,
    kLightAmbientBit = 16,      // an ambient light (no illuminate or solar)
    kLightNonDiffuseBit = 32,   // its __nondiffuse is not 0
    kLightNonSpecularBit = 64,  // its __nonspecular is not 0
};

// One member of a push-constant block: its GLSL declaration and where the
// C++ struct holds it (the name is the same in both).
struct PushMember {
    std::string_view glslType;  // "int", "float" or "mat4"
    std::string_view name;
    int arrayLength = 0;        // 0: not an array
    size_t offset = 0;          // offsetof in the C++ struct
};

// The GLSL layout of a push-constant block (std430): a member's size and alignment in bytes.
constexpr size_t pushMemberAlignment(const PushMember& m) { return m.glslType == "mat4" ? 16 : 4; }
constexpr size_t pushMemberSize(const PushMember& m) {
    return (m.glslType == "mat4" ? 64 : 4) * size_t(m.arrayLength > 0 ? m.arrayLength : 1);
}
// True when `members`, in order, lie where GLSL puts them and fill a struct
// of `structSize` bytes: the C++ struct and the block written from the same
// list then agree, member for member.
constexpr bool pushMembersMatch(std::span<const PushMember> members, size_t structSize) {
    size_t end = 0;
    for (const PushMember& m : members) {
        const size_t align = pushMemberAlignment(m);
        if (m.offset != (end + align - 1) / align * align) return false;
        end = m.offset + pushMemberSize(m);
    }
    return end == structSize;
}
// `layout(push_constant) uniform RslPush { ... } rsl_push;` with `members` (`instance` names it).
std::string pushConstantBlockGlsl(std::span<const PushMember> members, std::string_view instance = "rsl_push");

// Push constants of the G-buffer pipeline (vertex and fragment stages).
struct GBufferPush {
    float cameraToClip[16];  // column-major GLSL mat4, for `clip = M * vec4(P, 1)`
    int width;               // of the sample grid
    int firstVertex;         // in vertex records
    int firstIndex;          // in indices
    int objectId;
    int vertexStride;        // floats per vertex record
    int shaderMatrix;        // index of the instance's shader->camera matrix (and +1 its inverse)
    int stringTableBase;     // the material's rows in the tables buffer
    int oneSided;            // Sides 1: fragments whose geometric normal faces away are dropped
    int height;              // of the sample grid
    float tessellationScale; // levels per sample of edge length: 1 / (samples per pixel * sqrt(ShadingRate))
    float displacementBound; // how far displacement may move P (camera space); 0: unbounded
    int displacementMatrix;  // the displacement instance's shader->camera matrix
    int displacementTableBase;  // its rows in the tables buffer
    int peel;                // a transparent layer: draw only behind the depth in the peel buffer, and write it
    float farClip;           // camera-space z past which nothing is drawn (a perspective Clipping's far); 0: none
    float chordError;        // samples a displaced surface's tessellation may lie from it
};
inline constexpr PushMember kGBufferPushMembers[] = {
    {"mat4", "cameraToClip", 0, offsetof(GBufferPush, cameraToClip)},
    {"int", "width", 0, offsetof(GBufferPush, width)},
    {"int", "firstVertex", 0, offsetof(GBufferPush, firstVertex)},
    {"int", "firstIndex", 0, offsetof(GBufferPush, firstIndex)},
    {"int", "objectId", 0, offsetof(GBufferPush, objectId)},
    {"int", "vertexStride", 0, offsetof(GBufferPush, vertexStride)},
    {"int", "shaderMatrix", 0, offsetof(GBufferPush, shaderMatrix)},
    {"int", "stringTableBase", 0, offsetof(GBufferPush, stringTableBase)},
    {"int", "oneSided", 0, offsetof(GBufferPush, oneSided)},
    {"int", "height", 0, offsetof(GBufferPush, height)},
    {"float", "tessellationScale", 0, offsetof(GBufferPush, tessellationScale)},
    {"float", "displacementBound", 0, offsetof(GBufferPush, displacementBound)},
    {"int", "displacementMatrix", 0, offsetof(GBufferPush, displacementMatrix)},
    {"int", "displacementTableBase", 0, offsetof(GBufferPush, displacementTableBase)},
    {"int", "peel", 0, offsetof(GBufferPush, peel)},
    {"float", "farClip", 0, offsetof(GBufferPush, farClip)},
    {"float", "chordError", 0, offsetof(GBufferPush, chordError)},
};
static_assert(sizeof(GBufferPush) <= 128, "GBufferPush outgrows the push constants every device has");
static_assert(pushMembersMatch(kGBufferPushMembers, sizeof(GBufferPush)), "GBufferPush and kGBufferPushMembers differ");

// Push constants of the lighting pipeline.
inline constexpr int kMaxLightModules = 10;
static_assert(kMaxLightModules <= kLightModuleBits + 1, "a light's kind holds its module");
struct LightingPush {
    int listOffset;       // into the pixel lists
    int count;            // samples of this material
    int lightCount;
    int shaderMatrix;     // index of the instance's shader->camera matrix (and +1 its inverse)
    int stringTableBase;  // the material's rows in the tables buffer: a space row, then categories
    int stringCount;      // strings in the material's table (the row length)
    int objectLightBase;  // rows of lightCount ints per object: 1 where the light is on for it (Illuminate);
                          // -1 where every light is on for every object (no rows, nothing to read)
    int ambientLightBase;   // in the tables buffer: the ambient lights' indices, in order (ambient() runs only them)
    int ambientLightCount;
    int lightModuleBase[kMaxLightModules];  // per light module: its space row in the tables buffer
};
inline constexpr PushMember kLightingPushMembers[] = {
    {"int", "listOffset", 0, offsetof(LightingPush, listOffset)},
    {"int", "count", 0, offsetof(LightingPush, count)},
    {"int", "lightCount", 0, offsetof(LightingPush, lightCount)},
    {"int", "shaderMatrix", 0, offsetof(LightingPush, shaderMatrix)},
    {"int", "stringTableBase", 0, offsetof(LightingPush, stringTableBase)},
    {"int", "stringCount", 0, offsetof(LightingPush, stringCount)},
    {"int", "objectLightBase", 0, offsetof(LightingPush, objectLightBase)},
    {"int", "ambientLightBase", 0, offsetof(LightingPush, ambientLightBase)},
    {"int", "ambientLightCount", 0, offsetof(LightingPush, ambientLightCount)},
    {"int", "lightModuleBase", kMaxLightModules, offsetof(LightingPush, lightModuleBase)},
};
static_assert(pushMembersMatch(kLightingPushMembers, sizeof(LightingPush)), "LightingPush and kLightingPushMembers differ");

// Push constants of the atmosphere pass.
struct VolumePush {
    int count;            // shading points (kAtmosphereBindPoints' entries)
    int objectTableBase;  // per object: its atmosphere instance (-1: none)
    int instance;
    int stringTableBase;
    int shaderMatrix;
};
inline constexpr PushMember kVolumePushMembers[] = {
    {"int", "count", 0, offsetof(VolumePush, count)},
    {"int", "objectTableBase", 0, offsetof(VolumePush, objectTableBase)},
    {"int", "instance", 0, offsetof(VolumePush, instance)},
    {"int", "stringTableBase", 0, offsetof(VolumePush, stringTableBase)},
    {"int", "shaderMatrix", 0, offsetof(VolumePush, shaderMatrix)},
};
static_assert(pushMembersMatch(kVolumePushMembers, sizeof(VolumePush)), "VolumePush and kVolumePushMembers differ");

// Push constants of the imager pass.
struct ImagerPush {
    int width, height;     // of the pixels in kImagerBindPixels (a bucket's)
    int stringTableBase;
    int shaderMatrix;
    int originX, originY;  // their first pixel in the image
};
inline constexpr PushMember kImagerPushMembers[] = {
    {"int", "width", 0, offsetof(ImagerPush, width)},
    {"int", "height", 0, offsetof(ImagerPush, height)},
    {"int", "stringTableBase", 0, offsetof(ImagerPush, stringTableBase)},
    {"int", "shaderMatrix", 0, offsetof(ImagerPush, shaderMatrix)},
    {"int", "originX", 0, offsetof(ImagerPush, originX)},
    {"int", "originY", 0, offsetof(ImagerPush, originY)},
};
static_assert(pushMembersMatch(kImagerPushMembers, sizeof(ImagerPush)), "ImagerPush and kImagerPushMembers differ");

}  // namespace shadetree::render

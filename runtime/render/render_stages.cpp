#include "render_stages.h"

#include <algorithm>

#include "compiler/frontend/globals.h"
#include "compiler/stage_assembly.h"

namespace shadetree::render {

using namespace sl;
using namespace sl::stages;

std::string pushConstantBlockGlsl(std::span<const PushMember> members, std::string_view instance) {
    std::string s = "layout(push_constant) uniform RslPush\n{\n";
    for (const PushMember& m : members) {
        s += "    " + std::string(m.glslType) + " " + std::string(m.name);
        if (m.arrayLength > 0) s += "[" + std::to_string(m.arrayLength) + "]";
        s += ";\n";
    }
    return s + "} " + std::string(instance) + ";\n";
}

const RecordField* RecordLayout::find(const std::string& name) const {
    for (const RecordField& f : fields)
        if (f.name == name) return &f;
    return nullptr;
}

void RecordLayout::add(const std::string& name, int n) {
    if (find(name)) return;
    fields.push_back({name, stride, n});
    stride += n;
}

namespace {

// Whether module `m` reads (or writes) global `g`.
bool readsGlobal(const EmittedShader& m, const char* g) { return std::find(m.globals.begin(), m.globals.end(), g) != m.globals.end(); }

// Globals the G-buffer never stores: the light loop's, the outputs, and
// those derived from P or constant per frame.
bool derivedOrLightLoop(const std::string& g) {
    return g == "L" || g == "Cl" || g == "Ol" || g == "Ci" || g == "Oi" || g == "I" || g == "E" ||
           g == "ncomps" || g == "time" || g == "dtime" || g == "alpha" || g == "Ps";
}

int paramFloats(const ParamMember& p) {
    return components(p.type.base) * (p.type.isArray() ? std::max(p.type.arrayLength, 1) : 1);
}

// Loads member `m` of a Params struct from a float array (or a function of the index, `by`).
std::string loadParam(const std::string& target, const ParamMember& m, const std::string& buf,
                      const std::string& base, int offset, ReadBy by = ReadBy::Index) {
    std::string s;
    const int c = components(m.type.base);
    const BaseType t = m.type.base == BaseType::String ? BaseType::String : m.type.base;
    if (m.glslType == "uint")
        return "    " + target + " = floatBitsToUint(" + readFloats(buf, base, offset, 1, BaseType::Float, by) + ");\n";
    if (m.type.isArray()) {
        for (int k = 0; k < m.type.arrayLength; ++k)
            s += "    " + target + "[" + std::to_string(k) + "] = " + readFloats(buf, base, offset + k * c, c, t, by) + ";\n";
        return s;
    }
    return "    " + target + " = " + readFloats(buf, base, offset, c, t, by) + ";\n";
}

// A storage buffer of set 0: `[access] buffer <block> { <type> <name>[]; };` at `binding`.
std::string storageBuffer(int binding, const char* access, const char* block, const char* type, const char* name) {
    return "layout(std430, set = " + std::to_string(kBufferSet) + ", binding = " + std::to_string(binding) + ") " + access +
           (*access ? " " : "") + "buffer " + block + " { " + type + " " + name + "[]; };\n";
}

// A uniform view (UniformView): the first kUniformViewBytes of a storage buffer, as `count` `type`s.
std::string uniformView(int binding, const char* block, const char* type, const char* name, int count) {
    return "layout(std140, set = " + std::to_string(kUniformSet) + ", binding = " + std::to_string(binding) +
           ") uniform " + block + " { " + type + " " + name + "[" + std::to_string(count) + "]; };\n";
}

// An accessor `<type> <fn>(int i)` of a storage buffer: through its view when the buffer fits
// there (`viewed`), else the buffer itself. A view of vec4s or ivec4s holds four scalars an
// element (std140 pads scalar arrays to 16 bytes). One or the other, never a test per read:
// llvmpipe runs both sides of a condition it cannot prove uniform.
std::string viewedRead(bool viewed, const char* type, const char* fn, const char* view, const char* buffer,
                       int elementBytes) {
    const bool scalar = elementBytes == 4;
    return std::string(type) + " " + fn + "(int i) { return " +
           (viewed ? view + std::string(scalar ? "[i >> 2][i & 3]" : "[i]") : buffer + std::string("[i]")) + "; }\n";
}

// The scene's buffers (SceneBinding) with their views, read through rsl_object(), rsl_matrix()
// and rsl_table(), and the fixed rows of the matrices buffer (MatrixRow).
std::string sceneBuffers(const ViewedBuffers& viewed) {
    std::string s;
    const std::pair<const char*, int> rows[] = {{"WORLD", kMatrixWorld}, {"SCREEN", kMatrixScreen}, {"RASTER", kMatrixRaster},
                                                {"NDC", kMatrixNdc}, {"FRAME_CONSTANTS", kFrameConstants}};
    for (const auto& [name, row] : rows) s += "#define RSL_MATRIX_" + std::string(name) + " " + std::to_string(row) + "\n";
    s += "#define RSL_SHADOW_ROW_ENTRY " + std::to_string(kShadowRowEntry) + "\n";
    s += storageBuffer(kSceneBindObjects, "readonly", "RslObjects", "mat4", "rsl_objects");
    s += storageBuffer(kSceneBindMatrices, "readonly", "RslMatrices", "mat4", "rsl_matrices");
    s += storageBuffer(kSceneBindTables, "readonly", "RslTables", "int", "rsl_tables");
    s += uniformView(kViewObjects, "RslObjectView", "mat4", "rsl_objectView", kUniformViewBytes / 64);
    s += uniformView(kViewMatrices, "RslMatrixView", "mat4", "rsl_matrixView", kUniformViewBytes / 64);
    s += uniformView(kViewTables, "RslTableView", "ivec4", "rsl_tableView", kUniformViewBytes / 16);
    s += viewedRead(viewed.objects, "mat4", "rsl_object", "rsl_objectView", "rsl_objects", 64);
    s += viewedRead(viewed.matrices, "mat4", "rsl_matrix", "rsl_matrixView", "rsl_matrices", 64);
    s += viewedRead(viewed.tables, "int", "rsl_table", "rsl_tableView", "rsl_tables", 4);
    return s;
}

// The lights' buffers (the lighting pass), read through rsl_light() and rsl_lightParam().
std::string lightBuffers(const ViewedBuffers& viewed) {
    std::string s = storageBuffer(kLightingBindLights, "readonly", "RslLights", "vec4", "rsl_lights");
    s += storageBuffer(kLightingBindLightParams, "readonly", "RslLightParams", "float", "rsl_lightParams");
    s += uniformView(kViewLights, "RslLightView", "vec4", "rsl_lightView", kUniformViewBytes / 16);
    s += uniformView(kViewLightParams, "RslLightParamView", "vec4", "rsl_lightParamView", kUniformViewBytes / 16);
    s += viewedRead(viewed.lights, "vec4", "rsl_light", "rsl_lightView", "rsl_lights", 16);
    s += viewedRead(viewed.lightParams, "float", "rsl_lightParam", "rsl_lightParamView", "rsl_lightParams", 4);
    return s;
}

// Spaces from the scene (docs/renderer.md): fixed spaces by their predefined
// ids, "object" from the object's matrices, "shader" from the running
// shader's instance, named ones through the running module's table row.
constexpr const char* kSceneSpaceHooks = R"(int rsl_objectId = 0;
int rsl_spaceRow = 0;      // the running module's row in the tables
int rsl_shaderMatrix = 0;  // the running shader instance's shader->camera matrix
#ifndef RSL_SHADER_MATRIX
#define RSL_SHADER_MATRIX rsl_shaderMatrix
#endif
mat4 rsl_space(int space, bool toCurrent)
{
    int k = toCurrent ? 0 : 1;
    if (space == rsl_str_current || space == rsl_str_camera) return mat4(1.0);
    if (space == rsl_str_object) return rsl_object(2 * rsl_objectId + k);
    if (space == rsl_str_shader) return rsl_matrix(RSL_SHADER_MATRIX + k);
    if (space == rsl_str_world) return rsl_matrix(RSL_MATRIX_WORLD + k);
    if (space == rsl_str_screen) return rsl_matrix(RSL_MATRIX_SCREEN + k);
    if (space == rsl_str_raster) return rsl_matrix(RSL_MATRIX_RASTER + k);
    if (space == rsl_str_NDC) return rsl_matrix(RSL_MATRIX_NDC + k);
    int m = rsl_table(rsl_spaceRow + space);
    return m < 0 ? mat4(1.0) : rsl_matrix(m + k);
}
mat4 rsl_toCurrent(int space) { return rsl_space(space, true); }
mat4 rsl_fromCurrent(int space) { return rsl_space(space, false); }
// The frame's constants (matrix row kFrameConstants): column 0 is (near, far, shadow bias).
vec2 rsl_clipping() { return rsl_matrix(RSL_MATRIX_FRAME_CONSTANTS)[0].xy; }
)";

// Textures (docs/renderer.md): the running module's texture row maps a string
// id to a slot of rsl_textures (-1: none bound, the lookup answers its fill
// value). The row's base is the int just before the module's space row.
// Slots are selected by a switch, so no dynamic indexing of the sampler
// array is needed. (s, t) = (0, 0) is the top-left texel, the first row the
// image files hold and the renderer uploads first.
// `shadowSamples` > 0: every shadow() lookup's "samples" (kOptionShadowSamples), else its own.
std::string textureHooks(int textureCount, int shadowSamples) {
    std::string s = "#define RSL_SHADOW_SAMPLES(o) " + (shadowSamples > 0 ? std::to_string(shadowSamples) + ".0" : std::string("o.samples")) + "\n";
    // The frame's shadow bias (Option "shadow" "bias", or bias0 and bias1's mean): the constants row.
    s += "float rsl_shadowBias() { return rsl_matrix(RSL_MATRIX_FRAME_CONSTANTS)[0].z; }\n";
    s += R"(int rsl_textureSlot(int name)
{
    int row = rsl_table(rsl_spaceRow - 1);
    return row < 0 || name < 0 ? -1 : rsl_table(row + name);
}
vec4 rsl_textureChannels(vec4 c, int channel, float fill)
{
    vec4 r = vec4(fill);
    for (int k = 0; k < 4; ++k)
        if (channel + k >= 0 && channel + k < 4) r[k] = c[channel + k];
    return r;
}
)";
    if (textureCount > 0) {
        s += "layout(set = " + std::to_string(kTextureSet) + ", binding = " + std::to_string(kTextureBinding) +
             ") uniform sampler2D rsl_textures[" + std::to_string(textureCount) + "];\n";
        s += "vec4 rsl_textureGrad(int slot, vec2 st, vec2 dx, vec2 dy)\n{\n    switch (slot)\n    {\n";
        for (int k = 0; k < textureCount; ++k)
            s += "    case " + std::to_string(k) + ": return textureGrad(rsl_textures[" + std::to_string(k) + "], st, dx, dy);\n";
        s += "    }\n    return vec4(0.0);\n}\n";
        // Single texels of level 0 (shadow maps: depths are compared, never filtered).
        s += "vec4 rsl_texelFetch(int slot, ivec2 p)\n{\n    switch (slot)\n    {\n";
        for (int k = 0; k < textureCount; ++k)
            s += "    case " + std::to_string(k) + ": return texelFetch(rsl_textures[" + std::to_string(k) + "], p, 0);\n";
        s += "    }\n    return vec4(0.0);\n}\n";
        s += "ivec2 rsl_textureSize(int slot)\n{\n    switch (slot)\n    {\n";
        for (int k = 0; k < textureCount; ++k)
            s += "    case " + std::to_string(k) + ": return textureSize(rsl_textures[" + std::to_string(k) + "], 0);\n";
        s += "    }\n    return ivec2(1);\n}\n";
    } else {
        s += "vec4 rsl_textureGrad(int slot, vec2 st, vec2 dx, vec2 dy) { return vec4(0.0); }\n";
        s += "vec4 rsl_texelFetch(int slot, ivec2 p) { return vec4(0.0); }\n";
        s += "ivec2 rsl_textureSize(int slot) { return ivec2(1); }\n";
    }
    s += R"(vec4 rsl_textureSample(int name, int channel, vec2 st, vec2 dstdx, vec2 dstdy, rsl_textureOptions o)
{
    int slot = rsl_textureSlot(name);
    if (slot < 0) return vec4(o.fill);
    // The blur widens the footprint; with no derivatives it alone picks the level.
    vec2 dx = dstdx + vec2(o.sblur, 0.0), dy = dstdy + vec2(0.0, o.tblur);
    return rsl_textureChannels(rsl_textureGrad(slot, st, dx, dy), channel, o.fill);
}
// Lat-long (README caveat 6, as Aqsis and PRMan): +z is t = 0, +x is s = 0.5.
vec2 rsl_latLong(vec3 R)
{
    const float pi = 3.14159265358979;
    float len = max(length(R), 1e-30);
    float s = (R.x == 0.0 && R.y == 0.0) ? 0.5 : 0.5 + atan(R.y, R.x) / (2.0 * pi);
    return vec2(s, acos(clamp(R.z / len, -1.0, 1.0)) / pi);
}
vec4 rsl_environmentSample(int name, int channel, vec3 R, vec3 dRdx, vec3 dRdy, rsl_textureOptions o)
{
    int slot = rsl_textureSlot(name);
    if (slot < 0) return vec4(o.fill);
    vec2 st = rsl_latLong(R);
    vec2 dx = rsl_latLong(R + dRdx) - st, dy = rsl_latLong(R + dRdy) - st;
    dx.x -= round(dx.x);  // across the seam s wraps
    dy.x -= round(dy.x);
    dx += vec2(o.sblur, 0.0);
    dy += vec2(0.0, o.tblur);
    return rsl_textureChannels(rsl_textureGrad(slot, st, dx, dy), channel, o.fill);
}
// Shadow maps (docs/renderer.md). rsl_table(RSL_SHADOW_ROW_ENTRY) is where the shadow row
// starts: per texture slot, the index of its current -> shadow-screen matrix
// (screen x, y in [-1, 1] over the map, y up), followed by current -> shadow
// camera; -1 where the slot holds no usable shadow map.
int rsl_shadowMatrix(int slot) { return slot < 0 ? -1 : rsl_table(rsl_table(RSL_SHADOW_ROW_ENTRY) + slot); }
// (s, t) in the map ((0, 0): the top-left corner, the first row uploaded) and w (> 0 in front).
vec3 rsl_shadowST(int m, vec3 P)
{
    vec4 h = vec4(P, 1.0) * rsl_matrix(m);
    return vec3(0.5 + 0.5 * h.x / h.w, 0.5 - 0.5 * h.y / h.w, h.w);
}
// Percentage-closer filtering: the fraction of the map's depths over the
// filter region that are nearer the light than P, less the bias (P's
// depth is compared with each, as RenderMan's shadow() does; a wide region
// on a surface at a grazing angle to the light needs a larger bias). The
// region is a gaussian whose covariance (in texels) is the projected
// footprint dPdx, dPdy, plus the blur (a standard deviation of blur / 2 of
// the map's size, the amount PRMan and Aqsis give), plus about a texel
// (reconstruction), cut off at two standard deviations as Aqsis's filter.
// It is sampled deterministically with o.samples texel fetches (n x n, n
// the rounded square root), stratified in polar coordinates: n rings of equal
// weight of the gaussian (the inverse of its radial distribution) times n
// angles, each ring turned by half a step, so every fetch weighs the same.
// Outside the map, behind its camera, or with no shadow map bound: 0 (lit).
float rsl_shadowSample(int name, vec3 P, vec3 dPdx, vec3 dPdy, rsl_textureOptions o)
{
    int slot = rsl_textureSlot(name);
    int m = rsl_shadowMatrix(slot);
    if (m < 0) return 0.0;
    vec3 c = rsl_shadowST(m, P);
    float z = (vec4(P, 1.0) * rsl_matrix(m + 1)).z;
    if (!(c.z > 0.0 && z > 0.0) || any(lessThan(c.xy, vec2(0.0))) || any(greaterThan(c.xy, vec2(1.0)))) return 0.0;
    ivec2 size = rsl_textureSize(slot);
    vec2 res = vec2(size);
    vec2 ex = vec2(0.0), ey = vec2(0.0);  // the footprint's sides in texels
    if (dot(dPdx, dPdx) + dot(dPdy, dPdy) > 0.0)
    {
        vec3 cx = rsl_shadowST(m, P + dPdx), cy = rsl_shadowST(m, P + dPdy);
        if (cx.z > 0.0 && cy.z > 0.0)
        {
            ex = clamp((cx.xy - c.xy) * res, -res, res);
            ey = clamp((cy.xy - c.xy) * res, -res, res);
        }
    }
    const float recon = 1.3 / 6.28318531;  // a variance of about 1/(2 pi) texel^2 per texel of footprint
    vec2 blur = 0.5 * vec2(o.sblur, o.tblur) * res;
    float cxx = recon * (1.0 + ex.x * ex.x + ey.x * ey.x) + blur.x * blur.x;
    float cyy = recon * (1.0 + ex.y * ex.y + ey.y * ey.y) + blur.y * blur.y;
    float cxy = recon * (ex.x * ex.y + ey.x * ey.y);
    // Its axes: the Cholesky factor L (C = L L^T) maps the unit gaussian onto it.
    float l00 = sqrt(cxx), l10 = cxy / l00, l11 = sqrt(max(cyy - l10 * l10, 1e-6));
    int n = clamp(int(sqrt(max(RSL_SHADOW_SAMPLES(o), 1.0)) + 0.5), 1, 16);
    vec2 centre = c.xy * res;
    float shadowed = 0.0, total = 0.0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            // Ring i: the middle of the weight from i/n to (i+1)/n of the gaussian within 2 deviations (1 - e^-2 of it).
            float r = n == 1 ? 0.0 : sqrt(-2.0 * log(1.0 - (float(i) + 0.5) / float(n) * 0.86466472));
            float a = 6.28318531 * (float(j) + 0.5 + 0.5 * float(i)) / float(n);
            vec2 u = r * vec2(cos(a), sin(a));
            ivec2 texel = ivec2(floor(centre + vec2(l00 * u.x, l10 * u.x + l11 * u.y)));
            if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) continue;
            total += 1.0;
            if (z > rsl_texelFetch(slot, texel).x + o.bias) shadowed += 1.0;
        }
    return total > 0.0 ? shadowed / total : 0.0;
}
)";
    return s;
}

// What the shading passes write of a colour: NaN as 0 and the infinities as float's largest, so
// that the passes after (sharing, compositing, the filter) have finite colours to sum; a
// shader's exp(100) or log(0) shows as the brightest or darkest value a pixel holds.
constexpr const char* kFiniteColor =
    "vec4 rsl_finiteColor(vec4 c)\n{\n    vec4 largest = vec4(uintBitsToFloat(0x7f7fffffu));\n"
    "    return mix(clamp(c, -largest, largest), vec4(0.0), isnan(c));\n}\n";

// Passes without lights: the G-buffer pass (docs/abi.md) and the screen passes.
constexpr const char* kNoLights = R"(int rsl_lightCount() { return 0; }
bool rsl_evalLight(int light, vec3 Ps, vec3 Ns, out vec3 L, out vec3 Cl, out vec3 Ol) { L = Cl = Ol = vec3(0.0); return false; }
bool rsl_lightInCategory(int light, int category) { return false; }
vec3 rsl_ambientLight(vec3 Ps, vec3 Ns) { return vec3(0.0); }
float rsl_lightNonDiffuse(int light) { return 0.0; }
float rsl_lightNonSpecular(int light) { return 0.0; }
)";

// option(name, v): what the frame says (its constants row, kFrameConstants): "Format" (xres,
// yres, pixel aspect), "FrameAspectRatio", "CropWindow" (xmin, xmax, ymin, ymax) and "Clipping"
// (near, far), each into a value of its own size; 0 and v as it was for any other name or size.
std::string optionHook(const MessageHook& h) {
    // Each option's value type, and where its floats sit in the constants: column, first row.
    struct Answer {
        const char* name;
        const char* glslType;
        int floats, column, row;
    };
    constexpr Answer answers[] = {{"Format", "float[3]", 3, 1, 0},
                                  {"FrameAspectRatio", "float", 1, 1, 3},
                                  {"CropWindow", "float[4]", 4, 2, 0},
                                  {"Clipping", "float[2]", 2, 0, 0}};
    std::string s = messageHookSignature(h) + "\n{\n    mat4 c = rsl_matrix(RSL_MATRIX_FRAME_CONSTANTS);\n";
    for (const Answer& a : answers) {
        if (h.glslType != a.glslType) continue;
        s += std::string("    if (name == rsl_str_") + a.name + ")\n    {\n";
        for (int i = 0; i < a.floats; ++i) {
            const std::string value = "c[" + std::to_string(a.column) + "][" + std::to_string(a.row + i) + "]";
            s += "        v" + (a.floats == 1 ? std::string() : "[" + std::to_string(i) + "]") + " = " + value + ";\n";
        }
        s += "        return 1.0;\n    }\n";
    }
    return s + "    return 0.0;\n}\n";
}

// textureinfo(name, "resolution", float[2] v): the bound texture's size (level 0); 0 and v as it
// was for a texture that is not bound and for the other data. After textureHooks.
std::string textureInfoHook(const MessageHook& h) {
    std::string s = messageHookSignature(h) + "\n{\n";
    if (h.glslType == "float[2]")
        s += "    int slot = rsl_textureSlot(name);\n"
             "    if (slot < 0 || dataname != rsl_str_resolution) return 0.0;\n"
             "    ivec2 size = rsl_textureSize(slot);\n    v[0] = float(size.x);\n    v[1] = float(size.y);\n    return 1.0;\n";
    else
        s += "    return 0.0;\n";
    return s + "}\n";
}

// The hooks' definitions: option()'s from the frame, textureinfo()'s from the textures, the
// others' defaults but for those of `answered` (the stage defines them itself).
std::string messageDefaults(const std::vector<MessageHook>& hooks, const std::vector<sl::BuiltinId>& answered = {}) {
    std::string s;
    for (const MessageHook& h : hooks)
        if (h.function == sl::BuiltinId::option) s += optionHook(h);
        else if (h.function == sl::BuiltinId::textureinfo) s += textureInfoHook(h);
        else if (std::find(answered.begin(), answered.end(), h.function) == answered.end()) s += messageHookDefault(h);
    return s;
}

// The rsl_defaults bits the instances of each module set (StageResources::defaultsUsed), as the
// macro its code reads, ahead of the modules.
std::string defaultsUsedMacros(const std::vector<const EmittedShader*>& modules, const StageResources& resources) {
    std::string s;
    for (const EmittedShader* m : modules)
        if (auto it = resources.defaultsUsed.find(m->prefix); it != resources.defaultsUsed.end())
            s += "#define " + m->prefix + "RSL_DEFAULTS_USED " + std::to_string(it->second) + "u\n";
    return s;
}

// The modules of a stage that runs no lights (the G-buffer, tessellation and
// screen passes), with the prelude they call and the scene's spaces,
// textures and message hooks.
std::string modulesWithoutLights(const std::vector<const EmittedShader*>& modules, const StageResources& resources) {
    std::string s = defaultsUsedMacros(modules, resources) + preludeAndModules(modules);
    s += "#line 1 \"<renderer>\"\n";
    s += kSceneSpaceHooks;
    s += kNoLights;
    if (std::any_of(modules.begin(), modules.end(), [](const EmittedShader* m) { return hasPrelude(*m, BuiltinFamily::Texture); }))
        s += textureHooks(resources.textureCount, resources.shadowSamples);
    s += messageDefaults(messageHooks(modules));
    return s;
}

}  // namespace

RecordLayout packedParamLayout(const EmittedShader& module) {
    RecordLayout r;
    for (const ParamMember& p : module.params) r.add(p.glslName, p.glslType == "uint" ? 1 : paramFloats(p));
    return r;
}

std::vector<std::string> gbufferGlobals(const EmittedShader& lighting) {
    std::vector<std::string> out;
    for (const std::string& g : lighting.globals)
        if (!derivedOrLightLoop(g)) out.push_back(g);
    // The lights see the surface's P and N; P also gives I.
    if (std::find(out.begin(), out.end(), "P") == out.end()) out.insert(out.begin(), "P");
    return out;
}

bool storableGlobal(const std::string& g) { return !g.empty() && globalComponents(g) > 0 && !derivedOrLightLoop(g); }

int everyGlobalFloats() {
    int n = 1;  // the object
    for (const GlobalInfo& g : globalTable())
        if ((g.readableIn & shaderBit(ShaderType::Surface)) && storableGlobal(std::string(g.name))) n += components(g.type);
    return n;
}

MaterialLayout materialLayout(const EmittedShader& gbuffer, const EmittedShader& lighting, const EmittedShader* displacement,
                              const std::vector<std::string>& alsoGlobals) {
    MaterialLayout m;
    m.vertex.add("P", 3);
    m.vertex.add("Ng", 3);  // for Sides 1 (which side faces the eye)
    auto vertexGlobal = [&](const std::string& g) {
        if (g == "du" || g == "dv") {  // from the derivatives of u and v
            m.vertex.add(g == "du" ? "u" : "v", 1);
            return;
        }
        if (derivedOrLightLoop(g)) return;
        m.vertex.add(g, globalComponents(g));
    };
    for (const std::string& g : gbuffer.globals) vertexGlobal(g);
    for (const std::string& g : gbufferGlobals(lighting)) vertexGlobal(g);
    if (displacement)
        for (const std::string& g : displacement->globals) vertexGlobal(g);
    for (const std::string& g : alsoGlobals)
        if (storableGlobal(g)) vertexGlobal(g);
    // A displaced surface's normal: the displacement's N, else the surface's.
    if (displacement) m.vertex.add("N", 3);
    // Derivatives are taken against u and v.
    m.vertex.add("u", 1);
    m.vertex.add("v", 1);
    for (const ParamMember& p : lighting.params)
        if (!p.isUniform && !p.hidden) {
            m.vertex.add(kSurfaceParam + p.glslName, paramFloats(p));
            m.extras.add(kSurfaceParam + p.glslName, paramFloats(p));
        }
    // The displacement's varying parameters, per vertex too (its uniform ones are in the block).
    if (displacement)
        for (const ParamMember& p : displacement->params)
            if (!p.isUniform && !p.hidden) m.vertex.add(kDisplacementParam + p.glslName, paramFloats(p));
    for (const DerivativeSite& s : lighting.sites)
        if (s.stored) m.extras.add("site" + std::to_string(s.index), components(s.type.base));
    return m;
}

namespace {

// Globals a G-buffer of 16-bit floats holds in halves: directions (their length is not kept:
// see gbufferWrite) and colours. Not P, whose depth and position need every bit, nor s, t,
// u, v and the derivatives, which address texels and measure footprints.
bool halfableGlobal(const std::string& g) { return g == "N" || g == "Ng" || g == "Cs" || g == "Os"; }

}  // namespace

bool GBufferLayout::isHalf(const std::string& global) const {
    return std::find(halves.begin(), halves.end(), global) != halves.end();
}

GBufferLayout gbufferLayout(const std::vector<std::string>& globals, int maxExtraFloats, int precision) {
    GBufferLayout l;
    l.common.add("object", 1);  // the material is the object's (its cells row): not stored
    for (const std::string& g : globals) {
        const bool half = precision == 16 && halfableGlobal(g) && globalComponents(g) == 3;
        if (half) l.halves.push_back(g);
        l.common.add(g, half ? 2 : globalComponents(g));
    }
    l.extraOffset = l.common.stride;
    l.extraFloats = maxExtraFloats;
    return l;
}

// A half field's two words are the bits of packHalf2x16 (x, y) and (z, 0), stored as floats:
// the G-buffer's words are only loaded and stored, never computed with, so their bits survive.
std::string gbufferRead(const GBufferLayout& layout, const RecordField& f, const std::string& fetch, const std::string& base) {
    const bool array = !fetch.empty() && fetch.back() == '[';
    const std::string buf = array ? fetch.substr(0, fetch.size() - 1) : fetch;
    if (!layout.isHalf(f.name))
        return readFloats(buf, base, f.offset, f.components, BaseType::Float, array ? ReadBy::Index : ReadBy::Call);
    auto word = [&](int k) {
        const std::string at = base + " + " + std::to_string(f.offset + k);
        return "floatBitsToUint(" + buf + (array ? "[" + at + "]" : "(" + at + ")") + ")";
    };
    return "vec3(unpackHalf2x16(" + word(0) + "), unpackHalf2x16(" + word(1) + ").x)";
}

namespace {
constexpr const char* kGBufferRecord = "rsl_record";  // the G-buffer stage's words of its sample's record
}  // namespace

std::string gbufferWrite(const GBufferLayout& layout, const RecordField& f, const std::string& base, const std::string& value) {
    if (!layout.isHalf(f.name)) return writeFloats(kGBufferRecord, base, f.offset, f.components, value);
    // A direction is stored at unit length (a normal's length is any size, past a half's range);
    // a colour clamped to the half's range.
    const std::string v = f.name == "N" || f.name == "Ng" ? "rsl_unitOrZero(" + value + ")"
                                                          : "clamp(" + value + ", vec3(-65504.0), vec3(65504.0))";
    const std::string at = "    " + std::string(kGBufferRecord) + "[" + base + " + ";
    return "    { vec3 rsl_h = " + v + ";\n" + at + std::to_string(f.offset) + "] = uintBitsToFloat(packHalf2x16(rsl_h.xy));\n" + at +
           std::to_string(f.offset + 1) + "] = uintBitsToFloat(packHalf2x16(vec2(rsl_h.z, 0.0))); }\n";
}

namespace {

int attributeVectors(int stride) { return std::max(1, (stride + 3) / 4); }

// The push constants of every stage of the G-buffer pipelines (GBufferPush).
std::string gbufferPushBlock() { return pushConstantBlockGlsl(kGBufferPushMembers); }

// The vertex records and their indices.
std::string vertexBuffers() {
    return storageBuffer(kGBufferBindVertices, "readonly", "RslVertices", "float", "rsl_vertices") +
           storageBuffer(kGBufferBindIndices, "readonly", "RslIndices", "uint", "rsl_indices");
}

// Depth peeling (docs/renderer.md): a transparent layer's fragments must lie
// strictly behind the layer before it, whose depth (reversed: larger is
// nearer) the peel buffer holds per sample.
std::string peelBuffer() { return storageBuffer(kGBufferBindPeel, "", "RslPeel", "float", "rsl_peel"); }
constexpr const char* kPeelTest =
    "    int rsl_sample = int(gl_FragCoord.y) * rsl_push.width + int(gl_FragCoord.x);\n"
    "    if (rsl_push.peel != 0 && gl_FragCoord.z >= rsl_peel[rsl_sample])\n"
    "        discard;\n";

// Sides 1: a fragment whose geometric normal faces away from the eye (at the
// camera-space origin) is not drawn.
constexpr const char* kOneSidedTest =
    "    if (rsl_push.oneSided != 0 && dot(vec3(rsl_attr[0].w, rsl_attr[1].x, rsl_attr[1].y),\n"
    "                                      vec3(rsl_attr[0].x, rsl_attr[0].y, rsl_attr[0].z)) > 0.0)\n"
    "        discard;\n";

// Field `offset` of the interpolated vertex record: rsl_attr[offset / 4], component offset % 4.
std::string attr(int offset) {
    return "rsl_attr[" + std::to_string(offset / 4) + "]." + std::string(1, "xyzw"[offset % 4]);
}
std::string attr3(int offset) { return "vec3(" + attr(offset) + ", " + attr(offset + 1) + ", " + attr(offset + 2) + ")"; }

}  // namespace

// The vertex records travel as interpolated varyings (not fetched in the
// fragment stage): helper invocations at triangle edges then hold the values
// extrapolated over the triangle's plane, which derivatives need. The depth
// pre-pass and the G-buffer pass run the same vertex module, so their depths
// agree exactly for the EQUAL test.
// The far plane as a clip distance: a primitive crossing it is cut at it (a perspective depth
// has its far plane at infinity, for its precision); nothing is cut where farClip is 0.
std::string farClipDistance(const char* z) {
    return std::string("    gl_ClipDistance[0] = rsl_push.farClip > 0.0 ? rsl_push.farClip - ") + z + " : 1.0;\n";
}

std::string rendererVertexStage(int vertexStride, bool clipsFar) {
    const std::string n = std::to_string(attributeVectors(vertexStride));
    return "#version 450\n" + vertexBuffers() + gbufferPushBlock() + (clipsFar ? "out float gl_ClipDistance[1];\n" : "") +
           R"(layout(location = 0) out vec4 rsl_attr[)" + n + R"(];
void main()
{
    int v = int(rsl_indices[rsl_push.firstIndex + gl_VertexIndex]) + rsl_push.firstVertex;
    int at = v * rsl_push.vertexStride;
    for (int i = 0; i < )" + n + R"(; ++i)
        for (int k = 0; k < 4; ++k)
            rsl_attr[i][k] = 4 * i + k < rsl_push.vertexStride ? rsl_vertices[at + 4 * i + k] : 0.0;
    gl_Position = rsl_push.cameraToClip * vec4(rsl_vertices[at], rsl_vertices[at + 1], rsl_vertices[at + 2], 1.0);
)" + (clipsFar ? farClipDistance("rsl_vertices[at + 2]") : std::string()) + "}\n";
}

namespace {

// A varying parameter's value from the interpolated vertex record (rsl_attr), at field `f`.
std::string vertexParam(const std::string& indent, const ParamMember& pm, const RecordField& f) {
    const int c = components(pm.type.base);
    auto at = [&](int offset) { return c == 3 ? attr3(offset) : attr(offset); };
    if (!pm.type.isArray()) return indent + "p." + pm.glslName + " = " + at(f.offset) + ";\n";
    std::string s;
    for (int k = 0; k < pm.type.arrayLength; ++k)
        s += indent + "p." + pm.glslName + "[" + std::to_string(k) + "] = " + at(f.offset + k * c) + ";\n";
    return s;
}

// Runs displacement module `d` on the interpolated vertex record (rsl_attr)
// and moves rsl_P and rsl_N as it says. P moves at most
// rsl_push.displacementBound (when above 0; Attribute "displacementbound",
// in camera space). Its uniform parameters are in the instance's block after
// the surface's (`<surface prefix>u.<d prefix>part`), its varying ones in the
// vertex record (kDisplacementParam).
std::string runDisplacement(const EmittedShader& d, const EmittedShader& surface, const MaterialLayout& material,
                            bool derivatives) {
    const std::string& D = d.prefix;
    std::string s = "    {\n        " + D + "Globals g;\n        " + D + "Params p;\n";
    for (const std::string& g : d.globals) {
        const int c = globalComponents(g);
        std::string value = c == 3 ? "vec3(0.0)" : "0.0";
        if (g == "P" || g == "I") value = "rsl_P";
        else if (g == "N") value = "rsl_N";
        else if (g == "Ng") value = "rsl_Ng";
        else if (g == "du" || g == "dv") value = derivatives ? "rsl_" + g : "0.0";
        else if (g == "ncomps") value = "3.0";
        else if (const RecordField* f = material.vertex.find(g)) value = c == 3 ? attr3(f->offset) : attr(f->offset);
        s += "        g." + g + " = " + value + ";\n";
    }
    for (const ParamMember& pm : d.params) {
        if (pm.isUniform) s += "        p." + pm.glslName + " = " + surface.prefix + "u." + D + "part." + pm.glslName + ";\n";
        else if (const RecordField* f = material.vertex.find(kDisplacementParam + pm.glslName)) s += vertexParam("        ", pm, *f);
    }
    s += "        rsl_objectId = rsl_push.objectId;\n        rsl_spaceRow = rsl_push.displacementTableBase;\n"
         "        rsl_shaderMatrix = rsl_push.displacementMatrix;\n";
    s += "        " + D + "shade(g, p);\n";
    if (readsGlobal(d, "P"))
        s += "        vec3 moved = g.P - rsl_P;\n        float len = length(moved);\n"
             "        if (rsl_push.displacementBound > 0.0 && len > rsl_push.displacementBound)\n"
             "            moved *= rsl_push.displacementBound / len;\n"
             "        rsl_P += moved;\n";
    if (readsGlobal(d, "N")) s += "        rsl_N = g.N;\n";
    return s + "    }\n";
}

// The position, normals and (with derivatives) du, dv of the interpolated record.
std::string recordGeometry(const MaterialLayout& material, bool derivatives) {
    auto v3 = [&](const char* name) {
        const RecordField* f = material.vertex.find(name);
        return f ? attr3(f->offset) : std::string("vec3(0.0)");
    };
    std::string s = "    vec3 rsl_P = " + v3("P") + ", rsl_N = " + v3("N") + ", rsl_Ng = " + v3("Ng") + ";\n";
    if (derivatives) {
        s += "    float rsl_u = " + attr(material.vertex.find("u")->offset) + ", rsl_v = " + attr(material.vertex.find("v")->offset) + ";\n";
        // Derivatives span a shading point's step, sqrt(ShadingRate) pixels, and at least a
        // sample; texture lookups half of it (docs/renderer.md says why).
        s += "    rsl_footprint = max(1.0, 1.0 / rsl_push.tessellationScale);\n"
             "    rsl_textureFootprint = max(1.0, 0.5 / rsl_push.tessellationScale) / rsl_footprint;\n";
        s += "    rsl_uvGrad = vec4(rsl_dx(rsl_u), rsl_dy(rsl_u), rsl_dx(rsl_v), rsl_dy(rsl_v));\n";
        s += "    float rsl_du = abs(rsl_uvGrad.x) + abs(rsl_uvGrad.y), rsl_dv = abs(rsl_uvGrad.z) + abs(rsl_uvGrad.w);\n";
    }
    return s;
}

// The head both tessellation stages share: the stage's own layout line, the scene's buffers, the
// push constants, the control points' records, the stage's outputs, the displacement module and
// the instance's uniform block.
std::string tessellationHead(const std::string& layout, const std::string& outputs, const EmittedShader& displacement,
                             const EmittedShader& surface, const MaterialLayout& material, const StageResources& resources) {
    std::string s = header(false) + layout + sceneBuffers(resources.viewed) + gbufferPushBlock();
    s += "layout(location = 0) in vec4 rsl_in[][" + std::to_string(attributeVectors(material.vertex.stride)) + "];\n";
    s += outputs;
    s += modulesWithoutLights({&displacement}, resources);
    return s + uniformBlock(surface, &displacement);
}

}  // namespace

// Tessellation of displaced surfaces by their displaced chord error: the
// control stage runs the displacement at each edge's ends and at a quarter,
// half and three quarters along it, and cuts the edge into as many pieces as
// keep the straight pieces within rsl_push.chordError samples of the
// displaced surface (the error of n pieces is about that of the whole edge
// over n^2), measured as if it faced the eye (an error along the view ray
// counts too: P's depth, where surfaces meet); and into pieces of at most
// four shading steps, so that a displacement finer than the points sampled
// still gets some; at most 16 (rsl_push.tessellationScale: 1 / (samples per
// pixel * sqrt(ShadingRate))). The inside follows its edges and the centre's
// own error. An edge's level depends on its two end records only, the same
// points taken from either end, so the triangles on both sides of it cut it
// alike (no cracks).
std::string rendererTessControlStage(const EmittedShader& displacement, const EmittedShader& surface,
                                     const MaterialLayout& material, const StageResources& resources) {
    const std::string n = std::to_string(attributeVectors(material.vertex.stride));
    std::string s = tessellationHead("#extension GL_EXT_control_flow_attributes : require\nlayout(vertices = 3) out;\n",
                                     "layout(location = 0) out vec4 rsl_out[][" + n + "];\n", displacement, surface,
                                     material, resources);
    s += "vec4 rsl_attr[" + n + "];\n";
    s += "// P displaced at the record in rsl_attr (as the evaluation stage does it).\nvec3 rsl_displaced()\n{\n";
    s += recordGeometry(material, false);
    s += runDisplacement(displacement, surface, material, false);
    s += "    return rsl_P;\n}\n";
    s += R"(// Samples spanned by a camera-space length at p, as if it faced the eye.
float rsl_span(vec3 p, float len)
{
    vec4 a = rsl_push.cameraToClip * vec4(p, 1.0), b = rsl_push.cameraToClip * vec4(p + vec3(len, 0.0, 0.0), 1.0);
    return length(b.xy / max(b.w, 1e-6) - a.xy / max(a.w, 1e-6)) * 0.5 * float(rsl_push.width);
}
// Pieces for an error of `worst` samples over the whole, and at least `least`.
float rsl_pieces(float worst, float least)
{
    return clamp(ceil(max(least, sqrt(worst / max(rsl_push.chordError, 1e-6)))), 1.0, 16.0);
}
// Invocation e runs the displacement at the ends of edge e (from corner e + 1
// to e + 2, as gl_TessLevelOuter[e] names it) and at a quarter, half and three
// quarters along it; the first also at corner 0 and the centre, for the
// inside. The points' records are weights of the control points' records,
// where 0 adds nothing, so a point of an edge comes out the same from both
// triangles.
vec3 rsl_weights(int k, int e)
{
    vec3 w = vec3(0.0);
    if (k == 0) w[(e + 1) % 3] = 1.0;
    else if (k == 1) w[(e + 2) % 3] = 1.0;
    else if (k < 5) w[(e + 1) % 3] = 1.0 - 0.25 * float(k - 1), w[(e + 2) % 3] = 0.25 * float(k - 1);
    else if (k == 5) w.x = 1.0;
    else w = vec3(1.0 / 3.0);
    return w;
}
float rsl_level(int e, vec3 moved[7])
{
    vec3 A = rsl_in[(e + 1) % 3][0].xyz, B = rsl_in[(e + 2) % 3][0].xyz;  // P leads the record
    if (A.z <= 0.0 || B.z <= 0.0 || moved[0].z <= 0.0 || moved[1].z <= 0.0) return 16.0;  // clipped
    float worst = 0.0;
    for (int k = 0; k < 3; ++k)
    {
        float t = 0.25 * float(k + 1);
        precise vec3 chord = (1.0 - t) * moved[0] + t * moved[1];
        worst = max(worst, rsl_span(chord, length(moved[2 + k] - chord)));
    }
    return rsl_pieces(worst, rsl_span(0.5 * (A + B), length(A - B)) * rsl_push.tessellationScale / 4.0);
}
void main()
{
    int e = gl_InvocationID;
    rsl_out[gl_InvocationID] = rsl_in[gl_InvocationID];
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    vec3 moved[7];
    // One copy of the displacement, run at every point (not unrolled: pipelines build sooner).
    [[dont_unroll]] for (int k = 0; k < (e == 0 ? 7 : 5); ++k)
    {
        vec3 w = rsl_weights(k, e);
        for (int i = 0; i < )" + n + R"(; ++i)
        {
            precise vec4 x = w.x * rsl_in[0][i] + w.y * rsl_in[1][i] + w.z * rsl_in[2][i];
            rsl_attr[i] = x;
        }
        moved[k] = rsl_displaced();
    }
    gl_TessLevelOuter[e] = rsl_level(e, moved);
    barrier();
    if (e == 0)
    {
        // Invocation 0's edge runs from corner 1 to 2; corner 0 is its sixth point.
        float inner = max(gl_TessLevelOuter[0], max(gl_TessLevelOuter[1], gl_TessLevelOuter[2]));
        vec3 plane = (moved[5] + moved[0] + moved[1]) / 3.0;
        if (plane.z > 0.0) inner = max(inner, rsl_pieces(rsl_span(plane, length(moved[6] - plane)), 1.0));
        gl_TessLevelInner[0] = inner;
    }
}
)";
    return s;
}

// Interpolates the record at the generated point (`precise`: a point on an
// edge comes out the same from both triangles), displaces P, projects it.
// The fragment stage gets the undisplaced record and displaces again, with
// derivatives, for the normals.
std::string rendererTessEvaluationStage(const EmittedShader& displacement, const EmittedShader& surface,
                                        const MaterialLayout& material, const StageResources& resources) {
    const std::string n = std::to_string(attributeVectors(material.vertex.stride));
    std::string s = tessellationHead("layout(triangles, equal_spacing, ccw) in;\n",
                                     "layout(location = 0) out vec4 rsl_attrOut[" + n + "];\n" +
                                         (resources.clipsFar ? "out float gl_ClipDistance[1];\n" : ""),
                                     displacement, surface, material, resources);
    s += "void main()\n{\n    vec3 b = gl_TessCoord;\n    vec4 rsl_attr[" + n + "];\n";
    s += "    for (int i = 0; i < " + n + "; ++i)\n    {\n"
         "        precise vec4 x = b.x * rsl_in[0][i] + b.y * rsl_in[1][i] + b.z * rsl_in[2][i];\n"
         "        rsl_attr[i] = x;\n        rsl_attrOut[i] = x;\n    }\n";
    s += recordGeometry(material, false);
    s += runDisplacement(displacement, surface, material, false);
    s += "    gl_Position = rsl_push.cameraToClip * vec4(rsl_P, 1.0);\n";
    if (resources.clipsFar) s += farClipDistance("rsl_P.z");
    return s + "}\n";
}

std::string rendererDepthStage(int vertexStride) {
    return "#version 450\n" + gbufferPushBlock() + peelBuffer() +
           "layout(location = 0) in vec4 rsl_attr[" + std::to_string(attributeVectors(vertexStride)) + "];\n"
           "void main()\n{\n" + std::string(kOneSidedTest) + kPeelTest + "}\n";
}

namespace {

// The G-buffer stage, or (`cutoutDepth`) the depth pass's stage of a cutout surface
// (EmittedShader::cutoutOpacity): the same code up to the shader, whose points of Oi 0 are then
// discarded, and nothing written. That one tests late, so a discarded point leaves no depth.
std::string surfaceFragmentStage(const EmittedShader& m, const MaterialLayout& material, const GBufferLayout& layout,
                                 const StageResources& resources, const EmittedShader* displacement,
                                 bool displacementMovesP, bool cutoutDepth) {
    const std::string& P = m.prefix;
    std::string s = header(true);
    if (!cutoutDepth) s += "layout(early_fragment_tests) in;\n";
    s += vertexBuffers();
    s += storageBuffer(kGBufferBindGBuffer, "writeonly", "RslGBuffer", "vec4", "rsl_gbuffer");
    s += storageBuffer(kGBufferBindSurface, "writeonly", "RslSurface", "ivec2", "rsl_surfaceIds");
    s += sceneBuffers(resources.viewed);
    s += gbufferPushBlock();
    s += peelBuffer();
    s += "layout(location = 0) in vec4 rsl_attr[" + std::to_string(attributeVectors(material.vertex.stride)) + "];\n";
    s += modulesWithoutLights(displacement ? std::vector<const EmittedShader*>{displacement, &m}
                                           : std::vector<const EmittedShader*>{&m},
                              resources);
    s += uniformBlock(m, displacement);
    if (layout.isHalf("N") || layout.isHalf("Ng"))  // gbufferWrite's directions, scaled first so no length overflows
        s += "vec3 rsl_unitOrZero(vec3 v)\n{\n    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));\n"
             "    return m > 0.0 ? normalize(v / m) : vec3(0.0);\n}\n";
    s += "void main()\n{\n";
    s += kOneSidedTest;
    if (cutoutDepth) s += kPeelTest;
    s += recordGeometry(material, true);
    if (displacement) {
        // Displacement first (docs/renderer.md): it sets the P and N the surface sees; a
        // displacement that moves P also gives the geometric normal of the moved surface.
        s += runDisplacement(*displacement, m, material, true);
        if (displacementMovesP)
            s += "    vec3 rsl_moved = cross(dFdx(rsl_P), dFdy(rsl_P));\n"
                 "    if (dot(rsl_moved, rsl_moved) > 0.0)\n"
                 "        rsl_Ng = normalize(dot(rsl_moved, rsl_Ng) < 0.0 ? -rsl_moved : rsl_moved) * length(rsl_Ng);\n";
    }
    s += "    " + P + "Globals g;\n    " + P + "Params p;\n";
    auto vfield = [&](const std::string& name) { return material.vertex.find(name); };
    // Globals from the record; P and the normals as displaced; I is P (the eye is at the origin).
    auto globalValue = [&](const std::string& g, int c) -> std::string {
        if (g == "P" || g == "I") return "rsl_P";
        if (g == "N") return "rsl_N";
        if (g == "Ng") return "rsl_Ng";
        if (g == "du" || g == "dv") return "rsl_" + g;
        if (const RecordField* f = vfield(g)) return c == 3 ? attr3(f->offset) : attr(f->offset);
        return c == 3 ? "vec3(0.0)" : "0.0";
    };
    for (const std::string& g : m.globals) s += "    g." + g + " = " + globalValue(g, globalComponents(g)) + ";\n";
    for (const ParamMember& pm : m.params) {
        if (pm.isUniform) {
            s += "    p." + pm.glslName + " = " + P + "u." + pm.glslName + ";\n";
        } else if (const RecordField* f = vfield(kSurfaceParam + pm.glslName)) {
            s += vertexParam("    ", pm, *f);
        }
    }
    s += "    rsl_objectId = rsl_push.objectId;\n    rsl_spaceRow = rsl_push.stringTableBase;\n"
         "    rsl_shaderMatrix = rsl_push.shaderMatrix;\n";
    if (cutoutDepth) {
        // As the lighting pass starts a shading point (rendererLightingStage): Oi opaque.
        if (readsGlobal(m, "Oi")) s += "    g.Oi = vec3(1.0);\n    " + P + "shade(g, p);\n    if (all(equal(g.Oi, vec3(0.0)))) discard;\n";
        return s + "}\n";
    }
    s += "    " + P + "Globals before = g;\n";
    s += "    " + P + "shade(g, p);\n";
    // The record: what the lighting pass reads, as it was before shading.
    // The object and the depth (P.z, as the record holds it) in their compact buffer too: the passes
    // after look at many samples' objects, and the resolve at their depths.
    const bool shadedP = readsGlobal(m, "P");
    const std::string depth = (shadedP ? std::string("before.P") : "(" + globalValue("P", 3) + ")") + ".z";
    s += "    int rsl_at = int(gl_FragCoord.y) * rsl_push.width + int(gl_FragCoord.x);\n";
    s += "    rsl_surfaceIds[rsl_at] = ivec2(rsl_push.objectId, floatBitsToInt(" + depth + "));\n";
    // The record's words, zero where no field is, then stored a vec4 at a time.
    const int words = layout.stride();
    s += "    float " + std::string(kGBufferRecord) + "[" + std::to_string(words) + "];\n";
    s += "    for (int k = 0; k < " + std::to_string(words) + "; ++k) " + kGBufferRecord + "[k] = 0.0;\n";
    s += "    " + std::string(kGBufferRecord) + "[" + std::to_string(layout.common.find("object")->offset) +
         "] = float(rsl_push.objectId);\n";
    s += "    if (rsl_push.peel != 0) rsl_peel[rsl_at] = gl_FragCoord.z;\n";
    for (const RecordField& f : layout.common.fields) {
        if (f.name == "object") continue;
        std::string value;
        if (std::find(m.globals.begin(), m.globals.end(), f.name) != m.globals.end()) value = "before." + f.name;
        else value = globalValue(f.name, globalComponents(f.name));
        s += gbufferWrite(layout, f, "0", value);
    }
    for (const RecordField& f : material.extras.fields) {
        const int at = layout.extraOffset + f.offset;
        if (f.name.rfind("site", 0) == 0) {
            s += writeFloats(kGBufferRecord, "0", at, f.components, P + f.name);
        } else {
            const std::string name = f.name.substr(6);
            for (const ParamMember& pm : m.params)
                if (pm.glslName == name) {
                    const int c = components(pm.type.base);
                    const int n = pm.type.isArray() ? pm.type.arrayLength : 1;
                    for (int k = 0; k < n; ++k)
                        s += writeFloats(kGBufferRecord, "0", at + k * c, c,
                                         "p." + name + (pm.type.isArray() ? "[" + std::to_string(k) + "]" : ""));
                }
        }
    }
    for (int q = 0; q < words / 4; ++q) {
        auto word = [&](int k) { return std::string(kGBufferRecord) + "[" + std::to_string(4 * q + k) + "]"; };
        s += "    rsl_gbuffer[rsl_at * " + std::to_string(words / 4) + " + " + std::to_string(q) + "] = vec4(" + word(0) + ", " +
             word(1) + ", " + word(2) + ", " + word(3) + ");\n";
    }
    s += "}\n";
    return s;
}

}  // namespace

std::string rendererGBufferStage(const EmittedShader& m, const MaterialLayout& material, const GBufferLayout& layout,
                                 const StageResources& resources, const EmittedShader* displacement,
                                 bool displacementMovesP) {
    return surfaceFragmentStage(m, material, layout, resources, displacement, displacementMovesP, false);
}

std::string rendererCutoutDepthStage(const EmittedShader& m, const MaterialLayout& material, const GBufferLayout& layout,
                                     const StageResources& resources, const EmittedShader* displacement,
                                     bool displacementMovesP) {
    return surfaceFragmentStage(m, material, layout, resources, displacement, displacementMovesP, true);
}

namespace {

// Field `f` of the record of light `light` (a GLSL int expression) in the lights buffer.
static_assert(kLightRecordFloats % 4 == 0, "light records are whole vec4s");
std::string lightField(const std::string& light, LightRecordField f) {
    return "rsl_light(" + std::to_string(kLightRecordFloats / 4) + " * " + light + " + " + std::to_string(f / 4) + ")." +
           "xyzw"[f % 4];
}

// `name`(light, kind, Ps, Ns, L, Cl, Ol): runs light `light`'s shader at Ps, dispatching on its
// module among the modules with (`lit`) or without an illuminate or solar: the light loops and
// ambient() each get only their own, since llvmpipe runs every branch of a dispatch it cannot
// prove uniform under a mask, whether a light takes it or not.
std::string runLight(const char* name, const std::vector<const EmittedShader*>& lights, bool lit,
                     const StageResources& resources) {
    std::string s = std::string("bool ") + name + "(int light, int kind, vec3 Ps, vec3 Ns, out vec3 L, out vec3 Cl, out vec3 Ol)\n{\n";
    s += "    L = Cl = Ol = vec3(0.0);\n";
    // Illuminate: a light switched off for this object does not reach it (no test where none is).
    if (resources.lightsSwitchedOff)
        s += "    if (rsl_push.objectLightBase >= 0 &&\n"
             "        rsl_table(rsl_push.objectLightBase + rsl_objectId * rsl_push.lightCount + light) == 0) return false;\n";
    s += "    int module = kind & " + std::to_string(kLightModuleBits) + ";\n    int pbase = int(" +
         lightField("light", kLightParamBase) + ");\n";
    s += "    int savedRow = rsl_spaceRow, savedMatrix = rsl_shaderMatrix;\n";
    s += "    rsl_shaderMatrix = -1 - light;\n    rsl_lightModule = module;\n    bool lit = false;\n";
    bool first = true;
    for (size_t k = 0; k < lights.size(); ++k) {
        const EmittedShader& l = *lights[k];
        if (l.hasIlluminate != lit) continue;
        const std::string& LP = l.prefix;
        s += "    " + std::string(first ? "" : "else ") + "if (module == " + std::to_string(k) + ")\n    {\n";
        first = false;
        s += "        rsl_spaceRow = rsl_push.lightModuleBase[" + std::to_string(k) + "];\n";
        s += "        " + LP + "Globals g;\n        " + LP + "Params p;\n";
        for (const std::string& g : l.globals) {
            std::string value = "vec3(0.0)";
            if (g == "Ps") value = "Ps";
            // As Aqsis: the origin of the light's shader space (an area light's point on its surface,
            // were there area lights).
            else if (g == "P") value = "(vec4(0.0, 0.0, 0.0, 1.0) * rsl_toCurrent(rsl_str_shader)).xyz";
            else if (g == "I") value = "Ps";  // an extension (docs/frontend.md): Ps - E, the eye at the origin
            else if (g == "N" || g == "Ng" || g == "Ns") value = "Ns";
            else if (globalComponents(g) == 1) value = "0.0";
            s += "        g." + g + " = " + value + ";\n";
        }
        s += "        g.lit = false;\n";
        RecordLayout packed = packedParamLayout(l);
        for (const ParamMember& pm : l.params)
            s += "    " + loadParam("    p." + pm.glslName, pm, "rsl_lightParam", "pbase", packed.find(pm.glslName)->offset, ReadBy::Call);
        s += "        " + LP + "shade(g, p);\n        " + LP + "last = p;\n";
        s += "        L = g.L;\n        Cl = g.Cl;\n        Ol = g.Ol;\n        lit = g.lit;\n    }\n";
    }
    s += "    rsl_spaceRow = savedRow;\n    rsl_shaderMatrix = savedMatrix;\n    rsl_lightModule = -1;\n    return lit;\n}\n";
    return s;
}

// rsl_evalLight: a non-ambient light's result at (Ps, Ns). diffuse(), specular()
// and the illuminance loops of a shading point each run the lights again:
// keeping their results in private arrays was slower on lavapipe, for point
// lights and shadowed spot lights alike (the arrays live in memory there).
std::string evalLight() {
    return "bool rsl_evalLight(int light, vec3 Ps, vec3 Ns, out vec3 L, out vec3 Cl, out vec3 Ol)\n{\n"
           "    int kind = rsl_lightKind(light);\n"
           "    if ((kind & " + std::to_string(kLightAmbientBit) + ") != 0) { L = Cl = Ol = vec3(0.0); return false; }\n"
           "    return rsl_runLitLight(light, kind, Ps, Ns, L, Cl, Ol);\n}\n";
}

// An output variable's value at a shading point, as a vec3, after the shader ran: a global it
// reads (as it left it), Ci or Oi, another global from the record, or an output parameter;
// 0 where the surface has none of these.
std::string outputValue(const EmittedShader& m, const GBufferLayout& layout, const std::string& name) {
    auto asColor = [](const std::string& v, int c) { return c == 3 ? v : "vec3(" + v + ")"; };
    if (name == "Ci" || name == "Oi") return name;
    if (std::find(m.globals.begin(), m.globals.end(), name) != m.globals.end())
        return asColor("g." + name, globalComponents(name));
    if (const RecordField* f = layout.common.find(name))
        return asColor(gbufferRead(layout, *f, "rsl_gbufferAt", "base"), globalComponents(name));
    for (const ParamMember& pm : m.params)
        if (pm.rslName == name && pm.isOutput && !pm.type.isArray() && pm.type.base != BaseType::String &&
            components(pm.type.base) <= 3)
            return asColor("p." + pm.glslName, components(pm.type.base));
    return "vec3(0.0)";
}

// A flag of a light's kind as the hooks' 0 or 1.
std::string lightFlagHook(const char* hook, LightKindBit bit) {
    return std::string("float ") + hook + "(int light) { return (rsl_lightKind(light) & " + std::to_string(bit) +
           ") != 0 ? 1.0 : 0.0; }\n";
}

}  // namespace

std::string rendererLightingStage(const EmittedShader& m, const MaterialLayout& material, const GBufferLayout& layout,
                                  const std::vector<const EmittedShader*>& lights, const StageResources& resources) {
    const std::string& P = m.prefix;
    std::vector<const EmittedShader*> modules = lights;
    modules.push_back(&m);
    std::string s = header(false);
    s += "layout(local_size_x = 64) in;\n";
    s += texelViewGlsl(kLightingTexelGBuffer, kLightingTexelViews[kLightingTexelGBuffer - int(kLightingBindingCount)]);
    s += texelViewGlsl(kLightingTexelLists, kLightingTexelViews[kLightingTexelLists - int(kLightingBindingCount)]);
    s += "float rsl_gbufferAt(int i) { return texelFetch(rsl_gbufferTexels, i).x; }\n";
    s += storageBuffer(kLightingBindColor, "", "RslColor", "vec4", "rsl_color");
    s += sceneBuffers(resources.viewed);
    s += lightBuffers(resources.viewed);
    s += pushConstantBlockGlsl(kLightingPushMembers);
    s += defaultsUsedMacros(modules, resources) + preludeAndModules(modules);
    s += "#line 1 \"<renderer>\"\n";
    // A running light's shader matrix is read from its record only where a transform asks for it
    // (rsl_shaderMatrix = -1 - light): most lights never do, and each read per light costs.
    s += "#define RSL_SHADER_MATRIX (rsl_shaderMatrix >= 0 ? rsl_shaderMatrix : int(" +
         lightField("(-1 - rsl_shaderMatrix)", kLightShaderMatrix) + "))\n";
    s += kSceneSpaceHooks;
    s += "int rsl_lightCount() { return rsl_push.lightCount; }\n";
    // Light records: LightRecordField (stage_abi.h).
    s += "bool rsl_lightInCategory(int light, int category)\n{\n"
         "    return rsl_table(rsl_push.stringTableBase + rsl_push.stringCount * (1 + light) + category) != 0;\n}\n";
    s += "int rsl_lightKind(int light) { return int(" + lightField("light", kLightKind) + "); }\n";
    s += lightFlagHook("rsl_lightNonDiffuse", kLightNonDiffuseBit);
    s += lightFlagHook("rsl_lightNonSpecular", kLightNonSpecularBit);
    // Each light module's last evaluated parameters, for lightsource(); the surface's as bound, and
    // the light module running (-1: none), for a light's surface().
    for (const EmittedShader* l : lights) s += l->prefix + "Params " + l->prefix + "last;\n";
    const std::vector<MessageHook> hooks = messageHooks(modules);
    const bool lightsAskSurface =
        std::any_of(hooks.begin(), hooks.end(), [](const MessageHook& h) { return h.function == sl::BuiltinId::surface; });
    if (lightsAskSurface) s += P + "Params rsl_surfaceParams;\n";
    s += "int rsl_lightModule = -1;\n";
    s += runLight("rsl_runLitLight", lights, true, resources);
    s += runLight("rsl_runAmbientLight", lights, false, resources);
    s += evalLight();
    // ambient(): the ambient lights only, from their list (walking every light for them cost
    // manylights' lighting pass a fifth of its time).
    s += "vec3 rsl_ambientLight(vec3 Ps, vec3 Ns)\n{\n    vec3 sum = vec3(0.0);\n"
         "    for (int k = 0; k < rsl_push.ambientLightCount; ++k)\n    {\n"
         "        int i = rsl_table(rsl_push.ambientLightBase + k);\n        vec3 L, Cl, Ol;\n"
         "        if (rsl_runAmbientLight(i, rsl_lightKind(i), Ps, Ns, L, Cl, Ol)) sum += Cl;\n    }\n    return sum;\n}\n";
    if (std::any_of(modules.begin(), modules.end(), [](const EmittedShader* x) { return hasPrelude(*x, BuiltinFamily::Texture); }))
        s += textureHooks(resources.textureCount, resources.shadowSamples);
    // lightsource("name", v): the current light's output parameter of that name and type.
    for (const MessageHook& h : hooks) {
        if (h.function != sl::BuiltinId::lightsource) continue;
        s += messageHookSignature(h) + "\n{\n    if (rsl_currentLight < 0) return 0.0;\n"
             "    int module = rsl_lightKind(rsl_currentLight) & " + std::to_string(kLightModuleBits) + ";\n";
        for (size_t k = 0; k < lights.size(); ++k)
            for (const ParamMember& pm : lights[k]->params) {
                if (!pm.isOutput || pm.glslType != h.glslType) continue;
                auto it = std::find(m.strings.begin(), m.strings.end(), pm.rslName);
                if (it == m.strings.end()) continue;  // the surface never names it
                s += "    if (module == " + std::to_string(k) + " && name == " + std::to_string(it - m.strings.begin()) +
                     ") { v = " + lights[k]->prefix + "last." + pm.glslName + "; return 1.0; }\n";
            }
        s += "    return 0.0;\n}\n";
    }
    // surface("name", v) in a light: the surface's parameter of that name and type, as bound.
    for (const MessageHook& h : hooks) {
        if (h.function != sl::BuiltinId::surface) continue;
        s += messageHookSignature(h) + "\n{\n";
        for (size_t k = 0; k < lights.size(); ++k)
            for (const ParamMember& pm : m.params) {
                if (pm.glslType != h.glslType) continue;
                const std::vector<std::string>& names = lights[k]->strings;
                auto it = std::find(names.begin(), names.end(), pm.rslName);
                if (it == names.end()) continue;  // the light never names it
                s += "    if (rsl_lightModule == " + std::to_string(k) + " && name == " + std::to_string(it - names.begin()) +
                     ") { v = rsl_surfaceParams." + pm.glslName + "; return 1.0; }\n";
            }
        s += "    return 0.0;\n}\n";
    }
    s += messageDefaults(hooks, {sl::BuiltinId::lightsource, sl::BuiltinId::surface});
    s += uniformBlock(m);
    s += kFiniteColor;
    s += "void main()\n{\n    int i = int(gl_GlobalInvocationID.x);\n    if (i >= rsl_push.count) return;\n";
    s += "    int pixel = int(texelFetch(rsl_listTexels, rsl_push.listOffset + i).x);\n";
    s += "    int base = pixel * " + std::to_string(layout.stride()) + ";\n";
    s += "    " + P + "Globals g;\n    " + P + "Params p;\n";
    for (const std::string& g : m.globals) {
        const int c = globalComponents(g);
        std::string value = c == 3 ? "vec3(0.0)" : "0.0";
        if (const RecordField* f = layout.common.find(g)) value = gbufferRead(layout, *f, "rsl_gbufferAt", "base");
        if (g == "ncomps") value = "3.0";
        if (g == "Oi") value = "vec3(1.0)";  // as Aqsis starts a shading point: Ci black, Oi opaque
        s += "    g." + g + " = " + value + ";\n";
    }
    for (const std::string& g : m.globals)
        if (g == "I")
            s += "    g.I = " + readFloats("rsl_gbufferAt", "base", layout.common.find("P")->offset, 3, BaseType::Float, ReadBy::Call) +
                 ";\n";
    for (const ParamMember& pm : m.params) {
        if (pm.isUniform) {
            s += "    p." + pm.glslName + " = " + P + "u." + pm.glslName + ";\n";
        } else if (const RecordField* f = material.extras.find(kSurfaceParam + pm.glslName)) {
            s += loadParam("p." + pm.glslName, pm, "rsl_gbufferAt", "base", layout.extraOffset + f->offset, ReadBy::Call);
        }
    }
    for (const RecordField& f : material.extras.fields)
        if (f.name.rfind("site", 0) == 0)
            s += "    " + P + f.name + " = " +
                 readFloats("rsl_gbufferAt", "base", layout.extraOffset + f.offset, f.components, BaseType::Float, ReadBy::Call) + ";\n";
    s += "    rsl_objectId = int(rsl_gbufferAt(base + " + std::to_string(layout.common.find("object")->offset) + "));\n    rsl_spaceRow = rsl_push.stringTableBase;\n"
         "    rsl_shaderMatrix = rsl_push.shaderMatrix;\n";
    s += std::string(lightsAskSurface ? "    rsl_surfaceParams = p;\n" : "") + "    " + P + "shade(g, p);\n";
    const bool hasCi = readsGlobal(m, "Ci");
    const bool hasOi = readsGlobal(m, "Oi");
    s += std::string("    vec3 Ci = ") + (hasCi ? "g.Ci" : "vec3(0.0)") + ";\n";
    s += std::string("    vec3 Oi = ") + (hasOi ? "g.Oi" : "vec3(1.0)") + ";\n";
    if (!resources.outputVariable.empty() && resources.outputVariable != "Ci")
        s += "    Ci = " + outputValue(m, layout, resources.outputVariable) + " * Oi;  // the output variable's\n";
    s += "    rsl_color[pixel] = rsl_finiteColor(vec4(Ci, (Oi.x + Oi.y + Oi.z) / 3.0));\n}\n";
    return s;
}

namespace {

// The declarations every screen pass shares: the scene buffers and spaces,
// the module's hooks with no lights, its uniform block.
std::string screenPassCommon(const EmittedShader& m, const StageResources& resources) {
    return sceneBuffers(resources.viewed) + modulesWithoutLights({&m}, resources) + uniformBlock(m) + kFiniteColor;
}

std::string setGlobals(const EmittedShader& m, const std::vector<std::pair<std::string, std::string>>& values) {
    std::string s = "    " + m.prefix + "Globals g;\n    " + m.prefix + "Params p;\n";
    for (const std::string& g : m.globals) {
        std::string value = globalComponents(g) == 3 ? "vec3(0.0)" : "0.0";
        if (g == "ncomps") value = "3.0";
        for (const auto& [name, v] : values)
            if (name == g) value = v;
        s += "    g." + g + " = " + value + ";\n";
    }
    for (const ParamMember& pm : m.params) s += "    p." + pm.glslName + " = " + m.prefix + "u." + pm.glslName + ";\n";
    return s;
}

}  // namespace

std::string rendererVolumeStage(const EmittedShader& m, const GBufferLayout& layout, const StageResources& resources) {
    std::string s = header(false);
    s += "layout(local_size_x = 64) in;\n";
    s += storageBuffer(kAtmosphereBindGBuffer, "readonly", "RslGBuffer", "float", "rsl_gbuffer");
    s += storageBuffer(kAtmosphereBindColor, "", "RslColor", "vec4", "rsl_color");
    s += storageBuffer(kAtmosphereBindSurface, "readonly", "RslSurface", "ivec2", "rsl_surfaceIds");
    s += storageBuffer(kAtmosphereBindPoints, "readonly", "RslPoints", "uint", "rsl_points");
    s += pushConstantBlockGlsl(kVolumePushMembers);
    s += screenPassCommon(m, resources);
    const RecordField* P = layout.common.find("P");
    const std::string at = P ? gbufferRead(layout, *P, "rsl_gbuffer[", "base") : "vec3(0.0)";
    // One invocation per shading point, before the spread (as REYES shades the atmosphere on the
    // grid after the surface): samples take the fogged colour of their shading points.
    s += "void main()\n{\n    int k = int(gl_GlobalInvocationID.x);\n    if (k >= rsl_push.count) return;\n";
    s += "    int i = int(rsl_points[k]);\n";
    s += "    int base = i * " + std::to_string(layout.stride()) + ";\n";
    s += "    rsl_objectId = rsl_surfaceIds[i].x;\n";
    s += "    if (rsl_table(rsl_push.objectTableBase + rsl_objectId) != rsl_push.instance) return;\n";
    s += "    rsl_spaceRow = rsl_push.stringTableBase;\n    rsl_shaderMatrix = rsl_push.shaderMatrix;\n";
    s += "    vec4 c = rsl_color[i];\n    vec3 surfaceP = " + at + ";\n";
    s += setGlobals(m, {{"P", "surfaceP"}, {"I", "surfaceP"}, {"Ci", "c.rgb"}, {"Oi", "vec3(c.a)"}});
    s += "    " + m.prefix + "shade(g, p);\n";
    s += std::string("    rsl_color[i] = rsl_finiteColor(vec4(") + (readsGlobal(m, "Ci") ? "g.Ci" : "c.rgb") + ", " +
         (readsGlobal(m, "Oi") ? "(g.Oi.x + g.Oi.y + g.Oi.z) / 3.0" : "c.a") + "));\n}\n";
    return s;
}

std::string rendererImagerStage(const EmittedShader& m, const StageResources& resources) {
    std::string s = header(false);
    s += "layout(local_size_x = 8, local_size_y = 8) in;\n";
    s += storageBuffer(kImagerBindPixels, "", "RslPixels", "vec4", "rsl_pixels");
    s += pushConstantBlockGlsl(kImagerPushMembers);
    s += screenPassCommon(m, resources);
    s += "void main()\n{\n    ivec2 xy = ivec2(gl_GlobalInvocationID.xy);\n"
         "    if (xy.x >= rsl_push.width || xy.y >= rsl_push.height) return;\n"
         "    int i = xy.y * rsl_push.width + xy.x;\n"
         "    rsl_spaceRow = rsl_push.stringTableBase;\n    rsl_shaderMatrix = rsl_push.shaderMatrix;\n"
         "    vec4 c = rsl_pixels[i];\n";
    // P (and Aqsis's s, t) is the pixel's centre in raster space; Ci is premultiplied, alpha its coverage.
    s += "    vec2 raster = vec2(xy + ivec2(rsl_push.originX, rsl_push.originY)) + 0.5;\n";
    s += setGlobals(m, {{"P", "vec3(raster, 0.0)"}, {"s", "raster.x"}, {"t", "raster.y"}, {"Ci", "c.rgb"},
                        {"Oi", "vec3(c.a)"}, {"alpha", "c.a"}});
    s += "    " + m.prefix + "shade(g, p);\n";
    // The pixel's alpha after it is the mean of its Oi (the RISpec's imager outputs are Ci and Oi;
    // alpha is an input), as Aqsis writes it: an imager that paints the background and leaves Oi
    // paints colour where alpha stays 0; one that sets Oi = 1 makes it opaque.
    s += std::string("    rsl_pixels[i] = rsl_finiteColor(vec4(") + (readsGlobal(m, "Ci") ? "g.Ci" : "c.rgb") + ", " +
         (readsGlobal(m, "Oi") ? "(g.Oi.x + g.Oi.y + g.Oi.z) / 3.0" : "c.a") + "));\n}\n";
    return s;
}

}  // namespace shadetree::render

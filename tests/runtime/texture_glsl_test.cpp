// The texture prelude (glsl_prelude/texture.glsl) on the GPU (lavapipe in CI):
// texture, environment, shadow and bump, every overload as the back end emits
// it (name id and channel first, the globals s t for the forms without
// coordinates, the rsl_textureOptions struct last). The lookups are the
// stage's hooks; the ones defined here record what they were given (name,
// channel, position, footprint, options, number of calls) and return values
// that say which channels the result took, so the checks see in C++ what
// each RSL form passes:
// - single-point forms: the position itself and, in a compute kernel (no
//   RSL_HAS_DERIVATIVES), a zero footprint;
// - four-corner forms (corners u0v0, u1v0, u0v1, u1v1): the centre and the
//   mean edges in u and v, their s and t components scaled by "swidth" and
//   "twidth" (environment's and shadow's by the mean of the two);
// - environment("raytrace", ...) is 0 without a lookup;
// - bump: against a polynomial height field h(s, t) the hook evaluates, the
//   finite-difference slope against the analytic gradient.
// Tolerances (eps = 2^-24): a sum of four floats and a halving is within
// 4 eps of the sum of their magnitudes; the bump bounds are at its test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "compiler/backend/prelude.h"
#include "compiler/frontend/builtins.h"
#include "compiler/glsl_abi.h"
#include "compiler/spirv.h"
#include "compiler/stages.h"
#include "prelude_kernel.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

using sl::BuiltinFamily;
using sl::BuiltinOverload;
using test::KernelInput;
using test::KernelOutput;
using test::KernelSource;
using V3 = std::array<double, 3>;

constexpr double kEps = 1.0 / 16777216.0;  // 2^-24
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMapName = 1000;     // an ordinary map's name id
constexpr int kHeightName = 1001;  // the bump height field's
constexpr double kBumpStep = 1.0 / 1024.0;  // texture.glsl's finite-difference step

// The hooks, placed after the prelude (they take its options struct). The
// height field: h = s^2/2 + s t - t^3/4 + s/8, so h_s = s + t + 1/8 and
// h_t = s - 3 t^2 / 4.
const char* kHooks = R"(
int gotName = -1, gotChannel = -1, gotCalls = 0;
vec3 gotPos = vec3(0.0), gotDx = vec3(0.0), gotDy = vec3(0.0);
rsl_textureOptions gotOptions = rsl_textureOptions(0.0, 0.0, 0.0, 0.0, 0.0, 0, 0.0, 0.0);
float testHeight(vec2 st) { return 0.5 * st.x * st.x + st.x * st.y - 0.25 * st.y * st.y * st.y + 0.125 * st.x; }
vec4 rsl_textureSample(int name, int channel, vec2 st, vec2 dstdx, vec2 dstdy, rsl_textureOptions o)
{
    gotName = name, gotChannel = channel, gotPos = vec3(st, 0.0), gotDx = vec3(dstdx, 0.0), gotDy = vec3(dstdy, 0.0);
    gotOptions = o;
    ++gotCalls;
    if (name == 1001) return vec4(testHeight(st));
    return vec4(float(channel) + 0.25, float(channel) + 1.25, float(channel) + 2.25, float(channel) + 3.25);
}
vec4 rsl_environmentSample(int name, int channel, vec3 R, vec3 dRdx, vec3 dRdy, rsl_textureOptions o)
{
    gotName = name, gotChannel = channel, gotPos = R, gotDx = dRdx, gotDy = dRdy, gotOptions = o;
    ++gotCalls;
    return vec4(float(channel) + 0.5, float(channel) + 1.5, float(channel) + 2.5, float(channel) + 3.5);
}
float rsl_shadowSample(int name, vec3 P, vec3 dPdx, vec3 dPdy, rsl_textureOptions o)
{
    gotName = name, gotChannel = -2, gotPos = P, gotDx = dPdx, gotDy = dPdy, gotOptions = o;
    ++gotCalls;
    return 0.375;
}
)";

// r1 = (position, name), r2 = (dx, channel), r3 = (dy, calls): what the last lookup got.
const char* kRecord =
    "\n    r1 = vec4(gotPos, float(gotName)); r2 = vec4(gotDx, float(gotChannel)); r3 = vec4(gotDy, float(gotCalls));";

std::string kernelGlsl(const std::vector<std::string>& items, const std::string& body) {
    KernelSource k;
    k.items = {{BuiltinFamily::Texture, items}};
    k.body = body;
    std::string glsl = test::kernelGlsl(k);
    glsl.insert(glsl.find("void main()"), kHooks);
    return glsl;
}

// ---------------------------------------------------------------------------
// The runner (as the other families'): 16 floats, expected value and
// tolerance each (NaN: not checked).

struct Expected {
    double v[16], tol[16];
    Expected() {
        std::fill(std::begin(v), std::end(v), kNaN);
        std::fill(std::begin(tol), std::end(tol), 0.0);
    }
    void set(int at, double value, double tolerance = 0.0) { v[at] = value, tol[at] = tolerance; }
    void set3(int reg, const V3& value, const V3& tolerance) {
        for (int k = 0; k < 3; ++k) set(reg * 4 + k, value[k], tolerance[k]);
    }
    void set3(int reg, const V3& value, double tolerance = 0.0) { set3(reg, value, {tolerance, tolerance, tolerance}); }
    // What the last lookup got: position, footprint, name, channel, calls.
    void lookup(const V3& pos, const V3& posTol, const V3& dx, const V3& dxTol, const V3& dy, const V3& dyTol,
                int name, int channel, int calls) {
        set3(1, pos, posTol), set(7, name);
        set3(2, dx, dxTol), set(11, channel);
        set3(3, dy, dyTol), set(15, calls);
    }
};

struct Check {
    std::vector<std::string> items;
    std::string body;
    std::vector<KernelInput> inputs;
    std::function<Expected(const KernelInput&)> expect;
};

void runCheck(const Device& device, const std::string& label, const Check& check) {
    std::string glsl = kernelGlsl(check.items, check.body);
    auto r = runComputeArray<KernelOutput>(device, glsl, check.inputs);
    ASSERT_TRUE(r.ok) << label << ": " << r.error << "\n" << glsl;
    double worstDiff = 0, worstRatio = 0;
    int failures = 0;
    for (size_t i = 0; i < check.inputs.size(); ++i) {
        Expected e = check.expect(check.inputs[i]);
        const KernelOutput& o = r.values[i];
        const float got[16] = {o.r0[0], o.r0[1], o.r0[2], o.r0[3], o.r1[0], o.r1[1], o.r1[2], o.r1[3],
                               o.r2[0], o.r2[1], o.r2[2], o.r2[3], o.r3[0], o.r3[1], o.r3[2], o.r3[3]};
        for (int c = 0; c < 16; ++c) {
            if (std::isnan(e.v[c])) continue;
            double diff = std::abs(double(got[c]) - e.v[c]);
            bool ok = std::isfinite(got[c]) && diff <= e.tol[c];
            if (std::isfinite(diff)) {
                worstDiff = std::max(worstDiff, diff);
                if (e.tol[c] > 0) worstRatio = std::max(worstRatio, diff / e.tol[c]);
            }
            if (!ok && ++failures <= 6) {
                const KernelInput& in = check.inputs[i];
                ADD_FAILURE() << label << " input " << i << " a=(" << in.a[0] << ", " << in.a[1] << ", " << in.a[2]
                              << ", " << in.a[3] << ") b=(" << in.b[0] << ", " << in.b[1] << ", " << in.b[2] << ", "
                              << in.b[3] << ") c=(" << in.c[0] << ", " << in.c[1] << ", " << in.c[2] << ", "
                              << in.c[3] << ") d=(" << in.d[0] << ", " << in.d[1] << ", " << in.d[2] << ", "
                              << in.d[3] << ") output " << c << ": GPU " << got[c] << ", expected " << e.v[c]
                              << ", tolerance " << e.tol[c];
            }
        }
    }
    std::printf("  %-30s %5zu inputs, worst |GPU - expected| = %.3g, worst diff/tolerance = %.3g\n", label.c_str(),
                check.inputs.size(), worstDiff, worstRatio);
}

std::mt19937& rng() {
    static std::mt19937 g(20240918);
    return g;
}
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }
float f(double v) { return float(v); }

// The overloads of a function by prelude name, in table order.
std::vector<std::string> namesOf(const char* function) {
    std::vector<std::string> out;
    if (const sl::BuiltinFunction* fn = sl::builtinTable().find(function))
        for (const BuiltinOverload& o : fn->overloads) out.push_back(sl::preludeName(o));
    return out;
}
bool isColor(const std::string& name) { return name.find("_c_") != std::string::npos; }

// Channels: 0, 1 and 3 (a "map"[3] lookup); names: an ordinary map's.
int channelOf(size_t i) { return std::array{0, 1, 3}[i % 3]; }

// The options the kernels pass: widths from the input, the rest fixed and
// recognisable (the option test checks they all arrive).
std::string options(const std::string& swidth, const std::string& twidth) {
    return "rsl_textureOptions(0.125, 0.25, " + swidth + ", " + twidth + ", 4.0, rsl_str_box, 0.5, 0.75)";
}

// Four corners' centre and mean u and v edges, and their rounding bounds
// (4 eps of the magnitudes summed, times the width).
struct Footprint {
    V3 centre, du, dv, centreTol, duTol, dvTol;
};
// scale: per component of the coordinates (texture's (swidth, twidth): the
// filter widths in s and in t; environment's and shadow's one mean width).
Footprint corners(const V3& a, const V3& b, const V3& c, const V3& d, const V3& scale) {
    Footprint fp;
    for (int k = 0; k < 3; ++k) {
        double mag = std::abs(a[k]) + std::abs(b[k]) + std::abs(c[k]) + std::abs(d[k]);
        fp.centre[k] = 0.25 * (a[k] + b[k] + c[k] + d[k]);
        // u0v0 -> u1v0 and u0v1 -> u1v1 averaged; likewise in v.
        fp.du[k] = 0.5 * ((b[k] - a[k]) + (d[k] - c[k])) * scale[k];
        fp.dv[k] = 0.5 * ((c[k] - a[k]) + (d[k] - b[k])) * scale[k];
        fp.centreTol[k] = 4 * kEps * mag;
        fp.duTol[k] = 4 * kEps * mag * std::abs(scale[k]) + 2 * kEps * std::abs(fp.du[k]);
        fp.dvTol[k] = 4 * kEps * mag * std::abs(scale[k]) + 2 * kEps * std::abs(fp.dv[k]);
    }
    return fp;
}

class TextureGlsl : public test::VkFixture {};

// texture(name[ch], s, t) and texture(name[ch]) (the emitter passes the
// globals s, t): the position exactly, a zero footprint (compute: no
// derivatives), the float form channel ch, the colour form ch .. ch+2.
TEST_F(TextureGlsl, SinglePointForms) {
    std::vector<KernelInput> in;
    for (size_t i = 0; i < 300; ++i) {
        double s = i < 20 ? double(int(i) - 10) : uniform(-4, 4), t = i < 20 ? 0.5 * double(i) : uniform(-4, 4);
        if (i % 50 == 7) s = 1e6, t = -1e20;  // huge coordinates pass unchanged
        in.push_back({{f(s), f(t), 0, 0}, {}, {f(channelOf(i)), f(kMapName), f(uniform(0, 3)), f(uniform(0, 3))}, {}});
    }
    std::vector<std::string> names = namesOf("texture");
    for (const std::string& name : names) {
        if (name.find("ffffffff") != std::string::npos) continue;  // the four-corner forms: below
        std::string call = name + "(int(c.y), int(c.x), a.x, a.y, " + options("c.z", "c.w") + ")";
        std::string body = isColor(name) ? "r0.xyz = " + call + ";" : "r0.x = " + call + ";";
        runCheck(device, name, {{name}, body + kRecord, in, [&](const KernelInput& x) {
                                    Expected e;
                                    int ch = int(x.c[0]);
                                    e.set(0, ch + 0.25);
                                    if (isColor(name)) e.set(1, ch + 1.25), e.set(2, ch + 2.25);
                                    e.lookup({x.a[0], x.a[1], 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0},
                                             {0, 0, 0}, kMapName, ch, 1);
                                    return e;
                                }});
    }
}

// texture(name[ch], s1, t1, .. s4, t4): corners in the order u0v0, u1v0,
// u0v1, u1v1 -> their centre; the mean edges, their s components scaled by
// swidth and t components by twidth (the filter widths in s and t).
TEST_F(TextureGlsl, FourCornerForms) {
    std::vector<KernelInput> in;
    for (size_t i = 0; i < 300; ++i) {
        double s0 = uniform(-4, 4), t0 = uniform(-4, 4), e = std::pow(10.0, uniform(-6, 0));
        // A parallelogram (a linear map of the unit square), or four random points.
        double ux = e * uniform(-1, 1), uy = e * uniform(-1, 1), vx = e * uniform(-1, 1), vy = e * uniform(-1, 1);
        std::array<float, 8> p = {f(s0), f(t0), f(s0 + ux), f(t0 + uy), f(s0 + vx), f(t0 + vy), f(s0 + ux + vx),
                                  f(t0 + uy + vy)};
        if (i % 3 == 0)
            for (float& v : p) v = f(uniform(-4, 4));
        if (i == 1) p = {0, 0, 1, 0, 0, 1, 1, 1};  // the unit square: centre (0.5, 0.5), edges (1, 0), (0, 1)
        double sw = i % 4 == 0 ? 1.0 : uniform(0, 4), tw = i % 4 == 0 ? 1.0 : uniform(0, 4);
        in.push_back({{p[0], p[1], p[2], p[3]}, {p[4], p[5], p[6], p[7]}, {f(channelOf(i)), f(kMapName), f(sw), f(tw)}, {}});
    }
    for (const std::string& name : namesOf("texture")) {
        if (name.find("ffffffff") == std::string::npos) continue;
        std::string call = name + "(int(c.y), int(c.x), a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w, " +
                           options("c.z", "c.w") + ")";
        std::string body = isColor(name) ? "r0.xyz = " + call + ";" : "r0.x = " + call + ";";
        runCheck(device, name, {{name}, body + kRecord, in, [&](const KernelInput& x) {
                                    Expected e;
                                    int ch = int(x.c[0]);
                                    e.set(0, ch + 0.25);
                                    if (isColor(name)) e.set(1, ch + 1.25), e.set(2, ch + 2.25);
                                    Footprint fp = corners({x.a[0], x.a[1], 0}, {x.a[2], x.a[3], 0},
                                                           {x.b[0], x.b[1], 0}, {x.b[2], x.b[3], 0}, {x.c[2], x.c[3], 0});
                                    e.lookup(fp.centre, fp.centreTol, fp.du, fp.duTol, fp.dv, fp.dvTol, kMapName, ch, 1);
                                    return e;
                                }});
    }
}

// environment(name[ch], R) and the four-vector form (footprint scaled by the
// mean of swidth and twidth); "raytrace" gives 0 and no lookup.
TEST_F(TextureGlsl, Environment) {
    const int raytrace = sl::predefinedStringId("raytrace");
    std::vector<KernelInput> in;
    for (size_t i = 0; i < 300; ++i) {
        int name = i % 5 == 4 ? raytrace : kMapName;
        auto r = [&] { return std::array<float, 4>{f(uniform(-2, 2)), f(uniform(-2, 2)), f(uniform(-2, 2)), 0}; };
        KernelInput k{r(), r(), r(), r()};
        k.a[3] = f(name), k.b[3] = f(channelOf(i)), k.c[3] = f(uniform(0, 3)), k.d[3] = f(uniform(0, 3));
        in.push_back(k);
    }
    for (const std::string& name : namesOf("environment")) {
        bool four = name.find("vvvv") != std::string::npos;
        std::string opts = options("c.w", "d.w");
        std::string call = four ? name + "(int(a.w), int(b.w), a.xyz, b.xyz, c.xyz, d.xyz, " + opts + ")"
                                : name + "(int(a.w), int(b.w), a.xyz, " + opts + ")";
        std::string body = isColor(name) ? "r0.xyz = " + call + ";" : "r0.x = " + call + ";";
        runCheck(device, name, {{name}, body + kRecord, in, [&, four](const KernelInput& x) {
                                    Expected e;
                                    int ch = int(x.b[3]);
                                    if (int(x.a[3]) == raytrace) {  // 0, and the hook never ran
                                        e.set3(0, {0, 0, 0});
                                        e.set(15, 0);
                                        return e;
                                    }
                                    e.set(0, ch + 0.5);
                                    if (isColor(name)) e.set(1, ch + 1.5), e.set(2, ch + 2.5);
                                    V3 a{x.a[0], x.a[1], x.a[2]};
                                    if (!four) {
                                        e.lookup(a, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, kMapName, ch, 1);
                                        return e;
                                    }
                                    double w = 0.5 * (double(x.c[3]) + x.d[3]);
                                    Footprint fp = corners(a, {x.b[0], x.b[1], x.b[2]}, {x.c[0], x.c[1], x.c[2]},
                                                           {x.d[0], x.d[1], x.d[2]}, {w, w, w});
                                    for (int k = 0; k < 3; ++k) fp.duTol[k] += 2 * kEps * std::abs(fp.du[k]),
                                                                fp.dvTol[k] += 2 * kEps * std::abs(fp.dv[k]);
                                    e.lookup(fp.centre, fp.centreTol, fp.du, fp.duTol, fp.dv, fp.dvTol, kMapName, ch, 1);
                                    return e;
                                }});
    }
}

// shadow(name, P) and shadow(name, P1..P4): the hook's fraction (0.375)
// in every channel of the colour form; the same footprint rules as
// environment's (shadowSample takes no channel).
TEST_F(TextureGlsl, Shadow) {
    std::vector<KernelInput> in;
    for (size_t i = 0; i < 300; ++i) {
        auto r = [&] { return std::array<float, 4>{f(uniform(-50, 50)), f(uniform(-50, 50)), f(uniform(1, 100)), 0}; };
        KernelInput k{r(), r(), r(), r()};
        k.a[3] = f(kMapName), k.b[3] = f(channelOf(i)), k.c[3] = f(uniform(0, 3)), k.d[3] = f(uniform(0, 3));
        in.push_back(k);
    }
    for (const std::string& name : namesOf("shadow")) {
        bool four = name.find("pppp") != std::string::npos;
        std::string opts = options("c.w", "d.w");
        std::string call = four ? name + "(int(a.w), int(b.w), a.xyz, b.xyz, c.xyz, d.xyz, " + opts + ")"
                                : name + "(int(a.w), int(b.w), a.xyz, " + opts + ")";
        std::string body = isColor(name) ? "r0.xyz = " + call + ";" : "r0.x = " + call + ";";
        runCheck(device, name, {{name}, body + kRecord, in, [&, four](const KernelInput& x) {
                                    Expected e;
                                    e.set(0, 0.375);
                                    if (isColor(name)) e.set(1, 0.375), e.set(2, 0.375);
                                    V3 a{x.a[0], x.a[1], x.a[2]};
                                    if (!four) {
                                        e.lookup(a, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, kMapName, -2, 1);
                                        return e;
                                    }
                                    double w = 0.5 * (double(x.c[3]) + x.d[3]);
                                    Footprint fp = corners(a, {x.b[0], x.b[1], x.b[2]}, {x.c[0], x.c[1], x.c[2]},
                                                           {x.d[0], x.d[1], x.d[2]}, {w, w, w});
                                    for (int k = 0; k < 3; ++k) fp.duTol[k] += 2 * kEps * std::abs(fp.du[k]),
                                                                fp.dvTol[k] += 2 * kEps * std::abs(fp.dv[k]);
                                    e.lookup(fp.centre, fp.centreTol, fp.du, fp.duTol, fp.dv, fp.dvTol, kMapName, -2, 1);
                                    return e;
                                }});
    }
}

// Every option of the struct reaches each hook unchanged.
TEST_F(TextureGlsl, OptionsReachTheHooks) {
    const std::string opts = "rsl_textureOptions(a.x, a.y, a.z, a.w, b.x, int(b.y), b.z, b.w)";
    const std::string record = "\n    r1 = vec4(gotOptions.sblur, gotOptions.tblur, gotOptions.swidth, gotOptions.twidth);"
                               "\n    r2 = vec4(gotOptions.samples, float(gotOptions.filterName), gotOptions.fill, gotOptions.bias);";
    std::vector<KernelInput> in;
    for (int filter : {sl::predefinedStringId("gaussian"), sl::predefinedStringId("box"),
                       sl::predefinedStringId("disk"), sl::predefinedStringId("triangle")})
        in.push_back({{f(uniform(0, 1)), f(uniform(0, 1)), f(uniform(0, 4)), f(uniform(0, 4))},
                      {f(int(uniform(1, 64))), f(filter), f(uniform(-1, 1)), f(uniform(0, 0.1))}, {}, {}});
    auto expect = [](const KernelInput& x) {
        Expected e;
        for (int k = 0; k < 4; ++k) e.set(4 + k, x.a[k]), e.set(8 + k, x.b[k]);
        return e;
    };
    const std::vector<std::pair<std::string, std::string>> calls = {
        {"rsl_texture_f_sffk", "r0.x = rsl_texture_f_sffk(1000, 0, 0.5, 0.5, " + opts + ");"},
        {"rsl_environment_f_svk", "r0.x = rsl_environment_f_svk(1000, 0, vec3(0.0, 0.0, 1.0), " + opts + ");"},
        {"rsl_shadow_f_spk", "r0.x = rsl_shadow_f_spk(1000, 0, vec3(0.0, 0.0, 1.0), " + opts + ");"},
    };
    for (const auto& [name, body] : calls) runCheck(device, name + " options", {{name}, body + record, in, expect});
}

// bump(name[ch], N, dPds, dPdt [, s, t | s1, t1, .. s4, t4]): the slope of
// the height map times the cross products with N, the form without
// coordinates at the globals s, t, the four-corner form at the corners'
// centre. Tolerance of a slope: the forward difference's truncation,
// step/2 |h_ss| (+ step^2/6 |h_sss|), plus the rounding of h (4 eps of its
// terms' magnitudes, twice, over the step) and of s + step (eps |s| over
// the step, times |h_s|); the products add 8 eps of their magnitudes.
TEST_F(TextureGlsl, BumpSlopeOfAnAnalyticHeightField) {
    std::vector<KernelInput> in;
    auto r3 = [&](double lo, double hi) { return std::array<float, 4>{f(uniform(lo, hi)), f(uniform(lo, hi)), f(uniform(lo, hi)), 0}; };
    for (size_t i = 0; i < 300; ++i) {
        KernelInput k{r3(-1, 1), r3(-2, 2), r3(-2, 2), {}};
        k.a[3] = f(uniform(-2, 2)), k.b[3] = f(uniform(-2, 2)), k.c[3] = f(channelOf(i));
        k.d[0] = f(std::pow(10.0, uniform(-5, -1)));  // the four-corner form's corner spread
        if (i == 0) k.a = {0, 0, 1, 0}, k.b = {1, 0, 0, 0}, k.c = {0, 1, 0, 0};  // a flat st plane at (0, 0)
        in.push_back(k);
    }
    const std::string opts = options("1.0", "1.0");
    for (const std::string& name : namesOf("bump")) {
        std::string args = "1001, int(c.w), a.xyz, b.xyz, c.xyz, ";
        std::string call;
        bool four = name.find("ffffffff") != std::string::npos;
        if (four)  // corners around (s, t) whose mean is (s, t)
            call = name + "(" + args + "a.w - d.x, b.w - 2.0 * d.x, a.w + 2.0 * d.x, b.w - d.x, a.w - d.x, b.w + d.x, "
                   "a.w, b.w + 2.0 * d.x, " + opts + ")";
        else  // with coordinates, or the globals s, t the emitter passes
            call = name + "(" + args + "a.w, b.w, " + opts + ")";
        runCheck(device, name, {{name}, "r0.xyz = " + call + ";" + kRecord, in, [four](const KernelInput& x) {
                                    double s = x.a[3], t = x.b[3], spread = four ? 2 * x.d[0] : 0.0;
                                    V3 N{x.a[0], x.a[1], x.a[2]}, Ps{x.b[0], x.b[1], x.b[2]}, Pt{x.c[0], x.c[1], x.c[2]};
                                    double hs = s + t + 0.125, ht = s - 0.75 * t * t;
                                    double hMag = 0.5 * s * s + std::abs(s * t) + 0.25 * std::abs(t * t * t) + 0.125 * std::abs(s);
                                    double round = 2 * 4 * kEps * (hMag + 1) / kBumpStep;
                                    // The four-corner centre's rounding moves (s, t) by 4 eps of the corners.
                                    double move = 4 * kEps * (4 * (std::abs(s) + std::abs(t)) + 6 * spread);
                                    double tolS = 0.5 * kBumpStep + round + kEps * (std::abs(s) + kBumpStep) / kBumpStep * std::abs(hs) + 2 * move;
                                    double tolT = (0.75 * std::abs(t) + 0.25 * kBumpStep) * kBumpStep + round +
                                                  kEps * (std::abs(t) + kBumpStep) / kBumpStep * std::abs(ht) + (1 + 1.5 * std::abs(t)) * move;
                                    auto cross = [](const V3& a, const V3& b) {
                                        return V3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
                                    };
                                    // Blinn: P + h N moved gives the normal's change h_s (N x dPdt) + h_t (dPds x N).
                                    V3 a = cross(N, Pt), b = cross(Ps, N), v, tol;
                                    for (int k = 0; k < 3; ++k) {
                                        v[k] = hs * a[k] + ht * b[k];
                                        double mag = std::abs(hs * a[k]) + std::abs(ht * b[k]);
                                        double cm = 4 * kEps * (std::abs(N[0]) + std::abs(N[1]) + std::abs(N[2])) *
                                                    (std::abs(Ps[0]) + std::abs(Ps[1]) + std::abs(Ps[2]) + std::abs(Pt[0]) +
                                                     std::abs(Pt[1]) + std::abs(Pt[2]));
                                        tol[k] = tolS * std::abs(a[k]) + tolT * std::abs(b[k]) + 8 * kEps * mag +
                                                 cm * (std::abs(hs) + std::abs(ht) + tolS + tolT);
                                    }
                                    Expected e;
                                    e.set3(0, v, tol);
                                    // Three lookups (h, h at s + step, h at t + step), zero footprints.
                                    e.set(7, kHeightName), e.set(11, int(x.c[3])), e.set(15, 3);
                                    e.set3(2, {0, 0, 0}), e.set3(3, {0, 0, 0});
                                    return e;
                                }});
    }
}

// With RSL_HAS_DERIVATIVES (fragment stages) the single-point forms take
// dFdx/dFdy: every item must compile there.
TEST(TextureGlslCompile, DerivativeFormsCompileInAFragmentStage) {
    std::vector<std::string> items;
    for (const sl::PreludeItem& item : sl::preludeItems(BuiltinFamily::Texture)) items.push_back(item.name);
    std::string glsl = "#version 450\n#define RSL_HAS_DERIVATIVES 1\n" + sl::glslAbiPrologue() + sl::stageHookPrototypes() +
                       "layout(location = 0) in vec3 P;\nlayout(location = 0) out vec4 color;\n" +
                       sl::preludeFunctions(BuiltinFamily::Texture, items) + kHooks +
                       "void main() { rsl_textureOptions o = " + options("1.0", "1.0") + ";\n"
                       "    color = vec4(rsl_texture_c_sffk(1000, 0, P.x, P.y, o), rsl_environment_f_svk(1000, 0, P, o))"
                       " + vec4(rsl_shadow_c_spk(1000, 0, P, o), 0.0) + vec4(rsl_bump_p_snvvffk(1001, 0, P, P, P, P.x, P.y, o), 0.0); }\n";
    sl::SpirvResult r = sl::compileGlslToSpirv(glsl, sl::ShaderStage::Fragment);
    EXPECT_TRUE(r.ok) << r.log << "\n" << glsl;
}

// Every overload of texture, environment, shadow and bump has a check
// above and an item of its prelude name; textureinfo, texture3d, bake3d and
// bake are hooks or constants of the emitter, not prelude items.
TEST(TextureGlslCoverage, EveryOverloadHasACheck) {
    const std::set<std::string> tested = {
        "rsl_texture_f_sffk", "rsl_texture_f_sffffffffk", "rsl_texture_f_sk", "rsl_texture_c_sffk",
        "rsl_texture_c_sffffffffk", "rsl_texture_c_sk", "rsl_environment_f_svk", "rsl_environment_f_svvvvk",
        "rsl_environment_c_svk", "rsl_environment_c_svvvvk", "rsl_shadow_f_spk", "rsl_shadow_f_sppppk",
        "rsl_shadow_c_spk", "rsl_shadow_c_sppppk", "rsl_bump_p_snvvk", "rsl_bump_p_snvvffk",
        "rsl_bump_p_snvvffffffffk"};
    const std::set<std::string> notPrelude = {"textureinfo", "texture3d", "bake3d", "bake"};
    int overloads = 0;
    for (const sl::BuiltinFunction& fn : sl::builtinTable().functions()) {
        if (fn.family != BuiltinFamily::Texture || notPrelude.count(fn.name)) continue;
        for (const BuiltinOverload& o : fn.overloads) {
            ++overloads;
            std::string name = sl::preludeName(o);
            EXPECT_TRUE(tested.count(name)) << o.signature << ": " << name << " has no GPU check";
            bool found = false;
            for (const sl::PreludeItem& item : sl::preludeItems(BuiltinFamily::Texture)) found |= item.name == name;
            EXPECT_TRUE(found) << o.signature << ": no item " << name;
        }
    }
    EXPECT_EQ(overloads, int(tested.size()));
}

}  // namespace
}  // namespace shadetree::vk

// The lighting prelude (glsl_prelude/lighting.glsl) on the GPU (lavapipe in
// CI) against the double-precision reference (tests/support/lighting_reference):
// ambient, diffuse, specular, specularbrdf and phong, each as the back end
// emits it (the item with what it requires, P appended), through stage hooks
// defined here: five lights from a table (two point lights, two distant ones,
// a spotlight whose illuminate fires only inside its cone; one __nondiffuse,
// one __nonspecular; light 1's direction set per invocation so that the
// inputs can put it at grazing angles, exactly at 90 degrees or behind the
// surface) and two ambient lights, one depending on P. trace is not a prelude
// item: the emitter writes it as the constant 0.
//
// Tolerances come from how float rounds, not from what the tests happened to
// see (eps = 2^-24):
// - a dot of two normalized float vectors (normalize = v * inversesqrt, 2 ulp)
//   is within 16 eps of the exact one; H = normalize(L + V) adds the
//   cancellation of L + V, 16 eps (|L| + |V|) / |L + V|;
// - a light's weight w(x) (x itself, max(0, x)^e) is then bounded by w over
//   [x - delta, x + delta], plus pow's own error: Vulkan's pow is
//   exp2(e log2 x), log2 2^-21 absolute near 1 (3 ulp elsewhere), exp2
//   3 + 2|e log2 x| ulp;
// - a light on the edge of the hemisphere (|L.N| within delta of 0) or of
//   the spotlight's cone may be counted or not: its whole contribution is
//   allowed; where an input puts a light exactly at 90 degrees (components
//   that are exactly 0) the GPU's dot is exactly 0 and the light must count;
// - sums of products of colours: 8 eps of the sum of magnitudes.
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
#include "compiler/stages.h"
#include "prelude_kernel.h"
#include "tests/support/lighting_reference.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

namespace ref = shadetree::test::lighting;
using shadetree::test::Triple;
using sl::BuiltinFamily;
using sl::BuiltinOverload;
using test::KernelInput;
using test::KernelOutput;
using test::KernelSource;

constexpr double kEps = 1.0 / 16777216.0;  // 2^-24
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Triple add(const Triple& a, const Triple& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Triple sub(const Triple& a, const Triple& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Triple scaled(const Triple& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }
Triple neg(const Triple& v) { return scaled(v, -1.0); }
double len(const Triple& v) { return std::sqrt(ref::dot(v, v)); }
Triple roundT(const Triple& v) { return {double(float(v[0])), double(float(v[1])), double(float(v[2]))}; }

std::string glslFloat(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", float(v));
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}
std::string glslVec(const Triple& v) {
    return "vec3(" + glslFloat(v[0]) + ", " + glslFloat(v[1]) + ", " + glslFloat(v[2]) + ")";
}

// ---------------------------------------------------------------------------
// The lights: the same table makes the GLSL hooks and the reference's input.

enum class Kind { Point, Distant, TestDistant, Spot };
struct Light {
    Kind kind;
    Triple from{}, dir{};  // point/spot position; distant direction (L); spot axis
    Triple Cl{};
    bool nonDiffuse = false, nonSpecular = false;
    double cosAngle = -1.0;  // spot: float-rounded cos of the cone's half angle
};

const std::vector<Light>& lights() {
    static const std::vector<Light> all = {
        {Kind::Point, {2, 3, 4}, {}, {1.0, 0.875, 0.75}},
        {Kind::TestDistant, {}, {}, {0.5, 0.75, 1.25}},  // direction: the invocation's d.xyz
        {Kind::Point, {-3, 1, 2}, {}, {0.25, 0.5, 2.0}, true, false},
        {Kind::Distant, {}, {0.25, -0.5, -1}, {0.75, 0.125, 0.375}, false, true},
        {Kind::Spot, {0, -4, 3}, {0, 1, -0.5}, {0.875, 1.5, 0.25}, false, false, double(float(std::cos(0.5)))},
    };
    return all;
}
constexpr int kTestLight = 1, kPointLight = 0, kSpotLight = 4;
const Triple kAmbient0{0.0625, 0.125, 0.1875};  // ambient light 0: constant
// ambient light 1: 0.125 + 0.0625 * Ps (reads the position it is given)
Triple ambient1(const Triple& P) { return add({0.125, 0.125, 0.125}, scaled(P, 0.0625)); }

std::string hooks() {
    std::string s = sl::stageHookPrototypes();
    s += "mat4 rsl_toCurrent(int space) { return mat4(1.0); }\n"
         "mat4 rsl_fromCurrent(int space) { return mat4(1.0); }\n"
         "vec2 rsl_clipping() { return vec2(0.1, 1000.0); }\n"
         "vec3 testDir = vec3(0.0, 0.0, -1.0);\n"
         "int rsl_lightCount() { return " + std::to_string(lights().size()) + "; }\n"
         "bool rsl_evalLight(int light, vec3 Ps, vec3 Ns, out vec3 L, out vec3 Cl, out vec3 Ol)\n{\n"
         "    Ol = vec3(1.0);\n    switch (light) {\n";
    std::string nd = "float rsl_lightNonDiffuse(int light)\n{\n", ns = "float rsl_lightNonSpecular(int light)\n{\n";
    for (size_t i = 0; i < lights().size(); ++i) {
        const Light& l = lights()[i];
        std::string c = "    case " + std::to_string(i) + ": Cl = " + glslVec(l.Cl) + "; ";
        switch (l.kind) {
            case Kind::Point: c += "L = Ps - " + glslVec(l.from) + "; return true;\n"; break;
            case Kind::Distant: c += "L = " + glslVec(l.dir) + "; return true;\n"; break;
            case Kind::TestDistant: c += "L = testDir; return true;\n"; break;
            case Kind::Spot:
                c += "L = Ps - " + glslVec(l.from) + "; return dot(L, " + glslVec(l.dir) + ") >= " +
                     glslFloat(l.cosAngle) + " * length(L) * length(" + glslVec(l.dir) + ");\n";
                break;
        }
        s += c;
        if (l.nonDiffuse) nd += "    if (light == " + std::to_string(i) + ") return 1.0;\n";
        if (l.nonSpecular) ns += "    if (light == " + std::to_string(i) + ") return 1.0;\n";
    }
    s += "    default: L = vec3(0.0); Cl = vec3(0.0); return false;\n    }\n}\n";
    s += nd + "    return 0.0;\n}\n" + ns + "    return 0.0;\n}\n";
    s += "bool rsl_lightInCategory(int light, int category) { return true; }\n"
         "vec3 rsl_ambientLight(vec3 Ps, vec3 Ns) { return " + glslVec(kAmbient0) +
         " + (vec3(0.125) + 0.0625 * Ps); }\n";
    return s;
}

// What the hooks give at P, in double, with the spotlight's firing flagged
// when it is too close to the cone's edge to be decided under rounding.
struct Evaluated {
    ref::LightSample sample;
    bool fired = true, fireAmbiguous = false;
};
std::vector<Evaluated> evaluate(const Triple& P, const Triple& testDir) {
    std::vector<Evaluated> out;
    for (const Light& l : lights()) {
        Evaluated e;
        e.sample.Cl = l.Cl, e.sample.nonDiffuse = l.nonDiffuse, e.sample.nonSpecular = l.nonSpecular;
        switch (l.kind) {
            case Kind::Point: e.sample.L = sub(P, l.from); break;
            case Kind::Distant: e.sample.L = l.dir; break;
            case Kind::TestDistant: e.sample.L = testDir; break;
            case Kind::Spot: {
                e.sample.L = sub(P, l.from);
                double m = len(e.sample.L) * len(l.dir);
                double d = ref::dot(e.sample.L, l.dir) - l.cosAngle * m;
                e.fired = d >= 0.0;
                e.fireAmbiguous = std::abs(d) <= 16 * kEps * m;
                break;
            }
        }
        out.push_back(e);
    }
    return out;
}

// ---------------------------------------------------------------------------
// Inputs: a = (N, roughness or size), b = (V, 0), c = (P, exact mask), d = (light 1's L, 0).
// Bit k of the exact mask: light k's L.N is exactly 0 on the GPU too.

struct Case {
    Triple N, V, P, testDir;
    int exactMask = 0;
};

std::mt19937& rng() {
    static std::mt19937 g(20240917);
    return g;
}
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }
Triple randomTriple(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
Triple randomUnit() {
    for (;;) {
        Triple v = randomTriple(-1, 1);
        double l = len(v);
        if (l > 0.1 && l <= 1.0) return scaled(v, 1.0 / l);
    }
}
// A unit vector at `angle` from unit n (toward a random perpendicular).
Triple atAngle(const Triple& n, double angle) {
    Triple t;
    do {
        Triple r = randomUnit();
        t = sub(r, scaled(n, ref::dot(r, n)));
    } while (len(t) < 0.1);
    t = scaled(t, 1.0 / len(t));
    return add(scaled(n, std::cos(angle)), scaled(t, std::sin(angle)));
}
std::array<float, 4> f4(const Triple& v, double w = 0.0) { return {float(v[0]), float(v[1]), float(v[2]), float(w)}; }

std::vector<Case> cases() {
    std::vector<Case> out;
    auto push = [&](Triple N, Triple V, Triple P, Triple dir, int mask = 0) {
        out.push_back({roundT(N), roundT(V), roundT(P), roundT(dir), mask});
    };
    const double kPi = 3.14159265358979323846;
    // Ordinary: V on N's side (as faceforward leaves it) or anywhere.
    for (int i = 0; i < 200; ++i) {
        Triple N = randomUnit(), V = randomUnit();
        if (i % 4 != 0 && ref::dot(V, N) < 0) V = neg(V);
        push(N, V, randomTriple(-6, 6), randomUnit());
    }
    // N not normalized: its direction counts.
    for (double s : {1e-3, 0.01, 0.5, 3.0, 100.0, 1e3})
        for (int i = 0; i < 8; ++i) {
            Triple N = randomUnit();
            push(scaled(N, s), atAngle(N, uniform(0, 1.4)), randomTriple(-6, 6), neg(atAngle(N, uniform(0, 1.5))));
        }
    // Light 1 in the mirror direction of V: the peak of specular and phong.
    for (int i = 0; i < 30; ++i) {
        Triple N = randomUnit(), Ln = atAngle(N, uniform(0, 1.5));
        Triple V = sub(scaled(N, 2 * ref::dot(N, Ln)), Ln);
        push(N, V, randomTriple(-6, 6), neg(Ln));
    }
    // Light 1 grazing: 90 degrees minus / plus a little (in front / behind).
    for (double e : {1e-1, 1e-2, 1e-3, 1e-4, -1e-4, -1e-3, -1e-2})
        for (int i = 0; i < 6; ++i) {
            Triple N = randomUnit();
            push(N, atAngle(N, uniform(0, 1.2)), randomTriple(-6, 6), neg(atAngle(N, kPi / 2 - e)));
        }
    // Exactly 90 degrees: N on an axis, light 1 and point light 0 perpendicular to it
    // (P.z = light 0's z), with zero components, so that the GPU's L.N is exactly 0.
    const Triple z{0, 0, 1};
    for (Triple V : {Triple{0, 0, 1}, Triple{0.6, 0, 0.8}, Triple{-0.6, 0.8, 0}, Triple{0, 0.28, 0.96}})
        for (Triple dir : {Triple{1, 0, 0}, Triple{-1, 0, 0}, Triple{0.6, -0.8, 0}}) {
            push(z, V, {5, -1, 4}, dir, 1 << kTestLight | 1 << kPointLight);
            push(neg(z), V, {-1, 7, 4}, dir, 1 << kTestLight | 1 << kPointLight);
            push(scaled(z, 2.5), V, {2, 9, 4}, dir, 1 << kTestLight | 1 << kPointLight);
        }
    // V grazing: perpendicular to N, or just below or above.
    for (double e : {0.0, 1e-4, -1e-4, 1e-2})
        for (int i = 0; i < 8; ++i) {
            Triple N = randomUnit();
            push(N, atAngle(N, kPi / 2 - e), randomTriple(-6, 6), neg(atAngle(N, uniform(0, 1.5))));
        }
    // Light 1 straight behind and straight in front.
    for (int i = 0; i < 6; ++i) {
        Triple N = randomUnit();
        push(N, atAngle(N, 0.3), randomTriple(-6, 6), N);
        push(N, atAngle(N, 0.3), randomTriple(-6, 6), neg(N));
    }
    // A point light at the shading point (L = 0): no direction, no contribution.
    push({0, 0, 1}, {0, 0, 1}, lights()[kPointLight].from, {0, 0, -1});
    push({0.6, 0.8, 0}, {0, 1, 0}, lights()[kSpotLight].from, {0, -1, 0});
    // Inside the spotlight's cone (its axis from (0, -4, 3) along (0, 1, -0.5)).
    for (int i = 0; i < 20; ++i) {
        Triple P = add(lights()[kSpotLight].from, scaled(add(Triple{0, 1, -0.5}, randomTriple(-0.3, 0.3)), uniform(1, 6)));
        Triple N = randomUnit();
        push(N, atAngle(N, uniform(0, 1.3)), P, randomUnit());
    }
    return out;
}

// ---------------------------------------------------------------------------
// The runner: 16 output floats per invocation with expected values and
// tolerances (NaN: not checked).

struct Expected {
    double v[16], tol[16];
    Expected() {
        std::fill(std::begin(v), std::end(v), kNaN);
        std::fill(std::begin(tol), std::end(tol), 0.0);
    }
    void set3(int reg, const Triple& value, const Triple& tolerance) {
        for (int k = 0; k < 3; ++k) v[reg * 4 + k] = value[k], tol[reg * 4 + k] = tolerance[k];
    }
};

struct Check {
    std::vector<std::string> items;
    std::string body;
    std::vector<KernelInput> inputs;
    std::function<Expected(size_t, const KernelInput&)> expect;
};

struct Worst {
    double diff = 0, ratio = 0;
    size_t at = 0;  // the input of the worst ratio
};

Worst runCheck(const Device& device, const std::string& label, const Check& check) {
    KernelSource k;
    k.items = {{BuiltinFamily::Lighting, check.items}};
    k.hooks = hooks();
    k.body = check.body;
    auto r = test::runKernel(device, k, check.inputs);
    Worst w;
    EXPECT_TRUE(r.ok) << label << ": " << r.error << "\n" << test::kernelGlsl(k);
    if (!r.ok) return w;
    int failures = 0;
    for (size_t i = 0; i < check.inputs.size(); ++i) {
        Expected e = check.expect(i, check.inputs[i]);
        const KernelOutput& o = r.values[i];
        const float got[16] = {o.r0[0], o.r0[1], o.r0[2], o.r0[3], o.r1[0], o.r1[1], o.r1[2], o.r1[3],
                               o.r2[0], o.r2[1], o.r2[2], o.r2[3], o.r3[0], o.r3[1], o.r3[2], o.r3[3]};
        for (int c = 0; c < 16; ++c) {
            if (std::isnan(e.v[c])) continue;
            double diff = std::abs(double(got[c]) - e.v[c]);
            bool ok = std::isfinite(got[c]) && diff <= e.tol[c];
            if (std::isfinite(diff)) {
                w.diff = std::max(w.diff, diff);
                if (e.tol[c] > 0 && diff / e.tol[c] > w.ratio) w.ratio = diff / e.tol[c], w.at = i;
            }
            if (!ok && ++failures <= 6) {
                const KernelInput& in = check.inputs[i];
                ADD_FAILURE() << label << " input " << i << " N=(" << in.a[0] << ", " << in.a[1] << ", " << in.a[2]
                              << ") w=" << in.a[3] << " V=(" << in.b[0] << ", " << in.b[1] << ", " << in.b[2]
                              << ") P=(" << in.c[0] << ", " << in.c[1] << ", " << in.c[2] << ") mask=" << in.c[3]
                              << " L1=(" << in.d[0] << ", " << in.d[1] << ", " << in.d[2] << ") output " << c
                              << ": GPU " << got[c] << ", reference " << e.v[c] << ", tolerance " << e.tol[c];
            }
        }
    }
    std::printf("  %-28s %5zu inputs, worst |GPU - ref| = %.3g, worst diff/tolerance = %.3g (input %zu)\n",
                label.c_str(), check.inputs.size(), w.diff, w.ratio, w.at);
    return w;
}

Triple xyz(const std::array<float, 4>& v) { return {v[0], v[1], v[2]}; }

std::string preludeNameOf(const char* function) {
    const sl::BuiltinFunction* fn = sl::builtinTable().find(function);
    EXPECT_TRUE(fn && fn->overloads.size() == 1) << function;
    return fn ? sl::preludeName(fn->overloads.front()) : std::string();
}

std::vector<KernelInput> inputsWith(const std::vector<double>& ws) {
    std::vector<KernelInput> in;
    for (const double w : ws)
        for (const Case& c : cases())
            in.push_back({f4(c.N, w), f4(c.V), f4(c.P, c.exactMask), f4(c.testDir)});
    return in;
}

// A light's weight as a function of the rounded cosine x: max(0, x)^e
// (e = kLinear: diffuse's x itself, which may be negative only when ambiguous).
constexpr double kLinear = -1.0;
double weight(double x, double e) { return e == kLinear ? x : std::pow(std::max(0.0, x), e); }
// The change of the weight over [x - delta, x + delta], and pow's own error.
double weightTolerance(double x, double e, double delta) {
    double w = weight(x, e);
    double spread = std::max(std::abs(weight(x + delta, e) - w), std::abs(w - weight(x - delta, e)));
    if (e == kLinear) return spread;
    double t = x > 0 ? std::abs(e * std::log2(x)) : 0.0;
    double logErr = (x >= 0.5 && x <= 2.0) ? std::pow(2.0, -21) : 3 * kEps * std::abs(std::log2(std::max(x, 1e-38)));
    double powRel = std::log(2.0) * e * logErr + (3 + 2 * t) * kEps;
    return spread + (w + spread) * powRel;
}

// A sum over the lights of Cl * weight, with its tolerance: `term` gives a
// light's cosine x, its exponent and its delta (or false: not counted).
struct Term {
    double x, e, delta;
};
Expected lightSum(const KernelInput& in, bool diffuseLike,
                  const std::function<Term(const ref::LightSample&)>& term, Triple* valueOut = nullptr) {
    Triple N = xyz(in.a), P = xyz(in.c), dir = xyz(in.d);
    int mask = int(in.c[3]);
    Triple Nn = ref::normalize(N), value{0, 0, 0}, tol{0, 0, 0}, mag{0, 0, 0};
    std::vector<Evaluated> ev = evaluate(P, dir);
    for (size_t i = 0; i < ev.size(); ++i) {
        const Evaluated& e = ev[i];
        if (diffuseLike ? e.sample.nonDiffuse : e.sample.nonSpecular) continue;
        if (!e.fired && !e.fireAmbiguous) continue;
        Triple Ln = ref::normalize(neg(e.sample.L));
        if (Ln == Triple{0, 0, 0}) continue;  // a light at P
        double h = ref::dot(Ln, Nn);
        // The hemisphere test's cosine is within 16 eps (0 where the mask says exact).
        double hDelta = (mask >> i & 1) ? 0.0 : 16 * kEps;
        bool front = h >= 0.0, ambiguous = (hDelta > 0 && std::abs(h) <= hDelta) || e.fireAmbiguous;
        if (!front && !ambiguous) continue;
        Term t = term(e.sample);
        double w = weight(t.x, t.e), wt = weightTolerance(t.x, t.e, t.delta);
        for (int k = 0; k < 3; ++k) {
            double c = e.sample.Cl[k];
            if (ambiguous) {  // counted (c w) or not (0): the middle, and half the range
                value[k] += 0.5 * c * w;
                tol[k] += 0.5 * std::abs(c * w) + std::abs(c) * wt;
                mag[k] += std::abs(c) * (std::abs(w) + wt);
            } else {
                value[k] += c * w;
                tol[k] += std::abs(c) * wt;
                mag[k] += std::abs(c * w);
            }
        }
    }
    for (int k = 0; k < 3; ++k) tol[k] += 8 * kEps * mag[k] + 1e-30;
    if (valueOut) *valueOut = value;
    Expected out;
    out.set3(0, value, tol);
    return out;
}

// The cosine N.H of specularbrdf and its rounding bound.
Term specularTerm(const Triple& L, const Triple& N, const Triple& V, double roughness) {
    Triple s = add(L, V);
    double cancel = (len(L) + len(V)) / std::max(len(s), 1e-300);
    Triple H = ref::normalize(s);
    return {ref::dot(N, H), 8.0 / roughness, 16 * kEps * len(N) * (1 + cancel)};
}

class LightingGlsl : public test::VkFixture {};

const std::vector<double> kRoughness = {0.001, 0.01, 0.1, 0.35, 1.0, 10.0};
const std::vector<double> kSizes = {1.0, 4.0, 20.0, 100.0, 1000.0};

// ambient(): the ambient hook's sum at P. 8 eps relative (two adds).
TEST_F(LightingGlsl, Ambient) {
    std::string name = preludeNameOf("ambient");
    Check c{{name}, "testDir = d.xyz; r0.xyz = " + name + "(c.xyz);", inputsWith({0.0}),
            [](size_t, const KernelInput& in) {
                Triple P = xyz(in.c), v = ref::ambient({kAmbient0, ambient1(P)}), tol;
                for (int k = 0; k < 3; ++k) tol[k] = 8 * kEps * (std::abs(kAmbient0[k]) + 0.125 + 0.0625 * std::abs(P[k]));
                Expected e;
                e.set3(0, v, tol);
                return e;
            }};
    runCheck(device, name, c);
}

// diffuse(N): the cosine's rounding, 16 eps, for each light.
TEST_F(LightingGlsl, Diffuse) {
    std::string name = preludeNameOf("diffuse");
    Check c{{name}, "testDir = d.xyz; r0.xyz = " + name + "(a.xyz, c.xyz);", inputsWith({0.0}),
            [](size_t, const KernelInput& in) {
                Triple Nn = ref::normalize(xyz(in.a)), v;
                Expected e = lightSum(in, true, [&](const ref::LightSample& l) {
                    return Term{ref::dot(ref::normalize(neg(l.L)), Nn), kLinear, 16 * kEps};
                }, &v);
                // The reference's own sum must agree with the per-light one (away from ambiguous lights).
                Triple r = ref::diffuse(xyz(in.a), [&] {
                    std::vector<ref::LightSample> s;
                    for (const Evaluated& x : evaluate(xyz(in.c), xyz(in.d)))
                        if (x.fired) s.push_back(x.sample);
                    return s;
                }());
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(r[k], e.v[k], e.tol[k] + 1e-12);
                return e;
            }};
    runCheck(device, name, c);
}

std::vector<ref::LightSample> firedSamples(const KernelInput& in) {
    std::vector<ref::LightSample> s;
    for (const Evaluated& x : evaluate(xyz(in.c), xyz(in.d)))
        if (x.fired) s.push_back(x.sample);
    return s;
}

// specular(N, V, roughness): max(0, N.H)^(8/roughness) per light, N.H
// bounded as specularTerm says; roughness from 0.001 (exponent 8000) to 10.
TEST_F(LightingGlsl, Specular) {
    std::string name = preludeNameOf("specular");
    Check c{{name}, "testDir = d.xyz; r0.xyz = " + name + "(a.xyz, b.xyz, a.w, c.xyz);", inputsWith(kRoughness),
            [](size_t, const KernelInput& in) {
                Triple Nn = ref::normalize(xyz(in.a)), V = xyz(in.b);
                double r = in.a[3];
                Expected e = lightSum(in, false, [&](const ref::LightSample& l) {
                    return specularTerm(ref::normalize(neg(l.L)), Nn, V, r);
                });
                Triple full = ref::specular(xyz(in.a), V, r, firedSamples(in));
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(full[k], e.v[k], e.tol[k] + 1e-12);
                return e;
            }};
    runCheck(device, name, c);
}

// diffuse and specular of one statement in one pass over the lights
// (rsllighting_diffuseSpecular, compiler/backend/light_fusion.h): each sum
// within the bounds of its own check above, and equal to what the two separate
// passes give, to the bit: the fused loop does each light's arithmetic as they do.
TEST_F(LightingGlsl, DiffuseAndSpecularInOnePass) {
    const std::string diffuse = preludeNameOf("diffuse"), specular = preludeNameOf("specular");
    Check c{{"rsllighting_diffuseSpecular", diffuse, specular},
            "testDir = d.xyz; vec3 D, S;\n"
            "rsllighting_diffuseSpecular(a.xyz, b.xyz, a.w, c.xyz, D, S);\n"
            "r0.xyz = D; r1.xyz = S;\n"
            "r2.xyz = vec3(notEqual(D, " + diffuse + "(a.xyz, c.xyz)));\n"
            "r3.xyz = vec3(notEqual(S, " + specular + "(a.xyz, b.xyz, a.w, c.xyz)));",
            inputsWith(kRoughness),
            [](size_t, const KernelInput& in) {
                Triple Nn = ref::normalize(xyz(in.a)), V = xyz(in.b);
                double r = in.a[3];
                Expected e = lightSum(in, true, [&](const ref::LightSample& l) {
                    return Term{ref::dot(ref::normalize(neg(l.L)), Nn), kLinear, 16 * kEps};
                });
                Expected s = lightSum(in, false, [&](const ref::LightSample& l) {
                    return specularTerm(ref::normalize(neg(l.L)), Nn, V, r);
                });
                for (int k = 0; k < 3; ++k) e.v[4 + k] = s.v[k], e.tol[4 + k] = s.tol[k];
                e.set3(2, {0, 0, 0}, {0, 0, 0});
                e.set3(3, {0, 0, 0}, {0, 0, 0});
                return e;
            }};
    runCheck(device, "diffuse and specular in one pass", c);
}

// specularbrdf(L, N, V, roughness): the pure kernel, N and V as given (N of
// length 0.5 .. 1.5, L of any length), same bounds as specular's.
TEST_F(LightingGlsl, Specularbrdf) {
    std::string name = preludeNameOf("specularbrdf");
    std::vector<KernelInput> in;
    for (double r : kRoughness) {
        for (int i = 0; i < 150; ++i) {
            Triple N = randomUnit(), V = randomUnit(), L = scaled(randomUnit(), uniform(0.1, 10));
            if (i % 3 == 0 && r >= 0.1) N = scaled(N, uniform(0.5, 1.5));  // N.H > 1 overflows for higher exponents
            if (i % 5 == 0) {  // the mirror direction: N.H = 1 for a unit N
                Triple Ln = atAngle(N, uniform(0, 1.5));
                V = sub(scaled(ref::normalize(N), 2 * ref::dot(ref::normalize(N), Ln)), Ln);
                L = Ln;
            }
            in.push_back({f4(roundT(L)), f4(roundT(N), r), f4(roundT(V)), {}});
        }
        in.push_back({f4({1, 0, 0}), f4({0, 0, 1}, r), f4({-1, 0, 0.5}), {}});  // N.H exactly 0 in exact arithmetic
        in.push_back({f4({0, 0, 1}), f4({0, 0, 1}, r), f4({0, 0, 1}), {}});     // N.H = 1
    }
    Check c{{name}, "r0.xyz = " + name + "(a.xyz, b.xyz, c.xyz, b.w);", in, [](size_t, const KernelInput& in) {
                Triple L = xyz(in.a), N = xyz(in.b), V = xyz(in.c);
                double r = in.b[3];
                Term t = specularTerm(L, N, V, r);
                double v = ref::specularbrdf(L, N, V, r), tol = weightTolerance(t.x, t.e, t.delta) + 1e-30;
                EXPECT_NEAR(v, weight(t.x, t.e), 1e-12 * (1 + v));
                Expected e;
                e.set3(0, {v, v, v}, {tol, tol, tol});
                return e;
            }};
    runCheck(device, name, c);
}

// phong(N, V, size): max(0, R.L)^size, R.L within 16 eps.
TEST_F(LightingGlsl, Phong) {
    std::string name = preludeNameOf("phong");
    Check c{{name}, "testDir = d.xyz; r0.xyz = " + name + "(a.xyz, b.xyz, a.w, c.xyz);", inputsWith(kSizes),
            [](size_t, const KernelInput& in) {
                Triple Nn = ref::normalize(xyz(in.a)), Vn = ref::normalize(xyz(in.b));
                Triple R = ref::reflect(neg(Vn), Nn);
                double size = in.a[3];
                Expected e = lightSum(in, false, [&](const ref::LightSample& l) {
                    return Term{ref::dot(R, ref::normalize(neg(l.L))), size, 16 * kEps};
                });
                Triple full = ref::phong(xyz(in.a), xyz(in.b), size, firedSamples(in));
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(full[k], e.v[k], e.tol[k] + 1e-12);
                return e;
            }};
    runCheck(device, name, c);
}

// Every lighting overload but trace (the constant 0, not a prelude item)
// has a check above, and an item of its prelude name.
TEST(LightingGlslCoverage, EveryOverloadHasACheck) {
    const std::set<std::string> tested = {"rsl_ambient_c", "rsl_diffuse_c_n", "rsl_specular_c_nvf",
                                          "rsl_specularbrdf_c_vnvf", "rsl_phong_c_nvf"};
    int overloads = 0;
    for (const sl::BuiltinFunction& fn : sl::builtinTable().functions()) {
        if (fn.family != BuiltinFamily::Lighting || fn.name == "trace") continue;
        for (const BuiltinOverload& o : fn.overloads) {
            ++overloads;
            std::string name = sl::preludeName(o);
            EXPECT_TRUE(tested.count(name)) << o.signature << ": " << name << " has no GPU check";
            bool found = false;
            for (const sl::PreludeItem& item : sl::preludeItems(BuiltinFamily::Lighting)) found |= item.name == name;
            EXPECT_TRUE(found) << o.signature << ": no item " << name;
        }
    }
    EXPECT_EQ(overloads, int(tested.size()));
}

// The reference's anchors: closed-form values.
TEST(LightingReference, KnownValues) {
    using ref::LightSample;
    // A light straight above N and one at 60 degrees: cosines 1 and 0.5.
    std::vector<LightSample> two = {{{0, 0, -1}, {1, 1, 1}}, {{-std::sqrt(3.0) / 2, 0, -0.5}, {2, 2, 2}}};
    EXPECT_NEAR(ref::diffuse({0, 0, 1}, two)[0], 1.0 + 2 * 0.5, 1e-15);
    EXPECT_NEAR(ref::diffuse({0, 0, 7}, two)[0], 2.0, 1e-15);  // N's length does not count
    two[1].nonDiffuse = true;
    EXPECT_NEAR(ref::diffuse({0, 0, 1}, two)[0], 1.0, 1e-15);
    // Behind, and exactly at 90 degrees (counted, weight 0 for diffuse).
    std::vector<LightSample> side = {{{0, 0, 1}, {1, 1, 1}}, {{1, 0, 0}, {1, 1, 1}}};
    EXPECT_EQ(ref::diffuse({0, 0, 1}, side)[0], 0.0);
    EXPECT_FALSE(ref::inHemisphere(side[0], {0, 0, 1}));
    EXPECT_TRUE(ref::inHemisphere(side[1], {0, 0, 1}));
    // specularbrdf: H = N gives 1; H at 45 degrees gives cos(45)^(8/r).
    EXPECT_NEAR(ref::specularbrdf({0, 0, 1}, {0, 0, 1}, {0, 0, 1}, 0.1), 1.0, 1e-15);
    EXPECT_NEAR(ref::specularbrdf({1, 0, 0}, {0, 0, 1}, {0, 0, 1}, 1.0), std::pow(std::sqrt(0.5), 8.0), 1e-15);
    // specular skips lights behind even where N.H > 0, and __nonspecular ones.
    std::vector<LightSample> s = {{{0, 0, 1}, {1, 1, 1}}, {{0, 0, -1}, {3, 3, 3}, false, true}};
    EXPECT_EQ(ref::specular({0, 0, 1}, {0.6, 0, 0.8}, 0.1, s)[0], 0.0);
    // phong in the mirror direction: 1 whatever the size.
    std::vector<LightSample> m = {{{0.6, 0, -0.8}, {1, 1, 1}}};
    EXPECT_NEAR(ref::phong({0, 0, 1}, {0.6, 0, 0.8}, 1000.0, m)[0], 1.0, 1e-12);
    // A light at the shading point contributes nothing.
    std::vector<LightSample> at = {{{0, 0, 0}, {1, 1, 1}}};
    EXPECT_EQ(ref::specular({0, 0, 1}, {0, 0, 1}, 0.1, at)[0], 0.0);
    EXPECT_EQ(ref::phong({0, 0, 1}, {0, 0, 1}, 10, at)[0], 0.0);
}

}  // namespace
}  // namespace shadetree::vk

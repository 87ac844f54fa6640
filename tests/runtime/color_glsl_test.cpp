// The colour prelude (glsl_prelude/color.glsl) on the GPU (lavapipe in CI)
// against the double-precision reference (tests/support/color_reference):
// every overload of comp, setcomp and ctransform, and the cast helpers
// rslcolor_toRgb / rslcolor_fromRgb, over colours that include black, white,
// greys, primaries, HDR and negative values, hues past [0, 1) both ways, and
// round trips rgb -> space -> rgb for every space.
//
// Tolerances, from float rounding (eps = 2^-24 relative per operation):
// - comp/setcomp move floats: exact.
// - the matrix spaces (XYZ, YIQ): 8 eps of sum |M_ij c_j|, plus 2e-8 of sum |c_j|
//   for the GLSL constants written to 8 decimals.
// - hsv/hsl to rgb: 16 eps of (|v| + |v s| 6) resp. (|l| + |a| 12): the hue is
//   multiplied by 6 and fract'ed, and the ramp's slope is v s (or a) per sextant.
// - rgb to hsv/hsl: s and v/l 16 eps relative to the components; the hue,
//   compared around the circle, 16 eps of max(|c|) / chroma (the hue of a
//   near-grey is ill-conditioned).
// - xyY: the division by X + Y + Z adds 16 eps of sum |X|+|Y|+|Z| over |X+Y+Z|.
// - round trips: 2e-6 absolute for colours in [0, 1] (a dozen roundings of
//   values of order 1).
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
#include "prelude_kernel.h"
#include "tests/support/color_reference.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

namespace ref = shadetree::test::color;
using shadetree::test::Triple;
using sl::BuiltinFamily;
using sl::BuiltinOverload;
using test::KernelInput;
using test::KernelOutput;
using test::KernelSource;

constexpr double kEps = 1.0 / 16777216.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kSpaces[] = {"rgb", "hsv", "hsl", "XYZ", "xyY", "YIQ"};

int idOf(std::string_view space) { return sl::predefinedStringId(space); }
// The space's name for an id, "" for ids that are no colour space.
std::string spaceName(int id) {
    for (const char* s : kSpaces)
        if (idOf(s) == id) return s;
    return "";
}

struct Expected {
    double v[16];
    double tol[16];
    bool circular[16] = {};  // compare modulo 1 (a hue)
    Expected() {
        std::fill(std::begin(v), std::end(v), kNaN);
        std::fill(std::begin(tol), std::end(tol), 0.0);
    }
    void set(int at, double value, double tolerance, bool isHue = false) {
        v[at] = value, tol[at] = tolerance, circular[at] = isHue;
    }
};

struct Check {
    std::vector<std::string> items;
    std::string body;
    std::vector<KernelInput> inputs;
    std::function<Expected(size_t, const KernelInput&)> expect;
};

Triple xyz(const std::array<float, 4>& v) { return {v[0], v[1], v[2]}; }
std::array<float, 4> f4(const Triple& v, double w = 0.0) { return {float(v[0]), float(v[1]), float(v[2]), float(w)}; }

void runCheck(const Device& device, const std::string& label, const Check& check) {
    KernelSource k;
    k.items = {{BuiltinFamily::Color, check.items}};
    k.body = check.body;
    auto r = test::runKernel(device, k, check.inputs);
    ASSERT_TRUE(r.ok) << label << ": " << r.error << "\n" << test::kernelGlsl(k);
    double worstRatio = 0.0, worstDiff = 0.0;
    int failures = 0;
    for (size_t i = 0; i < check.inputs.size(); ++i) {
        Expected e = check.expect(i, check.inputs[i]);
        const KernelOutput& o = r.values[i];
        const float got[16] = {o.r0[0], o.r0[1], o.r0[2], o.r0[3], o.r1[0], o.r1[1], o.r1[2], o.r1[3],
                               o.r2[0], o.r2[1], o.r2[2], o.r2[3], o.r3[0], o.r3[1], o.r3[2], o.r3[3]};
        for (int c = 0; c < 16; ++c) {
            if (std::isnan(e.v[c])) continue;
            double diff = std::abs(double(got[c]) - e.v[c]);
            if (e.circular[c]) diff = std::min(diff, std::abs(1.0 - diff));
            bool ok = std::isfinite(got[c]) && diff <= e.tol[c];
            worstDiff = std::max(worstDiff, diff);
            if (e.tol[c] > 0) worstRatio = std::max(worstRatio, diff / e.tol[c]);
            if (!ok && ++failures <= 6) {
                const KernelInput& in = check.inputs[i];
                ADD_FAILURE() << label << " input " << i << " a=(" << in.a[0] << ", " << in.a[1] << ", " << in.a[2]
                              << ", " << in.a[3] << ") b=(" << in.b[0] << ", " << in.b[1] << ", " << in.b[2] << ", "
                              << in.b[3] << ") output " << c << ": GPU " << got[c] << ", reference " << e.v[c]
                              << ", tolerance " << e.tol[c];
            }
        }
    }
    std::printf("  %-32s %5zu inputs, worst |GPU - ref| = %.3g, worst diff/tolerance = %.3g\n", label.c_str(),
                check.inputs.size(), worstDiff, worstRatio);
}

std::mt19937& rng() {
    static std::mt19937 g(777);
    return g;
}
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }

// rgb colours: black, white, greys, primaries and secondaries, ties of the
// largest components, near-greys, random in [0, 1], HDR and negative.
std::vector<Triple> sampleColors(bool unitRange) {
    std::vector<Triple> out = {{0, 0, 0},     {1, 1, 1},     {0.5, 0.5, 0.5}, {0.18, 0.18, 0.18}, {1, 0, 0},
                               {0, 1, 0},     {0, 0, 1},     {1, 1, 0},       {0, 1, 1},          {1, 0, 1},
                               {1, 0.5, 0},   {0.5, 0, 1},   {1, 0, 0.999},   {0.3, 0.3, 0.2},    {0.2, 0.3, 0.3},
                               {0.5, 0.5, 0.5000001}, {1, 1, 0.99999994}};
    for (int i = 0; i < 300; ++i) out.push_back({uniform(0, 1), uniform(0, 1), uniform(0, 1)});
    for (int i = 0; i < 50; ++i) {
        double g = uniform(0, 1);
        out.push_back({g, g + uniform(-1e-3, 1e-3), g});
    }
    if (!unitRange) {
        out.insert(out.end(), {{2, 0.5, 0.25}, {10, 10, 10}, {-0.1, 0.5, 0.2}, {1.5, 0.5, 1}, {100, 3, 0}});
        for (int i = 0; i < 50; ++i) out.push_back({uniform(-0.5, 4), uniform(-0.5, 4), uniform(-0.5, 4)});
    }
    return out;
}

double maxAbs3(const Triple& c) { return std::max({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])}); }
double sumAbs3(const Triple& c) { return std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]); }

// The tolerance of each component of the conversion rgb -> `space` at rgb c
// (fromRgb), or of `space` -> rgb at value c (toRgb); see the file comment.
Triple fromRgbTolerance(const std::string& space, const Triple& c) {
    double m = maxAbs3(c), chroma = std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]});
    if (space == "hsv" || space == "hsl") {
        double h = chroma > 0 ? 16 * kEps * m / chroma + 1e-7 : 0.0;
        double s = space == "hsv" ? (m > 0 ? 16 * kEps * (1 + m / m) : 0.0) : 16 * kEps * (1 + 4 * m);
        if (space == "hsl") {
            double den = 1.0 - std::abs(std::max({c[0], c[1], c[2]}) + std::min({c[0], c[1], c[2]}) - 1.0);
            s = den != 0 ? 16 * kEps * (m + chroma / std::abs(den)) / std::abs(den) + 16 * kEps : 0.0;
        }
        return {h, s, 8 * kEps * m};
    }
    if (space == "XYZ" || space == "YIQ") {
        double t = 8 * kEps * 2 * sumAbs3(c) + 2e-8 * sumAbs3(c);
        return {t, t, t};
    }
    if (space == "xyY") {
        Triple X = ref::rgbToXyz(c);
        double sum = X[0] + X[1] + X[2], mag = 2 * sumAbs3(c);
        if (sum == 0) return {1e-7, 1e-7, 0};  // black: the white point, rounded to float
        double t = sum != 0 ? 16 * kEps * mag / std::abs(sum) * (1 + sumAbs3(X) / std::abs(sum)) + 2e-8 * mag / std::abs(sum) : 0.0;
        return {t, t, 8 * kEps * mag + 2e-8 * sumAbs3(c)};
    }
    return {0, 0, 0};  // rgb and unknown: unchanged
}

Triple toRgbTolerance(const std::string& space, const Triple& c) {
    if (space == "hsv") {
        double t = 16 * kEps * (std::abs(c[2]) + 6 * std::abs(c[2] * c[1])) * (1 + std::abs(c[0]));
        return {t, t, t};
    }
    if (space == "hsl") {
        double a = std::abs(c[1]) * (std::abs(c[2]) + 1);
        double t = 16 * kEps * (std::abs(c[2]) + 12 * a) * (1 + std::abs(c[0]));
        return {t, t, t};
    }
    if (space == "XYZ" || space == "YIQ") {
        double t = 8 * kEps * 4 * sumAbs3(c) + 2e-8 * 4 * sumAbs3(c);
        return {t, t, t};
    }
    if (space == "xyY") {
        if (c[1] == 0) return {0, 0, 0};
        double k = std::abs(c[2] / c[1]);
        double t = 16 * kEps * 4 * (std::abs(c[0]) * k + std::abs(c[2]) + (1 + std::abs(c[0]) + std::abs(c[1])) * k) + 1e-7 * k;
        return {t, t, t};
    }
    return {0, 0, 0};
}

void expect3(Expected& e, int reg, const Triple& v, const Triple& tol, bool firstIsHue) {
    for (int k = 0; k < 3; ++k) e.set(reg * 4 + k, v[k], tol[k], firstIsHue && k == 0);
}

bool hueSpace(const std::string& s) { return s == "hsv" || s == "hsl"; }

// The change of fromRgb(space, .) when rgb moves by delta in each component:
// an intermediate rgb within delta of the reference's gives at most this.
Triple sensitivity(const std::string& space, const Triple& rgb, double delta) {
    Triple base = ref::fromRgb(space, rgb), out{0, 0, 0};
    for (int j = 0; j < 3; ++j)
        for (double s : {-delta, delta}) {
            Triple p = rgb;
            p[j] += s;
            Triple v = ref::fromRgb(space, p);
            for (int k = 0; k < 3; ++k) {
                double d = std::abs(v[k] - base[k]);
                if (k == 0 && hueSpace(space)) d = std::min(d, std::abs(1.0 - d));
                out[k] = std::max(out[k], 2 * d);
            }
        }
    return out;
}

std::vector<std::string> overloadNames(const char* function) {
    std::vector<std::string> out;
    for (const BuiltinOverload& o : sl::builtinTable().find(function)->overloads) out.push_back(sl::preludeName(o));
    return out;
}

class ColorGlsl : public test::VkFixture {};

const double kIndices[] = {-1, -0.5, 0, 0.3, 1, 1.9, 2, 2.5, 3, 7};

// comp and setcomp on triples: exact, an index out of 0..2 reads 0 and
// writes nothing.
TEST_F(ColorGlsl, CompAndSetcompOnTriples) {
    std::vector<KernelInput> in;
    for (const Triple& c : sampleColors(false))
        for (double i : kIndices) in.push_back({f4(c), {float(i), float(uniform(-5, 5)), 0, 0}, {}, {}});
    for (const std::string& name : overloadNames("comp")) {
        if (name == "rsl_comp_f_mff") continue;
        runCheck(device, name, {{name}, "r0.x = " + name + "(a.xyz, b.x);", in, [](size_t, const KernelInput& in) {
                                    Expected e;
                                    e.set(0, ref::comp(xyz(in.a), in.b[0]), 0.0);
                                    return e;
                                }});
    }
    for (const std::string& name : overloadNames("setcomp")) {
        if (name == "rsl_setcomp_x_omfff") continue;
        runCheck(device, name, {{name}, "vec3 t = a.xyz; " + name + "(t, b.x, b.y); r0.xyz = t;", in,
                                [](size_t, const KernelInput& in) {
                                    Expected e;
                                    Triple c = ref::setcomp(xyz(in.a), in.b[0], in.b[1]);
                                    for (int k = 0; k < 3; ++k) e.set(k, c[k], 0.0);
                                    return e;
                                }});
    }
}

// comp(m, row, column) is m[column][row] in GLSL (docs/abi.md); the kernel's
// matrix has columns a, b, c, d, and row/column come from the invocation
// index, -1 .. 4 with fractions (truncated toward zero).
TEST_F(ColorGlsl, CompAndSetcompOnMatrices) {
    std::vector<KernelInput> in;
    for (int k = 0; k < 36 * 4; ++k) {
        KernelInput x;
        for (auto* v : {&x.a, &x.b, &x.c, &x.d})
            for (float& f : *v) f = float(uniform(-100, 100));
        in.push_back(x);
    }
    const std::string rc = "float row = float(i % 6u) - 1.0 + (i % 12u < 6u ? 0.0 : 0.75);\n"
                           "    float col = float((i / 6u) % 6u) - 1.0 + (i % 72u < 36u ? 0.0 : 0.5);\n"
                           "    mat4 m = mat4(a, b, c, d);\n    ";
    auto rowCol = [](size_t i) {
        double row = double(i % 6) - 1.0 + (i % 12 < 6 ? 0.0 : 0.75);
        double col = double((i / 6) % 6) - 1.0 + (i % 72 < 36 ? 0.0 : 0.5);
        return std::pair<int, int>{int(std::trunc(row)), int(std::trunc(col))};
    };
    auto column = [](const KernelInput& in, int c) {
        const std::array<float, 4>* cols[] = {&in.a, &in.b, &in.c, &in.d};
        return *cols[c];
    };
    runCheck(device, "rsl_comp_f_mff", {{"rsl_comp_f_mff"}, rc + "r0.x = rsl_comp_f_mff(m, row, col);", in,
                                        [&](size_t i, const KernelInput& in) {
                                            Expected e;
                                            auto [r, c] = rowCol(i);
                                            bool inside = r >= 0 && r < 4 && c >= 0 && c < 4;
                                            e.set(0, inside ? double(column(in, c)[r]) : 0.0, 0.0);
                                            return e;
                                        }});
    runCheck(device, "rsl_setcomp_x_omfff",
             {{"rsl_setcomp_x_omfff"}, rc + "rsl_setcomp_x_omfff(m, row, col, 99.5);\n    r0 = m[0]; r1 = m[1]; r2 = m[2]; r3 = m[3];",
              in, [&](size_t i, const KernelInput& in) {
                  Expected e;
                  auto [r, c] = rowCol(i);
                  for (int cc = 0; cc < 4; ++cc)
                      for (int rr = 0; rr < 4; ++rr) e.set(cc * 4 + rr, rr == r && cc == c ? 99.5 : double(column(in, cc)[rr]), 0.0);
                  return e;
              }});
}

// Ids that name no colour space: the colour comes back unchanged.
std::vector<int> spaceIds() {
    std::vector<int> ids;
    for (const char* s : kSpaces) ids.push_back(idOf(s));
    ids.push_back(idOf("world"));
    ids.push_back(-1);
    ids.push_back(99);
    return ids;
}

// Values in `space` to convert from: conversions of sample colours, and for
// hsv and hsl hues outside [0, 1) both ways, zero saturation (greys), black
// and white.
std::vector<Triple> sampleValues(const std::string& space, bool unitRange) {
    std::vector<Triple> out;
    for (const Triple& c : sampleColors(unitRange)) {
        Triple v = ref::fromRgb(space, c);
        out.push_back({double(float(v[0])), double(float(v[1])), double(float(v[2]))});
    }
    if (hueSpace(space)) {
        for (double h : {1.0, 1.25, -0.25, 2.0, -1e-8, 0.99999994, 1.0 / 6, 0.5, 5.0 / 6, 3.7, -2.3})
            for (double sat : {0.0, 0.5, 1.0})
                for (double v : {0.0, 0.3, 0.5, 1.0}) out.push_back({h, sat, v});
    }
    if (space == "xyY") out.insert(out.end(), {{0.3, 0.0, 0.0}, {0.3127, 0.329, 0.0}, {0.2, 0.0, 0.5}});
    return out;
}

TEST_F(ColorGlsl, CtransformFromRgb) {
    std::vector<KernelInput> in;
    for (int id : spaceIds())
        for (const Triple& c : sampleColors(false)) in.push_back({f4(c, id), {}, {}, {}});
    runCheck(device, "rsl_ctransform_c_sc", {{"rsl_ctransform_c_sc"}, "r0.xyz = rsl_ctransform_c_sc(int(a.w), a.xyz);", in,
                                             [](size_t, const KernelInput& in) {
                                                 Expected e;
                                                 std::string s = spaceName(int(in.a[3]));
                                                 Triple c = xyz(in.a);
                                                 expect3(e, 0, ref::fromRgb(s, c), fromRgbTolerance(s, c), hueSpace(s));
                                                 return e;
                                             }});
}

// Any pair of spaces: through rgb. The tolerance is the target conversion's
// plus what the intermediate rgb's rounding (toRgbTolerance) can move it.
TEST_F(ColorGlsl, CtransformBetweenSpaces) {
    std::vector<KernelInput> in;
    for (int from : spaceIds())
        for (int to : spaceIds()) {
            std::string f = spaceName(from);
            std::vector<Triple> values = sampleValues(f.empty() ? "rgb" : f, false);
            for (size_t k = 0; k < values.size(); k += 3) in.push_back({f4(values[k], from), {0, 0, 0, float(to)}, {}, {}});
        }
    runCheck(device, "rsl_ctransform_c_ssc",
             {{"rsl_ctransform_c_ssc"}, "r0.xyz = rsl_ctransform_c_ssc(int(a.w), int(b.w), a.xyz);", in,
              [](size_t, const KernelInput& in) {
                  Expected e;
                  int fromId = int(in.a[3]), toId = int(in.b[3]);
                  std::string from = spaceName(fromId), to = spaceName(toId);
                  Triple c = xyz(in.a);
                  if (fromId == toId) {
                      expect3(e, 0, c, {0, 0, 0}, false);
                      return e;
                  }
                  Triple rgb = ref::toRgb(from, c);
                  Triple tRgb = toRgbTolerance(from, c);
                  Triple tol = fromRgbTolerance(to, rgb), sens = sensitivity(to, rgb, maxAbs3(tRgb));
                  for (int k = 0; k < 3; ++k) tol[k] += sens[k];
                  expect3(e, 0, ref::fromRgb(to, rgb), tol, hueSpace(to));
                  return e;
              }});
}

// rgb -> space -> rgb returns the colour: 2e-6 of max(1, |c|) (a dozen
// roundings of values of the colour's size; xyY's divisions add
// (X + Y + Z) / Y's share, bounded for these colours).
TEST_F(ColorGlsl, RoundTripsThroughEverySpace) {
    std::vector<KernelInput> in;
    for (const char* s : kSpaces)
        for (const Triple& c : sampleColors(false)) in.push_back({f4(c, idOf(s)), {}, {}, {}});
    runCheck(device, "round trip",
             {{"rsl_ctransform_c_sc", "rsl_ctransform_c_ssc"},
              "vec3 x = rsl_ctransform_c_sc(int(a.w), a.xyz);\n    r0.xyz = rsl_ctransform_c_ssc(int(a.w), rsl_str_rgb, x);", in,
              [](size_t, const KernelInput& in) {
                  Expected e;
                  Triple c = xyz(in.a);
                  double t = 2e-6 * std::max(1.0, maxAbs3(c));
                  double maxc = std::max({c[0], c[1], c[2]}), minc = std::min({c[0], c[1], c[2]});
                  if (spaceName(int(in.a[3])) == "hsl" && maxc > minc && (maxc + minc == 2 || maxc + minc == 0))
                      return e;  // outside [0, 1] with a zero divisor: s is set to 0, the colour is lost
                  if (spaceName(int(in.a[3])) == "xyY") {
                      Triple X = ref::rgbToXyz(c);
                      if (X[1] != 0) t *= std::max(1.0, std::abs((X[0] + X[1] + X[2]) / X[1]));
                      if (X[1] == 0 && X[0] + X[2] != 0) return e;  // no luminance: the chromaticity is lost
                  }
                  expect3(e, 0, c, {t, t, t}, false);
                  return e;
              }});
}

// The colour casts' helpers, as the emitter calls them.
TEST_F(ColorGlsl, CastHelpers) {
    std::vector<KernelInput> in;
    for (int id : spaceIds()) {
        std::string s = spaceName(id);
        std::vector<Triple> values = sampleValues(s.empty() ? "rgb" : s, false);
        for (const Triple& v : values) in.push_back({f4(v, id), {}, {}, {}});
    }
    runCheck(device, "rslcolor_toRgb/fromRgb",
             {{"rslcolor_toRgb", "rslcolor_fromRgb"},
              "r0.xyz = rslcolor_toRgb(int(a.w), a.xyz);\n    r1.xyz = rslcolor_fromRgb(int(a.w), a.xyz);", in,
              [](size_t, const KernelInput& in) {
                  Expected e;
                  std::string s = spaceName(int(in.a[3]));
                  Triple c = xyz(in.a);
                  expect3(e, 0, ref::toRgb(s, c), toRgbTolerance(s, c), false);
                  expect3(e, 1, ref::fromRgb(s, c), fromRgbTolerance(s, c), hueSpace(s));
                  return e;
              }});
}

// Every colour overload of the table is run above (by name).
TEST(ColorGlslCoverage, EveryOverloadHasACheck) {
    const std::set<std::string> tested = {"rsl_comp_f_cf", "rsl_comp_f_pf", "rsl_comp_f_vf", "rsl_comp_f_nf",
                                          "rsl_comp_f_mff", "rsl_setcomp_x_ocff", "rsl_setcomp_x_opff",
                                          "rsl_setcomp_x_ovff", "rsl_setcomp_x_onff", "rsl_setcomp_x_omfff",
                                          "rsl_ctransform_c_sc", "rsl_ctransform_c_ssc"};
    int overloads = 0;
    for (const sl::BuiltinFunction& fn : sl::builtinTable().functions()) {
        if (fn.family != BuiltinFamily::Color) continue;
        for (const BuiltinOverload& o : fn.overloads) {
            ++overloads;
            EXPECT_TRUE(tested.count(sl::preludeName(o))) << o.signature << " (" << sl::preludeName(o) << ") is not run";
            bool found = false;
            for (const sl::PreludeItem& item : sl::preludeItems(BuiltinFamily::Color))
                found |= item.name == sl::preludeName(o);
            EXPECT_TRUE(found) << o.signature << ": no item";
        }
    }
    EXPECT_EQ(overloads, int(tested.size()));
}

// The reference's anchors.
TEST(ColorReference, KnownValues) {
    auto near3 = [](const Triple& a, const Triple& b, double t) {
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], t) << k;
    };
    near3(ref::rgbToHsv({1, 0.5, 0}), {1.0 / 12, 1, 1}, 1e-15);
    near3(ref::rgbToHsl({1, 0.5, 0}), {1.0 / 12, 1, 0.5}, 1e-15);
    near3(ref::rgbToHsv({0, 0, 1}), {2.0 / 3, 1, 1}, 1e-15);
    near3(ref::rgbToHsv({0.5, 0.5, 0.5}), {0, 0, 0.5}, 0);
    near3(ref::rgbToHsl({0.5, 0.5, 0.5}), {0, 0, 0.5}, 0);
    near3(ref::hsvToRgb({1.0 / 3, 1, 1}), {0, 1, 0}, 1e-15);
    near3(ref::hslToRgb({2.0 / 3, 1, 0.5}), {0, 0, 1}, 1e-15);
    near3(ref::hsvToRgb({1.25, 1, 1}), ref::hsvToRgb({0.25, 1, 1}), 1e-15);
    near3(ref::rgbToXyz({1, 1, 1}), {0.3127 / 0.329, 1, (1 - 0.3127 - 0.329) / 0.329}, 1e-12);
    near3(ref::rgbToXyz({1, 0, 0}), {0.4124, 0.2126, 0.0193}, 1e-4);  // IEC 61966-2-1's rounded values
    near3(ref::rgbToXyy({1, 1, 1}), {0.3127, 0.329, 1}, 1e-12);
    near3(ref::rgbToXyy({0, 0, 0}), {0.3127, 0.329, 0}, 0);
    near3(ref::rgbToYiq({1, 1, 1}), {1, 0, 0}, 1e-15);
    // Aqsis's printed inverse agrees with the exact one to its 3 digits.
    near3(ref::yiqToRgb({0, 1, 0}), {0.956, -0.272, -1.105}, 3e-3);
}

}  // namespace
}  // namespace shadetree::vk

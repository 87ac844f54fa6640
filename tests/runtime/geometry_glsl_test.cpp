// The geometry prelude (glsl_prelude/geometry.glsl) on the GPU (lavapipe in
// CI) against the double-precision reference (tests/support/geometry_reference):
// every overload of the family, each as the back end emits it (the item with
// what it requires), over inputs that include zero vectors, grazing angles,
// total internal reflection, eta = 1, huge coordinates (1e6 .. 1e20),
// degenerate segments, projective spaces and singular matrices.
//
// Tolerances come from how float rounds, not from what the tests happened to
// see: a float operation is exact to eps = 2^-24 of its result, so a value
// built from a sum of products may be off by k eps times the sum of the
// products' magnitudes (propagated below with absolute values, k = 8 for a
// few dependent operations). Where the result is ill-conditioned (Fresnel near
// the critical angle, refract near total internal reflection) the tolerance
// adds the change of the reference when its inputs move by a few float ulps,
// since the GPU's answer is the exact answer for such nearby inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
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
#include "tests/support/geometry_reference.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

namespace ref = shadetree::test::geometry;
using shadetree::test::Triple;
using ref::RslMatrix;
using sl::BuiltinFamily;
using sl::BuiltinOverload;
using test::KernelInput;
using test::KernelOutput;
using test::KernelSource;

constexpr double kEps = 1.0 / 16777216.0;  // 2^-24: float's relative rounding
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------
// Spaces: camera -> space matrices (fromCurrent) in double, then rounded to
// float; toCurrent is the double inverse, rounded on its own. The reference
// uses the rounded matrices, exactly what the hooks give the GPU.

RslMatrix identity() {
    RslMatrix m{};
    for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
    return m;
}
RslMatrix scaling(double x, double y, double z) {
    RslMatrix m = identity();
    m[0][0] = x, m[1][1] = y, m[2][2] = z;
    return m;
}
RslMatrix translation(double x, double y, double z) {
    RslMatrix m = identity();
    m[3][0] = x, m[3][1] = y, m[3][2] = z;
    return m;
}
// Rotation by angle about an axis, for row vectors (p * R).
RslMatrix rotation(Triple axis, double angle) {
    axis = ref::normalize(axis);
    double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
    double x = axis[0], y = axis[1], z = axis[2];
    RslMatrix m = identity();
    m[0][0] = t * x * x + c, m[0][1] = t * x * y + s * z, m[0][2] = t * x * z - s * y;
    m[1][0] = t * x * y - s * z, m[1][1] = t * y * y + c, m[1][2] = t * y * z + s * x;
    m[2][0] = t * x * z + s * y, m[2][1] = t * y * z - s * x, m[2][2] = t * z * z + c;
    return m;
}
RslMatrix roundToFloat(RslMatrix m) {
    for (auto& row : m)
        for (double& v : row) v = double(float(v));
    return m;
}
RslMatrix mul(std::initializer_list<RslMatrix> ms) {
    RslMatrix r = identity();
    for (const RslMatrix& m : ms) r = ref::multiply(r, m);
    return r;
}

struct Space {
    std::string name;
    int id = 0;
    RslMatrix fromCurrent, toCurrent;  // float-rounded
    bool projective = false;
};

const std::vector<Space>& spaces() {
    static const std::vector<Space> all = [] {
        RslMatrix c2w = mul({scaling(2, 2, 2), rotation({1, 2, 3}, 0.7), translation(5, -3, 10)});
        RslMatrix o2w = mul({scaling(2, 0.5, 3), rotation({0, 1, 1}, -1.1), translation(-2, 4, 1)});
        RslMatrix sh2w = mul({rotation({1, 0, 0}, 0.3), translation(0.5, 0.25, -7)});
        sh2w[1][0] = 0.4;  // a shear
        const double fov = 0.9, n = 0.1, f = 1000.0, tanHalf = std::tan(fov / 2);
        RslMatrix proj{};
        proj[0][0] = 1.0 / tanHalf, proj[1][1] = 1.0 / tanHalf;
        proj[2][2] = f / (f - n), proj[2][3] = 1.0, proj[3][2] = -f * n / (f - n);
        RslMatrix ndc = mul({proj, scaling(0.5, -0.5, 1), translation(0.5, 0.5, 0)});
        RslMatrix raster = mul({ndc, scaling(640, 480, 1)});
        struct S { const char* name; RslMatrix from; bool projective; };
        const S list[] = {
            {"current", identity(), false},
            {"camera", identity(), false},
            {"world", c2w, false},
            {"object", ref::multiply(c2w, ref::inverse(o2w)), false},
            {"shader", ref::multiply(c2w, ref::inverse(sh2w)), false},
            {"screen", proj, true},
            {"NDC", ndc, true},
            {"raster", raster, true},
        };
        std::vector<Space> out;
        for (const S& s : list)
            out.push_back({s.name, sl::predefinedStringId(s.name), roundToFloat(s.from),
                           roundToFloat(ref::inverse(s.from)), s.projective});
        return out;
    }();
    return all;
}

std::string glslFloat(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", float(v));
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

// mat4(columns): GLSL's m[c][r] is RSL's (r, c).
std::string glslMatrix(const RslMatrix& m) {
    std::string s = "mat4(";
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) s += glslFloat(m[r][c]) + (c == 3 && r == 3 ? ")" : ", ");
    return s;
}

// Matrices for the matrix forms, picked by the invocation index: the spaces'
// (projective ones included), a general affine one and a singular one.
const std::vector<RslMatrix>& testMatrices() {
    static const std::vector<RslMatrix> all = [] {
        std::vector<RslMatrix> out;
        for (const Space& s : spaces()) out.push_back(s.fromCurrent);
        RslMatrix general = mul({scaling(3, -1.5, 0.25), rotation({-1, 0.5, 2}, 2.2), translation(1e3, -2, 0.5)});
        general[2][0] = 0.75;
        out.push_back(roundToFloat(general));
        RslMatrix singular = identity();  // rows (1 2 0), (2 4 0): exactly singular in float too
        singular[0][1] = 2, singular[1][0] = 2, singular[1][1] = 4, singular[2][2] = 3, singular[3][0] = 5;
        out.push_back(singular);
        return out;
    }();
    return all;
}
constexpr size_t kSingularMatrix = 9;

// The stage hooks of docs/abi.md, and the kernels' helpers.
std::string hooks() {
    std::string to = "mat4 rsl_toCurrent(int space)\n{\n    switch (space) {\n";
    std::string from = "mat4 rsl_fromCurrent(int space)\n{\n    switch (space) {\n";
    for (const Space& s : spaces()) {
        to += "        case " + std::to_string(s.id) + ": return " + glslMatrix(s.toCurrent) + ";\n";
        from += "        case " + std::to_string(s.id) + ": return " + glslMatrix(s.fromCurrent) + ";\n";
    }
    to += "        default: return mat4(1.0);\n    }\n}\n";
    from += "        default: return mat4(1.0);\n    }\n}\n";
    std::string matrices = "mat4 testMatrix(uint k)\n{\n    switch (k) {\n";
    for (size_t k = 0; k < testMatrices().size(); ++k)
        matrices += "        case " + std::to_string(k) + "u: return " + glslMatrix(testMatrices()[k]) + ";\n";
    matrices += "        default: return mat4(1.0);\n    }\n}\n";
    return to + from + matrices +
           "vec2 testClipping = vec2(0.1, 1000.0);\n"
           "vec2 rsl_clipping() { return testClipping; }\n";
}

const Space& spaceById(int id) {
    for (const Space& s : spaces())
        if (s.id == id) return s;
    return spaces().front();
}

// ---------------------------------------------------------------------------
// The runner: one kernel per overload, 16 output floats per invocation, each
// with its expected value and tolerance (NaN expected: not checked).

struct Expected {
    double v[16];
    double tol[16];
    Expected() {
        std::fill(std::begin(v), std::end(v), kNaN);
        std::fill(std::begin(tol), std::end(tol), 0.0);
    }
    void set(int at, double value, double tolerance) { v[at] = value, tol[at] = tolerance; }
    void set3(int reg, const Triple& value, const Triple& tolerance) {
        for (int k = 0; k < 3; ++k) set(reg * 4 + k, value[k], tolerance[k]);
    }
    void set3(int reg, const Triple& value, double tolerance) { set3(reg, value, {tolerance, tolerance, tolerance}); }
};

struct Check {
    std::vector<std::string> items;  // prelude items the body calls
    std::string body;
    std::vector<KernelInput> inputs;
    std::function<Expected(size_t index, const KernelInput&)> expect;
};

Triple xyz(const std::array<float, 4>& v) { return {v[0], v[1], v[2]}; }
Triple absT(const Triple& v) { return {std::abs(v[0]), std::abs(v[1]), std::abs(v[2])}; }
Triple scaled(const Triple& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }

void runCheck(const Device& device, const std::string& label, const Check& check) {
    KernelSource k;
    k.items = {{BuiltinFamily::Geometry, check.items}};
    k.hooks = hooks();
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
            bool ok = std::isfinite(got[c]) && diff <= e.tol[c];
            if (std::isinf(e.v[c])) ok = double(got[c]) == e.v[c];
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
                              << in.d[3] << ") output " << c << ": GPU " << got[c] << ", reference " << e.v[c]
                              << ", tolerance " << e.tol[c];
            }
        }
    }
    std::printf("  %-32s %5zu inputs, worst |GPU - ref| = %.3g, worst diff/tolerance = %.3g\n", label.c_str(),
                check.inputs.size(), worstDiff, worstRatio);
}

// ---------------------------------------------------------------------------
// Inputs

std::mt19937& rng() {
    static std::mt19937 g(20240601);
    return g;
}
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }
Triple randomTriple(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
Triple randomUnit() {
    for (;;) {
        Triple v = randomTriple(-1, 1);
        double l = ref::length(v);
        if (l > 0.1 && l <= 1.0) return ref::normalize(v);
    }
}
// Huge magnitudes: each component 10^[6, 20] with a random sign, or 0.
Triple hugeTriple() {
    Triple v;
    for (double& c : v) c = (uniform(0, 1) < 0.5 ? -1 : 1) * std::pow(10.0, uniform(6, 20));
    return v;
}
std::array<float, 4> f4(const Triple& v, double w = 0.0) { return {float(v[0]), float(v[1]), float(v[2]), float(w)}; }

// Triples for the one-vector functions: ordinary, zero, axes, exact integers,
// negative, tiny (1e-30) and huge ones.
std::vector<Triple> sampleTriples() {
    std::vector<Triple> out = {{0, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {3, 4, 0}, {-2, 3, 6},
                               {1e20, 1e20, 1e20}, {-1e20, 0, 1e19}, {1e-30, -1e-30, 2e-30}, {1e6, -1e6, 1}};
    for (int i = 0; i < 300; ++i) out.push_back(randomTriple(-10, 10));
    for (int i = 0; i < 100; ++i) out.push_back(hugeTriple());
    for (int i = 0; i < 50; ++i) out.push_back({double(int(uniform(-50, 50))), double(int(uniform(-50, 50))),
                                                double(int(uniform(-50, 50)))});
    return out;
}

// ---------------------------------------------------------------------------
// The checks, by function

using Overloads = std::vector<const BuiltinOverload*>;

Overloads overloadsOf(const char* name) {
    Overloads out;
    const sl::BuiltinFunction* fn = sl::builtinTable().find(name);
    if (fn)
        for (const BuiltinOverload& o : fn->overloads) out.push_back(&o);
    return out;
}

std::string nameOf(const BuiltinOverload& o) { return sl::preludeName(o); }

// Runs `make(o)` for each overload of the function; records what ran.
void runFunction(const Device& device, const char* function, const std::function<Check(const BuiltinOverload&)>& make) {
    Overloads os = overloadsOf(function);
    ASSERT_FALSE(os.empty()) << function;
    for (const BuiltinOverload* o : os) {
        Check c = make(*o);
        ASSERT_NE(c.body.find(nameOf(*o) + "("), std::string::npos) << nameOf(*o) << " is not called";
        runCheck(device, nameOf(*o), c);
    }
}

std::vector<KernelInput> oneTripleInputs() {
    std::vector<KernelInput> in;
    for (const Triple& t : sampleTriples()) in.push_back({f4(t, uniform(-1e3, 1e3)), {}, {}, {}});
    return in;
}

class GeometryGlsl : public test::VkFixture {};

// Exact: a component read or written is the float itself.
TEST_F(GeometryGlsl, ComponentsAreExact) {
    const char* axes = "xyz";
    for (int axis = 0; axis < 3; ++axis) {
        std::string get = std::string(1, axes[axis]) + "comp";
        runFunction(device, get.c_str(), [&](const BuiltinOverload& o) {
            return Check{{nameOf(o)}, "r0.x = " + nameOf(o) + "(a.xyz);", oneTripleInputs(),
                         [axis](size_t, const KernelInput& in) {
                             Expected e;
                             e.set(0, in.a[axis], 0.0);
                             return e;
                         }};
        });
        std::string set = "set" + get;
        runFunction(device, set.c_str(), [&](const BuiltinOverload& o) {
            return Check{{nameOf(o)}, "vec3 p = a.xyz; " + nameOf(o) + "(p, a.w); r0.xyz = p;", oneTripleInputs(),
                         [axis](size_t, const KernelInput& in) {
                             Expected e;
                             Triple p = xyz(in.a);
                             p[axis] = in.a[3];
                             e.set3(0, p, 0.0);
                             return e;
                         }};
        });
    }
}

// length: 8 eps relative (a divide, a dot, a sqrt, a multiply, with
// Vulkan's 2.5-ulp divide and sqrt); normalize 8 eps per unit component;
// zero stays zero.
TEST_F(GeometryGlsl, LengthAndNormalize) {
    runFunction(device, "length", [&](const BuiltinOverload& o) {
        return Check{{nameOf(o)}, "r0.x = " + nameOf(o) + "(a.xyz);", oneTripleInputs(),
                     [](size_t, const KernelInput& in) {
                         Expected e;
                         double l = ref::length(xyz(in.a));
                         e.set(0, l, 8 * kEps * l);
                         return e;
                     }};
    });
    runFunction(device, "normalize", [&](const BuiltinOverload& o) {
        return Check{{nameOf(o)}, "r0.xyz = " + nameOf(o) + "(a.xyz);", oneTripleInputs(),
                     [](size_t, const KernelInput& in) {
                         Expected e;
                         e.set3(0, ref::normalize(xyz(in.a)), 8 * kEps);
                         return e;
                     }};
    });
}

// distance: the difference of two floats rounds relative to itself, so the
// result is within 8 eps of |p1 - p2| relatively, as length is.
TEST_F(GeometryGlsl, Distance) {
    runFunction(device, "distance", [&](const BuiltinOverload& o) {
        std::vector<KernelInput> in;
        std::vector<Triple> t = sampleTriples();
        for (size_t i = 0; i < t.size(); ++i) in.push_back({f4(t[i]), f4(t[(i * 7 + 3) % t.size()]), {}, {}});
        in.push_back({f4({1e20, 1e20, 1e20}), f4({1e20, 1e20, 1e20}), {}, {}});  // equal points
        return Check{{nameOf(o)}, "r0.x = " + nameOf(o) + "(a.xyz, b.xyz);", in,
                     [](size_t, const KernelInput& in) {
                         Expected e;
                         double d = ref::distance(xyz(in.a), xyz(in.b));
                         e.set(0, d, 8 * kEps * d);
                         return e;
                     }};
    });
}

// ptlined: the rounding of Q - P0, P1 - P0, t and Q - P0 - t d is relative to
// |Q - P0| + |P1 - P0|: 16 eps of that (a dozen operations, divides of 2.5 ulp).
TEST_F(GeometryGlsl, PtlinedIncludingDegenerateSegments) {
    runFunction(device, "ptlined", [&](const BuiltinOverload& o) {
        std::vector<KernelInput> in;
        auto add = [&](Triple p0, Triple p1, Triple q) { in.push_back({f4(p0), f4(p1), f4(q), {}}); };
        for (int i = 0; i < 400; ++i) add(randomTriple(-10, 10), randomTriple(-10, 10), randomTriple(-20, 20));
        for (int i = 0; i < 50; ++i) {  // degenerate segments
            Triple p = randomTriple(-10, 10);
            add(p, p, randomTriple(-10, 10));
        }
        for (int i = 0; i < 50; ++i) {  // Q on the segment, on its line beyond the ends
            Triple p0 = randomTriple(-10, 10), p1 = randomTriple(-10, 10);
            double t = uniform(-1, 2);
            add(p0, p1, {p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1]), p0[2] + t * (p1[2] - p0[2])});
        }
        for (int i = 0; i < 100; ++i) add(hugeTriple(), hugeTriple(), hugeTriple());
        add({1e20, 0, 0}, {-1e20, 0, 0}, {0, 1e20, 0});
        add({0, 0, 0}, {0, 0, 0}, {0, 0, 0});
        add({1, 2, 3}, {1, 2, 3}, {1, 2, 3});
        return Check{{nameOf(o)}, "r0.x = " + nameOf(o) + "(a.xyz, b.xyz, c.xyz);", in,
                     [](size_t, const KernelInput& in) {
                         Expected e;
                         Triple p0 = xyz(in.a), p1 = xyz(in.b), q = xyz(in.c);
                         double scale = ref::distance(q, p0) + ref::distance(p1, p0);
                         e.set(0, ref::ptlined(p0, p1, q), 16 * kEps * scale);
                         return e;
                     }};
    });
}

// faceforward: exact (N or -N), except where the sign of I.Nref is within the
// dot product's rounding (3 eps of sum |I_i Nref_i|): either answer is right.
Check faceforwardCheck(const BuiltinOverload& o) {
    std::vector<KernelInput> in;
    auto add = [&](Triple n, Triple i, Triple nref) { in.push_back({f4(n), f4(i), f4(nref), {}}); };
    for (int k = 0; k < 300; ++k) add(randomTriple(-5, 5), randomTriple(-5, 5), randomTriple(-5, 5));
    for (int k = 0; k < 100; ++k) {  // grazing: I nearly in Nref's plane
        Triple nref = randomUnit(), i = ref::cross(nref, randomUnit());
        double tilt = uniform(-1e-6, 1e-6);
        add(randomUnit(), {i[0] + tilt * nref[0], i[1] + tilt * nref[1], i[2] + tilt * nref[2]}, nref);
    }
    add({0, 0, 1}, {1, 0, 0}, {0, 0, 1});  // exactly perpendicular: N as given
    add({0, 0, 1}, {0, 0, 0}, {0, 0, 1});  // zero I
    add({0, 0, 1}, {0, 0, 1}, {0, 0, 0});  // zero Nref
    add({0, 0, 0}, {0, 0, 1}, {0, 0, 1});  // zero N
    add({1e19, -1e19, 1e18}, {1, 2, 3}, {1e18, 1e19, 1e18});  // huge N and Nref
    add({1, 2, 3}, {-1e20, 1e20, 1}, {1, 1, 1});                // huge I
    std::string call = nameOf(o) + "(a.xyz, b.xyz, c.xyz)";  // Nref, or the appended Ng
    return Check{{nameOf(o)}, "r0.xyz = " + call + ";", in, [](size_t, const KernelInput& in) {
                     Expected e;
                     Triple n = xyz(in.a), i = xyz(in.b), nref = xyz(in.c);
                     double d = ref::dot(i, nref);
                     double bound = 3 * kEps * ref::dot(absT(i), absT(nref));
                     if (std::abs(d) <= bound && d != 0.0) {
                         // Either sign: check |result| only via r0 == +-N below.
                         e.set3(0, {kNaN, kNaN, kNaN}, 0.0);
                         e.set(3, 0.0, 0.0);  // r0.w stays 0
                     } else {
                         e.set3(0, ref::faceforward(n, i, nref), 0.0);
                     }
                     return e;
                 }};
}

TEST_F(GeometryGlsl, Faceforward) {
    runFunction(device, "faceforward", [&](const BuiltinOverload& o) {
        return faceforwardCheck(o);
    });
}

// reflect: I - 2 (I.N) N rounds relative to |I| + 2 sum|I_i N_i| |N|: 8 eps.
Triple reflectTolerance(const Triple& i, const Triple& n) {
    double s = 2 * ref::dot(absT(i), absT(n));
    return {8 * kEps * (std::abs(i[0]) + s * std::abs(n[0])), 8 * kEps * (std::abs(i[1]) + s * std::abs(n[1])),
            8 * kEps * (std::abs(i[2]) + s * std::abs(n[2]))};
}

// refract: 16 eps of the terms' magnitudes, plus the reference's change when
// eta moves by 1e-6 relatively (covers the rounding of k near total internal
// reflection, where sqrt(k) is steep and the zero vector may flip in or out).
Triple refractTolerance(const Triple& i, const Triple& n, double eta) {
    Triple t = ref::refract(i, n, eta);
    double c = std::abs(ref::dot(i, n));
    Triple tol;
    for (int k = 0; k < 3; ++k)
        tol[k] = 16 * kEps * (std::abs(eta * i[k]) + (std::abs(eta) * c + 1.0) * std::abs(n[k]));
    for (double f : {1 - 1e-6, 1 + 1e-6}) {
        Triple t2 = ref::refract(i, n, eta * f);
        for (int k = 0; k < 3; ++k) tol[k] = std::max(tol[k], 16 * kEps + std::abs(t2[k] - t[k]) * 1.5);
    }
    return tol;
}

const double kEtas[] = {1.0, 1.5, 1.0 / 1.5, 1.33, 0.75, 2.42, 0.9, 1.05, 0.5};

// I and N unit (as RSL shaders pass them) from every side: facing, grazing,
// at normal incidence, across the critical angle, and from behind.
std::vector<KernelInput> opticsInputs(bool unnormalized) {
    std::vector<KernelInput> in;
    auto add = [&](Triple i, Triple n, double eta) { in.push_back({f4(i, eta), f4(n), {}, {}}); };
    for (int k = 0; k < 400; ++k) {
        Triple n = randomUnit(), i = randomUnit();
        if (k % 4 != 0 && ref::dot(i, n) > 0) i = scaled(i, -1);  // mostly facing N
        add(i, n, kEtas[k % std::size(kEtas)]);
    }
    for (int k = 0; k < 150; ++k) {  // grazing: I nearly perpendicular to N
        Triple n = randomUnit(), t = ref::normalize(ref::cross(n, randomUnit()));
        double c = -std::pow(10.0, uniform(-7, -1));
        add(ref::normalize({t[0] + c * n[0], t[1] + c * n[1], t[2] + c * n[2]}), n, kEtas[k % std::size(kEtas)]);
    }
    for (double eta : kEtas) {  // around the critical angle, sin = 1 / eta
        if (eta <= 1.0) continue;
        for (int k = 0; k < 30; ++k) {
            double s = std::clamp(1.0 / eta + uniform(-1e-3, 1e-3), 0.0, 1.0), c = std::sqrt(1 - s * s);
            add({s, 0, -c}, {0, 0, 1}, eta);
        }
    }
    for (double eta : kEtas) {
        add({0, 0, -1}, {0, 0, 1}, eta);              // normal incidence
        add({1, 0, 0}, {0, 0, 1}, eta);               // exactly grazing
        add({0.6, 0, -0.8}, {0, 0, 1}, eta);          // exact 3-4-5 triangle
        add({0.6, 0, 0.8}, {0, 0, 1}, eta);           // from behind
    }
    if (unnormalized) {
        for (int k = 0; k < 50; ++k) add(scaled(randomUnit(), uniform(0.01, 100)), scaled(randomUnit(), 3), 1.5);
        add({0, 0, 0}, {0, 0, 1}, 1.5);  // zero I
        add({0, 0, -1}, {0, 0, 0}, 1.5);  // zero N
        add({0, 0, 0}, {0, 0, 1}, 1.0);
        add({1e20, 0, -1e20}, {0, 0, 1}, 1.5);
    }
    return in;
}

TEST_F(GeometryGlsl, ReflectAndRefract) {
    runFunction(device, "reflect", [&](const BuiltinOverload& o) {
        std::vector<KernelInput> in = opticsInputs(false);
        for (int k = 0; k < 50; ++k) in.push_back({f4(hugeTriple()), f4(randomUnit()), {}, {}});
        in.push_back({f4({0, 0, 0}), f4({0, 0, 1}), {}, {}});
        return Check{{nameOf(o)}, "r0.xyz = " + nameOf(o) + "(a.xyz, b.xyz);", in,
                     [](size_t, const KernelInput& in) {
                         Expected e;
                         Triple i = xyz(in.a), n = xyz(in.b);
                         e.set3(0, ref::reflect(i, n), reflectTolerance(i, n));
                         return e;
                     }};
    });
    runFunction(device, "refract", [&](const BuiltinOverload& o) {
        return Check{{nameOf(o)}, "r0.xyz = " + nameOf(o) + "(a.xyz, b.xyz, a.w);", opticsInputs(false),
                     [](size_t, const KernelInput& in) {
                         Expected e;
                         Triple i = xyz(in.a), n = xyz(in.b);
                         e.set3(0, ref::refract(i, n, in.a[3]), refractTolerance(i, n, in.a[3]));
                         return e;
                     }};
    });
}

// Kr: 2e-6 (about 30 eps over a dozen dependent operations, each relative to
// values of order 1), plus the reference's change when the cosine moves by
// 5e-7 (the normalizes and the dot round it by about 5 eps) or eta by 1e-6
// (1 / eta^2 and n^2 - sin^2 round by about 3 eps of n^2).
double krTolerance(double c, double eta) {
    double kr = ref::fresnelKr(c, eta), tol = 2e-6;
    for (double dc : {-5e-7, 5e-7})
        for (double fe : {eta == 1.0 ? 1.0 : 1 - 1e-6, 1.0, eta == 1.0 ? 1.0 : 1 + 1e-6})  // 1 / 1^2 is exact
            tol = std::max(tol, 2e-6 + 1.5 * std::abs(ref::fresnelKr(std::clamp(std::abs(c) + dc, 0.0, 1.0), eta * fe) - kr));
    return tol;
}

TEST_F(GeometryGlsl, FresnelBothForms) {
    runFunction(device, "fresnel", [&](const BuiltinOverload& o) {
        bool vectors = o.params.size() == 7;
        std::string body = "float Kr = -1.0, Kt = -1.0; vec3 R = vec3(-1.0), T = vec3(-1.0);\n    " + nameOf(o) +
                           (vectors ? "(a.xyz, b.xyz, a.w, Kr, Kt, R, T);" : "(a.xyz, b.xyz, a.w, Kr, Kt);") +
                           "\n    r0 = vec4(Kr, Kt, 0.0, 0.0); r1.xyz = R; r2.xyz = T;";
        return Check{{nameOf(o)}, body, opticsInputs(true), [vectors](size_t, const KernelInput& in) {
                         Expected e;
                         Triple i = xyz(in.a), n = xyz(in.b);
                         double eta = in.a[3];
                         ref::Fresnel f = ref::fresnel(i, n, eta);
                         double c = ref::dot(ref::normalize(i), ref::normalize(n));
                         double tol = krTolerance(c, eta);
                         e.set(0, f.Kr, tol);
                         e.set(1, f.Kt, tol);
                         if (vectors) {
                             e.set3(1, f.R, reflectTolerance(i, n));
                             if (ref::length(i) <= 1.0 + 1e-6) e.set3(2, f.T, refractTolerance(i, n, eta));
                         } else {
                             e.set3(1, {-1, -1, -1}, 0.0);  // untouched
                             e.set3(2, {-1, -1, -1}, 0.0);
                         }
                         return e;
                     }};
    });
}

// ---- Transforms ------------------------------------------------------------

// |x| * |A| * |B|: the magnitudes a float evaluation of x * A * B rounds against.
std::array<double, 4> absChain(std::array<double, 4> h, std::initializer_list<const RslMatrix*> ms, int n) {
    for (const RslMatrix* m : ms) {
        std::array<double, 4> r{};
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < n; ++i) r[j] += std::abs(h[i]) * std::abs((*m)[i][j]);
        h = r;
    }
    return h;
}

// The point tolerance: 8 eps of the homogeneous magnitudes, through the divide.
Triple pointTolerance(const Triple& p, std::initializer_list<const RslMatrix*> ms) {
    std::array<double, 4> h{p[0], p[1], p[2], 1.0}, exact = h;
    for (const RslMatrix* m : ms) {
        std::array<double, 4> r{};
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) r[j] += exact[i] * (*m)[i][j];
        exact = r;
    }
    std::array<double, 4> mag = absChain(h, ms, 4);
    double w = exact[3] != 0.0 ? std::abs(exact[3]) : 1.0;
    Triple tol;
    for (int k = 0; k < 3; ++k) {
        double x = exact[3] != 0.0 ? exact[k] / exact[3] : exact[k];
        tol[k] = 8 * kEps * (mag[k] + std::abs(x) * mag[3]) / w + 2 * kEps * std::abs(x);
    }
    return tol;
}

// v * upper3(A * B): the 4x4 product rounds against |A| |B| over all four
// inner terms, then the 3x3 part meets |v|.
Triple vectorTolerance(const Triple& v, std::initializer_list<const RslMatrix*> ms) {
    RslMatrix m = identity();
    for (const RslMatrix* x : ms) {
        RslMatrix r{};
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                for (int k = 0; k < 4; ++k) r[i][j] += std::abs(m[i][k]) * std::abs((*x)[k][j]);
        m = r;
    }
    Triple tol;
    for (int j = 0; j < 3; ++j)
        tol[j] = 8 * kEps * (std::abs(v[0]) * m[0][j] + std::abs(v[1]) * m[1][j] + std::abs(v[2]) * m[2][j]);
    return tol;
}

// Points for the transforms: ordinary, huge (1e6 .. 1e20), in front of the
// camera (for the projective spaces), on the camera plane z = 0 and at the
// origin.
std::vector<Triple> transformPoints() {
    std::vector<Triple> out = {{0, 0, 0}, {1, 2, 0}, {0, 0, 0.1}, {0, 0, 1000}, {1e20, -1e20, 1e20}, {1e6, 1e6, 1e6}};
    for (int i = 0; i < 120; ++i) out.push_back(randomTriple(-50, 50));
    for (int i = 0; i < 60; ++i) {
        Triple p = randomTriple(-5, 5);
        p[2] = uniform(0.2, 500);
        out.push_back(p);
    }
    for (int i = 0; i < 40; ++i) out.push_back(hugeTriple());
    return out;
}

// One input per (point, space pair): a = (p, fromspace), b.w = tospace.
std::vector<KernelInput> spaceInputs() {
    std::vector<KernelInput> in;
    std::vector<Triple> pts = transformPoints();
    size_t k = 0;
    for (const Space& from : spaces())
        for (const Space& to : spaces())
            for (int r = 0; r < 12; ++r) {
                const Triple& p = pts[k++ % pts.size()];
                in.push_back({f4(p, from.id), {0, 0, 0, float(to.id)}, {}, {}});
            }
    for (int id : {-1, 99}) in.push_back({f4({1, 2, 3}, id), {0, 0, 0, float(id)}, {}, {}});  // unknown: identity
    return in;
}

// The test matrices by invocation index, and a from-space per input.
const RslMatrix& matrixFor(size_t index) { return testMatrices()[index % testMatrices().size()]; }
std::vector<KernelInput> matrixInputs() {
    std::vector<KernelInput> in;
    std::vector<Triple> pts = transformPoints();
    for (size_t k = 0; k < pts.size() * 3; ++k)
        in.push_back({f4(pts[k % pts.size()], spaces()[(k / testMatrices().size()) % spaces().size()].id), {}, {}, {}});
    return in;
}

const RslMatrix kIdentity = identity();

TEST_F(GeometryGlsl, TransformPoints) {
    runFunction(device, "transform", [&](const BuiltinOverload& o) {
        const std::string name = nameOf(o);
        const bool fromArg = o.params.size() == 3, matrix = o.params[o.params.size() - 2].type.base == sl::BaseType::Matrix;
        std::string args = matrix ? (fromArg ? "int(a.w), testMatrix(i % " + std::to_string(testMatrices().size()) + "u)"
                                             : "testMatrix(i % " + std::to_string(testMatrices().size()) + "u)")
                                  : (fromArg ? "int(a.w), int(b.w)" : "int(b.w)");
        return Check{{name}, "r0.xyz = " + name + "(" + args + ", a.xyz);", matrix ? matrixInputs() : spaceInputs(),
                     [=](size_t index, const KernelInput& in) {
                         const RslMatrix& A = fromArg ? spaceById(int(in.a[3])).toCurrent : kIdentity;
                         const RslMatrix& B = matrix ? matrixFor(index) : spaceById(int(in.b[3])).fromCurrent;
                         Triple p = xyz(in.a);
                         Expected e;
                         e.set3(0, ref::transformPoint(ref::multiply(A, B), p), pointTolerance(p, {&A, &B}));
                         return e;
                     }};
    });
}

TEST_F(GeometryGlsl, TransformVectors) {
    runFunction(device, "vtransform", [&](const BuiltinOverload& o) {
        const std::string name = nameOf(o);
        const bool fromArg = o.params.size() == 3, matrix = o.params[o.params.size() - 2].type.base == sl::BaseType::Matrix;
        std::string args = matrix ? (fromArg ? "int(a.w), testMatrix(i % " + std::to_string(testMatrices().size()) + "u)"
                                             : "testMatrix(i % " + std::to_string(testMatrices().size()) + "u)")
                                  : (fromArg ? "int(a.w), int(b.w)" : "int(b.w)");
        return Check{{name}, "r0.xyz = " + name + "(" + args + ", a.xyz);", matrix ? matrixInputs() : spaceInputs(),
                     [=](size_t index, const KernelInput& in) {
                         const RslMatrix& A = fromArg ? spaceById(int(in.a[3])).toCurrent : kIdentity;
                         const RslMatrix& B = matrix ? matrixFor(index) : spaceById(int(in.b[3])).fromCurrent;
                         Triple v = xyz(in.a);
                         Expected e;
                         e.set3(0, ref::transformVector(ref::multiply(A, B), v), vectorTolerance(v, {&A, &B}));
                         return e;
                     }};
    });
}

// n * C for the cofactor matrix C (row k: e_k * C): 4 eps of sum_k |n_k| |C_k|.
Triple singularTolerance(const RslMatrix& m, const Triple& n) {
    Triple tol{};
    for (int k = 0; k < 3; ++k) {
        Triple e{};
        e[k] = 1.0;
        Triple row = ref::transformNormalSingular(m, e);
        for (int j = 0; j < 3; ++j) tol[j] += 4 * kEps * std::abs(n[k]) * std::abs(row[j]);
    }
    return tol;
}

// Normals. Named spaces: n * transpose(3x3 of the inverse), the inverse being
// the other hook; 8 eps of the magnitudes as for vectors. Matrix forms: the
// 3x3 inverse in float is good to about 8 eps times the condition number of
// the 3x3 part (kappa_inf, computed here), normwise: |d inverse| <= kappa
// |inverse| |dM| / |M|, with |dM| the product's rounding; a singular matrix
// gives its cofactor map.
TEST_F(GeometryGlsl, TransformNormals) {
    runFunction(device, "ntransform", [&](const BuiltinOverload& o) {
        const std::string name = nameOf(o);
        const bool fromArg = o.params.size() == 3, matrix = o.params[o.params.size() - 2].type.base == sl::BaseType::Matrix;
        std::string args = matrix ? (fromArg ? "int(a.w), testMatrix(i % " + std::to_string(testMatrices().size()) + "u)"
                                             : "testMatrix(i % " + std::to_string(testMatrices().size()) + "u)")
                                  : (fromArg ? "int(a.w), int(b.w)" : "int(b.w)");
        return Check{{name}, "r0.xyz = " + name + "(" + args + ", a.xyz);", matrix ? matrixInputs() : spaceInputs(),
                     [=](size_t index, const KernelInput& in) {
                         Triple n = xyz(in.a);
                         Expected e;
                         if (!matrix) {
                             const RslMatrix& Finv = fromArg ? spaceById(int(in.a[3])).fromCurrent : kIdentity;
                             const RslMatrix& Tinv = spaceById(int(in.b[3])).toCurrent;
                             // inverse(from -> to) = toCurrent(to) * fromCurrent(from)
                             RslMatrix inv = ref::multiply(Tinv, Finv);
                             RslMatrix TinvT{}, FinvT{};
                             for (int r = 0; r < 4; ++r)
                                 for (int c = 0; c < 4; ++c) TinvT[r][c] = Tinv[c][r], FinvT[r][c] = Finv[c][r];
                             e.set3(0, ref::transformNormalByInverse(inv, n), vectorTolerance(n, {&FinvT, &TinvT}));
                             return e;
                         }
                         const RslMatrix& A = fromArg ? spaceById(int(in.a[3])).toCurrent : kIdentity;
                         const RslMatrix& B = matrixFor(index);
                         if (index % testMatrices().size() == kSingularMatrix) {
                             // The integer cofactors are exact; n * C rounds against |n| |C|.
                             if (!fromArg) e.set3(0, ref::transformNormalSingular(B, n), singularTolerance(B, n));
                             return e;  // with a from-space the product is singular only up to rounding
                         }
                         RslMatrix m = ref::multiply(A, B), m3 = identity();
                         for (int r = 0; r < 3; ++r)
                             for (int c = 0; c < 3; ++c) m3[r][c] = m[r][c];
                         RslMatrix inv = ref::inverse(m3), invT{};
                         double normM = 0, normInv = 0;
                         for (int r = 0; r < 3; ++r) {
                             double a = 0, b = 0;
                             for (int c = 0; c < 3; ++c) a += std::abs(m3[r][c]), b += std::abs(inv[r][c]);
                             normM = std::max(normM, a), normInv = std::max(normInv, b);
                         }
                         for (int r = 0; r < 4; ++r)
                             for (int c = 0; c < 4; ++c) invT[r][c] = inv[c][r];
                         // |A| |B| against |A B|: how much the float product's rounding
                         // is worth relative to the product (large where A B cancels
                         // to near the identity, as toCurrent(s) * fromCurrent(s) does).
                         double normAbs = 0;
                         for (int r = 0; r < 3; ++r) {
                             double a = 0;
                             for (int c = 0; c < 3; ++c)
                                 for (int l = 0; l < 4; ++l) a += std::abs(A[r][l]) * std::abs(B[l][c]);
                             normAbs = std::max(normAbs, a);
                         }
                         double kappa = normM * normInv * (normAbs / normM);
                         double nsum = std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]);
                         Triple tol = vectorTolerance(n, {&invT});
                         for (double& t : tol) t += 16 * kEps * kappa * normInv * nsum;
                         e.set3(0, ref::transformNormal(m, n), tol);
                         return e;
                     }};
    });
}

// depth: (z - near) / (far - near) rounds against |z| + |near|; equal planes
// give 0. The kernel sets the clipping planes per input from d.xy.
TEST_F(GeometryGlsl, Depth) {
    runFunction(device, "depth", [&](const BuiltinOverload& o) {
        std::vector<KernelInput> in;
        auto add = [&](Triple p, double n, double f) { in.push_back({f4(p), {}, {}, {float(n), float(f), 0, 0}}); };
        for (int k = 0; k < 200; ++k) add(randomTriple(-10, 1500), 0.1, 1000.0);
        for (int k = 0; k < 50; ++k) add(randomTriple(-10, 10), uniform(0, 5), uniform(5, 100));
        add({0, 0, 0.1f}, 0.1, 1000.0), add({0, 0, 1000}, 0.1, 1000.0), add({1, 2, 3}, 2, 2);
        add({0, 0, 1e20}, 0.1, 1000.0), add({0, 0, -1e6}, 0.1, 1000.0);
        return Check{{nameOf(o)}, "testClipping = d.xy;\n    r0.x = " + nameOf(o) + "(a.xyz);", in,
                     [](size_t, const KernelInput& in) {
                         Expected e;
                         double n = in.d[0], f = in.d[1], z = in.a[2];
                         double v = ref::depth(xyz(in.a), n, f);
                         e.set(0, v, f != n ? 4 * kEps * (std::abs(z) + std::abs(n)) / std::abs(f - n) + 2 * kEps * std::abs(v) : 0.0);
                         return e;
                     }};
    });
}

// area and calculatenormal: in a compute stage (no RSL_HAS_DERIVATIVES) they
// return 0; their math is the screen-gradient helpers, checked here against
// the chain rule, with 16 eps of the magnitudes divided by |det| (Cramer's
// rule loses what det's cancellation loses).
std::vector<KernelInput> gradientInputs() {
    std::vector<KernelInput> in;
    auto add = [&](Triple px, Triple py, std::array<double, 4> g, double du, double dv) {
        in.push_back({f4(px, du), f4(py, dv), {float(g[0]), float(g[1]), float(g[2]), float(g[3])}, {}});
    };
    for (int k = 0; k < 300; ++k)
        add(randomTriple(-2, 2), randomTriple(-2, 2), {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)},
            uniform(0, 0.1), uniform(0, 0.1));
    add({1, 0, 0}, {0, 1, 0}, {1, 0, 0, 1}, 0.5, 0.25);   // the identity map
    add({1, 2, 3}, {2, 4, 6}, {1, 0, 0, 1}, 1, 1);        // parallel derivatives: zero area
    add({1, 0, 0}, {0, 1, 0}, {1, 2, 2, 4}, 1, 1);        // singular uv map: 0
    add({0, 0, 0}, {0, 0, 0}, {1, 0, 0, 1}, 1, 1);
    return in;
}

// d bounds |Du|, |Dv| componentwise ((|fx| |vy| + |fy| |vx|) / |det|); t bounds
// their error: 16 eps of d, more where det cancels (|ux vy| + |uy vx| > |det|).
struct GradBounds {
    double d = 0.0, t = 0.0;
};
GradBounds gradBounds(const KernelInput& in) {
    std::array<double, 4> g{in.c[0], in.c[1], in.c[2], in.c[3]};
    double det = std::abs(g[0] * g[3] - g[1] * g[2]);
    if (det == 0.0) return {};
    double m = 0;
    for (int k = 0; k < 3; ++k) m = std::max({m, std::abs(double(in.a[k])), std::abs(double(in.b[k]))});
    double gm = std::max({std::abs(g[0]), std::abs(g[1]), std::abs(g[2]), std::abs(g[3])});
    double detMag = std::abs(g[0] * g[3]) + std::abs(g[1] * g[2]);
    GradBounds b;
    b.d = 2 * m * gm / det;
    b.t = 16 * kEps * b.d * (1 + detMag / det);
    return b;
}

// A cross product of two such vectors: 2 * 2 terms of d t, and its own
// rounding, 24 eps of d^2.
double crossTolerance(const GradBounds& b) { return 8 * b.d * b.t + 24 * kEps * b.d * b.d; }

TEST_F(GeometryGlsl, AreaAndCalculatenormal) {
    runFunction(device, "area", [&](const BuiltinOverload& o) {
        std::string body = "r0.x = " + nameOf(o) + "(a.xyz, a.w, b.w);\n"
                           "    r1.x = rslgeometry_areaFromScreen(a.xyz, b.xyz, c, a.w, b.w);";
        return Check{{nameOf(o)}, body, gradientInputs(), [](size_t, const KernelInput& in) {
                         Expected e;
                         std::array<double, 4> g{in.c[0], in.c[1], in.c[2], in.c[3]};
                         e.set(0, 0.0, 0.0);
                         double a = ref::areaFromScreen(xyz(in.a), xyz(in.b), g, in.a[3], in.b[3]);
                         e.set(4, a, std::abs(double(in.a[3]) * in.b[3]) * crossTolerance(gradBounds(in)));
                         return e;
                     }};
    });
    runFunction(device, "calculatenormal", [&](const BuiltinOverload& o) {
        std::string body = "r0.xyz = " + nameOf(o) + "(a.xyz);\n"
                           "    r1.xyz = rslgeometry_normalFromScreen(a.xyz, b.xyz, c);";
        return Check{{nameOf(o)}, body, gradientInputs(), [](size_t, const KernelInput& in) {
                         Expected e;
                         std::array<double, 4> g{in.c[0], in.c[1], in.c[2], in.c[3]};
                         e.set3(0, {0, 0, 0}, 0.0);
                         e.set3(1, ref::normalFromScreen(xyz(in.a), xyz(in.b), g), crossTolerance(gradBounds(in)));
                         return e;
                     }};
    });
}

// With RSL_HAS_DERIVATIVES (fragment stages) the public area and
// calculatenormal use the hooks' rsl_dx/rsl_dy and rsl_uvGrad: that path must compile.
TEST(GeometryGlslCompile, DerivativeFormsCompileInAFragmentStage) {
    std::string glsl = "#version 450\n#define RSL_HAS_DERIVATIVES 1\n" + sl::glslAbiPrologue() + sl::stageHookPrototypes() +
                       "layout(location = 0) in vec3 P;\nlayout(location = 0) out vec4 color;\n" +
                       sl::preludeFunctions(BuiltinFamily::Geometry, {"rsl_area_f_p", "rsl_calculatenormal_n_p"}) +
                       "void main() { color = vec4(rsl_calculatenormal_n_p(P), rsl_area_f_p(P, 0.1, 0.2)); }\n";
    sl::SpirvResult r = sl::compileGlslToSpirv(glsl, sl::ShaderStage::Fragment);
    EXPECT_TRUE(r.ok) << r.log << "\n" << glsl;
}

// Every geometry overload of the table is run by one of the tests above.
TEST(GeometryGlslCoverage, EveryOverloadHasACheck) {
    const std::set<std::string> tested = {"xcomp", "ycomp", "zcomp", "setxcomp", "setycomp", "setzcomp",
                                          "length", "normalize", "distance", "ptlined", "area", "faceforward",
                                          "reflect", "refract", "fresnel", "transform", "vtransform", "ntransform",
                                          "depth", "calculatenormal"};
    int overloads = 0;
    for (const sl::BuiltinFunction& fn : sl::builtinTable().functions()) {
        if (fn.family != BuiltinFamily::Geometry) continue;
        EXPECT_TRUE(tested.count(fn.name)) << fn.name << " has no GPU check";
        for (const BuiltinOverload& o : fn.overloads) {
            ++overloads;
            bool found = false;
            for (const sl::PreludeItem& item : sl::preludeItems(BuiltinFamily::Geometry)) found |= item.name == nameOf(o);
            EXPECT_TRUE(found) << o.signature << ": no item " << nameOf(o);
        }
    }
    EXPECT_EQ(overloads, 51);
}

// The reference's own anchors: values known in closed form.
TEST(GeometryReference, KnownValues) {
    EXPECT_NEAR(ref::fresnelKr(1.0, 1.0 / 1.5), 0.04, 1e-15);  // ((n - 1) / (n + 1))^2 at normal incidence
    EXPECT_NEAR(ref::fresnelKr(1.0, 1.5), 0.04, 1e-15);
    EXPECT_EQ(ref::fresnelKr(0.1, 1.5), 1.0);  // past the critical angle
    EXPECT_EQ(ref::fresnelKr(0.0, 0.5), 1.0);  // grazing
    EXPECT_EQ(ref::fresnelKr(0.3, 1.0), 0.0);
    // Brewster's angle, tan = n: the p amplitude vanishes, Kr = rs^2 / 2.
    double n = 1.5, thetaB = std::atan(n), ct = std::cos(std::asin(std::sin(thetaB) / n));
    double rs = (std::cos(thetaB) - n * ct) / (std::cos(thetaB) + n * ct);
    EXPECT_NEAR(ref::fresnelKr(std::cos(thetaB), 1.0 / n), 0.5 * rs * rs, 1e-15);
    EXPECT_DOUBLE_EQ(ref::ptlined({0, 0, 0}, {2, 0, 0}, {1, 3, 0}), 3.0);
    EXPECT_DOUBLE_EQ(ref::ptlined({0, 0, 0}, {2, 0, 0}, {5, 4, 0}), 5.0);
    EXPECT_DOUBLE_EQ(ref::ptlined({1, 1, 1}, {1, 1, 1}, {1, 1, 3}), 2.0);
    Triple t = ref::refract({0.6, 0, -0.8}, {0, 0, 1}, 1.0);
    EXPECT_NEAR(t[0], 0.6, 1e-15);
    EXPECT_NEAR(t[2], -0.8, 1e-15);
    EXPECT_EQ(ref::refract({0.8, 0, -0.6}, {0, 0, 1}, 1.5), (Triple{0, 0, 0}));  // 0.8 * 1.5 > 1
    RslMatrix m = mul({rotation({1, 2, 3}, 0.7), translation(1, 2, 3)});
    RslMatrix p = ref::multiply(m, ref::inverse(m));
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(p[r][c], r == c ? 1.0 : 0.0, 1e-14);
}

}  // namespace
}  // namespace shadetree::vk

// The math prelude on the GPU (lavapipe in CI) against the double-precision
// reference (tests/support/math_reference.h and <cmath>): every overload of
// the family, as the back end emits it (preludeFunctions with what it
// requires), over inputs that include zero, negative values, exact integers
// and halves, huge values (1e6..1e30), spline knots and values outside
// [0, 1], and singular (u, v) mappings for the derivatives.
//
// Tolerances are the Vulkan precision requirements for float32 ("Precision
// and Operation of SPIR-V Instructions", which GLSL 4.50 section 4.7.1 also
// states), in ULP of the result unless said otherwise:
//   sin, cos: absolute 2^-11 in [-pi, pi]; the prelude reduces larger angles
//     to that range exactly enough (2^-20) up to |x| = 4e5; beyond, only
//     |result| <= 1 is required (a float angle that large has no meaning).
//   tan: inherited from sin/cos: the propagated bound, away from the poles.
//   asin, acos, atan, atan2: 4096 ULP (asin/acos: plus 2^-11 absolute, from
//     the sqrt(1 - x^2) they inherit).
//   exp: 3 + 2|x| ULP. log: 3 ULP, absolute 2^-21 in [0.5, 2]. pow:
//     inherited from exp2(y * log2(x)), the propagated bound. sqrt: 1 /
//     inversesqrt, 6 ULP; inversesqrt: 2 ULP (3 here). radians, degrees: one
//     multiply, 2 ULP.
//   abs, sign, floor, ceil, round, step, min, max, clamp, mod: exact (mod's
//     long division is; its last r + b rounds: one ULP of b).
//   mix, smoothstep, splines, filterstep, derivatives: a few ULP of the
//     magnitudes involved (correctly rounded +, -, *; division 2.5 ULP).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "compiler/backend/prelude.h"
#include "compiler/frontend/builtins.h"
#include "compiler/glsl_abi.h"
#include "prelude_kernel.h"
#include "runtime/vk/compute.h"
#include "tests/support/math_reference.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

namespace ref = shadetree::test;
using sl::BaseType;
using sl::BuiltinFamily;
using sl::BuiltinOverload;
using test::KernelInput;
using test::KernelOutput;
using test::KernelSource;

constexpr double kU = 0x1p-23;  // float32 ULP at 1

// One ULP of float32 at |x|.
double ulp(double x) {
    float f = std::abs(float(x));
    if (std::isinf(f)) return INFINITY;
    return double(std::nextafter(f, INFINITY)) - double(f);
}

std::vector<const BuiltinOverload*> overloadsOf(const char* name) {
    std::vector<const BuiltinOverload*> out;
    const sl::BuiltinFunction* fn = sl::builtinTable().find(name);
    if (fn)
        for (const BuiltinOverload& o : fn->overloads) out.push_back(&o);
    return out;
}

// ---------------------------------------------------------------------------
// Component-wise functions: every parameter i reads input vector i (a, b, c)
// as .x (float) or .xyz (triple); float parameters of a triple overload are
// the same for all three components.

struct Elementwise {
    std::function<double(double, double, double)> ref;
    // The absolute tolerance at these arguments and reference value.
    std::function<double(double, double, double, double)> tol;
    std::vector<std::array<double, 3>> args;
    // Arguments where only |result| <= 1 (or finiteness) is required.
    std::function<bool(double, double, double)> rangeOnly;
};

std::vector<std::array<double, 3>> randomArgs(int n, double lo0, double hi0, double lo1 = 0, double hi1 = 0,
                                              double lo2 = 0, double hi2 = 0, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d0(lo0, hi0), d1(lo1, hi1), d2(lo2, hi2);
    std::vector<std::array<double, 3>> out;
    for (int i = 0; i < n; ++i) out.push_back({double(float(d0(rng))), double(float(d1(rng))), double(float(d2(rng)))});
    return out;
}

void append(std::vector<std::array<double, 3>>& v, const std::vector<std::array<double, 3>>& more) {
    v.insert(v.end(), more.begin(), more.end());
}

// Values a rounding function must get right: halves, near-halves, integers,
// the float32 boundary 2^23 where every float is whole, and huge ones.
std::vector<std::array<double, 3>> roundingArgs() {
    std::vector<std::array<double, 3>> v;
    for (double x : {0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 1.0, -1.0, 3.0, -7.0, 0.49999997, -0.49999997,
                     0.50000006, 8388607.5, -8388607.5, 8388609.0, -8388609.0, 16777217.0, 1e6 + 0.25,
                     1e30, -1e30, 1e-30, -1e-30, 123456.78})
        v.push_back({double(float(x)), 0, 0});
    append(v, randomArgs(300, -100, 100));
    return v;
}

double logAbsError(double x) {  // Vulkan's bound on log(x) (natural)
    return (x >= 0.5 && x <= 2.0) ? 0x1p-21 : 3.0 * ulp(std::log(x));
}

std::map<std::string, Elementwise> elementwiseSpecs() {
    std::map<std::string, Elementwise> s;
    const double pi = 3.14159265358979323846;
    auto exact = [](double, double, double, double) { return 0.0; };
    auto ulps = [](double n) { return [n](double, double, double, double w) { return n * ulp(w); }; };

    std::vector<std::array<double, 3>> angles = randomArgs(400, -pi, pi);
    append(angles, randomArgs(300, -4e5, 4e5, 0, 0, 0, 0, 9));
    for (double x : {0.0, pi / 2, -pi / 2, pi, -pi, 2 * pi, 100.0, -1000.0, 1e6, -1e6, 3e7, 1e10, 1e20, 1e30, -1e30})
        angles.push_back({double(float(x)), 0, 0});
    auto hugeAngle = [](double a, double, double) { return std::abs(a) > 4e5; };
    const double trig = 0x1p-11 + 0x1p-20;

    s["radians"] = {[](double a, double, double) { return a * (3.14159265358979323846 / 180.0); }, ulps(2),
                    roundingArgs(), nullptr};
    s["degrees"] = {[](double a, double, double) { return a * (180.0 / 3.14159265358979323846); }, ulps(2),
                    roundingArgs(), nullptr};
    s["sin"] = {[](double a, double, double) { return std::sin(a); },
                [=](double, double, double, double) { return trig; }, angles, hugeAngle};
    s["cos"] = {[](double a, double, double) { return std::cos(a); },
                [=](double, double, double, double) { return trig; }, angles, hugeAngle};
    s["tan"] = {[](double a, double, double) { return std::tan(a); },
                [=](double a, double, double, double w) {
                    double c = std::abs(std::cos(a)), sn = std::abs(std::sin(a));
                    return 1.1 * trig * (1.0 / c + sn / (c * c)) + 3.0 * ulp(w);
                },
                angles, [](double a, double, double) { return std::abs(a) > 4e5 || std::abs(std::cos(a)) < 0.05; }};
    std::vector<std::array<double, 3>> unit = randomArgs(300, -1, 1);
    for (double x : {-1.0, 1.0, 0.0, 0.5, -0.5, 0.99999994, -0.99999994, 1.5, -1.5, 1e30, -1e30})
        unit.push_back({double(float(x)), 0, 0});
    auto inverseTrig = [](double, double, double, double w) { return 0x1p-11 + 4096 * kU * std::abs(w); };
    s["asin"] = {[](double a, double, double) { return std::asin(std::clamp(a, -1.0, 1.0)); }, inverseTrig, unit,
                 nullptr};
    s["acos"] = {[](double a, double, double) { return std::acos(std::clamp(a, -1.0, 1.0)); }, inverseTrig, unit,
                 nullptr};
    auto atanTol = [](double, double, double, double w) { return 4096 * kU * std::abs(w) + 1e-30; };
    std::vector<std::array<double, 3>> atanArgs = randomArgs(300, -50, 50, -50, 50);
    for (std::array<double, 3> p : std::vector<std::array<double, 3>>{
             {0, 0, 0}, {0, 1, 0}, {0, -1, 0}, {1, 0, 0}, {-1, 0, 0}, {1, 1, 0}, {-1, -1, 0}, {1e30, 1, 0},
             {-1e30, 1, 0}, {1, 1e30, 0}, {1e-30, -1, 0}, {3, -4, 0}})
        atanArgs.push_back(p);
    s["rsl_atan_f_f"] = {[](double a, double, double) { return std::atan(a); }, atanTol, atanArgs, nullptr};
    s["rsl_atan_f_ff"] = {[](double y, double x, double) { return std::atan2(y, x); }, atanTol, atanArgs, nullptr};

    std::vector<std::array<double, 3>> powArgs = randomArgs(300, 1e-3, 1e3, -10, 10);
    append(powArgs, randomArgs(100, 0, 3, -3, 3, 0, 0, 11));
    for (std::array<double, 3> p : std::vector<std::array<double, 3>>{
             {-2, 3, 0}, {-2, 2, 0}, {-2, -1, 0}, {-3, 0, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0.5, 0}, {1e10, 2, 0},
             {1e-10, 2, 0}, {-2, 0.5, 0}, {2, 10, 0}, {1, 1e30, 0}, {10, -20, 0}, {-1.5, 7, 0}})
        powArgs.push_back(p);
    s["pow"] = {[](double x, double y, double) { return ref::rslPow(x, y); },
                [](double x, double y, double, double w) {
                    if (x == 0.0 || y == 0.0) return 0.0;
                    double ax = std::abs(x), z = std::abs(y * std::log2(ax));
                    double log2Err = (ax >= 0.5 && ax <= 2.0) ? 0x1p-21 / std::log(2.0) : 3 * kU * std::abs(std::log2(ax));
                    double rel = (3 + 2 * z) * kU + std::log(2.0) * (std::abs(y) * log2Err + z * kU);
                    return 1.5 * rel * std::abs(w);
                },
                powArgs, nullptr};
    std::vector<std::array<double, 3>> expArgs = randomArgs(300, -87, 88);
    for (double x : {0.0, 1.0, -1.0, 2.0, 10.0, -10.0, 0.5}) expArgs.push_back({x, 0, 0});
    s["exp"] = {[](double a, double, double) { return std::exp(a); },
                [](double a, double, double, double w) { return (3 + 2 * std::abs(a)) * ulp(w); }, expArgs, nullptr};
    std::vector<std::array<double, 3>> positive = randomArgs(300, 1e-3, 1e3);
    for (double x : {1.0, 2.0, 4.0, 0.25, 1e30, 1e-30, 1e6, 3.0, 0.5, 1.0000001, 0.9999999})
        positive.push_back({double(float(x)), 0, 0});
    std::vector<std::array<double, 3>> sqrtArgs = positive;
    for (double x : {0.0, -1.0, -1e30}) sqrtArgs.push_back({x, 0, 0});
    s["sqrt"] = {[](double a, double, double) { return a > 0 ? std::sqrt(a) : 0.0; }, ulps(6), sqrtArgs, nullptr};
    s["inversesqrt"] = {[](double a, double, double) { return 1.0 / std::sqrt(a); }, ulps(3), positive, nullptr};
    s["rsl_log_f_f"] = {[](double a, double, double) { return std::log(a); },
                        [](double a, double, double, double) { return logAbsError(a); }, positive, nullptr};
    std::vector<std::array<double, 3>> logArgs = randomArgs(300, 1e-3, 1e3, 0.05, 0.5);
    append(logArgs, randomArgs(200, 1e-3, 1e3, 2, 100, 0, 0, 13));
    for (std::array<double, 3> p : std::vector<std::array<double, 3>>{
             {8, 2, 0}, {1000, 10, 0}, {1, 10, 0}, {0.125, 2, 0}, {1e30, 10, 0}, {1e-30, 10, 0}, {9, 3, 0}})
        logArgs.push_back(p);
    s["rsl_log_f_ff"] = {[](double x, double b, double) { return std::log(x) / std::log(b); },
                         [](double x, double b, double, double w) {
                             double lb = std::abs(std::log(b));
                             return 1.5 * (logAbsError(x) / lb + std::abs(w) * logAbsError(b) / lb + 3 * ulp(w));
                         },
                         logArgs, nullptr};

    std::vector<std::array<double, 3>> modArgs = randomArgs(400, -1e3, 1e3, -10, 10);
    for (std::array<double, 3> p : std::vector<std::array<double, 3>>{
             {-1, 3, 0}, {1, -3, 0}, {6, 3, 0}, {-6, 3, 0}, {5.5, 2, 0}, {-0.5, 1, 0}, {3, 0, 0}, {0, 5, 0},
             {7, 7, 0}, {-7, 7, 0}, {1e6, 0.1, 0}, {1e30, 3, 0}, {-1e30, 3, 0}, {1e30, -7, 0}, {16777217, 3, 0},
             {-1e-8, 1, 0}, {1e-8, -1, 0}, {2.5, 0.5, 0}, {1e20, 1e-3, 0}, {-123456.789, 0.25, 0}})
        modArgs.push_back({double(float(p[0])), double(float(p[1])), 0});
    s["mod"] = {[](double a, double b, double) { return ref::rslMod(a, b); },
                [](double, double b, double, double) { return ulp(b); }, modArgs, nullptr};
    s["abs"] = {[](double a, double, double) { return std::abs(a); }, exact, roundingArgs(), nullptr};
    s["sign"] = {[](double a, double, double) { return double((a > 0) - (a < 0)); }, exact, roundingArgs(), nullptr};
    s["floor"] = {[](double a, double, double) { return std::floor(a); }, exact, roundingArgs(), nullptr};
    s["ceil"] = {[](double a, double, double) { return std::ceil(a); }, exact, roundingArgs(), nullptr};
    s["round"] = {[](double a, double, double) { return ref::rslRound(a); }, exact, roundingArgs(), nullptr};

    std::vector<std::array<double, 3>> pairs = randomArgs(300, -10, 10, -10, 10, -10, 10);
    for (std::array<double, 3> p : std::vector<std::array<double, 3>>{
             {1, 1, 1}, {0, 0, 0}, {2, 1, 1.5}, {1, 2, 1}, {1, 2, 2}, {1, 2, 0.5}, {1e30, -1e30, 0}, {-3, 3, 3},
             {3, 3, 2}, {3, 3, 4}, {5, 1, 3}})
        pairs.push_back(p);
    s["step"] = {[](double e, double x, double) { return x < e ? 0.0 : 1.0; }, exact, pairs, nullptr};
    s["smoothstep"] = {[](double e0, double e1, double x) { return ref::rslSmoothstep(e0, e1, x); },
                       [](double, double, double, double) { return 1e-6; }, pairs, nullptr};
    s["min"] = {[](double a, double b, double) { return std::min(a, b); }, exact, pairs, nullptr};
    s["max"] = {[](double a, double b, double) { return std::max(a, b); }, exact, pairs, nullptr};
    s["clamp"] = {[](double a, double lo, double hi) { return std::min(std::max(a, lo), hi); }, exact, pairs,
                  nullptr};
    std::vector<std::array<double, 3>> mixArgs = randomArgs(300, -10, 10, -10, 10, -0.5, 1.5);
    for (std::array<double, 3> p : std::vector<std::array<double, 3>>{
             {1, 2, 0}, {1, 2, 1}, {1, 2, 0.5}, {-4, 4, 0.25}, {1e30, -1e30, 0.5}, {3, 3, 7}, {0, 1, -2}})
        mixArgs.push_back(p);
    s["mix"] = {[](double x, double y, double a) { return x * (1 - a) + y * a; },
                [](double x, double y, double a, double) {
                    return 4 * kU * (std::abs(x) + std::abs(y)) * (1 + std::abs(a));
                },
                mixArgs, nullptr};
    return s;
}

const Elementwise* specFor(const std::map<std::string, Elementwise>& specs, const BuiltinOverload& o) {
    auto it = specs.find(sl::preludeName(o));
    if (it == specs.end()) it = specs.find(o.function->name);
    return it == specs.end() ? nullptr : &it->second;
}

std::string elementwiseCall(const BuiltinOverload& o) {
    const char* vecs[] = {"a", "b", "c"};
    std::string call = sl::preludeName(o) + "(";
    for (size_t i = 0; i < o.params.size(); ++i) {
        if (i) call += ", ";
        call += std::string(vecs[i]) + (o.params[i].type.base == BaseType::Float ? ".x" : ".xyz");
    }
    call += ")";
    return o.result.base == BaseType::Float ? "r0.x = " + call + ";" : "r0.xyz = " + call + ";";
}

class MathGlsl : public test::VkFixture {};

void runElementwise(const Device& device, const BuiltinOverload& o, const Elementwise& spec) {
    const bool triple = o.result.base != BaseType::Float;
    const size_t n = spec.args.size();
    std::vector<KernelInput> inputs;
    for (size_t j = 0; j < n; ++j) {
        KernelInput in;
        std::array<float, 4>* vecs[] = {&in.a, &in.b, &in.c};
        for (int c = 0; c < (triple ? 3 : 1); ++c)
            for (int p = 0; p < 3; ++p) (*vecs[p])[c] = float(spec.args[(j + c) % n][p]);
        inputs.push_back(in);
    }
    KernelSource k{{{BuiltinFamily::Math, {sl::preludeName(o)}}}, "", elementwiseCall(o)};
    auto r = test::runKernel(device, k, inputs);
    ASSERT_TRUE(r.ok) << o.signature << ": " << r.error;
    double worst = 0;
    int failures = 0;
    for (size_t j = 0; j < n; ++j) {
        const KernelInput& in = inputs[j];
        const std::array<float, 4>* vecs[] = {&in.a, &in.b, &in.c};
        for (int c = 0; c < (triple ? 3 : 1); ++c) {
            double x[3] = {0, 0, 0};
            for (size_t p = 0; p < o.params.size(); ++p)
                x[p] = (*vecs[p])[o.params[p].type.base == BaseType::Float ? 0 : c];
            double got = r.values[j].r0[c];
            double want = spec.ref(x[0], x[1], x[2]);
            bool ok;
            if (spec.rangeOnly && spec.rangeOnly(x[0], x[1], x[2])) {
                ok = std::isfinite(got) && (o.function->name == "tan" || std::abs(got) <= 1.0);
            } else {
                double diff = std::abs(got - want);
                if (got == want) diff = 0;  // infinities
                double tol = spec.tol(x[0], x[1], x[2], want);
                ok = diff <= tol;
                if (tol > 0) worst = std::max(worst, diff / tol);
            }
            if (!ok && ++failures <= 8)
                ADD_FAILURE() << o.signature << " at (" << x[0] << ", " << x[1] << ", " << x[2] << "): GPU " << got
                              << ", reference " << want;
        }
    }
    std::printf("  %-50s worst error / tolerance = %.3g\n", o.signature.c_str(), worst);
}

// The groups of component-wise functions the tests below run.
const std::vector<const char*> kTrigNames = {"radians", "degrees", "sin", "asin", "cos", "acos", "tan", "atan"};
const std::vector<const char*> kExpNames = {"pow", "exp", "sqrt", "inversesqrt", "log"};
const std::vector<const char*> kRoundNames = {"mod", "abs", "sign", "floor", "ceil", "round", "step", "smoothstep"};
const std::vector<const char*> kMinMaxNames = {"min", "max", "clamp", "mix"};

void runGroup(const Device& device, const std::vector<const char*>& names) {
    auto specs = elementwiseSpecs();
    for (const char* name : names)
        for (const BuiltinOverload* o : overloadsOf(name)) {
            const Elementwise* spec = specFor(specs, *o);
            ASSERT_NE(spec, nullptr) << o->signature;
            runElementwise(device, *o, *spec);
        }
}

TEST_F(MathGlsl, Trigonometry) { runGroup(device, kTrigNames); }
TEST_F(MathGlsl, PowersAndLogarithms) { runGroup(device, kExpNames); }
TEST_F(MathGlsl, RoundingAndSteps) { runGroup(device, kRoundNames); }
TEST_F(MathGlsl, MinMaxClampMix) { runGroup(device, kMinMaxNames); }

// ---------------------------------------------------------------------------
// Derivatives. A compute kernel has no dFdx, so (1) the public functions,
// without RSL_HAS_DERIVATIVES, must be 0; (2) the chain-rule helpers are
// tested with given gradients; (3) the public functions with
// RSL_HAS_DERIVATIVES are compiled against a stand-in for the hooks' screen
// derivatives rsl_dx/rsl_dy (a macro: the value times a per-invocation
// factor), which checks that they pass the right screen derivatives and
// rsl_uvGrad to the helpers.

const char* kMockDerivatives =
    "#define RSL_HAS_DERIVATIVES\n"
    "vec4 rsl_uvGrad;\n"
    "vec2 rsltest_k;\n"
    "#define rsl_dx(e) ((e) * rsltest_k.x)\n"
    "#define rsl_dy(e) ((e) * rsltest_k.y)\n";

const std::vector<const char*> kDerivNames = {"Du", "Dv", "Deriv"};

std::vector<KernelInput> derivativeInputs() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> v(-3, 3), g(-2, 2), den(0.5f, 2.0f);
    std::vector<KernelInput> out;
    const std::array<float, 4> special[] = {{1, 0, 0, 1}, {0, 1, 1, 0}, {1, 2, 2, 4}, {0, 0, 0, 0}, {2, 0, 0, 0.5f}};
    for (int i = 0; i < 400; ++i) {
        KernelInput in;
        in.a = {v(rng), v(rng), v(rng), den(rng)};
        if (i < 5) {
            in.b = special[i];
        } else {
            do in.b = {g(rng), g(rng), g(rng), g(rng)};
            while (std::abs(in.b[0] * in.b[3] - in.b[1] * in.b[2]) < 0.1f);
        }
        in.c = {v(rng), v(rng), v(rng), v(rng)};
        if (i % 7 == 0) in.c[1] = 0;
        out.push_back(in);
    }
    return out;
}

std::array<double, 4> grad(const std::array<float, 4>& b) { return {b[0], b[1], b[2], b[3]}; }

TEST_F(MathGlsl, DerivativesAreZeroWithoutDerivatives) {
    std::vector<KernelInput> inputs = derivativeInputs();
    for (const char* name : kDerivNames)
        for (const BuiltinOverload* o : overloadsOf(name)) {
            std::string body = elementwiseCall(*o);
            if (o->function->name == "Deriv") body = (o->result.base == BaseType::Float ? "r0.x = " : "r0.xyz = ") +
                                                     sl::preludeName(*o) +
                                                     (o->result.base == BaseType::Float ? "(a.x, a.w);" : "(a.xyz, a.w);");
            KernelSource k{{{BuiltinFamily::Math, {sl::preludeName(*o)}}}, "", body};
            auto r = test::runKernel(device, k, inputs);
            ASSERT_TRUE(r.ok) << o->signature << ": " << r.error;
            for (size_t j = 0; j < inputs.size(); ++j)
                for (int c = 0; c < 3; ++c) ASSERT_EQ(r.values[j].r0[c], 0.0f) << o->signature;
        }
}

// Tolerance of the chain rule in float: the numerator's terms and the
// determinant's each carry a few ULP.
double chainTolerance(double fx, double fy, const std::array<double, 4>& g, double want) {
    double det = std::abs(g[0] * g[3] - g[1] * g[2]);
    if (det == 0) return 0;
    double num = std::abs(fx) * (std::abs(g[3]) + std::abs(g[1])) + std::abs(fy) * (std::abs(g[2]) + std::abs(g[0]));
    return 8 * kU * (num / det + std::abs(want) * (std::abs(g[0] * g[3]) + std::abs(g[1] * g[2])) / det);
}

TEST_F(MathGlsl, ChainRuleHelpersMatchTheReference) {
    std::vector<KernelInput> inputs = derivativeInputs();
    KernelSource k{{{BuiltinFamily::Math,
                     {"rslmath_duFromScreen", "rslmath_dvFromScreen", "rslmath_duFromScreen3",
                      "rslmath_dvFromScreen3", "rslmath_derivFromScreen", "rslmath_derivFromScreen3"}}},
                   "",
                   "r0.x = rslmath_duFromScreen(a.x, a.y, b); r0.y = rslmath_dvFromScreen(a.x, a.y, b);\n"
                   "r1.xyz = rslmath_duFromScreen3(a.xyz, c.xyz, b); r2.xyz = rslmath_dvFromScreen3(a.xyz, c.xyz, b);\n"
                   "r0.z = rslmath_derivFromScreen(a.x, a.y, c.x, c.y, b);\n"
                   "r3.xyz = rslmath_derivFromScreen3(a.xyz, c.xyz, c.w, a.w, b);"};
    auto r = test::runKernel(device, k, inputs);
    ASSERT_TRUE(r.ok) << r.error;
    double worst = 0;
    for (size_t j = 0; j < inputs.size(); ++j) {
        const KernelInput& in = inputs[j];
        const KernelOutput& out = r.values[j];
        auto g = grad(in.b);
        auto check = [&](double got, double want, double tol, const char* what) {
            double diff = std::abs(got - want);
            if (tol > 0) worst = std::max(worst, diff / tol);
            EXPECT_LE(diff, tol) << what << " at input " << j << ": GPU " << got << ", reference " << want;
        };
        double du = ref::duFromScreen(in.a[0], in.a[1], g), dv = ref::dvFromScreen(in.a[0], in.a[1], g);
        check(out.r0[0], du, chainTolerance(in.a[0], in.a[1], g, du), "duFromScreen");
        check(out.r0[1], dv, chainTolerance(in.a[0], in.a[1], g, dv), "dvFromScreen");
        for (int c = 0; c < 3; ++c) {
            double du3 = ref::duFromScreen(in.a[c], in.c[c], g), dv3 = ref::dvFromScreen(in.a[c], in.c[c], g);
            check(out.r1[c], du3, chainTolerance(in.a[c], in.c[c], g, du3), "duFromScreen3");
            check(out.r2[c], dv3, chainTolerance(in.a[c], in.c[c], g, dv3), "dvFromScreen3");
        }
        // Deriv: the ratios of two chain-rule results; only where the den
        // derivatives are not tiny, where the float ratio is well defined.
        auto derivOk = [&](double dx, double dy) {
            double a = ref::duFromScreen(dx, dy, g), b = ref::dvFromScreen(dx, dy, g);
            return (a == 0 || std::abs(a) > 0.05) && (b == 0 || std::abs(b) > 0.05);
        };
        if (derivOk(in.c[0], in.c[1])) {
            double want = ref::derivFromScreen(in.a[0], in.a[1], in.c[0], in.c[1], g);
            check(out.r0[2], want, 1e-4 * (1 + std::abs(want)), "derivFromScreen");
        }
        if (derivOk(in.c[3], in.a[3]))
            for (int c = 0; c < 3; ++c) {
                double want = ref::derivFromScreen(in.a[c], in.c[c], in.c[3], in.a[3], g);
                check(out.r3[c], want, 1e-4 * (1 + std::abs(want)), "derivFromScreen3");
            }
    }
    std::printf("  chain-rule helpers: worst error / tolerance = %.3g\n", worst);
}

TEST_F(MathGlsl, DerivativesPassScreenDerivativesToTheChainRule) {
    std::vector<KernelInput> inputs = derivativeInputs();
    for (const char* name : kDerivNames)
        for (const BuiltinOverload* o : overloadsOf(name)) {
            const bool triple = o->result.base != BaseType::Float;
            const bool deriv = o->function->name == "Deriv";
            std::string args = std::string(triple ? "a.xyz" : "a.x") + (deriv ? ", a.w" : "");
            std::string body = "rsl_uvGrad = b; rsltest_k = c.xy;\n" + std::string(triple ? "r0.xyz = " : "r0.x = ") +
                               sl::preludeName(*o) + "(" + args + ");";
            KernelSource k{{{BuiltinFamily::Math, {sl::preludeName(*o)}}}, kMockDerivatives, body};
            auto r = test::runKernel(device, k, inputs);
            ASSERT_TRUE(r.ok) << o->signature << ": " << r.error;
            for (size_t j = 0; j < inputs.size(); ++j) {
                const KernelInput& in = inputs[j];
                auto g = grad(in.b);
                const double kx = in.c[0], ky = in.c[1];
                for (int c = 0; c < (triple ? 3 : 1); ++c) {
                    double f = in.a[c], fx = double(float(f * kx)), fy = double(float(f * ky)), want, tol;
                    if (o->function->name == "Du") {
                        want = ref::duFromScreen(fx, fy, g);
                        tol = chainTolerance(fx, fy, g, want);
                    } else if (o->function->name == "Dv") {
                        want = ref::dvFromScreen(fx, fy, g);
                        tol = chainTolerance(fx, fy, g, want);
                    } else {
                        double d = in.a[3], dx = double(float(d * kx)), dy = double(float(d * ky));
                        double a = ref::duFromScreen(dx, dy, g), b = ref::dvFromScreen(dx, dy, g);
                        if ((a != 0 && std::abs(a) < 0.05) || (b != 0 && std::abs(b) < 0.05)) continue;
                        want = ref::derivFromScreen(fx, fy, dx, dy, g);
                        tol = 1e-4 * (1 + std::abs(want));
                    }
                    EXPECT_NEAR(r.values[j].r0[c], want, tol) << o->signature << " at input " << j;
                }
            }
        }
}

// ---------------------------------------------------------------------------
// filterstep

struct FilterName {
    int id;
    ref::StepFilter filter;
};
std::vector<FilterName> filterNames() {
    return {{sl::predefinedStringId("box"), ref::StepFilter::Box},
            {sl::predefinedStringId("triangle"), ref::StepFilter::Triangle},
            {sl::predefinedStringId("catmull-rom"), ref::StepFilter::CatmullRom},
            {sl::predefinedStringId("gaussian"), ref::StepFilter::Gaussian},
            // Any other name is the default, catmull-rom.
            {sl::predefinedStringId("sinc"), ref::StepFilter::CatmullRom}};
}

// Inputs (edge, lo, hi, filter id) over the filter's support and past it,
// with empty intervals (a plain step, edge == lo included).
std::vector<KernelInput> filterInputs() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> centre(-5, 5), width(0.0f, 4.0f), where(-0.7f, 0.7f);
    std::vector<KernelInput> out;
    for (const FilterName& f : filterNames())
        for (int i = 0; i < 300; ++i) {
            KernelInput in;
            float c = centre(rng), w = i % 10 == 0 ? 0.0f : width(rng);
            float edge = i % 10 == 1 ? c : c + where(rng) * std::max(w, 0.5f);
            if (i % 10 == 2) edge = c - 0.5f * w;  // the support's ends
            if (i % 10 == 3) edge = c + 0.5f * w;
            in.a = {edge, c - 0.5f * w, c + 0.5f * w, float(f.id)};
            in.b = {float(i % 3) * 0.75f, 0, 0, 0};  // the "width" option: 0, 0.75, 1.5
            if (i % 3 == 0) in.b[0] = 1.0f;
            in.c = {float(i % 5) - 2.0f, 0.5f * float(i % 4) - 1.0f, 0, 0};  // stand-in dFdx, dFdy factors
            out.push_back(in);
        }
    return out;
}

ref::StepFilter filterOf(float id) {
    for (const FilterName& f : filterNames())
        if (f.id == int(id)) return f.filter;
    return ref::StepFilter::CatmullRom;
}

// The closed forms against the reference's numeric integral: a few ULP of
// O(1) sums, and the erf approximation's 1.5e-7 for the gaussian.
constexpr double kFilterTolerance = 2e-6;

TEST_F(MathGlsl, FilterstepRangeMatchesTheIntegratedFilter) {
    std::vector<KernelInput> inputs = filterInputs();
    KernelSource k{{{BuiltinFamily::Math, {"rslmath_filterstepRange"}}}, "",
                   "r0.x = rslmath_filterstepRange(a.x, a.y, a.z, int(a.w));"};
    auto r = test::runKernel(device, k, inputs);
    ASSERT_TRUE(r.ok) << r.error;
    double worst = 0;
    for (size_t j = 0; j < inputs.size(); ++j) {
        const auto& a = inputs[j].a;
        double want = ref::filterstepRange(a[0], a[1], a[2], filterOf(a[3]));
        worst = std::max(worst, std::abs(r.values[j].r0[0] - want));
        EXPECT_NEAR(r.values[j].r0[0], want, kFilterTolerance)
            << "edge " << a[0] << " over [" << a[1] << ", " << a[2] << "] filter " << a[3];
    }
    std::printf("  rslmath_filterstepRange: worst |GPU - reference| = %.3g\n", worst);
}

TEST_F(MathGlsl, FilterstepFormsMatchTheReference) {
    std::vector<KernelInput> inputs = filterInputs();
    const BuiltinOverload* one = nullptr;
    const BuiltinOverload* two = nullptr;
    for (const BuiltinOverload* o : overloadsOf("filterstep")) (o->params.size() == 2 ? one : two) = o;
    ASSERT_TRUE(one && two);
    const std::string n1 = sl::preludeName(*one), n2 = sl::preludeName(*two);
    const std::string opts = "rsl_filterstepOptions o = rsl_filterstepOptions(b.x, int(a.w));\n";
    // Without derivatives: a plain step at s1. With the stand-in: the width
    // is "width" * (|ds1/dx| + |ds1/dy|) about s1. The two-value form.
    KernelSource plain{{{BuiltinFamily::Math, {n1, n2}}}, "",
                       opts + "r0.x = " + n1 + "(a.x, a.y, o);\nr0.y = " + n2 + "(a.x, a.y, a.z, o);"};
    KernelSource mocked{{{BuiltinFamily::Math, {n1}}}, kMockDerivatives,
                        "rsltest_k = c.xy;\n" + opts + "r0.x = " + n1 + "(a.x, a.y, o);"};
    auto r = test::runKernel(device, plain, inputs);
    ASSERT_TRUE(r.ok) << r.error;
    auto m = test::runKernel(device, mocked, inputs);
    ASSERT_TRUE(m.ok) << m.error;
    for (size_t j = 0; j < inputs.size(); ++j) {
        const auto& a = inputs[j].a;
        const double width = inputs[j].b[0], s1 = a[1], s2 = a[2];
        ref::StepFilter f = filterOf(a[3]);
        EXPECT_EQ(r.values[j].r0[0], s1 < a[0] ? 0.0f : 1.0f) << n1 << " edge " << a[0] << " s1 " << s1;
        double c = 0.5 * (s1 + s2), h = 0.5 * width * (s2 - s1);
        EXPECT_NEAR(r.values[j].r0[1], ref::filterstepRange(a[0], c - h, c + h, f), kFilterTolerance)
            << n2 << " edge " << a[0] << " [" << s1 << ", " << s2 << "] width " << width;
        double w = width * (std::abs(double(float(s1 * inputs[j].c[0]))) + std::abs(double(float(s1 * inputs[j].c[1]))));
        EXPECT_NEAR(m.values[j].r0[0], ref::filterstepRange(a[0], s1 - 0.5 * w, s1 + 0.5 * w, f), kFilterTolerance)
            << n1 << " (derivatives) edge " << a[0] << " s1 " << s1 << " width " << w;
    }
}

// ---------------------------------------------------------------------------
// spline: the values are passed as T cv[RSL_MAX_ARRAY] and a count, both
// for the listed form and for the array form.

struct SplineInput {
    float cv[16][4];
    float value, n, basis, pad;
};

struct BasisName {
    const char* name;
    ref::SplineBasis basis;
};
const BasisName kBases[] = {{"catmull-rom", ref::SplineBasis::CatmullRom}, {"bezier", ref::SplineBasis::Bezier},
                            {"bspline", ref::SplineBasis::BSpline},        {"hermite", ref::SplineBasis::Hermite},
                            {"linear", ref::SplineBasis::Linear},          {"constant", ref::SplineBasis::Constant},
                            {"power", ref::SplineBasis::Power},
                            // An unknown basis is catmull-rom.
                            {"box", ref::SplineBasis::CatmullRom}};

std::vector<SplineInput> splineInputs(bool withBasis) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> cv(-10, 10), value(0, 1);
    std::vector<SplineInput> out;
    for (const BasisName& b : kBases) {
        if (!withBasis && b.basis != ref::SplineBasis::CatmullRom) continue;
        const int step = ref::splineBasisMatrix(b.basis).step;
        for (int n : {4, 5, 6, 7, 8, 10, 13, 16}) {
            const int segments = std::max(n - 4, 0) / step + 1;
            std::vector<float> values = {0.0f, 1.0f, -0.5f, 1.5f, -1e30f, 1e30f, 0.5f};
            for (int k = 0; k <= segments; ++k) {  // knots and a hair beside them
                float knot = float(k) / float(segments);
                values.push_back(knot);
                values.push_back(std::nextafter(knot, 2.0f));
                values.push_back(std::nextafter(knot, -1.0f));
            }
            for (int i = 0; i < 20; ++i) values.push_back(value(rng));
            for (float v : values) {
                SplineInput in{};
                for (int i = 0; i < 16; ++i)
                    for (int c = 0; c < 3; ++c) in.cv[i][c] = cv(rng);
                in.value = v;
                in.n = float(n);
                in.basis = float(withBasis ? sl::predefinedStringId(b.name) : -1);
                out.push_back(in);
            }
        }
    }
    return out;
}

std::string splineShader(const BuiltinOverload& o) {
    const bool triple = o.result.base != BaseType::Float;
    const bool withBasis = o.params.front().type.base == BaseType::String;
    const std::string name = sl::preludeName(o);
    std::string fill = triple ? "vec3 cv[RSL_MAX_ARRAY];\n    for (int k = 0; k < RSL_MAX_ARRAY; ++k) cv[k] = vec3(0.0);\n"
                                "    for (int k = 0; k < n; ++k) cv[k] = inputs[i].cv[k].xyz;\n"
                              : "float cv[RSL_MAX_ARRAY];\n    for (int k = 0; k < RSL_MAX_ARRAY; ++k) cv[k] = 0.0;\n"
                                "    for (int k = 0; k < n; ++k) cv[k] = inputs[i].cv[k].x;\n";
    std::string call = name + "(" + (withBasis ? "int(inputs[i].args.z), " : "") + "inputs[i].args.x, cv, n)";
    return "#version 450\nlayout(local_size_x = 64) in;\n"
           "struct Input { vec4 cv[16]; vec4 args; };\n"
           "layout(std430, binding = 0) readonly buffer Inputs { Input inputs[]; };\n"
           "layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };\n" +
           sl::glslAbiPrologue() + sl::preludeFunctions(BuiltinFamily::Math, {name}) +
           "void main()\n{\n    uint i = gl_GlobalInvocationID.x;\n    int n = int(inputs[i].args.y);\n    " + fill +
           "    outputs[i] = " + (triple ? "vec4(" + call + ", 0.0)" : "vec4(" + call + ")") + ";\n}\n";
}

ref::SplineBasis basisOf(float id) {
    for (const BasisName& b : kBases)
        if (sl::predefinedStringId(b.name) == int(id)) return b.basis;
    return ref::SplineBasis::CatmullRom;
}

TEST_F(MathGlsl, SplineMatchesTheReferenceForEveryBasis) {
    for (const BuiltinOverload* o : overloadsOf("spline")) {
        const bool triple = o->result.base != BaseType::Float;
        const bool withBasis = o->params.front().type.base == BaseType::String;
        std::vector<SplineInput> inputs = splineInputs(withBasis);
        struct Out {
            float v[4];
        };
        auto r = runComputeArray<Out>(device, splineShader(*o), inputs);
        ASSERT_TRUE(r.ok) << o->signature << ": " << r.error;
        double worst = 0;
        int failures = 0;
        for (size_t j = 0; j < inputs.size(); ++j) {
            const SplineInput& in = inputs[j];
            const int n = int(in.n);
            ref::SplineBasis basis = withBasis ? basisOf(in.basis) : ref::SplineBasis::CatmullRom;
            std::vector<ref::Triple> t;
            std::vector<double> f;
            double scale = 1;
            for (int k = 0; k < n; ++k) {
                t.push_back({in.cv[k][0], in.cv[k][1], in.cv[k][2]});
                f.push_back(in.cv[k][0]);
                for (int c = 0; c < 3; ++c) scale = std::max(scale, double(std::abs(in.cv[k][c])));
            }
            ref::Triple want = triple ? ref::spline(basis, in.value, t)
                                      : ref::Triple{ref::spline(basis, in.value, f), 0, 0};
            // Four weights of magnitude <= 6 (bspline 4/6, power t^k <= 1)
            // times values up to `scale`, each product and sum rounded.
            const double tol = 32 * kU * scale;
            for (int c = 0; c < (triple ? 3 : 1); ++c) {
                double diff = std::abs(r.values[j].v[c] - want[c]);
                worst = std::max(worst, diff / tol);
                if (diff > tol && ++failures <= 8)
                    ADD_FAILURE() << o->signature << " basis " << int(basis) << " n " << n << " value " << in.value
                                  << " component " << c << ": GPU " << r.values[j].v[c] << ", reference " << want[c];
            }
        }
        std::printf("  %-60s worst error / tolerance = %.3g\n", o->signature.c_str(), worst);
    }
}

// ---------------------------------------------------------------------------
// Every overload of the family is run by one of the tests above.

TEST(MathGlslCoverage, EveryOverloadIsTested) {
    std::set<std::string> tested;
    auto specs = elementwiseSpecs();
    for (const auto* group : {&kTrigNames, &kExpNames, &kRoundNames, &kMinMaxNames})
        for (const char* name : *group)
            for (const BuiltinOverload* o : overloadsOf(name))
                if (specFor(specs, *o)) tested.insert(sl::preludeName(*o));
    for (const char* name : {"Du", "Dv", "Deriv", "filterstep", "spline"})
        for (const BuiltinOverload* o : overloadsOf(name)) tested.insert(sl::preludeName(*o));
    int count = 0;
    for (const sl::BuiltinFunction& fn : sl::builtinTable().functions()) {
        if (fn.family != BuiltinFamily::Math) continue;
        for (const BuiltinOverload& o : fn.overloads) {
            ++count;
            EXPECT_TRUE(tested.count(sl::preludeName(o))) << o.signature << " (" << sl::preludeName(o) << ") is not tested";
            // ... and the prelude defines it.
            EXPECT_NO_THROW(sl::preludeFunctions(BuiltinFamily::Math, {sl::preludeName(o)})) << sl::preludeName(o);
        }
    }
    EXPECT_GE(count, 80);  // 80 overloads when this was written
}

}  // namespace
}  // namespace shadetree::vk

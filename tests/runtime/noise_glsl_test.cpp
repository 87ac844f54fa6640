// The noise prelude on the GPU (lavapipe in CI) against the double-precision
// reference: every overload of noise, pnoise and cellnoise, each as the back
// end emits it (preludeFunctions with its dependencies), over points that
// include negative and large coordinates and exact lattice points. noise and
// pnoise agree to 1e-6; cellnoise and random, integer hashes, agree exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "compiler/backend/prelude.h"
#include "runtime/vk/compute.h"
#include "tests/support/noise_reference.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

namespace ref = shadetree::test;
using sl::BaseType;
using sl::BuiltinFamily;
using sl::BuiltinOverload;

constexpr double kTolerance = 1e-6;

// One invocation's arguments: the coordinates (x, y, z, t) and the periods.
struct Input {
    float x[4];
    float period[4];
};
struct Output {
    float v[4];  // the float result in v[0], or the triple in v[0..2]
};

// The arguments of one overload, taken in order from x, then (pnoise's
// second half) from period: a float takes one component, a triple three.
struct Arguments {
    std::string glsl;  // "in.x.x, in.x.y", ...
    int dims = 0;      // coordinates
};
Arguments arguments(const BuiltinOverload& o) {
    Arguments a;
    const bool periodic = o.function->name == "pnoise";
    const size_t coordinateParams = periodic ? o.params.size() / 2 : o.params.size();
    int used[2] = {0, 0};
    const char* source[2] = {"x", "p"};
    for (size_t i = 0; i < o.params.size(); ++i) {
        int s = i < coordinateParams ? 0 : 1;
        int n = o.params[i].type.base == BaseType::Float ? 1 : 3;
        if (!a.glsl.empty()) a.glsl += ", ";
        a.glsl += std::string(source[s]) + "." + std::string("xyzw").substr(used[s], n);
        used[s] += n;
    }
    a.dims = used[0];
    return a;
}

std::string shaderFor(const BuiltinOverload& o) {
    std::string call = sl::preludeName(o) + "(" + arguments(o).glsl + ")";
    std::string store = o.result.base == BaseType::Float ? "vec4(" + call + ", 0.0, 0.0, 0.0)"
                                                         : "vec4(" + call + ", 0.0)";
    return "#version 450\nlayout(local_size_x = 64) in;\n"
           "struct Input { vec4 x; vec4 p; };\n"
           "layout(std430, binding = 0) readonly buffer Inputs { Input inputs[]; };\n"
           "layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };\n" +
           sl::preludeFunctions(BuiltinFamily::Noise, {sl::preludeName(o)}) +
           "void main()\n{\n    uint i = gl_GlobalInvocationID.x;\n"
           "    vec4 x = inputs[i].x;\n    vec4 p = inputs[i].p;\n    outputs[i] = " +
           store + ";\n}\n";
}

// The reference's value of the same overload at the same (float) input.
std::array<double, 3> reference(const BuiltinOverload& o, const Input& in) {
    const int dims = arguments(o).dims;
    double x[4], p[4];
    for (int i = 0; i < 4; ++i) x[i] = in.x[i], p[i] = in.period[i];
    const ref::Triple pt{x[0], x[1], x[2]}, pp{p[0], p[1], p[2]};
    const std::string& name = o.function->name;
    const bool triple = o.result.base != BaseType::Float;
    auto pack = [&](double v) { return std::array<double, 3>{v, 0.0, 0.0}; };
    if (name == "noise") {
        switch (dims) {
            case 1: return triple ? ref::noiseTriple(x[0]) : pack(ref::noise(x[0]));
            case 2: return triple ? ref::noiseTriple(x[0], x[1]) : pack(ref::noise(x[0], x[1]));
            case 3: return triple ? ref::noiseTriple(pt) : pack(ref::noise(pt));
            default: return triple ? ref::noiseTriple(pt, x[3]) : pack(ref::noise(pt, x[3]));
        }
    }
    if (name == "pnoise") {
        switch (dims) {
            case 1: return triple ? ref::pnoiseTriple(x[0], p[0]) : pack(ref::pnoise(x[0], p[0]));
            case 2:
                return triple ? ref::pnoiseTriple(x[0], x[1], p[0], p[1])
                              : pack(ref::pnoise(x[0], x[1], p[0], p[1]));
            case 3: return triple ? ref::pnoiseTriple(pt, pp) : pack(ref::pnoise(pt, pp));
            default:
                return triple ? ref::pnoiseTriple(pt, x[3], pp, p[3]) : pack(ref::pnoise(pt, x[3], pp, p[3]));
        }
    }
    switch (dims) {  // cellnoise
        case 1: return triple ? ref::cellnoiseTriple(x[0]) : pack(ref::cellnoise(x[0]));
        case 2: return triple ? ref::cellnoiseTriple(x[0], x[1]) : pack(ref::cellnoise(x[0], x[1]));
        case 3: return triple ? ref::cellnoiseTriple(pt) : pack(ref::cellnoise(pt));
        default: return triple ? ref::cellnoiseTriple(pt, x[3]) : pack(ref::cellnoise(pt, x[3]));
    }
}

// Coordinates the tests cover: ordinary ones, exact lattice points and points
// a hair beside them, negative ones, and large ones up to 2^24, where a float
// still has a fraction bit and the double reference of x + O is exact enough.
// `huge` adds points past 2^31 (only whole numbers), for noise without
// offsets and for cellnoise, whose references there are exact too.
std::vector<Input> inputs(bool huge) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> small(-10.0f, 10.0f), large(-1.6e7f, 1.6e7f);
    std::uniform_int_distribution<int> whole(-300, 300), periodDist(1, 20);
    const float periods[] = {1.0f, 2.0f, 3.0f, 3.4f, 2.5f, 0.2f, -3.0f, 7.0f, 256.0f, 1000.0f};
    std::vector<Input> out;
    auto add = [&](auto coordinate) {
        Input in;
        for (int i = 0; i < 4; ++i) in.x[i] = coordinate(i);
        for (int i = 0; i < 4; ++i)
            in.period[i] = out.size() % 3 == 0 ? periods[(out.size() / 3 + i) % std::size(periods)]
                                                : float(periodDist(rng));
        out.push_back(in);
    };
    for (int s = 0; s < 2000; ++s) add([&](int) { return small(rng); });
    for (int s = 0; s < 300; ++s) add([&](int) { return float(whole(rng)); });
    for (int s = 0; s < 300; ++s)
        add([&](int i) {
            float w = float(whole(rng));
            return i % 2 ? std::nextafter(w, -1e9f) : std::nextafter(w, 1e9f);
        });
    for (int s = 0; s < 500; ++s) add([&](int i) { return i % 2 ? large(rng) : small(rng) * 1000.0f; });
    for (int s = 0; s < 100; ++s) add([&](int i) { return (i % 2 ? -1.0f : 1.0f) * (8388608.0f + s + 0.5f); });
    if (huge) {
        const float hugeValues[] = {3e9f, -3e9f, 2147483648.0f, -2147483648.0f, 1e12f, -5e15f, 4294967296.0f};
        for (int s = 0; s < 200; ++s)
            add([&](int i) { return i == s % 4 ? hugeValues[(s + i) % std::size(hugeValues)] : small(rng); });
    }
    return out;
}

class NoiseGlsl : public test::VkFixture {};

// Runs one overload over `points` and compares; the worst difference is
// reported so that docs/noise.md's precision notes stay checkable.
void compareOverload(const Device& device, const BuiltinOverload& o, const std::vector<Input>& points,
                     double tolerance) {
    ComputeArrayResult<Output> r = runComputeArray<Output>(device, shaderFor(o), points);
    ASSERT_TRUE(r.ok) << o.signature << ": " << r.error;
    const int components = o.result.base == BaseType::Float ? 1 : 3;
    double worst = 0.0;
    int failures = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        std::array<double, 3> want = reference(o, points[i]);
        for (int c = 0; c < components; ++c) {
            double diff = std::abs(double(r.values[i].v[c]) - want[c]);
            worst = std::max(worst, diff);
            if (diff > tolerance && ++failures <= 5)
                ADD_FAILURE() << o.signature << " at (" << points[i].x[0] << ", " << points[i].x[1] << ", "
                              << points[i].x[2] << ", " << points[i].x[3] << ") periods ("
                              << points[i].period[0] << ", " << points[i].period[1] << ", "
                              << points[i].period[2] << ", " << points[i].period[3] << ") component " << c
                              << ": GPU " << r.values[i].v[c] << ", reference " << want[c];
        }
    }
    std::printf("  %-60s worst |GPU - reference| = %.3g\n", o.signature.c_str(), worst);
}

void compareFunction(const Device& device, const char* name, double tolerance) {
    const sl::BuiltinFunction* fn = sl::builtinTable().find(name);
    ASSERT_NE(fn, nullptr);
    for (const BuiltinOverload& o : fn->overloads) {
        // The reference of x + O past 2^24 is not exact enough to judge by.
        bool huge = std::string(name) == "cellnoise" || o.result.base == BaseType::Float;
        if (std::string(name) == "pnoise") huge = false;  // the prelude's cells are ints
        compareOverload(device, o, inputs(huge), tolerance);
    }
}

TEST_F(NoiseGlsl, NoiseMatchesTheReference) { compareFunction(device, "noise", kTolerance); }
TEST_F(NoiseGlsl, PnoiseMatchesTheReference) { compareFunction(device, "pnoise", kTolerance); }
// The same integer hash and an exactly representable result: no tolerance.
TEST_F(NoiseGlsl, CellnoiseMatchesTheReferenceExactly) { compareFunction(device, "cellnoise", 0.0); }

TEST_F(NoiseGlsl, RandomMatchesTheReferenceStream) {
    const char* main = R"(
void main()
{
    uint i = gl_GlobalInvocationID.x;
    rslnoise_random_seed(keys[i]);
    float f = rsl_random_f();
    vec3 c = rsl_random_c();
    outputs[i] = vec4(f, c);
}
)";
    std::string glsl = std::string("#version 450\nlayout(local_size_x = 64) in;\n") +
                       "layout(std430, binding = 0) readonly buffer Keys { uvec4 keys[]; };\n"
                       "layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };\n" +
                       sl::preludeFunctions(BuiltinFamily::Noise, {"rslnoise_random_seed", "rsl_random_f",
                                                                   "rsl_random_c"}) +
                       main;
    std::vector<std::array<uint32_t, 4>> keys;
    for (uint32_t i = 0; i < 1000; ++i) keys.push_back({i % 37, i / 37, 0xffffffffu - i, 3});
    ComputeArrayResult<Output> r = runComputeArray<Output>(device, glsl, keys);
    ASSERT_TRUE(r.ok) << r.error;
    for (size_t i = 0; i < keys.size(); ++i) {
        ref::RandomStream stream(keys[i]);
        for (int c = 0; c < 4; ++c) ASSERT_EQ(double(r.values[i].v[c]), stream.next()) << i << " draw " << c;
    }
}

}  // namespace
}  // namespace shadetree::vk

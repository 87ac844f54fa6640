// The GLSL back end against the meaning of RSL: small shaders, each compiled
// by the whole compiler (compileSource + compileBackEnd with SPIR-V) and run
// as the compute stage sl2glsl writes with the default harness (docs/abi.md),
// one invocation per sample, on the Vulkan device (lavapipe in CI) with the
// validation layer on. Every expected value is computed here, in C++, from
// the same inputs; nothing is a recorded GPU result.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tests/support/codegen_harness.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

using shadetree::test::StageRun;
using shadetree::test::StageRunOptions;
using shadetree::test::Values;
using V3 = std::array<double, 3>;

constexpr double kTol = 1e-5;

std::vector<float> f3(V3 v) { return {float(v[0]), float(v[1]), float(v[2])}; }
V3 add(V3 a, V3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 scale(V3 a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double length(V3 a) { return std::sqrt(dot(a, a)); }
V3 normalize(V3 a) { return scale(a, 1.0 / length(a)); }

// RSL's hsv -> rgb (RISpec, Foley & van Dam), h in [0, 1).
V3 hsvToRgb(double h, double s, double v) {
    h = (h - std::floor(h)) * 6.0;
    const int i = int(std::floor(h));
    const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (i % 6) {
        case 0: return {v, t, p};
        case 1: return {q, v, p};
        case 2: return {p, v, t};
        case 3: return {p, q, v};
        case 4: return {t, p, v};
        default: return {v, p, q};
    }
}

using M4 = std::array<double, 16>;  // RSL's row-major listing
M4 mul(const M4& a, const M4& b) {
    M4 r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) r[4 * i + j] += a[4 * i + k] * b[4 * k + j];
    return r;
}

class CodegenGlsl : public test::VkFixture {
protected:
    // Runs the stage and fails the test (returning no outputs) when it cannot run.
    std::vector<Values> run(const std::string& rsl, const std::vector<Values>& samples,
                            const StageRunOptions& options = {}, const std::string& role = "lighting") {
        last = shadetree::test::runShaderStage(device, rsl, role, samples, options);
        EXPECT_TRUE(last.ok) << last.error;
        if (!last.ok) return {};
        EXPECT_EQ(last.outputs.size(), samples.size());
        return last.outputs;
    }
    // Compares `got` with `want` component by component; `what` names the check.
    void expectNear(const std::vector<float>& got, const std::vector<double>& want, const std::string& what,
                    double tol = kTol) {
        ASSERT_EQ(got.size(), want.size()) << what;
        for (size_t i = 0; i < want.size(); ++i) {
            const double diff = std::abs(double(got[i]) - want[i]);
            if (diff <= tol * std::max(1.0, std::abs(want[i]))) continue;
            ADD_FAILURE() << what << ", component " << i << ": GPU " << got[i] << ", expected " << want[i]
                          << (printedGlsl ? std::string() : "\n--- the stage that ran:\n" + last.glsl);
            printedGlsl = true;
        }
    }
    void expectNear(const std::vector<float>& got, V3 want, const std::string& what, double tol = kTol) {
        expectNear(got, std::vector<double>{want[0], want[1], want[2]}, what, tol);
    }
    StageRun last;
    bool printedGlsl = false;
};

// One surface shader that runs case k when s == k: `cases[k]` is a statement
// list that sets Ci. The samples are the cases with the given extra inputs.
std::string caseShader(const std::string& params, const std::string& preamble, const std::vector<std::string>& cases,
                       const std::string& functions = "") {
    std::string s = functions + "surface cases(" + params + ")\n{\n" + preamble + "\n";
    for (size_t k = 0; k < cases.size(); ++k)
        s += std::string(k ? "    else " : "    ") + "if (s == " + std::to_string(k) + ") {\n        " + cases[k] +
             "\n    }\n";
    return s + "}\n";
}
std::vector<Values> caseSamples(size_t n, const Values& common) {
    std::vector<Values> out;
    for (size_t k = 0; k < n; ++k) {
        Values v = common;
        v["s"] = {float(k)};
        out.push_back(v);
    }
    return out;
}

// ------------------------------------------------------------ arithmetic

TEST_F(CodegenGlsl, ArithmeticOnFloatsTriplesAndPromotions) {
    const V3 P{1, 2, 3}, N{0.5, -1, 2};
    const double u = 0.25, v = 0.75;
    struct Case {
        std::string rsl;
        V3 want;
    };
    const std::vector<Case> cases = {
        {"Ci = color(u + v * 2, u - v, u / v);", {u + v * 2, u - v, u / v}},
        {"Ci = 2 * color(1, 2, 3) - 0.5;", {1.5, 3.5, 5.5}},                       // float -> color
        {"Ci = color(1, 2, 3) * color(0.5, 2, -1) / color(2, 4, 1);", {0.25, 1, -3}},  // componentwise
        {"Ci = u;", {u, u, u}},                                                    // float -> color on assignment
        {"Ci = -color(u, v, 1);", {-u, -v, -1}},
        {"point Q = P * 2 + 1; Ci = color(xcomp(Q), ycomp(Q), zcomp(Q));", add(scale(P, 2), {1, 1, 1})},
        {"vector d = P - point(0.5, 0.25, 4); Ci = color(comp(d, 0), comp(d, 1), comp(d, 2));",
         sub(P, {0.5, 0.25, 4})},  // point - point = vector
        {"vector d = P - N; point Q = P + d; Ci = color(xcomp(Q), ycomp(Q), zcomp(Q));", add(P, sub(P, N))},
        {"Ci = color(P . N, N . N, length(P));", {dot(P, N), dot(N, N), length(P)}},
        {"vector c = P ^ N; Ci = color(xcomp(c), ycomp(c), zcomp(c));", cross(P, N)},
        {"vector c = N ^ P; Ci = color(xcomp(c), ycomp(c), zcomp(c)) + (P ^ P) . (P ^ P);", cross(N, P)},
        {"float a = 7; a += 1; a -= 0.5; a *= 2; a /= 3; Ci = color(a, mod(7, 3), -7 / 2);",
         {((7.0 + 1 - 0.5) * 2) / 3, 1, -3.5}},
        {"color c = 1; c *= color(2, 3, 4); c += 1; c /= 2; Ci = c;", {1.5, 2, 2.5}},
        {"Ci = color(comp(P, 2), comp(N, 0) * comp(P, 1), 2 * 3 + 4 * 5 - 6 / 3);", {3, 1, 24}},
    };
    std::vector<std::string> rsl;
    for (const Case& c : cases) rsl.push_back(c.rsl);
    const auto samples = caseSamples(cases.size(), {{"P", f3(P)}, {"N", f3(N)}, {"u", {float(u)}}, {"v", {float(v)}}});
    const auto out = run(caseShader("", "", rsl), samples);
    for (size_t k = 0; k < out.size(); ++k) expectNear(out[k].at("Ci"), cases[k].want, cases[k].rsl);
}

// ------------------------------------------------------------ conditions

TEST_F(CodegenGlsl, ComparisonsLogicAndTernary) {
    const std::string rsl = R"(
surface logic()
{
    float a = (u < v) ? 1 : 0;
    float b = (u >= 0.5 && v <= 0.5) ? 1 : 0;
    float c = (u == v || !(u != 0.25)) ? 1 : 0;
    float d = (P == point(1, 2, 3)) ? 1 : 0;
    float e = (u > v) ? ((u > 0.5) ? 2 : 3) : 4;
    float f = !(u > 0.5 || v > 0.5) ? 1 : 0;
    Ci = color(a + 2 * b, c + 2 * d, e);
    Oi = color(f, (Cs != color(0, 0, 0)) ? 1 : 0, (u <= v && u >= v) ? 1 : 0);
}
)";
    std::vector<Values> samples;
    std::vector<std::array<double, 2>> uv;
    const double grid[] = {0, 0.25, 0.5, 0.75, 1};
    for (double u : grid)
        for (double v : grid) {
            uv.push_back({u, v});
            const bool atP = samples.size() % 3 == 0;
            samples.push_back({{"u", {float(u)}},
                               {"v", {float(v)}},
                               {"P", atP ? std::vector<float>{1, 2, 3} : std::vector<float>{1, 2, 3.5}},
                               {"Cs", samples.size() % 2 ? std::vector<float>{0, 0, 0} : std::vector<float>{0, 0, 1}}});
        }
    const auto out = run(rsl, samples);
    for (size_t i = 0; i < out.size(); ++i) {
        const double u = uv[i][0], v = uv[i][1];
        const double a = u < v, b = u >= 0.5 && v <= 0.5, c = u == v || !(u != 0.25), d = i % 3 == 0;
        const double e = u > v ? (u > 0.5 ? 2 : 3) : 4, f = !(u > 0.5 || v > 0.5);
        const std::string what = "u=" + std::to_string(u) + " v=" + std::to_string(v);
        expectNear(out[i].at("Ci"), V3{a + 2 * b, c + 2 * d, e}, what);
        expectNear(out[i].at("Oi"), V3{f, double(i % 2 == 0), double(u == v)}, what);
    }
}

TEST_F(CodegenGlsl, IfElseChains) {
    const std::string rsl = R"(
surface chain()
{
    if (u < 0.3)
        Ci = 1;
    else if (u < 0.6) {
        Ci = 2;
        if (v > 0.5) Ci += 10; else Ci -= 10;
    } else
        Ci = 3;
    if (v) Oi = 1;  /* a float condition: compared with 0 */
}
)";
    std::vector<Values> samples;
    std::vector<std::array<double, 2>> uv;
    for (double u : {0.1, 0.29, 0.3, 0.45, 0.59, 0.6, 0.9})
        for (double v : {0.0, 0.25, 0.75}) {
            uv.push_back({u, v});
            samples.push_back({{"u", {float(u)}}, {"v", {float(v)}}});
        }
    const auto out = run(rsl, samples);
    for (size_t i = 0; i < out.size(); ++i) {
        const float u = float(uv[i][0]), v = float(uv[i][1]);  // the comparisons the GPU makes
        double ci = u < 0.3f ? 1 : u < 0.6f ? (v > 0.5f ? 12 : -8) : 3;
        expectNear(out[i].at("Ci"), V3{ci, ci, ci}, "u=" + std::to_string(u) + " v=" + std::to_string(v));
        const double oi = v != 0 ? 1 : 0;
        expectNear(out[i].at("Oi"), V3{oi, oi, oi}, "Oi, v=" + std::to_string(v));
    }
}

// ------------------------------------------------------------ loops

TEST_F(CodegenGlsl, WhileAndForLoops) {
    const std::string rsl = R"(
surface loops()
{
    float x = u * 100, halvings = 0;
    while (x > 1) {
        x /= 2;
        halvings += 1;
    }
    float i, sum = 0, n = floor(v * 10);
    for (i = 0; i < n; i += 1)
        sum += i * i;
    float down = 0;
    for (i = n; i > 0; i -= 2) down += 1;
    Ci = color(halvings, x, sum);
    Oi = color(down, i, 0);
}
)";
    std::vector<Values> samples;
    std::vector<std::array<float, 2>> uv;
    for (float u : {0.0f, 0.005f, 0.37f, 1.0f, 2.5f})
        for (float v : {0.0f, 0.1f, 0.55f, 0.99f}) {
            uv.push_back({u, v});
            samples.push_back({{"u", {u}}, {"v", {v}}});
        }
    const auto out = run(rsl, samples);
    for (size_t i = 0; i < out.size(); ++i) {
        float x = uv[i][0] * 100, halvings = 0;
        while (x > 1) x /= 2, halvings += 1;
        const float n = std::floor(uv[i][1] * 10);
        float sum = 0, down = 0, k;
        for (k = 0; k < n; k += 1) sum += k * k;
        for (k = n; k > 0; k -= 2) down += 1;
        const std::string what = "u=" + std::to_string(uv[i][0]) + " v=" + std::to_string(uv[i][1]);
        expectNear(out[i].at("Ci"), V3{halvings, x, sum}, what);
        expectNear(out[i].at("Oi"), V3{down, k, 0}, what);
    }
}

TEST_F(CodegenGlsl, BreakAndContinueAcrossNestedLoops) {
    // `continue 2` ends the inner loop and the rest of the outer body;
    // `break 2` leaves both loops; plain break/continue act on the inner one.
    const std::string rsl = R"(
surface jumps()
{
    float stop = u * 20, skip = v * 10;
    float i, j, inner = 0, outer = 0, tail = 0;
    for (i = 0; i < 6; i += 1) {
        for (j = 0; j < 6; j += 1) {
            if (j > i) continue 2;
            if (i + j >= stop) break 2;
            if (j == skip) continue;
            inner += 1;
        }
        outer += 1;
    }
    float k = 0, w = 0;
    while (k < 4) {
        k += 1;
        float m = 0;
        while (1) {
            m += 1;
            if (m > k) break;
            if (m == 2) continue;
            w += 1;
        }
        if (k == 3) break;
    }
    Ci = color(inner, outer, i * 10 + j);
    Oi = color(k, w, tail);
}
)";
    std::vector<Values> samples;
    std::vector<std::array<float, 2>> uv;
    for (float u : {0.0f, 0.1f, 0.25f, 0.4f, 0.6f, 1.0f})
        for (float v : {0.0f, 0.1f, 0.2f, 0.3f, 0.95f}) {
            uv.push_back({u, v});
            samples.push_back({{"u", {u}}, {"v", {v}}});
        }
    const auto out = run(rsl, samples);
    for (size_t s = 0; s < out.size(); ++s) {
        const float stop = uv[s][0] * 20, skip = uv[s][1] * 10;
        float i, j = 0, inner = 0, outer = 0;
        for (i = 0; i < 6; i += 1) {
            bool continueOuter = false, breakOuter = false;
            for (j = 0; j < 6; j += 1) {
                if (j > i) { continueOuter = true; break; }
                if (i + j >= stop) { breakOuter = true; break; }
                if (j == skip) continue;
                inner += 1;
            }
            if (breakOuter) break;
            if (continueOuter) continue;
            outer += 1;
        }
        float k = 0, w = 0;
        while (k < 4) {
            k += 1;
            float m = 0;
            while (true) {
                m += 1;
                if (m > k) break;
                if (m == 2) continue;
                w += 1;
            }
            if (k == 3) break;
        }
        const std::string what = "stop=" + std::to_string(stop) + " skip=" + std::to_string(skip);
        expectNear(out[s].at("Ci"), V3{inner, outer, i * 10 + j}, what);
        expectNear(out[s].at("Oi"), V3{k, w, 0}, what);
    }
}

// ------------------------------------------------------------ functions

TEST_F(CodegenGlsl, UserFunctionsReturnValues) {
    const std::string rsl = R"(
float sq(float x) { return x * x; }
color mix2(color a, b; float t) { return a * (1 - t) + b * t; }
float sign2(float x)
{
    if (x < 0) return -1;
    if (x == 0) return 0;
    return 1;
}
vector twice(vector x) { return 2 * x; }
surface funcs()
{
    Ci = mix2(color(1, 0, 0), color(0, 1, 1), u) + sq(v);
    vector t = twice(vector(P));
    Oi = color(sign2(u - 0.5) + 10 * sign2(v - 0.5), xcomp(t), sq(sq(zcomp(t))));
}
)";
    std::vector<Values> samples;
    std::vector<std::array<float, 2>> uv;
    for (float u : {0.0f, 0.5f, 0.8f})
        for (float v : {0.2f, 0.5f, 0.9f}) {
            uv.push_back({u, v});
            samples.push_back({{"u", {u}}, {"v", {v}}, {"P", {u, v, 0.5f}}});
        }
    const auto out = run(rsl, samples);
    auto sign2 = [](double x) { return x < 0 ? -1.0 : x == 0 ? 0.0 : 1.0; };
    for (size_t i = 0; i < out.size(); ++i) {
        const double u = uv[i][0], v = uv[i][1];
        expectNear(out[i].at("Ci"), V3{1 - u + v * v, u + v * v, u + v * v}, "mix2/sq");
        expectNear(out[i].at("Oi"), V3{sign2(u - 0.5) + 10 * sign2(v - 0.5), 2 * u, 1.0}, "sign2/twice");
    }
}

TEST_F(CodegenGlsl, NestedFunctionsWithOutputFormalsAndCaptures) {
    const std::string rsl = R"(
surface nested(float Kd = 0.5)
{
    float total = 1;
    color tint = color(1, 2, 3);
    void addTo(output float acc; float x)
    {
        acc += x * Kd;   /* a shader parameter of the enclosing shader */
        total += 1;      /* a local of the enclosing shader, written */
    }
    float twice(float x) { return 2 * x; }
    void both(output float a; output color c)
    {
        float inner = 3;
        void deeper(output float z) { z = inner * total; }  /* two levels of capture */
        deeper(a);
        c = tint * a;
    }
    float r = 0;
    addTo(r, u);
    addTo(r, twice(v));
    float a = 0;
    color c = 0;
    both(a, c);
    Ci = color(r, total, twice(twice(u)));
    Oi = c;
}
)";
    std::vector<Values> samples;
    std::vector<std::array<float, 2>> uv = {{0.25f, 0.5f}, {1, 2}, {-3, 0.125f}};
    for (auto x : uv) samples.push_back({{"u", {x[0]}}, {"v", {x[1]}}});
    for (double Kd : {0.5, 2.0}) {
        StageRunOptions o;
        if (Kd != 0.5) o.uniforms["Kd"] = {float(Kd)};
        const auto out = run(rsl, samples, o);
        for (size_t i = 0; i < out.size(); ++i) {
            const double u = uv[i][0], v = uv[i][1];
            const double r = u * Kd + 2 * v * Kd, total = 3;
            expectNear(out[i].at("Ci"), V3{r, total, 4 * u}, "Kd=" + std::to_string(Kd));
            const double a = 3 * total;
            expectNear(out[i].at("Oi"), V3{a, 2 * a, 3 * a}, "both/deeper");
        }
    }
}

// A nested function that calls another passes along what the callee captures (through externs
// or plain use), though it never names those variables itself.
TEST_F(CodegenGlsl, CapturesPassThroughCallsOfNestedFunctions) {
    const std::string rsl = R"(
surface through(float Kd = 1)
{
    float x = u;
    float outer(float y)
    {
        float inner(float z) { extern float x; return x * z; }
        return inner(y);
    }
    float other(float w) { return outer(w) * 2; }
    color c = 0;
    float setC() { extern color c; extern float x; c = color(x, 2 * x, Kd); return x; }
    float q = setC();
    Ci = color(other(v), q, 0) + c;
    Oi = 1;
}
)";
    std::vector<Values> samples;
    std::vector<std::array<float, 2>> uv = {{0.25f, 0.5f}, {1, 2}, {-3, 0.125f}};
    for (auto x : uv) samples.push_back({{"u", {x[0]}}, {"v", {x[1]}}});
    const auto out = run(rsl, samples, {});
    for (size_t i = 0; i < out.size(); ++i) {
        const double u = uv[i][0], v = uv[i][1];
        expectNear(out[i].at("Ci"), V3{2 * u * v + u, u + 2 * u, 1.0}, "sample " + std::to_string(i));
    }
}

// A uniform loop counter under a varying condition (Advanced RenderMan's fBm loops) and a uniform
// assigned in a varying if are made varying: each point counts its own iterations.
TEST_F(CodegenGlsl, UniformsAssignedUnderVaryingControlFlowAreMadeVarying) {
    const std::string rsl = R"(
surface promoted(uniform float octaves = 4)
{
    uniform float i;
    float acc = 0;
    for (i = 0; i < octaves && acc < u; i += 1)
        acc += 0.25;
    uniform float k = 0;
    if (v > 0.5) k = 1;
    Ci = color(acc, i, k);
    Oi = 1;
}
)";
    std::vector<Values> samples;
    std::vector<std::array<float, 2>> uv = {{0.1f, 0.25f}, {0.6f, 0.75f}, {3, 1}, {0, 0.6f}};
    for (auto x : uv) samples.push_back({{"u", {x[0]}}, {"v", {x[1]}}});
    const auto out = run(rsl, samples, {});
    for (size_t i = 0; i < out.size(); ++i) {
        const double u = uv[i][0], v = uv[i][1];
        double acc = 0, n = 0;
        for (n = 0; n < 4 && acc < u; n += 1) acc += 0.25;
        expectNear(out[i].at("Ci"), V3{acc, n, v > 0.5 ? 1.0 : 0.0}, "sample " + std::to_string(i));
    }
}

// A body variable named like a parameter hides it (aqsl accepts the shader): the parameter's
// value reaches the code before the variable, the variable's after.
TEST_F(CodegenGlsl, ABodyVariableHidesTheParameterOfItsName) {
    const std::string rsl = R"(
surface hides(float Kd = 0.25)
{
    float before = Kd;
    float Kd = 4;
    Ci = color(before, Kd, u);
    Oi = 1;
}
)";
    for (double Kd : {0.25, 3.0}) {
        StageRunOptions o;
        o.uniforms["Kd"] = {float(Kd)};
        const auto out = run(rsl, {{{"u", {0.5f}}}}, o);
        ASSERT_EQ(out.size(), 1u);
        expectNear(out[0].at("Ci"), V3{Kd, 4, 0.5}, "Kd=" + std::to_string(Kd));
    }
}

// ------------------------------------------------------------ arrays

TEST_F(CodegenGlsl, ArraysLocalParametersAndUnsizedFormals) {
    const std::string rsl = R"(
float total(float x[]; float n)
{
    float s = 0, j;
    for (j = 0; j < n; j += 1) s += x[j] * (j + 1);
    return s;
}
surface arrays(float k[3] = {1, 2, 3}; color tints[2] = {color(1, 0, 0), color(0, 0.5, 1)})
{
    float a[5];
    float i;
    for (i = 0; i < 5; i += 1) a[i] = i * i + u;
    float b[2] = {v, 2 * v};
    Ci = color(total(a, 5), total(k, 3), total(b, 2));
    Oi = tints[floor(v * 2)] * a[4] + k[2];
}
)";
    std::vector<Values> samples;
    std::vector<std::array<float, 2>> uv = {{0, 0.25f}, {0.5f, 0.75f}, {2, 0.1f}};
    for (auto x : uv) samples.push_back({{"u", {x[0]}}, {"v", {x[1]}}});
    for (bool override : {false, true}) {
        StageRunOptions o;
        std::array<double, 3> k{1, 2, 3};
        if (override) {
            o.uniforms["k"] = {-1, 0.5f, 4};
            k = {-1, 0.5, 4};
        }
        const auto out = run(rsl, samples, o);
        for (size_t s = 0; s < out.size(); ++s) {
            const double u = uv[s][0], v = uv[s][1];
            double a[5], ta = 0;
            for (int i = 0; i < 5; ++i) a[i] = i * i + u, ta += a[i] * (i + 1);
            const double tk = k[0] + 2 * k[1] + 3 * k[2], tb = v + 2 * (2 * v);
            expectNear(out[s].at("Ci"), V3{ta, tk, tb}, override ? "overridden k" : "default k");
            const V3 tint = std::floor(v * 2) == 0 ? V3{1, 0, 0} : V3{0, 0.5, 1};
            expectNear(out[s].at("Oi"), add(scale(tint, a[4]), {k[2], k[2], k[2]}), "tints[]");
        }
    }
}

// ------------------------------------------------------------ matrices

TEST_F(CodegenGlsl, MatrixConstructionCompProductDivisionPromotion) {
    // comp(m, r, c) for every r, c (u = r, v = c): RSL lists matrices row by row.
    const std::string rsl = R"(
surface matrices()
{
    matrix A = matrix(2, 0, 1, 3,  0, 1, 0, 4,  1, 0, 3, 5,  0, 0, 0, 1);
    matrix B = matrix(1, 2, 3, 4,  5, 6, 7, 8,  9, 10, 11, 12,  13, 14, 15, 16);
    matrix C = 3;
    matrix D = A / A;
    Ci = color(comp(A, u, v), comp(B, u, v), comp(A * B, u, v));
    Oi = color(comp(C, u, v), comp(D, u, v), comp(B * 2, u, v) + comp(C * B, u, v));
}
)";
    const M4 A{2, 0, 1, 3, 0, 1, 0, 4, 1, 0, 3, 5, 0, 0, 0, 1};
    M4 B;
    for (int i = 0; i < 16; ++i) B[i] = i + 1;
    const M4 AB = mul(A, B);
    std::vector<Values> samples;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) samples.push_back({{"u", {float(r)}}, {"v", {float(c)}}});
    const auto out = run(rsl, samples);
    for (size_t i = 0; i < out.size(); ++i) {
        const int r = int(i) / 4, c = int(i) % 4;
        const std::string what = "comp(m, " + std::to_string(r) + ", " + std::to_string(c) + ")";
        expectNear(out[i].at("Ci"), V3{A[i], B[i], AB[i]}, what);
        const double id = r == c ? 1 : 0;
        expectNear(out[i].at("Oi"), V3{3 * id, id, 2 * B[i] + 3 * B[i]}, what, 1e-4);
    }
}

TEST_F(CodegenGlsl, MatrixTransformsRowVectors) {
    // transform(m, p) is p * m with p a row vector (w = 1): the translation is row 3.
    const std::string rsl = R"(
surface xform()
{
    matrix M = matrix(0, 1, 0, 0,  -1, 0, 0, 0,  0, 0, 2, 0,  10, 20, 30, 1);
    point Q = transform(M, P);
    vector w = vtransform(M, vector(P));
    Ci = color(xcomp(Q), ycomp(Q), zcomp(Q));
    Oi = color(xcomp(w), ycomp(w), zcomp(w));
}
)";
    const M4 M{0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 2, 0, 10, 20, 30, 1};
    const std::vector<V3> points = {{1, 2, 3}, {-0.5, 0, 4}};
    std::vector<Values> samples;
    for (V3 p : points) samples.push_back({{"P", f3(p)}});
    const auto out = run(rsl, samples);
    for (size_t i = 0; i < out.size(); ++i) {
        const V3 p = points[i];
        V3 q{}, w{};
        for (int c = 0; c < 3; ++c) {
            for (int r = 0; r < 3; ++r) q[c] += p[r] * M[4 * r + c], w[c] += p[r] * M[4 * r + c];
            q[c] += M[12 + c];
        }
        expectNear(out[i].at("Ci"), q, "transform(M, P)");
        expectNear(out[i].at("Oi"), w, "vtransform(M, P)");
    }
}

// ------------------------------------------------------------ casts and spaces

TEST_F(CodegenGlsl, TripleCastsHsvAndSpaces) {
    const std::string rsl = R"(
surface casts()
{
    if (s == 0) {
        vector d = vector(P);
        normal n = normal(d);
        point q = point(n);
        Ci = color(xcomp(q), ycomp(q), zcomp(q));
        Oi = color(P);
    } else if (s == 1) {
        point w = point "world" (xcomp(P), ycomp(P), zcomp(P));  /* identity in the default harness */
        point t = transform("world", P);
        Ci = color(xcomp(w), ycomp(w), zcomp(w));
        Oi = color(xcomp(t), ycomp(t), zcomp(t));
    } else {
        Ci = color "hsv" (u, v, 0.8);
        Oi = color "rgb" (u, v, 0.8);
    }
}
)";
    const V3 P{1.5, -2, 3.25};
    std::vector<Values> samples = {{{"s", {0}}, {"P", f3(P)}}, {{"s", {1}}, {"P", f3(P)}}};
    std::vector<std::array<double, 2>> hs;
    for (double h : {0.0, 0.1, 0.3, 0.45, 0.6, 0.75, 0.95})
        for (double sat : {0.0, 0.5, 1.0}) {
            hs.push_back({h, sat});
            samples.push_back({{"s", {2}}, {"u", {float(h)}}, {"v", {float(sat)}}});
        }
    const auto out = run(rsl, samples);
    if (out.empty()) return;
    expectNear(out[0].at("Ci"), P, "point(normal(vector(P)))");
    expectNear(out[0].at("Oi"), P, "color(P)");
    expectNear(out[1].at("Ci"), P, "point \"world\" (P)");
    expectNear(out[1].at("Oi"), P, "transform(\"world\", P)");
    for (size_t i = 0; i < hs.size(); ++i) {
        const std::string what = "color \"hsv\" (" + std::to_string(hs[i][0]) + ", " + std::to_string(hs[i][1]) + ", 0.8)";
        expectNear(out[2 + i].at("Ci"), hsvToRgb(hs[i][0], hs[i][1], 0.8), what, 1e-5);
        expectNear(out[2 + i].at("Oi"), V3{hs[i][0], hs[i][1], 0.8}, "color \"rgb\"");
    }
}

// ------------------------------------------------------------ strings

TEST_F(CodegenGlsl, UniformStringParametersCompareByIds) {
    const std::string rsl = R"(
surface strings(string mode = "abc"; string other = "def")
{
    if (mode == "abc") Ci = 1;
    else if (mode == "def") Ci = 2;
    else if (mode == other) Ci = 4;
    else Ci = 3;
    Oi = (mode != "abc") ? 1 : 0;
}
)";
    const std::vector<Values> one = {{}};
    struct Case {
        std::map<std::string, std::string> strings;
        double ci, oi;
    };
    const std::vector<Case> cases = {
        {{}, 1, 0},
        {{{"mode", "def"}}, 2, 1},
        {{{"mode", "zzz"}}, 3, 1},                     // a value absent from the table: appended
        {{{"mode", "zzz"}, {"other", "zzz"}}, 4, 1},  // equal strings, equal ids
    };
    for (const Case& c : cases) {
        StageRunOptions o;
        o.strings = c.strings;
        const auto out = run(rsl, one, o);
        if (out.empty()) continue;
        const std::string what = c.strings.empty() ? "defaults" : "mode=" + c.strings.at("mode");
        expectNear(out[0].at("Ci"), V3{c.ci, c.ci, c.ci}, what);
        expectNear(out[0].at("Oi"), V3{c.oi, c.oi, c.oi}, what);
    }
}

TEST_F(CodegenGlsl, MatchAndConcatAreBindTimeStringCalls) {
    const std::string rsl = R"(
surface calls(string mode = "abc")
{
    float m = match("a.*", mode);
    string c = concat(mode, "x");
    Ci = m;
    Oi = (c == "abcx") ? 1 : 0;
}
)";
    shadetree::test::CompiledRsl compiled = shadetree::test::compileRsl(rsl);
    ASSERT_TRUE(compiled.ok) << compiled.diagnostics;
    const nlohmann::json& calls = compiled.reflections.at(0).at("stringCalls");
    ASSERT_EQ(calls.size(), 2u) << calls.dump();
    EXPECT_EQ(calls[0]["function"], "match");
    EXPECT_EQ(calls[0]["index"], 0);
    EXPECT_EQ(calls[0]["call"], "match(\"a.*\", mode)");
    EXPECT_EQ(calls[1]["function"], "concat");
    EXPECT_EQ(calls[1]["index"], 1);
    EXPECT_EQ(calls[1]["call"], "concat(mode, \"x\")");
    bool listed = false;
    for (const auto& m : compiled.reflections[0]["uniformBlock"]["compilerMembers"])
        listed |= m["name"] == "rsl_stringCall";
    EXPECT_TRUE(listed) << compiled.reflections[0]["uniformBlock"].dump();

    // The stage reads the results the renderer computed: rsl_stringCall[k].
    const std::vector<std::string>& table = compiled.backEnd.shaders.at(0).assembled.module.strings;
    const auto abcx = std::find(table.begin(), table.end(), "abcx");
    ASSERT_NE(abcx, table.end()) << "the literal \"abcx\" is not in the string table";
    const int abcxId = int(abcx - table.begin());
    for (int matched : {0, 1})
        for (int concatId : {abcxId, 0}) {
            StageRunOptions o;
            o.stringCalls = {matched, concatId};
            const auto out = run(rsl, {{}}, o);
            if (out.empty()) continue;
            const double oi = concatId == abcxId;
            expectNear(out[0].at("Ci"), V3{double(matched), double(matched), double(matched)}, "match result");
            expectNear(out[0].at("Oi"), V3{oi, oi, oi}, "concat result compared with \"abcx\"");
        }
}

// ------------------------------------------------------------ globals and parameters

TEST_F(CodegenGlsl, CiAndOiAreWritten) {
    const std::string rsl = R"(
surface matte2(float Kd = 0.75)
{
    Oi = Os;
    Ci = Os * Cs * Kd;
}
)";
    const std::vector<V3> cs = {{1, 0.5, 0.25}, {0, 1, 2}}, os = {{1, 1, 1}, {0.5, 0.25, 0}};
    std::vector<Values> samples;
    for (size_t i = 0; i < cs.size(); ++i) samples.push_back({{"Cs", f3(cs[i])}, {"Os", f3(os[i])}});
    const auto out = run(rsl, samples);
    for (size_t i = 0; i < out.size(); ++i) {
        V3 want;
        for (int c = 0; c < 3; ++c) want[c] = os[i][c] * cs[i][c] * 0.75;
        expectNear(out[i].at("Ci"), want, "Ci = Os * Cs * Kd");
        expectNear(out[i].at("Oi"), os[i], "Oi = Os");
    }
}

TEST_F(CodegenGlsl, ShaderParameterDefaults) {
    const std::string rsl = R"(
surface defaults(float a = 0.25;
                 float b = a * 4 + 1;
                 color c = color(1, 0.5, 0.125);
                 color d = 0.5;
                 vector e = (0.1, 0.2, 0.3);
                 point f = point "shader" (1, 2, 3);
                 varying float g = 7)
{
    Ci = c * a + d * b + color(g, 0, 0);
    Oi = color(xcomp(e), ycomp(e), zcomp(e)) + color(xcomp(f), ycomp(f), zcomp(f));
}
)";
    // Defaults: b and c and f are computed by the shader; a, d, e are constants.
    {
        const auto out = run(rsl, {{{"g", {0.5f}}}});
        if (!out.empty()) {
            const double a = 0.25, b = a * 4 + 1;
            expectNear(out[0].at("Ci"), V3{1 * a + 0.5 * b + 0.5, 0.5 * a + 0.5 * b, 0.125 * a + 0.5 * b}, "defaults");
            expectNear(out[0].at("Oi"), V3{1.1, 2.2, 3.3}, "defaults of e and f");
        }
    }
    // Overrides: a changes b's computed default; c set explicitly.
    {
        StageRunOptions o;
        o.uniforms["a"] = {2};
        o.uniforms["c"] = {0, 1, 0};
        o.uniforms["e"] = {-1, -2, -3};
        const auto out = run(rsl, {{{"g", {0}}}}, o);
        if (!out.empty()) {
            const double a = 2, b = a * 4 + 1;
            expectNear(out[0].at("Ci"), V3{0.5 * b, a + 0.5 * b, 0.5 * b}, "a=2, c=(0,1,0)");
            expectNear(out[0].at("Oi"), V3{0, 0, 0}, "e=-f");
        }
    }
}

// ------------------------------------------------------------ lights

TEST_F(CodegenGlsl, IlluminateWithACone) {
    const std::string rsl = R"(
light spot(float intensity = 2;
           color lightcolor = color(1, 0.5, 0.25);
           point from = point "shader" (0, 0, 0);
           vector axis = (0, 0, 1);
           float angle = 0.5)
{
    illuminate(from, axis, angle) {
        Cl = intensity * lightcolor / (L . L);
    }
}
)";
    const std::vector<V3> ps = {{0, 0, 5}, {0.5, -0.5, 3}, {1, 0, 1}, {5, 0, 1}, {0, 0, -2}, {0.2, 0.3, 0.9}};
    std::vector<Values> samples;
    for (V3 p : ps) samples.push_back({{"Ps", f3(p)}});
    for (bool moved : {false, true}) {
        StageRunOptions o;
        V3 from{0, 0, 0};
        if (moved) {
            from = {0, 0, -1};
            o.uniforms["from"] = f3(from);
        }
        const auto out = run(rsl, samples, o, "light");
        for (size_t i = 0; i < out.size(); ++i) {
            const V3 L = sub(ps[i], from);
            const double cosAngle = dot(normalize(L), V3{0, 0, 1});
            ASSERT_GT(std::abs(cosAngle - std::cos(0.5)), 1e-3) << "a sample on the cone's edge";
            const bool inside = cosAngle > std::cos(0.5);
            const std::string what = "Ps=(" + std::to_string(ps[i][0]) + ", " + std::to_string(ps[i][1]) + ", " +
                                     std::to_string(ps[i][2]) + ")" + (moved ? " from (0,0,-1)" : "");
            expectNear(out[i].at("lit"), std::vector<double>{inside ? 1.0 : 0.0}, what + ": lit");
            expectNear(out[i].at("L"), L, what + ": L = Ps - from");
            const double k = inside ? 2 / dot(L, L) : 0;
            expectNear(out[i].at("Cl"), V3{k, 0.5 * k, 0.25 * k}, what + ": Cl");
        }
    }
}

TEST_F(CodegenGlsl, SolarAndAmbientLights) {
    const std::string sun = R"(
light sun(vector dir = (0, 0, 1); color c = color(0.5, 1, 2))
{
    solar(dir, 0) {
        Cl = c;
    }
}
)";
    const auto out = run(sun, {{{"Ps", {1, 2, 3}}}, {{"Ps", {-4, 0, 9}}}}, {}, "light");
    for (const Values& v : out) {
        expectNear(v.at("lit"), std::vector<double>{1}, "solar: lit");
        expectNear(v.at("L"), V3{0, 0, 1}, "solar: L = axis");
        expectNear(v.at("Cl"), V3{0.5, 1, 2}, "solar: Cl");
    }
    const std::string amb = R"(
light amb(float intensity = 0.3)
{
    Cl = intensity * color(1, 2, 3);
}
)";
    const auto out2 = run(amb, {{{"Ps", {1, 2, 3}}}}, {}, "light");
    if (!out2.empty()) {
        EXPECT_TRUE(last.reflection.value("ambient", false)) << last.reflection.dump();
        // An ambient light always yields its Cl (the emitter writes lit = true for it; ambient()
        // picks it out by the reflection's "ambient", not by lit).
        expectNear(out2[0].at("lit"), std::vector<double>{1}, "ambient light: lit");
        expectNear(out2[0].at("Cl"), V3{0.3, 0.6, 0.9}, "ambient light: Cl");
    }
}

TEST_F(CodegenGlsl, IlluminanceSeesTheDefaultDistantLight) {
    // The default harness: one distant light whose L (light to surface) is
    // (0, 0, 1) and Cl = 1; the surface sees L from itself to the light.
    const std::string rsl = R"(
surface lit()
{
    vector Ls = 0;
    color C = 0;
    float n = 0;
    illuminance(P, N, PI / 2) {
        Ls += L;
        C += Cl;
        n += 1;
    }
    Ci = color(xcomp(Ls), ycomp(Ls), zcomp(Ls));
    Oi = color(comp(C, 0), n, comp(diffuse(N), 0));
}
)";
    const std::vector<V3> normals = {{0, 0, -1}, {1, 0, -1}, {0, 0, 1}, {0.3, -0.4, -2}, {1, 1, 0.5}, {0, 2, -0.1}};
    std::vector<Values> samples;
    for (V3 n : normals) samples.push_back({{"N", f3(n)}, {"P", {0, 0, 5}}});
    const auto out = run(rsl, samples);
    for (size_t i = 0; i < out.size(); ++i) {
        const V3 Nn = normalize(normals[i]);
        const bool seen = dot(Nn, V3{0, 0, -1}) > 0;  // within 90 degrees of N
        const std::string what = "N=(" + std::to_string(normals[i][0]) + ", " + std::to_string(normals[i][1]) +
                                 ", " + std::to_string(normals[i][2]) + ")";
        expectNear(out[i].at("Ci"), seen ? V3{0, 0, -1} : V3{0, 0, 0}, what + ": L seen by the surface");
        const double diffuse = std::max(0.0, -Nn[2]);
        expectNear(out[i].at("Oi"), V3{seen ? 1.0 : 0.0, seen ? 1.0 : 0.0, diffuse}, what + ": Cl, count, diffuse");
    }
}

// ------------------------------------------------------------ derivative sites

TEST_F(CodegenGlsl, DerivativeSitesStoredAtTopLevelNotInLoops) {
    const std::string rsl = R"(
surface sites()
{
    Ci = texture("top.tex", s, t);
    uniform float i;
    for (i = 0; i < 2; i += 1)
        Oi += texture("loop.tex", s, t);
}
)";
    shadetree::test::CompiledRsl compiled = shadetree::test::compileRsl(rsl);
    ASSERT_TRUE(compiled.ok) << compiled.diagnostics;
    const nlohmann::json& sites = compiled.reflections.at(0).at("derivativeSites");
    ASSERT_EQ(sites.size(), 2u) << sites.dump(2);
    EXPECT_EQ(sites[0]["call"], "texture(\"top.tex\", s, t)");
    EXPECT_TRUE(sites[0]["stored"].get<bool>()) << sites.dump(2);
    EXPECT_FALSE(sites[0].contains("reason"));
    EXPECT_EQ(sites[1]["call"], "texture(\"loop.tex\", s, t)");
    EXPECT_FALSE(sites[1]["stored"].get<bool>()) << sites.dump(2);
    ASSERT_TRUE(sites[1].contains("reason"));
    EXPECT_FALSE(sites[1]["reason"].get<std::string>().empty());

    // The lighting pass reads the stored site from its record ("site0") and
    // computes the other one (a 1x1 white texture in the default harness).
    const auto out = run(rsl, {{{"site0", {0.25f, 0.5f, 0.75f}}, {"s", {0.3f}}, {"t", {0.6f}}}});
    if (!out.empty()) {
        expectNear(out[0].at("Ci"), V3{0.25, 0.5, 0.75}, "the stored site's value");
        expectNear(out[0].at("Oi"), V3{2, 2, 2}, "two lookups of a white texture in the loop");
    }
}


// ------------------------------------------------------------ fallbacks

// Without rays, the RISpec's answers: trace() 0, gather's else branch,
// occlusion() and indirectdiffuse() 0, visibility() 1, raylevel() 0; and
// message passing in the default harness finds nothing (returns 0, leaves v).
TEST_F(CodegenGlsl, RayTracingAndMessagePassingFallbacks) {
    const std::vector<std::string> cases = {
        "Ci = trace(P, N) + color(0.25);",
        "color c = 0; gather(\"illuminance\", P, N, 0.5, 8) { c = 1; } else { c = color(0.5, 0.25, 0.125); } Ci = c;",
        "Ci = color(occlusion(P, N, 16) + 0.5);",
        "Ci = indirectdiffuse(P, N, 16) + color(0.75);",
        "Ci = visibility(P, P + N);",
        "Ci = color(raylevel() + isshadowray() + 0.375);",
        "float k = 0.625; float found = surface(\"Kd\", k); Ci = color(found, k, 0);",
        "color c = color(0.5); float found = attribute(\"user:tint\", c); Ci = c + color(found);",
        // rayinfo: the camera ray's depth is 0 (known), its origin unknown (value left as it was).
        "float d = 7; point o = 3; float k = rayinfo(\"depth\", d); float u = rayinfo(\"origin\", o);"
        " Ci = color(d + 0.125, k, u + xcomp(o));",
    };
    const std::vector<V3> want = {{0.25, 0.25, 0.25}, {0.5, 0.25, 0.125}, {0.5, 0.5, 0.5}, {0.75, 0.75, 0.75},
                                  {1, 1, 1},          {0.375, 0.375, 0.375}, {0, 0.625, 0}, {0.5, 0.5, 0.5},
                                  {0.125, 1, 3}};
    const auto out = run(caseShader("", "", cases), caseSamples(cases.size(), {{"P", {1, 2, 3}}, {"N", {0, 0, 1}}}));
    for (size_t k = 0; k < out.size(); ++k) expectNear(out[k].at("Ci"), want[k], cases[k]);
}

}  // namespace
}  // namespace shadetree::vk

// The matrix prelude on the GPU (lavapipe in CI) against the double-precision
// reference (tests/support/matrix_reference.h): determinant, translate,
// rotate (both forms), scale and the inverse behind matrix division, over
// random, integer, singular and badly scaled matrices, rotations by 0, 2*pi
// and large angles, and zero-length axes.
//
// Tolerances (float32, kU = 2^-23):
//   products (translate, scale, the R * m of rotate): the standard bound of
//     a rounded dot product, 8 kU * sum |x_ik| |m_kj| per element.
//   rotation matrices: Vulkan bounds sin and cos only to 2^-11 absolute (in
//     [-pi, pi], where the prelude reduces angles), so each rotation entry
//     may be off by about 3 * 2^-11 (1 - c and the products add little).
//   determinant: 32 kU * the product of the rows' lengths (Hadamard's bound
//     on the determinant, which bounds every term of the expansion).
//   inverse: 64 kU * cond(m) * max |inverse entry|, cond the Frobenius
//     condition number, the usual first-order bound.
//   Singular matrices: determinant exactly 0 where the float expansion
//     cancels exactly (integer entries), and the inverse is the zero matrix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "compiler/backend/prelude.h"
#include "compiler/frontend/builtins.h"
#include "compiler/glsl_abi.h"
#include "runtime/vk/compute.h"
#include "tests/support/matrix_reference.h"
#include "vk_test_support.h"

namespace shadetree::vk {
namespace {

namespace ref = shadetree::test;
using ref::Mat4;
using ref::Vec3;
using sl::BuiltinFamily;

constexpr double kU = 0x1p-23;
constexpr double kTrig = 3 * 0x1p-11;

// A GLSL mat4 in memory: column c, row r at [c * 4 + r] holds RSL's
// comp(m, r, c).
struct Input {
    float m[16];
    float x[4], y[4], z[4];
};
struct Output {
    float r[16];
    float s[4];
};

void pack(const Mat4& m, float out[16]) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[c * 4 + r] = float(m[r][c]);
}
Mat4 unpack(const float in[16]) {
    Mat4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[r][c] = in[c * 4 + r];
    return m;
}
Mat4 rounded(const Mat4& m) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] = double(float(m[i][j]));
    return r;
}
Vec3 vec(const float v[4]) { return {v[0], v[1], v[2]}; }

std::string shader(const std::vector<std::string>& items, const std::string& body) {
    return "#version 450\nlayout(local_size_x = 64) in;\n"
           "struct Input { mat4 m; vec4 x; vec4 y; vec4 z; };\n"
           "struct Output { mat4 r; vec4 s; };\n"
           "layout(std430, binding = 0) readonly buffer Inputs { Input inputs[]; };\n"
           "layout(std430, binding = 1) writeonly buffer Outputs { Output outputs[]; };\n" +
           sl::glslAbiPrologue() + sl::preludeFunctions(BuiltinFamily::Matrix, items) +
           "void main()\n{\n    uint i = gl_GlobalInvocationID.x;\n"
           "    mat4 m = inputs[i].m;\n    vec4 x = inputs[i].x, y = inputs[i].y, z = inputs[i].z;\n"
           "    mat4 r = mat4(0.0);\n    vec4 s = vec4(0.0);\n" +
           body + "\n    outputs[i] = Output(r, s);\n}\n";
}

// Matrices: random, rigid-plus-scale transforms, integer ones, badly scaled
// ones, and singular ones (a zero row, two equal rows, rank 2, all zero).
std::vector<Mat4> matrices() {
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> e(-3, 3), angle(-3, 3);
    std::uniform_int_distribution<int> whole(-4, 4);
    std::vector<Mat4> out;
    for (int i = 0; i < 200; ++i) {
        Mat4 m;
        for (auto& row : m)
            for (double& v : row) v = e(rng);
        out.push_back(rounded(m));
    }
    for (int i = 0; i < 100; ++i) {
        Mat4 m = ref::multiply(ref::scaleMatrix({e(rng) + 3.5, e(rng) + 3.5, e(rng) + 3.5}),
                               ref::rotationMatrix(angle(rng), {e(rng), e(rng), e(rng)}));
        out.push_back(rounded(ref::multiply(m, ref::translationMatrix({e(rng), e(rng), e(rng)}))));
    }
    for (int i = 0; i < 100; ++i) {
        Mat4 m;
        for (auto& row : m)
            for (double& v : row) v = whole(rng);
        out.push_back(m);
    }
    out.push_back(ref::identity4());
    out.push_back(ref::scaleMatrix({1e10, 1e-10, 1e5}));
    out.push_back(rounded(ref::scaleMatrix({1e-3, 1e3, 7})));
    Mat4 zero{};
    out.push_back(zero);
    for (int i = 0; i < 20; ++i) {
        Mat4 m;
        for (auto& row : m)
            for (double& v : row) v = whole(rng);
        Mat4 a = m, b = m, c = m;
        a[i % 4] = {0, 0, 0, 0};                 // a zero row
        b[(i + 1) % 4] = b[i % 4];               // two equal rows
        for (int k = 0; k < 4; ++k) c[k][3] = c[k][0] + c[k][1], c[k][2] = 2 * c[k][0];  // rank 2
        out.push_back(a);
        out.push_back(b);
        out.push_back(c);
    }
    return out;
}

bool isSingular(const Mat4& m) { return !ref::inverse4(m).has_value() || ref::determinant4(m) == 0.0; }

// 8 kU * sum_k |x_ik| |m_kj|: the bound of a float dot product.
double productTolerance(const Mat4& x, const Mat4& m, int i, int j, double entryError = 0) {
    double s = 0, e = 0;
    for (int k = 0; k < 4; ++k) s += std::abs(x[i][k]) * std::abs(m[k][j]), e += std::abs(m[k][j]);
    return 8 * kU * s + entryError * e + 1e-30;
}

class MatrixGlsl : public test::VkFixture {};

std::vector<Input> matrixInputs() {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> v(-5, 5), angle(-7, 7);
    std::vector<Input> out;
    const float specialAngles[] = {0.0f, float(2 * M_PI), float(-2 * M_PI), float(M_PI), float(M_PI / 2), 100.0f,
                                   -1000.0f, 12345.0f};
    int i = 0;
    for (const Mat4& m : matrices()) {
        Input in{};
        pack(m, in.m);
        for (int c = 0; c < 3; ++c) in.x[c] = v(rng), in.y[c] = v(rng), in.z[c] = v(rng);
        in.x[3] = i % 3 == 0 ? specialAngles[(i / 3) % 8] : angle(rng);
        if (i % 11 == 0) in.y[0] = in.y[1] = in.y[2] = 0;           // a zero axis
        if (i % 13 == 0) std::copy(in.y, in.y + 3, in.z);           // P0 == P1
        if (i % 17 == 0) in.x[0] = in.x[1] = in.x[2] = 0;           // zero translation / scale
        out.push_back(in);
        ++i;
    }
    return out;
}

TEST_F(MatrixGlsl, DeterminantAndInverse) {
    std::vector<Input> inputs = matrixInputs();
    auto r = runComputeArray<Output>(
        device, shader({"rsl_determinant_f_m", "rslmatrix_inverse"}, "s.x = rsl_determinant_f_m(m);\n    r = rslmatrix_inverse(m);"),
        inputs);
    ASSERT_TRUE(r.ok) << r.error;
    double worstDet = 0, worstInv = 0;
    int singular = 0;
    for (size_t j = 0; j < inputs.size(); ++j) {
        Mat4 m = unpack(inputs[j].m), got = unpack(r.values[j].r);
        double det = ref::determinant4(m);
        double hadamard = 1;
        for (const auto& row : m) {
            double n = 0;
            for (double v : row) n += v * v;
            hadamard *= std::sqrt(n);
        }
        double detTol = 32 * kU * hadamard + 1e-30;
        worstDet = std::max(worstDet, std::abs(r.values[j].s[0] - det) / detTol);
        EXPECT_NEAR(r.values[j].s[0], det, detTol) << "determinant of matrix " << j;
        if (isSingular(m)) {
            ++singular;
            // Exact integer entries: the expansion cancels exactly.
            EXPECT_EQ(r.values[j].s[0], 0.0f) << "matrix " << j;
            for (const auto& row : got)
                for (double v : row) EXPECT_EQ(v, 0.0) << "inverse of singular matrix " << j;
            continue;
        }
        Mat4 inv = *ref::inverse4(m);
        double nm = 0, ni = 0, maxInv = 0;
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
                nm += m[a][b] * m[a][b], ni += inv[a][b] * inv[a][b], maxInv = std::max(maxInv, std::abs(inv[a][b]));
        double tol = 64 * kU * std::sqrt(nm) * std::sqrt(ni) * maxInv;
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) {
                worstInv = std::max(worstInv, std::abs(got[a][b] - inv[a][b]) / tol);
                EXPECT_NEAR(got[a][b], inv[a][b], tol) << "inverse of matrix " << j << " entry " << a << "," << b;
            }
    }
    EXPECT_GE(singular, 60);
    std::printf("  determinant: worst error / tolerance = %.3g\n  inverse: worst error / tolerance = %.3g\n",
                worstDet, worstInv);
}

TEST_F(MatrixGlsl, TranslateScaleRotate) {
    std::vector<Input> inputs = matrixInputs();
    const char* body = R"(
    if (z.w == 0.0) r = rsl_translate_m_mv(m, x.xyz);
    else if (z.w == 1.0) r = rsl_scale_m_mp(m, x.xyz);
    else r = rsl_rotate_m_mfv(m, x.w, y.xyz);
    // The row-vector convention: a point through translate(identity, t).
    s.xyz = (vec4(y.xyz, 1.0) * rsl_translate_m_mv(mat4(1.0), x.xyz)).xyz;)";
    std::vector<Input> all;
    for (int op = 0; op < 3; ++op)
        for (Input in : inputs) {
            in.z[3] = float(op);
            all.push_back(in);
        }
    auto r = runComputeArray<Output>(device, shader({"rsl_translate_m_mv", "rsl_scale_m_mp", "rsl_rotate_m_mfv"}, body), all);
    ASSERT_TRUE(r.ok) << r.error;
    double worst[3] = {0, 0, 0};
    const char* names[] = {"translate", "scale", "rotate"};
    for (size_t j = 0; j < all.size(); ++j) {
        const Input& in = all[j];
        const int op = int(in.z[3]);
        Mat4 m = unpack(in.m), got = unpack(r.values[j].r);
        Vec3 t = vec(in.x), axis = vec(in.y);
        Mat4 x = op == 0 ? ref::translationMatrix(t) : op == 1 ? ref::scaleMatrix(t) : ref::rotationMatrix(in.x[3], axis);
        Mat4 want = op == 0 ? ref::translate(m, t) : op == 1 ? ref::scale(m, t) : ref::rotate(m, in.x[3], axis);
        const bool zeroAxis = op == 2 && axis == Vec3{0, 0, 0};
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) {
                double tol = zeroAxis ? 0 : productTolerance(x, m, a, b, op == 2 ? kTrig : 0);
                double diff = std::abs(got[a][b] - want[a][b]);
                if (tol > 0) worst[op] = std::max(worst[op], diff / tol);
                EXPECT_LE(diff, tol) << names[op] << " input " << j << " entry " << a << "," << b << ": GPU "
                                     << got[a][b] << ", reference " << want[a][b];
            }
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(r.values[j].s[c], in.y[c] + in.x[c], 2 * kU * (std::abs(in.y[c]) + std::abs(in.x[c])))
                << "translate(identity) moves a point by t";
    }
    for (int op = 0; op < 3; ++op) std::printf("  %s: worst error / tolerance = %.3g\n", names[op], worst[op]);
}

TEST_F(MatrixGlsl, RotatePointAboutALine) {
    std::vector<Input> inputs = matrixInputs();
    // Known cases: (1,0,0) a quarter turn about +z through the origin is
    // (0,1,0) (right-handed); about a line through (1,1,0) it is (2,1,0).
    for (auto [q, p0, p1] : std::vector<std::array<Vec3, 3>>{{Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 1}},
                                                             {Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 1, 5}}}) {
        Input in{};
        for (int c = 0; c < 3; ++c) in.x[c] = float(q[c]), in.y[c] = float(p0[c]), in.z[c] = float(p1[c]);
        in.x[3] = float(M_PI / 2);
        inputs.push_back(in);
    }
    auto r = runComputeArray<Output>(device, shader({"rsl_rotate_p_pfpp"}, "s.xyz = rsl_rotate_p_pfpp(x.xyz, x.w, y.xyz, z.xyz);"),
                                     inputs);
    ASSERT_TRUE(r.ok) << r.error;
    double worst = 0;
    for (size_t j = 0; j < inputs.size(); ++j) {
        const Input& in = inputs[j];
        Vec3 q = vec(in.x), p0 = vec(in.y), p1 = vec(in.z);
        Vec3 want = ref::rotatePoint(q, in.x[3], p0, p1);
        double d = 0, p = 0;
        for (int c = 0; c < 3; ++c) d += std::abs(q[c] - p0[c]), p += std::abs(p0[c]);
        // P0 == P1: Q itself, but through (Q - P0) + P0, two roundings.
        const double tol = p0 == p1 ? 4 * kU * (d + p) : kTrig * d + 16 * kU * (d + p);
        for (int c = 0; c < 3; ++c) {
            double diff = std::abs(r.values[j].s[c] - want[c]);
            if (tol > 0) worst = std::max(worst, diff / tol);
            EXPECT_LE(diff, tol) << "rotate(Q, angle, P0, P1) input " << j << " component " << c << ": GPU "
                                 << r.values[j].s[c] << ", reference " << want[c];
        }
    }
    const Output& quarter = r.values[inputs.size() - 2];
    EXPECT_NEAR(quarter.s[0], 0.0, 1e-3);
    EXPECT_NEAR(quarter.s[1], 1.0, 1e-3);
    EXPECT_NEAR(r.values.back().s[0], 2.0, 1e-3);
    EXPECT_NEAR(r.values.back().s[1], 1.0, 1e-3);
    std::printf("  rotate(point): worst error / tolerance = %.3g\n", worst);
}

// Every overload of the family is called by a test above (by its preludeName).
TEST(MatrixGlslCoverage, EveryOverloadIsTested) {
    const std::set<std::string> tested = {"rsl_determinant_f_m", "rsl_translate_m_mv", "rsl_rotate_p_pfpp",
                                          "rsl_rotate_m_mfv", "rsl_scale_m_mp"};
    int count = 0;
    for (const sl::BuiltinFunction& fn : sl::builtinTable().functions()) {
        if (fn.family != BuiltinFamily::Matrix) continue;
        for (const sl::BuiltinOverload& o : fn.overloads) {
            ++count;
            EXPECT_TRUE(tested.count(sl::preludeName(o))) << o.signature << " (" << sl::preludeName(o) << ")";
            EXPECT_NO_THROW(sl::preludeFunctions(BuiltinFamily::Matrix, {sl::preludeName(o)}));
        }
    }
    EXPECT_EQ(count, int(tested.size()));
    EXPECT_NO_THROW(sl::preludeFunctions(BuiltinFamily::Matrix, {"rslmatrix_inverse", "rslmatrix_rotation"}));
}

}  // namespace
}  // namespace shadetree::vk

// Tangents made for a normal map where a glTF mesh has none (runtime/gltf/tangents.h): on a
// latitude-longitude sphere, T follows increasing u (east) and cross(N, T) * w points up the
// image (decreasing v: north); a mirrored layout flips w.
#include "runtime/gltf/tangents.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

namespace shadetree::gltf {
namespace {

struct Sphere {
    std::vector<double> P, N, uv;
    std::vector<int> triangles;
    int columns = 32, rows = 16;
    int at(int i, int j) const { return j * (columns + 1) + i; }
};

// u = longitude / 2 pi (east), v = colatitude / pi (0 at the north pole: the image's top).
Sphere sphere(bool mirrored) {
    Sphere s;
    for (int j = 0; j <= s.rows; ++j)
        for (int i = 0; i <= s.columns; ++i) {
            const double u = double(i) / s.columns, v = double(j) / s.rows;
            const double phi = 2 * std::numbers::pi * u, theta = std::numbers::pi * v;
            const glm::dvec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            for (int k = 0; k < 3; ++k) s.P.push_back(p[k]), s.N.push_back(p[k]);
            s.uv.push_back(mirrored ? 1 - u : u);
            s.uv.push_back(v);
        }
    for (int j = 0; j < s.rows; ++j)
        for (int i = 0; i < s.columns; ++i)
            for (int k : {s.at(i, j), s.at(i, j + 1), s.at(i + 1, j), s.at(i + 1, j), s.at(i, j + 1), s.at(i + 1, j + 1)})
                s.triangles.push_back(k);
    return s;
}

void checkFrame(bool mirrored) {
    const Sphere s = sphere(mirrored);
    const std::vector<double> t = generateTangents(s.P, s.N, s.uv, s.triangles);
    ASSERT_EQ(t.size(), s.P.size() / 3 * 4);
    for (int j = 2; j <= s.rows - 2; ++j)  // away from the poles, where east and north degenerate
        for (int i = 1; i < s.columns; ++i) {
            const size_t v = size_t(s.at(i, j));
            const glm::dvec3 p(s.P[3 * v], s.P[3 * v + 1], s.P[3 * v + 2]), T(t[4 * v], t[4 * v + 1], t[4 * v + 2]);
            const double phi = 2 * std::numbers::pi * i / s.columns;
            const glm::dvec3 east(-std::sin(phi), 0, -std::cos(phi));  // dP/dlongitude, normalised
            const glm::dvec3 north = glm::normalize(glm::dvec3(0, 1, 0) - p * p.y);
            const glm::dvec3 along = mirrored ? -east : east;  // increasing u
            EXPECT_NEAR(glm::length(T), 1.0, 1e-9);
            EXPECT_NEAR(glm::dot(T, p), 0.0, 1e-9);
            EXPECT_GT(glm::dot(T, along), 0.995) << "vertex " << i << "," << j;
            const glm::dvec3 B = glm::cross(p, T) * t[4 * v + 3];
            EXPECT_GT(glm::dot(B, north), 0.995) << "vertex " << i << "," << j;
            EXPECT_EQ(t[4 * v + 3], mirrored ? -1.0 : 1.0);
        }
}

TEST(Tangents, FollowTheTextureOnASphere) { checkFrame(false); }
TEST(Tangents, AMirroredLayoutFlipsTheHandedness) { checkFrame(true); }

TEST(Tangents, NoTextureAreaStillGivesATangentOfTheNormal) {
    const std::vector<double> P = {0, 0, 0, 1, 0, 0, 0, 1, 0}, N = {0, 0, 1, 0, 0, 1, 0, 0, 1}, uv = {0, 0, 0, 0, 0, 0};
    const std::vector<double> t = generateTangents(P, N, uv, {0, 1, 2});
    for (size_t v = 0; v < 3; ++v) {
        EXPECT_NEAR(std::hypot(t[4 * v], t[4 * v + 1], t[4 * v + 2]), 1.0, 1e-12);
        EXPECT_NEAR(t[4 * v + 2], 0.0, 1e-12);  // orthogonal to N = +z
    }
}

}  // namespace
}  // namespace shadetree::gltf

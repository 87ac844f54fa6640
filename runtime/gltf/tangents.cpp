#include "runtime/gltf/tangents.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace shadetree::gltf {

std::vector<double> generateTangents(const std::vector<double>& positions, const std::vector<double>& normals,
                                     const std::vector<double>& uv, const std::vector<int>& triangles) {
    const size_t n = positions.size() / 3;
    std::vector<glm::dvec3> along(n, glm::dvec3(0.0)), up(n, glm::dvec3(0.0));
    auto P = [&](int i) { return glm::dvec3(positions[3 * size_t(i)], positions[3 * size_t(i) + 1], positions[3 * size_t(i) + 2]); };
    // v flipped: the bitangent is to point up the image, as normal maps' green channel does.
    auto UV = [&](int i) { return glm::dvec2(uv[2 * size_t(i)], 1.0 - uv[2 * size_t(i) + 1]); };
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const int v[3] = {triangles[t], triangles[t + 1], triangles[t + 2]};
        const glm::dvec3 e1 = P(v[1]) - P(v[0]), e2 = P(v[2]) - P(v[0]);
        const glm::dvec2 d1 = UV(v[1]) - UV(v[0]), d2 = UV(v[2]) - UV(v[0]);
        const double det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-20)) continue;  // no texture-space area
        const glm::dvec3 sdir = (e1 * d2.y - e2 * d1.y) / det, tdir = (e2 * d1.x - e1 * d2.x) / det;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a = P(v[(k + 1) % 3]) - P(v[k]), b = P(v[(k + 2) % 3]) - P(v[k]);
            const double la = glm::length(a), lb = glm::length(b);
            if (!(la > 0 && lb > 0)) continue;
            const double angle = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
            along[size_t(v[k])] += sdir * angle;
            up[size_t(v[k])] += tdir * angle;
        }
    }
    std::vector<double> out(n * 4, 0.0);
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3 N(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        glm::dvec3 T = along[i] - N * glm::dot(N, along[i]);
        if (!(glm::length(T) > 1e-12)) {  // no texture direction here: any tangent of the normal
            T = glm::cross(N, std::abs(N.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
        }
        T = glm::length(T) > 0 ? glm::normalize(T) : glm::dvec3(1, 0, 0);
        out[4 * i] = T.x, out[4 * i + 1] = T.y, out[4 * i + 2] = T.z;
        out[4 * i + 3] = glm::dot(glm::cross(N, T), up[i]) < 0 ? -1.0 : 1.0;
    }
    return out;
}

}  // namespace shadetree::gltf

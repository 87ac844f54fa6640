// Tangents for a normal map where a glTF mesh has none. The glTF spec asks
// for MikkTSpace's; no Debian package provides it, so these are the classic
// per-vertex tangents (each triangle's texture-space directions, weighted by
// the vertex's angle in it, made orthogonal to the normal), which agree with
// MikkTSpace's on smooth, unmirrored texture layouts and may differ at
// seams and mirrored islands (docs/gltf.md).
#pragma once

#include <vector>

namespace shadetree::gltf {

// Per vertex (x, y, z, w) as glTF's TANGENT: the direction of increasing u, and w the sign that
// makes cross(N, T) * w point up the image (decreasing v: glTF's v runs down it).
// `positions` and `normals` 3 numbers a vertex, `uv` 2, `triangles` 3 indices each.
std::vector<double> generateTangents(const std::vector<double>& positions, const std::vector<double>& normals,
                                     const std::vector<double>& uv, const std::vector<int>& triangles);

}  // namespace shadetree::gltf

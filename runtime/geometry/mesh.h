// Geometry: every RenderMan primitive of scene.h becomes a triangle mesh that
// carries what shading needs at each vertex, evaluated from the surface's own
// parameterisation (analytic for quadrics and patches): P, the normal, dPdu,
// dPdv, u, v, s, t and the primitive variables. The rasteriser interpolates
// them; the G-buffer stage differentiates them.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

#include "runtime/scene/scene.h"

namespace shadetree::geometry {

// A primitive variable on the mesh, one value of `components` floats per vertex
// (constant and uniform variables are repeated, so everything interpolates alike).
struct MeshVariable {
    std::string name;
    scene::ValueType type = scene::ValueType::Float;
    int components = 1;         // per array element
    int arraySize = 1;
    std::vector<float> values;  // vertexCount * components * arraySize
};

// Positions and vectors are in camera space (the shading space), computed in
// double precision and rounded once, so huge world coordinates stay accurate
// near the camera.
struct Mesh {
    std::vector<glm::vec3> P;
    std::vector<glm::vec3> N;      // the shading normal: given "N", else the surface's analytic normal
    std::vector<glm::vec3> Ng;     // the geometric normal (dPdu ^ dPdv, or the face normal)
    std::vector<glm::vec3> dPdu, dPdv;
    std::vector<float> u, v;       // the surface parameters
    std::vector<float> s, t;       // "s"/"t"/"st" when given, else u and v (RISpec default)
    std::vector<MeshVariable> variables;  // Cs, Os and user variables (not P, N, s, t, st)
    std::vector<uint32_t> indices;        // triangles, counter-clockwise seen from where N points
    // A polygon face index per triangle (uniform variables) and whether the
    // primitive's normals were flipped by Orientation/ReverseOrientation.
    std::vector<uint32_t> faceOfTriangle;
    bool flipped = false;  // N = -(dPdu x dPdv) in camera space (orientation vs handedness)

    size_t vertexCount() const { return P.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
};

// How finely to dice. Shading is per pixel sample (the G-buffer stage
// interpolates P, N, s, t from the vertices), so a surface is diced only as
// finely as its silhouette and the interpolation of P need: the mesh stays
// within maxChordError pixels of the surface and its interpolated P within
// maxSlideError of where (u, v) puts it, each part diced by its own curvature
// and projected size (docs/renderer.md, "Geometry").
// A displaced surface (its displacement shader moves P) is diced by length
// instead, as the tessellation stages that cut it further (at most 16 times an
// edge) expect: edges of about pixelsPerEdge * sqrt(shadingRate) pixels, and
// no coarser than the error bounds of the undisplaced surface allow.
struct Dicing {
    scene::Matrix objectToCamera{1.0};
    scene::Matrix cameraToRaster{1.0};  // projective: includes the perspective divide's matrix
    double maxChordError = 0.2;  // pixels between the mesh and the surface (silhouettes, depth)
    double maxSlideError = 0.5;  // pixels that interpolated P, s, t may slide along the surface
    bool displaced = false;             // dice by length (the rule below), not by error
    double shadingRate = 1.0;           // pixels of area per micropolygon
    double pixelsPerEdge = 16.0;
    int minSegments = 4;    // per parametric direction of a displaced surface piece
    int maxSegments = 512;  // per parametric direction of a surface piece, either rule
};

// A displaced surface's error bounds are shared: this part for the CPU's dice of the undisplaced
// surface (its flat triangles, which the tessellation stages interpolate and displace from), the
// rest for the tessellation stages' pieces of the displaced one.
constexpr double kDisplacedDiceShare = 0.5;

// Each message starts with where the primitive was asked for (messageLocation) and its kind:
// "scene.rib:12: PointsPolygons: ...".
struct TessellationResult {
    bool ok = false;
    std::string error;
    std::vector<std::string> warnings;
    Mesh mesh;
};

// "scene.rib:12: ": how the messages of a TessellationResult start.
std::string messageLocation(const scene::Primitive& primitive);

// Tessellates one primitive (a malformed one is an error, never a crash).
TessellationResult tessellate(const scene::Primitive& primitive, const Dicing& dicing);

// An object-space box that holds the whole surface: the quadric's extent, or the box of its
// control points where the surface lies within their convex hull (polygons, subdivision
// meshes, patches whose bases weigh every point non-negatively). None where that cannot be
// told cheaply (a basis that overshoots, such as catmull-rom, or a malformed primitive).
struct ObjectBound {
    glm::dvec3 lo, hi;
};
std::optional<ObjectBound> objectBound(const scene::Primitive& primitive);

}  // namespace shadetree::geometry

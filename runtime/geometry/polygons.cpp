// Polygon, GeneralPolygon, PointsPolygons, PointsGeneralPolygons.
//
// Orientation: the face normal is the Newell normal of the face's outer loop,
// numerically (p1 - p0) x (p2 - p0) for a triangle: the RISpec's "toward the
// viewer who sees the vertices clockwise" in RenderMan's left-handed camera
// space. It then goes through the same Frame rule as every surface.
//
// Parameterisation (RenderMan leaves polygon u, v open, so this one is ours):
// each face gets a planar frame. e1 is its first non-degenerate edge
// direction projected into the face plane, e2 = n x e1, so (e1, e2, n) is
// right-handed and e1 x e2 = n. With x, y the coordinates along e1, e2 from
// the first vertex and [xmin, xmax] x [ymin, ymax] the outer loop's bounds,
//     u = (x - xmin) / (xmax - xmin),  v = (y - ymin) / (ymax - ymin),
//     dPdu = (xmax - xmin) e1,          dPdv = (ymax - ymin) e2,
// so P(u, v) is affine on a planar face and dPdu, dPdv (and the renderer's
// Du/Dv chain rule) are exact: dPdu x dPdv points along the face normal.
// s, t default to this u, v unless "s"/"t"/"st" are given.
//
// Triangulation: ear clipping in the face plane (Debian ships no C++ earcut
// library: only python3-mapbox-earcut). Holes are first bridged into the
// outer loop (Eberly's "Triangulation by ear clipping": the rightmost hole
// vertex joined to a visible outer vertex, holes taken right to left), then
// ears are cut, a vertex being an ear when it is convex and no reflex vertex
// lies in its triangle. Collinear vertices are dropped without a triangle.
// A self-intersecting loop that leaves no ear is finished as a fan.
//
// Vertices are split per face corner (a face's flat normal and its own u, v),
// so "facevarying" needs nothing more. Storage classes: uniform one per face,
// varying = vertex one per point, facevarying one per corner (in loop order).
// A zero-area face of a mesh is skipped with a warning; a zero-area Polygon or
// a mesh with no area at all is an error.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "runtime/geometry/internal.h"

namespace shadetree::geometry::detail {

namespace {

struct Corner {
    dvec2 p;
    int local;  // index into the face's corner list
};

double cross2(const dvec2& a, const dvec2& b, const dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

double signedArea(const std::vector<Corner>& loop) {
    double a = 0.0;
    for (size_t i = 0; i < loop.size(); ++i) {
        const dvec2& p = loop[i].p;
        const dvec2& q = loop[(i + 1) % loop.size()].p;
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5 * a;
}

bool inTriangle(const dvec2& a, const dvec2& b, const dvec2& c, const dvec2& p) {
    return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

// Joins a hole (clockwise) into the outer loop (counter-clockwise).
void bridgeHole(std::vector<Corner>& outer, const std::vector<Corner>& hole) {
    size_t mi = 0;
    for (size_t i = 1; i < hole.size(); ++i)
        if (hole[i].p.x > hole[mi].p.x) mi = i;
    dvec2 M = hole[mi].p;
    // Nearest edge hit by the ray from M towards +x.
    double bestX = INFINITY;
    size_t bestP = outer.size();
    for (size_t i = 0; i < outer.size(); ++i) {
        const dvec2& a = outer[i].p;
        const dvec2& b = outer[(i + 1) % outer.size()].p;
        if (a.y == b.y) continue;  // horizontal: its ends are met by the neighbouring edges
        if (std::min(a.y, b.y) > M.y || std::max(a.y, b.y) < M.y) continue;
        double x = a.x + (M.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (x < M.x || x >= bestX) continue;
        bestX = x;
        if (M.y == a.y) bestP = i;
        else if (M.y == b.y) bestP = (i + 1) % outer.size();
        else bestP = a.x > b.x ? i : (i + 1) % outer.size();
    }
    if (bestP == outer.size()) {  // not enclosed: join to the nearest outer vertex
        double best = INFINITY;
        for (size_t i = 0; i < outer.size(); ++i) {
            double d = glm::length(outer[i].p - M);
            if (d < best) best = d, bestP = i;
        }
    } else {
        // A reflex outer vertex inside (M, I, P) may hide P: take the one
        // closest in angle to the ray.
        dvec2 I(bestX, M.y), P = outer[bestP].p;
        double bestCos = -2.0, bestDist = INFINITY;
        size_t chosen = bestP;
        for (size_t i = 0; i < outer.size(); ++i) {
            const dvec2& r = outer[i].p;
            const dvec2& prev = outer[(i + outer.size() - 1) % outer.size()].p;
            const dvec2& next = outer[(i + 1) % outer.size()].p;
            if (i == bestP || cross2(prev, r, next) > 0) continue;
            bool inside = cross2(M, I, P) >= 0 ? inTriangle(M, I, P, r) : inTriangle(M, P, I, r);
            if (!inside || r == M) continue;
            dvec2 d = r - M;
            double len = glm::length(d);
            if (len == 0) continue;
            double c = d.x / len;
            if (c > bestCos || (c == bestCos && len < bestDist)) bestCos = c, bestDist = len, chosen = i;
        }
        bestP = chosen;
    }
    std::vector<Corner> merged;
    merged.reserve(outer.size() + hole.size() + 2);
    for (size_t i = 0; i <= bestP; ++i) merged.push_back(outer[i]);
    for (size_t k = 0; k <= hole.size(); ++k) merged.push_back(hole[(mi + k) % hole.size()]);
    merged.push_back(outer[bestP]);
    for (size_t i = bestP + 1; i < outer.size(); ++i) merged.push_back(outer[i]);
    outer.swap(merged);
}

// Triangles (as local corner indices, counter-clockwise) of a simple polygon.
void earClip(std::vector<Corner> poly, std::vector<std::array<int, 3>>& out) {
    size_t guard = 0;
    while (poly.size() > 3 && guard++ < 100000) {
        size_t n = poly.size();
        bool clipped = false;
        for (size_t i = 0; i < n && !clipped; ++i) {
            const Corner& a = poly[(i + n - 1) % n];
            const Corner& b = poly[i];
            const Corner& c = poly[(i + 1) % n];
            double cr = cross2(a.p, b.p, c.p);
            if (cr == 0.0) {  // collinear or duplicate: no area to lose
                poly.erase(poly.begin() + long(i));
                clipped = true;
                continue;
            }
            if (cr < 0.0) continue;  // reflex
            bool ear = true;
            for (size_t k = 0; k < n && ear; ++k) {
                if (k == i || k == (i + n - 1) % n || k == (i + 1) % n) continue;
                const dvec2& p = poly[k].p;
                if (p == a.p || p == b.p || p == c.p) continue;
                const dvec2& pp = poly[(k + n - 1) % n].p;
                const dvec2& pn = poly[(k + 1) % n].p;
                if (cross2(pp, p, pn) <= 0.0 && inTriangle(a.p, b.p, c.p, p)) ear = false;
            }
            if (ear) {
                out.push_back({a.local, b.local, c.local});
                poly.erase(poly.begin() + long(i));
                clipped = true;
            }
        }
        if (!clipped) {  // self-intersecting: finish as a fan
            for (size_t i = 1; i + 1 < poly.size(); ++i) out.push_back({poly[0].local, poly[i].local, poly[i + 1].local});
            return;
        }
    }
    if (poly.size() == 3 && cross2(poly[0].p, poly[1].p, poly[2].p) != 0.0)
        out.push_back({poly[0].local, poly[1].local, poly[2].local});
}

}  // namespace

TessellationResult tessellatePolygons(const scene::Primitive& prim, const Dicing& dicing) {
    using K = scene::PrimitiveKind;
    TessellationResult result;
    bool indexed = prim.kind == K::PointsPolygons || prim.kind == K::PointsGeneralPolygons;
    bool general = prim.kind == K::GeneralPolygon || prim.kind == K::PointsGeneralPolygons;

    std::vector<dvec4> hp = controlPoints(prim, 0);
    size_t npts = hp.size();
    std::vector<dvec3> pts(npts);
    for (size_t i = 0; i < npts; ++i) pts[i] = dvec3(hp[i]) / hp[i].w;

    // Loops per face and vertices per loop.
    std::vector<int> loopsPerFace = prim.loopsPerFace;
    std::vector<int> vertsPerLoop = prim.verticesPerLoop;
    if (prim.kind == K::Polygon && vertsPerLoop.empty()) vertsPerLoop = {int(npts)};
    if (vertsPerLoop.empty()) fail("no vertex counts");
    for (int n : vertsPerLoop)
        if (n < 3) fail("a loop has " + std::to_string(n) + " vertices, need at least 3");
    if (loopsPerFace.empty()) {
        if (general && !indexed) loopsPerFace = {int(vertsPerLoop.size())};
        else loopsPerFace.assign(vertsPerLoop.size(), 1);
    }
    if (!general && std::any_of(loopsPerFace.begin(), loopsPerFace.end(), [](int n) { return n != 1; }))
        fail("a polygon face has more than one loop");
    if (!general && prim.kind == K::Polygon && vertsPerLoop.size() != 1) fail("Polygon has more than one loop");
    for (int n : loopsPerFace)
        if (n < 1) fail("a face has " + std::to_string(n) + " loops");
    size_t totalLoops = 0;
    for (int n : loopsPerFace) totalLoops += size_t(n);
    if (totalLoops != vertsPerLoop.size())
        fail("the faces have " + std::to_string(totalLoops) + " loops but " + std::to_string(vertsPerLoop.size()) +
             " loop sizes are given");
    size_t totalCorners = 0;
    for (int n : vertsPerLoop) totalCorners += size_t(n);

    std::vector<int> index;
    if (indexed) {
        index = prim.vertexIndices;
        if (index.size() != totalCorners)
            fail("has " + std::to_string(index.size()) + " vertex indices, the loops need " + std::to_string(totalCorners));
        for (int i : index)
            if (i < 0 || size_t(i) >= npts)
                fail("vertex index " + std::to_string(i) + " is out of range (" + std::to_string(npts) + " points)");
    } else {
        if (totalCorners != npts)
            fail("has " + std::to_string(npts) + " points, the loops need " + std::to_string(totalCorners));
        index.resize(npts);
        std::iota(index.begin(), index.end(), 0);
    }

    Frame frame(dicing, prim);
    ClassCounts counts;
    counts.uniform = loopsPerFace.size();
    counts.varying = counts.vertex = npts;
    counts.faceVarying = totalCorners;
    MeshBuilder builder(prim, frame, counts);

    size_t loop = 0, corner = 0;
    int skipped = 0;
    for (size_t face = 0; face < loopsPerFace.size(); ++face) {
        size_t firstCorner = corner;
        std::vector<std::vector<int>> loops;  // local corner indices
        int local = 0;
        for (int l = 0; l < loopsPerFace[face]; ++l, ++loop) {
            loops.emplace_back();
            for (int k = 0; k < vertsPerLoop[loop]; ++k) loops.back().push_back(local++);
        }
        corner += size_t(local);
        auto P = [&](int lc) { return pts[size_t(index[firstCorner + size_t(lc)])]; };

        // Newell normal of the outer loop.
        const std::vector<int>& outer = loops[0];
        dvec3 n(0.0), centroid(0.0);
        for (size_t k = 0; k < outer.size(); ++k) {
            dvec3 a = P(outer[k]), b = P(outer[(k + 1) % outer.size()]);
            n += dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
            centroid += a;
        }
        double extent = 0.0;
        centroid /= double(outer.size());
        for (int lc : outer) extent = std::max(extent, glm::length(P(lc) - centroid));
        double nl = glm::length(n);
        if (!(nl > 1e-12 * extent * extent) || !(extent > 0.0)) {
            if (!indexed) degenerate("zero-area geometry");
            ++skipped;
            continue;
        }
        dvec3 nh = n / nl;
        dvec3 e1(0.0);
        for (size_t k = 0; k < outer.size() && glm::length(e1) == 0.0; ++k) {
            dvec3 e = P(outer[(k + 1) % outer.size()]) - P(outer[k]);
            e -= nh * glm::dot(e, nh);
            if (glm::length(e) > 1e-12 * extent) e1 = glm::normalize(e);
        }
        dvec3 e2 = glm::cross(nh, e1);
        dvec3 o = P(outer[0]);
        std::vector<std::vector<Corner>> rings;
        double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
        for (size_t l = 0; l < loops.size(); ++l) {
            rings.emplace_back();
            for (int lc : loops[l]) {
                dvec3 d = P(lc) - o;
                dvec2 q(glm::dot(d, e1), glm::dot(d, e2));
                rings.back().push_back({q, lc});
                if (l == 0) {
                    xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
                    ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y);
                }
            }
        }
        double Lu = xmax - xmin, Lv = ymax - ymin;
        if (!(Lu > 0.0) || !(Lv > 0.0)) {
            if (!indexed) degenerate("zero-area geometry");
            ++skipped;
            continue;
        }
        // Outer counter-clockwise (it is, by the Newell normal), holes clockwise.
        if (signedArea(rings[0]) < 0) std::reverse(rings[0].begin(), rings[0].end());
        std::vector<size_t> holes;
        for (size_t l = 1; l < rings.size(); ++l) {
            if (signedArea(rings[l]) > 0) std::reverse(rings[l].begin(), rings[l].end());
            holes.push_back(l);
        }
        auto maxX = [&](size_t l) {
            double m = -INFINITY;
            for (const Corner& c : rings[l]) m = std::max(m, c.p.x);
            return m;
        };
        std::sort(holes.begin(), holes.end(), [&](size_t a, size_t b) { return maxX(a) > maxX(b); });
        std::vector<Corner> poly = rings[0];
        for (size_t h : holes) bridgeHole(poly, rings[h]);
        std::vector<std::array<int, 3>> tris;
        earClip(poly, tris);

        std::vector<uint32_t> vid(static_cast<size_t>(local));
        for (const auto& ring : rings)
            for (const Corner& c : ring) {
                Weights w;
                int vi = index[firstCorner + size_t(c.local)];
                w.addVertex(vi, 1.0);
                w.addVarying(vi, 1.0);
                w.addFaceVarying(int(firstCorner) + c.local, 1.0);
                w.uniform = int(face);
                vid[size_t(c.local)] = builder.addVertex(pts[size_t(vi)], Lu * e1, Lv * e2, n, (c.p.x - xmin) / Lu,
                                                         (c.p.y - ymin) / Lv, w);
            }
        for (const auto& t : tris) builder.addTriangle(vid[size_t(t[0])], vid[size_t(t[1])], vid[size_t(t[2])], uint32_t(face));
    }
    if (skipped) result.warnings.push_back(std::to_string(skipped) + " zero-area face(s) skipped");
    result.mesh = builder.finish();
    return result;
}

}  // namespace shadetree::geometry::detail

// SubdivisionMesh through OpenSubdiv (Far): schemes "catmull-clark" and
// "bilinear"; tags "crease" (a vertex chain, one sharpness), "corner"
// (vertices, one sharpness or one each), "hole" (faces) and
// "interpolateboundary" ([0] none, [1] or no argument: edges and corners,
// [2] edges only). Without "interpolateboundary" the RenderMan rule holds:
// faces touching the boundary are not drawn (the limit surface of the
// interior only). Facevarying data interpolates linearly (FVAR_LINEAR_ALL,
// RenderMan's facevarying).
//
// Dicing: uniform refinement to the level at which the flat refined faces
// stay within Dicing::maxChordError of the limit surface (levelForError),
// and, displaced, at least to a level L such that the longest control edge, projected
// to raster space (near-plane safe, see dicing.cpp), is at most
// 2^L * pixelsPerEdge * sqrt(shadingRate) pixels; either way with 2^L at most
// maxSegments and the refined face count within 1 million.
// Positions, vertex variables and normals are the limit (PrimvarRefiner::
// Limit with tangents) at the refined vertices; varying variables are
// interpolated linearly, uniform ones follow the base face.
//
// u, v: each base quad face is [0,1]^2 with its corners (0,0), (1,0), (1,1),
// (0,1) in vertex order, refined faces inherit their part of it; each child
// of a non-quad base face is its own [0,1]^2 (as Ptex does). dPdu, dPdv are
// per refined face, from its limit corners and their u, v (so the chain rule
// holds on the mesh), N is the limit normal, turned to the side of the face
// winding (RenderMan's polygon rule). Vertices are split per refined face
// corner.
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <cmath>

#include "runtime/geometry/internal.h"

namespace shadetree::geometry::detail {

namespace {

using namespace OpenSubdiv;

struct Ref {
    double* p;
    int w;
    void Clear() { std::fill(p, p + w, 0.0); }
    void AddWithWeight(const Ref& s, double weight) {
        for (int k = 0; k < w; ++k) p[k] += weight * s.p[k];
    }
};

struct Buffer {
    std::vector<double> data;
    int w = 0;
    Buffer() = default;
    Buffer(size_t n, int width) : data(n * size_t(width), 0.0), w(width) {}
    Ref operator[](int i) const { return Ref{const_cast<double*>(data.data()) + size_t(i) * size_t(w), w}; }
    size_t size() const { return w ? data.size() / size_t(w) : 0; }
};

struct Columns {  // variables of one storage class packed side by side
    std::vector<const scene::Value*> vars;
    std::vector<int> offsets;
    int width = 0;
    void add(const scene::Value* v, int w) {
        vars.push_back(v);
        offsets.push_back(width);
        width += w;
    }
};

constexpr double kMaxRefinedFaces = 1e6;

// The level at which the refined faces (flat, their corners on the limit
// surface) stay within Dicing::maxChordError of the limit surface. A pilot
// refinement to level 2 gives the limit at the midpoints of the level-1 edges
// and faces: how far each lies from its edge's chord, or from its face's
// corner average and diagonal, is the level-1 error in pixels (times the
// pixelFootprint). Each level quarters it (the parameter step halves and the
// error goes with its square). wFloor < 0: the mesh does not project, the
// finest level.
int levelForError(Far::TopologyRefiner& pilot, Sdc::SchemeType scheme, const std::vector<dvec3>& points,
                  const Frame& frame, const Dicing& dicing, double wFloor) {
    constexpr int kFinest = 10;
    if (wFloor < 0.0) return kFinest;
    Far::TopologyRefiner::UniformOptions uopts(2);
    uopts.fullTopologyInLastLevel = true;
    pilot.RefineUniform(uopts);
    Buffer src(points.size(), 3);
    for (size_t i = 0; i < points.size(); ++i)
        for (int c = 0; c < 3; ++c) src.data[i * 3 + size_t(c)] = points[i][c];
    Far::PrimvarRefinerReal<double> primvar(pilot);
    for (int l = 1; l <= 2; ++l) {
        Buffer dst(size_t(pilot.GetLevel(l).GetNumVertices()), 3);
        primvar.Interpolate(l, src, dst);
        src = std::move(dst);
    }
    Buffer limit = src;
    if (scheme == Sdc::SCHEME_CATMARK) primvar.Limit(src, limit);
    auto L = [&](int v) { return frame.point(dvec3(limit[v].p[0], limit[v].p[1], limit[v].p[2])); };
    auto pixels = [&](const dvec3& a, const dvec3& b) {
        return glm::length(a - b) * std::max(pixelFootprint(dicing, a, wFloor), pixelFootprint(dicing, b, wFloor));
    };
    const Far::TopologyLevel& one = pilot.GetLevel(1);
    double error = 0.0;
    for (int e = 0; e < one.GetNumEdges(); ++e) {
        Far::ConstIndexArray ev = one.GetEdgeVertices(e);
        dvec3 a = L(one.GetVertexChildVertex(ev[0])), b = L(one.GetVertexChildVertex(ev[1]));
        error = std::max(error, pixels(L(one.GetEdgeChildVertex(e)), 0.5 * (a + b)));
    }
    for (int f = 0; f < one.GetNumFaces(); ++f) {
        Far::ConstIndexArray fv = one.GetFaceVertices(f);
        dvec3 centre = L(one.GetFaceChildVertex(f)), average(0.0);
        for (int k = 0; k < fv.size(); ++k) average += L(one.GetVertexChildVertex(fv[k])) / double(fv.size());
        error = std::max(error, pixels(centre, average));
        if (fv.size() == 4)  // drawn as two triangles split along corners 0-2
            error = std::max(error, pixels(centre, 0.5 * (L(one.GetVertexChildVertex(fv[0])) +
                                                          L(one.GetVertexChildVertex(fv[2])))));
    }
    if (!std::isfinite(error)) return kFinest;
    int level = 1;
    while (error > kErrorAim * dicing.maxChordError && level < kFinest) error /= 4.0, ++level;
    return level;
}

}  // namespace

TessellationResult tessellateSubdivision(const scene::Primitive& prim, const Dicing& dicing) {
    TessellationResult result;
    Sdc::SchemeType scheme;
    if (prim.scheme == "catmull-clark" || prim.scheme.empty()) scheme = Sdc::SCHEME_CATMARK;
    else if (prim.scheme == "bilinear") scheme = Sdc::SCHEME_BILINEAR;
    else fail("unsupported subdivision scheme \"" + prim.scheme + "\"");

    std::vector<dvec4> hp = controlPoints(prim, 0);
    const int npts = int(hp.size());
    const std::vector<int>& nverts = prim.verticesPerLoop;
    const std::vector<int>& verts = prim.vertexIndices;
    if (nverts.empty()) fail("no faces");
    size_t corners = 0;
    for (int n : nverts) {
        if (n < 3) fail("a face has " + std::to_string(n) + " vertices, need at least 3");
        corners += size_t(n);
    }
    if (corners != verts.size())
        fail("has " + std::to_string(verts.size()) + " vertex indices, the faces need " + std::to_string(corners));
    for (int i : verts)
        if (i < 0 || i >= npts) fail("vertex index " + std::to_string(i) + " is out of range");
    const int nfaces = int(nverts.size());

    ClassCounts counts;
    counts.uniform = size_t(nfaces);
    counts.varying = counts.vertex = size_t(npts);
    counts.faceVarying = corners;
    validateVariables(prim, counts);

    // Tags.
    std::vector<int> creasePairs, cornerVerts, holes;
    std::vector<float> creaseW, cornerW;
    Sdc::Options::VtxBoundaryInterpolation boundary = Sdc::Options::VTX_BOUNDARY_NONE;
    bool interpolateBoundary = false;
    if (prim.tagArgCounts.size() != 2 * prim.tags.size()) fail("tag argument counts do not match the tags");
    size_t ii = 0, fi = 0;
    for (size_t t = 0; t < prim.tags.size(); ++t) {
        int ni = prim.tagArgCounts[2 * t], nf = prim.tagArgCounts[2 * t + 1];
        if (ni < 0 || nf < 0 || ii + size_t(ni) > prim.tagIntArgs.size() || fi + size_t(nf) > prim.tagFloatArgs.size())
            fail("tag \"" + prim.tags[t] + "\" has more arguments than given");
        const int* I = prim.tagIntArgs.data() + ii;
        const double* F = prim.tagFloatArgs.data() + fi;
        ii += size_t(ni), fi += size_t(nf);
        for (int k = 0; k < nf; ++k)
            if (!std::isfinite(F[k])) fail("tag \"" + prim.tags[t] + "\" has a NaN sharpness");
        const std::string& tag = prim.tags[t];
        if (tag == "crease") {
            if (ni < 2 || nf < 1) fail("\"crease\" needs at least 2 vertices and a sharpness");
            for (int k = 0; k + 1 < ni; ++k) {
                if (I[k] < 0 || I[k] >= npts || I[k + 1] < 0 || I[k + 1] >= npts) fail("\"crease\" vertex out of range");
                creasePairs.push_back(I[k]);
                creasePairs.push_back(I[k + 1]);
                creaseW.push_back(float(F[0]));
            }
        } else if (tag == "corner") {
            if (nf != 1 && nf != ni) fail("\"corner\" needs one sharpness or one per vertex");
            for (int k = 0; k < ni; ++k) {
                if (I[k] < 0 || I[k] >= npts) fail("\"corner\" vertex out of range");
                cornerVerts.push_back(I[k]);
                cornerW.push_back(float(F[nf == 1 ? 0 : k]));
            }
        } else if (tag == "hole") {
            for (int k = 0; k < ni; ++k) {
                if (I[k] < 0 || I[k] >= nfaces) fail("\"hole\" face out of range");
                holes.push_back(I[k]);
            }
        } else if (tag == "interpolateboundary") {
            int mode = ni > 0 ? I[0] : 1;
            interpolateBoundary = mode != 0;
            boundary = mode == 0   ? Sdc::Options::VTX_BOUNDARY_NONE
                       : mode == 2 ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                   : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER;
        } else {
            result.warnings.push_back("subdivision tag \"" + tag + "\" ignored");
        }
    }

    Far::TopologyDescriptor desc;
    desc.numVertices = npts;
    desc.numFaces = nfaces;
    desc.numVertsPerFace = nverts.data();
    desc.vertIndicesPerFace = verts.data();
    desc.numCreases = int(creaseW.size());
    desc.creaseVertexIndexPairs = creasePairs.data();
    desc.creaseWeights = creaseW.data();
    desc.numCorners = int(cornerW.size());
    desc.cornerVertexIndices = cornerVerts.data();
    desc.cornerWeights = cornerW.data();
    desc.numHoles = int(holes.size());
    desc.holeIndices = holes.data();
    std::vector<int> fvIndices(corners);
    for (size_t k = 0; k < corners; ++k) fvIndices[k] = int(k);
    Far::TopologyDescriptor::FVarChannel channel;
    channel.numValues = int(corners);
    channel.valueIndices = fvIndices.data();
    desc.numFVarChannels = 1;
    desc.fvarChannels = &channel;

    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(boundary);
    options.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_ALL);
    Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options fopts(scheme, options);
    fopts.validateFullTopology = false;
    std::unique_ptr<Far::TopologyRefiner> refiner(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(desc, fopts));
    if (!refiner) fail("OpenSubdiv rejected the topology");

    Frame frame(dicing, prim);

    // The refinement level: by error, or for a displaced mesh from the
    // projected control edges.
    std::vector<dvec3> pts(static_cast<size_t>(npts)), cam(static_cast<size_t>(npts));
    double wMax = 0.0;
    for (int i = 0; i < npts; ++i) {
        pts[size_t(i)] = dvec3(hp[size_t(i)]) / hp[size_t(i)].w;
        cam[size_t(i)] = frame.point(pts[size_t(i)]);
        wMax = std::max(wMax, std::abs((dvec4(cam[size_t(i)], 1.0) * dicing.cameraToRaster).w));
    }
    const bool projects = wMax > 0.0 && std::isfinite(wMax);
    const double floorW = wMax * 1e-3;
    int level = 0;
    if (dicing.displaced) {
        double longest = INFINITY;
        if (projects) {
            longest = 0.0;
            size_t c = 0;
            for (int f = 0; f < nfaces; ++f) {
                for (int k = 0; k < nverts[size_t(f)]; ++k) {
                    int a = verts[c + size_t(k)], b = verts[c + size_t((k + 1) % nverts[size_t(f)])];
                    longest = std::max(longest, glm::length(toRaster(dicing, cam[size_t(a)], floorW) -
                                                            toRaster(dicing, cam[size_t(b)], floorW)));
                }
                c += size_t(nverts[size_t(f)]);
            }
        }
        int segments = segmentsForLength(dicing, longest);
        while ((1 << level) < segments && level < 10) ++level;
    }
    // By error (a displaced mesh's flat faces too: the tessellation stages displace from them).
    if (double(nfaces) * 16.0 > kMaxRefinedFaces) {
        level = std::max(level, 1);  // the face budget allows no more: spare the pilot
    } else {
        std::unique_ptr<Far::TopologyRefiner> pilot(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(desc, fopts));
        if (!pilot) fail("OpenSubdiv rejected the topology");
        const Dicing bounds = dicing.displaced ? displacedDiceBounds(dicing) : dicing;
        level = std::max(level, levelForError(*pilot, scheme, pts, frame, bounds, projects ? floorW : -1.0));
    }
    while (level > 1 && (1 << level) > std::max(dicing.maxSegments, 1)) --level;
    while (level > 1 && double(nfaces) * std::pow(4.0, level) > kMaxRefinedFaces) --level;
    level = std::max(level, 1);

    Far::TopologyRefiner::UniformOptions uopts(level);
    uopts.fullTopologyInLastLevel = true;
    refiner->RefineUniform(uopts);

    // Pack the variables per storage class; P leads the vertex class.
    Columns vtx, vary, fvar;
    vtx.width = 3;
    std::vector<const scene::Value*> keep;  // constant and uniform: used as they are
    for (const auto& v : prim.variables) {
        if (v.name == "P" || v.name == "Pw" || v.name == "Pz") continue;
        int w = componentsOf(v.type) * v.arraySize;
        if (w == 0) continue;
        switch (v.storage) {
            case scene::StorageClass::Vertex: vtx.add(&v, w); break;
            case scene::StorageClass::Varying: vary.add(&v, w); break;
            case scene::StorageClass::FaceVarying: fvar.add(&v, w); break;
            default: keep.push_back(&v);
        }
    }
    auto fill = [](const Columns& cols, Buffer& buf, int offset0) {
        for (size_t k = 0; k < cols.vars.size(); ++k) {
            const scene::Value* v = cols.vars[k];
            int width = componentsOf(v->type) * v->arraySize;
            for (size_t i = 0; i < buf.size(); ++i)
                for (int c = 0; c < width; ++c)
                    buf.data[i * size_t(buf.w) + size_t(offset0 + cols.offsets[k] + c)] = v->numbers[i * size_t(width) + size_t(c)];
        }
    };
    Buffer vsrc(size_t(npts), vtx.width);
    for (int i = 0; i < npts; ++i)
        for (int c = 0; c < 3; ++c) vsrc.data[size_t(i * vtx.width + c)] = pts[size_t(i)][c];
    fill(vtx, vsrc, 0);
    Buffer ysrc(size_t(npts), std::max(vary.width, 1));
    fill(vary, ysrc, 0);
    Buffer fsrc(corners, std::max(fvar.width, 1));
    fill(fvar, fsrc, 0);

    Far::PrimvarRefinerReal<double> primvar(*refiner);
    for (int l = 1; l <= level; ++l) {
        const Far::TopologyLevel& lv = refiner->GetLevel(l);
        Buffer vdst(size_t(lv.GetNumVertices()), vsrc.w);
        primvar.Interpolate(l, vsrc, vdst);
        vsrc = std::move(vdst);
        if (vary.width) {
            Buffer ydst(size_t(lv.GetNumVertices()), ysrc.w);
            primvar.InterpolateVarying(l, ysrc, ydst);
            ysrc = std::move(ydst);
        }
        if (fvar.width) {
            Buffer fdst(size_t(lv.GetNumFVarValues(0)), fsrc.w);
            primvar.InterpolateFaceVarying(l, fsrc, fdst, 0);
            fsrc = std::move(fdst);
        }
    }
    const Far::TopologyLevel& last = refiner->GetLevel(level);
    const int nv = last.GetNumVertices();
    Buffer limit(size_t(nv), vsrc.w), tan1(size_t(nv), vsrc.w), tan2(size_t(nv), vsrc.w);
    if (scheme == Sdc::SCHEME_CATMARK) primvar.Limit(vsrc, limit, tan1, tan2);
    else limit = vsrc;

    // Each final face: its base face and the u, v of its corners.
    struct FaceInfo {
        int base;
        std::vector<dvec2> uv;
    };
    std::vector<FaceInfo> info(static_cast<size_t>(nfaces));
    {
        const Far::TopologyLevel& l0 = refiner->GetLevel(0);
        for (int f = 0; f < nfaces; ++f) {
            info[size_t(f)].base = f;
            if (l0.GetFaceVertices(f).size() == 4) info[size_t(f)].uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        }
    }
    for (int l = 0; l < level; ++l) {
        const Far::TopologyLevel& parent = refiner->GetLevel(l);
        const Far::TopologyLevel& child = refiner->GetLevel(l + 1);
        std::vector<FaceInfo> next(size_t(child.GetNumFaces()));
        for (int f = 0; f < parent.GetNumFaces(); ++f) {
            Far::ConstIndexArray pv = parent.GetFaceVertices(f), pe = parent.GetFaceEdges(f);
            Far::ConstIndexArray kids = parent.GetFaceChildFaces(f);
            const FaceInfo& pi = info[size_t(f)];
            dvec2 centre(0.0);
            for (const dvec2& q : pi.uv) centre += q / double(pi.uv.size());
            for (int k = 0; k < kids.size(); ++k) {
                if (kids[k] < 0) continue;
                FaceInfo& ci = next[size_t(kids[k])];
                ci.base = pi.base;
                Far::ConstIndexArray cv = child.GetFaceVertices(kids[k]);
                if (pi.uv.empty()) {  // a child of a non-quad base face: its own unit square
                    ci.uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                    if (cv.size() == 4) {
                        // start the square at the child vertex of the parent's corner
                        int at = 0;
                        for (int c = 0; c < 4; ++c)
                            for (int m = 0; m < pv.size(); ++m)
                                if (cv[c] == parent.GetVertexChildVertex(pv[m])) at = c;
                        std::rotate(ci.uv.begin(), ci.uv.begin() + (4 - at) % 4, ci.uv.end());
                    }
                    continue;
                }
                ci.uv.resize(size_t(cv.size()));
                for (int c = 0; c < cv.size(); ++c) {
                    dvec2 q = centre;
                    for (int m = 0; m < pv.size(); ++m) {
                        if (cv[c] == parent.GetVertexChildVertex(pv[m])) q = pi.uv[size_t(m)];
                        if (cv[c] == parent.GetEdgeChildVertex(pe[m]))
                            q = 0.5 * (pi.uv[size_t(m)] + pi.uv[size_t((m + 1) % pv.size())]);
                    }
                    ci.uv[size_t(c)] = q;
                }
            }
        }
        info = std::move(next);
    }

    // RenderMan's boundary rule without "interpolateboundary".
    std::vector<bool> drawBase(size_t(nfaces), true);
    if (!interpolateBoundary) {
        const Far::TopologyLevel& l0 = refiner->GetLevel(0);
        for (int f = 0; f < nfaces; ++f)
            for (int v : l0.GetFaceVertices(f))
                if (l0.IsVertexBoundary(v)) drawBase[size_t(f)] = false;
    }

    // The mesh, through a primitive whose variables are the refined ones.
    scene::Primitive refined;
    refined.kind = prim.kind;
    refined.attributes = prim.attributes;
    refined.origin = prim.origin;
    for (const scene::Value* v : keep) refined.variables.push_back(*v);
    auto unpack = [&](const Columns& cols, const Buffer& buf, int offset0, scene::StorageClass storage) {
        for (size_t k = 0; k < cols.vars.size(); ++k) {
            scene::Value v = *cols.vars[k];
            v.storage = storage;
            int width = componentsOf(v.type) * v.arraySize;
            v.numbers.assign(buf.size() * size_t(width), 0.0);
            for (size_t i = 0; i < buf.size(); ++i)
                for (int c = 0; c < width; ++c)
                    v.numbers[i * size_t(width) + size_t(c)] = buf.data[i * size_t(buf.w) + size_t(offset0 + cols.offsets[k] + c)];
            refined.variables.push_back(std::move(v));
        }
    };
    unpack(vtx, limit, 0, scene::StorageClass::Vertex);
    unpack(vary, ysrc, 0, scene::StorageClass::Varying);
    unpack(fvar, fsrc, 0, scene::StorageClass::FaceVarying);
    ClassCounts rc;
    rc.uniform = size_t(nfaces);
    rc.vertex = rc.varying = size_t(nv);
    rc.faceVarying = fvar.width ? fsrc.size() : 0;
    MeshBuilder builder(refined, frame, rc);

    size_t drawn = 0;
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        const FaceInfo& fi = info[size_t(f)];
        if (last.IsFaceHole(f) || !drawBase[size_t(fi.base)]) continue;
        Far::ConstIndexArray fv = last.GetFaceVertices(f);
        Far::ConstIndexArray fvv = last.GetFaceFVarValues(f, 0);
        int n = fv.size();
        if (n < 3 || int(fi.uv.size()) != n) continue;
        auto L = [&](int c) {
            const double* p = limit.data.data() + size_t(fv[c]) * size_t(limit.w);
            return dvec3(p[0], p[1], p[2]);
        };
        dvec3 newell(0.0);
        for (int c = 0; c < n; ++c) newell += glm::cross(L(c), L((c + 1) % n));
        // dPdu, dPdv from the corners: [L1-L0, L(n-1)-L0] = [dPdu, dPdv] [d1, d2].
        dvec3 E1 = L(1) - L(0), E2 = L(n - 1) - L(0);
        dvec2 d1 = fi.uv[1] - fi.uv[0], d2 = fi.uv[size_t(n - 1)] - fi.uv[0];
        double det = d1.x * d2.y - d2.x * d1.y;
        dvec3 dPdu(0.0), dPdv(0.0);
        if (det != 0.0) {
            dPdu = (E1 * d2.y - E2 * d1.y) / det;
            dPdv = (E2 * d1.x - E1 * d2.x) / det;
        }
        uint32_t ids[64];
        std::vector<uint32_t> many;
        uint32_t* id = n <= 64 ? ids : (many.resize(size_t(n)), many.data());
        for (int c = 0; c < n; ++c) {
            int vi = fv[c];
            dvec3 nrm(0.0);
            if (scheme == Sdc::SCHEME_CATMARK) {
                const double* a = tan1.data.data() + size_t(vi) * size_t(tan1.w);
                const double* b = tan2.data.data() + size_t(vi) * size_t(tan2.w);
                nrm = glm::cross(dvec3(a[0], a[1], a[2]), dvec3(b[0], b[1], b[2]));
            }
            if (!(glm::length(nrm) > 1e-12 * glm::length(newell)) ) nrm = newell;
            if (glm::dot(nrm, newell) < 0.0) nrm = -nrm;
            Weights w;
            w.addVertex(vi, 1.0);
            w.addVarying(vi, 1.0);
            if (fvar.width) w.addFaceVarying(fvv[c], 1.0);
            w.uniform = fi.base;
            id[c] = builder.addVertex(L(c), dPdu, dPdv, nrm, fi.uv[size_t(c)].x, fi.uv[size_t(c)].y, w);
        }
        for (int c = 1; c + 1 < n; ++c) builder.addTriangle(id[0], id[c], id[c + 1], uint32_t(fi.base));
        ++drawn;
    }
    if (drawn == 0) {
        result.warnings.push_back(interpolateBoundary || holes.empty()
                                      ? "nothing to draw (every face is a hole or touches the boundary; "
                                        "\"interpolateboundary\" draws boundary faces)"
                                      : "nothing to draw (every face is a hole)");
        result.mesh.flipped = frame.flipped;
        return result;
    }
    result.mesh = builder.finish();
    return result;
}

}  // namespace shadetree::geometry::detail

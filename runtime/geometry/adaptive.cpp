// Dicing by geometric error: the mesh stays within Dicing::maxChordError
// pixels of the surface and its interpolated P within maxSlideError of where
// (u, v) puts it, each part of a surface diced by its own curvature and
// projected size.
//
// Cells. Each piece of the domain is cut by binary splits into cells, each
// diced as its own uniform grid (segmentsForCurvature of the cell's
// Curvature). The curvature is sampled on a 9 x 9 grid of the cell: second
// differences of camera-space P, each times the pixelFootprint there. A cell
// is split in half, across u or across v, when the halves' grids (from the
// same samples) would need under kSplitGain of the whole's segments: where
// the projected size or the curvature varies across it, as it does near the
// eye. A flat parallelogram has no second differences at all: one cell, one
// segment each way, two triangles.
//
// Seams. Cell corners lie on an integer lattice (kUnit steps per piece), so
// neighbouring cells agree exactly on where they meet. Each stretch of a cell
// side that one neighbour shares gets one segment count, the larger of what
// the two cells' grids would put there, and vertices at the same parameters
// from both sides (one formula, latticeParam): a shared vertex is evaluated
// from the same (U, V) twice and comes out identical, and no vertex of one
// side lies inside an edge of the other (no T-junction). A cell whose sides
// all match its own grid is emitted as that grid; otherwise the grid's
// interior is kept and a ring of triangles zips each side's vertices to it.
//
// Bounds: at most kMaxDepth splits per direction below a piece, no splits
// beyond kMaxCells cells per primitive, and a cell of a fraction f of a piece gets at most
// f * maxSegments segments, so a piece never exceeds the maxSegments^2 grid of
// the length rule even where it reaches behind the eye.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>

#include "runtime/geometry/internal.h"

namespace shadetree::geometry::detail {

namespace {

constexpr int64_t kUnit = int64_t(1) << 16;  // lattice steps per piece
constexpr int kMaxDepth = 8;                 // splits per direction below a piece
constexpr size_t kMaxCells = size_t(1) << 14;
constexpr int kSamples = 8;          // sample intervals across a cell
constexpr double kSplitGain = 0.7;   // split when the halves need at most this share
constexpr int kMinSplitSegments = 8; // cells of fewer segments are not worth a seam

struct Cell {
    int64_t u0, u1, v0, v1;  // lattice
    int pi, pj;              // the piece
    int depthU = 0, depthV = 0;
    int nu = 1, nv = 1;
};

// Parameter (piece units) of vertex k of c segments across lattice [a, b];
// exactly a and b at k = 0 and k = c.
double latticeParam(int64_t a, int64_t b, int c, int k) {
    return (double(a) + double(b - a) * double(k) / double(c)) / double(kUnit);
}

int64_t ceilDiv(int64_t a, int64_t b) { return (a + b - 1) / b; }

// Camera-space P and the pixel footprint on a (kSamples+1)^2 grid of a cell.
struct Samples {
    std::array<dvec3, (kSamples + 1) * (kSamples + 1)> P;
    std::array<double, (kSamples + 1) * (kSamples + 1)> footprint;
    bool finite = true;

    static size_t at(int i, int j) { return size_t(j * (kSamples + 1) + i); }

    // The curvature at each sample cell of [i0, i1] x [j0, j1] (at least 2
    // intervals each way), in the parameters of that sub-rectangle (its own
    // [0,1]^2): the largest second differences in u and in v centred on the
    // cell's corners (the nearest inside the sub-rectangle) and the cell's own
    // twist, split against the normal of the cell (from its diagonals).
    std::vector<Curvature> over(int i0, int i1, int j0, int j1) const {
        const double su = double(i1 - i0) * (i1 - i0), sv = double(j1 - j0) * (j1 - j0), suv = double(i1 - i0) * (j1 - j0);
        auto F = [&](int a, int b) { return footprint[at(a, b)]; };
        auto Q = [&](int a, int b) { return P[at(a, b)]; };
        auto uu = [&](int i, int j) {  // in pixels
            i = std::clamp(i, i0 + 1, i1 - 1);
            return (Q(i - 1, j) - 2.0 * Q(i, j) + Q(i + 1, j)) * (std::max({F(i - 1, j), F(i, j), F(i + 1, j)}) * su);
        };
        auto vv = [&](int i, int j) {
            j = std::clamp(j, j0 + 1, j1 - 1);
            return (Q(i, j - 1) - 2.0 * Q(i, j) + Q(i, j + 1)) * (std::max({F(i, j - 1), F(i, j), F(i, j + 1)}) * sv);
        };
        std::vector<Curvature> cells;
        for (int j = j0; j < j1; ++j)
            for (int i = i0; i < i1; ++i) {
                dvec3 n = glm::cross(Q(i + 1, j + 1) - Q(i, j), Q(i, j + 1) - Q(i + 1, j));
                double ln = glm::length(n);
                n = ln > 0.0 && std::isfinite(ln) ? n / ln : dvec3(0.0);
                // Without a normal (a cell collapsed to a point) all of it counts both ways.
                auto across = [&](const dvec3& d) { return n == dvec3(0.0) ? glm::length(d) : std::abs(glm::dot(d, n)); };
                auto along = [&](const dvec3& d) {
                    return n == dvec3(0.0) ? glm::length(d) : glm::length(d - glm::dot(d, n) * n);
                };
                Curvature c;
                for (int dj = 0; dj <= 1; ++dj)
                    for (int di = 0; di <= 1; ++di) {
                        dvec3 du = uu(i + di, j + dj), dv = vv(i + di, j + dj);
                        c.across.uu = std::max(c.across.uu, across(du)), c.along.uu = std::max(c.along.uu, along(du));
                        c.across.vv = std::max(c.across.vv, across(dv)), c.along.vv = std::max(c.along.vv, along(dv));
                    }
                double f = std::max({F(i, j), F(i + 1, j), F(i, j + 1), F(i + 1, j + 1)});
                dvec3 twist = (Q(i + 1, j + 1) - Q(i + 1, j) - Q(i, j + 1) + Q(i, j)) * (f * suv);
                c.across.uv = across(twist), c.along.uv = along(twist);
                cells.push_back(c);
            }
        return cells;
    }
};

// A stretch of a cell side shared with one neighbour, and its segment count.
struct Stretch {
    int64_t a, b;
    int segments;
};

class ErrorDicer {
public:
    ErrorDicer(MeshBuilder& builder, const Dicing& dicing, const PieceDomain& domain,
               const std::function<SurfacePoint(double, double)>& eval, const PieceWeights& weights)
        : builder_(builder), dicing_(dicing), domain_(domain), eval_(eval), weights_(weights),
          uTotal_(int64_t(domain.piecesU) * kUnit), vTotal_(int64_t(domain.piecesV) * kUnit) {}

    void run() {
        for (int pj = 0; pj < domain_.piecesV; ++pj)
            for (int pi = 0; pi < domain_.piecesU; ++pi) {
                Cell piece{pi * kUnit, (pi + 1) * kUnit, pj * kUnit, (pj + 1) * kUnit, pi, pj};
                double wFloor = -1.0;  // from the piece's own samples
                build(piece, wFloor);
            }
        index();
        for (const Cell& c : cells_) emit(c);
    }

private:
    MeshBuilder& builder_;
    const Dicing& dicing_;
    const PieceDomain& domain_;
    const std::function<SurfacePoint(double, double)>& eval_;
    const PieceWeights& weights_;
    const int64_t uTotal_, vTotal_;
    std::vector<Cell> cells_;
    // Cells by the lattice line of each side.
    std::map<int64_t, std::vector<size_t>> byU0_, byU1_, byV0_, byV1_;

    Samples sample(const Cell& c, double& wFloor) const {
        Samples s;
        double wMax = 0.0;
        for (int j = 0; j <= kSamples; ++j)
            for (int i = 0; i <= kSamples; ++i) {
                double U = double(c.u0) / kUnit + double(c.u1 - c.u0) / kUnit * i / kSamples;
                double V = double(c.v0) / kUnit + double(c.v1 - c.v0) / kUnit * j / kSamples;
                dvec3 p = builder_.frame().point(eval_(U, V).P);
                double qw = (dvec4(p, 1.0) * dicing_.cameraToRaster).w;
                if (!std::isfinite(p.x + p.y + p.z) || !std::isfinite(qw)) s.finite = false;
                else wMax = std::max(wMax, std::abs(qw));
                s.P[Samples::at(i, j)] = p;
            }
        if (wFloor < 0.0) {
            if (!(wMax > 0.0)) s.finite = false;
            wFloor = std::max(wMax * 1e-3, 1e-300);  // near-plane safety, as the length rule's
        }
        if (s.finite)
            for (size_t k = 0; k < s.P.size(); ++k) s.footprint[k] = pixelFootprint(dicing_, s.P[k], wFloor);
        return s;
    }

    // The grid of a cell (or of a part of it) with the given curvature.
    std::pair<int, int> segments(int64_t lu, int64_t lv, const std::vector<Curvature>& c, bool finite) const {
        auto lo = [](int perPiece, int64_t len) { return int(std::max<int64_t>(1, ceilDiv(perPiece * len, kUnit))); };
        auto hi = [&](int64_t len) {
            return int(std::max<int64_t>(1, int64_t(std::max(dicing_.maxSegments, 1)) * len / kUnit));
        };
        int maxU = hi(lu), maxV = hi(lv);
        if (!finite) return {maxU, maxV};
        return segmentsForCurvature(c, kErrorAim * dicing_.maxChordError, kErrorAim * dicing_.maxSlideError,
                                    lo(domain_.minU, lu), lo(domain_.minV, lv), maxU, maxV);
    }

    void build(Cell cell, double wFloor) {
        Samples s = sample(cell, wFloor);
        const int64_t lu = cell.u1 - cell.u0, lv = cell.v1 - cell.v0;
        auto [nu, nv] = segments(lu, lv, s.over(0, kSamples, 0, kSamples), s.finite);
        const int64_t whole = int64_t(nu) * nv;
        if (s.finite && whole >= kMinSplitSegments && cells_.size() + 2 <= kMaxCells) {
            const int h = kSamples / 2;
            auto cost = [&](int64_t plu, int64_t plv, const std::vector<Curvature>& a, const std::vector<Curvature>& b) {
                auto [au, av] = segments(plu, plv, a, true);
                auto [bu, bv] = segments(plu, plv, b, true);
                return int64_t(au) * av + int64_t(bu) * bv;
            };
            int64_t acrossU = cell.depthU < kMaxDepth ? cost(lu / 2, lv, s.over(0, h, 0, kSamples), s.over(h, kSamples, 0, kSamples))
                                                      : INT64_MAX;
            int64_t acrossV = cell.depthV < kMaxDepth ? cost(lu, lv / 2, s.over(0, kSamples, 0, h), s.over(0, kSamples, h, kSamples))
                                                      : INT64_MAX;
            int64_t best = std::min(acrossU, acrossV);
            if (best != INT64_MAX && double(best) < kSplitGain * double(whole)) {
                Cell a = cell, b = cell;
                if (acrossU <= acrossV) {
                    a.u1 = b.u0 = cell.u0 + lu / 2;
                    ++a.depthU, ++b.depthU;
                } else {
                    a.v1 = b.v0 = cell.v0 + lv / 2;
                    ++a.depthV, ++b.depthV;
                }
                build(a, wFloor);
                build(b, wFloor);
                return;
            }
        }
        cell.nu = nu, cell.nv = nv;
        cells_.push_back(cell);
    }

    void index() {
        for (size_t k = 0; k < cells_.size(); ++k) {
            const Cell& c = cells_[k];
            byU0_[c.u0].push_back(k), byU1_[c.u1].push_back(k);
            byV0_[c.v0].push_back(k), byV1_[c.v1].push_back(k);
        }
    }

    // Vertex parameters (piece units, ascending) along one side of a cell:
    // its lattice span [s0, s1] with `own` segments over it, and the cells
    // across it (their span along the side and their segment count).
    static std::vector<double> sideParams(int64_t s0, int64_t s1, int own, const std::vector<Stretch>& across) {
        std::vector<Stretch> stretches;
        for (const Stretch& n : across) {
            int64_t a = std::max(s0, n.a), b = std::min(s1, n.b);
            if (b <= a) continue;
            int64_t mine = ceilDiv((b - a) * own, s1 - s0), theirs = ceilDiv((b - a) * n.segments, n.b - n.a);
            stretches.push_back({a, b, int(std::max<int64_t>(1, std::max(mine, theirs)))});
        }
        std::sort(stretches.begin(), stretches.end(), [](const Stretch& x, const Stretch& y) { return x.a < y.a; });
        std::vector<double> params{latticeParam(s0, s1, 1, 0)};
        int64_t at = s0;
        auto append = [&](int64_t a, int64_t b, int n) {
            for (int k = 1; k <= n; ++k) params.push_back(latticeParam(a, b, n, k));
            at = b;
        };
        for (const Stretch& st : stretches) {
            // Sides on the domain's edge have nobody across; a gap keeps the cell's own spacing.
            if (st.a > at) append(at, st.a, int(std::max<int64_t>(1, ceilDiv((st.a - at) * own, s1 - s0))));
            append(st.a, st.b, st.segments);
        }
        if (at < s1) append(at, s1, int(std::max<int64_t>(1, ceilDiv((s1 - at) * own, s1 - s0))));
        return params;
    }

    // The cells whose side lies on lattice line `line`, as stretches along
    // the other direction. `lines` indexes near sides (u0 or v0) or far ones
    // (u1, v1); round a periodic direction, the domain's far edge is its near
    // edge.
    std::vector<Stretch> across(const std::map<int64_t, std::vector<size_t>>& lines, bool farSides, int64_t line,
                                int64_t total, bool periodic, bool alongU) const {
        if (periodic && farSides && line == 0) line = total;
        else if (periodic && !farSides && line == total) line = 0;
        std::vector<Stretch> out;
        auto it = lines.find(line);
        if (it == lines.end()) return out;
        for (size_t k : it->second) {
            const Cell& c = cells_[k];
            out.push_back(alongU ? Stretch{c.u0, c.u1, c.nu} : Stretch{c.v0, c.v1, c.nv});
        }
        return out;
    }

    void emit(const Cell& c) {
        // Sides: bottom (v0) and top (v1) run along u, left (u0) and right (u1) along v.
        std::vector<double> bottom = sideParams(c.u0, c.u1, c.nu, across(byV1_, true, c.v0, vTotal_, domain_.periodicV, true));
        std::vector<double> top = sideParams(c.u0, c.u1, c.nu, across(byV0_, false, c.v1, vTotal_, domain_.periodicV, true));
        std::vector<double> left = sideParams(c.v0, c.v1, c.nv, across(byU1_, true, c.u0, uTotal_, domain_.periodicU, false));
        std::vector<double> right = sideParams(c.v0, c.v1, c.nv, across(byU0_, false, c.u1, uTotal_, domain_.periodicU, false));
        auto grid = [](int64_t a, int64_t b, int n) {
            std::vector<double> g(size_t(n) + 1);
            for (int k = 0; k <= n; ++k) g[size_t(k)] = latticeParam(a, b, n, k);
            return g;
        };
        std::vector<double> gu = grid(c.u0, c.u1, c.nu), gv = grid(c.v0, c.v1, c.nv);
        if (bottom == gu && top == gu && left == gv && right == gv) return emitCellGrid(c, gu, gv);
        // A ring needs an interior row and column to zip to.
        if (c.nu < 2) gu = grid(c.u0, c.u1, 2);
        if (c.nv < 2) gv = grid(c.v0, c.v1, 2);
        emitCellRing(c, gu, gv, bottom, right, top, left);
    }

    struct CellVertices {
        std::map<std::pair<double, double>, uint32_t> ids;
    };

    uint32_t vertex(CellVertices& cv, const Cell& c, double U, double V) {
        auto [it, fresh] = cv.ids.try_emplace({U, V}, 0u);
        if (fresh) {
            Weights w;
            weights_(c.pi, c.pj, U, V, w);
            it->second = emitSurfaceVertex(builder_, eval_, domain_, c.pi, c.pj, U, V, w);
        }
        return it->second;
    }

    uint32_t face(const Cell& c) const { return uint32_t(c.pj * domain_.piecesU + c.pi); }

    void emitCellGrid(const Cell& c, const std::vector<double>& gu, const std::vector<double>& gv) {
        CellVertices cv;
        for (size_t j = 0; j + 1 < gv.size(); ++j)
            for (size_t i = 0; i + 1 < gu.size(); ++i) {
                uint32_t a = vertex(cv, c, gu[i], gv[j]), b = vertex(cv, c, gu[i + 1], gv[j]);
                uint32_t d = vertex(cv, c, gu[i], gv[j + 1]), e = vertex(cv, c, gu[i + 1], gv[j + 1]);
                builder_.addTriangle(a, b, e, face(c));
                builder_.addTriangle(a, e, d, face(c));
            }
    }

    // The grid's interior (its lines 1 .. n-1) and four strips, each between
    // a side's vertices and the interior's outermost row along it. Sides and
    // rows run counter-clockwise round the cell, the interior on their left,
    // so every triangle winds like the grid's.
    void emitCellRing(const Cell& c, const std::vector<double>& gu, const std::vector<double>& gv,
                      const std::vector<double>& bottom, const std::vector<double>& right,
                      const std::vector<double>& top, const std::vector<double>& left) {
        CellVertices cv;
        const size_t nu = gu.size() - 1, nv = gv.size() - 1;
        for (size_t j = 1; j + 2 <= nv; ++j)
            for (size_t i = 1; i + 2 <= nu; ++i) {
                uint32_t a = vertex(cv, c, gu[i], gv[j]), b = vertex(cv, c, gu[i + 1], gv[j]);
                uint32_t d = vertex(cv, c, gu[i], gv[j + 1]), e = vertex(cv, c, gu[i + 1], gv[j + 1]);
                builder_.addTriangle(a, b, e, face(c));
                builder_.addTriangle(a, e, d, face(c));
            }
        using Point = std::pair<double, double>;
        const double U0 = gu.front(), U1 = gu.back(), V0 = gv.front(), V1 = gv.back();
        std::vector<Point> outer, inner;
        // bottom: +u at V0
        for (double u : bottom) outer.push_back({u, V0});
        for (size_t i = 1; i < nu; ++i) inner.push_back({gu[i], gv[1]});
        zip(cv, c, outer, inner, [](const Point& p) { return p.first; });
        // right: +v at U1
        outer.clear(), inner.clear();
        for (double v : right) outer.push_back({U1, v});
        for (size_t j = 1; j < nv; ++j) inner.push_back({gu[nu - 1], gv[j]});
        zip(cv, c, outer, inner, [](const Point& p) { return p.second; });
        // top: -u at V1
        outer.clear(), inner.clear();
        for (auto it = top.rbegin(); it != top.rend(); ++it) outer.push_back({*it, V1});
        for (size_t i = nu - 1; i >= 1; --i) inner.push_back({gu[i], gv[nv - 1]});
        zip(cv, c, outer, inner, [](const Point& p) { return -p.first; });
        // left: -v at U0
        outer.clear(), inner.clear();
        for (auto it = left.rbegin(); it != left.rend(); ++it) outer.push_back({U0, *it});
        for (size_t j = nv - 1; j >= 1; --j) inner.push_back({gu[1], gv[j]});
        zip(cv, c, outer, inner, [](const Point& p) { return -p.second; });
    }

    // Triangulates the strip between two polylines running the same way, the
    // inner one to the left: whichever's next vertex comes first along the
    // side (`progress`) advances.
    template <class Progress>
    void zip(CellVertices& cv, const Cell& c, const std::vector<std::pair<double, double>>& outer,
             const std::vector<std::pair<double, double>>& inner, Progress progress) {
        auto id = [&](const std::pair<double, double>& p) { return vertex(cv, c, p.first, p.second); };
        size_t a = 0, b = 0;
        while (a + 1 < outer.size() || b + 1 < inner.size()) {
            bool advanceOuter = b + 1 >= inner.size() ||
                                (a + 1 < outer.size() && progress(outer[a + 1]) <= progress(inner[b + 1]));
            if (advanceOuter) {
                builder_.addTriangle(id(outer[a]), id(outer[a + 1]), id(inner[b]), face(c));
                ++a;
            } else {
                builder_.addTriangle(id(outer[a]), id(inner[b + 1]), id(inner[b]), face(c));
                ++b;
            }
        }
    }
};

}  // namespace

std::pair<int, int> segmentsForError(const Dicing& dicing, const std::function<dvec3(double, double)>& pCam) {
    Samples s;
    double wMax = 0.0;
    for (int j = 0; j <= kSamples; ++j)
        for (int i = 0; i <= kSamples; ++i) {
            const dvec3 p = pCam(double(i) / kSamples, double(j) / kSamples);
            const double qw = (dvec4(p, 1.0) * dicing.cameraToRaster).w;
            if (!std::isfinite(p.x + p.y + p.z) || !std::isfinite(qw)) s.finite = false;
            else wMax = std::max(wMax, std::abs(qw));
            s.P[Samples::at(i, j)] = p;
        }
    const int most = std::max(dicing.maxSegments, 1);
    if (!s.finite || !(wMax > 0.0)) return {most, most};
    const double wFloor = std::max(wMax * 1e-3, 1e-300);
    for (size_t k = 0; k < s.P.size(); ++k) s.footprint[k] = pixelFootprint(dicing, s.P[k], wFloor);
    return segmentsForCurvature(s.over(0, kSamples, 0, kSamples), kErrorAim * dicing.maxChordError,
                                kErrorAim * dicing.maxSlideError, 1, 1, most, most);
}

void diceByError(MeshBuilder& builder, const Dicing& dicing, const PieceDomain& domain,
                 const std::function<SurfacePoint(double, double)>& eval, const PieceWeights& weights) {
    ErrorDicer(builder, dicing, domain, eval, weights).run();
}

}  // namespace shadetree::geometry::detail

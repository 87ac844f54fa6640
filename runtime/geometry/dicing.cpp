// The dicing rules shared by every primitive.
//
// Undisplaced surfaces: by geometric error (Dicing::maxChordError), see
// segmentsForCurvature and adaptive.cpp.
//
// Displaced surfaces: by length. A surface piece (a quadric, one patch of a
// mesh) is diced into a grid of nu x nv segments. Each count comes from the
// longest projected iso-curve in that direction: the piece is sampled on a
// 9 x 9 grid, every sample taken to raster space by Dicing::cameraToRaster,
// and the polyline lengths of the rows (u) and columns (v) measured. A
// direction gets
//     ceil(length / (pixelsPerEdge * sqrt(shadingRate)))
// segments, clamped to [minSegments, maxSegments].
//
// Near-plane safety: the projective w of a sample is clamped to at least
// 1e-3 of the largest |w| of the piece (and a tiny absolute floor), so points
// at or behind the eye project far away but finitely. Such pieces simply get
// many segments (up to maxSegments), never NaN. A piece entirely behind the eye
// gets the same treatment (the renderer clips it).
#include <algorithm>
#include <cmath>

#include "runtime/geometry/internal.h"

namespace shadetree::geometry::detail {

dvec2 toRaster(const Dicing& dicing, const dvec3& pCam, double wFloor) {
    dvec4 q = dvec4(pCam, 1.0) * dicing.cameraToRaster;
    double w = std::max(q.w, wFloor);
    return dvec2(q.x, q.y) / w;
}

double pixelFootprint(const Dicing& dicing, const dvec3& pCam, double wFloor) {
    const scene::Matrix& C = dicing.cameraToRaster;
    dvec4 q = dvec4(pCam, 1.0) * C;
    double w = std::max(q.w, wFloor);
    dvec2 r = dvec2(q.x, q.y) / w;
    // J = d(x/w, y/w)/dp, column k = (C_xk - r C_wk) / w; its largest singular
    // value is the square root of J J^T's largest eigenvalue.
    double a = 0.0, b = 0.0, c = 0.0;
    for (int k = 0; k < 3; ++k) {
        double jx = (C[0][k] - r.x * C[3][k]) / w, jy = (C[1][k] - r.y * C[3][k]) / w;
        a += jx * jx, b += jx * jy, c += jy * jy;
    }
    double half = 0.5 * (a - c);
    return std::sqrt(0.5 * (a + c) + std::sqrt(half * half + b * b));
}

int segmentsForLength(const Dicing& dicing, double rasterLength) {
    int lo = std::max(1, dicing.minSegments);
    int hi = std::max(lo, dicing.maxSegments);
    double rate = dicing.shadingRate > 0.0 && std::isfinite(dicing.shadingRate) ? dicing.shadingRate : 1.0;
    double edge = dicing.pixelsPerEdge > 0.0 && std::isfinite(dicing.pixelsPerEdge) ? dicing.pixelsPerEdge : 16.0;
    double target = edge * std::sqrt(rate);
    if (!std::isfinite(rasterLength)) return hi;
    double n = std::ceil(rasterLength / target);
    if (!(n >= double(lo))) return lo;
    if (n >= double(hi)) return hi;
    return int(n);
}

std::pair<int, int> diceSurface(const Dicing& dicing, const std::function<dvec3(double, double)>& pCam,
                                int samples) {
    samples = std::max(samples, 2);
    std::vector<dvec3> cam(size_t(samples * samples));
    double wMax = 0.0;
    bool finite = true;
    for (int j = 0; j < samples; ++j)
        for (int i = 0; i < samples; ++i) {
            dvec3 p = pCam(double(i) / (samples - 1), double(j) / (samples - 1));
            cam[size_t(j * samples + i)] = p;
            dvec4 q = dvec4(p, 1.0) * dicing.cameraToRaster;
            if (!std::isfinite(q.w) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) finite = false;
            else wMax = std::max(wMax, std::abs(q.w));
        }
    int hi = std::max(std::max(1, dicing.minSegments), dicing.maxSegments);
    if (!finite || !(wMax > 0.0)) return {hi, hi};
    double wFloor = std::max(wMax * 1e-3, 1e-300);
    std::vector<dvec2> r(cam.size());
    for (size_t k = 0; k < cam.size(); ++k) r[k] = toRaster(dicing, cam[k], wFloor);
    double lu = 0.0, lv = 0.0;
    for (int j = 0; j < samples; ++j) {
        double row = 0.0, col = 0.0;
        for (int i = 0; i + 1 < samples; ++i) {
            row += glm::length(r[size_t(j * samples + i + 1)] - r[size_t(j * samples + i)]);
            col += glm::length(r[size_t((i + 1) * samples + j)] - r[size_t(i * samples + j)]);
        }
        lu = std::max(lu, row);
        lv = std::max(lv, col);
    }
    return {segmentsForLength(dicing, lu), segmentsForLength(dicing, lv)};
}

std::pair<int, int> segmentsForCurvature(const std::vector<Curvature>& places, double maxChordError,
                                         double maxSlideError, int minU, int minV, int maxU, int maxV) {
    minU = std::max(minU, 1), minV = std::max(minV, 1);
    maxU = std::max(maxU, minU), maxV = std::max(maxV, minV);
    if (!(maxChordError > 0.0) || !(maxSlideError > 0.0)) return {maxU, maxV};
    // Both parts in units of their own bound, so 1 is the budget.
    std::vector<SecondDerivatives> scaled;
    SecondDerivatives most;
    for (const Curvature& c : places)
        for (int part = 0; part < 2; ++part) {
            const SecondDerivatives& d = part ? c.along : c.across;
            double tol = part ? maxSlideError : maxChordError;
            SecondDerivatives s{d.uu / tol, d.vv / tol, d.uv / tol};
            if (!std::isfinite(s.uu) || !std::isfinite(s.vv) || !std::isfinite(s.uv)) return {maxU, maxV};
            scaled.push_back(s);
            most.uu = std::max(most.uu, s.uu), most.vv = std::max(most.vv, s.vv);
        }
    // Each direction alone within the whole budget, then the dominant term at
    // the worst place grows until every place fits.
    auto alone = [&](double m, int lo, int hi) {
        double n = std::ceil(std::sqrt(m / 8.0));
        return n >= double(hi) ? hi : std::max(lo, int(n));
    };
    int nu = alone(most.uu, minU, maxU), nv = alone(most.vv, minV, maxV);
    for (;;) {
        double worst = 0.0, eu = 0.0, ev = 0.0;
        for (const SecondDerivatives& s : scaled) {
            double u = s.uu / (8.0 * nu * nu), v = s.vv / (8.0 * nv * nv), twist = s.uv / (4.0 * nu * nv);
            if (u + v + twist > worst) worst = u + v + twist, eu = u + twist / 2, ev = v + twist / 2;
        }
        if (worst <= 1.0) break;
        bool canU = nu < maxU, canV = nv < maxV;
        if (!canU && !canV) break;
        if (canU && (!canV || eu >= ev)) nu = std::min(maxU, nu + std::max(1, nu / 8));
        else nv = std::min(maxV, nv + std::max(1, nv / 8));
    }
    return {nu, nv};
}

void dicePieces(MeshBuilder& builder, const Dicing& dicing, const PieceDomain& domain,
                const std::function<SurfacePoint(double, double)>& eval, const PieceWeights& weights) {
    if (!dicing.displaced) {
        diceByError(builder, dicing, domain, eval, weights);
        return;
    }
    // Segment counts per piece column and row.
    const Frame& frame = builder.frame();
    const Dicing bounds = displacedDiceBounds(dicing);
    std::vector<int> su(size_t(domain.piecesU), 1), sv(size_t(domain.piecesV), 1);
    for (int pj = 0; pj < domain.piecesV; ++pj)
        for (int pi = 0; pi < domain.piecesU; ++pi) {
            auto pCam = [&](double x, double y) { return frame.point(eval(pi + x, pj + y).P); };
            auto [a, b] = diceSurface(dicing, pCam);
            // The flat triangles also stay within their share of the undisplaced surface's error
            // bounds: the tessellation stages interpolate P over them and displace from there.
            auto [ea, eb] = segmentsForError(bounds, pCam);
            su[size_t(pi)] = std::max({su[size_t(pi)], a, std::min(ea, dicing.maxSegments)});
            sv[size_t(pj)] = std::max({sv[size_t(pj)], b, std::min(eb, dicing.maxSegments)});
        }
    for (int pj = 0; pj < domain.piecesV; ++pj)
        for (int pi = 0; pi < domain.piecesU; ++pi)
            emitGrid(
                builder, su[size_t(pi)], sv[size_t(pj)], pi, pj, domain, eval,
                [&](double U, double V, Weights& w) { weights(pi, pj, U, V, w); }, uint32_t(pj * domain.piecesU + pi));
}

uint32_t emitSurfaceVertex(MeshBuilder& builder, const std::function<SurfacePoint(double, double)>& eval,
                           const PieceDomain& domain, int pi, int pj, double U, double V, const Weights& weights) {
    auto local = [&](double a, double b) { return domain.inPiece ? domain.inPiece(pi, pj, a, b) : eval(pi + a, pj + b); };
    SurfacePoint sp = local(U - pi, V - pj);
    sp.P = eval(U, V).P;
    dvec3 n = surfaceNormal(local, U - pi, V - pj, sp);
    const double uDiv = domain.piecesU, vDiv = domain.piecesV;
    return builder.addVertex(sp.P, sp.dPdu * uDiv, sp.dPdv * vDiv, n, U / uDiv, V / vDiv, weights);
}

void emitGrid(MeshBuilder& builder, int nu, int nv, double U0, double V0, const PieceDomain& domain,
              const std::function<SurfacePoint(double, double)>& eval,
              const std::function<void(double, double, Weights&)>& weights, uint32_t face) {
    std::vector<uint32_t> idx(size_t((nu + 1) * (nv + 1)));
    for (int j = 0; j <= nv; ++j) {
        double b = j == nv ? 1.0 : double(j) / nv;
        for (int i = 0; i <= nu; ++i) {
            double a = i == nu ? 1.0 : double(i) / nu;
            double U = U0 + a, V = V0 + b;
            Weights w;
            weights(U, V, w);
            idx[size_t(j * (nu + 1) + i)] = emitSurfaceVertex(builder, eval, domain, int(U0), int(V0), U, V, w);
        }
    }
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            uint32_t a = idx[size_t(j * (nu + 1) + i)], b = idx[size_t(j * (nu + 1) + i + 1)];
            uint32_t c = idx[size_t((j + 1) * (nu + 1) + i + 1)], d = idx[size_t((j + 1) * (nu + 1) + i)];
            builder.addTriangle(a, b, c, face);
            builder.addTriangle(a, c, d, face);
        }
}

}  // namespace shadetree::geometry::detail

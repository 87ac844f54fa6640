// Shared machinery of the tessellators (not a public interface): primitive
// variable lookup and validation, the object-to-camera frame with the
// orientation rule, the mesh builder and the dicing rule.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/geometry/mesh.h"

namespace shadetree::geometry::detail {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

// Thrown inside a tessellator for malformed input; tessellate() turns it into
// ok=false with the primitive's origin and kind. A degenerate primitive (well
// formed, but with no area: `Sphere 0 0 0 0`, a collinear polygon) is not an
// error: it becomes a warning and no triangles, as renderers treat it.
struct GeometryError {
    std::string message;
    bool degenerate = false;
};
[[noreturn]] void fail(const std::string& message);
[[noreturn]] void degenerate(const std::string& message);

const char* kindName(scene::PrimitiveKind kind);
int componentsOf(scene::ValueType type);  // 1, 3, 4 (hpoint), 16 (matrix); 0 for strings

// Item counts per storage class that a primitive expects.
struct ClassCounts {
    size_t constant = 1, uniform = 1, varying = 0, vertex = 0, faceVarying = 0;
    size_t of(scene::StorageClass storage) const;
};

// A finite-checked view of one primitive variable.
struct VarRef {
    const scene::Value* value = nullptr;
    int width = 0;  // floats per item: components * arraySize
    size_t items = 0;
};

// Finds a variable by name (nullptr if absent).
const scene::Value* findVariable(const scene::Primitive& prim, const std::string& name);

// Checks every variable against the counts (sizes, NaN/inf); fails otherwise.
void validateVariables(const scene::Primitive& prim, const ClassCounts& counts);

// Object-space control positions from "P" (w = 1), "Pw" (homogeneous) or "Pz"
// (only where pzGrid gives the x,y of each point). Exactly `expected` items
// unless expected == 0 (any count >= 1). Fails on a missing or bad P.
std::vector<dvec4> controlPoints(const scene::Primitive& prim, size_t expected,
                                 const std::function<dvec2(size_t)>* pzGrid = nullptr);

// How one mesh vertex draws on the primitive's variables: weighted sums of
// items per storage class (constant is item 0).
struct Weights {
    struct Term {
        int index;
        double weight;
    };
    int uniform = 0;
    std::array<Term, 16> vertex{};
    int vertexCount = 0;
    std::array<Term, 4> varying{};
    int varyingCount = 0;
    std::array<Term, 4> faceVarying{};
    int faceVaryingCount = 0;

    void addVertex(int i, double w) { vertex[vertexCount++] = {i, w}; }
    void addVarying(int i, double w) { varying[varyingCount++] = {i, w}; }
    void addFaceVarying(int i, double w) { faceVarying[faceVaryingCount++] = {i, w}; }
};

// Object space -> camera space, with the orientation rule:
//   P' = P M, tangents t' = t M3, normals n' = n M3^-T (so an outward object
//   normal stays outward under any transform, mirrors included), and
//   `reverse` (Attributes::reverseOrientation) negates the surface normal.
//   `flipped`: whether N is opposite to the camera-space dPdu x dPdv, which
//   is (det M3 < 0) != reverse; triangle winding follows N.
struct Frame {
    scene::Matrix M{1.0};
    glm::dmat3 M3{1.0}, normalMatrix{1.0};
    bool reverse = false, mirrored = false, flipped = false;

    explicit Frame(const Dicing& dicing, const scene::Primitive& prim);
    dvec3 point(const dvec3& p) const;
    dvec3 vector(const dvec3& v) const { return v * M3; }
    dvec3 normal(const dvec3& n) const { return n * normalMatrix; }
};

// A grid-diced or polygon-built mesh in the making. Everything is computed in
// double and rounded once here.
class MeshBuilder {
public:
    MeshBuilder(const scene::Primitive& prim, const Frame& frame, const ClassCounts& counts);

    // P, dPdu, dPdv and the (unnormalised) surface normal in object space.
    // normalObj is dPdu x dPdv or a degenerate point's limit normal.
    uint32_t addVertex(const dvec3& P, const dvec3& dPdu, const dvec3& dPdv, const dvec3& normalObj,
                       double u, double v, const Weights& weights);
    // A triangle a, b, c whose object-space winding follows dPdu x dPdv
    // (counter-clockwise seen from that side); reversed here when flipped.
    void addTriangle(uint32_t a, uint32_t b, uint32_t c, uint32_t face);
    // Checks the result (finite, non-empty, non-zero area) and returns it.
    Mesh finish();

    const Frame& frame() const { return frame_; }

private:
    struct Channel {
        const scene::Value* value;
        int width;
        int comps;
        enum class Target { Variable, N, S, T, ST } target;
        size_t meshVariable = 0;
    };
    const scene::Primitive& prim_;
    const Frame& frame_;
    std::vector<Channel> channels_;
    bool hasS_ = false, hasT_ = false, hasN_ = false;
    Mesh mesh_;
};

// ---------------------------------------------------------------- dicing

// The share of Dicing's error bounds that dicing aims at: sampled estimates
// read a peak low (second differences by 5% for 45 degrees of arc between
// samples, and the footprint varies between samples), so they get a margin
// (tests/geometry measure the errors against the bounds themselves).
constexpr double kErrorAim = 0.8;

// Camera space -> raster, safe for points at or behind the eye: the
// homogeneous w is clamped to at least wFloor (>0).
dvec2 toRaster(const Dicing& dicing, const dvec3& pCam, double wFloor);

// Raster pixels per camera-space unit at pCam: the largest stretch of the
// projection's Jacobian there (w clamped as in toRaster). A small camera-space
// error e moves the image by at most about e times this, and measures an error
// along the view ray (P's depth) in the pixels it would span facing the eye.
double pixelFootprint(const Dicing& dicing, const dvec3& pCam, double wFloor);

// The length rule of displaced surfaces. Segments for a curve of
// `rasterLength` pixels: ceil(length / (pixelsPerEdge * sqrt(shadingRate))),
// clamped to [minSegments, maxSegments]; a non-finite length (the curve
// reaches behind the eye) gets maxSegments.
int segmentsForLength(const Dicing& dicing, double rasterLength);

// The length rule's segment counts (u, v) for a surface piece given as
// camera-space P(u, v) on [0,1]^2: the longest projected iso-curve in each
// direction, measured over a samples x samples grid of the piece.
std::pair<int, int> diceSurface(const Dicing& dicing, const std::function<dvec3(double, double)>& pCam,
                                int samples = 9);

// Second derivatives of P at some place of a piece: |d2P/du2|, |d2P/dv2|,
// |d2P/dudv| (or of one part of them), each times the pixelFootprint there,
// in the piece's own [0,1]^2 parameters (so in pixels).
struct SecondDerivatives {
    double uu = 0.0, vv = 0.0, uv = 0.0;
};

// How a surface bends at some place: the part of its second derivatives
// across it (along the normal: what flat triangles miss of its silhouette and
// depth) and the part along it (in the tangent plane: how far interpolated P,
// s and t slide from where the parameters put them; a non-affine
// parameterisation has it even where the surface is flat).
struct Curvature {
    SecondDerivatives across, along;
};

// Segments (nu, nv) of the fewest-triangle uniform grid whose two triangles
// per cell stay within maxChordError pixels across, and maxSlideError along,
// a piece with this curvature at these places. Linear interpolation over a
// triangle of a cell hu x hv errs by at most
//     uu hu^2 / 8 + vv hv^2 / 8 + uv hu hv / 4
// (the Taylor bound), across and along alike. Non-finite curvature gets the
// maxima.
std::pair<int, int> segmentsForCurvature(const std::vector<Curvature>& places, double maxChordError,
                                         double maxSlideError, int minU, int minV, int maxU, int maxV);

// The fewest-triangle uniform grid (nu, nv) of a whole piece, given as camera-space P(u, v) on
// [0,1]^2, within the dicing's chord and slide errors (segmentsForCurvature over the piece's
// samples); non-finite places get maxSegments.
std::pair<int, int> segmentsForError(const Dicing& dicing, const std::function<dvec3(double, double)>& pCam);

// The bounds a displaced surface's dice keeps to: its share of them (kDisplacedDiceShare).
inline Dicing displacedDiceBounds(Dicing d) {
    d.maxChordError *= kDisplacedDiceShare;
    d.maxSlideError *= kDisplacedDiceShare;
    return d;
}

// A point of a parametric surface with its partial derivatives.
struct SurfacePoint {
    dvec3 P, dPdu, dPdv;
};

// The parametric domain that dicePieces cuts: piecesU x piecesV pieces (the
// patches of a mesh; one for a quadric), piece (i, j) spanning [i, i+1] x
// [j, j+1] in "piece units".
struct PieceDomain {
    int piecesU = 1, piecesV = 1;
    // The far edge of the last piece is the near edge of the first (a patch
    // mesh's periodic direction, a quadric's full revolution): dicing agrees
    // across that seam too.
    bool periodicU = false, periodicV = false;
    // Segments per piece at least, where a piece needs some to have area at
    // all (a revolution diced once is a line).
    int minU = 1, minV = 1;
    // Piece (pi, pj) at (a, b) in [0, 1]^2, from its own side of a seam: a vertex's derivatives and
    // normal come from it (a patch mesh's patches meet at creases), its P from eval (the same
    // for both sides: no cracks). Empty: eval(pi + a, pj + b).
    std::function<SurfacePoint(int pi, int pj, double a, double b)> inPiece;
};

// The weights of the vertex at (U, V) (piece units) as diced within piece
// (pi, pj): uniform and facevarying values belong to that piece.
using PieceWeights = std::function<void(int pi, int pj, double U, double V, Weights& w)>;

// Dices and emits every piece of a domain. eval and weights take piece units;
// a vertex's surface parameters are u = U / piecesU, v = V / piecesV, its dPdu,
// dPdv scaled to match (the chain rule), and piece (pi, pj)'s triangles are
// face pj * piecesU + pi. Undisplaced surfaces are diced by geometric error
// (diceByError); displaced ones by the length rule, each piece a grid whose
// count is the largest that its piece column (row) asks for, so seams match.
// Either way a vertex on a seam is evaluated from the same (U, V) by both
// sides and comes out identical: no cracks.
void dicePieces(MeshBuilder& builder, const Dicing& dicing, const PieceDomain& domain,
                const std::function<SurfacePoint(double, double)>& eval, const PieceWeights& weights);

// Dicing by geometric error: each piece split adaptively into cells with
// their own grids, stitched crack-free (adaptive.cpp says how).
void diceByError(MeshBuilder& builder, const Dicing& dicing, const PieceDomain& domain,
                 const std::function<SurfacePoint(double, double)>& eval, const PieceWeights& weights);

// Emits the vertex at (U, V) (piece units) of piece (pi, pj): P, dPdu and
// dPdv scaled to u = U / piecesU, v = V / piecesV (from the piece's own side:
// PieceDomain::inPiece), and the surface normal, its limit from inside the
// piece where dPdu x dPdv vanishes.
uint32_t emitSurfaceVertex(MeshBuilder& builder, const std::function<SurfacePoint(double, double)>& eval,
                           const PieceDomain& domain, int pi, int pj, double U, double V, const Weights& weights);

// Emits one surface piece as an (nu+1) x (nv+1) vertex grid. The piece is
// [U0, U0+1] x [V0, V0+1] in piece units (U0, V0 integers: the patch's
// column and row); eval and weights take those absolute units, so a vertex on
// the seam of two pieces is evaluated from the same (U, V) by both and comes
// out identical (emitSurfaceVertex: its derivatives are the piece's own). The
// surface parameters are u = U / piecesU, v = V / piecesV, and dPdu, dPdv are
// scaled to match (the chain rule).
void emitGrid(MeshBuilder& builder, int nu, int nv, double U0, double V0, const PieceDomain& domain,
              const std::function<SurfacePoint(double, double)>& eval,
              const std::function<void(double, double, Weights&)>& weights, uint32_t face);

// ---------------------------------------------------------------- families

TessellationResult tessellateQuadric(const scene::Primitive& prim, const Dicing& dicing);
TessellationResult tessellatePatch(const scene::Primitive& prim, const Dicing& dicing);
TessellationResult tessellatePolygons(const scene::Primitive& prim, const Dicing& dicing);
TessellationResult tessellateSubdivision(const scene::Primitive& prim, const Dicing& dicing);

// Surface normal of a parametric surface at (u, v): dPdu x dPdv, or where that
// vanishes (poles, apexes, collapsed patch edges) the limit from tangents
// taken slightly inside the domain. eval gives P, dPdu, dPdv.
dvec3 surfaceNormal(const std::function<SurfacePoint(double, double)>& eval, double u, double v,
                    const SurfacePoint& at);

}  // namespace shadetree::geometry::detail

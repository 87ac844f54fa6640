// The renderer's own compute passes over a bucket's samples (docs/renderer.md,
// "Buckets" and "Shading sharing"): between the G-buffer pass and the image.
//
//   (the G-buffer pass writes each sample's object and depth into a compact buffer, kBindSurface)
//   elect      the representatives of the shading cells: per surface in a
//              cell, the sample nearest the cell's centre that it covers;
//              counted per material (one invocation per cell of the frame's
//              smallest shading cell, not per sample)
//   scatter    the representatives into per-material pixel lists (the
//              lighting pass shades only them), from the points elect and
//              refine append (one invocation per point)
//   contrast   each representative compares its colour with its neighbouring
//              cells' (same surface): past kRefineContrast, its cell refines;
//              one invocation per entry of the lists, not per sample
//   refine     (per list entry too) a refining cell's quarters (half the cell
//              per side, at least one sample) get representatives of their
//              own, and those not yet shaded are counted; a second scatter and
//              lighting pass shade them (pixels where the shading changes
//              fast, texture and pattern edges, get more shading points)
//   spread     (per list entry) every sample takes its representative's colour (or, for
//              ShadingInterpolation "smooth", the bilinear blend of the
//              neighbouring cells' representatives), into kBindShaded; the
//              refining cells in a dispatch of their own ("spread refined",
//              over the cells refine lists), their samples from their quarters'
//              points: lavapipe runs a branch for every SIMD row that one
//              invocation of takes, so one pass of both took half as long again
//   composite  a layer's colours into the frame's layers: the opaque layer
//              kept, transparent ones accumulated front to back; the nearest depth
//              (only in frames with transparent layers: else the resolve reads
//              the one layer's colours and depths where they are)
//   resolve    the pixel filter over the samples (a table of weights made on
//              the CPU in double precision), and the nearest depth per pixel;
//              a separable filter in two passes, rows (each sample row into
//              the bucket's pixel columns) then columns
//
// All of them share one set of bindings (SampleBinding) and one push-constant
// block (SamplePassPush), defined here once for the C++ and the GLSL.
#pragma once

#include <cstddef>
#include <iterator>
#include <string>
#include <vector>

#include "runtime/render/stage_abi.h"

namespace shadetree::render {

enum SampleBinding : int {
    kBindColor = 0,      // vec4 per sample: the lit colour (premultiplied Ci, alpha)
    // ints, per round (of 3 * materials): per material its count, then its cursor, then its list
    // offset; then, after both rounds, the cursors of kBindPoints and kBindRefinedCells (countsBytes)
    kBindCounts = 1,
    kBindLists = 2,      // uint: the samples each material's lighting pass shades
    kBindCells = 3,      // ivec4 per object: shading cell width, height (samples), kCell flags, its material
    kBindAccum = 4,      // vec4 per sample: the transparent layers composited so far
    kBindOpaque = 5,     // vec4 per sample: the opaque layer
    kBindNearestZ = 6,   // float per sample: the nearest surface's camera-space z
    kBindWeights = 7,    // float: the pixel filter table, then its across and down factors, each normalised (resolveWeights;
                         // the separable passes take the factors as constants, SamplePassVariant)
    kBindPixels = 8,     // vec4 per output pixel of the bucket
    kBindPixelZ = 9,     // float per output pixel of the bucket
    kBindShaded = 10,    // vec4 per sample: every sample's colour after the spread
    kBindRefine = 11,    // int per sample: 1 at a representative whose cell refines; 2 at a sample the refinement shades
    kBindSurface = 12,   // ivec2 per sample: its object (-1 where no surface) and the bits of its camera-space
                         // depth (the G-buffer pass's kGBufferBindSurface)
    kBindRows = 13,      // vec4 per sample row and output pixel column: the rows pass's sums
    kBindRowDepths = 14, // float for each of them: the nearest depth of the pixel's own samples in the row
    // int per shading point, as elect and refine find them: the cells' representatives, then the
    // refinement's points (what the scatters put into the lists, without a pass over every sample)
    kBindPoints = 15,
    // int per refining cell: its representative, as refine finds them (the cursor follows the points'
    // in kBindCounts): spread's refined cells, which it spreads in a dispatch of their own
    kBindRefinedCells = 16,
    kSampleBindingCount = 17,
};

// kBindCounts' cursors of the points and of the refining cells, after both rounds' counts, and its
// size; the passes' GLSL has the same two (POINTS_CURSOR, REFINED_CELLS_CURSOR) from these.
constexpr int kRoundsCounts = 6;  // ints per material: 3 a round
constexpr int pointsCursor(int materials) { return kRoundsCounts * materials; }
constexpr int refinedCellsCursor(int materials) { return pointsCursor(materials) + 1; }
constexpr size_t countsBytes(int materials) { return size_t(refinedCellsCursor(materials) + 1) * 4; }

// The flags of an object's cells (kBindCells' third int): ShadingInterpolation "smooth", and a
// Matte holdout, whose samples spread transparent black (drawn, so they hide what is behind).
enum CellFlag : int { kCellSmooth = 1, kCellMatte = 2 };

// Read-only texel views of some of those buffers (stage_abi.h's TexelViewRow), at set 0 after
// them: binding kSampleBindingCount + i, in this order.
constexpr TexelViewRow kSampleTexelViews[] = {
    {kBindColor, 4, 'f', "colorTexels"},       {kBindLists, 1, 'u', "listTexels"},
    {kBindCells, 4, 'i', "cellTexels"},        {kBindAccum, 4, 'f', "accumTexels"},
    {kBindOpaque, 4, 'f', "opaqueTexels"},     {kBindNearestZ, 1, 'f', "nearestZTexels"},
    {kBindWeights, 1, 'f', "weightTexels"},    {kBindShaded, 4, 'f', "shadedTexels"},
    {kBindSurface, 2, 'i', "surfaceTexels"},   {kBindRows, 4, 'f', "rowTexels"},
    {kBindRowDepths, 1, 'f', "rowDepthTexels"}, {kBindPoints, 1, 'i', "pointTexels"},
    {kBindRefinedCells, 1, 'i', "refinedCellTexels"},
};
constexpr int kSampleTexelViewCount = int(std::size(kSampleTexelViews));

struct SamplePassPush {
    int width, height;            // the bucket's sample grid
    int originX, originY;         // its first sample in the frame's sample grid
    int materials;
    int layer;                    // 0: the opaque layer
    int samplesX, samplesY;       // per pixel
    int reachX, reachY;           // the filter's reach beyond a pixel, in samples
    int pixelX0, pixelY0;         // the bucket's first output pixel
    int pixelsWide, pixelsHigh;   // its output pixels
    int round;                    // scatter: 0 the cells' representatives, 1 the refinement's
    // contrast, refine, spread: the cells' representatives, the lists' first entries (round 0);
    // scatter: the points of its round; spread refined: the refining cells (kBindRefinedCells)
    int listCount;
    int pointBase;  // scatter: its round's first point in kBindPoints
    // elect, composite: the samples they visit (bucket coordinates): the whole bucket in the
    // opaque layer, in a peeled one where its transparent surfaces' bounds reach
    int regionX0, regionY0, regionWidth, regionHeight;
    int electCellX, electCellY;  // elect's cells: the frame's smallest shading cell (samples)
};
// Its GLSL block, written from this list (the passes name it `push`).
inline constexpr PushMember kSamplePassPushMembers[] = {
    {"int", "width", 0, offsetof(SamplePassPush, width)},
    {"int", "height", 0, offsetof(SamplePassPush, height)},
    {"int", "originX", 0, offsetof(SamplePassPush, originX)},
    {"int", "originY", 0, offsetof(SamplePassPush, originY)},
    {"int", "materials", 0, offsetof(SamplePassPush, materials)},
    {"int", "layer", 0, offsetof(SamplePassPush, layer)},
    {"int", "samplesX", 0, offsetof(SamplePassPush, samplesX)},
    {"int", "samplesY", 0, offsetof(SamplePassPush, samplesY)},
    {"int", "reachX", 0, offsetof(SamplePassPush, reachX)},
    {"int", "reachY", 0, offsetof(SamplePassPush, reachY)},
    {"int", "pixelX0", 0, offsetof(SamplePassPush, pixelX0)},
    {"int", "pixelY0", 0, offsetof(SamplePassPush, pixelY0)},
    {"int", "pixelsWide", 0, offsetof(SamplePassPush, pixelsWide)},
    {"int", "pixelsHigh", 0, offsetof(SamplePassPush, pixelsHigh)},
    {"int", "round", 0, offsetof(SamplePassPush, round)},
    {"int", "listCount", 0, offsetof(SamplePassPush, listCount)},
    {"int", "pointBase", 0, offsetof(SamplePassPush, pointBase)},
    {"int", "regionX0", 0, offsetof(SamplePassPush, regionX0)},
    {"int", "regionY0", 0, offsetof(SamplePassPush, regionY0)},
    {"int", "regionWidth", 0, offsetof(SamplePassPush, regionWidth)},
    {"int", "regionHeight", 0, offsetof(SamplePassPush, regionHeight)},
    {"int", "electCellX", 0, offsetof(SamplePassPush, electCellX)},
    {"int", "electCellY", 0, offsetof(SamplePassPush, electCellY)},
};
static_assert(pushMembersMatch(kSamplePassPushMembers, sizeof(SamplePassPush)), "SamplePassPush and kSamplePassPushMembers differ");

// A cell refines when its representative's colour and a neighbouring cell's
// differ by more than this (the largest channel of sqrt(c / (1 + c)): about
// perceptual, and bounded for HDR values).
constexpr float kRefineContrast = 0.006f;
// In a refining cell, a sample whose depth and its quarter's point's differ by more than this
// fraction of the nearer is another part of the same surface (a torus's near tube over its far
// one, a fold): it is shaded on its own rather than take that point's colour.
constexpr float kApartDepth = 0.02f;

enum class SamplePass { Elect, Scatter, Contrast, Refine, Spread, SpreadRefined, Composite, Resolve, ResolveRows, ResolveColumns };
constexpr SamplePass kSamplePasses[] = {SamplePass::Elect,     SamplePass::Scatter,       SamplePass::Contrast,
                                        SamplePass::Refine,    SamplePass::Spread,        SamplePass::SpreadRefined,
                                        SamplePass::Composite, SamplePass::Resolve,       SamplePass::ResolveRows,
                                        SamplePass::ResolveColumns};

const char* samplePassName(SamplePass pass);
// GLSL 4.50 compute source of a pass.
// What a frame compiles into its passes.
struct SamplePassVariant {
    // false: the frame has one layer (nothing transparent), which the resolve reads from kBindShaded
    // and the G-buffer's depth, with no composite pass; true: it reads the composited layers
    bool layered = false;
    bool depthOnly = false;  // a depth-only frame (nothing shaded): the resolve writes the nearest depths, colour 0
    bool depth = true;       // false: no display needs depth, and the resolve leaves every pixel's at infinity
    // false: no surface of the frame has ShadingInterpolation "smooth", and spread has no code for it
    // (lavapipe runs a branch that no invocation takes for every SIMD row: spread took five times as long)
    bool smooth = true;
    // A separable filter's across and down factors, normalised (normalisedWeights): the rows and
    // columns passes take them as constants, so their loops unroll and read only the samples.
    std::vector<float> across, down;
};
std::string samplePassGlsl(SamplePass pass, const SamplePassVariant& variant);
// Work groups of a pass over a bucket.
void samplePassGroups(SamplePass pass, const SamplePassPush& push, unsigned groups[3]);

}  // namespace shadetree::render

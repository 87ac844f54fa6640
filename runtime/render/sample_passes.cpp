#include "sample_passes.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace shadetree::render {
namespace {

// Work group sizes: per sample, and per pixel (a square). lavapipe runs a work
// group as one call of its compiled shader, so larger groups cost less per sample.
constexpr int kSampleGroup = 64;
constexpr int kPixelGroup = 8;

// `name`: a const float array of the weights (exact: nine significant digits), and its length
// `name`Taps; none when there are none.
std::string constantWeights(const char* name, const std::vector<float>& weights) {
    if (weights.empty()) return {};
    const std::string n = std::to_string(weights.size());
    std::string s = "const int " + std::string(name) + "Taps = " + n + ";\nconst float " + name + "[" + n + "] = float[" + n + "](";
    for (size_t k = 0; k < weights.size(); ++k) {
        char literal[32];
        std::snprintf(literal, sizeof literal, "%.9e", double(weights[k]));
        s += (k ? ", " : "") + std::string(literal);
    }
    return s + ");\n";
}

// The bindings and push constants every pass declares (sample_passes.h). The frame's variant is
// compiled in: lavapipe runs the memory reads of a branch no invocation takes.
std::string header(int localX, int localY, const SamplePassVariant& variant) {
    std::string s = "#version 450\n#define REFINE_CONTRAST " + std::to_string(kRefineContrast) + "\n" +
                    "#define APART_DEPTH " + std::to_string(kApartDepth) + "\n";
    s += std::string("const bool kLayered = ") + (variant.layered ? "true" : "false") + ";\n";
    s += std::string("const bool kDepthOnly = ") + (variant.depthOnly ? "true" : "false") + ";\n";
    s += std::string("const bool kDepth = ") + (variant.depth ? "true" : "false") + ";\n";
    s += std::string("const bool kSmooth = ") + (variant.smooth ? "true" : "false") + ";\n";
    s += "#define POINTS_CURSOR (" + std::to_string(pointsCursor(1)) + " * push.materials)\n";
    s += "#define REFINED_CELLS_CURSOR (POINTS_CURSOR + " + std::to_string(refinedCellsCursor(0) - pointsCursor(0)) + ")\n";
    s += "const int kCellSmooth = " + std::to_string(kCellSmooth) + ", kCellMatte = " + std::to_string(kCellMatte) + ";\n";
    s += constantWeights("kAcross", variant.across) + constantWeights("kDown", variant.down);
    s += "layout(local_size_x = " + std::to_string(localX) + ", local_size_y = " + std::to_string(localY) + ") in;\n";
    auto buffer = [&](SampleBinding b, const char* type, const char* name) {
        s += "layout(std430, set = 0, binding = " + std::to_string(int(b)) + ") buffer B" + name + " { " + type + " " +
             name + "[]; };\n";
    };
    buffer(kBindColor, "vec4", "color");
    buffer(kBindCounts, "int", "counts");
    buffer(kBindLists, "uint", "lists");
    buffer(kBindCells, "ivec4", "cells");
    buffer(kBindAccum, "vec4", "accum");
    buffer(kBindOpaque, "vec4", "opaque");
    buffer(kBindNearestZ, "float", "nearestZ");
    buffer(kBindWeights, "float", "weights");
    buffer(kBindPixels, "vec4", "pixels");
    buffer(kBindPixelZ, "float", "pixelZ");
    buffer(kBindShaded, "vec4", "shaded");
    buffer(kBindRefine, "int", "refine");
    buffer(kBindSurface, "ivec2", "surface");
    buffer(kBindRows, "vec4", "rows");
    buffer(kBindRowDepths, "float", "rowDepths");
    buffer(kBindPoints, "int", "points");
    buffer(kBindRefinedCells, "int", "refinedCells");
    for (int v = 0; v < kSampleTexelViewCount; ++v) s += texelViewGlsl(kSampleBindingCount + v, kSampleTexelViews[v]);
    s += pushConstantBlockGlsl(kSamplePassPushMembers, "push");
    s += R"(
// A sample's object (-1: no surface), from the compact buffer the G-buffer
// pass writes; an object has one material (shader instance) in a frame.
int objectOf(int s) { return texelFetch(surfaceTexels, s).x; }
ivec4 cellOfObject(int object) { return texelFetch(cellTexels, object); }
int materialOf(int s) { int object = objectOf(s); return object < 0 ? -1 : cellOfObject(object).w; }
// A sample's camera-space depth, from the same compact buffer.
float depthOf(int s) { return intBitsToFloat(texelFetch(surfaceTexels, s).y); }
// Two depths of one surface apart (kApartDepth): different parts of it.
bool apartDepths(float za, float zb) { return abs(za - zb) > APART_DEPTH * min(abs(za), abs(zb)); }
bool apart(int a, int b) { return apartDepths(depthOf(a), depthOf(b)); }
// A shading point found by elect or refine, for the scatters (kBindPoints; its cursor follows
// both rounds' counts).
void appendPoint(int i) { points[atomicAdd(counts[POINTS_CURSOR], 1)] = i; }
)";
    return s;
}

// The representative of the shading cell `cell` (its first sample, bucket
// coordinates) for an object: the sample nearest the cell's centre that it
// covers (an object has one material), the first in scan order among equals; -1
// when none does. Buckets start on cell boundaries, so a cell lies wholly in
// one bucket and the choice is the same in every bucket. Cells are a power of
// two a side, so the first of the samples nearest the centre is at
// (size - 1) / 2: where the object covers it (inside a surface, nearly
// always) it is the answer without looking at the rest of the cell.
constexpr const char* kFindRepresentative = R"(
int findRepresentative(ivec2 cell, ivec2 size, int object)
{
    ivec2 middle = cell + (size - 1) / 2;
    if (middle.x >= 0 && middle.y >= 0 && middle.x < push.width && middle.y < push.height &&
        objectOf(middle.y * push.width + middle.x) == object)
        return middle.y * push.width + middle.x;
    int best = -1;
    float bestDistance = 1e30;
    vec2 centre = vec2(size) * 0.5;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            ivec2 q = cell + ivec2(x, y);
            if (q.x < 0 || q.y < 0 || q.x >= push.width || q.y >= push.height) continue;
            int j = q.y * push.width + q.x;
            if (objectOf(j) != object) continue;
            vec2 d = vec2(x, y) + 0.5 - centre;
            float distance = dot(d, d);
            if (distance < bestDistance) {
                best = j;
                bestDistance = distance;
            }
        }
    return best;
}
// Where in a wholly covered cell of `size` its representative lies: the centre of sample (size - 1) / 2.
vec2 representativeCentre(ivec2 size) { return vec2((size - 1) / 2) + 0.5; }
// The bucket coordinates of the first sample of the cell holding sample `g` (frame coordinates).
ivec2 cellOf(ivec2 g, ivec2 size)
{
    return ivec2(floor(vec2(g) / vec2(size))) * size - ivec2(push.originX, push.originY);
}
)";

// Composite visits the samples of its region (SamplePassPush).
constexpr const char* kRegionSample = R"(
bool regionSample(out ivec2 at)
{
    ivec2 r = ivec2(gl_GlobalInvocationID.xy);
    at = r + ivec2(push.regionX0, push.regionY0);  // the sample, bucket coordinates
    return r.x < push.regionWidth && r.y < push.regionHeight;
}
)";

// One invocation per cell of the frame's smallest shading cell (push.electCellX, Y) that meets the
// region: for each surface among its samples, the representative of that surface's shading cell
// (which holds this one), appended where it lies in this cell, so once however many cells of a
// larger shading cell the surface meets. A scan finds the cell's surfaces (two of them, and whether
// there are more) with one read a sample; the search runs once per surface, not per sample.
constexpr const char* kElect = R"(
bool inRegion(ivec2 at)
{
    ivec2 first = ivec2(push.regionX0, push.regionY0);
    return all(greaterThanEqual(at, first)) && all(lessThan(at, first + ivec2(push.regionWidth, push.regionHeight)));
}
int regionObject(ivec2 at) { return inRegion(at) ? objectOf(at.y * push.width + at.x) : -1; }
void elect(ivec2 corner, ivec2 size, int object)
{
    ivec4 shading = cellOfObject(object);  // its shading cells' size, and its material
    int r = findRepresentative(cellOf(corner + ivec2(push.originX, push.originY), shading.xy), shading.xy, object);
    ivec2 at = ivec2(r % push.width, r / push.width);
    if (all(greaterThanEqual(at, corner)) && all(lessThan(at, corner + size)) && inRegion(at)) {
        atomicAdd(counts[shading.w], 1);
        appendPoint(r);
    }
}
void main()
{
    ivec2 size = ivec2(push.electCellX, push.electCellY);
    ivec2 corner = cellOf(ivec2(push.regionX0, push.regionY0) + ivec2(push.originX, push.originY), size) +
                   ivec2(gl_GlobalInvocationID.xy) * size;  // bucket coordinates
    if (corner.x >= push.regionX0 + push.regionWidth || corner.y >= push.regionY0 + push.regionHeight) return;
    int first = -1, second = -1;
    bool more = false;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            int object = regionObject(corner + ivec2(x, y));
            if (object < 0 || object == first || object == second) continue;
            if (first < 0) first = object;
            else if (second < 0) second = object;
            else more = true;
        }
    // One call of elect for all the cell's surfaces, in scan order: the first two, then (rarely)
    // each later one where it first appears. A SIMD row of cells runs it as often as its cell of
    // the most surfaces needs, not once per branch.
    int cellSamples = size.x * size.y, k = 0;  // k: where the search for a third surface or later goes on
    for (int n = 0; n < cellSamples; ++n) {
        int object = n == 0 ? first : n == 1 ? second : -1;
        if (n >= 2 && more)
            for (; k < cellSamples && object < 0; ++k) {
                int candidate = regionObject(corner + ivec2(k % size.x, k / size.x));
                if (candidate < 0 || candidate == first || candidate == second) continue;
                bool before = false;
                for (int j = 0; j < k && !before; ++j) before = regionObject(corner + ivec2(j % size.x, j / size.x)) == candidate;
                if (!before) object = candidate;
            }
        if (object < 0) break;
        elect(corner, size, object);
    }
}
)";

constexpr const char* kScatter = R"(
void main()
{
    int k = int(gl_GlobalInvocationID.x);  // the round's point
    if (k >= push.listCount) return;
    int i = texelFetch(pointTexels, push.pointBase + k).x;
    int material = materialOf(i);
    int base = 3 * push.materials * push.round;
    int slot = atomicAdd(counts[base + push.materials + material], 1);
    lists[counts[base + 2 * push.materials + material] + slot] = uint(i);
}
)";

constexpr const char* kContrast = R"(
float contrast(vec4 a, vec4 b)
{
    vec4 pa = sqrt(max(a, 0.0) / (1.0 + max(a, 0.0))), pb = sqrt(max(b, 0.0) / (1.0 + max(b, 0.0)));
    vec4 d = abs(pa - pb);
    return max(max(d.x, d.y), max(d.z, d.w));
}
void main()
{
    // The representatives only, from the lists: a sample pass would run its whole body for every
    // SIMD row of samples, most of them no representative.
    int k = int(gl_GlobalInvocationID.x);
    if (k >= push.listCount) return;
    int i = int(texelFetch(listTexels, k).x);
    ivec2 at = ivec2(i % push.width, i / push.width);  // the sample, bucket coordinates
    int object = objectOf(i);
    ivec2 size = cellOfObject(object).xy;
    ivec2 c = cellOf(at + ivec2(push.originX, push.originY), size);
    float worst = 0.0;
    vec4 own = texelFetch(colorTexels, i);
    const ivec2 neighbours[4] = ivec2[4](ivec2(-1, 0), ivec2(1, 0), ivec2(0, -1), ivec2(0, 1));
    for (int k = 0; k < 4; ++k) {
        int q = findRepresentative(c + neighbours[k] * size, size, object);
        if (q >= 0) worst = max(worst, contrast(own, texelFetch(colorTexels, q)));
    }
    refine[i] = worst > REFINE_CONTRAST ? 1 : 0;
}
)";

// One invocation per cell (its representative, from the lists), over the samples of a cell that
// refines: only those cells do any work.
constexpr const char* kRefine = R"(
void main()
{
    int k = int(gl_GlobalInvocationID.x);
    if (k >= push.listCount) return;
    int r = int(texelFetch(listTexels, k).x);
    if (refine[r] != 1) return;
    refinedCells[atomicAdd(counts[REFINED_CELLS_CURSOR], 1)] = r;  // for spread refined
    int object = objectOf(r);
    ivec4 shading = cellOfObject(object);  // its shading cells' size, and its material
    int material = shading.w;
    ivec2 size = shading.xy, quarter = max(size / 2, ivec2(1));
    ivec2 origin = ivec2(push.originX, push.originY);
    ivec2 cell = cellOf(ivec2(r % push.width, r / push.width) + origin, size);
    int added = 0;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            ivec2 at = cell + ivec2(x, y);  // bucket coordinates
            if (at.x < 0 || at.y < 0 || at.x >= push.width || at.y >= push.height) continue;
            int i = at.y * push.width + at.x;
            if (objectOf(i) != object) continue;  // another surface's sample, or none
            int q = findRepresentative(cellOf(at + origin, quarter), quarter, object);
            // A quarter's point, or a sample of another part of the surface than that point's.
            if ((q == i || apart(i, q)) && i != r) {
                refine[i] = 2;
                appendPoint(i);
                ++added;
            }
        }
    if (added > 0) atomicAdd(counts[3 * push.materials + material], added);
}
)";

// One invocation per cell (its representative, from the lists), over its samples of its surface
// (the samples with no surface keep the zeros the buffer was filled with). A refined cell's samples
// take their quarters' points: "smooth", bilinear in the four, extrapolated past them toward the
// cell's edges and held within their range (a sample of another depth than its quarter's point has
// its own; "constant", the quarter's point). Else "smooth": each sample blends the four cells around it, weighted
// bilinearly by where it lies between their representatives (where a wholly covered cell has it:
// the sample nearest its centre, the first of those); a cell the surface does not cover gives the
// cell's own representative instead. The neighbourhood's nine cells are looked up once for all the
// cell's samples. The three kinds of cell have loops of their own: lavapipe runs a loop's body
// once for a SIMD row of cells none of which takes it, and every time for one that does.
constexpr const char* kSpread = R"(
struct Cell {
    int r;          // its representative
    int object;
    ivec4 shading;  // cellOfObject
    ivec2 corner;   // its first sample, bucket coordinates
};
// The bilinear weight at `w` (0 to 1 across, then down) of corner n of four, row by row.
float cornerWeight(vec2 w, int n) { return ((n & 1) != 0 ? w.x : 1.0 - w.x) * ((n >> 1) != 0 ? w.y : 1.0 - w.y); }
// Sample (x, y) of the cell, where it is in the bucket and the cell's surface covers it.
bool cellSample(Cell c, int x, int y, out int i)
{
    ivec2 at = c.corner + ivec2(x, y);
    i = at.y * push.width + at.x;
    return at.x >= 0 && at.y >= 0 && at.x < push.width && at.y < push.height && objectOf(i) == c.object;
}
void spreadQuarters(Cell c)
{
    ivec2 quarter = max(c.shading.xy / 2, ivec2(1));
    // The quarters' points, row by row, their colours and depths (looked up once for the cell),
    // and where each lies in its quarter (as findRepresentative).
    int points[4];
    vec4 colours[4];
    float depths[4];
    for (int n = 0; n < 4; ++n) {
        points[n] = findRepresentative(c.corner + ivec2(n & 1, n >> 1) * quarter, quarter, c.object);
        colours[n] = points[n] >= 0 ? texelFetch(colorTexels, points[n]) : vec4(0.0);
        depths[n] = points[n] >= 0 ? depthOf(points[n]) : 0.0;
    }
    vec2 pointAt = representativeCentre(quarter);
    for (int y = 0; y < c.shading.y; ++y)
        for (int x = 0; x < c.shading.x; ++x) {
            int i;
            if (!cellSample(c, x, y, i)) continue;
            int own = (x >= quarter.x ? 1 : 0) + (y >= quarter.y ? 2 : 0);  // its quarter
            float z = depthOf(i);
            // A sample of another part of the surface than its quarter's point is a point itself
            // (refine); "constant" takes the quarter's point, as do quarters of one sample.
            bool ownPart = !apartDepths(z, depths[own]);
            if (!ownPart || !kSmooth || (c.shading.z & kCellSmooth) == 0 || quarter == ivec2(1)) {
                shaded[i] = ownPart ? colours[own] : texelFetch(colorTexels, i);
                continue;
            }
            // "smooth": bilinear in the cell's quarter points of the sample's part of it; with all
            // four, extrapolated to the cell's last samples (past the points) and held within
            // their range, so a gradient keeps its slope to the cell's edge without overshoot.
            bool same[4];
            vec4 lo = vec4(1e30), hi = vec4(-1e30);
            int used = 0;
            for (int n = 0; n < 4; ++n) {
                same[n] = points[n] >= 0 && !apartDepths(z, depths[n]);
                if (!same[n]) continue;
                lo = min(lo, colours[n]);
                hi = max(hi, colours[n]);
                ++used;
            }
            vec2 w = (vec2(x, y) + 0.5 - pointAt) / vec2(quarter);
            if (used < 4) w = clamp(w, 0.0, 1.0);
            vec4 sum = vec4(0.0);
            float total = 0.0;
            for (int n = 0; n < 4; ++n) {
                if (!same[n]) continue;
                float weight = cornerWeight(w, n);
                sum += weight * colours[n];
                total += weight;
            }
            shaded[i] = total != 0.0 ? clamp(sum / total, lo, hi) : colours[own];
        }
}
void spreadConstant(Cell c)
{
    vec4 colour = (c.shading.z & kCellMatte) != 0 ? vec4(0.0) : texelFetch(colorTexels, c.r);
    for (int y = 0; y < c.shading.y; ++y)
        for (int x = 0; x < c.shading.x; ++x) {
            int i;
            if (cellSample(c, x, y, i)) shaded[i] = colour;
        }
}
vec4 pickOf3(vec4 a, vec4 b, vec4 c, int k) { return k == 0 ? a : k == 1 ? b : c; }
void spreadSmooth(Cell c)
{
    ivec2 size = c.shading.xy;
    ivec2 origin = ivec2(push.originX, push.originY);
    ivec2 own = ivec2(floor(vec2(c.corner + origin) / vec2(size)));  // the cell, in cells of the frame
    vec4 near[9];  // the colours of the 3 x 3 cells around, row by row
    for (int n = 0; n < 9; ++n) {
        ivec2 d = ivec2(n % 3, n / 3) - 1;
        int q = d == ivec2(0) ? c.r : findRepresentative(c.corner + d * size, size, c.object);
        near[n] = texelFetch(colorTexels, q >= 0 ? q : c.r);
    }
    vec2 representativeAt = representativeCentre(size);
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            int i;
            if (!cellSample(c, x, y, i)) continue;
            vec2 f = (vec2(c.corner + ivec2(x, y) + origin) + 0.5 - representativeAt) / vec2(size);
            vec2 c0 = floor(f);
            vec2 w = f - c0;
            ivec2 d0 = ivec2(c0) - own + 1;  // the first of the four cells in the 3 x 3, 0 or 1 each way
            vec4 corners[4];  // the four cells around the sample, row by row
            for (int v = 0; v < 2; ++v) {
                int rowIndex = d0.y + v;
                vec4 a = pickOf3(near[0], near[3], near[6], rowIndex);
                vec4 b = pickOf3(near[1], near[4], near[7], rowIndex);
                vec4 e = pickOf3(near[2], near[5], near[8], rowIndex);
                corners[2 * v] = pickOf3(a, b, e, d0.x);
                corners[2 * v + 1] = pickOf3(a, b, e, d0.x + 1);
            }
            vec4 sum = vec4(0.0);
            for (int n = 0; n < 4; ++n) {
                sum += cornerWeight(w, n) * corners[n];
            }
            shaded[i] = sum;
        }
}
Cell cellOfEntry(int r)
{
    Cell c;
    c.r = r;
    c.object = objectOf(c.r);
    c.shading = cellOfObject(c.object);
    c.corner = cellOf(ivec2(c.r % push.width, c.r / push.width) + ivec2(push.originX, push.originY), c.shading.xy);
    return c;
}
)";

// Spread: the cells that do not refine (those that do are spread refined's), and holdouts.
constexpr const char* kSpreadMain = R"(
void main()
{
    int k = int(gl_GlobalInvocationID.x);
    if (k >= push.listCount) return;
    Cell c = cellOfEntry(int(texelFetch(listTexels, k).x));
    bool matte = (c.shading.z & kCellMatte) != 0;  // a holdout: transparent black, refining or not
    if (!matte && refine[c.r] == 1) return;
    if (matte || !kSmooth || (c.shading.z & kCellSmooth) == 0) spreadConstant(c);
    else spreadSmooth(c);
}
)";

// Spread refined: the cells refine listed, their samples from their quarters' points.
constexpr const char* kSpreadRefinedMain = R"(
void main()
{
    int k = int(gl_GlobalInvocationID.x);
    if (k >= push.listCount) return;
    Cell c = cellOfEntry(texelFetch(refinedCellTexels, k).x);
    if ((c.shading.z & kCellMatte) == 0) spreadQuarters(c);
}
)";

constexpr const char* kComposite = R"(
void main()
{
    ivec2 at;
    if (!regionSample(at)) return;
    int i = at.y * push.width + at.x;
    if (materialOf(i) < 0) return;
    nearestZ[i] = min(texelFetch(nearestZTexels, i).x, intBitsToFloat(texelFetch(surfaceTexels, i).y));
    vec4 c = texelFetch(shadedTexels, i);
    if (push.layer == 0) opaque[i] = c;
    else {
        vec4 a = texelFetch(accumTexels, i);
        accum[i] = a + (1.0 - a.a) * c;
    }
}
)";

// The filter reads the samples beyond the image's edge as well (a bucket's grid reaches
// past its pixels by the filter's reach), as RenderMan renderers do.
constexpr const char* kResolve = R"(
void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= push.pixelsWide || p.y >= push.pixelsHigh) return;
    ivec2 pixel = p + ivec2(push.pixelX0, push.pixelY0);
    int tableWidth = push.samplesX + 2 * push.reachX;
    // The weights come normalised (resolveWeights, pixel_filter.h): a sum of colours near float's
    // largest stays finite, as no larger than its largest term.
    vec4 sum = vec4(0.0);
    for (int dj = -push.reachY; dj < push.samplesY + push.reachY; ++dj) {
        int gj = pixel.y * push.samplesY + dj;
        for (int di = -push.reachX; di < push.samplesX + push.reachX; ++di) {
            int gi = pixel.x * push.samplesX + di;
            float w = texelFetch(weightTexels, (dj + push.reachY) * tableWidth + di + push.reachX).x;
            if (w == 0.0 || kDepthOnly) continue;
            int s = (gj - push.originY) * push.width + gi - push.originX;
            sum += w * layered(s);
        }
    }
    float z = 1.0 / 0.0;
    for (int dj = 0; dj < (kDepth ? push.samplesY : 0); ++dj)
        for (int di = 0; di < push.samplesX; ++di) {
            int s = (pixel.y * push.samplesY + dj - push.originY) * push.width + pixel.x * push.samplesX + di - push.originX;
            z = min(z, nearestDepth(s));
        }
    int o = p.y * push.pixelsWide + p.x;
    pixels[o] = finiteColor(sum);
    pixelZ[o] = z;
}
)";

// A sample's colour over all layers (bucket coordinates).
constexpr const char* kLayered = R"(
vec4 layered(int s)
{
    if (!kLayered) return texelFetch(shadedTexels, s);
    vec4 a = texelFetch(accumTexels, s);
    return a + (1.0 - a.a) * texelFetch(opaqueTexels, s);
}
float nearestDepth(int s)
{
    if (kLayered) return texelFetch(nearestZTexels, s).x;
    ivec2 surface = texelFetch(surfaceTexels, s).xy;  // the object, and the bits of its depth
    return surface.x < 0 ? 1.0 / 0.0 : intBitsToFloat(surface.y);
}
int tableSize() { return (push.samplesX + 2 * push.reachX) * (push.samplesY + 2 * push.reachY); }
// A filter's negative lobes can still carry a sum of colours near float's largest past it: the
// largest float then, as the shading passes give for an infinite colour (render_stages.h).
vec4 finiteColor(vec4 c) { return clamp(c, vec4(-uintBitsToFloat(0x7f7fffffu)), vec4(uintBitsToFloat(0x7f7fffffu))); }
)";

// Rows: one invocation per sample row of the bucket and output pixel column: the pixel's taps
// along the row, weighted, and the nearest depth of its own samples. Each SIMD row of
// invocations runs the same taps in step (no per-lane branches), which costs less than
// reading each sample once for several pixels.
constexpr const char* kResolveRows = R"(
void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);  // (pixel column, sample row), bucket coordinates
    if (p.x >= push.pixelsWide || p.y >= push.height) return;
    int s0 = p.y * push.width + (p.x + push.pixelX0) * push.samplesX - push.reachX - push.originX;  // first tap
    vec4 sum = vec4(0.0);
    float z = 1.0 / 0.0;
    // The across factors are the frame's constants (SamplePassVariant): the loop unrolls.
    if (!kDepthOnly)
        for (int t = 0; t < kAcrossTaps; ++t) sum += kAcross[t] * layered(s0 + t);
    if (kDepth)
        for (int t = push.reachX; t < push.reachX + push.samplesX; ++t) z = min(z, nearestDepth(s0 + t));
    rows[p.y * push.pixelsWide + p.x] = sum;
    if (kDepth) rowDepths[p.y * push.pixelsWide + p.x] = z;  // the columns read it only then
}
)";

constexpr const char* kResolveColumns = R"(
void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= push.pixelsWide || p.y >= push.pixelsHigh) return;
    int pixelRow = p.y + push.pixelY0;
    vec4 sum = vec4(0.0);
    float z = 1.0 / 0.0;
    for (int t = 0; t < kDownTaps; ++t) {
        int dj = t - push.reachY;
        int gj = pixelRow * push.samplesY + dj;
        int r = (gj - push.originY) * push.pixelsWide + p.x;
        if (!kDepthOnly) sum += kDown[t] * texelFetch(rowTexels, r);
        if (kDepth && dj >= 0 && dj < push.samplesY) z = min(z, texelFetch(rowDepthTexels, r).x);
    }
    int o = p.y * push.pixelsWide + p.x;
    pixels[o] = finiteColor(sum);
    pixelZ[o] = z;
}
)";

}  // namespace

const char* samplePassName(SamplePass pass) {
    switch (pass) {
        case SamplePass::Elect: return "elect";
        case SamplePass::Scatter: return "scatter";
        case SamplePass::Contrast: return "contrast";
        case SamplePass::Refine: return "refine";
        case SamplePass::Spread: return "spread";
        case SamplePass::SpreadRefined: return "spread refined";
        case SamplePass::Composite: return "composite";
        case SamplePass::Resolve: return "resolve";
        case SamplePass::ResolveRows: return "resolve rows";
        case SamplePass::ResolveColumns: return "resolve columns";
    }
    return "?";
}

std::string samplePassGlsl(SamplePass pass, const SamplePassVariant& variant) {
    switch (pass) {
        case SamplePass::Elect: return header(kPixelGroup, kPixelGroup, variant) + kFindRepresentative + kElect;
        case SamplePass::Scatter: return header(kSampleGroup, 1, variant) + kScatter;
        case SamplePass::Contrast: return header(kSampleGroup, 1, variant) + kFindRepresentative + kContrast;
        case SamplePass::Refine: return header(kSampleGroup, 1, variant) + kFindRepresentative + kRefine;
        case SamplePass::Spread: return header(kSampleGroup, 1, variant) + kFindRepresentative + kSpread + kSpreadMain;
        case SamplePass::SpreadRefined:
            return header(kSampleGroup, 1, variant) + kFindRepresentative + kSpread + kSpreadRefinedMain;
        case SamplePass::Composite: return header(kSampleGroup, 1, variant) + kRegionSample + kComposite;
        case SamplePass::Resolve: return header(kPixelGroup, kPixelGroup, variant) + kLayered + kResolve;
        case SamplePass::ResolveRows: return header(kPixelGroup, kPixelGroup, variant) + kLayered + kResolveRows;
        case SamplePass::ResolveColumns: return header(kPixelGroup, kPixelGroup, variant) + kLayered + kResolveColumns;
    }
    return {};
}

void samplePassGroups(SamplePass pass, const SamplePassPush& push, unsigned groups[3]) {
    groups[2] = 1;
    if (pass == SamplePass::Resolve || pass == SamplePass::ResolveColumns || pass == SamplePass::ResolveRows) {
        groups[0] = unsigned(push.pixelsWide + kPixelGroup - 1) / kPixelGroup;
        groups[1] = unsigned((pass == SamplePass::ResolveRows ? push.height : push.pixelsHigh) + kPixelGroup - 1) / kPixelGroup;
        return;
    }
    if (pass == SamplePass::Elect) {  // per cell of electCellX x electCellY samples meeting the region
        for (int axis = 0; axis < 2; ++axis) {
            const int size = axis == 0 ? push.electCellX : push.electCellY;
            const int first = axis == 0 ? push.regionX0 : push.regionY0;
            const int origin = axis == 0 ? push.originX : push.originY;
            const int end = first + (axis == 0 ? push.regionWidth : push.regionHeight);
            const int corner = int(std::floor(double(first + origin) / size)) * size - origin;  // as the pass's cellOf
            const unsigned cells = end > corner ? unsigned((end - corner + size - 1) / size) : 0u;
            groups[axis] = (cells + kPixelGroup - 1) / kPixelGroup;
        }
        return;
    }
    if (pass == SamplePass::Contrast || pass == SamplePass::Refine || pass == SamplePass::Spread ||
        pass == SamplePass::SpreadRefined || pass == SamplePass::Scatter) {  // per list entry, point or cell
        groups[0] = unsigned(push.listCount + kSampleGroup - 1) / kSampleGroup;
        groups[1] = 1;
        return;
    }
    const bool region = pass == SamplePass::Composite;
    groups[0] = unsigned((region ? push.regionWidth : push.width) + kSampleGroup - 1) / kSampleGroup;  // a row of groups per sample row
    groups[1] = unsigned(region ? push.regionHeight : push.height);
}

}  // namespace shadetree::render

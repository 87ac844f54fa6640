#include "sample_passes.h"

#include <string>

namespace shadetree::render {
namespace {

// Work group sizes: per sample, and per pixel (a square). lavapipe runs a work
// group as one call of its compiled shader, so larger groups cost less per sample.
constexpr int kSampleGroup = 64;
constexpr int kPixelGroup = 8;
// Output pixels per invocation of the resolve's rows pass.
constexpr int kResolveRun = 8;

// The bindings and push constants every pass declares (sample_passes.h).
std::string header(int localX, int localY) {
    std::string s = "#version 450\n#define REFINE_CONTRAST " + std::to_string(kRefineContrast) + "\n";
    s += "layout(local_size_x = " + std::to_string(localX) + ", local_size_y = " + std::to_string(localY) + ") in;\n";
    auto buffer = [&](SampleBinding b, const char* type, const char* name) {
        s += "layout(std430, set = 0, binding = " + std::to_string(int(b)) + ") buffer B" + name + " { " + type + " " +
             name + "[]; };\n";
    };
    buffer(kBindColor, "vec4", "color");
    buffer(kBindRepresentative, "int", "representative");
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
    buffer(kBindRowExtras, "vec2", "rowExtras");
    buffer(kBindPoints, "int", "points");
    for (int v = 0; v < kSampleTexelViewCount; ++v) s += texelViewGlsl(kSampleBindingCount + v, kSampleTexelViews[v]);
    s += pushConstantBlockGlsl(kSamplePassPushMembers, "push");
    s += R"(
// A sample's object (-1: no surface), from the compact buffer the G-buffer
// pass writes; an object has one material (shader instance) in a frame.
int objectOf(int s) { return texelFetch(surfaceTexels, s).x; }
ivec4 cellOfObject(int object) { return texelFetch(cellTexels, object); }
int materialOf(int s) { int object = objectOf(s); return object < 0 ? -1 : cellOfObject(object).w; }
// A shading point found by elect or refine, for the scatters (kBindPoints; its cursor follows
// both rounds' counts).
void appendPoint(int i) { points[atomicAdd(counts[6 * push.materials], 1)] = i; }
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
// The representative, for sample i's surface, of the cell `offset` samples
// from i's (its first sample at `cell`): most often the one the sample at the
// same place there already found.
int representativeNear(ivec2 at, ivec2 offset, ivec2 cell, ivec2 size, int object)
{
    ivec2 q = at + offset;
    if (q.x >= 0 && q.y >= 0 && q.x < push.width && q.y < push.height) {
        int j = q.y * push.width + q.x;
        int r = texelFetch(representativeTexels, j).x;
        if (objectOf(j) == object && r >= 0) return r;
    }
    return findRepresentative(cell, size, object);
}
// The bucket coordinates of the first sample of the cell holding sample `g` (frame coordinates).
ivec2 cellOf(ivec2 g, ivec2 size)
{
    return ivec2(floor(vec2(g) / vec2(size))) * size - ivec2(push.originX, push.originY);
}
)";

// Elect and composite visit the samples of their region (SamplePassPush).
constexpr const char* kRegionSample = R"(
bool regionSample(out ivec2 at)
{
    ivec2 r = ivec2(gl_GlobalInvocationID.xy);
    at = r + ivec2(push.regionX0, push.regionY0);  // the sample, bucket coordinates
    return r.x < push.regionWidth && r.y < push.regionHeight;
}
)";

constexpr const char* kElect = R"(
void main()
{
    ivec2 at;
    if (!regionSample(at)) return;
    int i = at.y * push.width + at.x;
    int object = objectOf(i);
    if (object < 0) {
        representative[i] = -1;
        return;
    }
    ivec4 shading = cellOfObject(object);  // its shading cells' size, and its material
    int material = shading.w;
    ivec2 size = shading.xy;
    ivec2 g = at + ivec2(push.originX, push.originY);
    int r = findRepresentative(cellOf(g, size), size, object);
    representative[i] = r;
    if (r == i) {
        atomicAdd(counts[material], 1);
        appendPoint(i);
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
        int q = representativeNear(at, neighbours[k] * size, c + neighbours[k] * size, size, object);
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
            if (representative[i] != r) continue;  // another surface's sample, or none
            int q = findRepresentative(cellOf(at + origin, quarter), quarter, object);
            representative[i] = -2 - q;
            if (q == i && i != r) {
                refine[i] = 2;
                appendPoint(i);
                ++added;
            }
        }
    if (added > 0) atomicAdd(counts[3 * push.materials + material], added);
}
)";

// One invocation per cell (its representative, from the lists), over its samples of its surface
// (the samples with no surface keep the zeros the buffer was filled with). "smooth": each sample
// blends the four cells around it, weighted bilinearly by where it lies between their
// representatives (where a wholly covered cell has it: the sample nearest its centre, the first of
// those); a cell the surface does not cover gives the cell's own representative instead. The
// neighbourhood's nine cells are looked up once for all the cell's samples.
constexpr const char* kSpread = R"(
vec4 pickOf3(vec4 a, vec4 b, vec4 c, int k) { return k == 0 ? a : k == 1 ? b : c; }
void main()
{
    int k = int(gl_GlobalInvocationID.x);
    if (k >= push.listCount) return;
    int r = int(texelFetch(listTexels, k).x);
    int object = objectOf(r);
    ivec4 cell = cellOfObject(object);
    ivec2 origin = ivec2(push.originX, push.originY);
    ivec2 corner = cellOf(ivec2(r % push.width, r / push.width) + origin, cell.xy);  // bucket coordinates
    ivec2 own = ivec2(floor(vec2(corner + origin) / vec2(cell.xy)));  // the cell, in cells of the frame
    // The colours of the 3 x 3 cells around (row by row), for "smooth".
    vec4 near[9];
    for (int n = 0; n < 9; ++n) {
        ivec2 d = ivec2(n % 3, n / 3) - 1;
        int q = d == ivec2(0) || cell.z == 0 ? r : findRepresentative(corner + d * cell.xy, cell.xy, object);
        near[n] = texelFetch(colorTexels, q >= 0 ? q : r);
    }
    vec2 representativeAt = vec2(cell.xy / 2) + 0.5 - vec2(1 - (cell.xy & 1));
    for (int y = 0; y < cell.y; ++y)
        for (int x = 0; x < cell.x; ++x) {
            ivec2 at = corner + ivec2(x, y);
            if (at.x < 0 || at.y < 0 || at.x >= push.width || at.y >= push.height) continue;
            int i = at.y * push.width + at.x;
            int ri = texelFetch(representativeTexels, i).x;
            if (ri < -1 && objectOf(i) == object) {  // a refined cell's sample: its quarter's point
                shaded[i] = texelFetch(colorTexels, -2 - ri);
                continue;
            }
            if (ri != r) continue;  // another surface's sample
            if (cell.z == 0) {
                shaded[i] = near[4];
                continue;
            }
            vec2 f = (vec2(at + origin) + 0.5 - representativeAt) / vec2(cell.xy);
            vec2 c0 = floor(f);
            vec2 w = f - c0;
            ivec2 d0 = ivec2(c0) - own + 1;  // the first of the four cells in the 3 x 3, 0 or 1 each way
            vec4 corners[4];  // the four cells around the sample, row by row
            for (int v = 0; v < 2; ++v) {
                int rowIndex = d0.y + v;
                vec4 a = pickOf3(near[0], near[3], near[6], rowIndex);
                vec4 b = pickOf3(near[1], near[4], near[7], rowIndex);
                vec4 c = pickOf3(near[2], near[5], near[8], rowIndex);
                corners[2 * v] = pickOf3(a, b, c, d0.x);
                corners[2 * v + 1] = pickOf3(a, b, c, d0.x + 1);
            }
            vec4 sum = vec4(0.0);
            for (int n = 0; n < 4; ++n) {
                float weight = ((n & 1) != 0 ? w.x : 1.0 - w.x) * ((n >> 1) != 0 ? w.y : 1.0 - w.y);
                sum += weight * corners[n];
            }
            shaded[i] = sum;
        }
}
)";

constexpr const char* kComposite = R"(
void main()
{
    ivec2 at;
    if (!regionSample(at)) return;
    int i = at.y * push.width + at.x;
    if (materialOf(i) < 0) return;
    nearestZ[i] = min(nearestZ[i], intBitsToFloat(texelFetch(surfaceTexels, i).y));
    vec4 c = texelFetch(shadedTexels, i);
    if (push.layer == 0) opaque[i] = c;
    else accum[i] += (1.0 - accum[i].a) * c;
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
    vec4 sum = vec4(0.0);
    float weightSum = 0.0;
    for (int dj = -push.reachY; dj < push.samplesY + push.reachY; ++dj) {
        int gj = pixel.y * push.samplesY + dj;
        for (int di = -push.reachX; di < push.samplesX + push.reachX; ++di) {
            int gi = pixel.x * push.samplesX + di;
            float w = texelFetch(weightTexels, (dj + push.reachY) * tableWidth + di + push.reachX).x;
            if (w == 0.0 || push.depthOnly != 0) continue;
            int s = (gj - push.originY) * push.width + gi - push.originX;
            sum += w * layered(s);
            weightSum += w;
        }
    }
    float z = 1.0 / 0.0;
    for (int dj = 0; dj < push.samplesY; ++dj)
        for (int di = 0; di < push.samplesX; ++di) {
            int s = (pixel.y * push.samplesY + dj - push.originY) * push.width + pixel.x * push.samplesX + di - push.originX;
            z = min(z, nearestDepth(s));
        }
    int o = p.y * push.pixelsWide + p.x;
    pixels[o] = weightSum > 0.0 ? sum / weightSum : vec4(0.0);
    pixelZ[o] = z;
}
)";

// A sample's colour over all layers (bucket coordinates).
constexpr const char* kLayered = R"(
vec4 layered(int s)
{
    if (push.layered == 0) return texelFetch(shadedTexels, s);
    vec4 a = texelFetch(accumTexels, s);
    return a + (1.0 - a.a) * texelFetch(opaqueTexels, s);
}
float nearestDepth(int s)
{
    if (push.layered != 0) return texelFetch(nearestZTexels, s).x;
    ivec2 surface = texelFetch(surfaceTexels, s).xy;  // the object, and the bits of its depth
    return surface.x < 0 ? 1.0 / 0.0 : intBitsToFloat(surface.y);
}
int tableSize() { return (push.samplesX + 2 * push.reachX) * (push.samplesY + 2 * push.reachY); }
)";

// Rows: one invocation per sample row of the bucket and run of RESOLVE_RUN output pixel
// columns. Each sample is read once for all the run's pixels its filter reaches (a pixel's taps
// overlap its neighbours'); per pixel, its taps are summed in the same order as one at a time.
constexpr const char* kResolveRows = R"(
void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);  // (run of pixel columns, sample row), bucket coordinates
    int first = p.x * RESOLVE_RUN;
    if (first >= push.pixelsWide || p.y >= push.height) return;
    int rowStart = p.y * push.width - push.originX;
    int taps = push.samplesX + 2 * push.reachX;
    int g0 = (first + push.pixelX0) * push.samplesX - push.reachX;  // the run's first tap (frame x)
    vec4 sum[RESOLVE_RUN];
    float weightSum[RESOLVE_RUN], z[RESOLVE_RUN];
    for (int j = 0; j < RESOLVE_RUN; ++j) {
        sum[j] = vec4(0.0);
        weightSum[j] = 0.0;
        z[j] = 1.0 / 0.0;
    }
    float across[RESOLVE_ROW_TAPS];  // the row's weights, read once
    for (int k = 0; k < taps; ++k) across[k] = texelFetch(weightTexels, tableSize() + k).x;
    for (int t = 0; t < (RESOLVE_RUN - 1) * push.samplesX + taps; ++t) {
        int gi = g0 + t;
        int s = rowStart + gi;
        vec4 c = push.depthOnly == 0 ? layered(s) : vec4(0.0);
        bool inside = t >= push.reachX && t < push.reachX + RESOLVE_RUN * push.samplesX;
        float d = inside ? nearestDepth(s) : 1.0 / 0.0;
        for (int j = 0; j < RESOLVE_RUN; ++j) {
            int tap = t - j * push.samplesX;  // of pixel first + j
            if (tap < 0 || tap >= taps) continue;
            float w = across[tap];
            if (w != 0.0 && push.depthOnly == 0) {
                sum[j] += w * c;
                weightSum[j] += w;
            }
            if (tap >= push.reachX && tap < push.reachX + push.samplesX) z[j] = min(z[j], d);
        }
    }
    for (int j = 0; j < RESOLVE_RUN; ++j) {
        if (first + j >= push.pixelsWide) break;
        rows[p.y * push.pixelsWide + first + j] = sum[j];
        rowExtras[p.y * push.pixelsWide + first + j] = vec2(weightSum[j], z[j]);
    }
}
)";

constexpr const char* kResolveColumns = R"(
void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= push.pixelsWide || p.y >= push.pixelsHigh) return;
    int pixelRow = p.y + push.pixelY0;
    int down = tableSize() + push.samplesX + 2 * push.reachX;
    vec4 sum = vec4(0.0);
    float weightSum = 0.0, z = 1.0 / 0.0;
    for (int dj = -push.reachY; dj < push.samplesY + push.reachY; ++dj) {
        int gj = pixelRow * push.samplesY + dj;
        int r = (gj - push.originY) * push.pixelsWide + p.x;
        float w = texelFetch(weightTexels, down + dj + push.reachY).x;
        vec2 extras = texelFetch(rowExtraTexels, r).xy;
        if (push.depthOnly == 0) {
            sum += w * texelFetch(rowTexels, r);
            weightSum += w * extras.x;
        }
        if (dj >= 0 && dj < push.samplesY) z = min(z, extras.y);
    }
    int o = p.y * push.pixelsWide + p.x;
    pixels[o] = weightSum > 0.0 ? sum / weightSum : vec4(0.0);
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
        case SamplePass::Composite: return "composite";
        case SamplePass::Resolve: return "resolve";
        case SamplePass::ResolveRows: return "resolve rows";
        case SamplePass::ResolveColumns: return "resolve columns";
    }
    return "?";
}

std::string samplePassGlsl(SamplePass pass) {
    switch (pass) {
        case SamplePass::Elect: return header(kSampleGroup, 1) + kFindRepresentative + kRegionSample + kElect;
        case SamplePass::Scatter: return header(kSampleGroup, 1) + kScatter;
        case SamplePass::Contrast: return header(kSampleGroup, 1) + kFindRepresentative + kContrast;
        case SamplePass::Refine: return header(kSampleGroup, 1) + kFindRepresentative + kRefine;
        case SamplePass::Spread: return header(kSampleGroup, 1) + kFindRepresentative + kSpread;
        case SamplePass::Composite: return header(kSampleGroup, 1) + kRegionSample + kComposite;
        case SamplePass::Resolve: return header(kPixelGroup, kPixelGroup) + kLayered + kResolve;
        case SamplePass::ResolveRows:
            return header(kPixelGroup, kPixelGroup) + "#define RESOLVE_RUN " + std::to_string(kResolveRun) + "\n" +
                   "#define RESOLVE_ROW_TAPS " + std::to_string(kResolveRowTaps) + "\n" + kLayered + kResolveRows;
        case SamplePass::ResolveColumns: return header(kPixelGroup, kPixelGroup) + kLayered + kResolveColumns;
    }
    return {};
}

void samplePassGroups(SamplePass pass, const SamplePassPush& push, unsigned groups[3]) {
    groups[2] = 1;
    if (pass == SamplePass::Resolve || pass == SamplePass::ResolveColumns || pass == SamplePass::ResolveRows) {
        const unsigned across = pass == SamplePass::ResolveRows ? unsigned(push.pixelsWide + kResolveRun - 1) / kResolveRun
                                                                : unsigned(push.pixelsWide);
        groups[0] = (across + kPixelGroup - 1) / kPixelGroup;
        groups[1] = unsigned((pass == SamplePass::ResolveRows ? push.height : push.pixelsHigh) + kPixelGroup - 1) / kPixelGroup;
        return;
    }
    if (pass == SamplePass::Contrast || pass == SamplePass::Refine || pass == SamplePass::Spread ||
        pass == SamplePass::Scatter) {  // per list entry or point
        groups[0] = unsigned(push.listCount + kSampleGroup - 1) / kSampleGroup;
        groups[1] = 1;
        return;
    }
    const bool region = pass == SamplePass::Elect || pass == SamplePass::Composite;
    groups[0] = unsigned((region ? push.regionWidth : push.width) + kSampleGroup - 1) / kSampleGroup;  // a row of groups per sample row
    groups[1] = unsigned(region ? push.regionHeight : push.height);
}

}  // namespace shadetree::render

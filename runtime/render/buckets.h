// Buckets (docs/renderer.md): the image renders in rectangles of pixels whose
// samples, with the pixel filter's reach around them, fit a memory budget;
// and the shading cells that decide which samples share shading.
#pragma once

#include <cstddef>
#include <vector>

namespace shadetree::render {

// A shading cell: the samples (cell width x height of the sample grid, cells
// aligned to the frame's sample grid) of one surface that share one shading
// point. Its area is ShadingRate pixels, in powers of two per side, so cells
// of every size start on the boundaries of the largest.
struct ShadingCell {
    int width = 1, height = 1;
};
ShadingCell shadingCell(int samplesX, int samplesY, double shadingRate);
constexpr int kMaxShadingCell = 16;  // samples per side

struct Bucket {
    int pixelX0 = 0, pixelY0 = 0, pixelsWide = 0, pixelsHigh = 0;  // the output pixels it resolves
    int originX = 0, originY = 0;                                  // its first sample in the frame's sample grid
};

struct BucketPlanInput {
    int xres = 0, yres = 0;          // pixels
    int samplesX = 1, samplesY = 1;  // per pixel
    int reachX = 0, reachY = 0;      // the filter's reach beyond a pixel, samples
    int align = 1;                   // buckets start on multiples of this many samples (the largest shading cell)
    int guard = 0;                   // extra samples around the reach (smooth interpolation reads a cell further)
    size_t bytesPerSample = 1;       // every per-sample buffer together
    size_t budgetBytes = 0;          // what a bucket's samples may take
    size_t maxSamples = 0;           // per bucket: the device's limits (buffer range, dispatch size)
    int maxWidth = 0, maxHeight = 0; // per bucket, samples: framebuffer and viewport limits
    int bucketWidth = 0, bucketHeight = 0;  // pixels: Option "limits" "bucketsize" (0: from the budget)
};

struct BucketPlan {
    int width = 0, height = 0;    // every bucket's sample grid (the last row and column may lie partly outside)
    int marginX = 0, marginY = 0; // samples before a bucket's first pixel's samples
    std::vector<Bucket> buckets;  // rows top first, left to right
};

BucketPlan planBuckets(const BucketPlanInput& in);

}  // namespace shadetree::render

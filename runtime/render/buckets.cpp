#include "buckets.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace shadetree::render {
namespace {

int nearestPowerOfTwo(double x) {
    const int e = int(std::lround(std::log2(std::max(x, 1.0))));
    return std::clamp(1 << std::clamp(e, 0, 30), 1, kMaxShadingCell);
}

int roundUp(int x, int step) { return (x + step - 1) / step * step; }

}  // namespace

ShadingCell shadingCell(int samplesX, int samplesY, double shadingRate) {
    // The side along x follows the pixel's samples; the other keeps the area at ShadingRate pixels.
    const double area = samplesX * samplesY * std::max(shadingRate, 1e-6);
    ShadingCell c;
    c.width = nearestPowerOfTwo(samplesX * std::sqrt(std::max(shadingRate, 1e-6)));
    c.height = nearestPowerOfTwo(area / c.width);
    return c;
}

BucketPlan planBuckets(const BucketPlanInput& in) {
    BucketPlan plan;
    plan.marginX = roundUp(in.reachX + in.guard, in.align);
    plan.marginY = roundUp(in.reachY + in.guard, in.align);
    // Pixel steps whose samples start on the alignment.
    const int stepX = in.align / std::gcd(in.align, in.samplesX), stepY = in.align / std::gcd(in.align, in.samplesY);
    auto samplesWide = [&](int pixels) { return pixels * in.samplesX + 2 * plan.marginX; };
    auto samplesHigh = [&](int pixels) { return pixels * in.samplesY + 2 * plan.marginY; };
    auto fits = [&](int tw, int th) {
        const size_t n = size_t(samplesWide(tw)) * size_t(samplesHigh(th));
        return n * in.bytesPerSample <= in.budgetBytes && n <= in.maxSamples && samplesWide(tw) <= in.maxWidth &&
               samplesHigh(th) <= in.maxHeight;
    };
    int tw, th;
    if (in.bucketWidth > 0 && in.bucketHeight > 0) {
        tw = roundUp(std::min(in.bucketWidth, in.xres), stepX);
        th = roundUp(std::min(in.bucketHeight, in.yres), stepY);
    } else {
        // The fewest buckets that fit: split the longer side (in samples) first.
        int columns = 1, rows = 1;
        for (;;) {
            tw = roundUp((in.xres + columns - 1) / columns, stepX);
            th = roundUp((in.yres + rows - 1) / rows, stepY);
            if (fits(tw, th) || (tw <= stepX && th <= stepY)) break;
            const bool splitX = th <= stepY || (tw > stepX && samplesWide(tw) >= samplesHigh(th));
            if (splitX) ++columns;
            else ++rows;
        }
    }
    plan.width = samplesWide(tw);
    plan.height = samplesHigh(th);
    for (int y = 0; y < in.yres; y += th)
        for (int x = 0; x < in.xres; x += tw) {
            Bucket b;
            b.pixelX0 = x;
            b.pixelY0 = y;
            b.pixelsWide = std::min(tw, in.xres - x);
            b.pixelsHigh = std::min(th, in.yres - y);
            b.originX = x * in.samplesX - plan.marginX;
            b.originY = y * in.samplesY - plan.marginY;
            plan.buckets.push_back(b);
        }
    return plan;
}

}  // namespace shadetree::render

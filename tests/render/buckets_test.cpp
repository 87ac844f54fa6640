// Bucket planning and shading cells (runtime/render/buckets.h): every pixel
// in exactly one bucket, buckets within the budget and the device's limits,
// starting on shading-cell boundaries; cells of ShadingRate pixels.
#include <gtest/gtest.h>

#include <vector>

#include "runtime/render/buckets.h"

namespace shadetree::render {
namespace {

BucketPlanInput input(int xres, int yres, int s, size_t budget) {
    BucketPlanInput in;
    in.xres = xres;
    in.yres = yres;
    in.samplesX = in.samplesY = s;
    in.reachX = in.reachY = s;  // a filter 2 pixels wide
    in.align = 4;
    in.bytesPerSample = 100;
    in.budgetBytes = budget;
    in.maxSamples = size_t(1) << 30;
    in.maxWidth = in.maxHeight = 16384;
    return in;
}

void expectCoversOnce(const BucketPlanInput& in, const BucketPlan& plan) {
    std::vector<int> covered(size_t(in.xres) * in.yres, 0);
    for (const Bucket& b : plan.buckets) {
        EXPECT_EQ(b.originX % in.align, 0);
        EXPECT_EQ(b.originY % in.align, 0);
        // The bucket's samples hold its pixels' samples and the filter's reach around them.
        EXPECT_LE(b.originX, b.pixelX0 * in.samplesX - in.reachX);
        EXPECT_LE(b.originY, b.pixelY0 * in.samplesY - in.reachY);
        EXPECT_GE(b.originX + plan.width, (b.pixelX0 + b.pixelsWide) * in.samplesX + in.reachX);
        EXPECT_GE(b.originY + plan.height, (b.pixelY0 + b.pixelsHigh) * in.samplesY + in.reachY);
        for (int y = b.pixelY0; y < b.pixelY0 + b.pixelsHigh; ++y)
            for (int x = b.pixelX0; x < b.pixelX0 + b.pixelsWide; ++x) ++covered[size_t(y) * in.xres + x];
    }
    for (int c : covered) ASSERT_EQ(c, 1);
}

TEST(Buckets, SmallImageIsOneBucket) {
    const BucketPlanInput in = input(320, 240, 2, size_t(256) << 20);
    const BucketPlan plan = planBuckets(in);
    EXPECT_EQ(plan.buckets.size(), 1u);
    expectCoversOnce(in, plan);
}

TEST(Buckets, LargeImageSplitsWithinTheBudget) {
    const size_t budget = size_t(64) << 20;
    const BucketPlanInput in = input(3840, 2160, 8, budget);
    const BucketPlan plan = planBuckets(in);
    EXPECT_GT(plan.buckets.size(), 100u);
    EXPECT_LE(size_t(plan.width) * plan.height * in.bytesPerSample, budget);
    expectCoversOnce(in, plan);
}

TEST(Buckets, DeviceLimitsBoundTheBucket) {
    BucketPlanInput in = input(4000, 300, 4, size_t(1) << 40);
    in.maxWidth = 4096;
    in.maxSamples = 1 << 20;
    const BucketPlan plan = planBuckets(in);
    EXPECT_LE(plan.width, 4096);
    EXPECT_LE(size_t(plan.width) * plan.height, in.maxSamples);
    expectCoversOnce(in, plan);
}

TEST(Buckets, BucketSizeOptionSetsThePixels) {
    BucketPlanInput in = input(100, 50, 3, size_t(1) << 40);
    in.bucketWidth = 16;
    in.bucketHeight = 16;
    const BucketPlan plan = planBuckets(in);
    EXPECT_EQ(plan.buckets.size(), size_t(7 * 4));  // 16 pixels of 3 samples start on 4-sample cells
    expectCoversOnce(in, plan);
}

TEST(ShadingCells, AreaIsTheShadingRate) {
    struct Case { int samples; double rate; int width, height; };
    for (const Case& c : {Case{1, 4.0, 2, 2}, Case{2, 1.0, 2, 2}, Case{4, 0.5, 4, 2}, Case{8, 0.25, 4, 4}, Case{8, 1.0, 8, 8},
                          Case{2, 0.25, 1, 1}, Case{1, 1.0, 1, 1}}) {
        const ShadingCell cell = shadingCell(c.samples, c.samples, c.rate);
        EXPECT_EQ(cell.width, c.width) << c.samples << " samples, rate " << c.rate;
        EXPECT_EQ(cell.height, c.height) << c.samples << " samples, rate " << c.rate;
    }
    EXPECT_EQ(shadingCell(16, 16, 100.0).width, kMaxShadingCell);
}

}  // namespace
}  // namespace shadetree::render

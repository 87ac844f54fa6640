// Pixel filters: each against its formula written again here in another
// shape (radial against separable, another scaling, another Bessel
// function), closed forms at known points, symmetry, the support, and the
// layout of the weight table the resolve indexes.
#include <gtest/gtest.h>

#include <math.h>  // j1: glibc's Bessel function, beside the library's std::cyl_bessel_j

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "runtime/render/pixel_filter.h"

using namespace shadetree;
using render::FilterTable;
using render::makeFilterTable;
using render::pixelFilterWeight;
using scene::PixelFilter;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Both sides are double evaluations of one closed form, differing only in
// rounding (about 1e-15); 1e-12 of the weight's scale leaves room for that
// and for the two Bessel implementations, and catches any wrong term.
constexpr double kTolerance = 1e-12;

bool inBox(double x, double y, double w, double h) { return 2 * std::abs(x) <= w && 2 * std::abs(y) <= h; }

// Mitchell and Netravali's two-parameter cubic, over |t| < 2, in Horner form.
double cubicBC(double t, double b, double c) {
    t = std::abs(t);
    if (t < 1) return (6 - 2 * b + t * t * ((-18 + 12 * b + 6 * c) + t * (12 - 9 * b - 6 * c))) / 6;
    if (t < 2) return ((8 * b + 24 * c) + t * ((-12 * b - 48 * c) + t * ((6 * b + 30 * c) + t * (-b - 6 * c)))) / 6;
    return 0;
}

using Reference = std::function<double(double x, double y, double w, double h)>;

// Each filter as its source writes it, the support box aside.
const std::map<std::string, Reference>& references() {
    static const std::map<std::string, Reference> refs = {
        {"box", [](double, double, double, double) { return 1.0; }},
        {"triangle",
         [](double x, double y, double w, double h) {
             return std::max(0.0, (w / 2 - std::abs(x)) / (w / 2)) * std::max(0.0, (h / 2 - std::abs(y)) / (h / 2));
         }},
        // The RISpec's radial Catmull-Rom is twice the B = 0, C = 1/2 cubic of the radius.
        {"catmull-rom", [](double x, double y, double, double) { return 2 * cubicBC(std::sqrt(x * x + y * y), 0, 0.5); }},
        // Aqsis's spelling of the RISpec's gaussian: full widths, factor 8.
        {"gaussian",
         [](double x, double y, double w, double h) { return std::exp(-8 * (x * x / (w * w) + y * y / (h * h))); }},
        {"sinc",
         [](double x, double y, double w, double h) {
             auto axis = [](double t, double width) {
                 return t == 0 ? 1.0 : std::cos(0.5 * kPi * t / width) * std::sin(kPi * t) / (kPi * t);
             };
             return axis(x, w) * axis(y, h);
         }},
        {"bessel",
         [](double x, double y, double w, double h) {
             const double e = std::sqrt(x * x / (w * w / 4) + y * y / (h * h / 4));
             if (e >= 1) return 0.0;
             const double r = std::sqrt(x * x + y * y);
             return r == 0 ? kPi : std::cos(0.5 * kPi * e) * 2 * ::j1(kPi * r) / r;
         }},
        {"disk",
         [](double x, double y, double w, double h) { return x * x / (w * w / 4) + y * y / (h * h / 4) < 1 ? 1.0 : 0.0; }},
        // Each half width spans the cubic's [0, 2].
        {"mitchell",
         [](double x, double y, double w, double h) {
             return cubicBC(x / (w / 4), 1.0 / 3, 1.0 / 3) * cubicBC(y / (h / 4), 1.0 / 3, 1.0 / 3);
         }},
        // Harris's window in its textbook form, v in [0, 1] across the support.
        {"blackman-harris",
         [](double x, double y, double w, double h) {
             auto axis = [](double v) {
                 return 0.35875 - 0.48829 * std::cos(2 * kPi * v) + 0.14128 * std::cos(4 * kPi * v) -
                        0.01168 * std::cos(6 * kPi * v);
             };
             return axis(x / w + 0.5) * axis(y / h + 0.5);
         }},
        {"lanczos",
         [](double x, double y, double w, double h) {
             auto axis = [](double t, double a) {
                 if (std::abs(t) >= a) return 0.0;
                 return t == 0 ? 1.0 : a * std::sin(kPi * t) * std::sin(kPi * t / a) / (kPi * kPi * t * t);
             };
             return axis(x, w / 2) * axis(y, h / 2);
         }},
        {"separable-catmull-rom",
         [](double x, double y, double, double) { return 2 * cubicBC(x, 0, 0.5) * 2 * cubicBC(y, 0, 0.5); }},
    };
    return refs;
}

double weight(const std::string& name, double w, double h, double x, double y) {
    return pixelFilterWeight(PixelFilter{name, w, h}, x, y);
}

const std::pair<double, double> kWidths[] = {{1, 1}, {2, 2}, {3, 2.5}, {4, 4}, {6, 5}, {8, 8}};

}  // namespace

// Every name the RIB reader accepts has a formula here, and a reference in this test.
TEST(PixelFilter, EveryKnownNameHasAFormula) {
    for (const std::string& name : scene::knownPixelFilterNames()) {
        EXPECT_TRUE(render::hasPixelFilterFormula(name)) << name;
        EXPECT_TRUE(references().count(name)) << name;
        EXPECT_EQ(makeFilterTable(PixelFilter{name, 2, 2}, 2, 2).warning, "") << name;
    }
    EXPECT_EQ(references().size(), scene::knownPixelFilterNames().size());
    EXPECT_FALSE(render::hasPixelFilterFormula("blurry"));
}

TEST(PixelFilter, MatchesItsFormulaWrittenAgain) {
    for (const auto& [name, ref] : references())
        for (auto [w, h] : kWidths)
            for (int i = -13; i <= 13; ++i)
                for (int j = -13; j <= 13; ++j) {
                    // A grid that reaches past the support and lands on its edges.
                    const double x = i * w / 24, y = j * h / 24;
                    const double expected = inBox(x, y, w, h) ? ref(x, y, w, h) : 0.0;
                    EXPECT_NEAR(weight(name, w, h, x, y), expected, kTolerance * std::max(1.0, std::abs(expected)))
                        << name << " " << w << "x" << h << " at (" << x << ", " << y << ")";
                }
}

TEST(PixelFilter, SymmetricInEachAxis) {
    for (const std::string& name : scene::knownPixelFilterNames())
        for (auto [w, h] : kWidths)
            for (double x : {0.0, 0.1, 0.37, 0.5, 0.9, 1.3, 2.2})
                for (double y : {0.0, 0.2, 0.45, 0.8, 1.1, 1.9}) {
                    const double v = weight(name, w, h, x, y);
                    EXPECT_DOUBLE_EQ(weight(name, w, h, -x, y), v) << name << " at (" << x << ", " << y << ")";
                    EXPECT_DOUBLE_EQ(weight(name, w, h, x, -y), v) << name << " at (" << x << ", " << y << ")";
                    EXPECT_DOUBLE_EQ(weight(name, w, h, -x, -y), v) << name << " at (" << x << ", " << y << ")";
                    if (w == h) {
                        EXPECT_DOUBLE_EQ(weight(name, w, h, y, x), v) << name << " at (" << x << ", " << y << ")";
                    }
                }
}

TEST(PixelFilter, ZeroOutsideTheSupport) {
    for (const std::string& name : scene::knownPixelFilterNames())
        for (auto [w, h] : kWidths)
            for (double past : {1e-9, 0.01, 0.5, 3.0})
                for (double along : {0.0, 0.3 * h, -0.5 * h}) {
                    EXPECT_EQ(weight(name, w, h, w / 2 + past, along * w / h), 0.0) << name << " " << w << "x" << h;
                    EXPECT_EQ(weight(name, w, h, -w / 2 - past, along), 0.0) << name << " " << w << "x" << h;
                    EXPECT_EQ(weight(name, w, h, along * w / h, h / 2 + past), 0.0) << name << " " << w << "x" << h;
                    EXPECT_EQ(weight(name, w, h, along * w / h, -h / 2 - past), 0.0) << name << " " << w << "x" << h;
                }
}

TEST(PixelFilter, BoxIsOneOverTheClosedSupport) {
    EXPECT_EQ(weight("box", 2, 3, 0, 0), 1.0);
    EXPECT_EQ(weight("box", 2, 3, 0.99, -1.49), 1.0);
    EXPECT_EQ(weight("box", 2, 3, 1.0, 1.5), 1.0);  // the RISpec's range is closed
    EXPECT_EQ(weight("box", 2, 3, 1.0001, 0), 0.0);
}

TEST(PixelFilter, TriangleIsAProductOfTents) {
    EXPECT_DOUBLE_EQ(weight("triangle", 4, 2, 0, 0), 1.0);
    EXPECT_DOUBLE_EQ(weight("triangle", 4, 2, 1, 0), 0.5);  // half of the half width
    EXPECT_DOUBLE_EQ(weight("triangle", 4, 2, 0, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(weight("triangle", 4, 2, 1, 0.5), 0.25);
    EXPECT_NEAR(weight("triangle", 4, 2, 2, 0), 0.0, 1e-15);
}

TEST(PixelFilter, GaussianIsOneAtTheCentre) {
    EXPECT_DOUBLE_EQ(weight("gaussian", 2, 2, 0, 0), 1.0);
    EXPECT_DOUBLE_EQ(weight("gaussian", 2, 2, 1, 0), std::exp(-2.0));  // the edge of the RISpec's support
    EXPECT_DOUBLE_EQ(weight("gaussian", 4, 2, 1, 0.5), std::exp(-1.0));
}

// Radial: (0.6, 0.8) is at radius 1, where the Catmull-Rom cubic is 0, while
// the separable filter there is the product of two nonzero values.
TEST(PixelFilter, CatmullRomIsRadial) {
    EXPECT_DOUBLE_EQ(weight("catmull-rom", 4, 4, 0, 0), 2.0);
    EXPECT_NEAR(weight("catmull-rom", 4, 4, 0.6, 0.8), 0.0, 1e-15);
    EXPECT_NEAR(weight("catmull-rom", 4, 4, 0.6, 0.8), weight("catmull-rom", 4, 4, 1, 0), 1e-15);
    EXPECT_NEAR(weight("catmull-rom", 4, 4, 0.9, 1.2), weight("catmull-rom", 4, 4, 1.5, 0), 1e-12);
    EXPECT_LT(weight("catmull-rom", 4, 4, 1.5, 0), 0.0);  // the negative lobe
    // The product of the 1-D cubics: 2 (1 - 2.5 t^2 + 1.5 t^3) at t = 0.6 and 0.8.
    const double separable = 2 * (1 - 2.5 * 0.36 + 1.5 * 0.216) * 2 * (1 - 2.5 * 0.64 + 1.5 * 0.512);
    EXPECT_NEAR(weight("separable-catmull-rom", 4, 4, 0.6, 0.8), separable, 1e-12);
    EXPECT_GT(separable, 0.1);
}

// Aqsis's sinc: zero at whole pixel offsets, the cosine window elsewhere.
TEST(PixelFilter, SincIsWindowedAsAqsis) {
    EXPECT_DOUBLE_EQ(weight("sinc", 4, 4, 0, 0), 1.0);
    EXPECT_NEAR(weight("sinc", 4, 4, 1, 0), 0.0, 1e-15);
    EXPECT_NEAR(weight("sinc", 4, 4, 0.3, 2), 0.0, 1e-15);
    // sin(pi/2)/(pi/2) = 2/pi, windowed by cos(pi/16).
    EXPECT_NEAR(weight("sinc", 4, 4, 0.5, 0), 2 / kPi * std::cos(kPi / 16), 1e-15);
    EXPECT_LT(weight("sinc", 4, 4, 1.5, 0), 0.0);
}

TEST(PixelFilter, MitchellAtKnownPoints) {
    // B = C = 1/3: the cubic is 8/9 at 0, 1/18 at 1, -5/144 at 1.5, 0 at 2;
    // width 4 puts t at the offset in pixels.
    EXPECT_NEAR(weight("mitchell", 4, 4, 0, 0), 64.0 / 81, 1e-15);
    EXPECT_NEAR(weight("mitchell", 4, 4, 1, 0), 8.0 / 9 / 18, 1e-15);
    EXPECT_NEAR(weight("mitchell", 4, 4, 0, 1.5), 8.0 / 9 * -5.0 / 144, 1e-15);
    EXPECT_NEAR(weight("mitchell", 4, 4, 2, 0), 0.0, 1e-15);
    // Widths scale it: 8x2 at (1, 0.25) is 4x4 at (0.5, 0.5).
    EXPECT_NEAR(weight("mitchell", 8, 2, 1, 0.25), weight("mitchell", 4, 4, 0.5, 0.5), 1e-15);
}

TEST(PixelFilter, LanczosCrossesZeroAtWholePixels) {
    EXPECT_DOUBLE_EQ(weight("lanczos", 6, 6, 0, 0), 1.0);
    for (int k = 1; k <= 3; ++k) {
        EXPECT_NEAR(weight("lanczos", 6, 6, k, 0), 0.0, 1e-15) << k;
        EXPECT_NEAR(weight("lanczos", 6, 6, 0.4, -k), 0.0, 1e-15) << k;
    }
    EXPECT_LT(weight("lanczos", 6, 6, 1.5, 0), 0.0);
    EXPECT_GT(weight("lanczos", 6, 6, 2.5, 0), 0.0);
}

TEST(PixelFilter, DiskIsOneInsideItsEllipse) {
    EXPECT_EQ(weight("disk", 4, 2, 0, 0), 1.0);
    EXPECT_EQ(weight("disk", 4, 2, 1.99, 0), 1.0);
    EXPECT_EQ(weight("disk", 4, 2, 1.4, 0.7), 1.0);   // (0.7)^2 + (0.7)^2 < 1
    EXPECT_EQ(weight("disk", 4, 2, 1.5, 0.75), 0.0);  // (0.75)^2 + (0.75)^2 > 1, inside the box
    EXPECT_EQ(weight("disk", 4, 2, 2, 0), 0.0);
}

TEST(PixelFilter, BesselCrossesZeroAtJ1sFirstZero) {
    const double firstZeroOfJ1 = 3.8317059702075123156;
    EXPECT_DOUBLE_EQ(weight("bessel", 4, 4, 0, 0), kPi);  // the limit of 2 J1(pi r) / r
    EXPECT_NEAR(weight("bessel", 4, 4, 1e-7, 0), kPi, 1e-9);
    EXPECT_NEAR(weight("bessel", 4, 4, firstZeroOfJ1 / kPi, 0), 0.0, 1e-12);
    EXPECT_NEAR(weight("bessel", 4, 4, 0.6 * firstZeroOfJ1 / kPi, 0.8 * firstZeroOfJ1 / kPi), 0.0, 1e-12);
    EXPECT_LT(weight("bessel", 4, 4, 1.6, 0), 0.0);
}

TEST(PixelFilter, BlackmanHarrisAtTheCentreAndEdge) {
    EXPECT_NEAR(weight("blackman-harris", 4, 4, 0, 0), 1.0, 1e-15);
    // a0 - a1 + a2 - a3 at the edge of each axis.
    EXPECT_NEAR(weight("blackman-harris", 4, 4, 2, 0), 6e-5, 1e-15);
    EXPECT_NEAR(weight("blackman-harris", 4, 4, 2, -2), 6e-5 * 6e-5, 1e-15);
    EXPECT_NEAR(weight("blackman-harris", 4, 4, 1, 0), 0.35875 - 0.14128, 1e-15);  // a0 - a2 half way out
}

// ---------------------------------------------------------------- the table

namespace {

struct TableCase {
    PixelFilter filter;
    int sx, sy;
};

const TableCase kTableCases[] = {
    {{"gaussian", 2, 2}, 1, 1},        {{"gaussian", 2, 2}, 2, 3},  {{"mitchell", 4, 3}, 4, 4},
    {{"catmull-rom", 3, 3}, 3, 1},     {{"box", 1, 1}, 2, 2},       {{"sinc", 4.5, 2}, 3, 2},
    {{"bessel", 3.2, 3.2}, 5, 5},      {{"disk", 1.7, 2.9}, 1, 3},  {{"lanczos", 6, 4}, 2, 2},
    {{"blackman-harris", 3, 3}, 4, 1}, {{"triangle", 0.5, 0.5}, 4, 4},
    {{"separable-catmull-rom", 4, 4}, 16, 16},
};

std::string describe(const TableCase& c) {
    return c.filter.name + " " + std::to_string(c.filter.width) + "x" + std::to_string(c.filter.height) + " at " +
           std::to_string(c.sx) + "x" + std::to_string(c.sy);
}

}  // namespace

TEST(FilterTable, LayoutAsDocumented) {
    for (const TableCase& c : kTableCases) {
        const FilterTable t = makeFilterTable(c.filter, c.sx, c.sy);
        const int reachX = int(std::ceil(c.filter.width / 2 * c.sx)), reachY = int(std::ceil(c.filter.height / 2 * c.sy));
        ASSERT_EQ(t.reachX, reachX) << describe(c);
        ASSERT_EQ(t.reachY, reachY) << describe(c);
        ASSERT_EQ(t.weights.size(), size_t(c.sx + 2 * reachX) * size_t(c.sy + 2 * reachY)) << describe(c);
        for (int dj = -reachY; dj < c.sy + reachY; ++dj)
            for (int di = -reachX; di < c.sx + reachX; ++di) {
                const float stored = t.weights[size_t(dj + reachY) * (c.sx + 2 * reachX) + (di + reachX)];
                const double x = (di + 0.5) / c.sx - 0.5, y = (dj + 0.5) / c.sy - 0.5;
                EXPECT_EQ(stored, float(pixelFilterWeight(c.filter, x, y))) << describe(c) << " di " << di << " dj " << dj;
                EXPECT_EQ(t.at(di, dj), stored);
            }
    }
}

// The table's entry for a sample cell of the image's grid is the weight at
// that cell's centre relative to the pixel's centre, for any pixel.
TEST(FilterTable, EntriesAreTheWeightsOfTheSamplesAPixelGathers) {
    for (const TableCase& c : kTableCases)
        for (auto [px, py] : {std::pair{0, 0}, std::pair{3, 5}, std::pair{17, 2}}) {
            const FilterTable t = makeFilterTable(c.filter, c.sx, c.sy);
            for (int j = py * c.sy - t.reachY; j < (py + 1) * c.sy + t.reachY; ++j)
                for (int i = px * c.sx - t.reachX; i < (px + 1) * c.sx + t.reachX; ++i) {
                    const double x = (i + 0.5) / c.sx - (px + 0.5), y = (j + 0.5) / c.sy - (py + 0.5);
                    // Offsets computed two ways differ by rounding; the stored float by at most its last bit.
                    const double expected = pixelFilterWeight(c.filter, x, y);
                    EXPECT_NEAR(t.at(i - px * c.sx, j - py * c.sy), expected, 1e-6 * std::max(1.0, std::abs(expected)))
                        << describe(c) << " pixel " << px << "," << py << " cell " << i << "," << j;
                }
        }
}

// The reach takes in every sample with a weight: one cell further out is
// beyond the support on every side.
TEST(FilterTable, ReachCoversTheSupport) {
    for (const TableCase& c : kTableCases) {
        const FilterTable t = makeFilterTable(c.filter, c.sx, c.sy);
        auto offsetX = [&](int di) { return (di + 0.5) / c.sx - 0.5; };
        auto offsetY = [&](int dj) { return (dj + 0.5) / c.sy - 0.5; };
        for (int dj = -t.reachY - 1; dj <= c.sy + t.reachY; ++dj) {
            EXPECT_EQ(pixelFilterWeight(c.filter, offsetX(-t.reachX - 1), offsetY(dj)), 0.0) << describe(c);
            EXPECT_EQ(pixelFilterWeight(c.filter, offsetX(c.sx + t.reachX), offsetY(dj)), 0.0) << describe(c);
        }
        for (int di = -t.reachX - 1; di <= c.sx + t.reachX; ++di) {
            EXPECT_EQ(pixelFilterWeight(c.filter, offsetX(di), offsetY(-t.reachY - 1)), 0.0) << describe(c);
            EXPECT_EQ(pixelFilterWeight(c.filter, offsetX(di), offsetY(c.sy + t.reachY)), 0.0) << describe(c);
        }
    }
}

// A box one pixel wide on a 2x2 grid: the pixel's own four cells, a ring of zeros around.
TEST(FilterTable, BoxOfOnePixel) {
    const FilterTable t = makeFilterTable(PixelFilter{"box", 1, 1}, 2, 2);
    EXPECT_EQ(t.reachX, 1);
    EXPECT_EQ(t.reachY, 1);
    const std::vector<float> expected = {0, 0, 0, 0,  //
                                         0, 1, 1, 0,  //
                                         0, 1, 1, 0,  //
                                         0, 0, 0, 0};
    EXPECT_EQ(t.weights, expected);
}

TEST(FilterTable, KeepsNegativeLobes) {
    for (const char* name : {"mitchell", "catmull-rom", "separable-catmull-rom", "sinc", "lanczos", "bessel"}) {
        const FilterTable t = makeFilterTable(PixelFilter{name, 6, 6}, 4, 4);
        EXPECT_LT(*std::min_element(t.weights.begin(), t.weights.end()), 0.0f) << name;
    }
    for (const char* name : {"box", "triangle", "gaussian", "disk", "blackman-harris"}) {
        const FilterTable t = makeFilterTable(PixelFilter{name, 6, 6}, 4, 4);
        EXPECT_GE(*std::min_element(t.weights.begin(), t.weights.end()), 0.0f) << name;
    }
}

TEST(FilterTable, UnknownFilterWarnsAndFallsBackToGaussian) {
    const FilterTable t = makeFilterTable(PixelFilter{"blurry", 3, 2}, 2, 2, scene::Origin{"scene.rib", 7});
    EXPECT_EQ(t.warning, "scene.rib:7: pixel filter \"blurry\" is unknown; a gaussian 3 2 is used");
    EXPECT_EQ(t.weights, makeFilterTable(PixelFilter{"gaussian", 3, 2}, 2, 2).weights);
    EXPECT_DOUBLE_EQ(pixelFilterWeight(PixelFilter{"blurry", 3, 2}, 0.4, 0.2),
                     pixelFilterWeight(PixelFilter{"gaussian", 3, 2}, 0.4, 0.2));
}

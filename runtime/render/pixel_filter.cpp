#include "runtime/render/pixel_filter.h"

#include <cmath>
#include <cstdio>

namespace shadetree::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// sin(pi t) / (pi t): zero at the nonzero integers.
double sincPi(double t) { return t == 0 ? 1.0 : std::sin(kPi * t) / (kPi * t); }

// The Catmull-Rom cubic as the RISpec's RiCatmullRomFilter writes it: twice
// the Mitchell-Netravali cubic with B = 0, C = 1/2, so 2 at 0, 0 at 1 and
// from 2 on.
double catmullRomProfile(double t) {
    t = std::abs(t);
    if (t >= 2) return 0.0;
    const double t2 = t * t;
    return t < 1 ? 3 * t * t2 - 5 * t2 + 2 : -t * t2 + 5 * t2 - 8 * t + 4;
}

// The Mitchell-Netravali cubic ("Reconstruction filters in computer
// graphics", SIGGRAPH 1988), over |t| < 2.
double mitchellNetravali(double t, double b, double c) {
    t = std::abs(t);
    if (t >= 2) return 0.0;
    const double t2 = t * t, t3 = t2 * t;
    if (t < 1) return ((12 - 9 * b - 6 * c) * t3 + (-18 + 12 * b + 6 * c) * t2 + (6 - 2 * b)) / 6;
    return ((-b - 6 * c) * t3 + (6 * b + 30 * c) * t2 + (-12 * b - 48 * c) * t + (8 * b + 24 * c)) / 6;
}

// Harris's four-term Blackman-Harris window ("On the use of windows for
// harmonic analysis with the discrete Fourier transform", Proc. IEEE 1978),
// centred: u in [-1, 1] spans the window, 1 at u = 0, 6e-5 at the ends.
double blackmanHarris(double u) {
    return 0.35875 + 0.48829 * std::cos(kPi * u) + 0.14128 * std::cos(2 * kPi * u) + 0.01168 * std::cos(3 * kPi * u);
}

// The Lanczos kernel with `a` lobes each side: the sinc times a sinc
// stretched over [-a, a].
double lanczos(double t, double a) { return std::abs(t) >= a ? 0.0 : sincPi(t) * sincPi(t / a); }

// Aqsis's window for its sinc: a cosine that is 1 at 0 and would reach 0 at
// twice the support's half width.
double cosineWindowedSinc(double t, double width) { return std::cos(kPi / 2 * t / width) * sincPi(t); }

// Each formula gets (x, y) inside the support box and the filter's widths.
using Formula = double (*)(double x, double y, double width, double height);

struct NamedFormula {
    const char* name;
    Formula weigh;
};

// RISpec 3.2 appendix E: RiGaussianFilter.
double gaussian(double x, double y, double w, double h) {
    const double u = 2 * x / w, v = 2 * y / h;
    return std::exp(-2 * (u * u + v * v));
}

const NamedFormula kFormulas[] = {
    // RISpec 3.2 appendix E: RiBoxFilter, 1 over the support.
    {"box", [](double, double, double, double) { return 1.0; }},
    // RISpec 3.2 appendix E: RiTriangleFilter, a product of tents falling to 0
    // at the support's edges. (The appendix's code divides 1 - |x| by half the
    // width, which is the same for width 2 and not a tent for other widths.)
    {"triangle",
     [](double x, double y, double w, double h) { return (1 - std::abs(x) / (w / 2)) * (1 - std::abs(y) / (h / 2)); }},
    // RISpec 3.2 appendix E: RiCatmullRomFilter, radial in pixels whatever the widths.
    {"catmull-rom", [](double x, double y, double, double) { return catmullRomProfile(std::hypot(x, y)); }},
    {"gaussian", gaussian},
    // Aqsis (RiSincFilter in libs/core/filters.cpp): separable, each axis
    // sin(pi t) / (pi t) windowed by cos(pi t / (2 width)), width the whole
    // width. The RISpec's appendix writes sin(t) / t, whose first zero lies
    // past the usual widths; Aqsis scales by pi.
    {"sinc", [](double x, double y, double w, double h) { return cosineWindowedSinc(x, w) * cosineWindowedSinc(y, h); }},
    // Aqsis (RiBesselFilter): radial 2 J1(pi r) / r (pi at r = 0) inside the
    // ellipse of the widths, windowed by cos(pi/2 e), e the elliptical radius.
    {"bessel",
     [](double x, double y, double w, double h) {
         const double u = 2 * x / w, v = 2 * y / h, e2 = u * u + v * v;
         if (e2 >= 1) return 0.0;
         const double r = std::hypot(x, y);
         if (r == 0) return kPi;
         return std::cos(kPi / 2 * std::sqrt(e2)) * 2 * std::cyl_bessel_j(1.0, kPi * r) / r;
     }},
    // Aqsis (RiDiskFilter): 1 strictly inside the ellipse the widths span.
    {"disk",
     [](double x, double y, double w, double h) {
         const double u = 2 * x / w, v = 2 * y / h;
         return u * u + v * v < 1 ? 1.0 : 0.0;
     }},
    // Aqsis (RiMitchellFilter): separable Mitchell-Netravali with B = C = 1/3,
    // each half width spanning the cubic's [0, 2]. (Aqsis scales t by half as
    // much, reaching only t = 1 at the support's edge, which drops the
    // negative lobes the cubic is chosen for.)
    {"mitchell",
     [](double x, double y, double w, double h) {
         return mitchellNetravali(4 * x / w, 1.0 / 3, 1.0 / 3) * mitchellNetravali(4 * y / h, 1.0 / 3, 1.0 / 3);
     }},
    // Neither the RISpec nor Aqsis define the next three (PRMan's names).
    // Blackman-Harris: the window per axis over the support, separable.
    {"blackman-harris",
     [](double x, double y, double w, double h) { return blackmanHarris(2 * x / w) * blackmanHarris(2 * y / h); }},
    // Lanczos: separable, in pixels, with as many lobes as the half width, so
    // its zeros fall on whole pixel offsets and the window closes at the edge.
    {"lanczos", [](double x, double y, double w, double h) { return lanczos(x, w / 2) * lanczos(y, h / 2); }},
    // Separable Catmull-Rom: the RISpec's Catmull-Rom cubic in x times in y.
    {"separable-catmull-rom",
     [](double x, double y, double, double) { return catmullRomProfile(x) * catmullRomProfile(y); }},
};

const NamedFormula* formulaFor(const std::string& name) {
    for (const NamedFormula& f : kFormulas)
        if (name == f.name) return &f;
    return nullptr;
}

}  // namespace

bool hasPixelFilterFormula(const std::string& name) { return formulaFor(name) != nullptr; }

double pixelFilterWeight(const scene::PixelFilter& f, double x, double y) {
    // The RISpec's support is the closed box [-width/2, width/2] x [-height/2, height/2].
    // (Aqsis rounds the widths up to whole pixels first; the RISpec does not, nor does this.)
    if (std::abs(x) > f.width / 2 || std::abs(y) > f.height / 2) return 0.0;
    const NamedFormula* formula = formulaFor(f.name);
    return (formula ? formula->weigh : gaussian)(x, y, f.width, f.height);
}

namespace {

// FilterTable::separable and its factors, through the largest weight's row and column.
void findFactors(const scene::PixelFilter& f, FilterTable& t) {
    auto weight = [&](int di, int dj) {
        return pixelFilterWeight(f, (di + 0.5) / t.samplesX - 0.5, (dj + 0.5) / t.samplesY - 0.5);
    };
    int ci = 0, cj = 0;
    double peak = 0;
    for (int dj = -t.reachY; dj < t.samplesY + t.reachY; ++dj)
        for (int di = -t.reachX; di < t.samplesX + t.reachX; ++di)
            if (std::abs(weight(di, dj)) > std::abs(peak)) {
                peak = weight(di, dj);
                ci = di;
                cj = dj;
            }
    if (peak == 0) return;
    std::vector<double> across, down;
    for (int di = -t.reachX; di < t.samplesX + t.reachX; ++di) across.push_back(weight(di, cj));
    for (int dj = -t.reachY; dj < t.samplesY + t.reachY; ++dj) down.push_back(weight(ci, dj) / peak);
    for (int dj = -t.reachY; dj < t.samplesY + t.reachY; ++dj)
        for (int di = -t.reachX; di < t.samplesX + t.reachX; ++di)
            if (std::abs(weight(di, dj) - across[size_t(di + t.reachX)] * down[size_t(dj + t.reachY)]) > 1e-7 * std::abs(peak))
                return;
    t.separable = true;
    t.across.assign(across.begin(), across.end());
    t.down.assign(down.begin(), down.end());
}

}  // namespace

FilterTable makeFilterTable(const scene::PixelFilter& f, int samplesX, int samplesY, const scene::Origin& where) {
    FilterTable t;
    t.samplesX = samplesX;
    t.samplesY = samplesY;
    t.reachX = int(std::ceil(f.width / 2 * samplesX));
    t.reachY = int(std::ceil(f.height / 2 * samplesY));
    t.weights.resize(size_t(t.columns()) * t.rows());
    for (int dj = -t.reachY; dj < samplesY + t.reachY; ++dj)
        for (int di = -t.reachX; di < samplesX + t.reachX; ++di) {
            const double x = (di + 0.5) / samplesX - 0.5, y = (dj + 0.5) / samplesY - 0.5;
            t.weights[size_t(dj + t.reachY) * t.columns() + size_t(di + t.reachX)] = float(pixelFilterWeight(f, x, y));
        }
    findFactors(f, t);
    if (!hasPixelFilterFormula(f.name)) {
        char text[256];
        std::snprintf(text, sizeof text, "\" is unknown; a gaussian %g %g is used", f.width, f.height);
        t.warning = where.prefix() + "pixel filter \"" + f.name + text;
    }
    return t;
}

std::vector<float> normalisedWeights(const std::vector<float>& part) {
    double sum = 0.0;
    for (float w : part) sum += w;
    std::vector<float> out;
    for (float w : part) out.push_back(sum > 0.0 ? float(w / sum) : 0.0f);
    return out;
}

std::vector<float> resolveWeights(const FilterTable& table) {
    std::vector<float> out;
    for (const std::vector<float>* part : {&table.weights, &table.across, &table.down}) {
        const std::vector<float> normalised = normalisedWeights(*part);
        out.insert(out.end(), normalised.begin(), normalised.end());
    }
    return out;
}

}  // namespace shadetree::render

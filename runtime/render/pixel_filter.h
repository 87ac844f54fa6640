// Pixel filters (RiPixelFilter, RISpec 3.2 section 4.3.2): the weight of a
// sample by its offset from the centre of the pixel it contributes to, and
// the table of those weights that the resolve applies to the sample grid.
#pragma once

#include <string>
#include <vector>

#include "runtime/scene/scene.h"

namespace shadetree::render {

// Whether pixelFilterWeight has a formula of its own for this filter name.
// It has one for every name the RIB reader accepts (scene::knownPixelFilterNames).
bool hasPixelFilterFormula(const std::string& name);

// The weight of a sample (x, y) pixels from the pixel's centre under filter
// f, in double precision: f's formula inside its support |x| <= width/2,
// |y| <= height/2 (some filters are narrower still, e.g. disk), 0 outside.
// Not normalised, and negative lobes are kept. A name without a formula is
// weighed as "gaussian" of the same widths (makeFilterTable warns of it).
double pixelFilterWeight(const scene::PixelFilter& f, double x, double y);

// The weights of the samples one pixel gathers, on a grid of samplesX by
// samplesY samples per pixel (both >= 1). Sample cell (i, j) of the image's
// sample grid lies at its centre, ((i + 0.5) / samplesX, (j + 0.5) / samplesY)
// in pixels. Pixel (px, py) gathers the cells
//     i in [px * samplesX - reachX, (px + 1) * samplesX + reachX)
//     j in [py * samplesY - reachY, (py + 1) * samplesY + reachY)
// with reachX = ceil(width / 2 * samplesX), reachY = ceil(height / 2 * samplesY).
// A cell's weight depends only on di = i - px * samplesX, dj = j - py * samplesY:
//     weights[(dj + reachY) * (samplesX + 2 * reachX) + (di + reachX)]
//         = pixelFilterWeight(f, (di + 0.5) / samplesX - 0.5, (dj + 0.5) / samplesY - 0.5)
// evaluated in double and stored as float: (samplesY + 2 * reachY) rows of
// (samplesX + 2 * reachX) weights, di fastest. The weights are not
// normalised: the resolve divides by the sum of the weights of the cells that
// exist, so that pixels at the image's borders come out right.
struct FilterTable {
    int samplesX = 1, samplesY = 1;
    int reachX = 0, reachY = 0;
    std::vector<float> weights;
    // For a filter name without a formula, "file:line: " and the fallback
    // used; empty otherwise.
    std::string warning;
    // When every weight is a column's factor times a row's (to float rounding:
    // box, triangle, gaussian, sinc, mitchell, ... but not the radial ones),
    // those factors, so the resolve can filter rows and then columns.
    bool separable = false;
    std::vector<float> across, down;  // columns() and rows() factors

    int columns() const { return samplesX + 2 * reachX; }
    int rows() const { return samplesY + 2 * reachY; }
    float at(int di, int dj) const { return weights[size_t(dj + reachY) * columns() + size_t(di + reachX)]; }
};

// `where`: the request that chose the filter, to locate the warning.
FilterTable makeFilterTable(const scene::PixelFilter& f, int samplesX, int samplesY, const scene::Origin& where = {});

// What the resolve passes read (sample_passes.h, kBindWeights): the table, then its across and
// down factors, each divided by its sum, so that the passes weigh colours by weights that sum to
// 1 and divide nothing (a sum of colours near float's largest then stays finite). A part whose
// weights do not sum above 0 is zeros: its pixels are 0.
std::vector<float> resolveWeights(const FilterTable& table);
// One part of it (the table, or the across or down factors) divided by its sum.
std::vector<float> normalisedWeights(const std::vector<float>& part);

}  // namespace shadetree::render

// The raster the geometry and mesh-cache tests dice for: 320x240 pixels,
// perspective, a focal length of 400 pixels, as a row-vector camera-to-raster
// matrix (p * M, then divide by w).
#pragma once

#include "runtime/scene/scene.h"

namespace shadetree::test {

inline scene::Matrix perspectiveRaster320x240() {
    scene::Matrix c(0.0);
    c[0] = glm::dvec4(400, 0, 160, 0);
    c[1] = glm::dvec4(0, -400, 120, 0);
    c[3] = glm::dvec4(0, 0, 1, 0);
    return c;
}

}  // namespace shadetree::test

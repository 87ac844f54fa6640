// RenderMan's camera (RISpec 3.2 section 4.1.1): camera space is left-handed
// and looks down +z; `Projection "perspective" "fov"` spans the shorter side
// of the screen window, whose default follows the frame aspect ratio; NDC
// runs over the screen window with y down; raster is NDC times the resolution.
#pragma once

#include "runtime/scene/scene.h"

namespace shadetree::render {

struct Projection {
    // Row-vector matrices (p * M, then divide by w), as the shaders' spaces.
    scene::Matrix cameraToScreen{1.0}, cameraToNdc{1.0}, cameraToRaster{1.0};
    // Column-vector (GLSL `M * vec4(P, 1)`) camera -> Vulkan clip space, with
    // reversed depth: depth = near / z, 1 at the near plane, towards 0 far away.
    glm::mat4 cameraToClip{1.0f};
    double screenWindow[4] = {-1, 1, -1, 1};  // left right bottom top
    double nearClip = 0.1, farClip = 1e30;
};

Projection makeProjection(const scene::Camera& camera, int xres, int yres);

// An orthographic camera's depth is linear in z from the near clip to the far one: with
// RenderMan's default far clip (RI_INFINITY) every z would round to one depth, and the nearest
// surface could not be told. The frame's farthest point (camera z) bounds it instead.
void fitOrthographicDepth(Projection& p, double farthestZ);

}  // namespace shadetree::render

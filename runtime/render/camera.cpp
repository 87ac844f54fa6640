#include "camera.h"

#include <algorithm>
#include <cmath>

namespace shadetree::render {

Projection makeProjection(const scene::Camera& cam, int xres, int yres) {
    Projection p;
    const double frameAspect = cam.frameAspectRatio.value_or(double(xres) * cam.pixelAspectRatio / double(yres));
    double l, r, b, t;
    if (cam.screenWindow) {
        l = (*cam.screenWindow)[0], r = (*cam.screenWindow)[1], b = (*cam.screenWindow)[2], t = (*cam.screenWindow)[3];
    } else if (frameAspect >= 1.0) {
        l = -frameAspect, r = frameAspect, b = -1, t = 1;
    } else {
        l = -1, r = 1, b = -1 / frameAspect, t = 1 / frameAspect;
    }
    p.screenWindow[0] = l, p.screenWindow[1] = r, p.screenWindow[2] = b, p.screenWindow[3] = t;
    // A perspective depth is near / z in a float (reversed, the far plane at infinity): its relative
    // precision is the float's at any near plane, which only has to keep near / z above the
    // smallest normal float out to the far plane (1e-10 reaches 1e28). An orthographic depth is
    // linear from near to far, so its near plane hardly matters; it keeps a floor as small.
    p.nearClip = std::max(cam.nearClip, 1e-10);
    p.farClip = cam.farClip;
    const double n = p.nearClip, f = p.farClip;

    // camera -> screen (row vectors): perspective divides x, y by z tan(fov/2).
    scene::Matrix s(0.0);
    if (cam.perspective) {
        const double k = 1.0 / std::tan(cam.fov * M_PI / 360.0);
        // With `v * m`, output j = sum over inputs i of v[i] * m[j][i].
        s[0][0] = k;
        s[1][1] = k;
        s[2][2] = f / (f - n);
        s[2][3] = -n * f / (f - n);
        s[3][2] = 1.0;  // w = z
    } else {
        s = scene::Matrix(1.0);
        s[2][2] = 1.0 / (f - n);
        s[2][3] = -n / (f - n);
    }
    p.cameraToScreen = s;
    // screen -> NDC: x from left to right, y from top to bottom.
    scene::Matrix ndc(1.0);
    ndc[0][0] = 1.0 / (r - l);
    ndc[0][3] = -l / (r - l);
    ndc[1][1] = -1.0 / (t - b);
    ndc[1][3] = t / (t - b);
    p.cameraToNdc = s * ndc;
    scene::Matrix raster(1.0);
    raster[0][0] = xres;
    raster[1][1] = yres;
    p.cameraToRaster = p.cameraToNdc * raster;

    // Vulkan clip space: x, y in [-1, 1] with y down, reversed depth near/z.
    glm::dmat4 c(0.0);  // column-vector convention: c[col][row]
    if (cam.perspective) {
        const double k = 1.0 / std::tan(cam.fov * M_PI / 360.0);
        // clip.x = (2k/(r-l)) x - ((r+l)/(r-l)) z ; w = z
        c[0][0] = 2 * k / (r - l);
        c[2][0] = -(r + l) / (r - l);
        c[1][1] = -2 * k / (t - b);
        c[2][1] = (t + b) / (t - b);
        c[3][2] = n;  // clip.z = near, so depth = near / z
        c[2][3] = 1.0;
    } else {
        c[0][0] = 2 / (r - l);
        c[3][0] = -(r + l) / (r - l);
        c[1][1] = -2 / (t - b);
        c[3][1] = (t + b) / (t - b);
        c[2][2] = -1.0 / (f - n);  // 1 at the near plane, 0 at the far one
        c[3][2] = f / (f - n);
        c[3][3] = 1.0;
    }
    p.cameraToClip = glm::mat4(c);
    return p;
}

void fitOrthographicDepth(Projection& p, double farthestZ) {
    const double n = p.nearClip, f = std::min(p.farClip, std::max(farthestZ * (1 + 1e-3) + 1e-3, 2 * n));
    p.cameraToClip[2][2] = float(-1.0 / (f - n));  // 1 at the near plane, 0 at the farthest point
    p.cameraToClip[3][2] = float(f / (f - n));
}

}  // namespace shadetree::render

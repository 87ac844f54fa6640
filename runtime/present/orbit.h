// Camera navigation for the viewer: orbit about a pivot in front of the
// camera, pan, dolly and fly, all as changes of the frame's world-to-camera
// matrix (RenderMan's row-vector convention, camera looking down +z with +y
// up), and back to the RIB's camera.
#pragma once

#include "runtime/scene/scene.h"

namespace shadetree::present {

struct Navigation {
    scene::Matrix home{1.0};           // the RIB's camera
    scene::Matrix worldToCamera{1.0};  // the camera now
    double pivotDistance = 1.0;        // the orbit's pivot: this far along the camera's +z
    double homePivotDistance = 1.0;
};

Navigation startNavigation(const scene::Matrix& worldToCamera, double pivotDistance);
// Turntable orbit about the pivot (radians): `yaw` about the RIB camera's up direction, positive
// moving the camera to its right around the pivot; `pitch` about the camera's own x axis,
// positive moving it up. The camera keeps looking at the pivot.
void orbit(Navigation& n, double yaw, double pitch);
// Moves camera and pivot across the view (camera-space units).
void pan(Navigation& n, double dx, double dy);
// Moves the camera toward the pivot by `fraction` of its distance (negative: away); the pivot stays.
void dolly(Navigation& n, double fraction);
// Moves camera and pivot by a camera-space step (forward is +z).
void fly(Navigation& n, double dx, double dy, double dz);
void goHome(Navigation& n);

}  // namespace shadetree::present

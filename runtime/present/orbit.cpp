#include "orbit.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace shadetree::present {

namespace {

// glm builds matrices for column vectors (M * p); the scene's act on row vectors (p * M).
scene::Matrix rowForm(const glm::dmat4& columnForm) { return glm::transpose(columnForm); }
scene::Matrix translation(const glm::dvec3& t) { return rowForm(glm::translate(glm::dmat4(1.0), t)); }
scene::Matrix rotation(double angle, const glm::dvec3& axis) { return rowForm(glm::rotate(glm::dmat4(1.0), angle, axis)); }

}  // namespace

Navigation startNavigation(const scene::Matrix& worldToCamera, double pivotDistance) {
    Navigation n;
    n.home = n.worldToCamera = worldToCamera;
    n.pivotDistance = n.homePivotDistance = std::max(pivotDistance, 1e-6);
    return n;
}

void orbit(Navigation& n, double yaw, double pitch) {
    // In camera space, about the pivot: the world turns opposite to the camera. Yaw's axis is
    // the RIB camera's up as the camera sees it now, so the horizon stays level.
    const glm::dvec3 pivot(0.0, 0.0, n.pivotDistance);
    const glm::dvec3 up = glm::normalize(glm::dvec3(glm::dvec4(0.0, 1.0, 0.0, 0.0) * glm::inverse(n.home) * n.worldToCamera));
    n.worldToCamera = n.worldToCamera * translation(-pivot) * rotation(yaw, up) * translation(pivot);
    n.worldToCamera = n.worldToCamera * translation(-pivot) * rotation(-pitch, glm::dvec3(1.0, 0.0, 0.0)) * translation(pivot);
}

void pan(Navigation& n, double dx, double dy) { n.worldToCamera = n.worldToCamera * translation(glm::dvec3(-dx, -dy, 0.0)); }

void dolly(Navigation& n, double fraction) {
    const double step = std::min(fraction, 0.95) * n.pivotDistance;  // never onto or past the pivot
    n.worldToCamera = n.worldToCamera * translation(glm::dvec3(0.0, 0.0, -step));
    n.pivotDistance -= step;
}

void fly(Navigation& n, double dx, double dy, double dz) { n.worldToCamera = n.worldToCamera * translation(glm::dvec3(-dx, -dy, -dz)); }

void goHome(Navigation& n) {
    n.worldToCamera = n.home;
    n.pivotDistance = n.homePivotDistance;
}

}  // namespace shadetree::present

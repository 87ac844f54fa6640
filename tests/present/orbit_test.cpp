// The viewer's camera navigation: where each move puts the camera, seen from
// where it was (camera space of the camera before the move).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <numbers>

#include "runtime/present/orbit.h"

namespace {

using namespace shadetree;

// A camera 5 units from the world's origin, looking at it along world +z, turned about the view axis
// a little so world and camera axes differ.
scene::Matrix startCamera() {
    // Row-vector form (p * M): the transposes of glm's column-vector matrices, applied left to right.
    return glm::transpose(glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0, 0, 1))) *
           glm::transpose(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 5)));
}

// Where the camera now is, in the camera space of `before`.
glm::dvec3 cameraSeenFrom(const scene::Matrix& before, const present::Navigation& n) {
    const glm::dvec4 worldPosition = glm::dvec4(0, 0, 0, 1) * glm::inverse(n.worldToCamera);
    return glm::dvec3(worldPosition * before);
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b) {
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_NEAR(a.z, b.z, 1e-9);
}

TEST(Orbit, PositiveYawMovesTheCameraToItsRightAroundThePivot) {
    present::Navigation n = present::startNavigation(startCamera(), 5.0);
    present::orbit(n, std::numbers::pi / 2, 0.0);
    expectNear(cameraSeenFrom(startCamera(), n), glm::dvec3(5, 0, 5));
    // It looks at the pivot: the pivot is straight ahead, 5 away.
    const glm::dvec4 pivotWorld = glm::dvec4(0, 0, 5, 1) * glm::inverse(startCamera());
    expectNear(glm::dvec3(pivotWorld * n.worldToCamera), glm::dvec3(0, 0, 5));
}

TEST(Orbit, PositivePitchMovesTheCameraUp) {
    present::Navigation n = present::startNavigation(startCamera(), 5.0);
    present::orbit(n, 0.0, std::numbers::pi / 2);
    expectNear(cameraSeenFrom(startCamera(), n), glm::dvec3(0, 5, 5));
}

TEST(Orbit, AFullTurnComesBackAndYawKeepsTheHorizonLevel) {
    present::Navigation n = present::startNavigation(startCamera(), 5.0);
    present::orbit(n, 0.0, 0.4);  // look down a little, then turn all the way round
    const scene::Matrix tilted = n.worldToCamera;
    for (int k = 0; k < 8; ++k) present::orbit(n, std::numbers::pi / 4, 0.0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(n.worldToCamera[c][r], tilted[c][r], 1e-9);
    // After a quarter turn the camera's x axis is still level: at right angles to the RIB camera's up.
    present::orbit(n, std::numbers::pi / 2, 0.0);
    const glm::dvec3 xAxisWorld = glm::dvec3(glm::dvec4(1, 0, 0, 0) * glm::inverse(n.worldToCamera));
    const glm::dvec3 upWorld = glm::dvec3(glm::dvec4(0, 1, 0, 0) * glm::inverse(startCamera()));
    EXPECT_NEAR(glm::dot(xAxisWorld, upWorld), 0.0, 1e-9);
}

TEST(Orbit, PanDollyFlyAndHome) {
    present::Navigation n = present::startNavigation(startCamera(), 5.0);
    present::pan(n, 1.0, -2.0);
    expectNear(cameraSeenFrom(startCamera(), n), glm::dvec3(1, -2, 0));
    EXPECT_DOUBLE_EQ(n.pivotDistance, 5.0);
    const scene::Matrix panned = n.worldToCamera;
    present::dolly(n, 0.5);
    expectNear(cameraSeenFrom(panned, n), glm::dvec3(0, 0, 2.5));
    EXPECT_DOUBLE_EQ(n.pivotDistance, 2.5);
    present::dolly(n, 2.0);  // never onto or past the pivot
    EXPECT_GT(n.pivotDistance, 0.0);
    const scene::Matrix dollied = n.worldToCamera;
    const double pivot = n.pivotDistance;
    present::fly(n, 0.0, 0.0, 1.0);
    expectNear(cameraSeenFrom(dollied, n), glm::dvec3(0, 0, 1));
    EXPECT_DOUBLE_EQ(n.pivotDistance, pivot);  // the pivot flies along
    present::goHome(n);
    expectNear(cameraSeenFrom(startCamera(), n), glm::dvec3(0, 0, 0));
    EXPECT_DOUBLE_EQ(n.pivotDistance, 5.0);
}

}  // namespace

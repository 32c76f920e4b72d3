// The camera: horizontal FOV, rays through pixel centres, any direction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/camera.h"

namespace rt {
namespace {

TEST(Camera, LookingDownZScreenRightIsMinusX) {
    const CameraBasis c = make_camera_basis(Camera{Vec3(0), Vec3(0, 0, 1), 90.0}, 200, 100);
    EXPECT_EQ(c.right, Vec3(-1, 0, 0));
    EXPECT_EQ(c.up, Vec3(0, 1, 0));
    EXPECT_NEAR(c.tan_x, 1.0, 1e-15);
    EXPECT_NEAR(c.tan_y, 0.5, 1e-15);
}

TEST(Camera, HorizontalFovSpansTheWidth) {
    // The left edge of the leftmost pixel column is at -fov/2: the centre of pixel 0 is half a
    // pixel inside it.
    const int w = 400, h = 300;
    const CameraBasis c = make_camera_basis(Camera{Vec3(0), Vec3(0, 0, 1), 60.0}, w, h);
    const Ray r = primary_ray(c, 0, h / 2);
    const double sx = 2.0 * 0.5 / w - 1.0;
    const double expected = std::atan(-sx * std::tan(std::numbers::pi / 6));  // toward +x (screen left)
    EXPECT_NEAR(std::atan2(r.direction.x, r.direction.z), expected, 1e-12);
}

TEST(Camera, RaysThroughPixelCentresAreSymmetric) {
    const CameraBasis c = make_camera_basis(Camera{Vec3(1, 2, 3), Vec3(0, 0, 1), 70.0}, 4, 2);
    const Ray a = primary_ray(c, 0, 0), b = primary_ray(c, 3, 1);
    EXPECT_NEAR(a.direction.x, -b.direction.x, 1e-15);
    EXPECT_NEAR(a.direction.y, -b.direction.y, 1e-15);
    EXPECT_NEAR(a.direction.z, b.direction.z, 1e-15);
    EXPECT_EQ(a.origin, Vec3(1, 2, 3));
    EXPECT_NEAR(glm::length(a.direction), 1.0, 1e-15);
}

TEST(Camera, StraightUpAndDownAreNotDegenerate) {
    for (double y : {1.0, -1.0}) {
        const CameraBasis c = make_camera_basis(Camera{Vec3(0), Vec3(0, y, 0), 70.0}, 64, 64);
        EXPECT_NEAR(glm::length(c.right), 1.0, 1e-15);
        EXPECT_NEAR(glm::length(c.up), 1.0, 1e-15);
        EXPECT_NEAR(glm::dot(c.right, c.forward), 0.0, 1e-15);
        const Ray r = primary_ray(c, 10, 50);
        EXPECT_FALSE(std::isnan(r.direction.x + r.direction.y + r.direction.z));
    }
}

TEST(Camera, CentrePixelOfOddImageLooksStraightAhead) {
    const Vec3 dir = glm::normalize(Vec3(-0.2, -0.35, 1));
    const CameraBasis c = make_camera_basis(Camera{Vec3(0), dir, 80.0}, 101, 51);
    const Ray r = primary_ray(c, 50, 25);
    EXPECT_NEAR(glm::length(r.direction - dir), 0.0, 1e-15);
}

}  // namespace
}  // namespace rt

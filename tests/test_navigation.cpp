// The preview's camera controller (pure maths, no window) and where its layout file lives.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "preview/navigation.h"
#include "preview/screenshot.h"
#include "render/camera.h"

namespace rt {
namespace {

constexpr double kEps = 1e-9;

Camera file_camera() {
    return Camera{Vec3(0, 6, -24), glm::normalize(Vec3(0, -0.22, 1)), 62.0};
}

bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void expect_near(const Vec3& a, const Vec3& b, double eps = 1e-9) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// The camera looks at the pivot from exactly `distance`, with a unit direction.
void expect_looks_at(const Navigator& nav, const Vec3& pivot, double distance) {
    const Camera& c = nav.camera();
    ASSERT_TRUE(finite(c.position) && finite(c.direction));
    EXPECT_NEAR(glm::length(c.direction), 1.0, kEps);
    EXPECT_NEAR(glm::length(pivot - c.position), distance, 1e-7);
    expect_near(glm::normalize(pivot - c.position), c.direction, 1e-7);
}

TEST(Navigation, PivotDistanceFromTheSceneBounds) {
    Scene scene;
    scene.camera = Camera{Vec3(0, 0, -10), Vec3(0, 0, 1), 70.0};
    EXPECT_EQ(pivot_distance(scene), 10.0);  // nothing bounded
    scene.spheres.push_back(Sphere{Vec3(0, 0, 10), 2.0, {}, {}});
    scene.spheres.push_back(Sphere{Vec3(4, 0, 20), 2.0, {}, {}});
    EXPECT_NEAR(pivot_distance(scene), 25.0, kEps);  // depth of the box centre (z = 15)
    scene.camera.direction = Vec3(0, 0, -1);
    EXPECT_EQ(pivot_distance(scene), 10.0);  // everything behind the camera
}

TEST(Navigation, OrbitKeepsTheDistanceAndLooksAtThePivot) {
    Navigator nav(file_camera(), 20.0);
    const Vec3 pivot = nav.pivot();
    for (const auto& [dx, dy] : {std::pair{40.0, 0.0}, {0.0, -25.0}, {-300.0, 120.0}, {1000.0, 1000.0}}) {
        nav.orbit(dx, dy);
        expect_looks_at(nav, pivot, 20.0);
        expect_near(nav.pivot(), pivot, 1e-7);
    }
    EXPECT_NE(nav.camera().position, file_camera().position);
}

TEST(Navigation, OrbitRightTurnsTheSceneRight) {
    Navigator nav(Camera{Vec3(0, 0, -10), Vec3(0, 0, 1), 70.0}, 10.0);
    const Vec3 right = make_camera_basis(nav.camera(), 2, 2).right;
    nav.orbit(10.0, 0.0);
    // The camera moves to its left, so the pivot's front surface moves right on screen.
    EXPECT_LT(glm::dot(nav.camera().position - Vec3(0, 0, -10), right), 0.0);
}

TEST(Navigation, StraightUpAndDownStayFinite) {
    for (const double y : {1.0, -1.0}) {
        Navigator nav(Camera{Vec3(0, 0, 0), Vec3(0, y, 0), 70.0}, 5.0);
        const Vec3 pivot = nav.pivot();
        nav.orbit(30.0, 0.0);
        expect_looks_at(nav, pivot, 5.0);
        for (int i = 0; i < 50; ++i) nav.orbit(7.0, y > 0 ? -200.0 : 200.0);  // push past the pole
        expect_looks_at(nav, pivot, 5.0);
        EXPECT_LT(std::abs(nav.camera().direction.y), 1.0);
        nav.pan(10.0, 10.0, 640);
        nav.fly(1.0, 1.0, 1.0);
        nav.dolly(3.0);
        EXPECT_TRUE(finite(nav.camera().position) && finite(nav.camera().direction));
        EXPECT_NEAR(glm::length(nav.camera().direction), 1.0, kEps);
    }
}

TEST(Navigation, PanMovesCameraAndPivotEqually) {
    Navigator nav(file_camera(), 20.0);
    const Camera before = nav.camera();
    const Vec3 pivot = nav.pivot();
    nav.pan(30.0, -12.0, 640);
    const Vec3 moved = nav.camera().position - before.position;
    EXPECT_GT(glm::length(moved), 0.0);
    expect_near(nav.pivot() - pivot, moved);
    expect_near(nav.camera().direction, before.direction);
    EXPECT_NEAR(glm::dot(moved, before.direction), 0.0, kEps);  // in the view plane
    // Dragging right moves the scene right: the camera goes left.
    EXPECT_LT(glm::dot(moved, make_camera_basis(before, 2, 2).right), 0.0);
}

TEST(Navigation, DollyChangesTheDistanceAndNeverPassesThePivot) {
    Navigator nav(file_camera(), 20.0);
    const Vec3 pivot = nav.pivot();
    nav.dolly(1.0);
    EXPECT_LT(nav.distance(), 20.0);
    expect_looks_at(nav, pivot, nav.distance());
    nav.dolly(-2.0);
    EXPECT_GT(nav.distance(), 20.0);
    for (int i = 0; i < 1000; ++i) nav.dolly(5.0);
    EXPECT_GT(nav.distance(), 0.0);
    EXPECT_GT(glm::dot(pivot - nav.camera().position, nav.camera().direction), 0.0);  // still in front
    expect_near(nav.camera().direction, file_camera().direction);
}

TEST(Navigation, WasdMovesAlongTheViewAxes) {
    Navigator nav(file_camera(), 20.0);
    const CameraBasis b = make_camera_basis(file_camera(), 2, 2);
    const Vec3 start = nav.camera().position;
    nav.fly(0.0, 0.0, 2.0);
    expect_near(nav.camera().position - start, b.forward * 2.0);
    nav.fly(-1.5, 0.0, 0.0);
    expect_near(nav.camera().position - start, b.forward * 2.0 - b.right * 1.5);
    nav.fly(0.0, 3.0, 0.0);
    expect_near(nav.camera().position - start, b.forward * 2.0 - b.right * 1.5 + b.up * 3.0);
    expect_near(nav.camera().direction, file_camera().direction);
    EXPECT_NEAR(nav.distance(), 20.0, kEps);  // the pivot travels along
}

// Flying covers half the way to what lies ahead each second, near or far; Shift four times as
// fast, Alt a quarter; never slower than a fiftieth of the first pivot distance.
TEST(Navigation, FlySpeedFollowsWhatLiesAhead) {
    const Navigator nav(Camera{Vec3(0.0), Vec3(0, 0, 1), 60.0}, 20.0);
    EXPECT_EQ(nav.fly_speed(8.0, false, false), 4.0);
    EXPECT_EQ(nav.fly_speed(1000.0, false, false), 500.0);
    EXPECT_EQ(nav.fly_speed(8.0, true, false), 16.0);
    EXPECT_EQ(nav.fly_speed(8.0, false, true), 1.0);
    EXPECT_EQ(nav.fly_speed(0.01, false, false), 0.4);           // at a wall: still moves
    EXPECT_EQ(nav.fly_speed(std::nullopt, false, false), 10.0);  // nothing ahead
}

TEST(Navigation, ResetRestoresTheFileCamera) {
    Navigator nav(file_camera(), 20.0);
    nav.orbit(100, 50);
    nav.pan(5, 5, 640);
    nav.dolly(2);
    nav.fly(1, 2, 3);
    nav.reset();
    EXPECT_EQ(nav.camera(), file_camera());
    EXPECT_EQ(nav.distance(), 20.0);
}

// P saves beside the scene; where that folder cannot take it (here: it is gone), in the pictures
// folder the environment names.
TEST(Screenshot, BesideTheSceneElseInThePicturesFolder) {
    const std::filesystem::path here = std::filesystem::temp_directory_path();
    EXPECT_EQ(screenshot_folder((here / "scene.rt").string()), here.string());
    const char* old = std::getenv("XDG_PICTURES_DIR");
    const std::string kept = old ? old : "";
    setenv("XDG_PICTURES_DIR", here.c_str(), 1);
    EXPECT_EQ(screenshot_folder((here / "no-such-folder" / "scene.rt").string()), here.string());
    if (old) {
        setenv("XDG_PICTURES_DIR", kept.c_str(), 1);
    } else {
        unsetenv("XDG_PICTURES_DIR");
    }
    EXPECT_EQ(screenshot_name("/a/b/field.rt", 129600).rfind("field-19700102-", 0), 0u);  // noon, any zone
}

}  // namespace
}  // namespace rt

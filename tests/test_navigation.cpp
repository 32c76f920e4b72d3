// The preview's camera controller (pure maths, no window) and where its layout file lives.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "preview/framing.h"
#include "preview/keys.h"
#include "preview/navigation.h"
#include "preview/screenshot.h"
#include "render/camera.h"
#include "render/pick.h"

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

// Where a point lands in a width x height image seen by `camera`, in pixels.
std::pair<double, double> projected(const Camera& camera, const Vec3& p, int width, int height) {
    double x = -1, y = -1;
    EXPECT_TRUE(project_point(make_camera_basis(camera, width, height), p, x, y));
    return {x, y};
}

// The radius of a sphere's outline in pixels along the image's smaller extent, seen from a camera
// with the sphere's centre on its axis.
double outline_pixels(const Camera& camera, const BoundingSphere& s, int width, int height) {
    const CameraBasis b = make_camera_basis(camera, width, height);
    const double d = glm::length(s.center - camera.position);
    const double tan_outline = s.radius / std::sqrt(d * d - s.radius * s.radius);
    return b.tan_x < b.tan_y ? tan_outline / b.tan_x * width / 2 : tan_outline / b.tan_y * height / 2;
}

TEST(Navigation, FramingPutsTheCentreAtTheImageCentreFillingHalfTheView) {
    const Camera camera{Vec3(3, 6, -24), glm::normalize(Vec3(0.3, -0.22, 1)), 62.0};
    const BoundingSphere s{Vec3(-7, 2, 5), 1.5};
    for (const auto& [w, h] : {std::pair{960, 540}, {400, 800}, {1, 1}}) {
        const Camera c = framing_camera(camera, s, w, h);
        expect_near(c.direction, camera.direction, 0.0);  // the direction is kept
        EXPECT_EQ(c.fov_degrees, camera.fov_degrees);
        const auto [x, y] = projected(c, s.center, w, h);
        EXPECT_NEAR(x, w / 2.0, 1e-9) << w << "x" << h;
        EXPECT_NEAR(y, h / 2.0, 1e-9) << w << "x" << h;
        // The outline's diameter is half the smaller extent.
        EXPECT_NEAR(outline_pixels(c, s, w, h), std::min(w, h) / 4.0, 1e-9) << w << "x" << h;
    }
    // The camera moved along and across its direction: a centre already on the axis moves it along only.
    const Camera ahead = framing_camera(camera, {camera.position + camera.direction * 50.0, 1.0}, 640, 480);
    EXPECT_NEAR(glm::length(glm::cross(ahead.position - camera.position, camera.direction)), 0.0, 1e-9);
}

TEST(Navigation, FramingSpheresOfItemsAndOfTheWholeScene) {
    Scene scene;
    scene.spheres = {Sphere{Vec3(0, 0, 10), 2.0, {}, {}}, Sphere{Vec3(10, 0, 10), 4.0, {}, {}}};
    scene.cylinders = {Cylinder{Vec3(0, 5, 0), Vec3(0, 1, 0), 6.0, 8.0, {}, {}}};
    scene.planes = {Plane{Vec3(0, -100, 0), Vec3(0, 1, 0), {}, {}}};
    scene.lights = {Light{Vec3(0, 0, -300), 1.0, {}}};

    auto sphere_of = [&](std::vector<SceneItem> items) { return framing_sphere(scene, items).value(); };
    const BoundingSphere one = sphere_of({{ItemKind::sphere, 1}});  // its own sphere
    expect_near(one.center, Vec3(10, 0, 10), 0.0);
    EXPECT_EQ(one.radius, 2.0);
    EXPECT_EQ(sphere_of({{ItemKind::cylinder, 0}}).radius, 5.0);  // through the cap rims: hypot(3, 4)
    // Several items: the sphere around their spheres' box (x -1..12, y -2..2, z 8..12).
    const BoundingSphere two = sphere_of({{ItemKind::sphere, 0}, {ItemKind::sphere, 1}});
    expect_near(two.center, Vec3(5.5, 0, 10));
    EXPECT_NEAR(two.radius, glm::length(Vec3(13, 4, 4)) / 2, kEps);
    // A light and a plane stand as a sphere of 5 % of the objects' size: their spheres' box runs
    // x -5..12, y -2..10, z -5..12.
    const double point = kPointFraction * glm::length(Vec3(17, 12, 17)) / 2;
    const BoundingSphere light = sphere_of({{ItemKind::light, 0}});
    expect_near(light.center, Vec3(0, 0, -300), 0.0);
    EXPECT_NEAR(light.radius, point, kEps);
    expect_near(sphere_of({{ItemKind::plane, 0}}).center, Vec3(0, -100, 0), 0.0);
    EXPECT_NEAR(sphere_of({{ItemKind::plane, 0}}).radius, point, kEps);
    // Nothing selected: the objects and the lights, not the planes.
    const BoundingSphere all = sphere_of({});
    const Vec3 lo(-5, -2, -300 - point), hi(12, 10, 12);
    expect_near(all.center, (lo + hi) * 0.5, 1e-9);
    EXPECT_NEAR(all.radius, glm::length(hi - lo) / 2, 1e-9);
    // The ambient and the camera are nothing to frame; nor is an item that is gone.
    EXPECT_FALSE(framing_sphere(scene, {{ItemKind::camera, 0}}));
    EXPECT_FALSE(framing_sphere(scene, {{ItemKind::sphere, 2}}));
    // A scene of planes only frames their points, with a 1-unit radius; an empty one nothing.
    Scene planes;
    planes.planes = {Plane{Vec3(0, 0, 4), Vec3(0, 1, 0), {}, {}}};
    expect_near(framing_sphere(planes, {}).value().center, Vec3(0, 0, 4));
    EXPECT_EQ(framing_sphere(planes, {}).value().radius, std::sqrt(3.0));  // the box of a unit sphere
    EXPECT_FALSE(framing_sphere(Scene{}, {}));
    // What orbiting turns about: the centre of the items' centres' box, with no radius.
    EXPECT_EQ(selection_center(scene, {{ItemKind::light, 0}}), Vec3(0, 0, -300));
    EXPECT_EQ(selection_center(scene, {{ItemKind::cylinder, 0}}), Vec3(0, 5, 0));
    EXPECT_EQ(selection_center(scene, {{ItemKind::sphere, 1}, {ItemKind::light, 0}, {ItemKind::camera, 0}}),
              Vec3(5, 0, -145));
    EXPECT_FALSE(selection_center(scene, {{ItemKind::ambient, 0}}));
    EXPECT_FALSE(selection_center(scene, {{ItemKind::light, 1}}));
    EXPECT_FALSE(selection_center(scene, {}));
}

// After framing, the pivot is the selection's centre: orbiting turns about it; R returns home.
TEST(Navigation, LookMovesThePivotAndResetStillReturnsHome) {
    Navigator nav(file_camera(), 20.0);
    const BoundingSphere s{Vec3(9, 1, 3), 2.0};
    const Camera framed = framing_camera(nav.camera(), s, 960, 540);
    nav.look(framed, glm::length(s.center - framed.position));
    EXPECT_EQ(nav.camera(), framed);
    expect_near(nav.pivot(), s.center, 1e-9);
    nav.orbit(80.0, -30.0);
    expect_looks_at(nav, s.center, glm::length(s.center - framed.position));
    nav.reset();
    EXPECT_EQ(nav.camera(), file_camera());
    EXPECT_EQ(nav.distance(), 20.0);
}

// Orbiting about the selection keeps its pixel, whether it is at the image's centre or off it:
// no jump on the first pixel of a drag, and the camera turns about it at its distance.
TEST(Navigation, OrbitAboutTheSelectionKeepsItsPixel) {
    const int w = 960, h = 540;
    for (const Vec3 center : {Vec3(0, 6, -4), Vec3(5, 1, 2)}) {  // on the file camera's axis, then off it
        Navigator nav(file_camera(), 20.0);
        const auto [x0, y0] = projected(nav.camera(), center, w, h);
        const double distance = glm::length(center - nav.camera().position);
        const Vec3 pivot_offset = nav.pivot() - nav.camera().position;
        for (const auto& [dx, dy] :
             {std::pair{1.0, 0.0}, {40.0, 0.0}, {0.0, -25.0}, {-300.0, 120.0}, {7.0, 3.0}}) {
            const Camera before = nav.camera();
            nav.orbit_about(center, dx, dy);
            const auto [x, y] = projected(nav.camera(), center, w, h);
            EXPECT_NEAR(x, x0, 1e-6) << dx << "," << dy;
            EXPECT_NEAR(y, y0, 1e-6) << dx << "," << dy;
            EXPECT_NEAR(glm::length(center - nav.camera().position), distance, 1e-9);
            EXPECT_NEAR(glm::length(nav.camera().direction), 1.0, kEps);
            EXPECT_GT(glm::length(nav.camera().direction - before.direction), 1e-4);  // it did turn
            EXPECT_NEAR(glm::length(nav.pivot() - nav.camera().position), glm::length(pivot_offset), 1e-9);
        }
    }
    // A pure yaw with the selection at the image's centre: it stays at the centre, the camera
    // turning about the world's up through it.
    Navigator nav(file_camera(), 20.0);
    const Vec3 center = nav.pivot();
    const double height = nav.camera().position.y;
    nav.orbit_about(center, 150.0, 0.0);
    const auto [x, y] = projected(nav.camera(), center, w, h);
    EXPECT_NEAR(x, w / 2.0, 1e-6);
    EXPECT_NEAR(y, h / 2.0, 1e-6);
    EXPECT_NEAR(nav.camera().position.y, height, 1e-9);
    expect_looks_at(nav, center, 20.0);
    // Pitch stops short of the pole as orbit does.
    for (int i = 0; i < 50; ++i) nav.orbit_about(Vec3(5, 1, 2), 3.0, 200.0);
    EXPECT_LT(std::abs(nav.camera().direction.y), 1.0);
    EXPECT_TRUE(finite(nav.camera().position));
}

// F frames; Ctrl+1..9 stores a view, 1..9 recalls it, from the number row or the keypad; with Alt
// or Super (or Ctrl for F and recall) nothing.
TEST(Navigation, FrameAndViewKeys) {
    EXPECT_EQ(key_action(GLFW_KEY_F, 0).window, WindowAction::frame_selection);
    EXPECT_EQ(key_action(GLFW_KEY_F, GLFW_MOD_CONTROL).window, std::nullopt);
    for (int n = 1; n <= 9; ++n) {
        for (const int key : {GLFW_KEY_0 + n, GLFW_KEY_KP_0 + n}) {
            const KeyAction store = key_action(key, GLFW_MOD_CONTROL), recall = key_action(key, 0);
            EXPECT_EQ(store.window, WindowAction::store_view) << key;
            EXPECT_EQ(store.view_slot, n);
            EXPECT_EQ(recall.window, WindowAction::recall_view) << key;
            EXPECT_EQ(recall.view_slot, n);
            EXPECT_FALSE(store.shortcut || recall.shortcut);
            EXPECT_EQ(key_action(key, GLFW_MOD_ALT).window, std::nullopt);
            EXPECT_EQ(key_action(key, GLFW_MOD_CONTROL | GLFW_MOD_SUPER).window, std::nullopt);
        }
    }
    for (const int key : {GLFW_KEY_0, GLFW_KEY_KP_0}) {  // no slot 0
        EXPECT_EQ(key_action(key, 0).window, std::nullopt);
        EXPECT_EQ(key_action(key, GLFW_MOD_CONTROL).window, std::nullopt);
    }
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

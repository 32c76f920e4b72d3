// Moving, turning and sizing the selection in rt-preview's real window (app/preview/preview_drag.cpp):
// drags with xdotool on the selected sphere, its gizmo and a light's marker, constraints by key,
// cancelling, undo, and Ctrl+wheel; what the file holds after Ctrl+S is the check.
#include <gtest/gtest.h>

#include "window_fixture.h"

#if defined(RT_PREVIEW_EXE)

namespace rt {
namespace {

using test::kScene;
using test::Window;
using namespace std::chrono_literals;

// Where a drag grabs the sphere whose centre is at `c` on screen: below the centre, on the
// sphere, off the gizmo's handle and arrows.
std::pair<int, int> below_centre(const glm::dvec2& c) {
    return {int(std::lround(c.x)), int(std::lround(c.y)) + 25};
}

TEST_F(Window, DraggingTheSelectedSphereMovesItWithTheCursor) {
    const Scene before = start_with_sphere_selected({"--frame-log", (dir_ / "frames.csv").string()});
    viewport_image();  // converged: the press below is on what the image shows
    const glm::dvec2 c = on_screen(before.camera, before.spheres[0].center);
    const auto [x, y] = below_centre(c);
    drag(x, y, x + 100, y);
    ASSERT_TRUE(wait_for_unsaved_mark()) << title();
    const Scene after = save_and_read();
    EXPECT_EQ(after.camera, before.camera);  // the press moved the sphere, not the view
    const glm::dvec2 moved = on_screen(after.camera, after.spheres[0].center);
    EXPECT_NEAR(moved.x - c.x, 100.0, 2.0);
    EXPECT_NEAR(moved.y - c.y, 0.0, 2.0);
    // At the same distance from the camera: in the plane parallel to the image.
    EXPECT_NEAR(after.spheres[0].center.z, before.spheres[0].center.z, 1e-9);
    EXPECT_EQ(after.spheres[0].diameter, before.spheres[0].diameter);
    // One drag is one undo step.
    xdotool("key --delay 10 ctrl+z");
    xdotool("key --delay 10 ctrl+s");
    ASSERT_TRUE(wait_until([&] { return parse_scene_file(scene_).scene == before; }, 10s));
}

TEST_F(Window, AnXTapConstrainsTheDragToX) {
    const Scene before = start_with_sphere_selected();
    const glm::dvec2 c = on_screen(before.camera, before.spheres[0].center);
    const auto [x, y] = below_centre(c);
    drag(x, y, x + 80, y - 60, 10, "key x");
    const Sphere s = save_and_read().spheres[0];
    EXPECT_NE(s.center.x, before.spheres[0].center.x);
    EXPECT_EQ(s.center.y, before.spheres[0].center.y);
    EXPECT_EQ(s.center.z, before.spheres[0].center.z);
}

TEST_F(Window, TheGizmosYArrowMovesAlongY) {
    const Scene before = start_with_sphere_selected();
    ASSERT_TRUE(wait_until([&] { return has_widget("gizmo.y"); }, 10s));
    const auto [x, y] = test::centre_of(widgets().at("gizmo.y"));
    drag(x, y, x + 40, y - 50);  // sideways too: only the axis counts
    const Sphere s = save_and_read().spheres[0];
    EXPECT_GT(s.center.y, before.spheres[0].center.y + 0.3);
    EXPECT_EQ(s.center.x, before.spheres[0].center.x);
    EXPECT_EQ(s.center.z, before.spheres[0].center.z);
}

TEST_F(Window, EscapeOrARightClickCancelsADrag) {
    const Scene before = start_with_sphere_selected();
    const glm::dvec2 c = on_screen(before.camera, before.spheres[0].center);
    const auto [x, y] = below_centre(c);
    // Escape in the middle of the drag, then the rest of it: nothing moves, nothing to save.
    xdotool("mousemove " + std::to_string(x) + " " + std::to_string(y) +
            " sleep 0.15 mousedown 1 sleep 0.1 mousemove " + std::to_string(x + 60) + " " +
            std::to_string(y) + " sleep 0.2 key Escape sleep 0.1 mousemove " + std::to_string(x + 120) + " " +
            std::to_string(y) + " sleep 0.1 mouseup 1");
    ASSERT_TRUE(wait_for_output("drag cancelled"));
    std::this_thread::sleep_for(300ms);
    EXPECT_FALSE(title().ends_with(" *")) << title();
    // A right click cancels too.
    xdotool("mousemove " + std::to_string(x) + " " + std::to_string(y) +
            " sleep 0.15 mousedown 1 sleep 0.1 mousemove " + std::to_string(x - 60) + " " +
            std::to_string(y) + " sleep 0.2 click 3 sleep 0.1 mouseup 1");
    std::this_thread::sleep_for(300ms);
    EXPECT_FALSE(title().ends_with(" *")) << title();
    EXPECT_EQ(save_and_read(), before);
    EXPECT_TRUE(has_widget("sphere.0.centre.x"));  // Escape cancelled the drag, not the selection
}

// The sphere's shadow on the floor, as the centroid of the viewport's dark pixels below the horizon.
glm::dvec2 shadow_centroid(const Image& img) {
    double sx = 0, sy = 0, n = 0;
    for (int y = img.height / 2; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.pixel(x, y);
            if (int(p[0]) + p[1] + p[2] < 90) sx += x, sy += y, ++n;
        }
    }
    EXPECT_GT(n, 100) << "no shadow found";
    return {sx / std::max(n, 1.0), sy / std::max(n, 1.0)};
}

TEST_F(Window, DraggingALightsMarkerMovesItsShadow) {
    // The light in view, its marker to grab.
    const std::string scene = test::replaced(kScene, "L -5,8,-5", "L -2,2.5,-2");
    std::ofstream(scene_) << scene;
    start(1280, 720, {"--frame-log", (dir_ / "frames.csv").string()});
    const Scene before = parse_scene(scene, "k.rt").scene;
    const glm::dvec2 shadow = shadow_centroid(viewport_image());
    select_entry("list.light.0");
    const glm::dvec2 l = on_screen(before.camera, before.lights[0].position);
    const int x = int(std::lround(l.x)) + 3, y = int(std::lround(l.y)) + 3;  // on the marker, off its centre
    drag(x, y, x + 150, y);  // to the right: the shadow goes left
    park();
    const glm::dvec2 moved = shadow_centroid(viewport_image());
    EXPECT_LT(moved.x, shadow.x - 10.0) << shadow.x << " -> " << moved.x;
    const Light after = save_and_read().lights[0];
    const glm::dvec2 at = on_screen(before.camera, after.position);
    EXPECT_NEAR(at.x - l.x, 150.0, 2.0);
    EXPECT_NEAR(at.y - l.y, 0.0, 2.0);
}

// The ring turns a cylinder's axis about the view axis: the axis's component along the view
// (here z) stays, the rest turns.
TEST_F(Window, TheRingTurnsACylinder) {
    std::ofstream(scene_) << std::string(kScene) + "cy 2.5,1,0 0,1,0.3 1 2 40,200,40\n";
    start();
    select_entry("list.cylinder.0");
    ASSERT_TRUE(wait_until([&] { return has_widget("gizmo.ring"); }, 10s));
    const auto [x, y] = test::centre_of(widgets().at("gizmo.ring"));
    const int radius = x - test::centre_of(widgets().at("gizmo.centre")).first;
    // A quarter of a turn clockwise on screen, around the centre.
    drag(x, y, x - radius, y + radius);
    const Cylinder cy = save_and_read().cylinders[0];
    const Vec3 start = glm::normalize(Vec3(0, 1, 0.3));
    EXPECT_NEAR(cy.axis.z, start.z, 2e-3);
    // Up on screen turned to the screen's right, which is -x looking down +z; the angle to within
    // a pixel at the ring's radius (about 0.011 rad: the widget rects are whole pixels).
    EXPECT_NEAR(cy.axis.x, -std::sqrt(1.0 - start.z * start.z), 2e-3);
    EXPECT_NEAR(cy.axis.y, 0.0, 0.012);
}

// The scene camera's ring, around the image's centre: with Y tapped, a quarter turn on screen
// turns the camera a quarter turn about the world's y axis, and the view follows it.
TEST_F(Window, TheCamerasRingTurnsItAboutAHeldAxis) {
    start();
    select_entry("list.camera");
    ASSERT_TRUE(wait_until([&] { return has_widget("gizmo.ring"); }, 10s));
    const PixelRect v = viewport();
    const auto [x, y] = test::centre_of(widgets().at("gizmo.ring"));
    const int cx = v.x + v.width / 2, cy = v.y + v.height / 2, radius = x - cx;
    EXPECT_NEAR(double(y), double(cy), 1.0);  // the ring is around the image's centre
    drag(x, y, cx, cy + radius, 10, "key y");
    const Camera c = save_and_read().camera;
    EXPECT_NEAR(c.direction.y, 0.0, 1e-3);  // about y: the height of the direction stays
    EXPECT_NEAR(std::abs(c.direction.x), 1.0, 0.012);
    EXPECT_EQ(c.position, Vec3(0, 1, -10));
}

TEST_F(Window, CtrlWheelOverTheSelectionSizesIt) {
    const Scene before = start_with_sphere_selected();
    const glm::dvec2 c = on_screen(before.camera, before.spheres[0].center);
    xdotool("mousemove " + std::to_string(int(c.x)) + " " + std::to_string(int(c.y) + 25) +
            " sleep 0.2 keydown ctrl click 4 sleep 0.1 keyup ctrl");
    std::this_thread::sleep_for(200ms);
    const Scene after = save_and_read();
    EXPECT_EQ(after.spheres[0].diameter, 2.2);
    EXPECT_EQ(after.camera, before.camera);  // no dolly
}

// Shift+click in the image adds to the selection; a drag moves all of it, Delete deletes all of it
// and one Ctrl+Z brings it back.
TEST_F(Window, AMultiSelectionMovesAndDeletesTogether) {
    const std::string scene = std::string(kScene) + "sp -2.5,1,0 1 40,40,200\n";
    std::ofstream(scene_) << scene;
    start();
    const Scene before = parse_scene(scene, "k.rt").scene;
    select_entry("list.sphere.0");
    const glm::dvec2 c0 = on_screen(before.camera, before.spheres[0].center),
                     c1 = on_screen(before.camera, before.spheres[1].center);
    const std::string at1 = std::to_string(int(c1.x)) + " " + std::to_string(int(c1.y) + 10);
    xdotool("mousemove " + at1 + " sleep 0.15 keydown shift click 1 keyup shift sleep 0.2");
    ASSERT_TRUE(wait_until([&] { return has_widget("sphere.1.centre.x"); }, 10s));  // its fields show
    const auto [x, y] = below_centre(c0);
    drag(x, y, x - 100, y);  // the first sphere, to the left: the second goes with it
    const Scene moved = save_and_read();
    const Vec3 d0 = moved.spheres[0].center - before.spheres[0].center,
               d1 = moved.spheres[1].center - before.spheres[1].center;
    EXPECT_GT(d0.x, 1.0);  // screen left is +x
    EXPECT_NEAR(glm::length(d1 - d0), 0.0, 1e-3);
    EXPECT_NEAR(on_screen(before.camera, moved.spheres[0].center).x - c0.x, -100.0, 2.0);
    xdotool("key --delay 10 Delete sleep 0.2 key --delay 10 ctrl+s");
    ASSERT_TRUE(wait_until([&] { return parse_scene_file(scene_).scene.spheres.empty(); }, 10s)) << out();
    xdotool("key --delay 10 ctrl+z sleep 0.2 key --delay 10 ctrl+s");
    ASSERT_TRUE(wait_until([&] { return parse_scene_file(scene_).scene == moved; }, 10s));
}

}  // namespace
}  // namespace rt

#endif  // RT_PREVIEW_EXE

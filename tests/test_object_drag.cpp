// Dragging the selection in the image (app/preview/object_drag.h): the dragged anchor's projection
// follows the cursor, constraints change only what they name, sizes stay in range.
#include <gtest/gtest.h>

#include "preview/object_drag.h"
#include "render/pick.h"
#include "scene/parameters.h"

namespace rt {
namespace {

using Vec2 = glm::dvec2;

CameraBasis test_camera(Vec3 position = {0, 1, -10}, Vec3 direction = {0, 0, 1}) {
    return make_camera_basis(Camera{position, glm::normalize(direction), 60.0}, 960, 540);
}

Vec2 projected(const CameraBasis& cam, const Vec3& p) {
    double x = 0, y = 0;
    EXPECT_TRUE(project_point(cam, p, x, y));
    return {x, y};
}

TEST(ObjectDrag, PixelRayIsTheInverseOfTheProjection) {
    const CameraBasis cam = test_camera({1, 2, -7}, {0.2, -0.3, 1});
    for (const Vec2 px : {Vec2(0, 0), Vec2(480, 270), Vec2(13.25, 500.5), Vec2(959, 1)}) {
        const Ray r = pixel_ray(cam, px.x, px.y);
        const Vec2 back = projected(cam, r.origin + r.direction * 7.0);
        EXPECT_NEAR(back.x, px.x, 1e-9);
        EXPECT_NEAR(back.y, px.y, 1e-9);
    }
    // The centre of pixel (x, y) is primary_ray's.
    const Ray centre = pixel_ray(cam, 100.5, 200.5), primary = primary_ray(cam, 100, 200);
    EXPECT_NEAR(glm::length(centre.direction - primary.direction), 0.0, 1e-12);
}

// The drag's pixel error: after a free drag the anchor's projection is where the press's point
// went with the cursor, to a thousandth of a pixel (the anchor is rounded to the field's 3 digits,
// which is under 0.05 px at these distances).
TEST(ObjectDrag, AFreeDragKeepsTheAnchorUnderTheCursor) {
    const CameraBasis cam = test_camera({2, 3, -12}, {-0.1, -0.2, 1});
    const Vec3 start(0.5, 1.0, 3.0);
    const Vec2 at = projected(cam, start);
    double worst = 0.0;
    for (const Vec2 d : {Vec2(100, 0), Vec2(0, -100), Vec2(-250.5, 80.25), Vec2(3, 3)}) {
        const std::optional<Vec3> moved =
            dragged_anchor(cam, start, DragAxis::free, 400, 300, 400 + d.x, 300 + d.y);
        ASSERT_TRUE(moved);
        const Vec2 now = projected(cam, *moved);
        worst = std::max({worst, std::abs(now.x - (at.x + d.x)), std::abs(now.y - (at.y + d.y))});
        // In the plane through the anchor parallel to the image: its depth is unchanged.
        EXPECT_NEAR(glm::dot(*moved - cam.position, cam.forward), glm::dot(start - cam.position, cam.forward),
                    1e-3);
    }
    EXPECT_LT(worst, 0.05) << "the drag's pixel error";
}

TEST(ObjectDrag, AnAxisDragChangesOnlyThatCoordinate) {
    const CameraBasis cam = test_camera({4, 5, -10}, {-0.3, -0.4, 1});
    const Vec3 start(0.25, 1.5, 0.75);
    for (const DragAxis axis : {DragAxis::x, DragAxis::y, DragAxis::z}) {
        const std::optional<Vec3> moved = dragged_anchor(cam, start, axis, 480, 270, 580, 230);
        ASSERT_TRUE(moved);
        const int k = axis == DragAxis::x ? 0 : axis == DragAxis::y ? 1 : 2;
        for (int i = 0; i < 3; ++i) {
            if (i == k) {
                EXPECT_NE((*moved)[i], start[i]);
            } else {
                EXPECT_EQ((*moved)[i], start[i]);
            }
        }
    }
    // Along x, seen from the front, a drag to the right moves the anchor towards the screen's
    // right (-x, looking down +z).
    const CameraBasis front = test_camera();
    const std::optional<Vec3> right = dragged_anchor(front, {0, 1, 0}, DragAxis::x, 480, 270, 580, 270);
    ASSERT_TRUE(right);
    EXPECT_LT(right->x, 0.0);
    EXPECT_NEAR(projected(front, *right).x, projected(front, {0, 1, 0}).x + 100, 0.05);
}

TEST(ObjectDrag, AHorizontalDragKeepsTheHeight) {
    const CameraBasis cam = test_camera({0, 6, -10}, {0, -0.5, 1});
    const Vec3 start(1, 2, 3);
    const std::optional<Vec3> moved = dragged_anchor(cam, start, DragAxis::horizontal, 480, 300, 560, 250);
    ASSERT_TRUE(moved);
    EXPECT_EQ(moved->y, 2.0);
    EXPECT_NE(moved->x, 1.0);
    EXPECT_NE(moved->z, 3.0);
    // Seen edge-on (the camera at the plane's height, looking along it), the ray misses the plane
    // behind the camera: no position, the caller keeps the last one.
    const CameraBasis level = test_camera({0, 2, -10}, {0, 0, 1});
    EXPECT_FALSE(dragged_anchor(level, start, DragAxis::horizontal, 480, 270, 480, 100));
}

TEST(ObjectDrag, CoordinatesStayInRangeAndRounded) {
    const CameraBasis cam = test_camera({0, 0, 0}, {0, 0, 1});
    // Far away, a small drag moves far; the result stays in the parser's range.
    const std::optional<Vec3> far = dragged_anchor(cam, {0, 0, 9e6}, DragAxis::free, 480, 270, 959, 270);
    ASSERT_TRUE(far);
    EXPECT_GE(far->x, param::coordinate.hard.low);
    const std::optional<Vec3> near =
        dragged_anchor(cam, {0.1234567, 0, 5}, DragAxis::free, 480, 270, 481, 271);
    ASSERT_TRUE(near);
    for (int i = 0; i < 3; ++i) EXPECT_EQ((*near)[i], round_to_digits(param::coordinate, (*near)[i]));
}

TEST(ObjectDrag, AnchorsOfEveryKind) {
    Scene s;
    s.lights.push_back({{1, 2, 3}, 0.5, {255, 255, 255}});
    s.spheres.push_back({});
    s.planes.push_back({});
    s.cylinders.push_back({});
    s.cones.push_back({});
    for (const ItemKind k :
         {ItemKind::light, ItemKind::sphere, ItemKind::plane, ItemKind::cylinder, ItemKind::cone}) {
        set_item_anchor(s, {k, 0}, {7, 8, 9});
        EXPECT_EQ(item_anchor(s, {k, 0}), Vec3(7, 8, 9));
    }
    EXPECT_FALSE(item_anchor(s, {ItemKind::camera, 0}));
    set_item_direction(s, {ItemKind::camera, 0}, {0, 0.6, 0.8});  // the camera turns, it has no anchor
    EXPECT_EQ(item_direction(s, {ItemKind::camera, 0}), Vec3(0, 0.6, 0.8));
    EXPECT_FALSE(item_direction(s, {ItemKind::sphere, 0}));
    EXPECT_FALSE(item_anchor(s, {ItemKind::sphere, 1}));
}

// A quarter turn clockwise on screen takes a direction pointing screen-right to screen-down.
TEST(ObjectDrag, ARingDragTurnsAsTheCursorGoesRound) {
    const CameraBasis cam = test_camera();
    const Vec3 centre(0, 1, 0);
    const Vec2 c = projected(cam, centre);
    const Vec3 turned =
        turned_direction(cam, cam.right, DragAxis::free, c.x, c.y, c.x + 50, c.y, c.x, c.y + 50);
    const Vec2 tip = projected(cam, centre + turned);
    EXPECT_NEAR(tip.x, c.x, 1e-6);
    EXPECT_GT(tip.y, c.y + 10);
    EXPECT_NEAR(glm::length(turned), 1.0, 1e-12);
    // About a held world axis: the component along it stays.
    const Vec3 start = glm::normalize(Vec3(0.3, 0.5, 0.8));
    const Vec3 about_y = turned_direction(cam, start, DragAxis::y, c.x, c.y, c.x + 50, c.y, c.x, c.y - 50);
    EXPECT_NEAR(about_y.y, start.y, 1e-12);
    EXPECT_GT(glm::length(about_y - start), 0.1);
}

TEST(ObjectDrag, WheelSizesWithinRange) {
    Scene s;
    s.spheres.push_back({});
    s.spheres[0].diameter = 2.0;
    s.cylinders.push_back({});
    s.cylinders[0].diameter = 1.0;
    s.cylinders[0].height = 3.0;
    ASSERT_TRUE(resize_item(s, {ItemKind::sphere, 0}, 1, false));
    EXPECT_EQ(s.spheres[0].diameter, 2.2);
    ASSERT_TRUE(resize_item(s, {ItemKind::sphere, 0}, -1, false));
    EXPECT_EQ(s.spheres[0].diameter, 2.0);
    EXPECT_FALSE(resize_item(s, {ItemKind::sphere, 0}, 1, true));  // a sphere has no height
    ASSERT_TRUE(resize_item(s, {ItemKind::cylinder, 0}, 2, true));
    EXPECT_EQ(s.cylinders[0].height, 3.63);
    EXPECT_EQ(s.cylinders[0].diameter, 1.0);
    ASSERT_TRUE(resize_item(s, {ItemKind::cylinder, 0}, -500, false));
    EXPECT_EQ(s.cylinders[0].diameter, 0.001);  // the least the field shows, never 0
    EXPECT_FALSE(resize_item(s, {ItemKind::plane, 0}, 1, false));
}

}  // namespace
}  // namespace rt

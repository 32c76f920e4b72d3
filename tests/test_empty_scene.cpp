// A scene with A, C and L but no object is valid (the miniRT subject allows it): it parses,
// writes back, and every part of the core that renders or picks handles it with the background.
#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/bounds.h"
#include "render/pick.h"
#include "render/progressive.h"
#include "scene/writer.h"
#include "test_support.h"

namespace rt {
namespace {

using namespace std::chrono_literals;

const char* const kEmptyScene =
    "A 0.2 255,255,255\n"
    "# nothing but the lights\n"
    "C 0,1,-10 0,0,1 70\n"
    "L 0,10,0 0.7 255,255,255\n"
    "L -5,3,2 0.4 255,0,0\n";

Scene expected_empty_scene() {
    Scene s;
    s.ambient = {0.2, {255, 255, 255}};
    s.camera = {Vec3(0, 1, -10), Vec3(0, 0, 1), 70.0};
    s.lights = {{Vec3(0, 10, 0), 0.7, {255, 255, 255}}, {Vec3(-5, 3, 2), 0.4, {255, 0, 0}}};
    return s;
}

bool all_black(const Image& image) {
    return std::all_of(image.rgb.begin(), image.rgb.end(), [](std::uint8_t v) { return v == 0; });
}

TEST(EmptyScene, ParsesToExactlyItsAmbientCameraAndLights) {
    const ParsedScene p = parse_scene(kEmptyScene, "empty.rt");
    EXPECT_EQ(p.scene, expected_empty_scene());
    EXPECT_EQ(p.scene.object_count(), 0u);
    EXPECT_EQ(p.places.camera, (SourcePlace{3, 1}));
    ASSERT_EQ(p.places.lights.size(), 2u);
    EXPECT_EQ(p.places.lights[1], (SourcePlace{5, 1}));
}

TEST(EmptyScene, WritesBackToTheSameScene) {
    const Scene s = expected_empty_scene();
    const std::string text = write_scene(s);
    EXPECT_EQ(text,
              "A 0.2 255,255,255\n"
              "C 0,1,-10 0,0,1 70\n"
              "L 0,10,0 0.7 255,255,255\n"
              "L -5,3,2 0.4 255,0,0\n");
    EXPECT_EQ(parse_scene(text, "written.rt").scene, s);
}

TEST(EmptyScene, BoundsAndCoordinateScaleHaveTheirNeutralValues) {
    const Scene s = expected_empty_scene();
    EXPECT_TRUE(scene_bounds(s).empty());
    EXPECT_EQ(coordinate_scale(s), 10.0);  // the camera alone
}

TEST(EmptyScene, RendersBlackOneShotAndProgressiveAtSeveralSizes) {
    const ParsedScene p = parse_scene(kEmptyScene, "empty.rt");
    const auto lit = std::make_shared<const PreparedScene>(prepare_scene(p, "empty.rt"));
    EXPECT_TRUE(lit->accel.bounded.empty());
    EXPECT_TRUE(lit->accel.planes.empty());
    EXPECT_FALSE(lit->accel.use_bvh);
    for (const auto& [w, h] : {std::pair{1, 1}, {7, 3}, {96, 64}, {333, 17}}) {
        RenderSettings s;
        s.width = w;
        s.height = h;
        s.threads = 2;
        const Image one_shot = render_image(*lit, p.scene.camera, s);
        ASSERT_EQ(one_shot.width, w);
        ASSERT_EQ(one_shot.height, h);
        EXPECT_TRUE(all_black(one_shot)) << w << "x" << h;
        ProgressiveRenderer r(2);
        r.restart(lit, p.scene.camera, s, RenderMode::progressive);
        ASSERT_TRUE(r.wait_until_converged(60s));
        EXPECT_EQ(r.converged_image(), one_shot) << w << "x" << h;
        r.restart(lit, p.scene.camera, s, RenderMode::interactive);  // coarse passes only
        ASSERT_TRUE(r.wait_until_converged(60s));
        DisplayFrame frame;
        ASSERT_TRUE(r.fetch_display(frame));
        EXPECT_TRUE(all_black(to_image(frame))) << w << "x" << h;
    }
}

TEST(EmptyScene, PicksLightsOrNothingAndMasksAreEmpty) {
    const ParsedScene p = parse_scene(kEmptyScene, "empty.rt");
    const PreparedScene lit = prepare_scene(p, "empty.rt");
    const int w = 64, h = 40;
    for (int y = 0; y < h; y += 7) {
        for (int x = 0; x < w; x += 5) EXPECT_EQ(pick(lit, p.scene.camera, w, h, x, y), SceneItem{});
    }
    double px = 0, py = 0;
    ASSERT_TRUE(project_point(make_camera_basis(p.scene.camera, w, h), p.scene.lights[1].position, px, py));
    ASSERT_GE(px, 0.0);
    ASSERT_GE(py, 0.0);
    EXPECT_EQ(pick(lit, p.scene.camera, w, h, int(px), int(py), 7.0), (SceneItem{ItemKind::light, 1}));
    for (SceneItem item : {SceneItem{ItemKind::camera, 0}, SceneItem{ItemKind::light, 1},
                           SceneItem{ItemKind::sphere, 0}, SceneItem{ItemKind::plane, 0}})
        EXPECT_TRUE(selection_mask(lit, p.scene.camera, w, h, item).empty());
}

}  // namespace
}  // namespace rt

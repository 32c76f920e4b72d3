// Every field of the Controls and Scene panels driven through real (scripted) input in rt-shot:
// Ctrl+click, type, Return (as a user types a value), clicks for checkboxes and the sampler; then
// the document is saved as Ctrl+S saves it, parsed back and compared with what was typed, rounded
// to the digits the field shows. What a panel shows is what Save writes.
#include <gtest/gtest.h>

#include <fstream>

#include "scene/parser.h"
#include "test_support.h"

namespace rt {
namespace {

#ifdef RT_SHOT_EXE

namespace fs = std::filesystem;
using test::slurp;

const char* const kScene =
    "A 0.2 255,255,255\n"
    "C 0,1,-10 0,0,1 60\n"
    "L -5,8,-5 0.7 255,255,255\n"
    "sp 0,1,0 2 200,40,40 checker:10,20,30\n"
    "pl 0,0,0 0,1,0 90,90,90\n"
    "cy 3,1,2 0,1,0 1 2 40,200,40\n"
    "co -3,1,2 0,1,0 1 2 40,40,200\n";

class ShotFields : public test::TempDirTest {
protected:
    // Runs rt-shot on the scene with `args` (the script), saves to saved.rt and returns it parsed;
    // `stats` gets the --stats line.
    Scene edit(const std::string& args, std::string* stats = nullptr) {
        const fs::path scene = dir_ / "scene.rt", saved = dir_ / "saved.rt";
        std::ofstream(scene) << kScene;
        fs::copy_file(test::source_dir() / "scenes" / "textures" / "bump_stone_noise.xpm", dir_ / "bump.xpm",
                      fs::copy_options::overwrite_existing);
        const std::string cmd = "LP_NUM_THREADS=1 '" RT_SHOT_EXE
                                "' scene.rt -o x.png --width 1280 --height 720 "
                                "--scene-panel on --frames 2 --threads 1 --stats --save '" +
                                saved.string() + "' " + args;
        const test::ProcessRun r = test::run_in(dir_, cmd, dir_);
        EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
        if (stats) *stats = r.out;
        return parse_scene_file(saved.string()).scene;
    }
    static Scene original() { return parse_scene(kScene, "scene.rt").scene; }
    // A direction as the parser normalises it (the document holds what a save reads back).
    static Vec3 normalised(const std::string& xyz) {
        const std::string text =
            std::string("A 0 0,0,0\nC 0,0,0 ") + xyz + " 60\nL 0,0,0 0 0,0,0\nsp 0,0,0 1 0,0,0\n";
        return parse_scene(text, "d.rt").scene.camera.direction;
    }
};

// Typing "NAME=VALUE" for each pair.
std::string typed(std::initializer_list<std::pair<const char*, const char*>> fields) {
    std::string args;
    for (const auto& [widget, value] : fields) args += std::string(" --type '") + widget + "=" + value + "'";
    return args;
}

TEST_F(ShotFields, ControlsPanelSlidersEditTheDocument) {
    std::string stats;
    const Scene s = edit(typed({{"ambient", "0.35"},
                                {"brightness.0", "0.2549"},
                                {"samples", "33"},
                                {"radius", "1.25"},
                                {"bias", "0.002"}}) +
                             " --click sampler --click sampler.hammersley --click adaptive",
                         &stats);
    EXPECT_EQ(s.ambient.ratio, 0.35);
    EXPECT_EQ(s.lights[0].brightness, 0.255);  // the slider's 3 digits
    Scene expected = original();
    expected.ambient.ratio = 0.35;
    expected.lights[0].brightness = 0.255;
    EXPECT_EQ(s, expected);  // nothing else changed
    // The render settings are not in the file; the window used them.
    EXPECT_NE(stats.find("\"samples\":33,"), std::string::npos) << stats;
    EXPECT_NE(stats.find("\"radius\":1.25,"), std::string::npos) << stats;
    EXPECT_NE(stats.find("\"bias\":0.002,"), std::string::npos) << stats;
    EXPECT_NE(stats.find("\"sampler\":\"hammersley\",\"adaptive\":true,"), std::string::npos) << stats;
    EXPECT_NE(stats.find("\"dirty\":false"), std::string::npos) << stats;  // saved
}

TEST_F(ShotFields, AmbientCameraAndLight) {
    Scene expected = original();
    Scene s = edit(" --select ambient" + typed({{"ambient.ratio", "0.4"},
                                                {"ambient.colour.r", "10"},
                                                {"ambient.colour.g", "20"},
                                                {"ambient.colour.b", "30"}}));
    expected.ambient = {0.4, {10, 20, 30}};
    EXPECT_EQ(s, expected);

    expected = original();
    s = edit(" --select camera" + typed({{"camera.position.x", "1.5"},
                                         {"camera.position.y", "2.25"},
                                         {"camera.position.z", "-9.1234"},
                                         {"camera.direction.x", "0.1"},
                                         {"camera.direction.y", "-0.2"},
                                         {"camera.fov", "55.556"}}));
    expected.camera.position = Vec3(1.5, 2.25, -9.123);
    // Each typed component is normalised with the others as the field shows them (3 digits): x
    // first gives (0.1, 0, 1) / |.|, whose z shows as 0.995; then y.
    expected.camera.direction = normalised("0.1,-0.2,0.995");
    expected.camera.fov_degrees = 55.56;  // the field's 2 digits
    EXPECT_EQ(s, expected);

    expected = original();
    s = edit(" --select light:0" + typed({{"light.0.position.x", "-4"},
                                          {"light.0.position.y", "9.5"},
                                          {"light.0.position.z", "-6"},
                                          {"light.0.brightness", "0.5"},
                                          {"light.0.colour.r", "250"},
                                          {"light.0.colour.g", "240"},
                                          {"light.0.colour.b", "230"}}));
    expected.lights[0] = {Vec3(-4, 9.5, -6), 0.5, {250, 240, 230}};
    EXPECT_EQ(s, expected);
}

TEST_F(ShotFields, SphereAndPlaneWithTheirOptions) {
    Scene expected = original();
    Scene s = edit(" --select sphere:0" + typed({{"sphere.0.centre.x", "0.5"},
                                                 {"sphere.0.centre.y", "1.5"},
                                                 {"sphere.0.centre.z", "0.25"},
                                                 {"sphere.0.diameter", "2.5"},
                                                 {"sphere.0.colour.r", "1"},
                                                 {"sphere.0.colour.g", "2"},
                                                 {"sphere.0.colour.b", "3"},
                                                 {"sphere.0.checker-colour.r", "4"},
                                                 {"sphere.0.checker-colour.g", "5"},
                                                 {"sphere.0.checker-colour.b", "6"},
                                                 {"sphere.0.bump-map", "bump.xpm"}}));
    expected.spheres[0].center = Vec3(0.5, 1.5, 0.25);
    expected.spheres[0].diameter = 2.5;
    expected.spheres[0].color = {1, 2, 3};
    expected.spheres[0].options = {Color8{4, 5, 6}, "bump.xpm"};
    EXPECT_EQ(s, expected);

    // The checkbox takes the checker off; on a plane it puts one on (dark grey by default).
    s = edit(" --select sphere:0 --click sphere.0.checker");
    EXPECT_FALSE(s.spheres[0].options.checker.has_value());
    expected = original();
    s = edit(" --select plane:0" +
             typed({{"plane.0.point.x", "1"},
                    {"plane.0.point.y", "-0.5"},
                    {"plane.0.point.z", "2"},
                    {"plane.0.normal.x", "0.25"},
                    {"plane.0.colour.r", "7"},
                    {"plane.0.colour.g", "8"},
                    {"plane.0.colour.b", "9"}}) +
             " --click plane.0.checker");
    expected.planes[0].point = Vec3(1, -0.5, 2);
    expected.planes[0].normal = normalised("0.25,1,0");
    expected.planes[0].color = {7, 8, 9};
    expected.planes[0].options.checker = Color8{40, 40, 40};
    EXPECT_EQ(s, expected);
}

TEST_F(ShotFields, CylinderAndCone) {
    for (const char* kind : {"cylinder", "cone"}) {
        SCOPED_TRACE(kind);
        const std::string k = std::string(kind) + ".0.";
        auto f = [&](const char* field) { return k + field; };
        const std::string args =
            std::string(" --select ") + kind + ":0" + " --type '" + f("centre.x") + "=1.125'" + " --type '" +
            f("centre.z") + "=-2'" + " --type '" + f("axis.z") + "=0.5'" + " --type '" + f("diameter") +
            "=0.75'" + " --type '" + f("height") + "=3.0004'" + " --type '" + f("colour.g") + "=128'";
        const Scene s = edit(args);
        Scene expected = original();
        auto apply = [&](auto& body) {
            body.center.x = 1.125;
            body.center.z = -2;
            body.axis = normalised("0,1,0.5");
            body.diameter = 0.75;
            body.height = 3.0;  // 3 digits
            body.color.g = 128;
        };
        if (std::string(kind) == "cylinder") {
            apply(expected.cylinders[0]);
        } else {
            apply(expected.cones[0]);
        }
        EXPECT_EQ(s, expected);
    }
}

// Adding from the view (the default camera looks at the sphere) and deleting go through Save too.
TEST_F(ShotFields, AddAndDeleteThroughThePanel) {
    const Scene s = edit(" --click add.sphere --click add.light --click list.cone.0 --click delete");
    EXPECT_EQ(s.spheres.size(), 2u);
    EXPECT_EQ(s.lights.size(), 2u);
    EXPECT_TRUE(s.cones.empty());
    // The new sphere sits on the old one's front, its radius off it: the centre ray from (0,1,-10)
    // along +z meets the sphere of radius 1 at (0,1,0) at z = -1. The new light goes a unit back
    // toward the camera from where the ray meets the new sphere (z = -3): in front of it, never
    // inside anything.
    EXPECT_EQ(s.spheres[1].center, Vec3(0, 1, -2));
    EXPECT_EQ(s.lights[1].position, Vec3(0, 1, -4));
}

#endif  // RT_SHOT_EXE

}  // namespace
}  // namespace rt

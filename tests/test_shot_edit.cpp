// rt-shot showing the editing overlays: a picked object's tint and outline (over the image, which
// is not re-rendered), the Scene panel listing it, and the banner of a reload that failed; the
// goldens through both headless GL providers (OSMesa and EGL give the same pixels).
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.h"
#include "window_golden.h"

namespace rt {
namespace {

#ifdef RT_SHOT_EXE

namespace fs = std::filesystem;
using test::slurp;

class ShotEdit : public test::TempDirTest {
protected:
    using Run = test::ProcessRun;
    // One llvmpipe thread and two render threads, as the other shot goldens (test_shot.cpp).
    Run shot(const std::string& args) {
        return test::run_in(test::seed_dir(), "LP_NUM_THREADS=1 '" RT_SHOT_EXE "' " + args + " --threads 2",
                            dir_);
    }
    std::string png(const std::string& name) const { return (dir_ / name).string(); }
    static std::string scene() { return (test::source_dir() / "scenes" / "default.rt").string(); }
};

bool is_outline(const std::uint8_t* p) {
    return p[0] == 255 && p[1] == 158 && p[2] == 31;  // the shader's kSelection
}

// A click on the red sphere selects it; the overlay outlines it and changes nothing else: the
// sphere keeps its own colour (a tint comes only with the pointer over it, in the window).
TEST_F(ShotEdit, PickedSphereIsOutlinedInItsOwnColour) {
    const std::string base = scene() + " --width 640 --height 400 --ui off --stats";
    const Run plain = shot(base + " -o " + png("plain.png"));
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    const Run picked = shot(base + " -o " + png("picked.png") + " --pick 428,127");
    ASSERT_EQ(picked.exit_code, 0) << picked.err;
    EXPECT_NE(picked.out.find("\"selected\":\"sphere 0\""), std::string::npos) << picked.out;
    EXPECT_EQ(picked.out.find("\"selection_pixels\":0"), std::string::npos) << picked.out;

    const Image a = read_png(png("plain.png")), b = read_png(png("picked.png"));
    ASSERT_EQ(a.width, b.width);
    // The sphere covers about x 360..495, y 60..195 at this size: every change is an outline
    // pixel in that box (plus the 2-pixel outline); the sphere itself is unchanged.
    int outline = 0, other_changes = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const bool changed = !std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y));
            const bool near = x >= 350 && x <= 505 && y >= 50 && y <= 205;
            const bool ring = is_outline(b.pixel(x, y)) && !is_outline(a.pixel(x, y));
            other_changes += changed && !(ring && near);
            outline += ring;
        }
    }
    EXPECT_EQ(other_changes, 0);
    EXPECT_GT(outline, 300);  // a 2-pixel ring around a disc of radius ~67
}

// The window as the user sees it: the Scene panel lists and edits the selected sphere (the white
// one, between the two panels at this size).
TEST_F(ShotEdit, GoldenSelectedSphereWithScenePanel) {
    // Relative to the seed-scene folder the test runs in: the File section shows the scene's path,
    // so an absolute one would tie the golden to where the source tree is.
    const std::string args =
        "../../scenes/default.rt --width 960 --height 600 --select sphere:2 --scene-panel on";
    const Run r = shot(args + " -o " + png("panel.png"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Run egl = shot(args + " -o " + png("panel-egl.png") + " --gl egl");
    ASSERT_EQ(egl.exit_code, 0) << egl.err;
    EXPECT_TRUE(read_png(png("panel.png")) == read_png(png("panel-egl.png"))) << "OSMesa and EGL differ";
    test::expect_window_golden(read_png(png("panel.png")), "shot_edit_select_sphere", test::Panels::shown);
}

// A reload from a file that does not parse keeps the last good scene and shows the error.
TEST_F(ShotEdit, GoldenReloadErrorBanner) {
    const fs::path broken = dir_ / "broken.rt";
    std::ofstream(broken) << "A 0.2 255,255,255\nC 0,6,-24 0,-0.22,1 62\nL -12,18,-12 0.75 255,235,215\n"
                             "sp 0,0,5 2 25x5,0,0\n";
    const std::string size = " --width 640 --height 400";
    // Relative to the seed-scene folder the test runs in, so the banner's text (and the golden)
    // does not depend on where the source tree is.
    const std::string relative = "../../scenes/default.rt";
    const Run r = shot(relative + " -o " + png("banner.png") + size + " --reload-from " + broken.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find(relative + ":4:12: sphere colour R"), std::string::npos) << r.err;
    const Image banner = read_png(png("banner.png"));

    // The last good scene is still on screen: above the banner, across the viewport (right of the
    // Controls panel, x >= 280), the image is the plain window's.
    const Run plain = shot(scene() + " -o " + png("plain.png") + size);
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    const Image good = read_png(png("plain.png"));
    int red = 0;
    for (int y = 0; y < banner.height; ++y) {
        for (int x = 280; x < banner.width; ++x) {
            const std::uint8_t* p = banner.pixel(x, y);
            if (y < 280) {
                EXPECT_TRUE(std::equal(p, p + 3, good.pixel(x, y))) << x << "," << y;
            }
            red += y >= 330 && p[0] > 110 && p[1] < 60 && p[2] < 60;
        }
        if (::testing::Test::HasFailure()) break;
    }
    EXPECT_GT(red, 340 * 60 / 2);  // the banner's red background fills most of its rows
    const Run egl = shot(relative + " -o " + png("banner-egl.png") + size + " --reload-from " +
                         broken.string() + " --gl egl");
    ASSERT_EQ(egl.exit_code, 0) << egl.err;
    EXPECT_TRUE(read_png(png("banner-egl.png")) == banner) << "OSMesa and EGL differ";
    test::expect_window_golden(banner, "shot_edit_reload_error", test::Panels::shown);
}

// A reload from a good file shows its scene; its camera line changed, so its camera is used:
// the image is that file's own.
TEST_F(ShotEdit, ReloadOfAGoodFileShowsItsScene) {
    const fs::path other = dir_ / "other.rt";
    std::ofstream(other) << "A 0.2 255,255,255\nC 0,1,-8 0,0,1 60\nL -4,6,-6 0.8 255,255,255\n"
                            "sp 0,1,0 2 40,200,60\npl 0,0,0 0,1,0 200,200,200\n";
    const std::string base = " --width 160 --height 100 --ui off";
    ASSERT_EQ(
        shot(scene() + " -o " + png("reloaded.png") + base + " --reload-from " + other.string()).exit_code,
        0);
    ASSERT_EQ(shot(other.string() + " -o " + png("direct.png") + base).exit_code, 0);
    EXPECT_TRUE(read_png(png("reloaded.png")) == read_png(png("direct.png")));
}

// The scene doctor's warnings in the Scene panel: counted in its title (one kind, three lights),
// listed with their lines, a click selects the element, and an edit that mends one drops it.
TEST_F(ShotEdit, ScenePanelListsTheWarningsAndAClickSelects) {
    const std::string file = (test::source_dir() / "tests" / "diagnose" / "light_on_surfaces.rt").string();
    const std::string base =
        " --width 1280 --height 720 --scene-panel on --frames 2 --stats -o " + png("w.png");
    const Run listed = shot(file + base + " --click warning.1");
    ASSERT_EQ(listed.exit_code, 0) << listed.err;
    EXPECT_NE(listed.out.find("\"warnings\":1,\"warned_items\":3,"), std::string::npos) << listed.out;
    EXPECT_NE(listed.out.find("\"selected\":\"light 1\""), std::string::npos) << listed.out;
    // Light 0 lifted off the plane: two lights are left.
    const Run mended = shot(file + base + " --select light:0 --type light.0.position.y=2");
    ASSERT_EQ(mended.exit_code, 0) << mended.err;
    EXPECT_NE(mended.out.find("\"warnings\":1,\"warned_items\":2,"), std::string::npos) << mended.out;
}

TEST_F(ShotEdit, UsageErrors) {
    const std::string out = " -o " + png("x.png") + " --width 64 --height 40";
    EXPECT_EQ(shot(scene() + out + " --select sphere:99").exit_code, 2);
    EXPECT_EQ(shot(scene() + out + " --select teapot:0").exit_code, 2);
    EXPECT_EQ(shot(scene() + out + " --select sphere").exit_code, 2);
    EXPECT_EQ(shot(scene() + out + " --pick 64,0").exit_code, 2);
    EXPECT_EQ(shot(scene() + out + " --pick 1").exit_code, 2);
    EXPECT_EQ(shot(scene() + out + " --scene-panel maybe").exit_code, 2);
    EXPECT_FALSE(fs::exists(png("x.png")));
}

#endif  // RT_SHOT_EXE

}  // namespace
}  // namespace rt

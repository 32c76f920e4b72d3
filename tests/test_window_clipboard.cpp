// Copy, paste and duplicate in rt-preview's real window (Xvfb + xdotool): Ctrl+D then Ctrl+Z,
// Ctrl+C read back with xclip, Ctrl+V of lines another program put on the clipboard, and of a
// broken line. xclip serves what it puts on the clipboard from a process of its own; the window
// serves its own from its event loop. The clipboard tests are skipped, saying so, without xclip
// (.ci/test-packages installs it).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "scene/parser.h"
#include "window_fixture.h"

#if defined(RT_PREVIEW_EXE)

namespace rt {
namespace {

using test::Window;
using namespace std::chrono_literals;

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// The tests' own steps (lambdas in the test bodies, which reach the fixture's helpers): Ctrl+S
// and the saved file once the window has said "saved" n times; text put on the display's
// clipboard as another program does (xclip stays in the background to serve it); the clipboard
// read back.
#define CLIPBOARD_STEPS                                                                                 \
    const auto save = [&](std::size_t n) {                                                              \
        xdotool("key --delay 10 ctrl+s");                                                               \
        EXPECT_TRUE(wait_until([&] { return count_of(out(), "saved " + scene_) >= n; }, 10s)) << out(); \
        return parse_scene_file(scene_).scene;                                                          \
    };                                                                                                  \
    [[maybe_unused]] const auto put_on_clipboard = [&](const std::string& text) {                       \
        const std::string file = (dir_ / "clip.txt").string();                                          \
        std::ofstream(file, std::ios::binary) << text;                                                  \
        shell("DISPLAY=" + display() + " xclip -selection clipboard -i '" + file + "'");                \
    };                                                                                                  \
    [[maybe_unused]] const auto clipboard = [&] {                                                       \
        return shell("DISPLAY=" + display() + " timeout 10 xclip -selection clipboard -o");             \
    }

// The window's view looks down +z from (0,1,-10): screen right is -x, and the sphere (diameter 2)
// is 2 wide along it.
TEST_F(Window, DuplicateSitsBesideAndUndoTakesItAway) {
    CLIPBOARD_STEPS;
    start();
    click("list.sphere.0");
    xdotool("key --delay 10 ctrl+d");
    ASSERT_TRUE(wait_for_output("duplicated as sphere 1")) << out();
    EXPECT_TRUE(wait_until([&] { return has_widget("sphere.1.diameter"); }, 10s));  // the copy is selected
    Scene saved = save(1);
    ASSERT_EQ(saved.spheres.size(), 2u);
    EXPECT_EQ(saved.spheres[0].center, Vec3(0, 1, 0));
    EXPECT_EQ(saved.spheres[1].center, Vec3(-2, 1, 0));
    EXPECT_EQ(saved.spheres[1].diameter, 2.0);
    EXPECT_EQ(saved.spheres[1].color, (Color8{200, 40, 40}));

    xdotool("key --delay 10 ctrl+z");
    ASSERT_TRUE(wait_until([&] { return title().ends_with(" *"); }, 10s)) << title();
    saved = save(2);
    EXPECT_EQ(saved.spheres.size(), 1u);
    EXPECT_EQ(saved, parse_scene(test::kScene, "scene.rt").scene);
    EXPECT_EQ(stop(), 0);
}

// Ctrl+C puts the writer's line on the system clipboard; Ctrl+V of it puts a copy where the view's
// centre ray meets the scene: a radius before the sphere's front (z = -1).
TEST_F(Window, CopyPutsTheLineOnTheClipboardAndItsPasteGoesWhereTheViewLooks) {
    CLIPBOARD_STEPS;
    if (!test::on_path("xclip")) GTEST_SKIP() << "xclip is not installed (apt-get install xclip)";
    start();
    click("list.sphere.0");
    xdotool("key --delay 10 ctrl+c");
    ASSERT_TRUE(wait_for_output("copied sphere 0")) << out();
    EXPECT_EQ(clipboard(), "sp 0,1,0 2 200,40,40\n");
    park();
    xdotool("key --delay 10 ctrl+v");
    ASSERT_TRUE(wait_for_output("pasted sphere 1")) << out();
    const Scene saved = save(1);
    ASSERT_EQ(saved.spheres.size(), 2u);
    EXPECT_EQ(saved.spheres[1].center, Vec3(0, 1, -2));
    EXPECT_EQ(saved.spheres[1].diameter, 2.0);
    EXPECT_EQ(stop(), 0);
}

// Lines from another file add as given; a broken one adds nothing, says where, and the window
// keeps running.
TEST_F(Window, PasteOfAnotherProgramsLinesAddsThemAndABrokenLineNothing) {
    CLIPBOARD_STEPS;
    if (!test::on_path("xclip")) GTEST_SKIP() << "xclip is not installed (apt-get install xclip)";
    start();
    put_on_clipboard("L 4,5,-6 0.5 255,0,0\nsp 3,1,0.5 1 10,20,30 checker:1,2,3\n");
    xdotool("key --delay 10 ctrl+v");
    ASSERT_TRUE(wait_for_output("pasted 2 elements")) << out();
    Scene saved = save(1);
    ASSERT_EQ(saved.lights.size(), 2u);
    ASSERT_EQ(saved.spheres.size(), 2u);
    EXPECT_EQ(saved.planes.size(), 1u);
    EXPECT_EQ(saved.lights[1], (Light{Vec3(4, 5, -6), 0.5, {255, 0, 0}}));
    EXPECT_EQ(saved.spheres[1], (Sphere{Vec3(3, 1, 0.5), 1.0, {10, 20, 30}, {Color8{1, 2, 3}, ""}}));

    put_on_clipboard("sp 0,0 2 200,40,40\n");
    xdotool("key --delay 10 ctrl+v");
    ASSERT_TRUE(wait_for_output("clipboard:1:4: sphere centre: expected x,y,z")) << out();
    EXPECT_FALSE(title().ends_with(" *")) << title();
    EXPECT_TRUE(running());
    EXPECT_EQ(save(2), saved);
    EXPECT_EQ(stop(), 0);
}

}  // namespace
}  // namespace rt

#endif  // RT_PREVIEW_EXE

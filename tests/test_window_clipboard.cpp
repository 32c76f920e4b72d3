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

// The window's view looks down +z from (0,1,-10): screen right is -x, and the sphere (diameter 2)
// is 2 wide along it.
TEST_F(Window, DuplicateSitsBesideAndUndoTakesItAway) {
    start();
    click("list.sphere.0");
    ASSERT_TRUE(key_says("ctrl+d", "duplicated as sphere 1")) << out();
    EXPECT_TRUE(wait_until([&] { return has_widget("sphere.1.diameter"); }, 10s));  // the copy is selected
    Scene saved = save_and_read();
    ASSERT_EQ(saved.spheres.size(), 2u);
    EXPECT_EQ(saved.spheres[0].center, Vec3(0, 1, 0));
    EXPECT_EQ(saved.spheres[1].center, Vec3(-2, 1, 0));
    EXPECT_EQ(saved.spheres[1].diameter, 2.0);
    EXPECT_EQ(saved.spheres[1].color, (Color8{200, 40, 40}));

    xdotool("key --delay 10 ctrl+z");
    ASSERT_TRUE(wait_for_unsaved_mark()) << title();
    saved = save_and_read();
    EXPECT_EQ(saved.spheres.size(), 1u);
    EXPECT_EQ(saved, parse_scene(test::kScene, "scene.rt").scene);
    EXPECT_EQ(stop(), 0);
}

// Ctrl+C puts the writer's line on the system clipboard; Ctrl+V of it puts a copy where the view's
// centre ray meets the scene: a radius before the sphere's front (z = -1).
TEST_F(Window, CopyPutsTheLineOnTheClipboardAndItsPasteGoesWhereTheViewLooks) {
    if (!test::on_path("xclip")) GTEST_SKIP() << "xclip is not installed (apt-get install xclip)";
    start();
    click("list.sphere.0");
    ASSERT_TRUE(key_says("ctrl+c", "copied sphere 0")) << out();
    EXPECT_EQ(clipboard(), "sp 0,1,0 2 200,40,40\n");
    park();
    ASSERT_TRUE(key_says("ctrl+v", "pasted sphere 1")) << out();
    const Scene saved = save_and_read();
    ASSERT_EQ(saved.spheres.size(), 2u);
    EXPECT_EQ(saved.spheres[1].center, Vec3(0, 1, -2));
    EXPECT_EQ(saved.spheres[1].diameter, 2.0);
    EXPECT_EQ(stop(), 0);
}

// Lines from another file add as given; a broken one adds nothing, says where, and the window
// keeps running.
TEST_F(Window, PasteOfAnotherProgramsLinesAddsThemAndABrokenLineNothing) {
    if (!test::on_path("xclip")) GTEST_SKIP() << "xclip is not installed (apt-get install xclip)";
    start();
    put_on_clipboard("L 4,5,-6 0.5 255,0,0\nsp 3,1,0.5 1 10,20,30 checker:1,2,3\n");
    ASSERT_TRUE(key_says("ctrl+v", "pasted 2 elements")) << out();
    Scene saved = save_and_read();
    ASSERT_EQ(saved.lights.size(), 2u);
    ASSERT_EQ(saved.spheres.size(), 2u);
    EXPECT_EQ(saved.planes.size(), 1u);
    EXPECT_EQ(saved.lights[1], (Light{Vec3(4, 5, -6), 0.5, {255, 0, 0}}));
    EXPECT_EQ(saved.spheres[1], (Sphere{Vec3(3, 1, 0.5), 1.0, {10, 20, 30}, {Color8{1, 2, 3}, ""}}));

    put_on_clipboard("sp 0,0 2 200,40,40\n");
    ASSERT_TRUE(key_says("ctrl+v", "clipboard:1:4: sphere centre: expected x,y,z")) << out();
    EXPECT_FALSE(title().ends_with(" *")) << title();
    EXPECT_TRUE(running());
    EXPECT_EQ(save_and_read(), saved);
    EXPECT_EQ(stop(), 0);
}

}  // namespace
}  // namespace rt

#endif  // RT_PREVIEW_EXE

// Finding things in rt-preview's real window (under Xvfb, driven by xdotool; see
// window_fixture.h): F frames the selection at the image's centre, orbiting turns about it,
// Ctrl+1..9 stores views that 1..9 brings back (also after a restart), and the Scene list's filter
// keeps the rows typed.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "render/pick.h"
#include "scene/parser.h"
#include "window_fixture.h"

#if defined(RT_PREVIEW_EXE)

namespace rt {
namespace {

namespace fs = std::filesystem;
using test::Window;
using namespace std::chrono_literals;

// Sphere 1 (green) sits right of and above the view's centre; light 1 is far off to the right.
const char* const kScene =
    "A 0.2 255,255,255\n"
    "C 0,1,-10 0,0,1 60\n"
    "L -5,8,-5 0.7 255,255,255\n"
    "L 30,3,5 0.3 255,255,255\n"
    "sp 0,1,0 2 200,40,40\n"
    "sp 4,2.5,3 1.5 40,200,40\n"
    "pl 0,0,0 0,1,0 90,90,90\n";

// The box of the pixels where green stands out (sphere 1; its selection outline is orange, the
// plane grey, the sky black), in viewport pixels.
struct Box {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    bool empty() const { return x1 < 0; }
    double cx() const { return (x0 + x1 + 1) / 2.0; }
    double cy() const { return (y0 + y1 + 1) / 2.0; }
};

Box green_box(const Image& v) {
    Box b;
    for (int y = 0; y < v.height; ++y) {
        for (int x = 0; x < v.width; ++x) {
            const std::uint8_t* p = v.pixel(x, y);
            if (p[1] > std::max(p[0], p[2]) + 20) {
                b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
                b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
            }
        }
    }
    return b;
}

// What these tests do with the window beyond the fixture's helpers (the fixture's xdotool and
// viewport handed over: the suite must stay Window's).
struct Hand {
    std::function<std::string(const std::string&)> xdotool;
    std::function<PixelRect()> viewport;

    // The pointer over the Controls panel's empty foot: inside the window, so its last position
    // is known, and over no image pixel, so no selection tint shows.
    void rest() const {
        const PixelRect v = viewport();
        xdotool("mousemove " + std::to_string(v.x / 2) + " " + std::to_string(v.y + v.height - 10));
        std::this_thread::sleep_for(100ms);
    }
    void key(const std::string& keys) const {
        xdotool("key --delay 10 " + keys);
        std::this_thread::sleep_for(100ms);
    }
    // A left drag over the sky at the viewport's top, 120 pixels right and 40 down, in steps.
    void drag_on_sky() const {
        const PixelRect v = viewport();
        const int x = v.x + v.width / 4, y = v.y + 15;
        std::string moves = "mousemove " + std::to_string(x) + " " + std::to_string(y) + " mousedown 1 ";
        for (int i = 1; i <= 10; ++i)
            moves +=
                "sleep 0.03 mousemove " + std::to_string(x + 12 * i) + " " + std::to_string(y + 4 * i) + " ";
        xdotool(moves + "mouseup 1");
        rest();
    }
};

// F with sphere 1 selected puts its centre at the viewport's centre (within 2 pixels) and its
// outline across half the smaller extent; with nothing selected it frames the whole scene.
TEST_F(Window, FPutsTheSelectionsCentreAtTheImageCentre) {
    std::ofstream(scene_) << kScene;
    const Hand hand{[&](const std::string& a) { return xdotool(a); }, [&] { return viewport(); }};
    start(960, 600, {"--frame-log", (dir_ / "frames.csv").string()});
    const PixelRect v = viewport();
    hand.rest();
    const Box before = green_box(viewport_image());
    ASSERT_FALSE(before.empty());
    EXPECT_GT(std::hypot(before.cx() - v.width / 2.0, before.cy() - v.height / 2.0), 50.0);  // off-centre

    click("list.sphere.1");
    hand.rest();
    hand.key("f");
    const Image framed = viewport_image();
    const Box b = green_box(framed);
    ASSERT_FALSE(b.empty());
    EXPECT_NEAR(b.cx(), v.width / 2.0, 2.0);
    EXPECT_NEAR(b.cy(), v.height / 2.0, 2.0);
    EXPECT_NEAR(b.x1 - b.x0 + 1, std::min(v.width, v.height) / 2.0, 3.0);
    EXPECT_NEAR(b.y1 - b.y0 + 1, std::min(v.width, v.height) / 2.0, 3.0);

    // The view as the scene's camera, saved: the sphere's centre projects to the image's centre.
    click("list.camera");
    click("camera.use-view");
    hand.rest();
    hand.key("ctrl+s");
    ASSERT_TRUE(wait_for_output("saved " + scene_)) << out();
    const Scene saved = parse_scene_file(scene_).scene;
    double px = 0, py = 0;
    ASSERT_TRUE(
        project_point(make_camera_basis(saved.camera, v.width, v.height), saved.spheres[1].center, px, py));
    EXPECT_NEAR(px, v.width / 2.0, 2.0);
    EXPECT_NEAR(py, v.height / 2.0, 2.0);

    // Nothing selected: the whole scene, its lights too (light 1 is 26 units right of sphere 1),
    // so both spheres show, small.
    hand.key("Escape");
    hand.key("f");
    const Image all = viewport_image();
    int red = 0;
    for (int y = 0; y < all.height; ++y) {
        for (int x = 0; x < all.width; ++x)
            red += all.pixel(x, y)[0] > std::max(all.pixel(x, y)[1], all.pixel(x, y)[2]) + 20;
    }
    EXPECT_GT(red, 20);
    const Box small = green_box(all);
    ASSERT_FALSE(small.empty());
    EXPECT_LT(small.x1 - small.x0, (b.x1 - b.x0) / 4);
    EXPECT_EQ(stop(), 0);
}

// An orbit with sphere 1 selected (off the view's centre) turns about it: it keeps its pixels
// while the rest turns. Ctrl+3 stores the view; 3 (and keypad 3 after a restart) brings it back
// exactly after an orbit; an empty slot says so.
TEST_F(Window, OrbitTurnsAboutTheSelectionAndAStoredViewComesBack) {
    std::ofstream(scene_) << kScene;
    const Hand hand{[&](const std::string& a) { return xdotool(a); }, [&] { return viewport(); }};
    start(960, 600, {"--frame-log", (dir_ / "frames.csv").string()});
    click("list.sphere.1");
    hand.rest();
    const Image selected = viewport_image();
    const Box before = green_box(selected);
    hand.drag_on_sky();
    const Image orbited = viewport_image();
    const Box after = green_box(orbited);
    ASSERT_FALSE(before.empty() || after.empty());
    EXPECT_NEAR(after.cx(), before.cx(), 2.0);
    EXPECT_NEAR(after.cy(), before.cy(), 2.0);
    EXPECT_FALSE(orbited == selected);

    hand.key("f");
    hand.key("Escape");  // no outline in the stored image: after the restart nothing is selected
    hand.key("ctrl+3");
    ASSERT_TRUE(wait_for_output("view 3 stored")) << out();
    const Image stored = viewport_image();
    ASSERT_TRUE(fs::exists(dir_ / "state" / "rtpreview" / "views.txt"));
    hand.drag_on_sky();  // nothing selected: about the pivot
    EXPECT_FALSE(viewport_image() == stored);

    hand.key("3");
    ASSERT_TRUE(wait_for_output("view 3\n")) << out();
    EXPECT_TRUE(viewport_image() == stored);
    hand.key("4");
    EXPECT_TRUE(wait_for_output("no view stored in 4")) << out();

    // A restart keeps the view (per scene file, in the state folder); the keypad's 3 recalls it.
    EXPECT_EQ(stop(), 0);
    start(960, 600, {"--frame-log", (dir_ / "frames.csv").string()});
    hand.rest();
    const Image home = viewport_image();
    EXPECT_FALSE(home == stored);
    hand.key("KP_3");
    ASSERT_TRUE(wait_for_output("view 3\n")) << out();
    EXPECT_TRUE(viewport_image() == stored);
    hand.key("r");  // R: the file's camera again
    EXPECT_TRUE(viewport_image() == home);
    EXPECT_EQ(stop(), 0);
}

// "light" typed into the filter keeps the light rows only; keys typed there (here 1, which would
// recall view 1) act on the field, not the window; an emptied field shows every row again.
TEST_F(Window, TheFilterKeepsTheRowsTypedAndTakesTheKeys) {
    std::ofstream(scene_) << kScene;
    const Hand hand{[&](const std::string& a) { return xdotool(a); }, [&] { return viewport(); }};
    start(960, 600, {"--frame-log", (dir_ / "frames.csv").string()});
    hand.rest();
    hand.key("ctrl+1");
    ASSERT_TRUE(wait_for_output("view 1 stored")) << out();
    auto rows = [&] {
        std::vector<std::string> names;
        for (const auto& [name, r] : widgets()) {
            if (name.starts_with("list.") && name != "list.filter") names.push_back(name);
        }
        return names;
    };
    EXPECT_EQ(rows().size(), 7u);
    click("list.filter");
    xdotool("type --delay 20 'light'");
    EXPECT_TRUE(wait_until(
        [&] {
            return rows() == std::vector<std::string>{"list.light.0", "list.light.1"};
        },
        5s))
        << testing::PrintToString(rows());
    xdotool("type --delay 20 ' 1'");
    EXPECT_TRUE(wait_until([&] { return rows() == std::vector<std::string>{"list.light.1"}; }, 5s))
        << testing::PrintToString(rows());
    EXPECT_EQ(out().find("view 1\n"), std::string::npos) << out();  // 1 went to the field
    xdotool("key --delay 10 ctrl+a BackSpace");
    EXPECT_TRUE(wait_until([&] { return rows().size() == 7u; }, 5s)) << testing::PrintToString(rows());
    EXPECT_EQ(stop(), 0);
}

}  // namespace
}  // namespace rt

#endif  // RT_PREVIEW_EXE

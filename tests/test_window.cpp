// rt-preview's real window as a person uses it: under a private Xvfb, driven by xdotool (quick key
// taps, typing into fields, chords, clicks, resizing, edge drags), a file dropped on it, the scene
// file rewritten by another program, and no input at all for a while. The window reports where its
// widgets are (--widgets), so the script clicks the real ones. Skipped, saying so, where Xvfb,
// xdotool or ImageMagick's import is missing (.ci/run installs them).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <memory>

#include "bench/scenes.h"
#include "gui_support.h"
#include "image/image.h"
#include "scene/parser.h"
#include "scene/writer.h"
#include "window_fixture.h"

#if defined(RT_PREVIEW_EXE)

namespace rt {
namespace {

namespace fs = std::filesystem;
using test::kScene;
using test::replaced;
using test::slurp;
using test::Window;
using test::write_by_rename;
using namespace std::chrono_literals;

// The first defect: a Controls-panel edit must be what the Scene panel shows and what Save
// writes. Typed with 10 ms taps (Return and Ctrl+A among them), saved with a quick Ctrl+S.
TEST_F(Window, QuickTapsTypeIntoFieldsAndSaveWritesWhatIsShown) {
    start();
    type_into("ambient", "0.42");
    type_into("brightness.0", "0.3");
    ASSERT_TRUE(wait_for_unsaved_mark()) << title();
    click("list.ambient");
    ASSERT_TRUE(wait_until([&] { return has_widget("ambient.ratio"); }, 10s));
    ASSERT_TRUE(key_says("ctrl+s", "saved " + scene_)) << out();
    EXPECT_TRUE(wait_until([&] { return !title().ends_with(" *"); }, 10s)) << title();
    const Scene saved = parse_scene_file(scene_).scene;
    EXPECT_EQ(saved.ambient.ratio, 0.42);
    EXPECT_EQ(saved.lights[0].brightness, 0.3);

    // A path typed into Save as, then Return: a new file, the same scene.
    const std::string copy = (dir_ / "copy.rt").string();
    park();
    click("file.save-as-path");
    xdotool("key --delay 10 ctrl+a");
    xdotool("type --delay 10 '" + copy + "'");
    ASSERT_TRUE(key_says("Return", "saved " + copy)) << out();
    EXPECT_EQ(parse_scene_file(copy).scene, saved);
    EXPECT_EQ(stop(), 0);
}

// Ctrl+S holds S down for a while: the camera must not fly. S alone does fly (the check can fail).
TEST_F(Window, ChordsNeverFlyTheCamera) {
    start(960, 600, {"--frame-log", (dir_ / "frames.csv").string()});
    const Image before = viewport_image();
    xdotool("keydown ctrl keydown s sleep 0.4 keyup s keyup ctrl");
    ASSERT_TRUE(wait_for_output("saved " + scene_)) << out();
    EXPECT_TRUE(viewport_image() == before);
    xdotool("keydown s sleep 0.4 keyup s");
    EXPECT_FALSE(viewport_image() == before);
    EXPECT_EQ(stop(), 0);
}

// The Render section says what the image is: while a slider moves the image is coarse and the
// status says "coarse (moving)" (a pause of kSettleSeconds, 0.15 s, renders the full image, so
// the moves here come every 0.04 s); after the release it converges again.
TEST_F(Window, TheStatusSaysCoarseWhileASliderIsDragged) {
    start(960, 600, {"--frame-log", (dir_ / "frames.csv").string()});
    ASSERT_TRUE(wait_until([&] { return converged(); }, 30s));
    // The status of each frame logged so far (the log's third column, quoted).
    auto statuses = [&] {
        std::vector<std::string> rows;
        std::istringstream in(slurp(dir_ / "frames.csv"));
        std::string line;
        std::getline(in, line);  // the header
        while (std::getline(in, line)) {
            const std::size_t quote = line.find('"');
            if (quote != std::string::npos && line.size() > quote + 1)
                rows.push_back(line.substr(quote + 1, line.size() - quote - 2));
        }
        return rows;
    };
    EXPECT_NE(statuses().back().find("converged"), std::string::npos) << statuses().back();
    const UiRect r = widgets().at("radius");
    const int y = int((r.y0 + r.y1) / 2), x = int(r.x0 + 0.3f * (r.x1 - r.x0));
    xdotool("mousemove " + std::to_string(x) + " " + std::to_string(y) +
            " sleep 0.2 mousedown 1 sleep 0.1 mousemove " + std::to_string(x + 4) + " " + std::to_string(y) +
            " sleep 0.2");
    const std::size_t from = statuses().size();
    std::string moves;
    for (int i = 2; i <= 40; ++i)
        moves += "mousemove " + std::to_string(x + 2 * i) + " " + std::to_string(y) + " sleep 0.04 ";
    xdotool(moves);
    const std::vector<std::string> held = statuses();
    xdotool("mouseup 1");
    ASSERT_GT(held.size(), from + 5) << "frames while dragging";
    // A loaded machine may pause the moves past the settling time, when the full image is
    // rendered and may converge; most frames come while the slider moves.
    std::size_t coarse = 0;
    std::string seen;
    for (std::size_t i = from; i < held.size(); ++i) {
        coarse += held[i] == "coarse (moving)";
        seen += held[i] + "\n";
    }
    EXPECT_GT(coarse, (held.size() - from) / 2) << seen;
    EXPECT_TRUE(wait_until([&] { return statuses().back().starts_with("converged"); }, 60s))
        << statuses().back();
    EXPECT_EQ(stop(), 0);
}

// A flick (press, 120 px of moves and release sent at once, likely within one frame) turns the
// camera or does nothing, but never picks what lay under the press; a still click picks.
TEST_F(Window, AQuickFlickIsNoClick) {
    start(960, 600, {"--frame-log", (dir_ / "frames.csv").string()});
    wait_until([&] { return converged(); }, 20s);
    const PixelRect v = viewport();
    const std::string x = std::to_string(v.x + v.width / 2), y = std::to_string(v.y + v.height / 2);
    const std::string x2 = std::to_string(v.x + v.width / 2 + 120);
    xdotool("mousemove " + x + " " + y + " mousedown 1 mousemove " + x2 + " " + y + " mouseup 1");
    std::this_thread::sleep_for(500ms);
    EXPECT_EQ(out().find("pick "), std::string::npos) << out();
    xdotool("mousemove " + x + " " + y + " click 1");
    EXPECT_TRUE(wait_for_output("pick ")) << out();
    EXPECT_EQ(stop(), 0);
}

// Ctrl+Z undoes on a German keyboard too, where the key printing z sits where QWERTY has Y.
TEST_F(Window, UndoFollowsTheKeyboardLayout) {
    if (!test::on_path("setxkbmap"))
        GTEST_SKIP() << "setxkbmap is not installed (apt-get install x11-xkb-utils)";
    shell("setxkbmap -display " + display() + " de");
    start();
    type_into("ambient", "0.5");
    ASSERT_TRUE(wait_for_unsaved_mark()) << title();
    xdotool("key --delay 10 ctrl+z");
    EXPECT_TRUE(wait_until([&] { return !title().ends_with(" *"); }, 10s)) << title();
    xdotool("key --delay 10 ctrl+y");
    EXPECT_TRUE(wait_for_unsaved_mark()) << title();
    EXPECT_EQ(stop(), 0);
}

// Closing with unsaved changes asks: Escape cancels, Discard quits without saving, Save saves.
TEST_F(Window, CloseAsksAboutUnsavedChanges) {
    start();
    type_into("ambient", "0.6");
    ASSERT_TRUE(wait_for_unsaved_mark());
    xdotool("key --delay 10 ctrl+q");
    ASSERT_TRUE(wait_until([&] { return has_widget("question.save"); }, 10s));
    xdotool("key --delay 10 Escape");
    EXPECT_TRUE(wait_until([&] { return !has_widget("question.save"); }, 10s));
    EXPECT_TRUE(running());
    xdotool("key --delay 10 ctrl+q");
    click("question.discard");
    EXPECT_EQ(wait_exit(10s), 0);
    EXPECT_EQ(parse_scene_file(scene_).scene, parse_scene(kScene, "k.rt").scene);  // nothing saved

    start();
    type_into("ambient", "0.6");
    ASSERT_TRUE(wait_for_unsaved_mark());
#if defined(RT_X11_CLIENT_EXE)
    shell("DISPLAY=" + display() + " '" RT_X11_CLIENT_EXE "' close " +
          window_);  // a window manager's close button
#else
    xdotool("key --delay 10 ctrl+q");
#endif
    click("question.save");
    EXPECT_EQ(wait_exit(10s), 0);
    EXPECT_EQ(parse_scene_file(scene_).scene.ambient.ratio, 0.6);
}

#if defined(RT_X11_CLIENT_EXE)
// A .rt file dropped from a file manager opens; anything else is refused with a message.
TEST_F(Window, DroppedSceneFileOpens) {
    start();
    const std::string other = (dir_ / "other.rt").string(), text = (dir_ / "notes.txt").string();
    std::ofstream(other) << "A 0.5 255,255,255\nC 0,0,-5 0,0,1 70\nL 0,5,0 1 255,255,255\nsp 0,0,0 1 9,9,9\n";
    std::ofstream(text) << "hello\n";
    auto drop = [&](const std::string& path) {
        return shell("DISPLAY=" + display() + " '" RT_X11_CLIENT_EXE "' drop " + window_ +
                     " 600 300 'file://" + path + "'");
    };
    EXPECT_EQ(drop(text), "");
    EXPECT_TRUE(wait_for_output("not a scene file (.rt): " + text)) << out();
    EXPECT_EQ(drop(other), "");
    EXPECT_TRUE(wait_until([&] { return title() == "rt-preview - other.rt"; }, 10s)) << title();
    EXPECT_EQ(stop(), 0);
}
#endif

// After any resize every panel is inside the window and the image keeps a column; the inner edge
// resizes a panel, and the layout is kept for the next launch.
TEST_F(Window, LayoutAfterResizeAndEdgeDrag) {
    start();
    const std::vector<std::pair<int, int>> sizes = {{1, 1}, {320, 200}, {800, 450}, {1280, 720}};
    for (const auto& [w, h] : sizes) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        xdotool("windowsize " + window_ + " " + std::to_string(w) + " " + std::to_string(h));
        ASSERT_TRUE(wait_until(
            [&] {
                const PixelRect v = viewport();
                return v.height == h && v.x + v.width <= w;
            },
            10s))
            << slurp(widgets_file());
        PixelRect v;
        for (const auto& [name, r] : widgets(&v)) {
            EXPECT_GE(r.x0, -1.0f) << name;
            EXPECT_LE(r.x1, float(w) + 1.0f) << name;
            // No panel widget lies over the viewport.
            EXPECT_TRUE(r.x1 <= float(v.x) + 1.0f || r.x0 >= float(v.x + v.width) - 1.0f) << name;
        }
        EXPECT_GE(v.width, std::min(w, 240)) << "the image keeps a column";
        if (w == 800) {  // the panels shrink each other: both stay open
            EXPECT_TRUE(has_widget("ambient")) << slurp(widgets_file());
            EXPECT_TRUE(has_widget("file.save")) << slurp(widgets_file());
        }
    }
    // Drag the Controls panel's inner edge from 280 to 400 pixels.
    const PixelRect before = viewport();
    ASSERT_EQ(before.x, 280);
    xdotool(
        "mousemove 279 400 sleep 0.1 mousedown 1 sleep 0.1 mousemove 340 400 sleep 0.1 mousemove 400 400 "
        "sleep 0.1 mouseup 1");
    EXPECT_TRUE(wait_until([&] { return std::abs(viewport().x - 400) <= 2; }, 10s)) << slurp(widgets_file());
    EXPECT_EQ(stop(), 0);
    Layout kept;
    read_layout(slurp(dir_ / "state" / "rtpreview" / "layout.txt"), kept);
    EXPECT_NEAR(kept.left.width, 400.0f, 2.0f) << slurp(dir_ / "state" / "rtpreview" / "layout.txt");
    // The collapses a 320-pixel window forced are not kept.
    EXPECT_FALSE(kept.left.collapsed);
    EXPECT_FALSE(kept.right.collapsed);
    start();
    EXPECT_NEAR(viewport().x, 400, 2);
    // Widened much further, the Controls panel shrinks the Scene panel to its minimum and stops
    // where both fit: 1280 - 448 (35 %) - 200.
    xdotool(
        "mousemove 399 400 sleep 0.1 mousedown 1 sleep 0.1 mousemove 600 400 sleep 0.1 mousemove 900 400 "
        "sleep 0.1 mouseup 1");
    EXPECT_TRUE(wait_until([&] { return std::abs(viewport().x - 632) <= 2; }, 10s)) << slurp(widgets_file());
    EXPECT_TRUE(has_widget("file.save"));
    EXPECT_EQ(viewport().width, 448);
    EXPECT_EQ(stop(), 0);
}

// A desktop scaled to 200% (Xft.dpi 192, which GLFW reads as the content scale): fonts and widget
// sizes double, so the panels read as at 100%.
TEST_F(Window, ContentScaleDoublesTheWidgets) {
    if (!test::on_path("xprop")) GTEST_SKIP() << "xprop is not installed (apt-get install x11-utils)";
    start();
    // A Scene-panel button: at 200% the window is 640x360 logical pixels, and the Controls panel
    // collapses to keep the image its column.
    const UiRect at_96 = widgets().at("file.save");
    EXPECT_EQ(stop(), 0);
    shell("DISPLAY=" + display() +
          " xprop -root -f RESOURCE_MANAGER 8s -set RESOURCE_MANAGER 'Xft.dpi:\t192\n'");
    start();
    const UiRect at_192 = widgets().at("file.save");
    EXPECT_NEAR((at_192.y1 - at_192.y0) / (at_96.y1 - at_96.y0), 2.0, 0.1) << slurp(widgets_file());
    EXPECT_NEAR((at_192.x1 - at_192.x0) / (at_96.x1 - at_96.x0), 2.0, 0.1) << slurp(widgets_file());
    EXPECT_EQ(stop(), 0);
}

// Tab hides the panels (the render fills the window) and shows them again; in a text field it is
// the field's.
TEST_F(Window, TabHidesAndShowsThePanels) {
    start();
    // Tab, then whether the viewport becomes `expected`.
    const auto tab_gives = [&](const PixelRect& expected) {
        xdotool("key --delay 10 Tab");
        return wait_until([&] { return viewport() == expected; }, 10s);
    };
    EXPECT_TRUE(tab_gives({0, 0, 1280, 720})) << slurp(widgets_file());
    EXPECT_TRUE(tab_gives({280, 0, 700, 720})) << slurp(widgets_file());
    click("file.open-path");
    xdotool("key --delay 10 Tab");
    std::this_thread::sleep_for(300ms);
    EXPECT_EQ(viewport(), (PixelRect{280, 0, 700, 720}));
    EXPECT_EQ(stop(), 0);
}

// Another program rewrites the scene file: the window shows the error banner and then the fixed
// scene by itself, with no input, and sleeps once it has converged.
TEST_F(Window, ReloadReachesTheScreenWithoutInputAndIdleCostsLittle) {
    start(1280, 720, {"--frame-log", (dir_ / "frames.csv").string()});
    const Image good = viewport_image();
    auto banner_red = [&] {
        const Image v = viewport_image();
        int red = 0;
        for (int y = v.height - 80; y < v.height; ++y) {
            for (int x = 0; x < v.width; ++x) {
                const std::uint8_t* p = v.pixel(x, y);
                red += p[0] > 110 && p[1] < 60 && p[2] < 60;
            }
        }
        return red;
    };
    write_by_rename(scene_, std::string(kScene) + "sp 2,0,0 x 50,200,50\n");
    EXPECT_TRUE(wait_for_output(":6:10: sphere diameter")) << out();
    EXPECT_GT(banner_red(), 5000);
    write_by_rename(scene_, kScene);
    EXPECT_TRUE(wait_for_output("the file loads again")) << out();
    EXPECT_EQ(banner_red(), 0);
    EXPECT_TRUE(viewport_image() == good);

    // Converged and no input: the window sleeps (it polls the file's stamp every 150 ms and draws
    // nothing). Under 10% of a core: 0.3 s of CPU in 3 s.
    auto cpu_seconds = [&] {
        std::istringstream stat(slurp("/proc/" + std::to_string(pid_) + "/stat"));
        std::string field;
        double ticks = 0;
        for (int i = 1; stat >> field && i <= 15; ++i) {
            if (i == 14 || i == 15) ticks += std::stod(field);  // utime, stime
        }
        return ticks / double(sysconf(_SC_CLK_TCK));
    };
    const double start_cpu = cpu_seconds();
    std::this_thread::sleep_for(3s);
    EXPECT_LT(cpu_seconds() - start_cpu, 0.3);
    EXPECT_EQ(stop(), 0);
}

// An unsaved edit of the sphere, then another program changes the plane: both are in the window
// (the title keeps its '*') and both reach the saved file.
TEST_F(Window, AnOutsideChangeToAnotherElementMergesWithUnsavedEdits) {
    start();
    click("list.sphere.0");
    type_into("sphere.0.diameter", "3");
    ASSERT_TRUE(wait_for_unsaved_mark()) << title();
    write_by_rename(scene_, replaced(kScene, "pl 0,0,0 0,1,0 90,90,90", "pl 0,-1,0 0,1,0 20,90,200"));
    ASSERT_TRUE(wait_for_output("merged the file's change with your unsaved edits")) << out();
    EXPECT_TRUE(title().ends_with(" *")) << title();
    EXPECT_FALSE(has_widget("conflict.0.theirs"));
    ASSERT_TRUE(key_says("ctrl+s", "saved " + scene_)) << out();
    const Scene saved = parse_scene_file(scene_).scene;
    EXPECT_EQ(saved.spheres[0].diameter, 3.0);
    EXPECT_EQ(saved.planes[0].point, Vec3(0, -1, 0));
    EXPECT_EQ(saved.planes[0].color, (Color8{20, 90, 200}));
    EXPECT_EQ(stop(), 0);
}

// The same element changed in the window and in the file: ours stays (also through a save), the
// bar names it, and "use theirs" takes the file's value.
TEST_F(Window, AConflictingChangeShowsTheBarAndKeepsOurs) {
    start();
    click("list.sphere.0");
    type_into("sphere.0.diameter", "3");
    ASSERT_TRUE(wait_for_unsaved_mark()) << title();
    write_by_rename(scene_, replaced(kScene, "sp 0,1,0 2 200,40,40", "sp 0,1,0 5 200,40,40"));
    ASSERT_TRUE(wait_for_output("1 element keeps your version")) << out();
    ASSERT_TRUE(wait_until([&] { return has_widget("conflict.0.theirs"); }, 10s)) << slurp(widgets_file());
    EXPECT_TRUE(title().ends_with(" *")) << title();
    ASSERT_TRUE(key_says("ctrl+s", "saved " + scene_)) << out();
    EXPECT_EQ(parse_scene_file(scene_).scene.spheres[0].diameter, 3.0);  // ours
    EXPECT_TRUE(has_widget("conflict.0.mine"));                          // saving is no answer: the bar stays
    park();
    click("conflict.0.theirs");
    ASSERT_TRUE(wait_until([&] { return !has_widget("conflict.0.theirs"); }, 10s));
    ASSERT_TRUE(wait_for_unsaved_mark()) << title();
    xdotool("key --delay 10 ctrl+s");
    ASSERT_TRUE(wait_until([&] { return parse_scene_file(scene_).scene.spheres[0].diameter == 5.0; }, 10s));
    EXPECT_EQ(stop(), 0);
}

// A scene that does not load opens the window anyway: an empty view, the banner saying why, the
// Open field and recent files ready; the file is watched and loads once it is there.
TEST_F(Window, AMissingSceneOpensTheWindowAndLoadsOnceItAppears) {
    scene_ = (dir_ / "missing.rt").string();
    start(1280, 720, {"--frame-log", (dir_ / "frames.csv").string()});
    EXPECT_TRUE(wait_for_output("cannot load " + scene_ + ": does not exist")) << out();
    EXPECT_EQ(title(), "rt-preview - missing.rt");
    EXPECT_TRUE(has_widget("file.open-path"));
    EXPECT_TRUE(has_widget("file.save-as-path"));
    const Image empty = viewport_image();
    int red = 0, lit = 0;
    for (int y = 0; y < empty.height; ++y) {
        for (int x = 0; x < empty.width; ++x) {
            const std::uint8_t* p = empty.pixel(x, y);
            red += p[0] > 110 && p[1] < 60 && p[2] < 60;
            lit += y < empty.height / 2 && (p[0] | p[1] | p[2]) != 0;
        }
    }
    EXPECT_GT(red, 5000);  // the banner
    EXPECT_EQ(lit, 0);     // nothing to see above it
    std::ofstream(scene_) << kScene;
    ASSERT_TRUE(wait_for_output("loaded " + scene_)) << out();
    EXPECT_EQ(title(), "rt-preview - missing.rt");  // clean
    const Image loaded = viewport_image();
    int sphere = 0;
    for (int y = 0; y < loaded.height; ++y)
        for (int x = 0; x < loaded.width; ++x)
            sphere += loaded.pixel(x, y)[0] > 110 && loaded.pixel(x, y)[1] < 60;
    EXPECT_GT(sphere, 1000);  // the red sphere, and no banner hides it
    EXPECT_EQ(stop(), 0);

    // A directory and an empty file say so; a bad option is still a usage error (exit 2).
    fs::create_directories(dir_ / "adir.rt");
    scene_ = (dir_ / "adir.rt").string();
    start();
    EXPECT_TRUE(wait_for_output(scene_ + ": is a directory, not a scene file")) << out();
    EXPECT_EQ(stop(), 0);
    scene_ = (dir_ / "empty.rt").string();
    std::ofstream(scene_) << "";
    start();
    EXPECT_TRUE(wait_for_output(scene_ + ": is empty")) << out();
    EXPECT_EQ(stop(), 0);
    const test::ChildRun bad =
        test::run({RT_PREVIEW_EXE, scene_, "--width", "0"}, dir_, {{{"DISPLAY", display()}}, {}}, 20s);
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
}

// Save as into another folder rewrites the relative bump map path: the copy renders from `/`.
TEST_F(Window, SaveAsIntoAnotherFolderLoadsFromAnyWorkingDirectory) {
    fs::create_directories(dir_ / "a" / "maps");
    fs::copy_file(test::source_dir() / "scenes" / "textures" / "bump_stone_noise.xpm",
                  dir_ / "a" / "maps" / "stone.xpm");
    scene_ = (dir_ / "a" / "scene.rt").string();
    std::ofstream(scene_) << replaced(kScene, "200,40,40", "200,40,40 bump:maps/stone.xpm");
    start();
    fs::create_directories(dir_ / "b");
    const std::string copy = (dir_ / "b" / "copy.rt").string();
    click("file.save-as-path");
    xdotool("key --delay 10 ctrl+a");
    xdotool("type --delay 10 '" + copy + "'");
    ASSERT_TRUE(key_says("Return", "saved " + copy)) << out();
    EXPECT_NE(slurp(copy).find("bump:../a/maps/stone.xpm"), std::string::npos) << slurp(copy);
    const std::string check = shell("cd / && '" RT_RENDER_EXE "' '" + copy + "' --check; echo status=$?");
    EXPECT_NE(check.find("status=0"), std::string::npos) << check;
    EXPECT_EQ(stop(), 0);
}

// The process's resident memory in kB (VmRSS).
long resident_kb(pid_t pid) {
    std::istringstream status(slurp("/proc/" + std::to_string(pid) + "/status"));
    for (std::string line; std::getline(status, line);) {
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    }
    return -1;
}

// A million spheres (the 43 MB file rt-bench times): 30 edits of one sphere's field, each its own
// undo step, leave the memory within 5% of what the first image took (a step holds one sphere,
// not the 100 MB state), and the doctor lists a few lines, not one per sphere.
TEST_F(Window, EditsOfAMillionSpheresCostWhatTheyChange) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP()
        << "under AddressSanitizer the resident memory is its shadow and quarantine (freed blocks are "
           "held back), not the editor's: the release build measures it";
#endif
    scene_ = (dir_ / "million.rt").string();
    std::ofstream(scene_) << write_scene(
        rtbench::round_sphere_field(rtbench::make_sphere_field(1000000, 1, 1)));
    start(1280, 720, {"--frame-log", (dir_ / "frames.csv").string()});
    // The first image, and the doctor's findings (its own thread, once the document holds still).
    ASSERT_TRUE(wait_for_output("doctor: ", 60s)) << out();
    ASSERT_TRUE(wait_until([&] { return converged(); }, 60s));
    const long first = resident_kb(pid_);
    // Each kind of warning: at most three examples and one line counting them all.
    int lines = 0;
    for (const auto& [name, rect] : widgets()) lines += name.rfind("warning.", 0) == 0;
    EXPECT_GE(lines, 1);
    EXPECT_LE(lines, 8);
    EXPECT_NE(out().find(" items\n"), std::string::npos) << out();

    click("list.sphere.0");
    ASSERT_TRUE(wait_until([&] { return has_widget("sphere.0.centre.x"); }, 10s));
    auto doctor_runs = [&] { return test::count_of(out(), "doctor: "); };
    const std::size_t doctors = doctor_runs();
    // Each edit typed as a person does (Ctrl+click, select all, type, Return), 30 undo steps.
    const auto [x, y] = test::centre_of(widgets().at("sphere.0.centre.x"));
    const std::string at = std::to_string(x) + " " + std::to_string(y);
    for (int k = 1; k <= 30; ++k) {
        xdotool("mousemove " + at + " keydown ctrl click 1 keyup ctrl sleep 0.05 key ctrl+a type '" +
                std::to_string(k) + ".5'");
        xdotool("key Return sleep 0.05");
    }
    ASSERT_TRUE(wait_for_unsaved_mark()) << title();
    // Settled: the doctor has run on the edited scene and holds still, and the image has converged.
    ASSERT_TRUE(wait_until([&] { return doctor_runs() > doctors; }, 60s)) << out();
    for (std::size_t runs = 0; runs != doctor_runs();) {
        runs = doctor_runs();
        std::this_thread::sleep_for(3s);
    }
    ASSERT_TRUE(wait_until([&] { return converged(); }, 60s));
    // On a loaded machine work still in flight (a refit, the doctor's last pages) may hold memory
    // for a while: what counts is where it settles, which steps that kept whole states never reach.
    long after = 0;
    wait_until([&] { return (after = resident_kb(pid_)) <= 1.05 * double(first); }, 30s);
    std::cerr << "[ info ] resident after the first image " << first / 1024 << " MiB, after 30 edits "
              << after / 1024 << " MiB\n";
    EXPECT_LE(double(after), 1.05 * double(first)) << first << " kB, then " << after << " kB";
    ASSERT_TRUE(key_says("ctrl+s", "saved " + scene_, 30s)) << out();
    EXPECT_EQ(parse_scene_file(scene_).scene.spheres[0].center.x, 30.5);
    EXPECT_EQ(stop(), 0);
}

// Refinement to the error target with no input: on stress_200_objects (five lights share 16
// samples: speckled walls), the window keeps refining once its samples have landed until every
// pixel is under the target, says so, and then shows rt-render --error-target 0.5's image. Then
// the pixel inspector: I shows its tooltip at the pointer and hides it again; held Alt shows it.
TEST_F(Window, RefinesToTheErrorTargetWithoutInputAndInspectsAPixel) {
    const fs::path seed = test::seed_dir();
    fs::copy(seed / "textures", dir_ / "textures", fs::copy_options::recursive);
    scene_ = (dir_ / "stress.rt").string();
    fs::copy_file(seed / "valid" / "stress_200_objects.rt", scene_, fs::copy_options::overwrite_existing);
    start(800, 450, {"--frame-log", (dir_ / "frames.csv").string()});
    // Tab: the image fills the window, with no panel edge or light marker over it.
    xdotool("key --delay 10 Tab");
    ASSERT_TRUE(wait_until([&] { return viewport().x == 0; }, 10s));
    const std::size_t before = out().size();  // the lines of the job at the window's full size
    ASSERT_TRUE(wait_until(
        [&] { return out().find(": converged: est. error <= 0.5 levels", before) != std::string::npos; },
        300s))
        << out();
    const Image shown = viewport_image();
    const PixelRect v = viewport();
    const std::string png = (dir_ / "refined.png").string();
    const std::string render = "'" RT_RENDER_EXE "' '" + scene_ + "' -o '" + png + "' --width " +
                               std::to_string(v.width) + " --height " + std::to_string(v.height) +
                               " --error-target 0.5 --no-warnings";
    ASSERT_EQ(std::system(("cd '" + dir_.string() + "' && " + render).c_str()), 0) << render;
    EXPECT_EQ(compare_images(shown, read_png(png)).differing_pixels, 0);

    // The pointer over the image, then I: the tooltip beside it.
    auto differing_from_shown = [&] { return compare_images(viewport_image(), shown).differing_pixels; };
    xdotool("mousemove " + std::to_string(v.x + v.width / 3) + " " + std::to_string(v.y + v.height / 2));
    std::this_thread::sleep_for(300ms);
    EXPECT_EQ(differing_from_shown(), 0);
    xdotool("key --delay 10 i");
    EXPECT_TRUE(wait_until([&] { return differing_from_shown() > 2000; }, 10s));
    xdotool("key --delay 10 i");
    EXPECT_TRUE(wait_until([&] { return differing_from_shown() == 0; }, 10s));
    xdotool("keydown alt");
    EXPECT_TRUE(wait_until([&] { return differing_from_shown() > 2000; }, 10s));
    xdotool("keyup alt");
    EXPECT_TRUE(wait_until([&] { return differing_from_shown() == 0; }, 10s));
    EXPECT_EQ(stop(), 0);
}

}  // namespace
}  // namespace rt

#endif  // RT_PREVIEW_EXE

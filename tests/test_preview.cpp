// rt-preview end to end: a window under its own Xvfb, screenshotted after convergence and
// compared with rt-shot's image of the same settings; and the headless fallback without a display.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "gui_support.h"
#include "image/image.h"
#include "test_support.h"

#if defined(RT_PREVIEW_EXE) && defined(RT_SHOT_EXE)

namespace rt {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using test::ChildRun;
using test::display_name;
using test::Env;
using test::on_path;
using test::run;
using test::slurp;
using test::spawn;
using test::write_by_rename;
using test::Xvfb;

class Preview : public test::TempDirTest {
protected:
    // The layout, recent files and settings go to a private state folder; one llvmpipe thread
    // keeps the load predictable when tests run in parallel (llvmpipe's thread count changes no pixel).
    Env env() const {
        return Env{{{"XDG_STATE_HOME", (dir_ / "state").string()},
                    {"XDG_CONFIG_HOME", (dir_ / "config").string()},
                    {"LP_NUM_THREADS", "1"}},
                   {}};
    }
    // The environment of a window on `x`.
    Env window_env(const Xvfb& x) const {
        Env e = env();
        e.set.push_back({"DISPLAY", display_name(x.display())});
#if defined(__SANITIZE_ADDRESS__)
        // Mesa's GLX driver is unloaded at exit, so LeakSanitizer cannot name its allocations to
        // suppress them (tests/lsan.supp covers the loaded Mesa libraries); leaks are checked in
        // every other process of the suite.
        e.set.push_back({"ASAN_OPTIONS", "detect_leaks=0"});
#endif
        return e;
    }
    static std::string default_scene() {
        return (test::source_dir() / "scenes" / "default.rt").string();
    }
};

TEST_F(Preview, WindowScreenshotMatchesRtShot) {
    if (!on_path("Xvfb"))
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb): rt-preview's window is not tested";
    Xvfb x(dir_);
    ASSERT_GE(x.display(), 0) << "Xvfb did not start: " << slurp(dir_ / "xvfb.err");

    Env e = window_env(x);
    const std::string window_png = (dir_ / "window.png").string(), shot_png = (dir_ / "shot.png").string();
    const ChildRun preview = run({RT_PREVIEW_EXE, default_scene(), "--width", "480", "--height", "300",
                                  "--screenshot-after-converge", window_png, "--quit-after-converge"},
                                 dir_, e, 60s);
    ASSERT_FALSE(preview.timed_out) << "rt-preview did not converge and quit within 60 s\n" << preview.err;
    ASSERT_EQ(preview.exit_code, 0) << preview.err;
    EXPECT_NE(preview.out.find("saved " + window_png), std::string::npos) << preview.out;
    EXPECT_TRUE(fs::exists(dir_ / "state" / "rtpreview" / "settings.txt"));
    EXPECT_FALSE(fs::exists(dir_ / "imgui.ini"));  // never in the working directory

    const ChildRun shot = run({RT_SHOT_EXE, default_scene(), "-o", shot_png, "--width", "480", "--height",
                               "300", "--ui", "on", "--converge"},
                              dir_, env(), 60s);
    ASSERT_EQ(shot.exit_code, 0) << shot.err;

    // Metric: a pixel differs when one of its channels differs by more than 40 levels; at most
    // 1% of the pixels may differ. In practice the images are identical (the window's panel is
    // wall-clock free in this mode, and llvmpipe gives the same pixels in both contexts); the
    // margin covers a hover or focus highlight if the X pointer or focus ever lands on the panel.
    const Image window = read_png(window_png), headless = read_png(shot_png);
    ASSERT_EQ(window.width, 480);
    ASSERT_EQ(window.height, 300);
    ASSERT_EQ(headless.width, window.width);
    ASSERT_EQ(headless.height, window.height);
    long differing = 0;
    for (int y = 0; y < window.height; ++y) {
        for (int x0 = 0; x0 < window.width; ++x0) {
            const std::uint8_t* a = window.pixel(x0, y);
            const std::uint8_t* b = headless.pixel(x0, y);
            for (int c = 0; c < 3; ++c) {
                if (std::abs(int(a[c]) - int(b[c])) > 40) {
                    ++differing;
                    break;
                }
            }
        }
    }
    EXPECT_LE(differing, long(window.width) * window.height / 100)
        << "window vs rt-shot: " << differing << " pixels differ by more than 40";
}

// Hot reload in the real window: an editor's save (write to a temporary file, rename over)
// reloads the scene, and a broken file reports file:line:column and keeps running.
TEST_F(Preview, HotReloadInTheWindow) {
    if (!on_path("Xvfb"))
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb): rt-preview's window is not tested";
    Xvfb x(dir_);
    ASSERT_GE(x.display(), 0) << "Xvfb did not start: " << slurp(dir_ / "xvfb.err");
    const Env e = window_env(x);
    const std::string scene = (dir_ / "scene.rt").string();
    const std::string good =
        "A 0.2 255,255,255\nC 0,0,-6 0,0,1 60\nL 0,5,-5 0.7 255,255,255\nsp 0,0,0 2 200,50,50\n";
    std::ofstream(scene) << good;
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const pid_t pid = spawn({RT_PREVIEW_EXE, scene, "--width", "320", "--height", "200"}, dir_, e, out, err);
    auto wait_for = [&](const std::string& text, std::chrono::milliseconds limit) {
        const auto start = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - start < limit) {
            if (slurp(out).find(text) != std::string::npos)
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::this_thread::sleep_for(5ms);
        }
        return -1.0;
    };
    EXPECT_GE(wait_for("watching " + scene, 30s), 0.0) << slurp(err);

    write_by_rename(scene, good + "sp 2,0,0 1 50,200,50\n");
    const double reload_s = wait_for("reloaded " + scene, 5s);
    EXPECT_GE(reload_s, 0.0) << slurp(out) << slurp(err);
    EXPECT_LT(reload_s, 1.0);  // polled every 150 ms; the issue asks for half a second
    std::cerr << "reload seen " << reload_s * 1000 << " ms after the write\n";

    write_by_rename(scene, good + "sp 2,0,0 x 50,200,50\n");
    EXPECT_GE(wait_for("reload failed (the last good scene stays): " + scene + ":5:10: sphere diameter", 5s),
              0.0)
        << slurp(out);

    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(err);
}

TEST_F(Preview, WithoutADisplayRunsRtShot) {
    Env e = env();
    e.unset = {"DISPLAY", "WAYLAND_DISPLAY"};
    const ChildRun r =
        run({RT_PREVIEW_EXE, default_scene(), "--width", "160", "--height", "100", "--set", "samples=4"},
            dir_, e, 60s);
    ASSERT_FALSE(r.timed_out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("rt-preview: no display; rendering headless with rt-shot"), std::string::npos)
        << r.err;
    const Image image = read_png((dir_ / "rt-preview-default.png").string());
    EXPECT_EQ(image.width, 160);
    EXPECT_EQ(image.height, 100);

    const ChildRun shot = run({RT_SHOT_EXE, default_scene(), "-o", (dir_ / "shot.png").string(), "--width",
                               "160", "--height", "100", "--set", "samples=4"},
                              dir_, env(), 60s);
    ASSERT_EQ(shot.exit_code, 0) << shot.err;
    EXPECT_TRUE(image == read_png((dir_ / "shot.png").string()));
    EXPECT_FALSE(fs::exists(dir_ / "config"));  // rt-shot never touches the layout file
}

TEST_F(Preview, UsageErrors) {
    Env e = env();
    e.unset = {"DISPLAY", "WAYLAND_DISPLAY"};
    EXPECT_EQ(run({RT_PREVIEW_EXE, "--width", "0"}, dir_, e, 20s).exit_code, 2);
    EXPECT_EQ(run({RT_PREVIEW_EXE, default_scene(), "--set", "samples=0"}, dir_, e, 20s).exit_code, 2);
    EXPECT_EQ(run({RT_PREVIEW_EXE, "--frobnicate"}, dir_, e, 20s).exit_code, 2);
    const ChildRun missing = run({RT_PREVIEW_EXE, (dir_ / "missing.rt").string()}, dir_, e, 20s);
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_EQ(missing.err.rfind("Error\n", 0), 0u) << missing.err;
}

}  // namespace
}  // namespace rt

#endif  // RT_PREVIEW_EXE && RT_SHOT_EXE

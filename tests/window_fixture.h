// The fixture of the window tests (test_window*.cpp): rt-preview's real window under a private
// Xvfb, driven by xdotool, with the helpers a script needs (where the widgets are, clicks, typing
// into fields, screenshots, waiting for the render to converge). Shared by name across the test
// files, so every window test is in the suite "Window".
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <utility>

#include "gui_support.h"
#include "image/image.h"
#include "render/camera.h"
#include "render/pick.h"
#include "scene/parser.h"
#include "ui/layout.h"
#include "ui/widget_rects.h"

#if defined(RT_PREVIEW_EXE)

namespace rt::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

inline const char* const kScene =
    "A 0.2 255,255,255\n"
    "C 0,1,-10 0,0,1 60\n"
    "L -5,8,-5 0.7 255,255,255\n"
    "sp 0,1,0 2 200,40,40\n"
    "pl 0,0,0 0,1,0 90,90,90\n";

// How often `what` occurs in `text`.
inline std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// The centre of a widget's rect, in whole window pixels.
inline std::pair<int, int> centre_of(const UiRect& r) {
    return {int((r.x0 + r.x1) / 2), int((r.y0 + r.y1) / 2)};
}

// `text` with the first `from` replaced by `to`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
}

class Window : public TempDirTest {
protected:
    void SetUp() override {
        TempDirTest::SetUp();
        for (const char* tool : {"Xvfb", "xdotool", "import"}) {
            if (!on_path(tool))
                GTEST_SKIP() << tool << " is not installed (apt-get install xvfb xdotool imagemagick)";
        }
        x_ = std::make_unique<Xvfb>(dir_);
        ASSERT_GE(x_->display(), 0) << "Xvfb did not start: " << slurp(dir_ / "xvfb.err");
        scene_ = (dir_ / "scene.rt").string();
        std::ofstream(scene_) << kScene;
    }
    void TearDown() override {
        if (pid_ > 0) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
        x_.reset();
        TempDirTest::TearDown();
    }

    std::string display() const { return display_name(x_->display()); }

    // Starts rt-preview on the scene; returns once it has drawn its panels.
    void start(int width = 1280, int height = 720, std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {RT_PREVIEW_EXE, scene_,
                                         "--width",      std::to_string(width),
                                         "--height",     std::to_string(height),
                                         "--widgets",    widgets_file().string()};
        args.insert(args.end(), extra.begin(), extra.end());
        Env env{
            {{"DISPLAY", display()}, {"XDG_STATE_HOME", (dir_ / "state").string()}, {"LP_NUM_THREADS", "1"}},
            {}};
#if defined(__SANITIZE_ADDRESS__)
        env.set.push_back({"ASAN_OPTIONS", "detect_leaks=0"});  // Mesa's GLX driver, see test_preview.cpp
#endif
        // A widget list left by an earlier start() would make the wait below return before this
        // window is up (and a SIGTERM before its handler is installed ends it with status 143).
        fs::remove(widgets_file());
        saves_ = 0;
        pid_ = spawn(args, dir_, env, dir_ / "stdout.txt", dir_ / "stderr.txt");
        ASSERT_TRUE(wait_until([&] { return !widgets().empty(); }, 30s)) << slurp(dir_ / "stderr.txt");
        window_ = xdotool("search --sync --name '^rt-preview'");
        window_.erase(window_.find_last_not_of("\n") + 1);
        ASSERT_FALSE(window_.empty());
        park();
    }
    // Ends the window with SIGTERM (as Ctrl-C does) and returns its exit status.
    int stop() {
        kill(pid_, SIGTERM);
        return wait_exit(10s);
    }
    // The exit status; -1 when it did not exit in time, 128 + N when signal N ended it.
    int wait_exit(std::chrono::seconds limit) {
        const auto deadline = std::chrono::steady_clock::now() + limit;
        int status = 0;
        while (waitpid(pid_, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() > deadline) return -1;
            std::this_thread::sleep_for(20ms);
        }
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    bool running() const {
        return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0;
    }

    std::string xdotool(const std::string& args) const {
        return shell("DISPLAY=" + display() + " xdotool " + args);
    }
    std::string shell(const std::string& command) const {
        const fs::path out = dir_ / "shell.txt";
        std::system((command + " >'" + out.string() + "' 2>&1").c_str());
        return slurp(out);
    }
    fs::path widgets_file() const {
        return dir_ / "widgets.txt";
    }
    std::string out() const {
        return slurp(dir_ / "stdout.txt");
    }
    std::string title() const {
        std::string t = xdotool("getwindowname " + window_);
        t.erase(t.find_last_not_of("\n") + 1);
        return t;
    }
    // Waits for the title's " *" (unsaved edits); false when it does not come in 10 s.
    bool wait_for_unsaved_mark() const {
        return wait_until([&] { return title().ends_with(" *"); }, 10s);
    }

    // The widgets and viewport of the window's last frame.
    std::map<std::string, UiRect> widgets(PixelRect* viewport = nullptr) const {
        std::map<std::string, UiRect> rects;
        std::istringstream in(slurp(widgets_file()));
        for (std::string name; in >> name;) {
            if (name == "viewport") {
                PixelRect v;
                in >> v.x >> v.y >> v.width >> v.height;
                if (viewport) *viewport = v;
                continue;
            }
            UiRect r;
            in >> r.x0 >> r.y0 >> r.x1 >> r.y1;
            rects[name] = r;
        }
        return rects;
    }
    bool has_widget(const std::string& name) const {
        return widgets().count(name) > 0;
    }
    PixelRect viewport() const {
        PixelRect v;
        widgets(&v);
        return v;
    }
    // Moves the pointer onto a widget's centre (once the window shows it where it stays: a popup
    // sizes itself in its first frames) and clicks.
    void click(const std::string& name, const std::string& modifiers = "") {
        UiRect r;
        auto settled = [&] {
            const auto w = widgets();
            if (!w.count(name)) return false;
            const UiRect now = w.at(name);
            const bool same = now.x0 == r.x0 && now.y0 == r.y0 && now.x1 == r.x1;
            r = now;
            std::this_thread::sleep_for(100ms);
            return same;
        };
        ASSERT_TRUE(wait_until(settled, 10s)) << "no widget " << name;
        const auto [x, y] = centre_of(r);
        xdotool("mousemove " + std::to_string(x) + " " + std::to_string(y));
        std::this_thread::sleep_for(100ms);  // ImGui needs a frame with the item hovered
        if (modifiers.empty()) {
            xdotool("click 1");
        } else {
            xdotool("keydown " + modifiers + " click 1 keyup " + modifiers);
        }
        std::this_thread::sleep_for(100ms);
    }
    // Types a value into a field as a person does: Ctrl+click, select all, type, Return, with
    // taps of 10 ms.
    void type_into(const std::string& name, const std::string& text) {
        click(name, "ctrl");
        xdotool("key --delay 10 ctrl+a");
        xdotool("type --delay 10 '" + text + "'");
        xdotool("key --delay 10 Return");
        std::this_thread::sleep_for(100ms);
    }
    // A left-button drag as a hand makes it: press, `steps` moves of 20 ms to (x1, y1), release;
    // `during` (xdotool commands, e.g. "key x") is sent after the first move.
    void drag(int x0, int y0, int x1, int y1, int steps = 10, const std::string& during = "") {
        std::string script = "mousemove " + std::to_string(x0) + " " + std::to_string(y0) +
                             " sleep 0.15 mousedown 1 sleep 0.1";
        for (int i = 1; i <= steps; ++i) {
            script += " mousemove " + std::to_string(x0 + (x1 - x0) * i / steps) + " " +
                      std::to_string(y0 + (y1 - y0) * i / steps) + " sleep 0.02";
            if (i == 1 && !during.empty()) script += " " + during + " sleep 0.05";
        }
        xdotool(script + " sleep 0.1 mouseup 1");
        std::this_thread::sleep_for(100ms);
    }
    // Clicks the list entry `name` ("list.sphere.0"), parks the pointer and lets the window draw
    // the selection (its outline and gizmo).
    void select_entry(const std::string& name) {
        click(name);
        park();
        std::this_thread::sleep_for(300ms);
    }
    // Starts the window on kScene (at 1280x720, with `extra` arguments) and selects sphere 0; the
    // scene as it was.
    Scene start_with_sphere_selected(std::vector<std::string> extra = {}) {
        start(1280, 720, std::move(extra));
        select_entry("list.sphere.0");
        return parse_scene(kScene, "k.rt").scene;
    }
    // Ctrl+S (the pointer in the window, which has the keyboard), then the scene the file holds
    // once the window has said "saved" for this save (once more than for the earlier ones).
    Scene save_and_read() {
        xdotool("key --delay 10 ctrl+s");
        ++saves_;
        EXPECT_TRUE(wait_until([&] { return count_of(out(), "saved " + scene_) >= saves_; }, 10s)) << out();
        return parse_scene_file(scene_).scene;
    }
    // Puts `text` on the display's clipboard as another program does (xclip stays in the
    // background to serve it).
    void put_on_clipboard(const std::string& text) const {
        const std::string file = (dir_ / "clip.txt").string();
        std::ofstream(file, std::ios::binary) << text;
        shell("DISPLAY=" + display() + " xclip -selection clipboard -i '" + file + "'");
    }
    // What the display's clipboard holds.
    std::string clipboard() const {
        return shell("DISPLAY=" + display() + " timeout 10 xclip -selection clipboard -o");
    }
    // Where a world point is in the window, seen by `camera` in the viewport.
    glm::dvec2 on_screen(const Camera& camera, const Vec3& p) const {
        const PixelRect v = viewport();
        double x = 0, y = 0;
        EXPECT_TRUE(project_point(make_camera_basis(camera, v.width, v.height), p, x, y));
        return {v.x + x, v.y + y};
    }
    void park() {
        xdotool("mousemove 1279 799");
    }  // below the window: nothing hovered

    Image screenshot() const {
        const std::string png = (dir_ / "screen.png").string();
        shell("DISPLAY=" + display() + " import -window " + window_ + " '" + png + "'");
        return read_png(png);
    }
    // The viewport's pixels once the render has converged ("(converged)" in the panel).
    Image viewport_image() {
        wait_until([&] { return converged(); }, 20s);
        const PixelRect v = viewport();
        const Image s = screenshot();
        Image out(v.width, v.height);
        for (int y = 0; y < v.height && v.y + y < s.height; ++y)
            std::copy_n(s.pixel(v.x, v.y + y), 3 * std::size_t(std::min(v.width, s.width - v.x)),
                        out.pixel(0, y));
        return out;
    }
    // The render has converged: the window (started with --frame-log) drew no frame for half a
    // second, which it does only once converged and without input.
    bool converged() const {
        const std::string log = slurp(dir_ / "frames.csv");
        std::this_thread::sleep_for(500ms);
        return slurp(dir_ / "frames.csv") == log;
    }

    bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds limit) const {
        const auto deadline = std::chrono::steady_clock::now() + limit;
        while (std::chrono::steady_clock::now() < deadline) {
            if (done()) return true;
            std::this_thread::sleep_for(20ms);
        }
        return done();
    }
    bool wait_for_output(const std::string& text, std::chrono::milliseconds limit = 10s) const {
        return wait_until([&] { return out().find(text) != std::string::npos; }, limit);
    }
    // Taps `keys` (xdotool's names, "ctrl+v"), then waits for the window to print `text`.
    bool key_says(const std::string& keys, const std::string& text,
                  std::chrono::milliseconds limit = 10s) const {
        xdotool("key --delay 10 " + keys);
        return wait_for_output(text, limit);
    }

    std::unique_ptr<Xvfb> x_;
    std::string scene_, window_;
    pid_t pid_ = -1;
    std::size_t saves_ = 0;  // save_and_read()s since start()
};

}  // namespace rt::test

#endif  // RT_PREVIEW_EXE

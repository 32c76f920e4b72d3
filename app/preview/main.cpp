// rt-preview: the scene in a GLFW window; the CPU image refines while the Controls panel
// retunes lighting and shadows and the mouse and keys move the camera. Redraws only when the
// image, the UI or the input changed, at most 60 times a second, so an idle window leaves both
// cores to the renderer. Without a display it runs rt-shot instead.
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

#include "lighting/lit_scene.h"
#include "present/imgui_renderer.h"
#include "present/letterbox.h"
#include "present/presenter.h"
#include "present/shader_dir.h"
#include "present/ui_style.h"
#include "preview/config.h"
#include "preview/editor.h"
#include "preview/navigation.h"
#include "preview/options.h"
#include "preview/screenshot.h"
#include "preview/window.h"
#include "render/progressive.h"
#include "scene/parser.h"
#include "ui/controls.h"
#include "ui/settings_edit.h"

extern char** environ;

namespace rt {
namespace {

constexpr double kFrameSeconds = 1.0 / 60.0;  // the frame-rate cap
constexpr double kSettleSeconds = 0.15;       // no input for this long: refine at full quality
constexpr double kMessageSeconds = 4.0;
constexpr double kPollSeconds = 0.15;  // how often the scene file is checked for changes
constexpr double kClickPixels = 3.0;   // a press that moves less than this is a click (pick)

// Ctrl-C or a kill ends the loop like closing the window, so ImGui still saves the layout.
volatile std::sig_atomic_t g_stop = 0;
void request_stop(int) {
    g_stop = 1;
}

// Owns the ImGui context, its GLFW backend and its renderer for the lifetime of the window.
struct ImGuiSession {
    ImGuiSession(GLFWwindow* window, const GlApi& gl, const std::string& layout_file) : ini(layout_file) {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = ini.empty() ? nullptr : ini.c_str();  // the user's config folder, never the cwd
        io.LogFilename = nullptr;
        setup_ui_style(1.0f);
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        try {
            renderer = std::make_unique<ImGuiRenderer>(gl);
        } catch (...) {
            ImGui_ImplGlfw_Shutdown();
            ImGui::DestroyContext();
            throw;
        }
    }
    ~ImGuiSession() {
        renderer.reset();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    std::string ini;  // io.IniFilename points into it
    std::unique_ptr<ImGuiRenderer> renderer;
};

class Preview {
public:
    Preview(const PreviewOptions& options, Window& window, SceneDocument doc, const RenderSettings& settings)
        : options_(options),
          window_(window),
          editor_(std::move(doc), recent_files_path()),
          nav_(editor_.doc().state.scene.camera, pivot_distance(editor_.doc().state.scene)),
          imgui_(window.handle(), window.gl(), prepare_layout_file()),
          presenter_(window.gl(), find_shader_dir(options.shader_dir)),
          renderer_(settings.threads) {
        ui_.settings = settings;
        // The smoke test compares the capture with rt-shot's: the same wall-clock-free panel.
        capture_ = !options.screenshot_after_converge.empty();
        ui_.deterministic = capture_;
        ui_.frame_ms.assign(kFrameHistory, capture_ ? float(kFrameSeconds * 1000.0) : 0.0f);
        info_.threads = renderer_.threads();
        int w = 0, h = 0;
        window_.framebuffer_size(w, h);
        if (w > 0 && h > 0) {
            ui_.settings.width = w;
            ui_.settings.height = h;
        }
        restart(RenderMode::progressive);
        update_title();
    }

    int run() {
        double last_draw = -1.0;
        double last_poll = 0.0;
        while (!g_stop && !quit_) {
            if (glfwWindowShouldClose(window_.handle())) {
                // Unsaved changes: stay open until the question is answered.
                if (capture_ || editor_.request_close()) break;
                glfwSetWindowShouldClose(window_.handle(), GLFW_FALSE);
                ui_frames_ = std::max(ui_frames_, 2);
            }
            const bool want_draw = ui_frames_ > 0 || image_changed_ || capture_due();
            const double now = glfwGetTime();
            const double wait = want_draw ? std::max(0.0, last_draw + kFrameSeconds - now) : kFrameSeconds;
            if (wait > 0.0) {
                glfwWaitEventsTimeout(wait);
            } else {
                glfwPollEvents();
            }
            const double t = glfwGetTime();
            handle_input(window_.take_events(), t);
            if (t >= last_poll + kPollSeconds) {
                last_poll = t;
                apply(editor_.poll_file(), t);
            }
            image_changed_ |= renderer_.fetch_display(frame_);
            if (!message_.empty() && t >= message_until_) {
                message_.clear();
                ui_frames_ = std::max(ui_frames_, 1);
            }
            if ((ui_frames_ > 0 || image_changed_ || capture_due()) && t >= last_draw + kFrameSeconds) {
                last_draw = t;
                if (draw_frame() && options_.quit_after_converge) return 0;
            }
        }
        return 0;
    }

private:
    void restart(RenderMode mode) {
        renderer_.restart(editor_.doc().lit, nav_.camera(), ui_.settings, mode);
        interactive_ = mode == RenderMode::interactive;
        converged_frames_ = 0;
    }

    bool capture_due() const { return capture_ && !captured_ && renderer_.progress().converged; }

    void handle_input(const InputEvents& ev, double now) {
        if (ev.any) ui_frames_ = 2;          // ImGui needs a frame to see the event and one to settle
        const ImGuiIO& io = ImGui::GetIO();  // from the last frame, as ImGui's docs advise
        GLFWwindow* w = window_.handle();
        bool moved = false;

        if (ev.resized) {
            int fw = 0, fh = 0;
            window_.framebuffer_size(fw, fh);
            if (fw > 0 && fh > 0 && (fw != ui_.settings.width || fh != ui_.settings.height)) {
                ui_.settings.width = fw;
                ui_.settings.height = fh;
                moved = true;
            }
        }

        // Presses and the wheel wait for the next ImGui frame to say whether they are over a
        // window (take_mouse_events): WantCaptureMouse from the last frame is stale when the
        // pointer moved onto the panel in the same batch of events.
        pending_buttons_.insert(pending_buttons_.end(), ev.buttons.begin(), ev.buttons.end());
        pending_scroll_ += ev.scroll;
        if (drag_button_ >= 0) {
            double x = 0, y = 0;
            glfwGetCursorPos(w, &x, &y);
            const double dx = x - drag_x_, dy = y - drag_y_;
            // A left press is a click (pick) until it moves a few pixels; only then does it orbit.
            if (!dragging_ && std::hypot(x - press_x_, y - press_y_) >= kClickPixels) dragging_ = true;
            if (dragging_ && (dx != 0.0 || dy != 0.0)) {
                if (drag_button_ == GLFW_MOUSE_BUTTON_LEFT) {
                    nav_.orbit(dx, dy);
                } else {
                    nav_.pan(dx, dy, ui_.settings.width);
                }
                moved = true;
            }
            if (dragging_) {
                drag_x_ = x;
                drag_y_ = y;
            }
            if (glfwGetMouseButton(w, drag_button_) == GLFW_RELEASE) {
                if (!dragging_ && drag_button_ == GLFW_MOUSE_BUTTON_LEFT) pick_at(press_x_, press_y_);
                drag_button_ = -1;
            }
        }

        for (const std::string& path : ev.drops) {
            if (std::filesystem::path(path).extension() == ".rt") {
                apply(editor_.open(path), now);
                break;
            }
            message("not a scene file (.rt): " + path);
        }
        // Shortcuts with Ctrl (and Delete, Escape) go to the editor unless ImGui takes text.
        for (std::size_t i = 0; i < ev.presses.size(); ++i) {
            const int key = ev.presses[i], mods = ev.press_mods[i];
            if ((mods & GLFW_MOD_CONTROL) && key == GLFW_KEY_Q) glfwSetWindowShouldClose(w, GLFW_TRUE);
            if ((mods & GLFW_MOD_CONTROL) || key == GLFW_KEY_DELETE || key == GLFW_KEY_ESCAPE)
                apply(editor_.key(key, mods, io.WantTextInput), now);
        }

        bool flying = false;
        if (!io.WantCaptureKeyboard && !ctrl_held()) {
            for (const int key : ev.presses) {
                if (key == GLFW_KEY_R) {
                    nav_.reset();
                    moved = true;
                } else if (key == GLFW_KEY_P) {
                    screenshot_requested_ = true;
                }
            }
            auto axis = [&](int plus, int minus) {
                return double(glfwGetKey(w, plus) == GLFW_PRESS) - double(glfwGetKey(w, minus) == GLFW_PRESS);
            };
            const double right = axis(GLFW_KEY_D, GLFW_KEY_A), up = axis(GLFW_KEY_E, GLFW_KEY_Q);
            const double forward = axis(GLFW_KEY_W, GLFW_KEY_S);
            if (right != 0.0 || up != 0.0 || forward != 0.0) {
                // Clamped so a stalled loop does not jump the camera across the scene.
                const double step = nav_.fly_speed() * std::min(now - last_input_check_, 0.05);
                nav_.fly(right * step, up * step, forward * step);
                flying = true;
                moved = true;
            }
        }
        last_input_check_ = now;
        settle(moved || moved_by_mouse_, flying, now);
        moved_by_mouse_ = false;
        if (screenshot_requested_) save_displayed();
    }

    // Called right after ImGui::NewFrame(), when WantCaptureMouse describes the current pointer:
    // a drag or wheel belongs to the camera only if it is not over an ImGui window.
    void take_mouse_events() {
        const bool imgui = ImGui::GetIO().WantCaptureMouse;
        for (const int b : pending_buttons_) {
            if (drag_button_ < 0 && !imgui &&
                (b == GLFW_MOUSE_BUTTON_LEFT || b == GLFW_MOUSE_BUTTON_RIGHT ||
                 b == GLFW_MOUSE_BUTTON_MIDDLE)) {
                drag_button_ = b;
                glfwGetCursorPos(window_.handle(), &drag_x_, &drag_y_);
                press_x_ = drag_x_;
                press_y_ = drag_y_;
                // Only the left button picks; the others pan at once.
                dragging_ = b != GLFW_MOUSE_BUTTON_LEFT;
            }
        }
        pending_buttons_.clear();
        if (pending_scroll_ != 0.0 && !imgui) {
            nav_.dolly(pending_scroll_);
            moved_by_mouse_ = true;
        }
        pending_scroll_ = 0.0;
    }

    // Interactive passes while the camera moves; full quality once input has stopped.
    void settle(bool moved, bool flying, double now) {
        if (moved) {
            last_input_ = now;
            restart(RenderMode::interactive);
            ui_frames_ = std::max(ui_frames_, 1);
        } else if (interactive_ && drag_button_ < 0 && !flying && now - last_input_ >= kSettleSeconds) {
            restart(RenderMode::progressive);
        }
    }

    void save_displayed() {
        screenshot_requested_ = false;
        try {
            const std::string path = save_screenshot(renderer_, frame_, options_.scene_path);
            message_ = "saved " + path;
        } catch (const std::exception& e) {
            message_ = std::string("screenshot failed: ") + e.what();
        }
        message(message_);
    }

    void message(const std::string& text) {
        message_ = text;
        std::printf("%s\n", message_.c_str());
        message_until_ = glfwGetTime() + kMessageSeconds;
        ui_frames_ = std::max(ui_frames_, 1);
    }

    bool ctrl_held() const {
        GLFWwindow* w = window_.handle();
        return glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
               glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    }

    // Where the image is in ImGui's (window) coordinates, top-left origin.
    ImagePlacement placement() const {
        int fw = 0, fh = 0, ww = 0, wh = 0;
        window_.framebuffer_size(fw, fh);
        glfwGetWindowSize(window_.handle(), &ww, &wh);
        const int iw = ui_.settings.width, ih = ui_.settings.height;
        if (fw <= 0 || fh <= 0 || ww <= 0 || wh <= 0 || iw <= 0 || ih <= 0) return {};
        const ViewRect r = letterbox(iw, ih, fw, fh);
        const double to_window = double(ww) / double(fw);
        return ImagePlacement{float(r.x * to_window), float((fh - r.y - r.height) * to_window),
                              float(double(r.width) / iw * to_window), iw, ih};
    }

    void pick_at(double wx, double wy) {
        const ImagePlacement p = placement();
        if (p.width <= 0 || p.scale <= 0) return;
        const int x = int(std::floor((wx - p.x) / p.scale)), y = int(std::floor((wy - p.y) / p.scale));
        const auto start = std::chrono::steady_clock::now();
        editor_.pick_at(nav_.camera(), p.width, p.height, x, y);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::printf(
            "pick %d,%d: %s (%.3f ms)\n", x, y,
            editor_.selected().kind == ItemKind::none ? "nothing" : item_label(editor_.selected()).c_str(),
            ms);
        ui_frames_ = std::max(ui_frames_, 2);
    }

    // Acts on what an editor call reported: a changed scene restarts the render in interaction
    // mode (it refines once input has stopped, as camera moves do); a camera change moves the view.
    void apply(const EditorOutcome& out, double now) {
        update_title();
        if (!out.quit && !out.camera_reset && !out.scene_changed) return;
        if (out.quit) quit_ = true;
        if (out.camera_reset)
            nav_ = Navigator(editor_.doc().state.scene.camera, pivot_distance(editor_.doc().state.scene));
        if (out.scene_changed || out.camera_reset) {
            adopt_lighting(ui_.settings, editor_.doc().state.settings);
            last_input_ = now;
            restart(RenderMode::interactive);
        }
        ui_frames_ = std::max(ui_frames_, 2);
    }

    void update_title() {
        const std::string title = "rt-preview - " + editor_.title();
        if (title == title_) return;
        title_ = title;
        glfwSetWindowTitle(window_.handle(), title.c_str());
    }

    // A small movable window (its place is remembered in imgui.ini) with the screenshot button
    // and the last "saved ..." message.
    void draw_screenshot_window() {
        const ImVec2 display = ImGui::GetIO().DisplaySize;
        // Top centre, between the Controls and Scene panels; a fixed size, so the message does
        // not grow it past the edge.
        ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, 10.0f), ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.0f));
        ImGui::SetNextWindowSize(ImVec2(320.0f, 74.0f), ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Screenshot", nullptr, ImGuiWindowFlags_NoCollapse)) {
            if (ImGui::Button("Save PNG (P)")) screenshot_requested_ = true;
            if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
            // After the window shrank, a remembered place may be off screen: pull it back in.
            const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
            const ImVec2 inside(std::max(0.0f, std::min(pos.x, display.x - size.x)),
                                std::max(0.0f, std::min(pos.y, display.y - size.y)));
            if (inside.x != pos.x || inside.y != pos.y) ImGui::SetWindowPos(inside);
        }
        ImGui::End();
    }

    // Draws and shows one frame; returns true when it was the --screenshot-after-converge capture.
    bool draw_frame() {
        const double start = glfwGetTime();
        const bool converged = renderer_.progress().converged;
        presenter_.upload(frame_);
        image_changed_ = false;
        if (ui_frames_ > 0) --ui_frames_;

        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        take_mouse_events();
        const double now = glfwGetTime();
        if (draw_controls(ui_, renderer_.progress(), *editor_.doc().lit, info_))
            apply(editor_.settings_edited(ui_.settings), now);
        // Left out of the test capture, which must show rt-shot's layout.
        if (!capture_) {
            apply(editor_.draw(nav_.camera(), placement()), now);
            draw_screenshot_window();
        }
        editor_.end_frame();
        ImGui::Render();

        if (editor_.update_mask(nav_.camera(), ui_.settings.width, ui_.settings.height, interactive_)) {
            const SelectionMask& m = editor_.mask();
            presenter_.set_selection_mask(m.width, m.height, m.empty() ? nullptr : m.pixels.data());
        }
        int w = 0, h = 0;
        window_.framebuffer_size(w, h);
        presenter_.draw(w, h);
        imgui_.renderer->render(ImGui::GetDrawData());

        // Two frames after convergence, as rt-shot: the converged image is on screen and the
        // panel shows the final stats (a first frame can lack what the next one shows).
        bool captured_now = false;
        if (capture_ && !captured_ && converged && ++converged_frames_ >= 2) {
            window_.gl().Finish();
            write_png_atomic(options_.screenshot_after_converge, read_framebuffer(window_.gl(), w, h));
            std::printf("saved %s\n", options_.screenshot_after_converge.c_str());
            captured_ = captured_now = true;
        }
        glfwSwapBuffers(window_.handle());
        if (screenshot_requested_) save_displayed();  // the button was pressed in this frame
        push_frame_time(ui_,
                        capture_ ? float(kFrameSeconds * 1000.0) : float((glfwGetTime() - start) * 1000.0));
        return captured_now;
    }

    const PreviewOptions& options_;
    Window& window_;
    SceneEditor editor_;
    Navigator nav_;
    ImGuiSession imgui_;
    Presenter presenter_;
    ProgressiveRenderer renderer_;
    UiState ui_;
    PanelInfo info_;
    DisplayFrame frame_;

    bool interactive_ = false;
    bool image_changed_ = false;
    int ui_frames_ = 2;
    int drag_button_ = -1;
    std::vector<int> pending_buttons_;
    double pending_scroll_ = 0.0;
    bool moved_by_mouse_ = false;  // by the wheel, in the last frame
    double drag_x_ = 0, drag_y_ = 0;
    double press_x_ = 0, press_y_ = 0;
    bool dragging_ = false;  // the pressed button moved past kClickPixels (or is not the left one)
    bool quit_ = false;
    std::string title_;
    double last_input_ = 0, last_input_check_ = 0;
    bool screenshot_requested_ = false;
    std::string message_;
    double message_until_ = 0;
    bool capture_ = false, captured_ = false;
    int converged_frames_ = 0;
};

// No display: the same picture through rt-shot (next to this binary), UI included. Returns its
// exit status.
int run_headless(const PreviewOptions& o) {
    std::fprintf(stderr, "rt-preview: no display; rendering headless with rt-shot\n");
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::string shot = (ec ? std::filesystem::path("rt-shot") : exe.parent_path() / "rt-shot").string();
    const std::string out =
        !o.screenshot_after_converge.empty()
            ? o.screenshot_after_converge
            : "rt-preview-" + std::filesystem::path(o.scene_path).stem().string() + ".png";
    std::vector<std::string> args = {shot,
                                     o.scene_path,
                                     "-o",
                                     out,
                                     "--converge",
                                     "--width",
                                     std::to_string(o.width),
                                     "--height",
                                     std::to_string(o.height)};
    for (const std::string& s : o.sets) args.insert(args.end(), {"--set", s});
    if (!o.shader_dir.empty()) args.insert(args.end(), {"--shaders", o.shader_dir});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    std::fflush(nullptr);
    pid_t pid = 0;
    if (const int err = posix_spawn(&pid, shot.c_str(), nullptr, nullptr, argv.data(), environ); err != 0) {
        std::fprintf(stderr, "rt-preview: cannot run %s: %s\n", shot.c_str(), std::strerror(err));
        return 1;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    if (code == 0) std::printf("saved %s\n", out.c_str());
    return code;
}

int usage_error(const std::string& message) {
    std::cerr << "rt-preview: " << message << "\nTry 'rt-preview --help'.\n";
    return 2;
}

}  // namespace
}  // namespace rt

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a test reading our stdout sees each line at once
    rt::PreviewOptions options;
    try {
        options = rt::parse_preview_options(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const rt::PreviewUsageError& e) {
        return rt::usage_error(e.what());
    }
    if (options.help) {
        std::cout << rt::kPreviewUsage;
        return 0;
    }
    try {
        rt::RenderSettings settings;
        settings.width = options.width;
        settings.height = options.height;
        rt::SceneDocument doc = rt::open_document(options.scene_path, settings);
        for (const std::string& set : options.sets) {
            if (const std::string error = rt::apply_setting(settings, *doc.lit, set); !error.empty()) {
                return rt::usage_error("--set " + error);
            }
        }
        const std::string title =
            "rt-preview - " + std::filesystem::path(options.scene_path).filename().string();
        const std::unique_ptr<rt::Window> window = rt::Window::open(options.width, options.height, title);
        if (!window) return rt::run_headless(options);
        std::signal(SIGINT, rt::request_stop);
        std::signal(SIGTERM, rt::request_stop);
        doc.state.settings = settings;  // the starting point, not an edit
        rt::Preview preview(options, *window, std::move(doc), settings);
        return preview.run();
    } catch (const std::exception& e) {
        std::cerr << "Error\n" << e.what() << "\n";
        return 1;
    }
}

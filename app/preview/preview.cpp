#include "preview/preview.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "accel/accel.h"
#include "document/item_names.h"
#include "document/user_state.h"
#include "image/image.h"
#include "present/shader_dir.h"
#include "present/ui_style.h"
#include "preview/framing.h"
#include "preview/keys.h"
#include "preview/screenshot.h"
#include "ui/render_status.h"

namespace rt {

namespace {

constexpr double kFrameSeconds = 1.0 / 60.0;  // the frame-rate cap
constexpr double kSettleSeconds = 0.15;       // no input for this long: refine at full quality
constexpr double kPollSeconds = 0.15;         // how often the scene file is checked for changes
constexpr double kTileSeconds = 1.0 / 30.0;   // while input is active: how often landed tiles are shown
// While a full-quality job refines without input: every UI frame takes CPU from the workers
// (llvmpipe draws on the same cores), so landed tiles are shown at 10 Hz, and the converged image
// at once.
constexpr double kRefineSeconds = 0.1;

constexpr int kFlyKeys[] = {GLFW_KEY_W, GLFW_KEY_A, GLFW_KEY_S, GLFW_KEY_D, GLFW_KEY_E, GLFW_KEY_Q};

using T = InputEvent::Type;

bool is_fly_key(int key) {
    return std::find(std::begin(kFlyKeys), std::end(kFlyKeys), key) != std::end(kFlyKeys);
}

}  // namespace

ImGuiSession::ImGuiSession(GLFWwindow* window, const GlApi& gl, float content_scale) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is ours (layout.txt in the state folder), never the cwd's
    io.LogFilename = nullptr;
    setup_ui_style(content_scale);
    scale = content_scale;
    platform = std::make_unique<ImGuiPlatform>(window);
    try {
        renderer = std::make_unique<ImGuiRenderer>(gl);
    } catch (...) {
        platform.reset();
        ImGui::DestroyContext();
        throw;
    }
}

void ImGuiSession::follow_scale(float content_scale) {
    if (content_scale == scale) return;
    scale = content_scale;
    setup_ui_style(content_scale);
    renderer->upload_fonts();
}

ImGuiSession::~ImGuiSession() {
    renderer.reset();
    platform.reset();
    ImGui::DestroyContext();
}

Preview::Preview(const PreviewOptions& options, Window& window, SceneDocument doc,
                 const RenderSettings& settings, std::string state_folder)
    : options_(options),
      window_(window),
      state_folder_(std::move(state_folder)),
      stored_views_(load_stored_views(state_file(state_folder_, "views.txt"))),
      // The smoke test's capture must show rt-shot's default window: its layout, no Scene panel,
      // no wall-clock text.
      editor_(std::move(doc),
              {options.screenshot_after_converge.empty(), !options.screenshot_after_converge.empty(),
               state_file(state_folder_, "recent.txt"), [] { Window::wake(); }, [this] { renderer_.pause(); },
               // GLFW owns the clipboard's string until the next call: it is copied at once.
               [this] {
                   const char* text = glfwGetClipboardString(window_.handle());
                   return std::string(text ? text : "");
               },
               [this](const std::string& text) { glfwSetClipboardString(window_.handle(), text.c_str()); }}),
      nav_(editor_.doc().state.scene.camera, pivot_distance(editor_.doc().state.scene)),
      imgui_(window.handle(), window.gl(), window.content_scale()),
      presenter_(window.gl(), find_shader_dir(options.shader_dir)),
      renderer_(settings.threads, /*background=*/true),
      window_settings_(settings) {
    capture_ = !options.screenshot_after_converge.empty();
    if (!capture_) {
        try {
            read_layout(read_text_file(state_file(state_folder_, "layout.txt")), editor_.layout());
        } catch (const std::exception&) {  // no layout yet: the defaults
        }
    }
    if (!options.frame_log.empty()) frame_log_ = FrameLog(options.frame_log);
    editor_.ui().frame_ms.assign(kFrameHistory, capture_ ? float(kFrameSeconds * 1000.0) : 0.0f);
    renderer_.set_pass_notifier([] { Window::wake(); });
    renderer_.plan_coarse_pass_by_time(true);
    int w = 0, h = 0;
    window_.window_size(w, h);
    viewport_ = editor_.viewport(w, h, window_.content_scale());
    window_settings_.width = std::max(1, viewport_.width);
    window_settings_.height = std::max(1, viewport_.height);
    restart(RenderMode::progressive);
    update_title();
    std::printf("watching %s for changes\n", editor_.doc().path.c_str());
}

Preview::~Preview() {
    renderer_.set_pass_notifier({});
    if (!capture_) {
        try {
            save_text_atomic(state_file(state_folder_, "layout.txt"), layout_text(editor_.layout()));
        } catch (const std::exception&) {  // no state folder: nothing is kept
        }
    }
}

int Preview::run(const volatile int& stop) {
    while (!stop && !quit_) {
        if (glfwWindowShouldClose(window_.handle())) {
            // Unsaved changes: stay open until the question is answered.
            if (capture_ || editor_.request_close()) break;
            glfwSetWindowShouldClose(window_.handle(), GLFW_FALSE);
        }
        wait();
        const double now = glfwGetTime();
        if (!window_.events().empty()) frames_due_ = std::max(frames_due_, 3);
        if (now >= next_poll_) {
            next_poll_ = now + kPollSeconds;
            apply(editor_.poll_file(), now);
        }
        settle(now);
        // A large scene's doctor runs on its own thread once edits pause; its findings raise the
        // editor's revision.
        editor_.update_findings(window_settings_.width, window_settings_.height);
        const bool refining = !interactive_ && !renderer_.progress().converged;
        if ((!refining || now >= last_draw_ + kRefineSeconds) && renderer_.fetch_display(frame_)) {
            frames_due_ = std::max(frames_due_, 1);
            frame_new_ = true;
        }
        const bool had_reference = views_.reference_ready();
        views_.update_reference(reference_key(editor_.doc().scene_revision, nav_.camera(),
                                              render_settings(editor_.doc(), window_settings_)));
        if (views_.reference_ready() != had_reference) frames_due_ = std::max(frames_due_, 2);
        report_convergence();
        if (editor_.revision() != seen_revision_) {
            seen_revision_ = editor_.revision();
            frames_due_ = std::max(frames_due_, 2);
        }
        if (drag_button_ >= 0 || capture_due()) frames_due_ = std::max(frames_due_, 1);
        for (const int key : kFlyKeys) {
            if (imgui_.platform->down(key)) frames_due_ = std::max(frames_due_, 1);
        }
        if (frames_due_ > 0 && now >= last_draw_ + kFrameSeconds) {
            --frames_due_;
            draw_frame(now);
            if (captured_ && options_.quit_after_converge) return 0;
        }
    }
    return 0;
}

// Sleeps until an event, the next frame's slot, the next look at landed tiles, the end of the
// interaction or the next file poll, whichever comes first.
void Preview::wait() const {
    const double now = glfwGetTime();
    double until = next_poll_;
    if (frames_due_ > 0) until = std::min(until, last_draw_ + kFrameSeconds);
    if (!renderer_.progress().converged)
        until = std::min(until, last_draw_ + (interactive_ ? kTileSeconds : kRefineSeconds));
    if (interactive_) until = std::min(until, last_input_ + kSettleSeconds);
    if (until <= now) {
        glfwPollEvents();
    } else {
        glfwWaitEventsTimeout(until - now);
    }
}

void Preview::draw_frame(double start) {
    const std::uint64_t due = renderer_.progress().generation;  // the job of the input so far
    imgui_.follow_scale(window_.content_scale());
    const std::vector<InputEvent> events = imgui_.platform->feed(window_.events());
    imgui_.platform->new_frame(start);
    ImGui::NewFrame();
    moved_ = false;
    handle_events(events, start);
    navigate(start);

    int ww = 0, wh = 0, fw = 0, fh = 0;
    window_.window_size(ww, wh);
    window_.framebuffer_size(fw, fh);
    const ImGuiIO& keys = ImGui::GetIO();
    const RenderProgress shown = renderer_.progress();
    const FrameOutput out = editor_.draw(
        {nav_.camera(), shown, ww, wh, window_.content_scale(), renderer_.threads(), window_settings_.width,
         window_settings_.height, renderer_.displayed_job(), keys.KeyAlt && !keys.WantCaptureKeyboard,
         views_.scale(), views_.reference_ready(), views_.reference_running()});
    apply(out.outcome, start);
    screenshot_requested_ |= out.screenshot;
    viewport_ = out.viewport;
    draw_selection_gizmo();
    // A window or popup that appeared sizes and places itself over its first frames: draw until
    // the layout holds, without waiting for input.
    if (editor_.ui().widgets != last_widgets_) {
        last_widgets_ = editor_.ui().widgets;
        frames_due_ = std::max(frames_due_, 1);
    }
    ImGui::Render();
    resize_render(out.viewport);
    if (moved_) {
        last_input_ = start;
        restart(RenderMode::interactive);
    }

    present(ww, wh, fw, fh);
    const std::uint64_t shown_image = frame_.generation;
    capture(fw, fh);
    glfwSwapBuffers(window_.handle());
    if (!options_.widgets.empty()) write_widgets();
    if (screenshot_requested_) save_displayed();
    update_title();

    const double ms = (glfwGetTime() - start) * 1000.0;
    push_frame_time(editor_.ui(), capture_ ? float(kFrameSeconds * 1000.0) : float(ms));
    if (frame_log_.on())
        frame_log_.add(start * 1000.0, ms, due > shown_image ? due - shown_image : 0, render_status(shown));
    last_draw_ = start;
}

void Preview::present(int ww, int wh, int fw, int fh) {
    if (editor_.update_mask(nav_.camera(), window_settings_.width, window_settings_.height, interactive_)) {
        const SelectionMask& m = editor_.mask();
        presenter_.set_selection_mask(m.width, m.height, m.empty() ? nullptr : m.pixels.data());
    }
    presenter_.set_selection_tint(pointer_over_selection());
    update_views();
    presenter_.upload(views_.frame(frame_, renderer_, editor_.ui().view, frame_new_));
    frame_new_ = false;
    // The viewport in framebuffer pixels, from the bottom-left as GL counts.
    const double sx = ww > 0 ? double(fw) / ww : 1.0, sy = wh > 0 ? double(fh) / wh : 1.0;
    const int vx = int(std::lround(viewport_.x * sx)), vw = int(std::lround(viewport_.width * sx));
    const int vh = int(std::lround(viewport_.height * sy)), vy = fh - int(std::lround(viewport_.y * sy)) - vh;
    presenter_.draw(fw, fh, {vx, vy, vw, vh});
    imgui_.renderer->render(ImGui::GetDrawData());
}

// A camera button's press starts a drag (not over a panel); the left button's release without
// one picks.
void Preview::on_mouse_button(const InputEvent& e, const ImGuiIO& io, double now) {
    if (item_drag_) {
        // A right click cancels the drag; the left button's release ends it where the pointer is.
        if (e.action == GLFW_PRESS && e.key == GLFW_MOUSE_BUTTON_RIGHT) end_item_drag(true, now);
        if (e.action == GLFW_RELEASE && e.key == GLFW_MOUSE_BUTTON_LEFT) {
            update_item_drag(pointer_x_, pointer_y_, now);
            end_item_drag(false, now);
        }
        return;
    }
    const double x = pointer_known_ ? pointer_x_ : io.MousePos.x,
                 y = pointer_known_ ? pointer_y_ : io.MousePos.y;
    if (e.action == GLFW_PRESS && drag_button_ < 0 && e.key == GLFW_MOUSE_BUTTON_LEFT &&
        !io.WantCaptureMouse && begin_item_drag(x, y, e.mods & GLFW_MOD_SHIFT))
        return;
    const bool camera_button = e.key == GLFW_MOUSE_BUTTON_LEFT || e.key == GLFW_MOUSE_BUTTON_RIGHT ||
                               e.key == GLFW_MOUSE_BUTTON_MIDDLE;
    if (e.action == GLFW_PRESS && drag_button_ < 0 && camera_button && !io.WantCaptureMouse) {
        drag_button_ = e.key;
        drag_x_ = press_x_ = pointer_known_ ? pointer_x_ : io.MousePos.x;
        drag_y_ = press_y_ = pointer_known_ ? pointer_y_ : io.MousePos.y;
        dragging_ = e.key != GLFW_MOUSE_BUTTON_LEFT;  // only the left button picks
        press_shift_ = e.mods & GLFW_MOD_SHIFT;
    } else if (e.action == GLFW_RELEASE && e.key == drag_button_) {
        if (!dragging_ && drag_button_ == GLFW_MOUSE_BUTTON_LEFT) pick_at(press_x_, press_y_, press_shift_);
        drag_button_ = -1;
    }
}

void Preview::on_key(const InputEvent& e, const ImGuiIO& io, double now) {
    if (e.action != GLFW_PRESS) return;
    if (item_drag_ && on_item_drag_key(e, now)) return;
    // Alt slows a fly key down; Ctrl and Super make it part of a shortcut.
    const bool chord = e.mods & (GLFW_MOD_CONTROL | GLFW_MOD_SUPER);
    if (is_fly_key(e.key)) {
        std::erase(chord_keys_, e.key);
        if (chord) chord_keys_.push_back(e.key);
    }
    const KeyAction a = key_action(printed_key(e.key, e.scancode), e.mods);
    if (a.window == WindowAction::close) glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
    if (!io.WantCaptureKeyboard && a.window == WindowAction::reset_camera) {
        nav_.reset();
        moved_ = true;
    }
    if (!io.WantCaptureKeyboard && a.window == WindowAction::screenshot) screenshot_requested_ = true;
    if (!io.WantCaptureKeyboard && a.window == WindowAction::toggle_inspector)
        editor_.ui().inspector = !editor_.ui().inspector;
    if (!io.WantCaptureKeyboard && a.window == WindowAction::frame_selection) frame_selection();
    if (!io.WantCaptureKeyboard && a.window == WindowAction::store_view) keep_view(a.view_slot);
    if (!io.WantCaptureKeyboard && a.window == WindowAction::recall_view) recall_view(a.view_slot);
    if (a.shortcut) apply(editor_.shortcut(*a.shortcut, io.WantTextInput, &nav_.camera()), now);
}

// The first dropped scene file opens; the files before it are named as not scenes.
void Preview::on_drop(const InputEvent& e, double now) {
    for (const std::string& path : e.paths) {
        if (std::filesystem::path(path).extension() == ".rt") {
            apply(editor_.open(path), now);
            break;
        }
        editor_.say("not a scene file (.rt): " + path);
    }
}

void Preview::handle_events(const std::vector<InputEvent>& events, double now) {
    const ImGuiIO& io = ImGui::GetIO();  // after NewFrame: WantCapture* describe the current pointer
    auto held = [&](int a, int b) { return imgui_.platform->down(a) || imgui_.platform->down(b); };
    for (const InputEvent& e : events) {
        switch (e.type) {
            case T::mouse_button:
                on_mouse_button(e, io, now);
                break;
            case T::cursor:
                pointer_x_ = e.x, pointer_y_ = e.y, pointer_known_ = true;
                // A quick flick (press, moves, release within one frame) is no click either.
                if (drag_button_ >= 0 && !dragging_ &&
                    std::hypot(e.x - press_x_, e.y - press_y_) >= kClickPixels)
                    dragging_ = true;
                break;
            case T::scroll:
                if (!io.WantCaptureMouse && e.y != 0.0 &&
                    held(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL)) {
                    resize_selection(e.y, held(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT), now);
                } else if (!io.WantCaptureMouse && e.y != 0.0) {
                    nav_.dolly(e.y);
                    moved_ = true;
                }
                break;
            case T::key:
                on_key(e, io, now);
                break;
            case T::drop:
                on_drop(e, now);
                break;
            default:
                break;
        }
    }
}

// Orbit or pan while a button drags; fly while W A S D E Q are held on their own.
void Preview::navigate(double now) {
    const ImGuiIO& io = ImGui::GetIO();
    if (item_drag_) {
        update_item_drag(io.MousePos.x, io.MousePos.y, now);
    } else if (drag_button_ >= 0) {
        const double x = io.MousePos.x, y = io.MousePos.y, dx = x - drag_x_, dy = y - drag_y_;
        // A left press is a click (pick) until it moves a few pixels; only then does it orbit.
        if (!dragging_ && std::hypot(x - press_x_, y - press_y_) >= kClickPixels) dragging_ = true;
        if (dragging_ && (dx != 0.0 || dy != 0.0)) {
            if (drag_button_ == GLFW_MOUSE_BUTTON_LEFT) {
                // About the selection when there is one.
                if (const auto c = selection_center(editor_.doc().state.scene, editor_.selection())) {
                    nav_.orbit_about(*c, dx, dy);
                } else {
                    nav_.orbit(dx, dy);
                }
            } else {
                nav_.pan(dx, dy, window_settings_.width);
            }
            moved_ = true;
        }
        if (dragging_) drag_x_ = x, drag_y_ = y;
    }
    const ImGuiPlatform& keys = *imgui_.platform;
    auto held = [&](int key) {
        return keys.down(key) && std::find(chord_keys_.begin(), chord_keys_.end(), key) == chord_keys_.end();
    };
    auto either = [&](int a, int b) { return keys.down(a) || keys.down(b); };
    const bool shortcut_held = either(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL) ||
                               either(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
    if (!io.WantCaptureKeyboard && !shortcut_held) {
        auto axis = [&](int plus, int minus) { return double(held(plus)) - double(held(minus)); };
        const double right = axis(GLFW_KEY_D, GLFW_KEY_A), up = axis(GLFW_KEY_E, GLFW_KEY_Q);
        const double forward = axis(GLFW_KEY_W, GLFW_KEY_S);
        if (right != 0.0 || up != 0.0 || forward != 0.0) {
            // As fast as what lies ahead is near: half the way to it per second.
            const Camera& c = nav_.camera();
            Hit hit;
            std::optional<double> ahead;
            if (closest_hit(editor_.doc().lit->accel, Ray{c.position, c.direction}, 0.0, kInfinity, hit))
                ahead = hit.t;
            const double speed = nav_.fly_speed(ahead, either(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT),
                                                either(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT));
            // Clamped, so a stalled loop does not jump the camera across the scene.
            const double step = speed * std::min(now - last_fly_, 0.05);
            nav_.fly(right * step, up * step, forward * step);
            moved_ = true;
        }
    }
    last_fly_ = now;
}

// Interactive passes while the view moves; full quality once input has stopped.
void Preview::settle(double now) {
    bool flying = false;
    for (const int key : kFlyKeys) flying |= imgui_.platform->down(key);
    if (interactive_ && drag_button_ < 0 && !flying && now - last_input_ >= kSettleSeconds)
        restart(RenderMode::progressive);
}

// Acts on what an editor call reported: a changed scene restarts the render in interaction mode
// (it refines once input has stopped, as camera moves do); a camera change moves the view.
void Preview::apply(const EditorOutcome& out, double now) {
    if (!out.quit && !out.camera_reset && !out.scene_changed) return;
    frames_due_ = std::max(frames_due_, 2);
    if (out.quit) quit_ = true;
    if (out.camera_reset)
        nav_ = Navigator(editor_.doc().state.scene.camera, pivot_distance(editor_.doc().state.scene));
    if (out.scene_changed || out.camera_reset) {
        last_input_ = now;
        restart(RenderMode::interactive);
    }
}

void Preview::restart(RenderMode mode) {
    renderer_.restart(editor_.doc().lit, nav_.camera(), render_settings(editor_.doc(), window_settings_),
                      mode);
    interactive_ = mode == RenderMode::interactive;
    converged_frames_ = 0;
}

// The render has the viewport's size in framebuffer pixels: no ray is spent under a panel.
void Preview::resize_render(const PixelRect& viewport) {
    int ww = 0, wh = 0, fw = 0, fh = 0;
    window_.window_size(ww, wh);
    window_.framebuffer_size(fw, fh);
    if (ww <= 0 || wh <= 0 || fw <= 0 || fh <= 0) return;  // minimised
    const int w = std::max(1, int(std::lround(viewport.width * double(fw) / ww)));
    const int h = std::max(1, int(std::lround(viewport.height * double(fh) / wh)));
    if (w == window_settings_.width && h == window_settings_.height) return;
    window_settings_.width = w;
    window_settings_.height = h;
    moved_ = true;
}

void Preview::pick_at(double wx, double wy, bool add) {
    const double scale = viewport_.width > 0 ? double(window_settings_.width) / viewport_.width : 1.0;
    const int x = int(std::floor((wx - viewport_.x) * scale)),
              y = int(std::floor((wy - viewport_.y) * scale));
    if (x < 0 || y < 0 || x >= window_settings_.width || y >= window_settings_.height) return;
    editor_.pick_at(nav_.camera(), window_settings_.width, window_settings_.height, x, y, add);
    const SceneItem item = editor_.selected();
    std::printf("pick %d,%d: %s\n", x, y, item.kind == ItemKind::none ? "nothing" : item_label(item).c_str());
}

// F: the selection (with nothing selected, the whole scene) at the image's centre, filling about
// half the view; orbiting then turns about it.
void Preview::frame_selection() {
    const Scene& scene = editor_.doc().state.scene;
    std::vector<SceneItem> items = editor_.selection();
    if (!selection_center(scene, items)) items.clear();  // the camera or the ambient: the whole scene
    const std::optional<BoundingSphere> s = framing_sphere(scene, items);
    if (!s) {
        editor_.say("nothing to frame");
        return;
    }
    const Camera c = framing_camera(nav_.camera(), *s, window_settings_.width, window_settings_.height);
    nav_.look(c, glm::length(s->center - c.position));
    moved_ = true;
}

// Ctrl+1..9: the view into a slot of this scene file's, kept in the state folder.
void Preview::keep_view(int slot) {
    const std::string name = "view " + std::to_string(slot);
    try {
        store_view(state_file(state_folder_, "views.txt"), stored_views_, editor_.doc().path, slot,
                   {nav_.camera(), nav_.distance()});
        editor_.say(name + " stored");
    } catch (const std::exception& e) {
        editor_.say(name + " stored, but not kept: " + e.what());
    }
}

// 1..9: back to the view stored in the slot.
void Preview::recall_view(int slot) {
    const std::optional<SavedView> v = saved_view(stored_views_, editor_.doc().path, slot);
    if (!v) {
        editor_.say("no view stored in " + std::to_string(slot));
        return;
    }
    nav_.look(v->camera, v->pivot_distance);
    moved_ = true;
    editor_.say("view " + std::to_string(slot));
}

// Whether the pointer is over the selected object in the image (its mask's pixel): only then is it
// tinted, so its colour shows true while it is edited.
bool Preview::pointer_over_selection() const {
    const SelectionMask& m = editor_.mask();
    if (m.empty() || !pointer_known_ || ImGui::GetIO().WantCaptureMouse || viewport_.width <= 0) return false;
    const double scale = double(window_settings_.width) / viewport_.width;
    const int x = int(std::floor((pointer_x_ - viewport_.x) * scale)),
              y = int(std::floor((pointer_y_ - viewport_.y) * scale));
    if (x < 0 || y < 0 || x >= m.width || y >= m.height) return false;
    return m.pixels[std::size_t(y) * std::size_t(m.width) + std::size_t(x)] >= 128;
}

void Preview::show_load_error(const std::string& error) {
    editor_.show_load_error(error);
}

void Preview::save_displayed() {
    screenshot_requested_ = false;
    try {
        editor_.say("saved image " + save_screenshot(renderer_, frame_, editor_.doc().path));
    } catch (const std::exception& e) {
        editor_.say(std::string("screenshot failed: ") + e.what());
    }
}

// One line per converged job, for the frame-time benchmark (app/bench/preview_frames.sh) and
// for anyone who wants the number without the panel.
void Preview::report_convergence() {
    const RenderProgress p = renderer_.progress();
    // An interactive job ends after its coarse passes: only a full-quality job converges.
    if (!p.converged || p.generation == reported_generation_ || interactive_) return;
    reported_generation_ = p.generation;
    std::printf("converged %dx%d, %d samples, in %.1f ms: %s\n", window_settings_.width,
                window_settings_.height, editor_.doc().state.settings.samples, p.elapsed_ms,
                render_status(p).c_str());
}

// The view selector's choice: the renderer records views for it (a restart when it did not), and
// the reference the difference view needs is rendered on request.
void Preview::update_views() {
    UiState& ui = editor_.ui();
    if (views_.needs_restart(renderer_, ui.view))
        restart(interactive_ ? RenderMode::interactive : RenderMode::progressive);
    if (ui.reference_requested) {
        ui.reference_requested = false;
        const RenderSettings s = render_settings(editor_.doc(), window_settings_);
        views_.start_reference(editor_.doc().lit, nav_.camera(), s,
                               reference_key(editor_.doc().scene_revision, nav_.camera(), s),
                               renderer_.threads(), [] { Window::wake(); });
    }
}

bool Preview::capture_due() const {
    return capture_ && !captured_ && renderer_.progress().converged;
}

// The smoke test's capture, two frames after convergence as rt-shot does: the converged image is
// on screen and the panel shows the final stats.
void Preview::capture(int fb_width, int fb_height) {
    if (!capture_due() || ++converged_frames_ < 2) return;
    window_.gl().Finish();
    write_image(options_.screenshot_after_converge, read_framebuffer(window_.gl(), fb_width, fb_height));
    std::printf("saved %s\n", options_.screenshot_after_converge.c_str());
    captured_ = true;
}

// The widgets where a script finds them: "viewport x y w h", then "name x0 y0 x1 y1" lines;
// rewritten only when they changed, atomically, so a reader never sees half a file.
void Preview::write_widgets() {
    std::string text = "viewport " + std::to_string(viewport_.x) + " " + std::to_string(viewport_.y) + " " +
                       std::to_string(viewport_.width) + " " + std::to_string(viewport_.height) + "\n";
    char line[256];
    for (const auto& [name, r] : editor_.ui().widgets) {
        std::snprintf(line, sizeof line, "%s %.0f %.0f %.0f %.0f\n", name.c_str(), r.x0, r.y0, r.x1, r.y1);
        text += line;
    }
    if (text == widgets_text_) return;
    widgets_text_ = text;
    save_text_atomic(options_.widgets, text);
}

void Preview::update_title() {
    const std::string title = "rt-preview - " + editor_.title();
    if (title == title_) return;
    title_ = title;
    glfwSetWindowTitle(window_.handle(), title.c_str());
}

}  // namespace rt

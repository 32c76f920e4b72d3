// rt-preview's main loop: the scene in a GLFW window, the image refining in the viewport between
// the panels while the editor (ui/editor.h) edits the document and the mouse and keys move the
// camera. The loop draws a frame only when something changed (input, a pass or tiles landing, a
// reload, a status line), at most 60 a second, and otherwise sleeps in glfwWaitEvents: the
// renderer wakes it when a pass completes.
#pragma once

#include <imgui.h>

#include <memory>
#include <string>
#include <vector>

#include "document/saved_views.h"
#include "present/imgui_renderer.h"
#include "present/presenter.h"
#include "preview/frame_log.h"
#include "preview/gizmo.h"
#include "preview/imgui_platform.h"
#include "preview/navigation.h"
#include "preview/options.h"
#include "preview/window.h"
#include "render/progressive.h"
#include "ui/editor.h"
#include "ui/view_display.h"

namespace rt {

constexpr double kClickPixels = 3.0;  // a press that moves less than this is a click (pick)

// Owns the ImGui context, its platform layer and its renderer for the lifetime of the window;
// the style and fonts at the window's content scale.
struct ImGuiSession {
    ImGuiSession(GLFWwindow* window, const GlApi& gl, float content_scale);
    ~ImGuiSession();
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
    // Restyles and rebuilds the fonts when the window's content scale changed (the window moved
    // to a monitor of another scale, or the desktop's scale changed). Call between frames.
    void follow_scale(float content_scale);
    float scale = 1.0f;
    std::unique_ptr<ImGuiPlatform> platform;
    std::unique_ptr<ImGuiRenderer> renderer;
};

class Preview {
public:
    // `settings`: the window's size and threads; `state_folder`: per-user state (may be empty).
    Preview(const PreviewOptions& options, Window& window, SceneDocument doc, const RenderSettings& settings,
            std::string state_folder);
    ~Preview();

    // Runs until the window closes (after the unsaved-changes question) or `stop` becomes set.
    int run(const volatile int& stop);

    // The scene did not load at start: the banner says why until the file loads.
    void show_load_error(const std::string& error);

    // The render settings to restore at the next launch.
    const RenderSettings& settings() const { return editor_.doc().state.settings; }

private:
    void wait() const;
    void draw_frame(double start);
    // The image, its selection overlay and the UI into the framebuffer (fw x fh pixels; the window
    // is ww x wh).
    void present(int ww, int wh, int fw, int fh);
    void handle_events(const std::vector<InputEvent>& events, double now);
    void on_mouse_button(const InputEvent& e, const ImGuiIO& io, double now);
    void on_key(const InputEvent& e, const ImGuiIO& io, double now);
    void on_drop(const InputEvent& e, double now);
    void navigate(double now);
    void settle(double now);
    void apply(const EditorOutcome& out, double now);
    void restart(RenderMode mode);
    void resize_render(const PixelRect& viewport);
    void pick_at(double window_x, double window_y, bool add);
    void frame_selection();
    void keep_view(int slot);
    void recall_view(int slot);
    void save_displayed();
    bool pointer_over_selection() const;
    void capture(int fb_width, int fb_height);
    void update_title();
    void write_widgets();
    void report_convergence();
    void update_views();
    bool capture_due() const;
    // Dragging, turning and sizing the selection in the image (preview_drag.cpp).
    bool to_render_pixel(double window_x, double window_y, double& px, double& py) const;
    SceneItem selected_at(double window_x, double window_y) const;
    std::optional<Gizmo> selection_gizmo() const;
    bool begin_item_drag(double window_x, double window_y, bool add);
    void update_item_drag(double window_x, double window_y, double now);
    void end_item_drag(bool cancel, double now);
    bool on_item_drag_key(const InputEvent& e, double now);
    bool resize_selection(double steps, bool height, double now);
    void draw_selection_gizmo();

    const PreviewOptions& options_;
    Window& window_;
    std::string state_folder_;
    // The views Ctrl+1..9 stored (document/saved_views.h).
    StoredViews stored_views_;
    SceneEditor editor_;
    Navigator nav_;
    ImGuiSession imgui_;
    Presenter presenter_;
    ProgressiveRenderer renderer_;
    FrameLog frame_log_;
    RenderSettings window_settings_;  // the render's size (the viewport's) and threads
    PixelRect viewport_;
    DisplayFrame frame_;
    ViewDisplay views_;      // the view selector's choice (ui/view_display.h)
    bool frame_new_ = true;  // frame_ was fetched since the last upload

    int frames_due_ = 2;  // frames to draw before sleeping: an event needs one to land, one to settle
    double last_draw_ = -1.0, next_poll_ = 0.0;
    std::uint64_t seen_revision_ = 0;
    bool interactive_ = false;
    double last_input_ = 0, last_fly_ = 0;
    int drag_button_ = -1;
    double drag_x_ = 0, drag_y_ = 0, press_x_ = 0, press_y_ = 0;
    bool press_shift_ = false;  // the press was a Shift+press: its click adds to the selection
    // The pointer as the event stream has it: a press, moves and a release can all arrive in one
    // frame, after which io.MousePos holds only the last of them.
    double pointer_x_ = 0, pointer_y_ = 0;
    bool pointer_known_ = false;
    bool dragging_ = false;  // the pressed button moved past the click distance (or is not the left one)
    bool moved_ = false;     // the camera moved in this frame
    std::vector<int> chord_keys_;  // fly keys pressed with Ctrl, Alt or Super: they never fly
    // A drag of the selection in the image, from the press to the release (object_drag.h).
    struct ItemDrag {
        SceneItem item;
        GizmoPart part = GizmoPart::centre;  // what the press grabbed (the item itself: its centre)
        CameraBasis camera;                  // the view at the press, in render pixels
        Vec3 start;                          // the anchor at the press (the ring: the direction)
        double press_x = 0, press_y = 0, centre_x = 0, centre_y = 0;  // render pixels
        DragAxis tapped = DragAxis::free;                             // X, Y or Z pressed during it
        bool add = false;    // Shift was held at the press: without a move it is a Shift+click
        bool moved = false;  // the pointer went past the click distance: the drag has begun
        std::vector<std::pair<SceneItem, Vec3>> others;  // the rest of the selection, at the press
    };
    void apply_item_drag(const ItemDrag& d, const std::function<Vec3(const Vec3&)>& moved, double now);
    std::optional<ItemDrag> item_drag_;
    bool quit_ = false;
    bool screenshot_requested_ = false;
    std::string title_;
    std::string widgets_text_;  // what write_widgets wrote last
    WidgetRects last_widgets_;  // the last frame's, to draw again while a new popup sizes itself
    bool capture_ = false, captured_ = false;
    int converged_frames_ = 0;
    std::uint64_t reported_generation_ = 0;
};

}  // namespace rt

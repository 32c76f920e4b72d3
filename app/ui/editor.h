// The whole window's UI, shared by rt-preview and rt-shot: the document with its Controls and Scene
// panels docked at the window's edges (ui/layout.h), picking, the shortcuts, the File section
// (ui/file_section.h), the unsaved-changes question (ui/unsaved_question.h), the scene doctor's
// warnings (ui/doctor_panel.h), hot reload of the scene file
// (merged with unsaved edits, and the bar that settles conflicts), the light markers, the error
// banner, the status line and the selection overlay. Each frame it is drawn once and
// says what the renderer must do (EditorOutcome: restart, reset the view, quit, or nothing) and
// where the image goes (the viewport); the renderer never sees it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/clipboard.h"
#include "document/document.h"
#include "document/mask_cache.h"
#include "document/scene_file.h"
#include "document/selection.h"
#include "render/progressive.h"
#include "ui/controls.h"
#include "ui/doctor_panel.h"
#include "ui/file_section.h"
#include "ui/inspector.h"
#include "ui/layout.h"
#include "ui/scene_panel.h"
#include "ui/unsaved_question.h"

namespace rt {

// What the main loop has to do after an editor call.
struct EditorOutcome {
    bool scene_changed = false;  // restart the render with the document
    bool camera_reset = false;   // the view jumps to doc().state.scene.camera
    bool quit = false;           // closing was confirmed
    EditorOutcome& operator|=(const EditorOutcome& o) {
        scene_changed |= o.scene_changed;
        camera_reset |= o.camera_reset;
        quit |= o.quit;
        return *this;
    }
};

// The editor's shortcuts; the window maps keys to them by their printed character, so they follow
// the keyboard layout.
enum class Shortcut { undo, redo, save, remove, clear_selection, toggle_ui, duplicate, copy, paste };

// What a frame draws with.
struct FrameInput {
    Camera view;  // the camera the image shows
    RenderProgress progress;
    int window_width = 0, window_height = 0;
    float scale = 1.0f;  // the content scale: fonts and sizes
    int threads = 0;
    int render_width = 0, render_height = 0;  // of the image on screen
    // The displayed image's job, for the pixel inspector; whether its key (Alt) is held; the scale
    // of the view shown and the difference view's reference.
    std::shared_ptr<const FrameJob> job;
    bool inspect_held = false;
    ViewScale view_scale;
    bool reference_ready = false, reference_running = false;
};

struct FrameOutput {
    EditorOutcome outcome;
    PixelRect viewport;       // where the render goes, in window pixels from the top-left
    bool screenshot = false;  // the Save PNG button was pressed
};

struct EditorOptions {
    bool scene_panel = true;     // rt-shot draws the Scene panel only on request
    bool deterministic = false;  // rt-shot: no wall-clock numbers, for reproducible frames
    std::string recent_path;     // the recent files (empty: none kept)
    // Called from another thread when something arrived to show without input (the scene
    // doctor's findings of a large scene): the window's wake.
    std::function<void()> wake;
    // Stops the renderer's reads of the document's prepared scene (ProgressiveRenderer::pause), so
    // that an edit of a few objects changes it in place (SceneDocument::pause_readers).
    std::function<void()> pause_readers;
    // The system clipboard's text (rt-preview: GLFW's); unset, Copy and Paste say there is none.
    std::function<std::string()> get_clipboard;
    std::function<void(const std::string&)> set_clipboard;
};

class SceneEditor {
public:
    SceneEditor(SceneDocument doc, EditorOptions options);

    const SceneDocument& doc() const { return doc_; }
    // The item whose fields the panel shows (and whose gizmo the image draws).
    SceneItem selected() const { return panel_.selected; }
    // Every selected item, that one first (Shift+click adds more: document/selection.h).
    std::vector<SceneItem> selection() const { return selected_items(panel_.selected, panel_.others); }
    void select(SceneItem item) {
        panel_.selected = item;
        panel_.others.clear();
    }
    // "name.rt" with " *" when there are unsaved changes.
    std::string title() const;
    Layout& layout() { return layout_; }
    const Layout& layout() const { return layout_; }
    UiState& ui() { return ui_; }

    // The viewport of the current layout (also before the first frame).
    PixelRect viewport(int window_width, int window_height, float scale) const;

    // A shortcut; `text_input`: ImGui is taking text, so it does nothing. `view`: the camera the
    // image shows, which places a paste and a duplicate (null: the scene's camera).
    EditorOutcome shortcut(Shortcut s, bool text_input, const Camera* view = nullptr);
    // A click at image pixel (x, y) of the image the view camera shows; `add` (Shift): what it
    // hits joins the selection, or leaves it.
    void pick_at(const Camera& view, int width, int height, int x, int y, bool add = false);
    // Opens a scene file (asks first when there are unsaved changes).
    EditorOutcome open(const std::string& path);
    // Saves the document to its file, as Ctrl+S does; save_as to another, as "Save as" does.
    EditorOutcome save();
    EditorOutcome save_as(const std::string& path) { return save_to(path); }
    // Polls the scene file (every call; the caller paces it) and reloads it when it changed.
    EditorOutcome poll_file();
    // As poll_file with the file's text given (rt-shot's --reload-from).
    EditorOutcome reload_from_text(const std::string& text);
    // The window's close button or Ctrl+Q: true when it may close now; otherwise the question
    // is shown and the answer arrives as EditorOutcome::quit.
    bool request_close();
    // A panel's edit (an undo step; edits with the same key, a drag, coalesce).
    EditorOutcome edit(const std::function<std::string()>& apply);  // returns apply's error
    EditorOutcome edit(const SmallEdit& change, const std::string& key);
    EditorOutcome edit(SceneChange change, const std::string& key);
    // An edit of a drag in the image (the window's): the edits with `key` stay one undo step until
    // end_image_drag, across frames, whatever the panels do meanwhile.
    EditorOutcome image_drag_edit(const SmallEdit& change, const std::string& key);
    EditorOutcome image_drag_edit(SceneChange change, const std::string& key);  // several items
    void end_image_drag();
    // A status line (saved ..., errors), shown at the foot of the Scene panel (of the Controls
    // panel when that is the only one open) and printed on stdout.
    void say(const std::string& text);
    // The document did not load at start (unloaded_document): `error` shows in the banner until
    // the file loads.
    void show_load_error(const std::string& error);
    // Settles the merge's conflict `index` (the bar's buttons do this).
    EditorOutcome resolve(std::size_t index, bool use_theirs);

    // Draws the frame's UI; call between ImGui::NewFrame() and ImGui::Render().
    FrameOutput draw(const FrameInput& in);

    // The selection mask for the displayed image; recomputed only when something changed, and
    // not while the view moves (`moving`), when it is cleared. True when it changed.
    bool update_mask(const Camera& view, int width, int height, bool moving);
    const SelectionMask& mask() const { return mask_.mask; }

    // Grows whenever something the UI shows changed without input (a reload, an error, a status
    // line): the window redraws when it moves.
    std::uint64_t revision() const { return revision_; }
    const std::string& reload_error() const { return reload_error_; }
    // The scene doctor's warnings for the document as it is now, at the render's size, grouped
    // by kind (at most kExamplesPerGroup examples each, then one line with their count).
    const std::vector<FindingGroup>& findings() const { return doctor_.findings; }
    // Runs the doctor, when the Scene panel is shown, if the document or the render's size or
    // shadow settings changed (draw() calls it too). On a scene of over kBackgroundDoctorObjects
    // objects outside rt-shot's deterministic mode it runs on its own thread once the document
    // has held still for kDoctorDelay, and until its findings arrive (revision() grows then) the
    // last ones stay.
    void update_findings(int width, int height);
    const std::string& status() const { return status_; }

private:
    EditorOutcome after_history_change(const Camera& before);
    EditorOutcome save_to(const std::string& path);
    EditorOutcome open_now(const std::string& path);
    EditorOutcome after_reload(const ReloadResult& r, bool was_loaded);
    EditorOutcome handle_file_section();
    EditorOutcome handle_question();
    EditorOutcome draw_conflict_bar(const PixelRect& viewport);
    template <class Contents>
    void with_status_footer(bool shown, Contents&& contents);
    void note_dropped_steps();
    EditorOutcome draw_panels(const FrameInput& in, const LayoutFrame& frame, bool& screenshot);
    // Ctrl+C, Ctrl+V and Ctrl+D (ui/editor_clipboard.cpp).
    // Makes `a` one undo step, selects what it added and says `done` (or why it cannot `verb`).
    EditorOutcome add(Addition a, const std::string& verb, const std::string& done);
    EditorOutcome copy_selection();
    EditorOutcome paste(const Camera& view);
    EditorOutcome duplicate_selection(const Camera& view);

    SceneDocument doc_;
    EditorOptions options_;
    Layout layout_;
    UiState ui_;
    ScenePanelState panel_;
    MaskCache mask_;
    bool mask_shown_ = false;
    InspectorCache inspector_;
    FileStamp stamp_;
    std::string reload_error_;
    FileSection files_;
    UnsavedQuestion question_;
    std::string status_;
    std::string copied_;         // the text this window last put on the clipboard
    bool said_dropped_ = false;  // the history's cap was reported
    bool image_drag_ = false;    // a drag in the image is one open edit
    std::uint64_t revision_ = 0;
    DoctorPanel doctor_;
};

}  // namespace rt

// rt-preview's scene editing: the document and its Scene panel, picking, the undo/save/open
// shortcuts, the File section (open path, recent files, save as), the unsaved-changes question,
// hot reload of the scene file and the selection overlay. The window's main loop feeds it input
// and restarts the renderer when it reports a change.
#pragma once

#include <string>
#include <vector>

#include "document/document.h"
#include "document/scene_file.h"
#include "ui/scene_panel.h"

namespace rt {

// What the main loop has to do after an editor call.
struct EditorOutcome {
    bool scene_changed = false;  // restart the render with doc().lit and doc().state.settings
    bool camera_reset = false;   // the view jumps to doc().state.scene.camera
    bool quit = false;           // closing was confirmed
    EditorOutcome& operator|=(const EditorOutcome& o) {
        scene_changed |= o.scene_changed;
        camera_reset |= o.camera_reset;
        quit |= o.quit;
        return *this;
    }
};

class SceneEditor {
public:
    SceneEditor(SceneDocument doc, std::string recent_path);

    const SceneDocument& doc() const { return doc_; }
    SceneItem selected() const { return panel_.selected; }
    // "name.rt" with " *" when there are unsaved changes.
    std::string title() const;

    // A key press (GLFW_KEY_*, GLFW_MOD_*); `text_input`: ImGui is taking text, so no shortcut.
    EditorOutcome key(int key, int mods, bool text_input);
    // A click at image pixel (x, y) of the image the view camera shows.
    void pick_at(const Camera& view, int width, int height, int x, int y);
    // Opens a scene file (asks first when there are unsaved changes).
    EditorOutcome open(const std::string& path);
    // Polls the scene file (every call; the caller paces it) and reloads it when it changed.
    EditorOutcome poll_file();
    // The window's close button or Ctrl+Q: true when it may close now; otherwise the question
    // is shown and the answer arrives as EditorOutcome::quit.
    bool request_close();
    // An edit of a panel (an undo step; edits with the same key, a drag, coalesce).
    EditorOutcome edit(const EditState& next, const std::string& key);

    // Draws the Scene panel (with the File section), the light markers, the question and the
    // error banner; call between ImGui::NewFrame() and ImGui::Render().
    EditorOutcome draw(const Camera& view, const ImagePlacement& image);
    // Ends a coalesced drag once no widget is active; call after every panel was drawn.
    void end_frame();

    // The selection mask for the displayed image; recomputed only when something changed, and
    // not while the view moves (`moving`), when it is cleared. True when it changed.
    bool update_mask(const Camera& view, int width, int height, bool moving);
    const SelectionMask& mask() const { return mask_.mask; }

    // The last status line ("saved ...", errors of save/open), for stdout.
    const std::string& status() const { return status_; }

private:
    enum class Pending { none, close, open };

    EditorOutcome after_history_change(const Camera& before);
    EditorOutcome save_to(const std::string& path);
    EditorOutcome open_now(const std::string& path);
    EditorOutcome draw_file_section();
    EditorOutcome draw_question();
    void remember(const std::string& path);
    void say(const std::string& text);

    SceneDocument doc_;
    ScenePanelState panel_;
    MaskCache mask_;
    bool mask_shown_ = false;
    FileStamp stamp_;
    std::string reload_error_;
    std::string recent_path_;
    std::vector<std::string> recent_;
    char open_path_[1024] = {};
    char save_path_[1024] = {};
    Pending pending_ = Pending::none;
    std::string pending_path_;
    bool ask_ = false;  // open the question popup in the next frame
    std::string status_;
};

}  // namespace rt

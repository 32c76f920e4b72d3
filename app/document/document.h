// The edit model of a scene document, without any window or GL: the scene and the render
// settings, the file it came from and the text last loaded or saved (the base), undo/redo as
// steps that hold what changed (scene_change.h; a continuous drag coalesces into one step), the
// dirty flag, save, and the file's changes on disk: a reload, or a merge with unsaved edits
// (merge.h). Every panel edits this one document and the renderer reads it; nothing is copied
// back. rt-preview, rt-shot and the tests drive it the same way. docs/editing.md has the model.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/merge.h"
#include "document/scene_change.h"
#include "lighting/prepared_scene.h"
#include "render/render.h"
#include "render/settings.h"
#include "scene/parser.h"
#include "scene/scene.h"
#include "scene/scene_visit.h"

namespace rt {

// The scene (what Save writes: every value the panels show that a .rt file holds, the ambient
// ratio and each light's brightness included) and the render settings a .rt file cannot hold
// (samples, radius, bias, sampler, brightness scale). The image size and thread count are the
// window's: the document keeps them at their defaults.
struct EditState {
    Scene scene;
    RenderSettings settings;
};

// One undo step: the scene's changed elements before and after, and the settings before and after.
struct EditStep {
    SceneChange change;
    RenderSettings settings_before, settings_after;
    std::uint64_t revision_before = 0, scene_revision_before = 0;
    std::uint64_t revision_after = 0, scene_revision_after = 0;
    bool merge = false;                // a merge with the file: its conflicts come back with a redo
    std::vector<Conflict> conflicts;   // the merge's
    std::optional<Conflict> resolved;  // "use theirs" of this conflict: it comes back with an undo
    std::size_t bytes = 0;             // change_bytes and the rest, for the history's cap
};

// The history keeps at most this many bytes of steps by default; past it the oldest steps go.
constexpr std::size_t kDefaultHistoryBytes = std::size_t(256) << 20;

struct SceneDocument {
    EditState state;
    // state.scene, prepared for rendering. With `pause_readers` set, an edit of a few objects
    // changes it in place (update_prepared_scene) instead of preparing the scene anew.
    std::shared_ptr<PreparedScene> lit;
    // Stops every reader of `lit` on other threads and returns (ProgressiveRenderer::pause); the
    // caller restarts them after the edit. Unset, edits never change `lit` in place.
    std::function<void()> pause_readers;
    std::string path;       // where it was loaded from or last saved to
    std::string file_text;  // the text last loaded or saved: the base of a merge
    Camera file_camera;     // the camera of that text
    // False when the file did not load (unloaded_document): the scene is a placeholder, and
    // nothing is saved over the file unless edited.
    bool loaded = true;
    // Where file_text's elements stand (the scene doctor's lines and columns), good while no
    // element was added or deleted since the text was read or written: layout_revision grows with
    // each change that adds or deletes, file_layout_revision is its value then. Null: not known.
    std::shared_ptr<const ScenePlaces> file_places;
    std::uint64_t layout_revision = 0, file_layout_revision = 0;

    std::deque<EditStep> undo, redo;
    std::size_t history_bytes = 0;  // of the steps in undo and redo
    std::size_t history_cap = kDefaultHistoryBytes;
    std::size_t dropped_steps = 0;    // steps the cap has dropped, oldest first
    std::vector<Conflict> conflicts;  // of the last merges, until the user settles them

    std::uint64_t revision = 0;        // of the current state; equal revisions are equal states
    std::uint64_t scene_revision = 0;  // of the current scene; equal revisions are equal scenes
    std::uint64_t saved_revision = 0;  // the scene_revision of the scene on disk
    std::uint64_t next_revision = 1;
    std::string open_key;  // the continuous edit in progress (a slider being dragged), "" none
};

// Reads and prepares the scene file. Throws SceneError: file:line:column for a file that does not
// parse or a bump map that does not load; "file: does not exist", "is a directory", "is empty".
SceneDocument open_document(const std::string& path, const RenderSettings& settings);

// A document for a file that did not load (rt-preview opens its window anyway): an empty scene
// (ambient, camera and one light, nothing to see), loaded = false. A later reload of the file
// that parses replaces it (merged with any edits made meanwhile).
SceneDocument unloaded_document(const std::string& path, const RenderSettings& settings);

// Whether the scene differs from the file on disk (render settings are not saved in it).
bool is_dirty(const SceneDocument& doc);

// Makes `change` (its hunks' `before` as the document has them) as one undo step. The changed
// elements go through the writer and the parser (so they are exactly what a save reads back:
// directions normalised as the parser does), and the scene is prepared for rendering; a change the
// parser or a bump map rejects changes nothing and the message is returned. When it replaces no
// more than kInPlaceObjects objects (adding or deleting none, and changing no bump path) and
// `pause_readers` is set, the prepared scene is updated in place: an edit of one object of a million
// costs milliseconds, not a rebuild. Changes with the same non-empty `key` coalesce into one step
// until end_edit (a drag of one field stays a step of one element). Returns "" on success (also
// when the change changes nothing).
constexpr std::size_t kInPlaceObjects = 64;
std::string apply_change(SceneDocument& doc, SceneChange change, const std::string& key = {});

// apply_change of what turns the current state into `next` (diff_scenes), with `next`'s render
// settings; `next.settings`' image size and threads are ignored.
std::string apply_edit(SceneDocument& doc, EditState next, const std::string& key = {});

// An edit of the render settings, the ambient light, the camera, the lights and at most one
// object (`object`, or none): what a field or slider of the panels makes.
struct SmallEdit {
    SceneItem object;
    std::function<void(EditState&)> apply;  // makes the change in a state
};

// apply_edit(doc, the state changed by `edit`, key), with nothing the size of the scene copied
// or compared: `edit` runs on the document's state and the values it may touch are compared.
std::string apply_small_edit(SceneDocument& doc, const SmallEdit& edit, const std::string& key);

// Ends the continuous edit in progress: the next edit is a new undo step.
void end_edit(SceneDocument& doc);

// Takes back the newest step (redo: makes the newest undone one again). `selection`, when given,
// follows the elements as their indices move; an element the step brings back (the undo of a
// delete, the redo of an add) becomes the selection. False, with nothing changed, when there is
// no step or its scene no longer prepares (a bump map gone since).
bool undo(SceneDocument& doc, SceneItem* selection = nullptr);
bool redo(SceneDocument& doc, SceneItem* selection = nullptr);

// Settles conflict `index` of doc.conflicts: theirs' version as one undo step, or ours (nothing
// changes). Returns "" or why theirs could not be taken (the conflict stays then).
std::string resolve_conflict(SceneDocument& doc, std::size_t index, bool use_theirs);

// The text a save would write now: the file's own layout with the changed elements rewritten.
std::string document_text(const SceneDocument& doc);

// Writes the scene to `path` atomically (see save_text_atomic) and makes it the document's file.
// The file's own layout is kept (write_keeping_layout). Saved into another folder, relative bump
// map paths are rewritten for the new file (rebased_bump_path; in the undo steps too), so it
// loads from any working directory. Throws std::runtime_error; on failure the document is
// unchanged.
void save_document(SceneDocument& doc, const std::string& path);

struct ReloadResult {
    bool changed = false;         // the scene changed
    bool camera_changed = false;  // the scene's camera changed (the view follows it)
    bool merged = false;          // there were unsaved edits: the file's change was merged with them
    std::size_t conflicts = 0;    // elements the merge left for the user to settle
    std::string error;            // "file:line:column: message"; the last good scene is kept
};

// Re-reads the document's file after it changed on disk. Text equal to the base changes nothing;
// a file that no longer parses keeps the current state. Without unsaved edits the file's scene
// becomes the document's (one undo step, and the document is clean); with them, the file's
// change is merged with them (merge_scenes: one undo step, conflicts in doc.conflicts, ours kept).
// Either way the file's text becomes the base. `selection` follows the elements, as in undo.
ReloadResult reload_document(SceneDocument& doc, SceneItem* selection = nullptr);
// The same with the file's text given (rt-shot's --reload-from, tests).
ReloadResult reload_document_text(SceneDocument& doc, const std::string& text,
                                  SceneItem* selection = nullptr);

// The settings a render of the document uses in a window of `window`'s size and threads.
RenderSettings render_settings(const SceneDocument& doc, const RenderSettings& window);

// Applies "name=value" assignments (--set) as one edit: scene fields (ambient, brightness.N) to
// the scene, render settings to the document's settings, and the image size and threads to
// `window`. Returns "" or the first error (nothing is applied then).
std::string apply_assignments(SceneDocument& doc, RenderSettings& window,
                              const std::vector<std::string>& sets);

}  // namespace rt

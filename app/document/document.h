// The edit model of a scene document, without any window or GL: the scene and the render
// settings, the file it came from, undo/redo as whole-state snapshots (a continuous slider drag
// coalesces into one step), the dirty flag, save and hot reload. Every panel edits this one
// document and the renderer reads it; nothing is copied back. rt-preview, rt-shot and the tests
// drive it the same way.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lighting/lit_scene.h"
#include "render/pick.h"
#include "render/render.h"
#include "render/settings.h"
#include "scene/scene.h"

namespace rt {

// What undo and redo restore: the scene (what Save writes: every value the panels show that a
// .rt file holds, the ambient ratio and each light's brightness included) and the render
// settings a .rt file cannot hold (samples, radius, bias, sampler, brightness scale). The image
// size and thread count are the window's: the document keeps them at their defaults.
struct EditState {
    Scene scene;
    RenderSettings settings;
};

struct SceneDocument {
    EditState state;
    // state.scene, prepared for rendering. With `pause_readers` set, an edit of a few objects
    // changes it in place (update_lit_scene) instead of preparing the scene anew.
    std::shared_ptr<LitScene> lit;
    // Stops every reader of `lit` on other threads and returns (ProgressiveRenderer::pause); the
    // caller restarts them after the edit. Unset, edits never change `lit` in place.
    std::function<void()> pause_readers;
    std::string path;       // where it was loaded from or last saved to
    std::string file_text;  // the text last loaded or saved
    Camera file_camera;     // the camera of that text

    struct Step {
        EditState state;
        std::shared_ptr<LitScene> lit;  // null once the current one was changed in place since
        std::uint64_t revision = 0, scene_revision = 0;
    };
    std::vector<Step> undo, redo;
    std::uint64_t revision = 0;        // of the current state; equal revisions are equal states
    std::uint64_t scene_revision = 0;  // of the current scene; equal revisions are equal scenes
    std::uint64_t saved_revision = 0;  // the scene_revision of the scene on disk
    std::uint64_t next_revision = 1;
    std::string open_key;  // the continuous edit in progress (a slider being dragged), "" none
};

// Reads and prepares the scene file. Throws SceneError (file:line:column) when it does not parse
// or a bump map does not load.
SceneDocument open_document(const std::string& path, const RenderSettings& settings);

// Whether the scene differs from the file on disk (render settings are not saved in it).
bool is_dirty(const SceneDocument& doc);

// Makes `next` the current state as one undo step. The scene goes through the writer and the
// parser (so it is exactly what a save reads back: directions normalised as the parser does) and
// is prepared for rendering; a scene the parser or a bump map rejects changes nothing and the
// message is returned. When no more than kInPlaceObjects objects changed (and no count or bump
// path), only they and the lights, ambient and camera go through the writer and the parser, and
// with `pause_readers` set the lit scene is updated in place: an edit of one object of a million
// costs milliseconds, not a rebuild. `next.settings`' image size and threads are ignored. Edits with the same
// non-empty `key` coalesce into one step until end_edit. Returns "" on success (also when `next`
// equals the current state).
constexpr std::size_t kInPlaceObjects = 64;
std::string apply_edit(SceneDocument& doc, EditState next, const std::string& key = {});

// An edit of the render settings, the ambient light, the camera, the lights and at most one
// object (`object`, or none): what a field or slider of the panels makes.
struct SmallEdit {
    SceneItem object;
    std::function<void(EditState&)> apply;  // makes the change in a state
};

// apply_edit(doc, the state changed by `edit`, key), except that an edit which coalesces with the
// open one changes the current state and the lit scene in place: nothing the size of the scene is
// copied or compared (at a million objects a copy and the comparisons took a tenth of a second
// each frame of a drag). The first edit of a key copies the state into its undo step as before.
std::string apply_small_edit(SceneDocument& doc, const SmallEdit& edit, const std::string& key);

// Ends the continuous edit in progress: the next edit is a new undo step.
void end_edit(SceneDocument& doc);

bool undo(SceneDocument& doc);
bool redo(SceneDocument& doc);

// The text a save would write now: the file's own layout with the changed elements rewritten.
std::string document_text(const SceneDocument& doc);

// Writes the scene to `path` atomically (see save_text_atomic) and makes it the document's file.
// The file's own layout is kept: comments, blank lines and the spacing of every unchanged element
// line stay as they were; changed elements are written by the writer, new ones appended.
// Throws std::runtime_error; on failure the document is unchanged.
void save_document(SceneDocument& doc, const std::string& path);

struct ReloadResult {
    bool changed = false;         // the scene was replaced
    bool camera_changed = false;  // the file's camera line differs from the last loaded one
    std::string error;            // "file:line:column: message"; the last good scene is kept
};

// Re-reads the document's file after it changed on disk. Text equal to the last loaded or saved
// text changes nothing; a file that no longer parses keeps the current state. A new scene is one
// undo step (so unsaved edits can be brought back) and leaves the document clean.
ReloadResult reload_document(SceneDocument& doc);
// The same with the file's text given (rt-shot's --reload-from, tests).
ReloadResult reload_document_text(SceneDocument& doc, const std::string& text);

// The settings a render of the document uses in a window of `window`'s size and threads.
RenderSettings render_settings(const SceneDocument& doc, const RenderSettings& window);

// Applies "name=value" assignments (--set) as one edit: scene fields (ambient, brightness.N) to
// the scene, render settings to the document's settings, and the image size and threads to
// `window`. Returns "" or the first error (nothing is applied then).
std::string apply_assignments(SceneDocument& doc, RenderSettings& window,
                              const std::vector<std::string>& sets);

// ---- Structural edits, applied to a state before apply_edit ----------------------------------

// A new object of `kind` (sphere, plane, cylinder, cone) or light, placed where the view's centre
// ray meets the scene `lit` (the state's scene, prepared): off the surface along its normal by
// the new item's size, so it never lands inside or on top of another; 8 units ahead when the ray
// meets nothing. A light never lands inside a closed object. Coordinates are rounded to the
// digits the Scene panel shows. Returns the new item.
SceneItem add_item(EditState& state, ItemKind kind, const Camera& view, const LitScene& lit);

// Removes an object or light; "" on success, else why not (the format needs one light; a scene
// without objects is valid and renders the background).
std::string remove_item(EditState& state, SceneItem item);

// Whether `item` names an existing element of `scene` (ambient and camera always exist).
bool item_exists(const Scene& scene, SceneItem item);

// "sphere 2", "light 0", "camera", ...
std::string item_label(SceneItem item);
// "sphere.2", "light.0", "camera", ...: the prefix of its widgets' names in the Scene panel.
std::string item_key(SceneItem item);

// Reads "sphere:2", "light:0", "camera" or "ambient" (rt-shot's --select); none when malformed.
SceneItem parse_item(const std::string& text);

// Keeps the selection mask in step with the selection, the scene and the view; recomputing it
// costs one primary ray per pixel inside the object's projected bounds.
struct MaskCache {
    SceneItem item;
    std::shared_ptr<const LitScene> lit;  // held, so a new scene never reuses its address
    std::uint64_t scene_revision = 0;     // a lit scene changed in place keeps its address
    Camera camera;
    int width = 0, height = 0;
    SelectionMask mask;
};

// Recomputes the mask when anything it depends on changed; returns whether it did.
bool update_mask(MaskCache& cache, const std::shared_ptr<const LitScene>& lit, std::uint64_t scene_revision,
                 SceneItem item, const Camera& camera, int width, int height);

}  // namespace rt

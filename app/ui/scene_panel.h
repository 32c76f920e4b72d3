// The Scene panel (ImGui), shared by rt-preview and rt-shot: lists the ambient light, the camera,
// every light and object; selects one (as a click in the image does); edits its fields within
// the parser's ranges; adds and deletes objects and lights. Also the overlays that go with it:
// light markers and the reload error banner. The panel never changes the document itself: it
// returns the edit for apply_small_edit or the change for apply_change, so every edit is one
// undo step.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "document/document.h"
#include "render/pick.h"
#include "ui/layout.h"
#include "ui/widget_rects.h"

namespace rt {

struct ScenePanelState {
    SceneItem selected;               // the item whose fields show
    std::vector<SceneItem> others;    // selected with it by Shift+click (document/selection.h)
    std::uint64_t others_layout = 0;  // the document's layout_revision they name items of
    SceneItem scrolled_to;            // the list entry last brought into view
    std::string message;              // why the last edit was refused, shown until the next edit
    // A direction being dragged or typed keeps its raw value here (the scene holds it
    // normalised); `direction_id` names the widget, 0 none.
    unsigned direction_id = 0;
    double direction[3] = {0, 0, 1};
    unsigned bump_id = 0;  // the bump path field being typed in, 0 none
    char bump_path[512] = {};
    // The list's filter field, and the rows it keeps (ui/scene_list.h) for that text at the
    // document's revision; no text: every row.
    char filter[64] = {};
    std::string filtered_text;
    std::uint64_t filtered_revision = 0;
    std::vector<std::size_t> filtered_rows;
};

struct ScenePanelResult {
    bool edited = false;    // `change` (when set), else `structure`, is the edit to apply
    SmallEdit change;       // a field of the selected item
    SceneChange structure;  // an item added or deleted
    std::string key;        // coalescing key ("" for a one-off edit)
};

// Where the image is on screen (ImGui coordinates, origin top-left): screen = origin + pixel * scale.
struct ImagePlacement {
    float x = 0, y = 0, scale = 1;
    int width = 0, height = 0;  // image pixels
};

// Draws the panel's contents into the current ImGui window: the list and its add and delete
// buttons, then `between` (the editor's warnings), then the selection's fields, so that what
// `between` draws never moves when the selection changes. `view` is the camera the image shows
// (for "use the view as the scene camera" and where new items go).
// Every widget's frame goes to `rects` (ui/widget_rects.h) under the selection's item_key.
ScenePanelResult draw_scene_panel(ScenePanelState& panel, const SceneDocument& doc, const Camera& view,
                                  WidgetRects& rects, const std::function<void()>& between);

// Small circles where the lights are, the selected one highlighted (lights are points, so this
// is what there is to click on).
void draw_light_markers(const SceneDocument& doc, const Camera& view, const ImagePlacement& image,
                        const std::vector<SceneItem>& selected);

// The reload error (file:line:column: message) across the bottom of the viewport; nothing when
// `error` is empty. `loaded`: a last good scene is shown (else nothing is).
void draw_error_banner(const std::string& error, const PixelRect& viewport, bool loaded);

// The pick radius around a light marker, in screen pixels.
constexpr float kLightMarkerRadius = 7.0f;

}  // namespace rt

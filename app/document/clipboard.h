// Copy, paste and duplicate as .rt text and scene changes, without any window: Copy writes
// elements as a save does, Paste reads .rt lines with the real parser (as a fragment: no element is
// required) and adds them, Duplicate adds copies beside the originals. The document makes each
// change as one undo step (apply_change); the window moves the text to and from the system
// clipboard. docs/editing.md describes what the user sees.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "document/scene_change.h"
#include "document/structural_edits.h"
#include "lighting/prepared_scene.h"
#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

// The writer's lines (scene/writer.h) of `items` (objects, lights, the camera, the ambient light),
// in the order given; items the scene does not have are left out.
std::string copied_text(const Scene& scene, const std::vector<SceneItem>& items);

// A change that adds elements, and the elements it adds (or replaces: a pasted A or C line) in the
// scene it makes: the ambient light and the camera first, then the lights and objects in ItemKind
// order, each kind by increasing index.
struct Addition {
    SceneChange change;
    std::vector<SceneItem> items;
};

// Where a paste of objects goes: where the centre ray of `view` meets `lit` (the scene, prepared).
struct PasteTarget {
    Camera view;
    const PreparedScene* lit = nullptr;
};

// The name of the clipboard's text in messages, and what an empty one says.
inline constexpr const char* kClipboardName = "clipboard";
inline constexpr const char* kEmptyClipboard = "holds no .rt lines";

// The change that adds the .rt lines of `text` to `scene`: its lights and objects at the end of
// their lists, an A or C line in place of the scene's ambient light or camera. With a target, the
// objects move as a group so that their bounds' centre lands where adding() would put an item of
// their bounding radius (document.h, placement), the lights with them, each position rounded to
// the Scene panel's digits; lines without objects go as given, as does everything without a
// target. Throws SceneError: "clipboard:LINE:COLUMN: message" (the parser's), or
// "clipboard: holds no .rt lines" for text of blanks and comments.
Addition pasting(const Scene& scene, std::string_view text, const std::optional<PasteTarget>& target);

// The change that appends a copy of each of `items` that is a light or an object, moved as a group
// along the right vector of `view` (render/camera.h) by the group's extent along it, so the copies
// sit beside the originals; a group without extent (lights, planes) moves one unit. Positions are
// rounded to the Scene panel's digits. A plane's copy moves along the right vector too: when that
// lies in the plane, the copy coincides with it. Returns "" or why nothing can be duplicated.
std::string duplicating(const Scene& scene, const std::vector<SceneItem>& items, const Camera& view,
                        Addition& out);

}  // namespace rt

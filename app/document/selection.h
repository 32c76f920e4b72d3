// Several items selected at once (Shift+click in the list or the image): the panel's item, whose
// fields show and whose gizmo the image draws, and the others; and the changes that act on all.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "document/scene_change.h"

namespace rt {

// Shift+click on `item`: it becomes the panel's item (`primary`) and the one before joins
// `others`; when it was selected already it leaves the selection (the last of the others, if
// any, becomes the panel's item). Only lights and objects gather: Shift+click on the camera or
// the ambient light selects it alone.
void toggle_selection(SceneItem& primary, std::vector<SceneItem>& others, SceneItem item);

// The panel's item first, then the others; none of them `none`.
std::vector<SceneItem> selected_items(SceneItem primary, const std::vector<SceneItem>& others);

// The change that deletes every item (lights and objects); "" or why not, and nothing then: the
// scene must keep a light, and the camera and ambient light stay.
std::string removing_all(const Scene& scene, const std::vector<SceneItem>& items, SceneChange& change);

// The hunk that replaces light or object `item` by what `edit` makes of it: `edit` gets a scene
// holding only a copy of it, at index 0 of its kind's list (so nothing the size of the scene is
// copied).
Hunk edited_element(const Scene& scene, SceneItem item, const std::function<void(Scene&, SceneItem)>& edit);

}  // namespace rt

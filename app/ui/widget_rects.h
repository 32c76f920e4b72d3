// Where each named widget of the panels was drawn in the last frame (ImGui screen coordinates,
// origin top-left), so that scripted input (rt-shot) and tests drive the real widgets. Names:
// "samples" and "brightness.0" (the parameter table's), "sphere.0.centre.x", "light.1.colour.g",
// "camera.fov", "add.sphere", "delete", "list.cone.0", ...
#pragma once

#include <map>
#include <string>

namespace rt {

struct UiRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool operator==(const UiRect&) const = default;
};

using WidgetRects = std::map<std::string, UiRect>;

// The rect of the next widget's frame, before it is drawn (without its label).
UiRect next_item_frame();

// Notes the last ImGui item under `name`.
void note_item(WidgetRects& rects, const std::string& name);

// Notes the fields of a multi-component widget whose frame (before drawing) was `frame`, as
// name.x, name.y, name.z for a vector or name.r, name.g, name.b for a colour; a colour's fields
// leave room for its swatch, as ImGui lays them out.
void note_vector(WidgetRects& rects, const std::string& name, const UiRect& frame, int components);
void note_colour(WidgetRects& rects, const std::string& name, const UiRect& frame);

}  // namespace rt

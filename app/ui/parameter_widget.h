// Panel widgets made from the parameter table (scene/parameters.h): a slider spans the
// parameter's slider range on its scale, shows the parameter's digits, and rounds an edit to
// them, so the document holds exactly what the field shows and a save writes.
#pragma once

#include "scene/parameters.h"
#include "ui/widget_rects.h"

namespace rt {

// A slider for `value`; its frame is noted in `rect` before drawing (scripted input finds it
// there). The value's text sits beside the grab rather than under it. True when edited.
bool parameter_slider(const Parameter& p, const char* label, double& value, UiRect& rect);

// A drag field (or three) for `value` within the parameter's hard range, shown and rounded to its
// digits; `speed` is the change per pixel dragged. True when edited.
bool parameter_drag(const Parameter& p, const char* label, double* value, int components, float speed);

}  // namespace rt

#include "mouse_script.h"

namespace rt {

MouseFrame DragScript::next(const std::map<std::string, UiRect>& rects) {
    MouseFrame m;
    if (done()) return m;
    const SliderDrag& d = drags_[drag_];
    if (step_ == 0) {
        const auto it = rects.find(d.name);
        if (it == rects.end()) {
            std::string names;
            for (const auto& [name, rect] : rects) names += (names.empty() ? "" : ", ") + name;
            throw cli::UsageError("--drag-slider: expected a slider of the panel (" + names + "), found '" + d.name +
                                 "'");
        }
        rect_ = it->second;  // the panel has a fixed layout, so the rect holds for the whole drag
    }
    const float cy = 0.5f * (rect_.y0 + rect_.y1);
    const float press_x = rect_.x0 + 2.0f;
    const float release_x = rect_.x0 + d.fraction * (rect_.x1 - rect_.x0);
    switch (step_) {
        case 0: m = {press_x, cy, false}; break;    // hover first: ImGui needs the item hovered
        case 1: m = {press_x, cy, true}; break;     // press (the value jumps to the left end)
        case 2: m = {release_x, cy, true}; break;   // drag
        case 3: m = {release_x, cy, true}; break;   // hold one frame at the target
        default: m = {release_x, cy, false}; break; // release
    }
    if (++step_ > 4) {
        step_ = 0;
        ++drag_;
    }
    return m;
}

}  // namespace rt

// Scripted input for rt-shot: drives the real widgets of the panels (found by name in the last
// frame, ui/widget_rects.h) through ImGui's mouse and keyboard state, one step per frame, so a
// test exercises the same code path as a user.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ui/widget_rects.h"

namespace rt {

struct ScriptStep {
    enum class Kind { drag_slider, type, click };
    Kind kind = Kind::click;
    std::string widget{};   // a widget's name
    float fraction = 0.0f;  // drag_slider: where to release, as a fraction of its width
    std::string text{};     // type: what to type (then Return)
};

// One frame's input. `key` is pressed in this frame and released in the next.
struct ScriptFrame {
    float x = -1e30f, y = -1e30f;  // far outside: no hover
    bool down = false;
    bool ctrl = false;
    enum class Key { none, select_all, enter } key = Key::none;
    std::string chars{};
};

class InputScript {
public:
    explicit InputScript(std::vector<ScriptStep> steps) : steps_(std::move(steps)) {}

    // The input of the next frame, given the widgets of the frame just drawn. A step's frames are
    // planned when it starts: drag a slider (hover its left end, press, move, hold, release);
    // type into a field (Ctrl+click, which opens any ImGui field for text, select all, type,
    // Return); click. Throws cli::UsageError naming the widgets there are when one is missing.
    ScriptFrame next(const WidgetRects& widgets);
    bool done() const { return step_ >= steps_.size() && planned_.empty(); }

private:
    std::vector<ScriptStep> steps_;
    std::size_t step_ = 0;
    std::vector<ScriptFrame> planned_;  // the current step's remaining frames, last first
};

}  // namespace rt

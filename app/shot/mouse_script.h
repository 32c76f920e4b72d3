// Scripted mouse input for rt-shot: drags sliders of the real Controls panel through ImGui's
// mouse state, one step per frame, so a test exercises the same code path as a user.
#pragma once

#include "options.h"
#include "ui/controls.h"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace rt {

struct MouseFrame {
    float x = -1e30f, y = -1e30f;  // far outside: no hover
    bool down = false;
};

class DragScript {
public:
    explicit DragScript(std::vector<SliderDrag> drags) : drags_(std::move(drags)) {}

    // The mouse for the next frame, given the slider rects of the frame just drawn. Per drag:
    // hover the slider's left end, press, move to the fraction of its width, hold, release.
    // Throws cli::UsageError when a named slider is not on the panel.
    MouseFrame next(const std::map<std::string, UiRect>& rects);

    bool done() const { return drag_ >= drags_.size(); }

private:
    std::vector<SliderDrag> drags_;
    std::size_t drag_ = 0;
    int step_ = 0;
    UiRect rect_;
};

}  // namespace rt

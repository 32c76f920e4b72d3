#include "input_script.h"

#include <algorithm>

#include "cli/options.h"

namespace rt {
namespace {

std::vector<ScriptFrame> plan(const ScriptStep& s, const UiRect& r) {
    const float cx = 0.5f * (r.x0 + r.x1), cy = 0.5f * (r.y0 + r.y1);
    using Key = ScriptFrame::Key;
    switch (s.kind) {
        case ScriptStep::Kind::drag_slider: {
            const float press = r.x0 + 2.0f, release = r.x0 + s.fraction * (r.x1 - r.x0);
            return {{press, cy},            // hover first: ImGui needs the item hovered
                    {press, cy, true},      // press (the value jumps to the left end)
                    {release, cy, true},    // drag
                    {release, cy, true},    // hold one frame at the target
                    {release, cy, false}};  // release
        }
        case ScriptStep::Kind::type:
            return {{cx, cy},
                    {cx, cy, true, true},  // Ctrl+click: text entry in any ImGui field
                    {cx, cy, false, true},
                    {cx, cy, false, true, Key::select_all},
                    {cx, cy},
                    {cx, cy, false, false, Key::none, s.text},
                    {cx, cy, false, false, Key::enter},
                    {cx, cy}};
        case ScriptStep::Kind::click:
            break;
    }
    return {{cx, cy}, {cx, cy, true}, {cx, cy, false}};
}

}  // namespace

ScriptFrame InputScript::next(const WidgetRects& widgets) {
    if (planned_.empty() && step_ < steps_.size()) {
        const ScriptStep& s = steps_[step_++];
        const auto it = widgets.find(s.widget);
        if (it == widgets.end()) {
            std::string names;
            for (const auto& [name, rect] : widgets) names += (names.empty() ? "" : ", ") + name;
            throw cli::UsageError("expected a widget of the panels (" + names + "), found '" + s.widget +
                                  "'");
        }
        planned_ = plan(s, it->second);
        planned_.push_back({});  // the pointer leaves: nothing stays hovered
        std::reverse(planned_.begin(), planned_.end());
    }
    if (planned_.empty()) return {};
    ScriptFrame f = std::move(planned_.back());
    planned_.pop_back();
    return f;
}

}  // namespace rt

#include "ui/layout.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace rt {

LayoutFrame arrange(const Layout& layout, int width, int height, float scale, bool has_right) {
    LayoutFrame f;
    const float w = float(std::max(width, 1)), strip = kStripWidth * scale;
    if (!layout.ui_hidden) {
        const float keep = std::max(kMinViewportWidth * scale, kMinViewportShare * w);
        const float least = kMinPanelWidth * scale;
        f.left_open = !layout.left.collapsed;
        f.right_open = has_right && !layout.right.collapsed;
        float left = layout.left.width * scale, right = layout.right.width * scale;
        auto room = [&] {
            return w - (f.left_open ? left : strip) - (has_right ? (f.right_open ? right : strip) : 0.0f);
        };
        // The panel expanded or resized earlier gives way first.
        bool* const open[2] = {layout.left_last ? &f.right_open : &f.left_open,
                               layout.left_last ? &f.left_open : &f.right_open};
        float* const size[2] = {layout.left_last ? &right : &left, layout.left_last ? &left : &right};
        auto shrink = [&](int i, float to) {
            if (*open[i] && room() < keep) *size[i] = std::max(to, *size[i] - (keep - room()));
        };
        // Both shrink to their minimum before either collapses; a collapse gives the other its
        // width back, as far as it fits.
        const float wanted = (layout.left_last ? layout.left.width : layout.right.width) * scale;
        shrink(0, least);
        shrink(1, least);
        if (*open[0] && room() < keep) {
            *open[0] = false;
            if (*open[1]) *size[1] = std::min(wanted, *size[1] + std::max(0.0f, room() - keep));
        }
        if (*open[1] && room() < keep) *open[1] = false;
        const float other_left = has_right ? (f.right_open ? least : strip) : 0.0f,
                    other_right = f.left_open ? least : strip;
        f.left_max = std::max(least, w - keep - other_left);
        f.right_max = std::max(least, w - keep - other_right);
        f.left = f.left_open ? left : strip;
        f.right = has_right ? (f.right_open ? right : strip) : 0.0f;
        // A window narrower than the strips themselves: the image still gets a column.
        if (f.left + f.right >= w) f.left = f.right = 0.0f;
    }
    const int x0 = int(std::lround(f.left)), x1 = std::max(x0 + 1, int(std::lround(w - f.right)));
    f.viewport = {x0, 0, x1 - x0, std::max(height, 1)};
    return f;
}

std::string layout_text(const Layout& l) {
    std::ostringstream out;
    out << "left_width=" << l.left.width << "\nleft_collapsed=" << l.left.collapsed
        << "\nright_width=" << l.right.width << "\nright_collapsed=" << l.right.collapsed
        << "\nui_hidden=" << l.ui_hidden << "\n";
    return out.str();
}

void read_layout(const std::string& text, Layout& l) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos) continue;
        const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
        float number = 0.0f;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), number);
        if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(number)) continue;
        const float width = std::clamp(number, kMinPanelWidth, kMaxPanelWidth);
        if (key == "left_width") l.left.width = width;
        if (key == "right_width") l.right.width = width;
        if (key == "left_collapsed") l.left.collapsed = number != 0.0f;
        if (key == "right_collapsed") l.right.collapsed = number != 0.0f;
        if (key == "ui_hidden") l.ui_hidden = number != 0.0f;
    }
}

}  // namespace rt

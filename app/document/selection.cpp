#include "document/selection.h"

#include <algorithm>

#include "document/document.h"
#include "document/structural_edits.h"

namespace rt {

void toggle_selection(SceneItem& primary, std::vector<SceneItem>& others, SceneItem item) {
    if (!is_light_or_object(item.kind) || !is_light_or_object(primary.kind)) {
        primary = item;
        others.clear();
        return;
    }
    if (item == primary) {
        primary = others.empty() ? SceneItem{} : others.back();
        if (!others.empty()) others.pop_back();
        return;
    }
    if (const auto at = std::find(others.begin(), others.end(), item); at != others.end()) {
        others.erase(at);
        return;
    }
    others.push_back(primary);
    primary = item;
}

std::vector<SceneItem> selected_items(SceneItem primary, const std::vector<SceneItem>& others) {
    std::vector<SceneItem> out;
    if (primary.kind != ItemKind::none) out.push_back(primary);
    for (const SceneItem& i : others)
        if (i.kind != ItemKind::none && i != primary) out.push_back(i);
    return out;
}

std::string removing_all(const Scene& scene, const std::vector<SceneItem>& items, SceneChange& change) {
    std::vector<SceneItem> sorted = items;
    // By kind, then from the back of each list, so every hunk's index is still the item's.
    std::sort(sorted.begin(), sorted.end(), [](SceneItem a, SceneItem b) {
        return a.kind != b.kind ? a.kind < b.kind : a.index > b.index;
    });
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    const auto lights =
        std::count_if(sorted.begin(), sorted.end(), [](SceneItem i) { return i.kind == ItemKind::light; });
    if (lights > 0 && std::size_t(lights) >= scene.lights.size()) return "a scene needs at least one light";
    SceneChange out;
    for (const SceneItem& item : sorted) {
        const std::string why = removing(scene, item, out);
        if (!why.empty()) return why;
    }
    change = std::move(out);
    return {};
}

Hunk edited_element(const Scene& scene, SceneItem item, const std::function<void(Scene&, SceneItem)>& edit) {
    Hunk out;
    with_type(item.kind, [&](auto t) {
        using T = decltype(t);
        if constexpr (kIsList<T>) {
            const T& old = elements<T>(scene).at(item.index);
            Scene one;
            elements<T>(one).push_back(old);
            edit(one, {item.kind, 0});
            out = make_hunk<T>(item.index, {old}, {elements<T>(one)[0]});
        }
    });
    return out;
}

}  // namespace rt

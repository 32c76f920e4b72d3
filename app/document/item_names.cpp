#include "document/item_names.h"

#include <algorithm>
#include <charconv>

namespace rt {

std::string item_label(SceneItem item) {
    const std::string name = kind_name(item.kind);
    if (item.kind == ItemKind::none || is_single(item.kind)) return name;
    return name + " " + std::to_string(item.index);
}

std::string item_key(SceneItem item) {
    std::string key = item_label(item);
    std::replace(key.begin(), key.end(), ' ', '.');
    return key;
}

SceneItem parse_item(const std::string& text) {
    const std::size_t colon = text.find(':');
    const std::string name = text.substr(0, colon);
    for (const ElementKind& k : kElementKinds) {
        if (name != k.name) continue;
        const ItemKind kind = k.kind;
        const bool single = is_single(kind);
        if (single) return colon == std::string::npos ? SceneItem{kind, 0} : SceneItem{};
        if (colon == std::string::npos) return {};
        const std::string digits = text.substr(colon + 1);
        std::size_t index = 0;
        const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
        if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size()) return {};
        return {kind, index};
    }
    return {};
}

}  // namespace rt

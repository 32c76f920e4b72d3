#include "ui/scene_list.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>

namespace rt {

namespace {

std::string colour_text(const Color8& c) {
    char text[32];
    std::snprintf(text, sizeof text, "%d,%d,%d", c.r, c.g, c.b);
    return text;
}

const Color8* colour_of(const Scene& s, SceneItem item) {
    const std::size_t i = item.index;
    switch (item.kind) {
        case ItemKind::ambient:
            return &s.ambient.color;
        case ItemKind::light:
            return &s.lights[i].color;
        case ItemKind::sphere:
            return &s.spheres[i].color;
        case ItemKind::plane:
            return &s.planes[i].color;
        case ItemKind::cylinder:
            return &s.cylinders[i].color;
        case ItemKind::cone:
            return &s.cones[i].color;
        default:
            return nullptr;
    }
}

// The words a row is found by: its label's, and its kind's identifier in the file, in lower case.
struct KindWords {
    ItemKind kind;
    std::string_view name, id;
};
constexpr KindWords kWords[] = {{ItemKind::ambient, "ambient", "a"}, {ItemKind::camera, "camera", "c"},
                                {ItemKind::light, "light", "l"},     {ItemKind::sphere, "sphere", "sp"},
                                {ItemKind::plane, "plane", "pl"},    {ItemKind::cylinder, "cylinder", "cy"},
                                {ItemKind::cone, "cone", "co"}};

const KindWords& words_of(ItemKind kind) {
    return *std::find_if(std::begin(kWords), std::end(kWords),
                         [&](const KindWords& w) { return w.kind == kind; });
}

// Whether `text` starts `word` + " " + `digits`, given that it is longer than `word`.
bool starts_labelled(std::string_view text, std::string_view word, std::string_view digits) {
    return text.starts_with(word) && text[word.size()] == ' ' &&
           digits.starts_with(text.substr(word.size() + 1));
}

// Whether `text` starts the row of `item` in ways that depend on its index or colour.
bool row_matches(std::string_view text, const KindWords& w, SceneItem item, const Color8* colour) {
    char digits[24];
    const std::string_view index(
        digits, std::size_t(std::to_chars(digits, digits + sizeof digits, item.index).ptr - digits));
    const bool indexed = item.kind != ItemKind::ambient && item.kind != ItemKind::camera;
    if (indexed &&
        (index.starts_with(text) || (text.size() > w.name.size() && starts_labelled(text, w.name, index)) ||
         (text.size() > w.id.size() && starts_labelled(text, w.id, index))))
        return true;
    if (!colour) return false;
    char c[16];
    char* end = std::to_chars(c, c + 4, colour->r).ptr;
    *end++ = ',';
    end = std::to_chars(end, end + 4, colour->g).ptr;
    *end++ = ',';
    end = std::to_chars(end, end + 4, colour->b).ptr;
    return std::string_view(c, std::size_t(end - c)).starts_with(text);
}

}  // namespace

std::size_t ListRows::count() const {
    return 2 + s.lights.size() + s.spheres.size() + s.planes.size() + s.cylinders.size() + s.cones.size();
}

std::array<std::pair<ItemKind, std::size_t>, 5> ListRows::groups() const {
    return {{{ItemKind::light, s.lights.size()},
             {ItemKind::sphere, s.spheres.size()},
             {ItemKind::plane, s.planes.size()},
             {ItemKind::cylinder, s.cylinders.size()},
             {ItemKind::cone, s.cones.size()}}};
}

SceneItem ListRows::item(std::size_t row) const {
    if (row == 0) return {ItemKind::ambient, 0};
    if (row == 1) return {ItemKind::camera, 0};
    row -= 2;
    for (const auto& [kind, n] : groups()) {
        if (row < n) return {kind, row};
        row -= n;
    }
    return {};
}

std::size_t ListRows::row_of(SceneItem item) const {
    if (item.kind == ItemKind::ambient) return 0;
    if (item.kind == ItemKind::camera) return 1;
    std::size_t row = 2;
    for (const auto& [kind, n] : groups()) {
        if (kind == item.kind) return row + item.index;
        row += n;
    }
    return 0;
}

std::string ListRows::detail(SceneItem item) const {
    const Color8* c = colour_of(s, item);
    return c ? colour_text(*c) : "";
}

std::vector<std::size_t> filter_rows(const Scene& scene, std::string_view text) {
    std::string t(text);
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    t.erase(0, t.find_first_not_of(' '));
    t.erase(t.find_last_not_of(' ') + 1);
    const ListRows rows{scene};
    std::vector<std::size_t> kept;
    // Only a text with a digit can name one row of a kind rather than all or none of them.
    const bool digits = t.find_first_of("0123456789") != std::string::npos;
    auto group = [&](ItemKind kind, std::size_t first, std::size_t n) {
        const KindWords& w = words_of(kind);
        if (w.name.starts_with(t) || w.id.starts_with(t)) {
            for (std::size_t i = 0; i < n; ++i) kept.push_back(first + i);
            return;
        }
        if (!digits) return;
        for (std::size_t i = 0; i < n; ++i) {
            const SceneItem item{kind, i};
            if (row_matches(t, w, item, colour_of(scene, item))) kept.push_back(first + i);
        }
    };
    group(ItemKind::ambient, 0, 1);
    group(ItemKind::camera, 1, 1);
    std::size_t first = 2;
    for (const auto& [kind, n] : rows.groups()) {
        group(kind, first, n);
        first += n;
    }
    return kept;
}

}  // namespace rt

#include "ui/scene_list.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <optional>

#include "scene/scene_visit.h"

namespace rt {

namespace {

std::string colour_text(const Color8& c) {
    char text[32];
    std::snprintf(text, sizeof text, "%d,%d,%d", c.r, c.g, c.b);
    return text;
}

const Color8* colour_of(const Scene& s, SceneItem item) {
    const Color8* colour = nullptr;  // the camera has none
    with_element(s, item, [&](const auto& element) {
        if constexpr (requires { element.color; }) colour = &element.color;
    });
    return colour;
}

// The words a row is found by: its label's, and its kind's identifier in the file, in lower case.
struct KindWords {
    std::string_view name;
    std::string id;
};

KindWords words_of(ItemKind kind) {
    const ElementKind words = element_kind(kind);
    std::string id(words.text);
    for (char& c : id) c = char(std::tolower(static_cast<unsigned char>(c)));
    return {words.name, id};
}

bool all_digits(std::string_view t) {
    return !t.empty() && t.find_first_not_of("0123456789") == std::string_view::npos;
}

// The indices below `n` whose decimal starts with `digits`: [p 10^k, (p + 1) 10^k) for k = 0, 1, ...
// ("0" is 0 alone: no index has a leading zero).
std::vector<std::pair<std::size_t, std::size_t>> index_ranges(std::string_view digits, std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    if (!all_digits(digits) || digits.size() > 18 || (digits[0] == '0' && digits.size() > 1)) return ranges;
    std::size_t p = 0;
    std::from_chars(digits.data(), digits.data() + digits.size(), p);
    if (p == 0) {
        if (n > 0) ranges.emplace_back(0, 1);
        return ranges;
    }
    for (std::size_t lo = p, hi = p + 1; lo < n; lo *= 10, hi *= 10) {
        ranges.emplace_back(lo, std::min(hi, n));
        if (lo > n / 10) break;
    }
    return ranges;
}

// Which values of each colour component a text starting "R,G,B" allows: the components before
// the last one typed are whole numbers, the last one typed the start of one, the rest anything.
// Empty when the text cannot start a colour.
using ColourPattern = std::array<std::array<bool, 256>, 3>;
std::optional<ColourPattern> colour_pattern(std::string_view t) {
    std::vector<std::string_view> parts;
    for (std::size_t from = 0;;) {
        const std::size_t comma = t.find(',', from);
        parts.push_back(t.substr(from, comma == std::string_view::npos ? comma : comma - from));
        if (comma == std::string_view::npos) break;
        from = comma + 1;
    }
    if (parts.size() > 3) return std::nullopt;
    ColourPattern pattern;
    for (std::size_t c = 0; c < 3; ++c) {
        const bool last = c + 1 == parts.size();
        if (c < parts.size() && !all_digits(parts[c]) && !(last && parts[c].empty() && c > 0))
            return std::nullopt;
        for (int v = 0; v < 256; ++v) {
            char text[4];
            const std::string_view value(text, std::size_t(std::to_chars(text, text + 4, v).ptr - text));
            pattern[c][std::size_t(v)] =
                c >= parts.size() || (last ? value.starts_with(parts[c]) : value == parts[c]);
        }
    }
    return pattern;
}

bool matches(const ColourPattern& p, const Color8& c) {
    auto allows = [](const std::array<bool, 256>& values, int v) {
        return v >= 0 && v < 256 && values[std::size_t(v)];
    };
    return allows(p[0], c.r) && allows(p[1], c.g) && allows(p[2], c.b);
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
    const std::optional<ColourPattern> colour = colour_pattern(t);
    std::vector<std::size_t> kept;
    // Each kind's rows, first..first + n: all of them when the text starts its word; by index
    // when it is the word, a space and digits; by index or colour when it is digits and commas.
    // No row's text is made: a million rows take a few milliseconds.
    auto group = [&](ItemKind kind, std::size_t first, std::size_t n) {
        const KindWords w = words_of(kind);
        if (w.name.starts_with(t) || w.id.starts_with(t)) {
            for (std::size_t i = 0; i < n; ++i) kept.push_back(first + i);
            return;
        }
        const bool indexed = is_light_or_object(kind);
        std::vector<std::pair<std::size_t, std::size_t>> ranges;
        for (const std::string_view word : {w.name, std::string_view(w.id)}) {
            if (indexed && t.size() > word.size() + 1 && t.starts_with(word) && t[word.size()] == ' ')
                ranges = index_ranges(std::string_view(t).substr(word.size() + 1), n);
        }
        if (indexed && ranges.empty()) ranges = index_ranges(t, n);
        std::sort(ranges.begin(), ranges.end());
        if (!colour) {
            for (const auto& [lo, hi] : ranges) {
                for (std::size_t i = lo; i < hi; ++i) kept.push_back(first + i);
            }
            return;
        }
        auto range = ranges.begin();
        for (std::size_t i = 0; i < n; ++i) {
            while (range != ranges.end() && range->second <= i) ++range;
            const bool by_index = range != ranges.end() && range->first <= i;
            const Color8* c = colour_of(scene, {kind, i});  // the camera has none
            if (by_index || (c && matches(*colour, *c))) kept.push_back(first + i);
        }
    };
    group(ItemKind::ambient, 0, 1);
    group(ItemKind::camera, 1, 1);
    std::size_t first = 2;
    for (const auto& [kind, n] : ListRows{scene}.groups()) {
        group(kind, first, n);
        first += n;
    }
    return kept;
}

}  // namespace rt

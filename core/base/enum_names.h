// Names of an enum's values from one table in the values' order (0, 1, ...): the name of a value
// and the value of a name, for the enums that options and the panels spell out.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace rt {

template <class E, std::size_t N>
constexpr std::string_view enum_name(const std::string_view (&names)[N], E value) {
    const auto i = std::size_t(value);
    return i < N ? names[i] : "?";
}

template <class E, std::size_t N>
constexpr std::optional<E> enum_from_name(const std::string_view (&names)[N], std::string_view name) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == name) return E(i);
    return std::nullopt;
}

}  // namespace rt

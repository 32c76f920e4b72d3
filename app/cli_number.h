// Strict numbers for command lines: the whole argument must parse and lie in [lo, hi].
#pragma once

#include <charconv>
#include <optional>
#include <string>

namespace rt {

template <class T>
std::optional<T> parse_number_in(const std::string& text, T lo, T hi) {
    T value{};
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !(value >= lo && value <= hi)) return std::nullopt;
    return value;
}

}  // namespace rt

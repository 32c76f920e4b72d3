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

// Width and height are each at most 16384, and together at most this many pixels (8192 x 4096):
// the frame's buffers grow with the pixel count.
constexpr long long kMaxImagePixels = 1LL << 25;

// "" when a width x height image is within kMaxImagePixels, else the usage error's text.
inline std::string pixel_count_error(long long width, long long height) {
    if (width * height <= kMaxImagePixels) return "";
    return "--width x --height: expected at most " + std::to_string(kMaxImagePixels) +
           " pixels (width x height), found " + std::to_string(width * height);
}

}  // namespace rt

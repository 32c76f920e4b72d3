// The .rt number grammar, strict: a decimal is [+-]digits[.digits] (no exponent, nan, inf, '.5' or
// '5.'), a colour component an integer. The readers of the usual fields check a whole field in
// one pass; the element reader (scene/field_reader.h) falls back to the parts to say what is wrong.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "scene/parameters.h"
#include "scene/scene.h"

namespace rt::parsing {

inline bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

bool is_decimal(std::string_view s);
bool is_integer(std::string_view s);

// A short hint for the usual ways a number goes wrong (" (exponents are not allowed)"), or "".
std::string number_hint(std::string_view s);

// The value of a token is_decimal accepts, correctly rounded (scan_decimal's path beyond 15 digits).
double long_decimal(std::string_view s);

// The readers below run for every field of every line. They are inline, as the element reader's
// (scene/field_reader.h) are, so that a usual field costs no call: out of line, parsing took 7%
// more instructions.

// Reads a decimal ([+-]digits[.digits]) that starts at s[i] and ends at s.size() or before a
// byte other than a digit or a dot, and moves i past it (false when no decimal starts there).
// Up to 15 digits, the digits as an integer m and the fraction's length k give the value
// m / 10^k: both are exact doubles, and one division rounds correctly (Clinger's fast path).
inline bool scan_decimal(std::string_view s, std::size_t& i, double& value) {
    static constexpr double kPowers[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                         1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    const std::size_t n = s.size(), begin = i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t first = i;
    std::uint64_t m = 0;  // wraps for long numbers, which do not use it
    for (; i < n && is_digit(s[i]); ++i) m = m * 10 + std::uint64_t(s[i] - '0');
    if (i == first) return false;
    std::size_t digits = i - first, fraction = 0;
    if (i < n && s[i] == '.') {
        const std::size_t dot = i++;
        for (; i < n && is_digit(s[i]); ++i) m = m * 10 + std::uint64_t(s[i] - '0');
        fraction = i - dot - 1;
        if (fraction == 0) return false;
        digits += fraction;
    }
    if (digits > 15) {
        value = long_decimal(s.substr(begin, i - begin));
        return true;
    }
    const double v = double(m) / kPowers[fraction];
    value = s[begin] == '-' ? -v : v;
    return true;
}

// The value of a decimal, correctly rounded; false if `s` is not one.
inline bool read_decimal(std::string_view s, double& value) {
    std::size_t i = 0;
    return scan_decimal(s, i, value) && i == s.size();
}

// Three decimals in `range` separated by single commas. False for anything else, even some valid
// forms ("+5", "007"): the general path then reads the field and names what is wrong.
inline bool read_triple(std::string_view s, const Range& range, Vec3& v) {
    std::size_t i = 0;
    for (int k = 0; k < 3; ++k) {
        if (!scan_decimal(s, i, v[k]) || !range.contains(v[k])) return false;
        if (k < 2 && (i >= s.size() || s[i++] != ',')) return false;
    }
    return i == s.size();
}

// Three colour components (0 to 255, at most three digits each) separated by single commas.
inline bool read_colour(std::string_view s, Color8& colour) {
    int rgb[3] = {0, 0, 0};
    std::size_t i = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t start = i;
        for (; i < s.size() && i - start < 3 && is_digit(s[i]); ++i) rgb[k] = rgb[k] * 10 + (s[i] - '0');
        if (i == start || !param::colour.hard.contains(rgb[k])) return false;
        if (k < 2 && (i >= s.size() || s[i++] != ',')) return false;
    }
    if (i != s.size()) return false;
    colour = {rgb[0], rgb[1], rgb[2]};
    return true;
}

}  // namespace rt::parsing

// The checks that name what is wrong with a number, and long decimals through std::from_chars.
#include "scene/number_grammar.h"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <system_error>

namespace rt::parsing {

namespace {

// Skips a run of digits; true if there was at least one.
bool skip_digits(std::string_view s, std::size_t& i) {
    const std::size_t start = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    return i > start;
}

std::size_t skip_sign(std::string_view s) {
    return !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
}

}  // namespace

double long_decimal(std::string_view s) {
    const bool negative = !s.empty() && s[0] == '-';
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);  // from_chars refuses '+'
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value, std::chars_format::fixed);
    if (ec == std::errc::result_out_of_range) {
        // Too large (a non-zero integer part) becomes infinite and fails every range check;
        // too small to represent rounds to zero, which is the correctly rounded value.
        const std::string_view integer = s.substr(0, s.find('.'));
        const bool huge = integer.find_first_of("123456789") != std::string_view::npos;
        value = huge ? HUGE_VAL : 0.0;
        if (negative) value = -value;
    }
    return value;
}

bool is_decimal(std::string_view s) {
    std::size_t i = skip_sign(s);
    if (!skip_digits(s, i)) return false;
    if (i < s.size() && s[i] == '.') {
        ++i;
        if (!skip_digits(s, i)) return false;
    }
    return i == s.size();
}

bool is_integer(std::string_view s) {
    std::size_t i = skip_sign(s);
    return skip_digits(s, i) && i == s.size();
}

std::string number_hint(std::string_view s) {
    const std::string_view body = s.substr(skip_sign(s));
    if (!body.empty() && body.front() == '.') return " (a digit is required before the dot)";
    if (!body.empty() && body.back() == '.') return " (a digit is required after the dot)";
    const bool has_digit = body.find_first_of("0123456789") != std::string_view::npos;
    if (has_digit && body.find_first_of("eE") != std::string_view::npos)
        return " (exponents are not allowed)";
    return "";
}

}  // namespace rt::parsing

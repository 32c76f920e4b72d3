// The fields read part by part and the messages that say what is wrong, built only on failure.
#include "scene/field_reader.h"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <system_error>

namespace rt::parsing {

namespace {

constexpr std::size_t kQuoteLimit = 40;  // longer tokens are cut in messages
constexpr const Range& kDirectionComponent = param::direction.hard;
constexpr const Range& kColourComponent = param::colour.hard;

// What was found, for "expected X, found Y".
std::string describe(std::string_view text) {
    return text.empty() ? "nothing" : quoted(text);
}

Token after_prefix(const Token& token, std::size_t length) {
    return {token.text.substr(length), token.column + static_cast<int>(length)};
}

}  // namespace

std::string quoted(std::string_view text) {
    const bool cut = text.size() > kQuoteLimit;
    std::string out(1, '\'');
    out.append(cut ? text.substr(0, kQuoteLimit - 3) : text);
    out.append(cut ? "...'" : "'");
    return out;
}

Vec3 FieldReader::direction(const char* field) {
    const Token token = next({field}, "a direction x,y,z");
    Vec3 v = vector_of(token, field, kDirectionComponent);
    const double length2 = v.x * v.x + v.y * v.y + v.z * v.z;
    if (!(length2 >= param::kMinDirectionLength2)) {
        fail(token.column, {field},
             "expected a non-zero vector (direction must not be zero), found " + quoted(token.text));
    }
    // Leave an already-unit vector bit for bit alone, so parse(write(scene)) == scene.
    if (std::fabs(length2 - 1.0) > 4 * DBL_EPSILON) v /= std::sqrt(length2);
    return v;
}

void FieldReader::expect_end() const {
    if (index_ < tokens_.size()) {
        const Token& token = tokens_[index_];
        fail(token.column, {}, "expected end of line, found " + quoted(token.text));
    }
}

ObjectOptions FieldReader::options(std::vector<BumpReference>& bumps) {
    static constexpr std::string_view kChecker = "checker:";
    static constexpr std::string_view kBump = "bump:";
    ObjectOptions options;
    bool has_bump = false;
    for (; index_ < tokens_.size(); ++index_) {
        const Token& token = tokens_[index_];
        const bool is_checker = token.text.starts_with(kChecker);
        const bool is_bump = token.text.starts_with(kBump);
        if (is_checker && !options.checker) {
            options.checker = colour_of(after_prefix(token, kChecker.size()), "checker colour");
        } else if (is_bump && !has_bump) {
            const Token path = after_prefix(token, kBump.size());
            if (path.text.empty()) {
                const bool at_end = index_ + 1 == tokens_.size();
                fail(path.column, {"bump path"},
                     std::string("expected a file path right after 'bump:', found ") +
                         (at_end ? "end of line" : "a space"));
            }
            options.bump_path = std::string(path.text);
            bumps.push_back({options.bump_path, line_, path.column});
            has_bump = true;
        } else {
            const char* repeat = is_checker ? " (checker: is already given on this line)"
                                 : is_bump  ? " (bump: is already given on this line)"
                                            : "";
            fail(token.column, {"option"},
                 "expected checker:R,G,B, bump:PATH or end of line, found " + quoted(token.text) + repeat);
        }
    }
    return options;
}

void FieldReader::fail(int column, Field field, const std::string& message) const {
    std::string where = element_;
    if (field.name) where += std::string(" ") + field.name;
    if (field.part) where += std::string(" ") + field.part;
    throw SceneError(file_, line_, column, where + ": " + message);
}

void FieldReader::fail_at_end(Field field, const char* expected) const {
    fail(end_column_, field, std::string("expected ") + expected + ", found end of line");
}

// Splits "a,b,c" into exactly three components; `shape` describes the expected form.
std::array<Token, 3> FieldReader::components(const Token& token, const char* field, const char* shape) const {
    std::array<Token, 3> parts;
    std::size_t count = 0;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = token.text.find(',', start);
        const std::size_t end = comma == std::string_view::npos ? token.text.size() : comma;
        const Token part{token.text.substr(start, end - start), token.column + static_cast<int>(start)};
        if (count == 3) {
            fail(
                part.column, {field},
                std::string("expected ") + shape + ", found more than 3 components in " + quoted(token.text));
        }
        parts[count++] = part;
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    if (count < 3) {
        fail(token.column, {field}, std::string("expected ") + shape + ", found " + describe(token.text));
    }
    return parts;
}

Vec3 FieldReader::vector_by_parts(const Token& token, const char* field, const Range& range) const {
    static const char* const kNames[] = {"x", "y", "z"};
    Vec3 v;
    const auto parts = components(token, field, "x,y,z (3 numbers separated by single commas, no spaces)");
    for (int i = 0; i < 3; ++i) v[i] = number_of(parts[i], {field, kNames[i]}, range);
    return v;
}

double FieldReader::number_of(const Token& token, Field field, const Range& range) const {
    double value = 0.0;
    const bool valid = read_decimal(token.text, value);
    if (!valid || !range.contains(value)) {
        fail(token.column, field,
             std::string("expected ") + range.text + ", found " + describe(token.text) +
                 (valid ? "" : number_hint(token.text)));
    }
    return value;
}

Color8 FieldReader::colour_by_parts(const Token& token, const char* field) const {
    static const char* const kNames[] = {"R", "G", "B"};
    const auto parts = components(token, field, "R,G,B (3 integers separated by single commas, no spaces)");
    int rgb[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) rgb[i] = component_of(parts[i], {field, kNames[i]});
    return {rgb[0], rgb[1], rgb[2]};
}

int FieldReader::component_of(const Token& token, Field field) const {
    std::string_view digits = token.text;
    int value = -1;
    if (is_integer(digits)) {
        if (digits[0] == '+') digits.remove_prefix(1);
        if (std::from_chars(digits.data(), digits.data() + digits.size(), value).ec != std::errc{})
            value = -1;
    }
    if (value < 0 || !kColourComponent.contains(value)) {
        const bool is_real = is_decimal(token.text) && !is_integer(token.text);
        fail(token.column, field,
             std::string("expected ") + kColourComponent.text + ", found " + describe(token.text) +
                 (is_real ? " (a colour component has no fraction)" : ""));
    }
    return value;
}

}  // namespace rt::parsing

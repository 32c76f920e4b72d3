// The .rt parser: the text is split into lines, each line into tokens, and each element
// reads its fields from the tokens with a strict number grammar. The first error stops parsing.
// A big text is cut at line ends into parts parsed on all threads and joined in order; the
// checks that need the whole text (one A and one C, the required elements) run on the join.
#include "scene/parser.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "base/fork_join.h"
#include "base/fresh_memory.h"
#include "scene/parameters.h"

namespace rt {

namespace {

constexpr std::size_t kMaxLineLength = 4096;
constexpr std::size_t kQuoteLimit = 40;  // longer tokens are cut in messages
constexpr double kMinDirectionLength2 = param::kMinDirectionLength2;

std::string what_text(const std::string& file, int line, int column, const std::string& message) {
    if (line <= 0) return file + ": " + message;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

}  // namespace

SceneError::SceneError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(what_text(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

namespace {

// ---- Text helpers ---------------------------------------------------------------------------------

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}
bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

std::string quoted(std::string_view text) {
    const bool cut = text.size() > kQuoteLimit;
    std::string out(1, '\'');
    out.append(cut ? text.substr(0, kQuoteLimit - 3) : text);
    out.append(cut ? "...'" : "'");
    return out;
}

// What was found, for "expected X, found Y".
std::string describe(std::string_view text) {
    return text.empty() ? "nothing" : quoted(text);
}

std::string hex_byte(unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(c));
    return buf;
}

// ---- Numbers ----------------------------------------------------------------------------------------

// Skips a run of digits; true if there was at least one.
bool skip_digits(std::string_view s, std::size_t& i) {
    const std::size_t start = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    return i > start;
}

std::size_t skip_sign(std::string_view s) {
    return !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
}

// [+-]digits[.digits], the original's grammar: no exponent, nan, inf, '.5' or '5.'.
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

// A short hint for the usual ways a number goes wrong.
std::string number_hint(std::string_view s) {
    const std::string_view body = s.substr(skip_sign(s));
    if (!body.empty() && body.front() == '.') return " (a digit is required before the dot)";
    if (!body.empty() && body.back() == '.') return " (a digit is required after the dot)";
    const bool has_digit = body.find_first_of("0123456789") != std::string_view::npos;
    if (has_digit && body.find_first_of("eE") != std::string_view::npos)
        return " (exponents are not allowed)";
    return "";
}

// Converts a token that passed is_decimal, correctly rounded.
double to_double(std::string_view s) {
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

// Reads a decimal ([+-]digits[.digits]) that starts at s[i] and ends at s.size() or before a
// byte other than a digit or a dot, and moves i past it: is_decimal and to_double in one pass
// (false when no decimal starts there). Up to 15 digits, the digits as an integer m and the
// fraction's length k give the value m / 10^k: both are exact doubles, and one division rounds
// correctly (Clinger's fast path). Longer numbers go through to_double.
bool scan_decimal(std::string_view s, std::size_t& i, double& value) {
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
        value = to_double(s.substr(begin, i - begin));
        return true;
    }
    const double v = double(m) / kPowers[fraction];
    value = s[begin] == '-' ? -v : v;
    return true;
}

bool read_decimal(std::string_view s, double& value) {
    std::size_t i = 0;
    return scan_decimal(s, i, value) && i == s.size();
}

// The format's ranges come from the parameter table (scene/parameters.h).
constexpr const Range& kCoordinate = param::coordinate.hard;
constexpr const Range& kSize = param::size.hard;
constexpr const Range& kAmbientRatio = param::ambient.hard;
constexpr const Range& kBrightness = param::light_brightness.hard;
constexpr const Range& kFov = param::fov.hard;
constexpr const Range& kDirectionComponent = param::direction.hard;
constexpr const Range& kColourComponent = param::colour.hard;

// The usual fields in one pass: three numbers in `range` (or three colour components) separated
// by single commas. False for anything else, even some valid forms ("+5", "007"): the general
// path below then reads the field and names what is wrong.
bool read_triple(std::string_view s, const Range& range, Vec3& v) {
    std::size_t i = 0;
    for (int k = 0; k < 3; ++k) {
        if (!scan_decimal(s, i, v[k]) || !range.contains(v[k])) return false;
        if (k < 2 && (i >= s.size() || s[i++] != ',')) return false;
    }
    return i == s.size();
}

bool read_colour(std::string_view s, Color8& colour) {
    int rgb[3] = {0, 0, 0};
    std::size_t i = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t start = i;
        for (; i < s.size() && i - start < 3 && is_digit(s[i]); ++i) rgb[k] = rgb[k] * 10 + (s[i] - '0');
        if (i == start || !kColourComponent.contains(rgb[k])) return false;
        if (k < 2 && (i >= s.size() || s[i++] != ',')) return false;
    }
    if (i != s.size()) return false;
    colour = {rgb[0], rgb[1], rgb[2]};
    return true;
}

// ---- Tokens -----------------------------------------------------------------------------------------

struct Token {
    std::string_view text;
    int column = 0;  // 1-based byte offset of the first character
};

// tokenize for a line shorter than 64 bytes of printable ASCII without '#' (nearly every line
// of a big scene): the blanks as a bit mask, whose runs of zeros are the tokens. False, having
// done nothing, for any other line.
bool tokenize_plain(std::string_view line, std::vector<Token>& tokens, int& end_column) {
#if defined(__SSE2__)
    if (line.size() >= 64) return false;
    alignas(16) char bytes[64];
    std::memset(bytes, ' ', sizeof bytes);  // bit 63 stays a blank: every token ends in the mask
    std::memcpy(bytes, line.data(), line.size());
    std::uint64_t blanks = 0, plain = 0;
    for (int b = 0; b < 4; ++b) {
        const __m128i c = _mm_load_si128(reinterpret_cast<const __m128i*>(bytes + 16 * b));
        const __m128i blank =
            _mm_or_si128(_mm_cmpeq_epi8(c, _mm_set1_epi8(' ')), _mm_cmpeq_epi8(c, _mm_set1_epi8('\t')));
        // '!' to '~' but '#'; signed bytes: those from 0x80 are negative.
        const __m128i printable =
            _mm_and_si128(_mm_cmpgt_epi8(c, _mm_set1_epi8(0x20)), _mm_cmplt_epi8(c, _mm_set1_epi8(0x7F)));
        const __m128i token = _mm_andnot_si128(_mm_cmpeq_epi8(c, _mm_set1_epi8('#')), printable);
        blanks |= std::uint64_t(std::uint16_t(_mm_movemask_epi8(blank))) << (16 * b);
        plain |= std::uint64_t(std::uint16_t(_mm_movemask_epi8(token))) << (16 * b);
    }
    if ((blanks | plain) != ~std::uint64_t(0)) return false;
    tokens.clear();
    end_column = 1;
    for (std::uint64_t word = plain; word != 0;) {
        const int start = std::countr_zero(word);
        const int end = start + std::countr_zero(~(word >> start));
        tokens.push_back({line.substr(std::size_t(start), std::size_t(end - start)), start + 1});
        end_column = end + 1;
        word &= ~std::uint64_t(0) << end;
    }
    return true;
#else
    (void)line, (void)tokens, (void)end_column;
    return false;
#endif
}

// Splits one line (no line end) into tokens up to a comment. Control characters are refused
// anywhere; bytes beyond ASCII only inside comments, where UTF-8 text is harmless.
// Returns the column just past the last token, where "end of line" is reported.
int tokenize(std::string_view line, std::vector<Token>& tokens, const std::string& file, int line_number) {
    int end_column = 1;
    if (tokenize_plain(line, tokens, end_column)) return end_column;
    tokens.clear();
    auto is_control = [](unsigned char c) { return (c < 0x20 && c != '\t') || c == 0x7F; };
    auto refuse = [&](std::size_t i) {
        const auto c = static_cast<unsigned char>(line[i]);
        const int column = static_cast<int>(i) + 1;
        if (is_control(c)) {
            throw SceneError(file, line_number, column,
                             "expected printable text, found control character " + hex_byte(c));
        }
        throw SceneError(
            file, line_number, column,
            "expected ASCII text (other bytes are allowed only in comments), found byte " + hex_byte(c));
    };
    std::size_t i = 0;
    const std::size_t n = line.size();
    while (i < n) {
        if (is_blank(line[i])) {
            ++i;
        } else if (line[i] == '#') {  // '#' starting a field comments out the rest of the line
            for (; i < n; ++i) {
                if (is_control(static_cast<unsigned char>(line[i]))) refuse(i);
            }
        } else {
            const std::size_t start = i;
            // Printable ASCII other than a space: '!' (0x21) to '~' (0x7E).
            while (i < n && static_cast<unsigned char>(line[i] - 0x21) < 0x5E) ++i;
            if (i < n && !is_blank(line[i])) refuse(i);
            tokens.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
            end_column = static_cast<int>(i) + 1;
        }
    }
    return end_column;
}

// ---- One element line -------------------------------------------------------------------------------

// Names the place of an error: "centre" or "centre x", after the element's own name.
struct Field {
    const char* name = nullptr;
    const char* part = nullptr;  // vector component or colour channel
};

// Reads the fields of one element from its tokens. Every error names the element and field,
// e.g. "sphere diameter: expected ..., found '0'". Messages are built only on failure.
class LineReader {
public:
    LineReader(const std::string& file, int line, const std::vector<Token>& tokens, int end_column,
               const char* element)
        : file_(file), line_(line), tokens_(tokens), end_column_(end_column), element_(element) {}

    Vec3 position(const char* field) {
        const Token token = next({field}, "x,y,z");
        return vector_of(token, field, kCoordinate);
    }

    Vec3 direction(const char* field) {
        const Token token = next({field}, "a direction x,y,z");
        Vec3 v = vector_of(token, field, kDirectionComponent);
        const double length2 = v.x * v.x + v.y * v.y + v.z * v.z;
        if (!(length2 >= kMinDirectionLength2)) {
            fail(token.column, {field},
                 "expected a non-zero vector (direction must not be zero), found " + quoted(token.text));
        }
        // Leave an already-unit vector bit for bit alone, so parse(write(scene)) == scene.
        if (std::fabs(length2 - 1.0) > 4 * DBL_EPSILON) v /= std::sqrt(length2);
        return v;
    }

    double number(const char* field, const Range& range) {
        return number_of(next({field}, range.text), {field}, range);
    }

    Color8 colour(const char* field) { return colour_of(next({field}, "a colour R,G,B"), field); }

    // A, C and L take nothing after their fields.
    void expect_end() const {
        if (index_ < tokens_.size()) {
            const Token& token = tokens_[index_];
            fail(token.column, {}, "expected end of line, found " + quoted(token.text));
        }
    }

    // Object options after the colour: checker:R,G,B and bump:PATH, each at most once.
    ObjectOptions options(std::vector<BumpReference>& bumps) {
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
                fail(
                    token.column, {"option"},
                    "expected checker:R,G,B, bump:PATH or end of line, found " + quoted(token.text) + repeat);
            }
        }
        return options;
    }

private:
    [[noreturn]] void fail(int column, Field field, const std::string& message) const {
        std::string where = element_;
        if (field.name) where += std::string(" ") + field.name;
        if (field.part) where += std::string(" ") + field.part;
        throw SceneError(file_, line_, column, where + ": " + message);
    }

    const Token& next(Field field, const char* expected) {
        if (index_ >= tokens_.size()) {
            fail(end_column_, field, std::string("expected ") + expected + ", found end of line");
        }
        return tokens_[index_++];
    }

    static Token after_prefix(const Token& token, std::size_t length) {
        return {token.text.substr(length), token.column + static_cast<int>(length)};
    }

    // Splits "a,b,c" into exactly three components; `shape` describes the expected form.
    std::array<Token, 3> components(const Token& token, const char* field, const char* shape) const {
        std::array<Token, 3> parts;
        std::size_t count = 0;
        std::size_t start = 0;
        while (true) {
            const std::size_t comma = token.text.find(',', start);
            const std::size_t end = comma == std::string_view::npos ? token.text.size() : comma;
            const Token part{token.text.substr(start, end - start), token.column + static_cast<int>(start)};
            if (count == 3) {
                fail(part.column, {field},
                     std::string("expected ") + shape + ", found more than 3 components in " +
                         quoted(token.text));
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

    Vec3 vector_of(const Token& token, const char* field, const Range& range) const {
        static const char* const kNames[] = {"x", "y", "z"};
        Vec3 v;
        if (read_triple(token.text, range, v)) return v;
        const auto parts =
            components(token, field, "x,y,z (3 numbers separated by single commas, no spaces)");
        for (int i = 0; i < 3; ++i) v[i] = number_of(parts[i], {field, kNames[i]}, range);
        return v;
    }

    double number_of(const Token& token, Field field, const Range& range) const {
        double value = 0.0;
        const bool valid = read_decimal(token.text, value);
        if (!valid || !range.contains(value)) {
            fail(token.column, field,
                 std::string("expected ") + range.text + ", found " + describe(token.text) +
                     (valid ? "" : number_hint(token.text)));
        }
        return value;
    }

    Color8 colour_of(const Token& token, const char* field) const {
        static const char* const kNames[] = {"R", "G", "B"};
        Color8 colour;
        if (read_colour(token.text, colour)) return colour;
        const auto parts =
            components(token, field, "R,G,B (3 integers separated by single commas, no spaces)");
        int rgb[3] = {0, 0, 0};
        for (int i = 0; i < 3; ++i) rgb[i] = component_of(parts[i], {field, kNames[i]});
        return {rgb[0], rgb[1], rgb[2]};
    }

    int component_of(const Token& token, Field field) const {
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

    const std::string& file_;
    int line_;
    const std::vector<Token>& tokens_;
    int end_column_;
    const char* element_;
    std::size_t index_ = 1;  // token 0 is the identifier
};

// ---- One part of the text ---------------------------------------------------------------------------

enum class Kind { Ambient, Camera, Light, Sphere, Plane, Cylinder, Cone };

struct Identifier {
    std::string_view text;
    Kind kind;
    const char* name;  // message prefix
};

constexpr Identifier kIdentifiers[] = {
    {"A", Kind::Ambient, "ambient"}, {"C", Kind::Camera, "camera"}, {"L", Kind::Light, "light"},
    {"sp", Kind::Sphere, "sphere"},  {"pl", Kind::Plane, "plane"},  {"cy", Kind::Cylinder, "cylinder"},
    {"co", Kind::Cone, "cone"},
};

const Identifier* find_identifier(std::string_view text) {
    for (const Identifier& id : kIdentifiers) {
        if (id.text == text) return &id;
    }
    return nullptr;
}

// Calls visit(line) for each line of `text`, without its line end ("\n" or "\r\n"); a line end
// at the very end starts no further line.
template <class Visit>
void for_each_line(std::string_view text, Visit&& visit) {
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t newline = text.find('\n', pos);
        const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
        std::string_view line = text.substr(pos, end - pos);
        if (line.ends_with('\r')) line.remove_suffix(1);
        visit(line);
        pos = end + 1;
    }
}

// The elements of each kind a text holds (indexed by Kind), counted from the first token of each
// line: exactly what parsing it gives when it parses, so that arrays can be reserved before.
struct ElementCounts {
    std::array<std::size_t, std::size_t(Kind::Cone) + 1> of{};
    std::size_t operator[](Kind k) const { return of[std::size_t(k)]; }
    ElementCounts& operator+=(const ElementCounts& o) {
        for (std::size_t k = 0; k < of.size(); ++k) of[k] += o.of[k];
        return *this;
    }
};

ElementCounts count_elements(std::string_view text) {
    ElementCounts n;
    for_each_line(text, [&](std::string_view line) {
        std::size_t begin = 0;
        while (begin < line.size() && is_blank(line[begin])) ++begin;
        std::size_t end = begin;
        while (end < line.size() && !is_blank(line[end])) ++end;
        if (const Identifier* id = find_identifier(line.substr(begin, end - begin)))
            ++n.of[std::size_t(id->kind)];
    });
    return n;
}

// Lists of `n` elements of each kind of object (and their places) for the parts to fill.
template <class T>
void make_slots(std::vector<T>& list, std::size_t n) {
    reserve_fresh(list, n);
    list.resize(n);
}

void make_slots(ParsedScene& p, const ElementCounts& n) {
    make_slots(p.scene.spheres, n[Kind::Sphere]);
    make_slots(p.scene.planes, n[Kind::Plane]);
    make_slots(p.scene.cylinders, n[Kind::Cylinder]);
    make_slots(p.scene.cones, n[Kind::Cone]);
    make_slots(p.places.spheres, n[Kind::Sphere]);
    make_slots(p.places.planes, n[Kind::Plane]);
    make_slots(p.places.cylinders, n[Kind::Cylinder]);
    make_slots(p.places.cones, n[Kind::Cone]);
}

// An A or C line. Whether it is the text's first is only known once the parts are joined.
struct Declaration {
    const Identifier* id;
    int line, column;
};

// What parsing a part of the text gives, with lines counted from 1 in the part. Parsing stops
// at the part's first error. The objects and their places go straight into the whole scene's
// lists (`objects`, sized for every part's), from the part's first slot of each kind on: no
// object is held twice or copied (a million spheres are 100 MB). The rest is the part's own.
struct PartResult {
    ParsedScene parsed;  // ambient, camera, lights and bump references, with their places
    ParsedScene* objects = nullptr;
    ElementCounts first, filled;  // slots of each kind of object: the part's first, and filled
    std::vector<Declaration> declarations;
    int lines = 0;
    std::optional<SceneError> error;
};

class PartParser {
public:
    PartParser(const std::string& file, PartResult& out) : file_(file), out_(out) {}

    void parse(std::string_view text) {
        try {
            for_each_line(text, [&](std::string_view line) {
                if (out_.lines < INT_MAX) ++out_.lines;
                parse_line(line, out_.lines);
            });
        } catch (SceneError& e) {
            out_.error = std::move(e);
        }
    }

private:
    void parse_line(std::string_view line, int number) {
        if (line.size() > kMaxLineLength) {
            throw SceneError(
                file_, number, static_cast<int>(kMaxLineLength) + 1,
                "line too long: expected at most 4096 characters, found " + std::to_string(line.size()));
        }
        const int end_column = tokenize(line, tokens_, file_, number);
        if (tokens_.empty()) return;
        const Identifier* id = find_identifier(tokens_[0].text);
        if (!id) {
            throw SceneError(
                file_, number, tokens_[0].column,
                "expected an element identifier (A, C, L, sp, pl, cy, co), found " + quoted(tokens_[0].text));
        }
        if (id->kind == Kind::Ambient || id->kind == Kind::Camera)
            out_.declarations.push_back({id, number, tokens_[0].column});
        LineReader reader(file_, number, tokens_, end_column, id->name);
        parse_element(id->kind, reader);
        place_of(id->kind) = SourcePlace{number, tokens_[0].column};
    }

    // The slot of the next object of its kind, in `list` (the objects' or their places'). The
    // counts the slots were made from are those of the parse (count_elements), so a slot past
    // the part's own would mean they disagree: refused rather than written out of bounds.
    template <class T>
    T& slot(std::vector<T>& list, Kind kind) {
        const std::size_t k = std::size_t(kind), i = out_.first.of[k] + out_.filled.of[k];
        if (i >= list.size()) throw std::logic_error("parse_scene: more objects than counted");
        return list[i];
    }

    // The place of the element just parsed (its list already holds it).
    SourcePlace& place_of(Kind kind) {
        ScenePlaces& p = out_.parsed.places;
        ScenePlaces& objects = out_.objects->places;
        auto next_object = [&](std::vector<SourcePlace>& list) -> SourcePlace& {
            SourcePlace& place = slot(list, kind);
            ++out_.filled.of[std::size_t(kind)];
            return place;
        };
        switch (kind) {
            case Kind::Ambient:
                return p.ambient;
            case Kind::Camera:
                return p.camera;
            case Kind::Light:
                return p.lights.emplace_back();
            case Kind::Sphere:
                return next_object(objects.spheres);
            case Kind::Plane:
                return next_object(objects.planes);
            case Kind::Cylinder:
                return next_object(objects.cylinders);
            case Kind::Cone:
                break;
        }
        return next_object(objects.cones);
    }

    void parse_element(Kind kind, LineReader& in) {
        Scene& s = out_.parsed.scene;
        Scene& objects = out_.objects->scene;
        auto& bumps = out_.parsed.bump_references;
        switch (kind) {
            case Kind::Ambient: {
                s.ambient.ratio = in.number("ratio", kAmbientRatio);
                s.ambient.color = in.colour("colour");
                in.expect_end();
                break;
            }
            case Kind::Camera: {
                s.camera.position = in.position("position");
                s.camera.direction = in.direction("direction");
                s.camera.fov_degrees = in.number("fov", kFov);
                in.expect_end();
                break;
            }
            case Kind::Light: {
                Light light;
                light.position = in.position("position");
                light.brightness = in.number("brightness", kBrightness);
                light.color = in.colour("colour");
                in.expect_end();
                s.lights.push_back(light);
                break;
            }
            case Kind::Sphere: {
                Sphere& sp = slot(objects.spheres, kind);
                sp.center = in.position("centre");
                sp.diameter = in.number("diameter", kSize);
                sp.color = in.colour("colour");
                sp.options = in.options(bumps);
                break;
            }
            case Kind::Plane: {
                Plane& pl = slot(objects.planes, kind);
                pl.point = in.position("point");
                pl.normal = in.direction("normal");
                pl.color = in.colour("colour");
                pl.options = in.options(bumps);
                break;
            }
            case Kind::Cylinder:
                read_body(in, slot(objects.cylinders, kind));
                break;
            case Kind::Cone:
                read_body(in, slot(objects.cones, kind));
                break;
        }
    }

    // Cylinders and cones share their fields.
    template <class Body>
    void read_body(LineReader& in, Body& body) {
        body.center = in.position("centre");
        body.axis = in.direction("axis");
        body.diameter = in.number("diameter", kSize);
        body.height = in.number("height", kSize);
        body.color = in.colour("colour");
        body.options = in.options(out_.parsed.bump_references);
    }

    const std::string& file_;
    PartResult& out_;
    std::vector<Token> tokens_;  // reused for every line
};

// ---- The whole scene --------------------------------------------------------------------------------

// Joins the parts in text order into the scene one part covering the whole text gives: the same
// elements and places, and the first error by line, including those that only the whole text
// shows (a second A or C, a missing element).
class SceneAssembler {
public:
    explicit SceneAssembler(const std::string& file) : file_(file) {}

    // `objects` holds every part's objects and their places (lines counted in each part).
    ParsedScene assemble(std::vector<PartResult>& parts, ParsedScene& objects) {
        result_ = std::move(objects);
        std::int64_t offset = 0;  // lines before the part
        for (PartResult& part : parts) {
            check_declarations(part, offset);
            if (part.error) {
                const SceneError& e = *part.error;
                throw SceneError(file_, line_at(offset, e.line()), e.column(), e.message());
            }
            append(part, offset);
            offset += part.lines;
        }
        check_complete(std::max(line_at(offset, 0), 1));
        return std::move(result_);
    }

private:
    static int line_at(std::int64_t offset, int line) {
        return int(std::min<std::int64_t>(offset + line, INT_MAX));
    }

    // A and C may appear once; the error points at the second one and names the first. It comes
    // before any error of the second one's fields, on its line or after.
    void check_declarations(const PartResult& part, std::int64_t offset) {
        for (const Declaration& d : part.declarations) {
            if (part.error && d.line > part.error->line()) break;
            const int line = line_at(offset, d.line);
            int& first_line = d.id->kind == Kind::Ambient ? ambient_line_ : camera_line_;
            if (first_line != 0) {
                throw SceneError(file_, line, d.column,
                                 std::string(d.id->name) + ": expected one '" + std::string(d.id->text) +
                                     "' line, found a second one (already declared at line " +
                                     std::to_string(first_line) + ")");
            }
            first_line = line;
        }
    }

    template <class T>
    static void append(std::vector<T>& to, std::vector<T>& from) {
        to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
    }

    void append(PartResult& result, std::int64_t offset) {
        ParsedScene& part = result.parsed;
        auto shifted = [&](SourcePlace p) { return SourcePlace{line_at(offset, p.line), p.column}; };
        auto append_places = [&](std::vector<SourcePlace>& to, const std::vector<SourcePlace>& from) {
            for (const SourcePlace& p : from) to.push_back(shifted(p));
        };
        // The part's objects are in place already; their lines count from the text's start now.
        auto shift_slots = [&](std::vector<SourcePlace>& places, Kind kind) {
            const std::size_t first = result.first[kind], end = first + result.filled[kind];
            if (offset != 0)
                for (std::size_t i = first; i < end; ++i) places[i] = shifted(places[i]);
        };
        Scene& s = result_.scene;
        ScenePlaces& places = result_.places;
        if (part.places.ambient.line != 0) {
            s.ambient = part.scene.ambient;
            places.ambient = shifted(part.places.ambient);
        }
        if (part.places.camera.line != 0) {
            s.camera = part.scene.camera;
            places.camera = shifted(part.places.camera);
        }
        append(s.lights, part.scene.lights);
        append_places(places.lights, part.places.lights);
        shift_slots(places.spheres, Kind::Sphere);
        shift_slots(places.planes, Kind::Plane);
        shift_slots(places.cylinders, Kind::Cylinder);
        shift_slots(places.cones, Kind::Cone);
        for (BumpReference& b : part.bump_references) {
            b.line = line_at(offset, b.line);
            result_.bump_references.push_back(std::move(b));
        }
    }

    void check_complete(int last_line) const {
        const Scene& s = result_.scene;
        const char* missing = nullptr;
        if (ambient_line_ == 0)
            missing = "an ambient 'A' line";
        else if (camera_line_ == 0)
            missing = "a camera 'C' line";
        else if (s.lights.empty())
            missing = "at least one light 'L' line";
        // No object is fine: the image is the background, and a scene can be built from nothing.
        if (missing) {
            throw SceneError(file_, last_line, 1, std::string("expected ") + missing + ", found end of file");
        }
        const ScenePlaces& p = result_.places;
        for (const auto& [places, name] : {std::pair{&p.spheres, "spheres"},
                                           {&p.planes, "planes"},
                                           {&p.cylinders, "cylinders"},
                                           {&p.cones, "cones"}}) {
            if (places->size() > kMaxObjectsOfAKind) {
                throw SceneError(
                    file_, (*places)[kMaxObjectsOfAKind].line, 1,
                    "expected at most " + std::to_string(kMaxObjectsOfAKind) + " " + name + ", found more");
            }
        }
    }

    const std::string& file_;
    ParsedScene result_;
    int ambient_line_ = 0;
    int camera_line_ = 0;
};

// Below this many bytes a part is not worth a thread of its own (a scene of 20k objects).
constexpr std::size_t kMinPartBytes = std::size_t(1) << 20;

// `count` pieces of about equal size, each but the last ending with a line end (some may be
// empty when lines are long).
std::vector<std::string_view> split_at_lines(std::string_view text, int count) {
    std::vector<std::string_view> parts;
    std::size_t begin = 0;
    for (int k = 1; k < count; ++k) {
        std::size_t end = std::max(begin, text.size() / std::size_t(count) * std::size_t(k));
        end = text.find('\n', end);
        end = end == std::string_view::npos ? text.size() : end + 1;
        parts.push_back(text.substr(begin, end - begin));
        begin = end;
    }
    parts.push_back(text.substr(begin));
    return parts;
}

}  // namespace

ParsedScene parse_scene(std::string_view text, const std::string& file_name, const ParseOptions& options) {
    // A UTF-8 byte order mark (some Windows editors write one) carries no meaning.
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    const int threads = available_threads();
    int count = options.parts;
    if (count <= 0)
        count = int(std::clamp<std::size_t>(text.size() / kMinPartBytes, 1, std::size_t(threads)));
    const std::vector<std::string_view> pieces = split_at_lines(text, count);
    std::vector<PartResult> parts(pieces.size());
    // Each part's elements are counted first, so that the objects' lists are made once at their
    // size and each part fills its own slots of them.
    std::vector<ElementCounts> counts(pieces.size());
    fork_join(count, threads, [&](int k) { counts[k] = count_elements(pieces[k]); });
    ParsedScene objects;
    ElementCounts total;
    for (std::size_t k = 0; k < parts.size(); ++k) {
        parts[k].objects = &objects;
        parts[k].first = total;
        total += counts[k];
    }
    make_slots(objects, total);
    fork_join(count, threads, [&](int k) {
        reserve_fresh(parts[k].parsed.scene.lights, counts[k][Kind::Light]);
        PartParser(file_name, parts[k]).parse(pieces[k]);
    });
    return SceneAssembler(file_name).assemble(parts, objects);
}
// About 5 million objects; generated scenes bigger than that are built in memory, not parsed.
constexpr std::size_t kMaxSceneFileBytes = std::size_t(256) << 20;

ParsedScene parse_scene_file(const std::string& path) {
    // A missing file and a directory are said as such, as a person would (also in the window).
    auto cannot = [&](const char* what, int error) {
        if (error == ENOENT) return SceneError(path, 0, 0, "does not exist");
        if (error == EISDIR) return SceneError(path, 0, 0, "is a directory, not a scene file");
        return SceneError(path, 0, 0, std::string(what) + ": " + std::strerror(error));
    };
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw cannot("cannot open file", errno);
    // fopen succeeds on a directory; reading it would fail with a less clear message.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw cannot("cannot open file", EISDIR);
    // A regular file that is too large is refused from its size, before anything is read.
    auto too_large = [&](const std::string& found) {
        return SceneError(path, 0, 0,
                          "expected a scene file of at most " + std::to_string(kMaxSceneFileBytes >> 20) +
                              " MiB, found " + found);
    };
    std::string text;
    if (std::filesystem::is_regular_file(path, ec)) {
        const std::uintmax_t size = std::filesystem::file_size(path, ec);
        if (!ec && size > kMaxSceneFileBytes) throw too_large(std::to_string(size >> 20) + " MiB");
        if (!ec) {  // read into one block: growing it copies and faults every page again
            text.reserve(std::size_t(size) + 1);
            advise_huge_pages(text.data(), text.capacity());
        }
    }
    char buffer[1 << 16];
    std::size_t got = 0;
    // After a NUL byte the parser stops at that line at the latest (NUL is never valid), so
    // reading ends once that line has ended or outgrown the line limit: /dev/zero fails at once.
    std::size_t nul = std::string::npos;
    bool cut = false;  // stopped inside an overlong line
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        text.append(buffer, got);
        if (nul == std::string::npos) {
            const std::size_t at = text.find('\0', text.size() - got);
            if (at != std::string::npos) nul = at;
        }
        if (nul != std::string::npos) {
            const std::size_t line_start = text.rfind('\n', nul);
            const std::size_t begin = line_start == std::string::npos ? 0 : line_start + 1;
            if (text.find('\n', nul) != std::string::npos) break;
            if (text.size() - begin > kMaxLineLength + 1) {
                cut = true;
                break;
            }
        }
        // A bound keeps an endless device or pipe from being read forever.
        if (text.size() > kMaxSceneFileBytes) throw too_large("more");
    }
    if (std::ferror(file.get())) throw cannot("cannot read file", errno);
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw SceneError(path, 0, 0, kEmptySceneFile);
    if (!cut) return parse_scene(text, path);
    const std::size_t read = text.size() - (text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
    text.resize(text.size() - read + kMaxLineLength + 1);  // the line's error is its length
    try {
        return parse_scene(text, path);
    } catch (const SceneError& e) {
        if (e.column() != int(kMaxLineLength) + 1) throw;
        throw SceneError(path, e.line(), e.column(),
                         "line too long: expected at most " + std::to_string(kMaxLineLength) +
                             " characters, found more than " + std::to_string(read));
    }
}

}  // namespace rt

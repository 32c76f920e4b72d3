// The .rt parser: the text is split into lines, each line into tokens, and each element
// reads its fields from the tokens with a strict number grammar. The first error stops parsing.
#include "scene/parser.h"

#include <array>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "scene/parameters.h"

namespace rt {

namespace {

constexpr std::size_t kMaxLineLength = 4096;
constexpr std::size_t kQuoteLimit = 40;                  // longer tokens are cut in messages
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

// The format's ranges come from the parameter table (scene/parameters.h).
constexpr const Range& kCoordinate = param::coordinate.hard;
constexpr const Range& kSize = param::size.hard;
constexpr const Range& kAmbientRatio = param::ambient.hard;
constexpr const Range& kBrightness = param::light_brightness.hard;
constexpr const Range& kFov = param::fov.hard;
constexpr const Range& kDirectionComponent = param::direction.hard;
constexpr const Range& kColourComponent = param::colour.hard;

// ---- Tokens -----------------------------------------------------------------------------------------

struct Token {
    std::string_view text;
    int column = 0;  // 1-based byte offset of the first character
};

// Splits one line (no line end) into tokens up to a comment. Control characters are refused
// anywhere; bytes beyond ASCII only inside comments, where UTF-8 text is harmless.
// Returns the column just past the last token, where "end of line" is reported.
int tokenize(std::string_view line, std::vector<Token>& tokens, const std::string& file, int line_number) {
    tokens.clear();
    bool in_comment = false;
    std::size_t token_start = std::string_view::npos;
    int end_column = 1;
    auto close_token = [&](std::size_t end) {
        if (token_start == std::string_view::npos) return;
        tokens.push_back({line.substr(token_start, end - token_start), static_cast<int>(token_start) + 1});
        end_column = static_cast<int>(end) + 1;
        token_start = std::string_view::npos;
    };
    for (std::size_t i = 0; i < line.size(); ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        const int column = static_cast<int>(i) + 1;
        if ((c < 0x20 && c != '\t') || c == 0x7F) {
            throw SceneError(file, line_number, column,
                             "expected printable text, found control character " + hex_byte(c));
        }
        if (in_comment) continue;
        if (c >= 0x80) {
            throw SceneError(
                file, line_number, column,
                "expected ASCII text (other bytes are allowed only in comments), found byte " + hex_byte(c));
        }
        if (is_blank(static_cast<char>(c))) {
            close_token(i);
        } else if (c == '#' && token_start == std::string_view::npos) {
            in_comment = true;  // '#' starting a field comments out the rest of the line
        } else if (token_start == std::string_view::npos) {
            token_start = i;
        }
    }
    if (!in_comment) close_token(line.size());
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
        const auto parts =
            components(token, field, "x,y,z (3 numbers separated by single commas, no spaces)");
        Vec3 v;
        for (int i = 0; i < 3; ++i) v[i] = number_of(parts[i], {field, kNames[i]}, range);
        return v;
    }

    double number_of(const Token& token, Field field, const Range& range) const {
        const bool valid = is_decimal(token.text);
        const double value = valid ? to_double(token.text) : 0.0;
        if (!valid || !range.contains(value)) {
            fail(token.column, field,
                 std::string("expected ") + range.text + ", found " + describe(token.text) +
                     (valid ? "" : number_hint(token.text)));
        }
        return value;
    }

    Color8 colour_of(const Token& token, const char* field) const {
        static const char* const kNames[] = {"R", "G", "B"};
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

// ---- The whole scene --------------------------------------------------------------------------------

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

class SceneParser {
public:
    explicit SceneParser(const std::string& file) : file_(file) {}

    ParsedScene parse(std::string_view text) {
        // A UTF-8 byte order mark (some Windows editors write one) carries no meaning.
        if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
        int line_number = 0;
        std::size_t pos = 0;
        while (pos < text.size()) {
            const std::size_t newline = text.find('\n', pos);
            const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
            std::string_view line = text.substr(pos, end - pos);
            if (line.ends_with('\r')) line.remove_suffix(1);
            if (line_number < INT_MAX) ++line_number;
            parse_line(line, line_number);
            pos = end + 1;
        }
        check_complete(line_number < 1 ? 1 : line_number);
        return std::move(result_);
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
        if (id->kind == Kind::Ambient) declare_once(ambient_line_, *id, number);
        if (id->kind == Kind::Camera) declare_once(camera_line_, *id, number);
        LineReader reader(file_, number, tokens_, end_column, id->name);
        parse_element(id->kind, reader);
        place_of(id->kind) = SourcePlace{number, tokens_[0].column};
    }

    // The place of the element just parsed (its list already holds it).
    SourcePlace& place_of(Kind kind) {
        ScenePlaces& p = result_.places;
        auto next = [](std::vector<SourcePlace>& list) -> SourcePlace& { return list.emplace_back(); };
        switch (kind) {
            case Kind::Ambient:
                return p.ambient;
            case Kind::Camera:
                return p.camera;
            case Kind::Light:
                return next(p.lights);
            case Kind::Sphere:
                return next(p.spheres);
            case Kind::Plane:
                return next(p.planes);
            case Kind::Cylinder:
                return next(p.cylinders);
            case Kind::Cone:
                break;
        }
        return next(p.cones);
    }

    static const Identifier* find_identifier(std::string_view text) {
        for (const Identifier& id : kIdentifiers) {
            if (id.text == text) return &id;
        }
        return nullptr;
    }

    void parse_element(Kind kind, LineReader& in) {
        Scene& s = result_.scene;
        auto& bumps = result_.bump_references;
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
                Sphere sp;
                sp.center = in.position("centre");
                sp.diameter = in.number("diameter", kSize);
                sp.color = in.colour("colour");
                sp.options = in.options(bumps);
                s.spheres.push_back(std::move(sp));
                break;
            }
            case Kind::Plane: {
                Plane pl;
                pl.point = in.position("point");
                pl.normal = in.direction("normal");
                pl.color = in.colour("colour");
                pl.options = in.options(bumps);
                s.planes.push_back(std::move(pl));
                break;
            }
            case Kind::Cylinder:
                s.cylinders.push_back(read_body<Cylinder>(in));
                break;
            case Kind::Cone:
                s.cones.push_back(read_body<Cone>(in));
                break;
        }
    }

    // Cylinders and cones share their fields.
    template <class Body>
    Body read_body(LineReader& in) {
        Body body;
        body.center = in.position("centre");
        body.axis = in.direction("axis");
        body.diameter = in.number("diameter", kSize);
        body.height = in.number("height", kSize);
        body.color = in.colour("colour");
        body.options = in.options(result_.bump_references);
        return body;
    }

    // A and C may appear once; the error points at the second one and names the first.
    void declare_once(int& first_line, const Identifier& id, int number) {
        if (first_line != 0) {
            throw SceneError(file_, number, tokens_[0].column,
                             std::string(id.name) + ": expected one '" + std::string(id.text) +
                                 "' line, found a second one (already declared at line " +
                                 std::to_string(first_line) + ")");
        }
        first_line = number;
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
    }

    const std::string& file_;
    ParsedScene result_;
    std::vector<Token> tokens_;  // reused for every line
    int ambient_line_ = 0;
    int camera_line_ = 0;
};

}  // namespace

ParsedScene parse_scene(std::string_view text, const std::string& file_name) {
    return SceneParser(file_name).parse(text);
}

// About 5 million objects; generated scenes bigger than that are built in memory, not parsed.
constexpr std::size_t kMaxSceneFileBytes = std::size_t(256) << 20;

ParsedScene parse_scene_file(const std::string& path) {
    auto cannot = [&](const char* what, int error) {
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
    if (std::filesystem::is_regular_file(path, ec)) {
        const std::uintmax_t size = std::filesystem::file_size(path, ec);
        if (!ec && size > kMaxSceneFileBytes) throw too_large(std::to_string(size >> 20) + " MiB");
    }
    std::string text;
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

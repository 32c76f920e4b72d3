// Height maps: PNG through stb_image, XPM (the original's format) with a small parser of our own.
#include "texture/height_map.h"

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <unordered_map>

#include "texture/x11_colours.h"

namespace rt {

namespace {

constexpr long long kMaxTexels = 64LL * 1024 * 1024;
constexpr std::size_t kMaxFileBytes = std::size_t(256) << 20;
constexpr int kMaxCharsPerPixel = 8;  // keys then fit in a uint64
// None (transparent) is the lowest height, as black: what is not painted is not raised.
constexpr float kTransparentHeight = 0.0f;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw std::runtime_error("height map '" + path + "': " + what);
}

[[noreturn]] void fail_at(const std::string& path, int line, const std::string& what) {
    fail(path, "line " + std::to_string(line) + ": " + what);
}

[[noreturn]] void fail_at(const std::string& path, int line, int column, const std::string& what) {
    fail(path, "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what);
}

std::string read_file(const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!file) fail(path, std::string("cannot open: ") + std::strerror(errno));
    // fopen succeeds on a directory; say so instead of a read error.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        fail(path, std::string("cannot open: ") + std::strerror(EISDIR));
    // A map is data on disk; a device or a pipe could be endless (/dev/zero).
    if (!std::filesystem::is_regular_file(path, ec)) fail(path, "expected a regular file");
    const auto too_large = [&](const std::string& found) {
        fail(path,
             "expected a file of at most " + std::to_string(kMaxFileBytes >> 20) + " MiB, found " + found);
    };
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxFileBytes) too_large(std::to_string(size >> 20) + " MiB");
    std::string bytes;
    std::array<char, 65536> buffer;
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), file.get())) > 0) {
        bytes.append(buffer.data(), n);
        // A bound keeps a device such as /dev/zero from being read forever.
        if (bytes.size() > kMaxFileBytes) too_large("more");
    }
    if (std::ferror(file.get())) fail(path, std::string("cannot read: ") + std::strerror(errno));
    return bytes;
}

// Grey texels are exactly value / 255: the luminance weights sum to 1 only up to rounding.
float luminance(Color8 c) {
    if (c.r == c.g && c.g == c.b) return float(c.r / 255.0);
    return float((0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0);
}

void check_dimensions(const std::string& path, long long w, long long h, int line) {
    std::string what;
    if (w <= 0 || h <= 0)
        what = "expected a positive width and height, found " + std::to_string(w) + "x" + std::to_string(h);
    else if (w > kMaxTexels / h)  // w * h could overflow (found by fuzzing)
        what = "expected at most " + std::to_string(kMaxTexels) + " texels, found " + std::to_string(w) +
               "x" + std::to_string(h);
    if (what.empty()) return;
    if (line > 0) fail_at(path, line, what);
    fail(path, what);
}

// ---------------------------------------------------------------------------------------------- PNG

bool has_png_signature(std::string_view bytes) {
    static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
    return bytes.size() >= 8 && bytes.compare(0, 8, kSignature, 8) == 0;
}

HeightMap decode_png(const std::string& path, std::string_view bytes) {
    if (bytes.size() > std::size_t(INT_MAX)) fail(path, "file too large");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int len = int(bytes.size());
    int w = 0, h = 0, channels = 0;
    // Check the size before decoding so that a forged header cannot make stb allocate gigabytes.
    if (!stbi_info_from_memory(data, len, &w, &h, &channels))
        fail(path, std::string("cannot decode PNG: ") + stbi_failure_reason());
    check_dimensions(path, w, h, 0);
    stbi_uc* rgb = stbi_load_from_memory(data, len, &w, &h, &channels, 3);
    if (!rgb) fail(path, std::string("cannot decode PNG: ") + stbi_failure_reason());
    HeightMap map{w, h, std::vector<float>(std::size_t(w) * std::size_t(h))};
    for (std::size_t i = 0; i < map.heights.size(); ++i)
        map.heights[i] = luminance({rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]});
    stbi_image_free(rgb);
    return map;
}

// ---------------------------------------------------------------------------------------------- XPM

struct XpmString {
    std::string text;
    int line = 0;             // where the string starts
    int column = 0;           // of its first character, just after the opening quote
    std::string_view source;  // the bytes between the quotes as written, escapes included
};

// The file column of text[offset]: an escape such as \" is two bytes in the file, one in the text.
int column_of(const XpmString& s, std::size_t offset) {
    std::size_t i = 0;
    for (std::size_t n = 0; n < offset && i < s.source.size(); ++n)
        i += s.source[i] == '\\' && i + 1 < s.source.size() ? 2 : 1;
    return s.column + int(i);
}

// Yields the quoted strings of a C-array XPM, skipping comments and all other C syntax.
class XpmStrings {
public:
    XpmStrings(const std::string& path, std::string_view src) : path_(path), src_(src) {}

    std::optional<XpmString> next() {
        while (pos_ < src_.size()) {
            char c = src_[pos_];
            if (c == '\n') {
                new_line();
            } else if (src_.compare(pos_, 2, "/*") == 0) {
                skip_block_comment();
            } else if (src_.compare(pos_, 2, "//") == 0) {
                while (pos_ < src_.size() && src_[pos_] != '\n') ++pos_;
            } else if (c == '"') {
                return read_string();
            } else {
                ++pos_;
            }
        }
        return std::nullopt;
    }

    // The line to report "end of file" at: the last line, not the empty one after a final newline.
    int eof_line() const { return !src_.empty() && src_.back() == '\n' ? line_ - 1 : line_; }

    // The next string, the `i`th (from 0) of `count` that `what` names, or an error at the end.
    XpmString expect(const std::string& what, int i, int count) {
        std::optional<XpmString> s = next();
        if (!s)
            fail_at(path_, eof_line(),
                    "expected " + what + " " + std::to_string(i + 1) + " of " + std::to_string(count) +
                        ", found end of file");
        return *std::move(s);
    }

private:
    void skip_block_comment() {
        pos_ += 2;
        while (pos_ < src_.size() && src_.compare(pos_, 2, "*/") != 0) {
            if (src_[pos_] == '\n')
                new_line();
            else
                ++pos_;
        }
        pos_ = std::min(pos_ + 2, src_.size());
    }

    void new_line() {
        ++line_;
        line_start_ = ++pos_;
    }

    XpmString read_string() {
        ++pos_;  // opening quote
        XpmString s{{}, line_, int(pos_ - line_start_) + 1, {}};
        const std::size_t start = pos_;
        while (pos_ < src_.size() && src_[pos_] != '"' && src_[pos_] != '\n') {
            if (src_[pos_] == '\\' && pos_ + 1 < src_.size() && src_[pos_ + 1] != '\n') ++pos_;
            s.text += src_[pos_++];
        }
        if (pos_ >= src_.size() || src_[pos_] != '"')
            fail_at(path_, line_,
                    "expected a closing '\"', found " +
                        std::string(pos_ >= src_.size() ? "end of file" : "end of line"));
        s.source = src_.substr(start, pos_ - start);
        ++pos_;  // closing quote
        return s;
    }

    const std::string& path_;
    std::string_view src_;
    std::size_t pos_ = 0;
    std::size_t line_start_ = 0;
    int line_ = 1;
};

// A string as shown in messages: quoted, shortened, control bytes escaped.
std::string shown(std::string_view s) {
    constexpr std::size_t kMax = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < s.size() && i < kMax; ++i) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        if (std::isprint(c)) {
            out += char(c);
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", unsigned(c));
            out += hex;
        }
    }
    if (s.size() > kMax) out += "...";
    return out + "'";
}

std::vector<std::string_view> split_words(std::string_view s) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        std::size_t start = i;
        while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        if (i > start) words.push_back(s.substr(start, i - start));
    }
    return words;
}

std::optional<long long> parse_int(std::string_view word) {
    long long value = 0;
    auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
    return value;
}

struct XpmHeader {
    int width = 0, height = 0, colours = 0, chars_per_pixel = 0;
};

XpmHeader parse_header(const std::string& path, const XpmString& s) {
    const auto words = split_words(s.text);
    std::array<long long, 4> v{};
    for (std::size_t i = 0; i < v.size(); ++i) {
        std::optional<long long> n = i < words.size() ? parse_int(words[i]) : std::nullopt;
        if (!n)
            fail_at(path, s.line,
                    "expected the values \"WIDTH HEIGHT NCOLORS CHARS_PER_PIXEL\", found " + shown(s.text));
        v[i] = *n;
    }
    check_dimensions(path, v[0], v[1], s.line);
    if (v[2] <= 0 || v[2] > INT_MAX)
        fail_at(path, s.line, "expected a positive number of colours, found " + std::to_string(v[2]));
    if (v[3] <= 0 || v[3] > kMaxCharsPerPixel)
        fail_at(path, s.line,
                "expected 1 to " + std::to_string(kMaxCharsPerPixel) + " characters per pixel, found " +
                    std::to_string(v[3]));
    return {int(v[0]), int(v[1]), int(v[2]), int(v[3])};
}

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    c = char(std::tolower(static_cast<unsigned char>(c)));
    return c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
}

// "#RGB", "#RRGGBB", "#RRRGGGBBB" or "#RRRRGGGGBBBB", each channel rescaled to 0..255 and rounded:
// #F80 is 255,136,0 as ImageMagick reads it (X11 itself pads the digits instead: #F08000).
std::optional<Color8> parse_hex_colour(std::string_view hex) {
    if (hex.empty() || hex.size() % 3 != 0 || hex.size() > 12) return std::nullopt;
    const std::size_t digits = hex.size() / 3;
    const long max = (1L << (4 * digits)) - 1;
    std::array<int, 3> channel{};
    for (std::size_t c = 0; c < 3; ++c) {
        long value = 0;
        for (std::size_t i = 0; i < digits; ++i) {
            int d = hex_digit(hex[c * digits + i]);
            if (d < 0) return std::nullopt;
            value = value * 16 + d;
        }
        channel[c] = int((value * 255 + max / 2) / max);
    }
    return Color8{channel[0], channel[1], channel[2]};
}

bool equals_nocase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

// The keys of a colour line, in the order its value is picked: the colour one first, then grey
// (g: many levels, g4: four), then mono; 's' (a symbolic name) never gives the colour.
constexpr std::array<std::string_view, 5> kVisualKeys = {"c", "g", "g4", "m", "s"};

struct ColourValue {
    bool given = false;
    std::string text;              // the words after the key, joined by single spaces ("light gray")
    std::size_t key_offset = 0;    // in the string, for messages
    std::size_t value_offset = 0;  // of the first word after the key
};

// The colour part of "<chars> c <colour> [m <colour> ...]" (writers may give several keys, in any
// order). Values may be several words ("light gray"), so they run up to the next key.
ColourValue pick_colour_value(const std::string& path, const XpmString& s, std::size_t chars_per_pixel) {
    std::array<ColourValue, kVisualKeys.size()> values;
    ColourValue* current = nullptr;
    for (std::string_view w : split_words(std::string_view(s.text).substr(chars_per_pixel))) {
        const std::size_t offset = std::size_t(w.data() - s.text.data());
        const auto key = std::find(kVisualKeys.begin(), kVisualKeys.end(), w);
        if (key != kVisualKeys.end()) {
            current = &values[std::size_t(key - kVisualKeys.begin())];
            if (current->given)
                fail_at(
                    path, s.line, column_of(s, offset),
                    "expected each key once, found a second '" + std::string(w) + "' in " + shown(s.text));
            current->given = true;
            current->key_offset = offset;
        } else if (!current) {
            fail_at(path, s.line, column_of(s, offset),
                    "expected \"<chars> c <colour>\", found " + shown(s.text));
        } else {
            if (current->text.empty())
                current->value_offset = offset;
            else
                current->text += ' ';
            current->text.append(w);
        }
    }
    for (std::size_t i = 0; i + 1 < kVisualKeys.size(); ++i) {  // all but 's'
        ColourValue& v = values[i];
        if (!v.given) continue;
        if (v.text.empty())
            fail_at(path, s.line, column_of(s, v.key_offset),
                    "expected a colour after '" + std::string(kVisualKeys[i]) + "', found nothing in " +
                        shown(s.text));
        return v;
    }
    fail_at(path, s.line, s.column, "expected \"<chars> c <colour>\", found " + shown(s.text));
}

float colour_height(const std::string& path, const XpmString& s, const ColourValue& value) {
    if (equals_nocase(value.text, "none")) return kTransparentHeight;
    const std::optional<Color8> rgb = value.text[0] == '#'
                                          ? parse_hex_colour(std::string_view(value.text).substr(1))
                                          : find_x11_colour(value.text);
    if (!rgb)
        fail_at(path, s.line, column_of(s, value.value_offset),
                "expected a colour #RGB, #RRGGBB, #RRRRGGGGBBBB, an X11 colour name or None, found " +
                    shown(value.text));
    return luminance(*rgb);
}

std::uint64_t key_code(std::string_view key) {
    std::uint64_t code = 0;
    for (char c : key) code = (code << 8) | static_cast<unsigned char>(c);
    return code;
}

using ColourTable = std::unordered_map<std::uint64_t, float>;

ColourTable parse_colours(const std::string& path, XpmStrings& strings, const XpmHeader& header) {
    ColourTable table;
    for (int i = 0; i < header.colours; ++i) {
        const XpmString s = strings.expect("colour", i, header.colours);
        const std::size_t cpp = std::size_t(header.chars_per_pixel);
        if (s.text.size() <= cpp)
            fail_at(path, s.line, s.column, "expected \"<chars> c <colour>\", found " + shown(s.text));
        const std::string_view key = std::string_view(s.text).substr(0, cpp);
        const float height = colour_height(path, s, pick_colour_value(path, s, cpp));
        if (!table.emplace(key_code(key), height).second)
            fail_at(path, s.line, s.column, "expected a new colour key, found duplicate " + shown(key));
    }
    return table;
}

void parse_row(const std::string& path, const XpmString& s, int row, const XpmHeader& header,
               const ColourTable& colours, std::vector<float>& heights) {
    const std::size_t cpp = std::size_t(header.chars_per_pixel);
    const std::size_t expected = std::size_t(header.width) * cpp;
    if (s.text.size() != expected)
        fail_at(path, s.line,
                "pixel row " + std::to_string(row + 1) + ": expected " + std::to_string(expected) +
                    " characters, found " + std::to_string(s.text.size()));
    for (int x = 0; x < header.width; ++x) {
        const std::string_view key = std::string_view(s.text).substr(std::size_t(x) * cpp, cpp);
        auto it = colours.find(key_code(key));
        if (it == colours.end())
            fail_at(path, s.line, column_of(s, std::size_t(x) * cpp),
                    "pixel " + std::to_string(x + 1) + " of row " + std::to_string(row + 1) +
                        ": expected a defined colour key, found " + shown(key));
        heights.push_back(it->second);
    }
}

HeightMap parse_xpm(const std::string& path, std::string_view bytes) {
    XpmStrings strings(path, bytes);
    std::optional<XpmString> first = strings.next();
    if (!first)
        fail_at(path, strings.eof_line(),
                "expected the values \"WIDTH HEIGHT NCOLORS CHARS_PER_PIXEL\", found end of file");
    const XpmHeader header = parse_header(path, *first);
    const ColourTable colours = parse_colours(path, strings, header);

    HeightMap map{header.width, header.height, {}};
    // Grow with the rows actually present: a forged header alone must not allocate the maximum.
    map.heights.reserve(std::min(std::size_t(header.width) * std::size_t(header.height), bytes.size()));
    for (int row = 0; row < header.height; ++row) {
        parse_row(path, strings.expect("pixel row", row, header.height), row, header, colours, map.heights);
    }
    return map;  // anything after the rows (XPMEXT extensions) is ignored
}

}  // namespace

HeightMap decode_height_map(std::string_view bytes, const std::string& path) {
    return has_png_signature(bytes) ? decode_png(path, bytes) : parse_xpm(path, bytes);
}

HeightMap load_height_map(const std::string& path) {
    return decode_height_map(read_file(path), path);
}

}  // namespace rt

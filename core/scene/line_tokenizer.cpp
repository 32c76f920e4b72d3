// Nearly every line of a big scene is short printable ASCII: SSE2 finds its blanks in four
// compares. The general loop handles the rest: long lines, comments and bytes to refuse.
#include "scene/line_tokenizer.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "scene/parser.h"

namespace rt::parsing {

namespace {

std::string hex_byte(unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(c));
    return buf;
}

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

}  // namespace

// Bytes beyond ASCII are allowed only inside comments, where UTF-8 text is harmless.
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

}  // namespace rt::parsing

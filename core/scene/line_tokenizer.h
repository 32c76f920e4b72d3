// A .rt text cut into lines, and a line into its tokens (the fields between blanks, up to a '#'
// comment), with the column of each for messages.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rt::parsing {

// Longer lines are refused (an element line is far shorter); it also bounds what is read of a
// file whose line never ends.
inline constexpr std::size_t kMaxLineLength = 4096;

inline bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

struct Token {
    std::string_view text;
    int column = 0;  // 1-based byte offset of the first character
};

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

// Splits one line (no line end) into `tokens` up to a comment. Control characters are refused
// anywhere, bytes beyond ASCII outside comments: SceneError at FILE:LINE_NUMBER:COLUMN.
// Returns the column just past the last token, where "end of line" is reported.
int tokenize(std::string_view line, std::vector<Token>& tokens, const std::string& file, int line_number);

}  // namespace rt::parsing

// Counting is a quick pass over the text before parsing, which needs no tokens nor checks.
#include "scene/element_kinds.h"

#include "scene/line_tokenizer.h"

namespace rt::parsing {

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

}  // namespace rt::parsing

// The .rt parser's entry points. A big text is cut at line ends into parts parsed on all threads
// (scene/part_parser.h) and joined in order (scene/scene_assembler.h), where the checks that need
// the whole text run (one A and one C, the required elements). The first error stops parsing.
#include "scene/parser.h"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "base/fork_join.h"
#include "base/fresh_memory.h"
#include "scene/element_kinds.h"
#include "scene/line_tokenizer.h"
#include "scene/part_parser.h"
#include "scene/scene_assembler.h"
#include "scene/scene_file_reader.h"

namespace rt {

namespace {

std::string what_text(const std::string& file, int line, int column, const std::string& message) {
    if (line <= 0) return file + ": " + message;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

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

SceneError::SceneError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(what_text(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

ParsedScene parse_scene(std::string_view text, const std::string& file_name, const ParseOptions& options) {
    using namespace parsing;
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
        reserve_fresh(parts[k].parsed.scene.lights, counts[k][ItemKind::light]);
        parse_part(pieces[k], file_name, parts[k]);
    });
    return assemble_scene(parts, objects, file_name, options.fragment);
}

ParsedScene parse_scene_file(const std::string& path) {
    using parsing::kMaxLineLength;
    const parsing::SceneFileText file = parsing::read_scene_file(path);
    if (file.cut_line_bytes == 0) return parse_scene(file.text, path);
    // Reading stopped inside an overlong line: its error says how much of it was read.
    try {
        return parse_scene(file.text, path);
    } catch (const SceneError& e) {
        if (e.column() != int(kMaxLineLength) + 1) throw;
        throw SceneError(path, e.line(), e.column(),
                         "line too long: expected at most " + std::to_string(kMaxLineLength) +
                             " characters, found more than " + std::to_string(file.cut_line_bytes));
    }
}

}  // namespace rt

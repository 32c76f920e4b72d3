// Reads a scene file into memory, bounded: a file that is too large is refused before it is
// read, an endless device or pipe after the bound, and a file with a NUL byte (never valid) only
// up to the end of that line.
#pragma once

#include <cstddef>
#include <string>

namespace rt::parsing {

// About 5 million objects; generated scenes bigger than that are built in memory, not parsed.
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t(256) << 20;

struct SceneFileText {
    std::string text;
    // Not 0 when reading stopped inside an overlong line after a NUL byte: the bytes of that
    // line that were read. `text` then holds the line's first kMaxLineLength + 1 bytes, enough
    // for the parser to find the line too long.
    std::size_t cut_line_bytes = 0;
};

// Throws SceneError: a file that is missing, a directory, unreadable, too large or blank
// (parser.h's parse_scene_file says how).
SceneFileText read_scene_file(const std::string& path);

}  // namespace rt::parsing

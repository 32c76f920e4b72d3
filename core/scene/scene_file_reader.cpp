// A file of known size is read into one block reserved for it: growing the text would copy it
// and fault every page again.
#include "scene/scene_file_reader.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

#include "base/fresh_memory.h"
#include "scene/line_tokenizer.h"
#include "scene/parser.h"

namespace rt::parsing {

namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

// A missing file and a directory are said as such, as a person would (also in the window).
SceneError cannot(const std::string& path, const char* what, int error) {
    if (error == ENOENT) return SceneError(path, 0, 0, "does not exist");
    if (error == EISDIR) return SceneError(path, 0, 0, "is a directory, not a scene file");
    return SceneError(path, 0, 0, std::string(what) + ": " + std::strerror(error));
}

SceneError too_large(const std::string& path, const std::string& found) {
    return SceneError(path, 0, 0,
                      "expected a scene file of at most " + std::to_string(kMaxSceneFileBytes >> 20) +
                          " MiB, found " + found);
}

File open_scene_file(const std::string& path) {
    File file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw cannot(path, "cannot open file", errno);
    // fopen succeeds on a directory; reading it would fail with a less clear message.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw cannot(path, "cannot open file", EISDIR);
    return file;
}

// A regular file that is too large is refused from its size, before anything is read.
void reserve_for_file(const std::string& path, std::string& text) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) return;
    if (size > kMaxSceneFileBytes) throw too_large(path, std::to_string(size >> 20) + " MiB");
    text.reserve(std::size_t(size) + 1);
    advise_huge_pages(text.data(), text.capacity());
}

// Appends the file to `text`; true if reading stopped inside an overlong line. After a NUL byte
// the parser stops at that line at the latest, so reading ends once that line has ended or
// outgrown the line limit: /dev/zero fails at once.
bool read_bounded(std::FILE* file, const std::string& path, std::string& text) {
    char buffer[1 << 16];
    std::size_t got = 0;
    std::size_t nul = std::string::npos;
    bool cut = false;
    while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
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
        if (text.size() > kMaxSceneFileBytes) throw too_large(path, "more");
    }
    if (std::ferror(file)) throw cannot(path, "cannot read file", errno);
    return cut;
}

}  // namespace

SceneFileText read_scene_file(const std::string& path) {
    const File file = open_scene_file(path);
    SceneFileText out;
    reserve_for_file(path, out.text);
    const bool cut = read_bounded(file.get(), path, out.text);
    std::string& text = out.text;
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw SceneError(path, 0, 0, kEmptySceneFile);
    if (cut) {
        const std::size_t last_line = text.rfind('\n');
        out.cut_line_bytes = text.size() - (last_line == std::string::npos ? 0 : last_line + 1);
        text.resize(text.size() - out.cut_line_bytes + kMaxLineLength + 1);
    }
    return out;
}

}  // namespace rt::parsing

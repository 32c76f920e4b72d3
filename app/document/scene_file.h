// Scene files on disk: an atomic text save (a crash or a full disk never loses the old file) and
// the stamp a watcher compares to notice that an editor saved the file.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace rt {

// Writes `text` to a temporary file in the same folder, fsyncs it, renames it over `path` and
// syncs the folder. An existing file keeps its permission bits. On failure the old file is
// untouched, no temporary file is left, and std::runtime_error names the path and the reason.
void save_text_atomic(const std::string& path, std::string_view text);

// What a poll compares: a changed modification time, size or inode (an editor that saves by
// rename) means the file changed. exists is false when the file cannot be stat'ed.
struct FileStamp {
    bool exists = false;
    std::int64_t mtime_ns = 0;
    std::int64_t size = 0;
    std::uint64_t inode = 0;
    bool operator==(const FileStamp&) const = default;
};

FileStamp file_stamp(const std::string& path);

// The whole file; throws std::runtime_error when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace rt

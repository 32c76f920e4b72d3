#include "document/scene_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rt {

namespace {

std::string errno_text(const char* what) {
    return std::string(what) + ": " + std::strerror(errno);
}

std::string folder_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

// The mode a new file gets from open(0666) under the current umask, read without umask() (which
// would race with other threads creating files).
mode_t default_mode() {
    std::ifstream status("/proc/self/status");
    std::string line;
    mode_t mask = 022;
    while (std::getline(status, line)) {
        if (line.rfind("Umask:", 0) == 0) mask = mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
    }
    return 0666 & ~mask;
}

std::string write_all(int fd, std::string_view text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno_text("write");
        if (n == 0) return "write: no progress";
        done += std::size_t(n);
    }
    return {};
}

}  // namespace

void save_text_atomic(const std::string& path, std::string_view text) {
    auto fail = [&](const std::string& reason) {
        throw std::runtime_error("cannot save '" + path + "': " + reason);
    };
    if (path.empty()) fail("no file name");
    struct stat old {};
    const bool replacing = ::stat(path.c_str(), &old) == 0;
    if (replacing && !S_ISREG(old.st_mode)) fail("not a regular file");

    // A hidden name in the same folder, so rename() stays on one file system.
    const std::string dir = folder_of(path);
    const std::string base = path.substr(path.find_last_of('/') + 1);
    std::string temp = (dir == "/" ? "/" : dir + "/") + "." + base + ".tmp-XXXXXX";
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) fail(errno_text(("cannot create a temporary file in " + dir).c_str()));
    temp = name.data();

    std::string error = write_all(fd, text);
    if (error.empty() && ::fchmod(fd, replacing ? (old.st_mode & 07777) : default_mode()) != 0)
        error = errno_text("fchmod");
    if (error.empty() && ::fsync(fd) != 0) error = errno_text("fsync");
    if (::close(fd) != 0 && error.empty()) error = errno_text("close");
    if (error.empty() && ::rename(temp.c_str(), path.c_str()) != 0) error = errno_text("rename");
    if (!error.empty()) {
        ::unlink(temp.c_str());
        fail(error);
    }
    // Makes the rename durable; a failure here does not undo the complete write.
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)::fsync(dfd);
        ::close(dfd);
    }
}

FileStamp file_stamp(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    return {true, std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec, std::int64_t(st.st_size),
            std::uint64_t(st.st_ino)};
}

std::string read_text_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
    std::stringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw std::runtime_error("cannot read '" + path + "'");
    return ss.str();
}

}  // namespace rt

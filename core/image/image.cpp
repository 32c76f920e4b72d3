// PNG input/output through stb (implementations live in libstb) and image comparison metrics.
#include "image/image.h"

#include <fcntl.h>
#include <stb_image.h>
#include <stb_image_write.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace rt {

namespace {

[[noreturn]] void fail_write(const std::string& path, const std::string& reason) {
    throw std::runtime_error("cannot write PNG '" + path + "': " + reason);
}

std::string errno_text(const char* what) {
    return std::string(what) + ": " + std::strerror(errno);
}

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

std::vector<unsigned char> encode_png(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 || image.width > INT_MAX / 3)
        fail_write(path, "invalid size " + std::to_string(image.width) + "x" + std::to_string(image.height));
    if (image.rgb.size() != std::size_t(image.width) * std::size_t(image.height) * 3)
        fail_write(path, "pixel buffer holds " + std::to_string(image.rgb.size()) + " bytes, expected " +
                             std::to_string(std::size_t(image.width) * std::size_t(image.height) * 3));
    std::vector<unsigned char> png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 3, image.rgb.data(),
                                image.width * 3))
        fail_write(path, "PNG encoding failed");
    return png;
}

// The process umask without changing it (umask() would race with other threads creating files).
mode_t current_umask() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
    }
    return 022;
}

// Writes all bytes, retrying short writes and EINTR. Returns an error text, empty on success.
std::string write_all(int fd, const std::vector<unsigned char>& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno_text("write");
        if (n == 0) return "write: no progress";
        done += std::size_t(n);
    }
    return {};
}

// Writes, syncs and closes the temporary file; the fd is closed whatever happens.
std::string fill_temporary(int fd, const std::vector<unsigned char>& bytes) {
    std::string error = write_all(fd, bytes);
    if (error.empty() && ::fchmod(fd, 0644 & ~current_umask()) != 0) error = errno_text("fchmod");
    if (error.empty() && ::fsync(fd) != 0) error = errno_text("fsync");
    if (::close(fd) != 0 && error.empty()) error = errno_text("close");
    return error;
}

// Best effort: makes the rename itself durable. Failure here does not undo a complete write.
void sync_directory_of(const std::string& path) {
    std::size_t slash = path.find_last_of('/');
    std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

}  // namespace

Image read_png(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
    if (!data) {
        const char* reason = stbi_failure_reason();
        throw std::runtime_error("cannot read PNG '" + path + "': " + (reason ? reason : "unknown error"));
    }
    Image image(w, h);
    std::memcpy(image.rgb.data(), data, image.rgb.size());
    stbi_image_free(data);
    return image;
}

void write_png_atomic(const std::string& path, const Image& image) {
    const std::vector<unsigned char> png = encode_png(path, image);

    std::string temp = path + ".tmp.XXXXXX";
    int fd = ::mkstemp(temp.data());
    if (fd < 0) fail_write(path, errno_text("cannot create temporary file"));

    std::string error = fill_temporary(fd, png);
    if (error.empty() && ::rename(temp.c_str(), path.c_str()) != 0) error = errno_text("rename");
    if (!error.empty()) {
        ::unlink(temp.c_str());
        fail_write(path, error);
    }
    sync_directory_of(path);
}

ImageDiff compare_images(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
        throw std::invalid_argument("compare_images: size mismatch " + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                    std::to_string(b.height));
    ImageDiff diff;
    double sum_sq = 0.0, sum_abs = 0.0;
    for (std::size_t p = 0; p + 2 < a.rgb.size(); p += 3) {
        bool differs = false;
        for (std::size_t c = p; c < p + 3; ++c) {
            int d = std::abs(int(a.rgb[c]) - int(b.rgb[c]));
            sum_sq += double(d) * d;
            sum_abs += d;
            if (d > diff.max_diff) diff.max_diff = d;
            differs = differs || d != 0;
        }
        if (differs) ++diff.differing_pixels;
    }
    const std::size_t n = a.rgb.size();
    diff.rmse = n ? std::sqrt(sum_sq / double(n)) : 0.0;
    diff.mean_diff = n ? sum_abs / double(n) : 0.0;
    diff.psnr =
        diff.rmse == 0.0 ? std::numeric_limits<double>::infinity() : 20.0 * std::log10(255.0 / diff.rmse);
    return diff;
}

}  // namespace rt

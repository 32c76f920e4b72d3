// PNG input/output through stb (implementations live in libstb) and image comparison metrics.
#include "image/image.h"

#include <fcntl.h>
#include <stb_image.h>
#include <stb_image_write.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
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
    throw std::runtime_error("cannot write image '" + path + "': " + reason);
}

std::string errno_text(const char* what) {
    return std::string(what) + ": " + std::strerror(errno);
}

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

// Binary PPM (P6): a header and the RGB bytes as they are.
std::vector<unsigned char> encode_ppm(const Image& image) {
    const std::string header =
        "P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
    std::vector<unsigned char> out(header.begin(), header.end());
    out.insert(out.end(), image.rgb.begin(), image.rgb.end());
    return out;
}

std::vector<unsigned char> encode(const std::string& path, const Image& image, ImageFormat format) {
    if (image.width <= 0 || image.height <= 0 || image.width > INT_MAX / 3)
        fail_write(path, "invalid size " + std::to_string(image.width) + "x" + std::to_string(image.height));
    if (image.rgb.size() != std::size_t(image.width) * std::size_t(image.height) * 3)
        fail_write(path, "pixel buffer holds " + std::to_string(image.rgb.size()) + " bytes, expected " +
                             std::to_string(std::size_t(image.width) * std::size_t(image.height) * 3));
    if (format == ImageFormat::ppm) return encode_ppm(image);
    std::vector<unsigned char> out;
    const int w = image.width, h = image.height;
    const void* data = image.rgb.data();
    int ok = 0;
    switch (format) {
        case ImageFormat::png:
            ok = stbi_write_png_to_func(append_bytes, &out, w, h, 3, data, w * 3);
            break;
        case ImageFormat::bmp:
            ok = stbi_write_bmp_to_func(append_bytes, &out, w, h, 3, data);
            break;
        case ImageFormat::tga:
            ok = stbi_write_tga_to_func(append_bytes, &out, w, h, 3, data);
            break;
        case ImageFormat::jpg:
            ok = stbi_write_jpg_to_func(append_bytes, &out, w, h, 3, data, 95);
            break;
        case ImageFormat::ppm:
            break;
    }
    if (!ok) fail_write(path, "encoding failed");
    return out;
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

// Writes the bytes to `path` atomically: a temporary file in the same folder, then rename().
void write_atomic(const std::string& path, const std::vector<unsigned char>& png) {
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
    write_atomic(path, encode(path, image, ImageFormat::png));
}

std::optional<ImageFormat> image_format_for(const std::string& path) {
    if (path == "-") return ImageFormat::png;
    const std::size_t dot = path.find_last_of("./");
    if (dot == std::string::npos || path[dot] != '.') return std::nullopt;
    std::string ext = path.substr(dot + 1);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == "png") return ImageFormat::png;
    if (ext == "bmp") return ImageFormat::bmp;
    if (ext == "tga") return ImageFormat::tga;
    if (ext == "jpg" || ext == "jpeg") return ImageFormat::jpg;
    if (ext == "ppm") return ImageFormat::ppm;
    return std::nullopt;
}

void write_image(const std::string& path, const Image& image) {
    const std::optional<ImageFormat> format = image_format_for(path);
    if (!format) fail_write(path, "unknown image format (expected .png, .bmp, .tga, .jpg, .jpeg or .ppm)");
    const std::vector<unsigned char> bytes = encode(path, image, *format);
    if (path != "-") return write_atomic(path, bytes);
    const std::string error = write_all(STDOUT_FILENO, bytes);
    if (!error.empty()) fail_write("standard output", error);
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

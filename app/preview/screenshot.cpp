#include "preview/screenshot.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "image/image.h"

namespace rt {

namespace {

namespace fs = std::filesystem;

bool writable_folder(const fs::path& dir) {
    std::error_code ec;
    return !dir.empty() && fs::is_directory(dir, ec) && ::access(dir.c_str(), W_OK) == 0;
}

std::string environment(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

// XDG_PICTURES_DIR="$HOME/Pictures" as xdg-user-dirs writes it, from the file's lines.
fs::path pictures_from_user_dirs(const std::string& home) {
    std::string config = environment("XDG_CONFIG_HOME");
    if (config.empty() && !home.empty()) config = home + "/.config";
    std::ifstream in(config + "/user-dirs.dirs");
    for (std::string line; std::getline(in, line);) {
        const std::string key = "XDG_PICTURES_DIR=\"";
        if (line.rfind(key, 0) != 0 || line.back() != '"') continue;
        std::string value = line.substr(key.size(), line.size() - key.size() - 1);
        if (value.rfind("$HOME", 0) == 0) value = home + value.substr(5);
        return value;
    }
    return {};
}

}  // namespace

std::string screenshot_name(const std::string& scene_path, std::time_t when) {
    std::tm local{};
    localtime_r(&when, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    return fs::path(scene_path).stem().string() + "-" + stamp + ".png";
}

std::string screenshot_folder(const std::string& scene_path) {
    std::error_code ec;
    const fs::path beside = fs::absolute(scene_path, ec).parent_path();
    if (writable_folder(beside)) return beside.string();
    const std::string home = environment("HOME");
    for (const fs::path& dir : {fs::path(environment("XDG_PICTURES_DIR")), pictures_from_user_dirs(home),
                                home.empty() ? fs::path() : fs::path(home) / "Pictures", fs::path(home)}) {
        if (writable_folder(dir)) return fs::absolute(dir, ec).string();
    }
    throw std::runtime_error("no writable folder for it (" + beside.string() + " is not)");
}

std::string save_screenshot(const ProgressiveRenderer& renderer, const DisplayFrame& shown,
                            const std::string& scene_path) {
    const Image image = renderer.progress().converged ? renderer.converged_image() : to_image(shown);
    if (image.width <= 0 || image.height <= 0) throw std::runtime_error("nothing rendered yet to save");
    const fs::path folder = screenshot_folder(scene_path);
    const std::string name = screenshot_name(scene_path, std::time(nullptr));
    fs::path path = folder / name;
    std::error_code ec;
    for (int n = 2; fs::exists(path, ec); ++n) {
        path = folder / (name.substr(0, name.size() - 4) + "-" + std::to_string(n) + ".png");
    }
    write_png_atomic(path.string(), image);
    return path.string();
}

}  // namespace rt

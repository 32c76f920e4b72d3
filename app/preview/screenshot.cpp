#include "preview/screenshot.h"

#include <filesystem>
#include <stdexcept>

#include "image/image.h"

namespace rt {

std::string screenshot_name(const std::string& scene_path, std::time_t when) {
    std::tm local{};
    localtime_r(&when, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    return std::filesystem::path(scene_path).stem().string() + "-" + stamp + ".png";
}

std::string save_screenshot(const ProgressiveRenderer& renderer, const DisplayFrame& shown,
                            const std::string& scene_path) {
    const Image image = renderer.progress().converged ? renderer.converged_image() : to_image(shown);
    if (image.width <= 0 || image.height <= 0) throw std::runtime_error("nothing rendered yet to save");
    const std::string name = screenshot_name(scene_path, std::time(nullptr));
    std::string path = name;
    std::error_code ec;
    for (int n = 2; std::filesystem::exists(path, ec); ++n) {
        path = name.substr(0, name.size() - 4) + "-" + std::to_string(n) + ".png";
    }
    write_png_atomic(path, image);
    return path;
}

}  // namespace rt

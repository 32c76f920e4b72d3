#include "preview/config.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace rt {

std::string layout_file_path(const char* xdg_config_home, const char* home) {
    namespace fs = std::filesystem;
    fs::path base;
    if (xdg_config_home && fs::path(xdg_config_home).is_absolute()) {
        base = xdg_config_home;
    } else if (home && fs::path(home).is_absolute()) {
        base = fs::path(home) / ".config";
    } else {
        return "";
    }
    return (base / "rtpreview" / "imgui.ini").string();
}

std::string prepare_layout_file() {
    const std::string path = layout_file_path(std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME"));
    if (path.empty()) return path;
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    return ec ? std::string() : path;
}

}  // namespace rt

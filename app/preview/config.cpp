#include "preview/config.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "ui/scene_file.h"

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

std::string recent_files_path() {
    const std::string layout = prepare_layout_file();
    return layout.empty() ? layout : (std::filesystem::path(layout).parent_path() / "recent.txt").string();
}

void add_recent_file(std::vector<std::string>& list, const std::string& file) {
    std::error_code ec;
    std::string path = std::filesystem::absolute(file, ec).lexically_normal().string();
    if (ec) path = file;
    std::erase(list, path);
    list.insert(list.begin(), path);
    if (list.size() > kMaxRecentFiles) list.resize(kMaxRecentFiles);
}

std::vector<std::string> load_recent_files(const std::string& path) {
    std::vector<std::string> list;
    if (path.empty()) return list;
    try {
        std::istringstream in(read_text_file(path));
        std::string line;
        while (std::getline(in, line) && list.size() < kMaxRecentFiles) {
            if (!line.empty()) list.push_back(line);
        }
    } catch (const std::exception&) {
    }
    return list;
}

void save_recent_files(const std::string& path, const std::vector<std::string>& list) {
    if (path.empty()) return;
    std::string text;
    for (const std::string& f : list) text += f + "\n";
    try {
        save_text_atomic(path, text);
    } catch (const std::exception&) {
    }
}

}  // namespace rt

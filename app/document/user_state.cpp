#include "document/user_state.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "document/scene_file.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

bool absolute(const char* path) {
    return path && fs::path(path).is_absolute();
}

std::string old_config_folder(const StateEnvironment& env) {
    if (absolute(env.xdg_config_home)) return (fs::path(env.xdg_config_home) / "rtpreview").string();
    if (absolute(env.home)) return (fs::path(env.home) / ".config" / "rtpreview").string();
    return "";
}

// Moves the files earlier versions kept in the config folder, unless the state folder already
// has its own.
void migrate(const fs::path& from, const fs::path& to) {
    for (const char* name : {"imgui.ini", "recent.txt"}) {
        std::error_code ec;
        if (!fs::exists(from / name, ec) || fs::exists(to / name, ec)) continue;
        fs::rename(from / name, to / name, ec);
        if (ec) {  // another file system: copy, then remove
            fs::copy_file(from / name, to / name, ec);
            if (!ec) fs::remove(from / name, ec);
        }
    }
    std::error_code ec;
    fs::remove(from, ec);  // only if it is now empty
}

// The render settings that per-user state keeps: the Controls panel's, not the window's.
constexpr const Parameter* kKept[] = {&param::samples,   &param::radius,   &param::bias,
                                      &param::sampler,   &param::adaptive, &param::error_target,
                                      &param::brightness};

}  // namespace

StateEnvironment StateEnvironment::current() {
    return {std::getenv("XDG_STATE_HOME"), std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME")};
}

std::string state_folder(const StateEnvironment& env) {
    if (absolute(env.xdg_state_home)) return (fs::path(env.xdg_state_home) / "rtpreview").string();
    if (absolute(env.home)) return (fs::path(env.home) / ".local" / "state" / "rtpreview").string();
    return "";
}

std::string prepare_state_folder(const StateEnvironment& env) {
    const std::string folder = state_folder(env);
    if (folder.empty()) return folder;
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) return "";
    if (const std::string old = old_config_folder(env); !old.empty() && fs::is_directory(old, ec))
        migrate(old, folder);
    return folder;
}

std::string state_file(const std::string& folder, const char* name) {
    return folder.empty() ? folder : (fs::path(folder) / name).string();
}

void add_recent_file(std::vector<std::string>& list, const std::string& file) {
    std::error_code ec;
    std::string path = fs::absolute(file, ec).lexically_normal().string();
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

void save_render_settings(const std::string& path, const RenderSettings& settings) {
    if (path.empty()) return;
    std::string text;
    for (const Parameter* p : kKept) text += std::string(p->name) + "=" + parameter_text(settings, *p) + "\n";
    try {
        save_text_atomic(path, text);
    } catch (const std::exception&) {
    }
}

void load_render_settings(const std::string& path, RenderSettings& settings) {
    if (path.empty()) return;
    std::string text;
    try {
        text = read_text_file(path);
    } catch (const std::exception&) {
        return;
    }
    std::istringstream in(text);
    Scene no_scene;  // only render settings are read: no line reaches a scene field
    for (std::string line; std::getline(in, line);) {
        const std::string name = line.substr(0, line.find('='));
        if (std::any_of(std::begin(kKept), std::end(kKept),
                        [&](const Parameter* p) { return p->name == name; }))
            set_parameter(settings, no_scene, line);
    }
}

}  // namespace rt

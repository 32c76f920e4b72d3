// rt-preview's per-user state, what the XDG base-directory spec calls state (kept across runs,
// not worth backing up): the window layout (ImGui's imgui.ini), the recent files and the render
// settings a .rt file cannot hold (samples, radius, bias, sampler, brightness scale), restored at
// the next launch. Never in the working directory; rt-shot never reads or writes any of it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "render/settings.h"

namespace rt {

// The environment the folder comes from (null = unset); the XDG spec ignores relative paths.
struct StateEnvironment {
    const char* xdg_state_home = nullptr;
    const char* xdg_config_home = nullptr;  // where earlier versions kept the layout and recent files
    const char* home = nullptr;
    static StateEnvironment current();
};

// $XDG_STATE_HOME/rtpreview, else $HOME/.local/state/rtpreview; empty when neither is usable.
std::string state_folder(const StateEnvironment& env);

// The state folder, created, with the files of the old place ($XDG_CONFIG_HOME/rtpreview, else
// $HOME/.config/rtpreview) moved into it once; empty (no state is kept) when there is no usable
// folder or it cannot be created.
std::string prepare_state_folder(const StateEnvironment& env = StateEnvironment::current());

// A file of the prepared state folder ("imgui.ini", "recent.txt", "settings.txt"); empty when
// there is none.
std::string state_file(const std::string& folder, const char* name);

constexpr std::size_t kMaxRecentFiles = 10;

// `file` (made absolute) moved to the front of `list`, without duplicates, at most kMaxRecentFiles.
void add_recent_file(std::vector<std::string>& list, const std::string& file);

// Reads the list (missing file: empty); saves it atomically (errors are ignored: the list is a
// convenience, never worth a failed open).
std::vector<std::string> load_recent_files(const std::string& path);
void save_recent_files(const std::string& path, const std::vector<std::string>& list);

// The render settings as "name=value" lines (the parameter table's names); loading applies every
// line that set_parameter accepts and ignores the rest (a file of another version, a hand edit).
void save_render_settings(const std::string& path, const RenderSettings& settings);
void load_render_settings(const std::string& path, RenderSettings& settings);

}  // namespace rt

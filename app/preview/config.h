// Where rt-preview keeps its window layout (ImGui's imgui.ini): the user's config folder, never
// the working directory (DESIGN §4; rt-shot never reads or writes it).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rt {

// $XDG_CONFIG_HOME/rtpreview/imgui.ini when XDG_CONFIG_HOME is an absolute path (the XDG spec
// ignores relative ones), else $HOME/.config/rtpreview/imgui.ini; empty when neither is usable.
// Pure: the environment values are passed in (null = unset).
std::string layout_file_path(const char* xdg_config_home, const char* home);

// layout_file_path from the environment, with its folder created; empty (no layout file) when
// there is no usable folder or it cannot be created.
std::string prepare_layout_file();

// The recent-files list beside the layout file (recent.txt, one absolute path a line, newest
// first); empty when there is no config folder.
std::string recent_files_path();

constexpr std::size_t kMaxRecentFiles = 10;

// `file` (made absolute) moved to the front of `list`, without duplicates, at most kMaxRecentFiles.
void add_recent_file(std::vector<std::string>& list, const std::string& file);

// Reads the list (missing file: empty); saves it atomically (errors are ignored: the list is a
// convenience, never worth a failed open).
std::vector<std::string> load_recent_files(const std::string& path);
void save_recent_files(const std::string& path, const std::vector<std::string>& list);

}  // namespace rt

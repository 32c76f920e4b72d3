// Where rt-preview keeps its window layout (ImGui's imgui.ini): the user's config folder, never
// the working directory (DESIGN §4; rt-shot never reads or writes it).
#pragma once

#include <string>

namespace rt {

// $XDG_CONFIG_HOME/rtpreview/imgui.ini when XDG_CONFIG_HOME is an absolute path (the XDG spec
// ignores relative ones), else $HOME/.config/rtpreview/imgui.ini; empty when neither is usable.
// Pure: the environment values are passed in (null = unset).
std::string layout_file_path(const char* xdg_config_home, const char* home);

// layout_file_path from the environment, with its folder created; empty (no layout file) when
// there is no usable folder or it cannot be created.
std::string prepare_layout_file();

}  // namespace rt

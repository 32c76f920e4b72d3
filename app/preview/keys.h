// Which key press is which shortcut. Shortcuts with Ctrl follow the character a key prints, so
// Ctrl+Z undoes on QWERTZ and AZERTY keyboards too (the key's GLFW code names its position).
#pragma once

#include <optional>

#include "ui/editor.h"

namespace rt {

// The window's own actions, beside the editor's.
enum class WindowAction { close, screenshot, reset_camera, toggle_inspector };

struct KeyAction {
    std::optional<Shortcut> shortcut;
    std::optional<WindowAction> window;
};

// The action of a press of the key printing `printed` (preview/imgui_platform.h, printed_key)
// with modifiers `mods` (GLFW_MOD_*). Keys without Ctrl (R, P, I, Tab, Delete, Escape) act only
// without Ctrl, Alt or Super.
KeyAction key_action(int printed, int mods);

}  // namespace rt

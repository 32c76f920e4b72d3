// Which key press is which shortcut. Shortcuts with Ctrl follow the character a key prints, so
// Ctrl+Z undoes on QWERTZ and AZERTY keyboards too (the key's GLFW code names its position).
#pragma once

#include <optional>

#include "ui/editor.h"

namespace rt {

// The window's own actions, beside the editor's.
enum class WindowAction {
    close,
    screenshot,
    reset_camera,
    toggle_inspector,
    frame_selection,
    store_view,   // Ctrl+1..9, into view_slot
    recall_view,  // 1..9
};

struct KeyAction {
    std::optional<Shortcut> shortcut;
    std::optional<WindowAction> window;
    int view_slot = 0;  // 1..9 for store_view and recall_view
};

// The action of a press of the key printing `printed` (preview/imgui_platform.h, printed_key)
// with modifiers `mods` (GLFW_MOD_*). Keys without Ctrl (R, P, I, F, the digits, Tab, Delete,
// Escape) act only without Ctrl, Alt or Super. The digits are the number row's and the keypad's.
KeyAction key_action(int printed, int mods);

}  // namespace rt

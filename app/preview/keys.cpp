#include "preview/keys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace rt {

namespace {

// 1..9 for a digit key of the number row or the keypad, else 0.
int digit(int printed) {
    if (printed >= GLFW_KEY_1 && printed <= GLFW_KEY_9) return printed - GLFW_KEY_0;
    if (printed >= GLFW_KEY_KP_1 && printed <= GLFW_KEY_KP_9) return printed - GLFW_KEY_KP_0;
    return 0;
}

}  // namespace

KeyAction key_action(int printed, int mods) {
    const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
    const bool plain = !(mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER));
    KeyAction a;
    if (ctrl && !(mods & (GLFW_MOD_ALT | GLFW_MOD_SUPER))) {
        if (printed == GLFW_KEY_Z) a.shortcut = shift ? Shortcut::redo : Shortcut::undo;
        if (printed == GLFW_KEY_Y) a.shortcut = Shortcut::redo;
        if (printed == GLFW_KEY_S) a.shortcut = Shortcut::save;
        if (printed == GLFW_KEY_D) a.shortcut = Shortcut::duplicate;
        if (printed == GLFW_KEY_C) a.shortcut = Shortcut::copy;
        if (printed == GLFW_KEY_V) a.shortcut = Shortcut::paste;
        if (printed == GLFW_KEY_Q) a.window = WindowAction::close;
        a.view_slot = digit(printed);
        if (a.view_slot) a.window = WindowAction::store_view;
        return a;
    }
    if (!plain) return a;
    if (printed == GLFW_KEY_DELETE) a.shortcut = Shortcut::remove;
    if (printed == GLFW_KEY_ESCAPE) a.shortcut = Shortcut::clear_selection;
    if (printed == GLFW_KEY_TAB) a.shortcut = Shortcut::toggle_ui;
    if (printed == GLFW_KEY_R) a.window = WindowAction::reset_camera;
    if (printed == GLFW_KEY_P) a.window = WindowAction::screenshot;
    if (printed == GLFW_KEY_I) a.window = WindowAction::toggle_inspector;
    if (printed == GLFW_KEY_F) a.window = WindowAction::frame_selection;
    a.view_slot = digit(printed);
    if (a.view_slot) a.window = WindowAction::recall_view;
    return a;
}

}  // namespace rt

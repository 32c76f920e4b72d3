#include "ui/imgui_input.h"

#include <imgui.h>

#include <cfloat>
#include <iterator>

// The one place that knows ImGui's input API by version.
#if IMGUI_VERSION_NUM >= 18700
#define RT_IMGUI_INPUT_EVENTS 1
#endif

namespace rt::imgui_input {
namespace {

#ifdef RT_IMGUI_INPUT_EVENTS
using ImGuiKeyName = ImGuiKey;
#else
using ImGuiKeyName = ImGuiKey_;  // 1.86: the tag of the key map's indices
#endif

// In the order of enum class Key.
constexpr ImGuiKeyName kImGuiKeys[] = {
    ImGuiKey_Tab,         ImGuiKey_LeftArrow, ImGuiKey_RightArrow, ImGuiKey_UpArrow, ImGuiKey_DownArrow,
    ImGuiKey_PageUp,      ImGuiKey_PageDown,  ImGuiKey_Home,       ImGuiKey_End,     ImGuiKey_Insert,
    ImGuiKey_Delete,      ImGuiKey_Backspace, ImGuiKey_Space,      ImGuiKey_Enter,   ImGuiKey_Escape,
#ifdef RT_IMGUI_INPUT_EVENTS
    ImGuiKey_KeypadEnter,
#else
    ImGuiKey_KeyPadEnter,
#endif
    ImGuiKey_A,           ImGuiKey_C,         ImGuiKey_V,          ImGuiKey_X,       ImGuiKey_Y,
    ImGuiKey_Z,
};
static_assert(std::size(kImGuiKeys) == std::size_t(Key::z) + 1, "one ImGui key for each of ours");

}  // namespace

#ifdef RT_IMGUI_INPUT_EVENTS

static ImGuiKey imgui_key(Key k) {
    return kImGuiKeys[std::size_t(k)];
}

void setup(ImGuiIO& io) {
    io.ConfigInputTrickleEventQueue = false;
}

void key(ImGuiIO& io, Key k, bool down) {
    io.AddKeyEvent(imgui_key(k), down);
}

void modifiers(ImGuiIO& io, Modifiers m) {
#if IMGUI_VERSION_NUM >= 18900
    const ImGuiKey ctrl = ImGuiMod_Ctrl, shift = ImGuiMod_Shift, alt = ImGuiMod_Alt, super = ImGuiMod_Super;
#else
    const ImGuiKey ctrl = ImGuiKey_ModCtrl, shift = ImGuiKey_ModShift, alt = ImGuiKey_ModAlt,
                   super = ImGuiKey_ModSuper;
#endif
    io.AddKeyEvent(ctrl, m.ctrl);
    io.AddKeyEvent(shift, m.shift);
    io.AddKeyEvent(alt, m.alt);
    io.AddKeyEvent(super, m.super);
}

void mouse_pos(ImGuiIO& io, float x, float y) {
    io.AddMousePosEvent(x, y);
}

void mouse_button(ImGuiIO& io, int button, bool down) {
    if (button >= 0 && button < ImGuiMouseButton_COUNT) io.AddMouseButtonEvent(button, down);
}

void mouse_wheel(ImGuiIO& io, float dx, float dy) {
    io.AddMouseWheelEvent(dx, dy);
}

bool pressed(Key k) {
    return ImGui::IsKeyPressed(imgui_key(k));
}

// ImGui clears its keys and buttons at the next NewFrame().
void focus_lost(ImGuiIO& io) {
    io.AddFocusEvent(false);
}

#else  // 1.86: key and mouse state; our own key indices in io.KeysDown

void setup(ImGuiIO& io) {
    for (std::size_t i = 0; i < std::size(kImGuiKeys); ++i) io.KeyMap[kImGuiKeys[i]] = int(i);
}

void key(ImGuiIO& io, Key k, bool down) {
    io.KeysDown[std::size_t(k)] = down;
}

void modifiers(ImGuiIO& io, Modifiers m) {
    io.KeyCtrl = m.ctrl;
    io.KeyShift = m.shift;
    io.KeyAlt = m.alt;
    io.KeySuper = m.super;
}

void mouse_pos(ImGuiIO& io, float x, float y) {
    io.MousePos = ImVec2(x, y);
}

void mouse_button(ImGuiIO& io, int button, bool down) {
    if (button >= 0 && button < int(std::size(io.MouseDown))) io.MouseDown[button] = down;
}

void mouse_wheel(ImGuiIO& io, float dx, float dy) {
    io.MouseWheelH += dx;
    io.MouseWheel += dy;
}

bool pressed(Key k) {
    return ImGui::IsKeyPressed(int(k));
}

void focus_lost(ImGuiIO& io) {
    for (bool& k : io.KeysDown) k = false;
    modifiers(io, {});
}

#endif

void character(ImGuiIO& io, unsigned int codepoint) {
    io.AddInputCharacter(codepoint);
}

void mouse_left(ImGuiIO& io) {
    mouse_pos(io, -FLT_MAX, -FLT_MAX);
}

}  // namespace rt::imgui_input

// ImGui's input, fed the same way whatever ImGui version we are built with: Debian 12's 1.86 takes
// key and mouse state (io.KeysDown, io.KeyMap, io.MouseDown, io.KeyCtrl), 1.87 and later take
// events (io.AddKeyEvent, AddMousePosEvent, AddMouseButtonEvent; modifiers as ImGuiMod_* from
// 1.89), and the next release drops the state arrays. The window's platform layer
// (preview/imgui_platform.h) and rt-shot's script both feed ImGui through these functions only, so
// the version switches live in imgui_input.cpp and nowhere else.
//
// Callers hand over at most one transition per key and mouse button per frame (a tap is down in
// one frame and up in the next): the event queue's own splitting of fast input is turned off, so
// every version sees a frame's input in that frame.
#pragma once

struct ImGuiIO;

namespace rt::imgui_input {

// The keys ImGui's widgets use: navigation and editing in text fields, and the letters of its
// shortcuts (select all, copy, paste, cut, undo, redo).
enum class Key {
    tab,
    left,
    right,
    up,
    down,
    page_up,
    page_down,
    home,
    end,
    insert,
    del,
    backspace,
    space,
    enter,
    escape,
    keypad_enter,
    a,
    c,
    v,
    x,
    y,
    z,
};

struct Modifiers {
    bool ctrl = false, shift = false, alt = false, super = false;
};

// Once, after ImGui::CreateContext().
void setup(ImGuiIO& io);

void key(ImGuiIO& io, Key k, bool down);
// The modifiers held from this frame on (a state: repeating an unchanged value is harmless).
void modifiers(ImGuiIO& io, Modifiers m);
void character(ImGuiIO& io, unsigned int codepoint);
void mouse_pos(ImGuiIO& io, float x, float y);
void mouse_left(ImGuiIO& io);                           // the pointer left the window
void mouse_button(ImGuiIO& io, int button, bool down);  // 0 left, 1 right, 2 middle
void mouse_wheel(ImGuiIO& io, float dx, float dy);
// The window lost the keyboard focus: every key counts as released (their releases never reach us).
void focus_lost(ImGuiIO& io);

// Whether `k` went down in this frame, as ImGui::IsKeyPressed says (inside a frame).
bool pressed(Key k);

}  // namespace rt::imgui_input

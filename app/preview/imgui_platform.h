// Our ImGui platform layer for GLFW (in place of the prebuilt backend, which writes ImGui's key
// state from its callbacks, so a tap shorter than a frame never shows: 12 ms Return taps were
// lost). Queued window events reach ImGui (through ui/imgui_input.h, for every ImGui version)
// with at most one transition per key and mouse button per frame: a tap is down in one frame and
// up in the next.
// Letter and digit keys reach ImGui by the character they print, so its text shortcuts follow the
// keyboard layout. Also the mouse cursor shapes (needed for resizing panels by their edge) and
// the clipboard.
#pragma once

#include <array>
#include <deque>
#include <vector>

#include "preview/window.h"

namespace rt {

class ImGuiPlatform {
public:
    explicit ImGuiPlatform(GLFWwindow* window);  // after ImGui::CreateContext()
    ~ImGuiPlatform();
    ImGuiPlatform(const ImGuiPlatform&) = delete;
    ImGuiPlatform& operator=(const ImGuiPlatform&) = delete;

    // Moves events from the front of `queue` into ImGui's input for the next frame, stopping
    // before a second transition of any key or button; returns the events taken (in order).
    std::vector<InputEvent> feed(std::deque<InputEvent>& queue);
    // Before ImGui::NewFrame(): the display size, the time step and the cursor shape.
    void new_frame(double now);

    // Whether a key (GLFW_KEY_*, by position) is down, as the events fed so far say.
    bool down(int key) const { return key >= 0 && key <= GLFW_KEY_LAST && down_[std::size_t(key)]; }
    bool chord_held() const;  // Ctrl, Alt or Super is down

private:
    GLFWwindow* window_;
    double last_time_ = -1.0;
    std::array<bool, GLFW_KEY_LAST + 1> down_{};
    std::array<GLFWcursor*, 9> cursors_{};
    GLFWcursor* shown_cursor_ = nullptr;  // set only when it changes: each set is a call to X
};

// The key that prints the same letter or digit as `key` does on the current layout (GLFW_KEY_Z for
// the key left of X on a German keyboard, whose position is GLFW_KEY_Y), else `key` itself.
int printed_key(int key, int scancode);

}  // namespace rt

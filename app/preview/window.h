// The GLFW window: GL 3.3 core context, and the input events the main loop consumes. Its
// callbacks are installed before ImGui's backend, which chains to them (ImGui 1.86), so both see
// every event.
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <memory>
#include <string>
#include <vector>

#include "present/gl_api.h"

namespace rt {

// What happened since the last take_events().
struct InputEvents {
    bool any = false;                // any event at all: ImGui must see a frame
    double scroll = 0.0;             // wheel steps, positive away from the user
    std::vector<int> presses;        // GLFW_KEY_* pressed (not repeats)
    std::vector<int> press_mods;     // GLFW_MOD_* held with each of `presses`
    std::vector<int> buttons;        // GLFW_MOUSE_BUTTON_* pressed
    std::vector<std::string> drops;  // files dropped onto the window
    bool resized = false;            // the framebuffer changed size
};

class Window {
public:
    // Null when there is no display: DISPLAY and WAYLAND_DISPLAY unset, or glfwInit fails.
    // Throws std::runtime_error when GLFW works but the window or context cannot be made.
    static std::unique_ptr<Window> open(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    const GlApi& gl() const { return gl_; }  // the entry points of the window's context
    InputEvents take_events();
    void framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

private:
    explicit Window(GLFWwindow* window);
    static Window& of(GLFWwindow* window);

    GLFWwindow* window_;
    GlApi gl_;
    InputEvents events_;
};

}  // namespace rt

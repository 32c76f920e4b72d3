// The GLFW window: a GL 3.3 core context and every input event, queued in order. Nothing reads
// GLFW's key or button state directly: a quick tap (press and release between two frames) stays
// in the queue as two events, which the ImGui platform layer (preview/imgui_platform.*) and the
// camera see one frame apart.
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "present/gl_api.h"

namespace rt {

struct InputEvent {
    enum class Type {
        key,
        character,
        mouse_button,
        cursor,
        scroll,
        drop,
        resize,
        focus,
        cursor_left,
        refresh
    };
    explicit InputEvent(Type t = Type::refresh) : type(t) {}
    Type type;
    int key = 0, scancode = 0, action = 0, mods = 0;  // key; mouse_button (key is the button)
    unsigned codepoint = 0;                           // character
    double x = 0, y = 0;                              // cursor position; scroll offsets
    std::vector<std::string> paths;                   // drop
    bool focused = false;                             // focus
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
    // The events since they were last taken, oldest first; the caller takes what it handles.
    std::deque<InputEvent>& events() { return events_; }
    void framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }
    void window_size(int& width, int& height) const { glfwGetWindowSize(window_, &width, &height); }
    float content_scale() const;

    // Wakes the main loop from another thread (the renderer finished a pass).
    static void wake() { glfwPostEmptyEvent(); }

private:
    explicit Window(GLFWwindow* window);
    static Window& of(GLFWwindow* window);
    void push(InputEvent e) { events_.push_back(std::move(e)); }

    GLFWwindow* window_;
    GlApi gl_;
    std::deque<InputEvent> events_;
};

}  // namespace rt

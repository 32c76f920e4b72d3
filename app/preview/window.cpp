#include "preview/window.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace rt {

namespace {

void report_error(int code, const char* text) {
    std::fprintf(stderr, "rt-preview: GLFW error %d: %s\n", code, text);
}

bool has_display_env() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x11 && *x11) || (wayland && *wayland);
}

using T = InputEvent::Type;

}  // namespace

std::unique_ptr<Window> Window::open(int width, int height, const std::string& title) {
    if (!has_display_env()) return nullptr;
    glfwSetErrorCallback(report_error);
    if (!glfwInit()) return nullptr;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw std::runtime_error("cannot create a GL 3.3 core window");
    }
    glfwMakeContextCurrent(window);
    // No vsync to rely on under Xvfb and llvmpipe (swaps return at once): the main loop paces
    // itself.
    glfwSwapInterval(0);
    std::unique_ptr<Window> opened(new Window(window));
    // GLFW dlopens the GL library itself; its loader reaches exactly this context.
    opened->gl_ =
        load_gl_api([](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
    return opened;
}

Window::Window(GLFWwindow* window) : window_(window) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
        InputEvent e(T::key);
        e.key = key, e.scancode = scancode, e.action = action, e.mods = mods;
        of(w).push(e);
    });
    glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned c) {
        InputEvent e(T::character);
        e.codepoint = c;
        of(w).push(e);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
        InputEvent e(T::mouse_button);
        e.key = button, e.action = action, e.mods = mods;
        of(w).push(e);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
        InputEvent e(T::cursor);
        e.x = x, e.y = y;
        of(w).push(e);
    });
    glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int entered) {
        if (!entered) of(w).push(InputEvent(T::cursor_left));
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double x, double y) {
        InputEvent e(T::scroll);
        e.x = x, e.y = y;
        of(w).push(e);
    });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        InputEvent e(T::drop);
        for (int i = 0; i < count; ++i) e.paths.emplace_back(paths[i]);
        of(w).push(e);
    });
    glfwSetFramebufferSizeCallback(window_,
                                   [](GLFWwindow* w, int, int) { of(w).push(InputEvent(T::resize)); });
    glfwSetWindowContentScaleCallback(window_,
                                      [](GLFWwindow* w, float, float) { of(w).push(InputEvent(T::resize)); });
    glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int focused) {
        InputEvent e(T::focus);
        e.focused = focused != 0;
        of(w).push(e);
    });
    glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { of(w).push(InputEvent(T::refresh)); });
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

Window& Window::of(GLFWwindow* window) {
    return *static_cast<Window*>(glfwGetWindowUserPointer(window));
}

float Window::content_scale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return x > 0.0f ? x : 1.0f;
}

}  // namespace rt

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
    // No vsync to rely on under Xvfb/llvmpipe (swaps run at hundreds of frames a second): the
    // main loop caps the rate itself.
    glfwSwapInterval(0);
    std::unique_ptr<Window> opened(new Window(window));
    // GLFW dlopens the GL library itself; its loader reaches exactly this context.
    opened->gl_ =
        load_gl_api([](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
    return opened;
}

Window::Window(GLFWwindow* window) : window_(window) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
        Window& self = of(w);
        self.events_.any = true;
        if (action == GLFW_PRESS) self.events_.buttons.push_back(button);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double, double) { of(w).events_.any = true; });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double y) {
        Window& self = of(w);
        self.events_.any = true;
        self.events_.scroll += y;
    });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
        Window& self = of(w);
        self.events_.any = true;
        if (action == GLFW_PRESS) {
            self.events_.presses.push_back(key);
            self.events_.press_mods.push_back(mods);
        }
    });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        Window& self = of(w);
        self.events_.any = true;
        for (int i = 0; i < count; ++i) self.events_.drops.emplace_back(paths[i]);
    });
    glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned) { of(w).events_.any = true; });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) {
        Window& self = of(w);
        self.events_.any = true;
        self.events_.resized = true;
    });
    glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { of(w).events_.any = true; });
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

Window& Window::of(GLFWwindow* window) {
    return *static_cast<Window*>(glfwGetWindowUserPointer(window));
}

InputEvents Window::take_events() {
    InputEvents taken = std::move(events_);
    events_ = InputEvents{};
    return taken;
}

}  // namespace rt

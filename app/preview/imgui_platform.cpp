#include "preview/imgui_platform.h"

#include <imgui.h>

#include <bitset>
#include <optional>
#include <utility>

#include "ui/imgui_input.h"

namespace rt {
namespace {

using T = InputEvent::Type;

bool is_modifier(int key) {
    return key == GLFW_KEY_LEFT_CONTROL || key == GLFW_KEY_RIGHT_CONTROL || key == GLFW_KEY_LEFT_SHIFT ||
           key == GLFW_KEY_RIGHT_SHIFT || key == GLFW_KEY_LEFT_ALT || key == GLFW_KEY_RIGHT_ALT ||
           key == GLFW_KEY_LEFT_SUPER || key == GLFW_KEY_RIGHT_SUPER;
}

// The ImGui key of a GLFW key (by what it prints), if ImGui's widgets use it.
std::optional<imgui_input::Key> imgui_key(int glfw_key) {
    using K = imgui_input::Key;
    static constexpr std::pair<int, K> kKeys[] = {
        {GLFW_KEY_TAB, K::tab},
        {GLFW_KEY_LEFT, K::left},
        {GLFW_KEY_RIGHT, K::right},
        {GLFW_KEY_UP, K::up},
        {GLFW_KEY_DOWN, K::down},
        {GLFW_KEY_PAGE_UP, K::page_up},
        {GLFW_KEY_PAGE_DOWN, K::page_down},
        {GLFW_KEY_HOME, K::home},
        {GLFW_KEY_END, K::end},
        {GLFW_KEY_INSERT, K::insert},
        {GLFW_KEY_DELETE, K::del},
        {GLFW_KEY_BACKSPACE, K::backspace},
        {GLFW_KEY_SPACE, K::space},
        {GLFW_KEY_ENTER, K::enter},
        {GLFW_KEY_ESCAPE, K::escape},
        {GLFW_KEY_KP_ENTER, K::keypad_enter},
        {GLFW_KEY_A, K::a},
        {GLFW_KEY_C, K::c},
        {GLFW_KEY_V, K::v},
        {GLFW_KEY_X, K::x},
        {GLFW_KEY_Y, K::y},
        {GLFW_KEY_Z, K::z},
    };
    for (const auto& [glfw, key] : kKeys) {
        if (glfw == glfw_key) return key;
    }
    return std::nullopt;
}

const char* clipboard_text(void* window) {
    return glfwGetClipboardString(static_cast<GLFWwindow*>(window));
}

void set_clipboard_text(void* window, const char* text) {
    glfwSetClipboardString(static_cast<GLFWwindow*>(window), text);
}

}  // namespace

int printed_key(int key, int scancode) {
    const bool letter = key >= GLFW_KEY_A && key <= GLFW_KEY_Z,
               digit = key >= GLFW_KEY_0 && key <= GLFW_KEY_9;
    if (!letter && !digit) return key;
    const char* name = glfwGetKeyName(key, scancode);
    if (!name || !name[0] || name[1]) return key;
    const char c = name[0];
    if (c >= 'a' && c <= 'z') return GLFW_KEY_A + (c - 'a');
    if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
    return key;
}

ImGuiPlatform::ImGuiPlatform(GLFWwindow* window) : window_(window) {
    ImGuiIO& io = ImGui::GetIO();
    io.BackendPlatformName = "rtpreview_glfw";
    io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;  // so panels resize by their edges
    io.ConfigWindowsResizeFromEdges = true;
    io.ClipboardUserData = window_;
    io.GetClipboardTextFn = clipboard_text;
    io.SetClipboardTextFn = set_clipboard_text;
    imgui_input::setup(io);
    // GLFW 3.3 has no diagonal or all-way resize cursors: those fall back to the arrow.
    cursors_[ImGuiMouseCursor_Arrow] = glfwCreateStandardCursor(GLFW_ARROW_CURSOR);
    cursors_[ImGuiMouseCursor_TextInput] = glfwCreateStandardCursor(GLFW_IBEAM_CURSOR);
    cursors_[ImGuiMouseCursor_ResizeNS] = glfwCreateStandardCursor(GLFW_VRESIZE_CURSOR);
    cursors_[ImGuiMouseCursor_ResizeEW] = glfwCreateStandardCursor(GLFW_HRESIZE_CURSOR);
    cursors_[ImGuiMouseCursor_Hand] = glfwCreateStandardCursor(GLFW_HAND_CURSOR);
}

ImGuiPlatform::~ImGuiPlatform() {
    for (GLFWcursor* c : cursors_) {
        if (c) glfwDestroyCursor(c);
    }
}

bool ImGuiPlatform::chord_held() const {
    for (int key : {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL, GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT,
                    GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER}) {
        if (down(key)) return true;
    }
    return false;
}

std::vector<InputEvent> ImGuiPlatform::feed(std::deque<InputEvent>& queue) {
    ImGuiIO& io = ImGui::GetIO();
    std::bitset<GLFW_KEY_LAST + 1> keys_moved;
    std::bitset<GLFW_MOUSE_BUTTON_LAST + 1> buttons_moved;
    std::vector<InputEvent> taken;
    bool key_pressed = false;  // a key other than a modifier went down in this frame
    while (!queue.empty()) {
        const InputEvent& e = queue.front();
        if (e.type == T::key && e.key >= 0 && e.key <= GLFW_KEY_LAST && e.action != GLFW_REPEAT) {
            const int printed = printed_key(e.key, e.scancode);
            if (keys_moved[std::size_t(printed)]) break;  // its next transition is the next frame's
            // Ctrl released right after A in a quick Ctrl+A: ImGui must see A with Ctrl held.
            if (is_modifier(e.key) && key_pressed) break;
            key_pressed |= !is_modifier(e.key) && e.action == GLFW_PRESS;
            keys_moved[std::size_t(printed)] = true;
            const bool pressed = e.action == GLFW_PRESS;
            if (const auto key = imgui_key(printed)) imgui_input::key(io, *key, pressed);
            down_[std::size_t(e.key)] = pressed;
        } else if (e.type == T::mouse_button && e.key >= 0 && e.key <= GLFW_MOUSE_BUTTON_LAST) {
            if (buttons_moved[std::size_t(e.key)]) break;
            buttons_moved[std::size_t(e.key)] = true;
            imgui_input::mouse_button(io, e.key, e.action == GLFW_PRESS);
        } else if (e.type == T::character) {
            imgui_input::character(io, e.codepoint);
        } else if (e.type == T::cursor) {
            imgui_input::mouse_pos(io, float(e.x), float(e.y));
        } else if (e.type == T::cursor_left) {
            imgui_input::mouse_left(io);
        } else if (e.type == T::scroll) {
            imgui_input::mouse_wheel(io, float(e.x), float(e.y));
        } else if (e.type == T::focus && !e.focused) {
            // Keys released while another window had the focus never reach us: let go of all.
            down_.fill(false);
            imgui_input::focus_lost(io);
        }
        taken.push_back(std::move(queue.front()));
        queue.pop_front();
    }
    imgui_input::modifiers(io, {down(GLFW_KEY_LEFT_CONTROL) || down(GLFW_KEY_RIGHT_CONTROL),
                                down(GLFW_KEY_LEFT_SHIFT) || down(GLFW_KEY_RIGHT_SHIFT),
                                down(GLFW_KEY_LEFT_ALT) || down(GLFW_KEY_RIGHT_ALT),
                                down(GLFW_KEY_LEFT_SUPER) || down(GLFW_KEY_RIGHT_SUPER)});
    return taken;
}

void ImGuiPlatform::new_frame(double now) {
    ImGuiIO& io = ImGui::GetIO();
    int w = 0, h = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window_, &w, &h);
    glfwGetFramebufferSize(window_, &fw, &fh);
    io.DisplaySize = ImVec2(float(w), float(h));
    if (w > 0 && h > 0) io.DisplayFramebufferScale = ImVec2(float(fw) / float(w), float(fh) / float(h));
    // ImGui needs a positive step; the first frame and a stalled clock get 1/60 s.
    io.DeltaTime = last_time_ >= 0.0 && now > last_time_ ? float(now - last_time_) : 1.0f / 60.0f;
    last_time_ = now;
    const ImGuiMouseCursor cursor = ImGui::GetMouseCursor();
    if (io.MouseDrawCursor || cursor == ImGuiMouseCursor_None) {
        if (shown_cursor_) glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
        shown_cursor_ = nullptr;
    } else {
        GLFWcursor* shape =
            cursor >= 0 && std::size_t(cursor) < cursors_.size() ? cursors_[std::size_t(cursor)] : nullptr;
        if (!shape) shape = cursors_[ImGuiMouseCursor_Arrow];
        if (shape != shown_cursor_) {
            glfwSetCursor(window_, shape);
            glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
            shown_cursor_ = shape;
        }
    }
}

}  // namespace rt

#include "ui/side_panel.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace rt {
namespace {

constexpr ImGuiWindowFlags kDocked =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

}  // namespace

bool begin_side_panel(const char* title, Edge edge, float width, float max_width, int window_width,
                      int window_height, float scale, SidePanelState& state) {
    const float h = float(window_height);
    const float x = edge == Edge::left ? 0.0f : float(window_width) - width;
    ImGui::SetNextWindowPos(ImVec2(x, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(width, h), ImGuiCond_Always);
    // Only the width may change, and only by the inner edge: the outer one is the window's.
    ImGui::SetNextWindowSizeConstraints(ImVec2(kMinPanelWidth * scale, h),
                                        ImVec2(std::max(max_width, kMinPanelWidth * scale), h));
    ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);
    const bool open = ImGui::Begin(title, nullptr, kDocked);
    if (ImGui::IsWindowCollapsed()) {
        state.collapsed = true;  // the title bar's arrow or a double-click on it
    } else if (ImGui::GetWindowWidth() != width && ImGui::GetIO().MouseDown[0]) {
        // The user drags the inner edge (only then: a narrow window's fit is not a choice).
        state.width = ImGui::GetWindowWidth() / scale;
    }
    return open && !state.collapsed;
}

void end_side_panel() {
    ImGui::End();
}

bool draw_panel_strip(const char* title, Edge edge, float width, int window_width, int window_height,
                      SidePanelState& state) {
    const float x = edge == Edge::left ? 0.0f : float(window_width) - width;
    ImGui::SetNextWindowPos(ImVec2(x, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(width, float(window_height)), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2.0f, 4.0f));
    const std::string id = std::string(title) + " (collapsed)";
    bool clicked = false;
    if (ImGui::Begin(id.c_str(), nullptr,
                     kDocked | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                         ImGuiWindowFlags_NoScrollbar)) {
        clicked = ImGui::ArrowButton("##open", edge == Edge::left ? ImGuiDir_Right : ImGuiDir_Left);
        // The title letter by letter, top to bottom: ImGui has no rotated text.
        for (const char* c = title; *c; ++c) {
            const char letter[2] = {*c, 0};
            ImGui::SetCursorPosX((width - ImGui::CalcTextSize(letter).x) * 0.5f);
            ImGui::TextUnformatted(letter);
        }
        if (ImGui::IsWindowHovered() && ImGui::IsMouseClicked(0)) clicked = true;
    }
    ImGui::End();
    ImGui::PopStyleVar();
    if (clicked) state.collapsed = false;
    return clicked;
}

}  // namespace rt

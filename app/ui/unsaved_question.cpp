#include "ui/unsaved_question.h"

#include <imgui.h>

#include <filesystem>

#include "ui/imgui_input.h"

namespace rt {

namespace {

enum class Button { none, save, discard, cancel };

Button draw_buttons(WidgetRects& rects) {
    Button pressed = Button::none;
    if (ImGui::Button("Save")) pressed = Button::save;
    note_item(rects, "question.save");
    ImGui::SameLine();
    if (ImGui::Button("Discard")) pressed = Button::discard;
    note_item(rects, "question.discard");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || imgui_input::pressed(imgui_input::Key::escape)) pressed = Button::cancel;
    note_item(rects, "question.cancel");
    return pressed;
}

}  // namespace

void ask(UnsavedQuestion& question, UnsavedQuestion::Reason reason, const std::string& open_path) {
    question.reason = reason;
    question.open_path = open_path;
    question.opening = true;
}

QuestionAnswer draw_unsaved_question(UnsavedQuestion& question, const std::string& document_path,
                                     const std::function<bool()>& save, WidgetRects& rects) {
    const char* const kTitle = "Unsaved changes";
    if (question.opening) {
        ImGui::OpenPopup(kTitle);
        question.opening = false;
    }
    const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return {};
    ImGui::Text("%s has unsaved changes.", std::filesystem::path(document_path).filename().c_str());
    ImGui::TextUnformatted(question.reason == UnsavedQuestion::Reason::close
                               ? "Save them before closing?"
                               : "Save them before opening another file?");
    Button pressed = draw_buttons(rects);
    if (pressed == Button::save && !save()) pressed = Button::cancel;  // the save failed: stay
    QuestionAnswer answer;
    if (pressed != Button::none) {
        ImGui::CloseCurrentPopup();
        answer.answered = true;
        if (pressed != Button::cancel) answer.go_ahead = question.reason;
        question.reason = UnsavedQuestion::Reason::none;
    }
    ImGui::EndPopup();
    return answer;
}

}  // namespace rt

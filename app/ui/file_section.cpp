#include "ui/file_section.h"

#include <imgui.h>

#include <cstdio>

#include "document/user_state.h"

namespace rt {

namespace {

template <std::size_t N>
void copy_to(char (&buffer)[N], const std::string& text) {
    std::snprintf(buffer, N, "%s", text.c_str());
}

void draw_history_buttons(FileRequest& request, WidgetRects& rects) {
    request.save = ImGui::SmallButton("Save (Ctrl+S)");
    note_item(rects, "file.save");
    ImGui::SameLine();
    request.undo = ImGui::SmallButton("Undo (Ctrl+Z)");
    note_item(rects, "file.undo");
    ImGui::SameLine();
    request.redo = ImGui::SmallButton("Redo");
    note_item(rects, "file.redo");
}

void draw_path_fields(FileSection& files, FileRequest& request, WidgetRects& rects, float field) {
    ImGui::SetNextItemWidth(field);
    const bool save_enter = ImGui::InputText("##save as", files.save_path, sizeof files.save_path,
                                             ImGuiInputTextFlags_EnterReturnsTrue);
    note_item(rects, "file.save-as-path");
    ImGui::SameLine();
    if (ImGui::SmallButton("Save as") || save_enter) request.save_as = files.save_path;
    note_item(rects, "file.save-as");

    ImGui::SetNextItemWidth(field);
    const bool open_enter =
        ImGui::InputTextWithHint("##open", "path/to/scene.rt", files.open_path, sizeof files.open_path,
                                 ImGuiInputTextFlags_EnterReturnsTrue);
    note_item(rects, "file.open-path");
    ImGui::SameLine();
    if ((ImGui::SmallButton("Open") || open_enter) && files.open_path[0]) request.open = files.open_path;
    note_item(rects, "file.open");
}

void draw_recent_files(FileSection& files, FileRequest& request, float field) {
    ImGui::SetNextItemWidth(field);
    if (!ImGui::BeginCombo("##recent", "recent files")) return;
    for (const std::string& path : files.recent) {
        if (ImGui::Selectable(path.c_str())) {
            copy_to(files.open_path, path);
            request.open = path;
            break;
        }
    }
    ImGui::EndCombo();
}

}  // namespace

FileSection make_file_section(const std::string& recent_path, const std::string& document_path) {
    FileSection files;
    files.recent_path = recent_path;
    files.recent = load_recent_files(recent_path);
    remember(files, document_path);
    show_document_path(files, document_path);
    return files;
}

void remember(FileSection& files, const std::string& path) {
    if (files.recent_path.empty()) return;
    add_recent_file(files.recent, path);
    save_recent_files(files.recent_path, files.recent);
}

void show_document_path(FileSection& files, const std::string& path) {
    copy_to(files.save_path, path);
}

FileRequest draw_file_section(FileSection& files, WidgetRects& rects) {
    FileRequest request;
    if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return request;
    draw_history_buttons(request, rects);
    const float field = ImGui::GetContentRegionAvail().x * 0.72f;
    draw_path_fields(files, request, rects, field);
    draw_recent_files(files, request, field);
    return request;
}

}  // namespace rt

#include "preview/editor.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "document/user_state.h"

namespace rt {

namespace {

void copy_to(char* buffer, std::size_t size, const std::string& text) {
    std::snprintf(buffer, size, "%s", text.c_str());
}

}  // namespace

SceneEditor::SceneEditor(SceneDocument doc, std::string recent_path)
    : doc_(std::move(doc)), recent_path_(std::move(recent_path)) {
    stamp_ = file_stamp(doc_.path);
    recent_ = load_recent_files(recent_path_);
    remember(doc_.path);
    copy_to(save_path_, sizeof save_path_, doc_.path);
    std::printf("watching %s for changes\n", doc_.path.c_str());
}

std::string SceneEditor::title() const {
    return std::filesystem::path(doc_.path).filename().string() + (is_dirty(doc_) ? " *" : "");
}

void SceneEditor::say(const std::string& text) {
    status_ = text;
    std::printf("%s\n", text.c_str());
}

void SceneEditor::remember(const std::string& path) {
    add_recent_file(recent_, path);
    save_recent_files(recent_path_, recent_);
}

EditorOutcome SceneEditor::edit(const EditState& next, const std::string& key) {
    const Camera before = doc_.state.scene.camera;
    const std::uint64_t revision = doc_.revision;
    const std::string error = apply_edit(doc_, next, key);
    panel_.message = error;
    if (!error.empty() || doc_.revision == revision) return {};
    return {true, doc_.state.scene.camera != before, false};
}

EditorOutcome SceneEditor::after_history_change(const Camera& before) {
    if (!item_exists(doc_.state.scene, panel_.selected)) panel_.selected = {};
    panel_.message.clear();
    return {true, doc_.state.scene.camera != before, false};
}

EditorOutcome SceneEditor::key(int key, int mods, bool text_input) {
    if (text_input || pending_ != Pending::none) return {};
    const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
    const Camera before = doc_.state.scene.camera;
    if (ctrl && key == GLFW_KEY_Z && !shift)
        return undo(doc_) ? after_history_change(before) : EditorOutcome{};
    if (ctrl && ((key == GLFW_KEY_Z && shift) || key == GLFW_KEY_Y))
        return redo(doc_) ? after_history_change(before) : EditorOutcome{};
    if (ctrl && key == GLFW_KEY_S) return save_to(doc_.path);
    if (!ctrl && key == GLFW_KEY_ESCAPE) panel_.selected = {};
    if (!ctrl && key == GLFW_KEY_DELETE && panel_.selected.kind != ItemKind::none) {
        EditState next = doc_.state;
        const std::string why = remove_item(next, panel_.selected);
        if (!why.empty()) {
            panel_.message = why;
            return {};
        }
        panel_.selected = {};
        return edit(next, {});
    }
    return {};
}

void SceneEditor::pick_at(const Camera& view, int width, int height, int x, int y) {
    panel_.selected = pick(*doc_.lit, view, width, height, x, y, kLightMarkerRadius);
}

EditorOutcome SceneEditor::save_to(const std::string& path) {
    try {
        save_document(doc_, path);
    } catch (const std::exception& e) {
        say(e.what());
        return {};
    }
    stamp_ = file_stamp(doc_.path);  // our own write is not a change to reload
    reload_error_.clear();
    remember(doc_.path);
    say("saved " + doc_.path);
    return {};
}

EditorOutcome SceneEditor::open(const std::string& path) {
    if (is_dirty(doc_)) {
        pending_ = Pending::open;
        pending_path_ = path;
        ask_ = true;
        return {};
    }
    return open_now(path);
}

EditorOutcome SceneEditor::open_now(const std::string& path) {
    try {
        doc_ = open_document(path, doc_.state.settings);
    } catch (const std::exception& e) {
        say(e.what());
        return {};
    }
    panel_ = {};
    mask_ = {};
    stamp_ = file_stamp(doc_.path);
    reload_error_.clear();
    remember(doc_.path);
    copy_to(save_path_, sizeof save_path_, doc_.path);
    say("opened " + doc_.path);
    return {true, true, false};
}

EditorOutcome SceneEditor::poll_file() {
    const FileStamp now = file_stamp(doc_.path);
    // A missing file is usually an editor between delete and write: wait for it to come back.
    if (now == stamp_ || !now.exists) return {};
    stamp_ = now;
    const ReloadResult r = reload_document(doc_);
    reload_error_ = r.error;
    if (!r.error.empty()) std::printf("reload: %s\n", r.error.c_str());
    if (!r.changed) return {};
    if (!item_exists(doc_.state.scene, panel_.selected)) panel_.selected = {};
    say("reloaded " + doc_.path);
    return {true, r.camera_changed, false};
}

bool SceneEditor::request_close() {
    if (!is_dirty(doc_)) return true;
    pending_ = Pending::close;
    ask_ = true;
    return false;
}

EditorOutcome SceneEditor::draw(const Camera& view, const ImagePlacement& image) {
    EditorOutcome out;
    const ScenePanelResult r = draw_scene_panel(panel_, doc_, view);
    if (r.edited) out |= edit(r.next, r.key);
    if (ImGui::Begin("Scene")) out |= draw_file_section();  // appends to the panel's window
    ImGui::End();
    draw_light_markers(doc_, view, image, panel_.selected);
    draw_error_banner(reload_error_);
    out |= draw_question();
    return out;
}

EditorOutcome SceneEditor::draw_file_section() {
    EditorOutcome out;
    if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return out;
    const Camera before = doc_.state.scene.camera;
    if (ImGui::SmallButton("Save (Ctrl+S)")) out |= save_to(doc_.path);
    ImGui::SameLine();
    if (ImGui::SmallButton("Undo (Ctrl+Z)") && undo(doc_)) out |= after_history_change(before);
    ImGui::SameLine();
    if (ImGui::SmallButton("Redo") && redo(doc_)) out |= after_history_change(before);

    const float field = ImGui::GetContentRegionAvail().x * 0.72f;
    ImGui::SetNextItemWidth(field);
    const bool save_enter =
        ImGui::InputText("##save as", save_path_, sizeof save_path_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::SmallButton("Save as") || save_enter) out |= save_to(save_path_);

    ImGui::SetNextItemWidth(field);
    const bool open_enter = ImGui::InputTextWithHint("##open", "path/to/scene.rt", open_path_,
                                                     sizeof open_path_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::SmallButton("Open") || open_enter) && open_path_[0]) out |= open(open_path_);

    ImGui::SetNextItemWidth(field);
    if (ImGui::BeginCombo("##recent", "recent files")) {
        for (const std::string& path : recent_) {
            if (ImGui::Selectable(path.c_str())) {
                copy_to(open_path_, sizeof open_path_, path);
                out |= open(path);
                break;  // open() rewrites the list being iterated
            }
        }
        ImGui::EndCombo();
    }
    if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
    return out;
}

EditorOutcome SceneEditor::draw_question() {
    EditorOutcome out;
    const char* const kTitle = "Unsaved changes";
    if (ask_) {
        ImGui::OpenPopup(kTitle);
        ask_ = false;
    }
    const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return out;
    ImGui::Text("%s has unsaved changes.", std::filesystem::path(doc_.path).filename().c_str());
    ImGui::TextUnformatted(pending_ == Pending::close ? "Save them before closing?"
                                                      : "Save them before opening another file?");
    enum { none, save, discard, cancel } answer = none;
    if (ImGui::Button("Save")) answer = save;
    ImGui::SameLine();
    if (ImGui::Button("Discard")) answer = discard;
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) answer = cancel;
    if (answer == save) {
        save_to(doc_.path);
        if (is_dirty(doc_)) answer = cancel;  // the save failed (the status says why): stay
    }
    if (answer != none) {
        ImGui::CloseCurrentPopup();
        const Pending pending = pending_;
        pending_ = Pending::none;
        if (answer != cancel && pending == Pending::close) out.quit = true;
        if (answer != cancel && pending == Pending::open) out |= open_now(pending_path_);
    }
    ImGui::EndPopup();
    return out;
}

void SceneEditor::end_frame() {
    if (!ImGui::IsAnyItemActive()) end_edit(doc_);
}

bool SceneEditor::update_mask(const Camera& view, int width, int height, bool moving) {
    const SceneItem item = panel_.selected;
    const bool object = item.kind == ItemKind::sphere || item.kind == ItemKind::plane ||
                        item.kind == ItemKind::cylinder || item.kind == ItemKind::cone;
    if (moving || !object) {
        const bool had = mask_shown_;
        mask_ = {};
        mask_shown_ = false;
        return had;
    }
    if (!rt::update_mask(mask_, doc_.lit, item, view, width, height)) return false;
    mask_shown_ = !mask_.mask.empty();
    return true;
}

}  // namespace rt

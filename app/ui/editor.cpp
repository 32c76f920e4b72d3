#include "ui/editor.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "document/user_state.h"
#include "scene/parser.h"
#include "ui/side_panel.h"

namespace rt {

namespace {

void copy_to(char* buffer, std::size_t size, const std::string& text) {
    std::snprintf(buffer, size, "%s", text.c_str());
}

}  // namespace

SceneEditor::SceneEditor(SceneDocument doc, EditorOptions options)
    : doc_(std::move(doc)), options_(std::move(options)) {
    doc_.pause_readers = options_.pause_readers;
    ui_.deterministic = options_.deterministic;
    stamp_ = file_stamp(doc_.path);
    recent_ = load_recent_files(options_.recent_path);
    remember(doc_.path);
    copy_to(save_path_, sizeof save_path_, doc_.path);
}

std::string SceneEditor::title() const {
    return std::filesystem::path(doc_.path).filename().string() + (is_dirty(doc_) ? " *" : "");
}

PixelRect SceneEditor::viewport(int window_width, int window_height, float scale) const {
    return arrange(layout_, window_width, window_height, scale, options_.scene_panel).viewport;
}

void SceneEditor::say(const std::string& text) {
    status_ = text;
    ++revision_;
    std::printf("%s\n", text.c_str());
}

void SceneEditor::remember(const std::string& path) {
    if (options_.recent_path.empty()) return;
    add_recent_file(recent_, path);
    save_recent_files(options_.recent_path, recent_);
}

EditorOutcome SceneEditor::edit(const std::function<std::string()>& apply) {
    const Camera before = doc_.state.scene.camera;
    const std::uint64_t revision = doc_.revision;
    const std::string error = apply();
    panel_.message = error;
    if (!error.empty() || doc_.revision == revision) return {};
    return {true, doc_.state.scene.camera != before, false};
}

EditorOutcome SceneEditor::edit(EditState next, const std::string& key) {
    return edit([&] { return apply_edit(doc_, std::move(next), key); });
}

EditorOutcome SceneEditor::edit(const SmallEdit& change, const std::string& key) {
    return edit([&] { return apply_small_edit(doc_, change, key); });
}

EditorOutcome SceneEditor::after_history_change(const Camera& before) {
    if (!item_exists(doc_.state.scene, panel_.selected)) panel_.selected = {};
    panel_.message.clear();
    ++revision_;
    return {true, doc_.state.scene.camera != before, false};
}

EditorOutcome SceneEditor::shortcut(Shortcut s, bool text_input) {
    if (text_input || pending_ != Pending::none) return {};
    const Camera before = doc_.state.scene.camera;
    switch (s) {
        case Shortcut::undo:
            return undo(doc_) ? after_history_change(before) : EditorOutcome{};
        case Shortcut::redo:
            return redo(doc_) ? after_history_change(before) : EditorOutcome{};
        case Shortcut::save:
            return save();
        case Shortcut::clear_selection:
            panel_.selected = {};
            ++revision_;
            return {};
        case Shortcut::toggle_ui:
            layout_.ui_hidden = !layout_.ui_hidden;
            ++revision_;
            return {};
        case Shortcut::remove:
            break;
    }
    if (panel_.selected.kind == ItemKind::none) return {};
    EditState next = doc_.state;
    const std::string why = remove_item(next, panel_.selected);
    if (!why.empty()) {
        panel_.message = why;
        ++revision_;
        return {};
    }
    panel_.selected = {};
    return edit(std::move(next), {});
}

void SceneEditor::pick_at(const Camera& view, int width, int height, int x, int y) {
    panel_.selected = pick(*doc_.lit, view, width, height, x, y, kLightMarkerRadius);
    ++revision_;
}

EditorOutcome SceneEditor::save() {
    return save_to(doc_.path);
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
        ++revision_;
        return {};
    }
    return open_now(path);
}

EditorOutcome SceneEditor::open_now(const std::string& path) {
    try {
        SceneDocument opened = open_document(path, doc_.state.settings);
        opened.pause_readers = std::move(doc_.pause_readers);
        doc_ = std::move(opened);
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

EditorOutcome SceneEditor::after_reload(const ReloadResult& r) {
    // The banner and the status line say the same: the last good scene stays on screen.
    if (!r.error.empty()) {
        if (r.error != reload_error_) say("reload failed (the last good scene stays): " + r.error);
        reload_error_ = r.error;
        return {};
    }
    const bool was_broken = !reload_error_.empty();
    reload_error_.clear();
    if (!r.changed) {
        if (was_broken) say("the file loads again: " + doc_.path);
        return {};
    }
    if (!item_exists(doc_.state.scene, panel_.selected)) panel_.selected = {};
    say("reloaded " + doc_.path);
    return {true, r.camera_changed, false};
}

EditorOutcome SceneEditor::poll_file() {
    const FileStamp now = file_stamp(doc_.path);
    // A missing file is usually an editor between delete and write: wait for it to come back.
    if (now == stamp_ || !now.exists) return {};
    stamp_ = now;
    return after_reload(reload_document(doc_));
}

EditorOutcome SceneEditor::reload_from_text(const std::string& text) {
    return after_reload(reload_document_text(doc_, text));
}

bool SceneEditor::request_close() {
    if (!is_dirty(doc_)) return true;
    pending_ = Pending::close;
    ask_ = true;
    ++revision_;
    return false;
}

EditorOutcome SceneEditor::draw_panels(const FrameInput& in, const LayoutFrame& frame, bool& screenshot) {
    EditorOutcome out;
    const int w = in.window_width, h = in.window_height;
    if (frame.left_open) {
        if (begin_side_panel("Controls", Edge::left, frame.left, w, h, in.scale, layout_.left)) {
            PanelInfo info{in.threads,    in.render_width,    in.render_height,
                           in.view_scale, in.reference_ready, in.reference_running};
            ControlsEdit c = draw_controls(ui_, doc_, in.progress, info, status_);
            if (c.edited) out |= edit(c.change, c.key);
            screenshot = c.screenshot;
        }
        end_side_panel();
    } else if (frame.left > 0) {
        if (draw_panel_strip("Controls", Edge::left, frame.left, w, h, layout_.left))
            layout_.left_last = true;
    }
    if (!options_.scene_panel) return out;
    if (frame.right_open) {
        // The warnings' count in the title; "###Scene" keeps the window's identity as it changes.
        const std::string title = findings_.empty()
                                      ? "Scene###Scene"
                                      : "Scene (" + std::to_string(findings_.size()) +
                                            (findings_.size() == 1 ? " warning" : " warnings") + ")###Scene";
        if (begin_side_panel(title.c_str(), Edge::right, frame.right, w, h, in.scale, layout_.right)) {
            ScenePanelResult r = draw_scene_panel(panel_, doc_, in.view, ui_.widgets);
            if (r.edited) out |= r.change.apply ? edit(r.change, r.key) : edit(std::move(r.next), r.key);
            draw_findings();
            out |= draw_file_section();
        }
        end_side_panel();
    } else if (frame.right > 0) {
        if (draw_panel_strip("Scene", Edge::right, frame.right, w, h, layout_.right))
            layout_.left_last = false;
    }
    return out;
}

// The doctor runs again when the document or the render's size or shadow settings changed: on
// every edit and reload. Its checks are linear in the scene except for a few bounded pair scans.
void SceneEditor::update_findings(int width, int height) {
    if (!options_.scene_panel) return;  // nothing shows them
    if (doctor_) {
        if (std::optional<DoctorResult> r = doctor_->take(); r && r->tag == doctor_tag_) {
            findings_ = std::move(r->findings);
            ++revision_;
        }
    }
    const RenderSettings& s = doc_.state.settings;
    const DiagnoseSettings now{width, height, s.radius, s.bias, s.sampler, s.samples};
    const bool same = findings_revision_ == doc_.revision && now.width == findings_for_.width &&
                      now.height == findings_for_.height && now.radius == findings_for_.radius &&
                      now.bias == findings_for_.bias && now.sampler == findings_for_.sampler &&
                      now.samples == findings_for_.samples;
    const bool background = doctor_in_background();
    if (!same) {
        findings_revision_ = doc_.revision;
        findings_for_ = now;
        if (!background) {
            // The places of the text a save would write, so line and column match the saved file.
            findings_ = run_doctor({0, doc_.path, doc_.file_text, doc_.state.scene, now});
            return;
        }
        doctor_requested_ = false;  // a drag's every frame is a new state: wait for it to end
        doctor_due_ = std::chrono::steady_clock::now() + kDoctorDelay;
    }
    if (background && !doctor_requested_ && std::chrono::steady_clock::now() >= doctor_due_) {
        if (!doctor_) doctor_ = std::make_unique<DoctorThread>(options_.wake);
        doctor_->request({++doctor_tag_, doc_.path, doc_.file_text, doc_.state.scene, findings_for_});
        doctor_requested_ = true;
    }
}

bool SceneEditor::doctor_in_background() const {
    const Scene& s = doc_.state.scene;
    return !options_.deterministic &&
           s.spheres.size() + s.planes.size() + s.cylinders.size() + s.cones.size() >
               kBackgroundDoctorObjects;
}

void SceneEditor::draw_findings() {
    if (findings_.empty()) return;
    if (!ImGui::CollapsingHeader("Warnings", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.35f, 1.0f));
    // The first kShownFindings (a field of a million small spheres has hundreds of thousands,
    // and wrapping each message every frame made a frame 200 ms at 100k objects).
    constexpr std::size_t kShownFindings = 100;
    const std::size_t shown = std::min(findings_.size(), kShownFindings);
    for (std::size_t i = 0; i < shown; ++i) {
        const Finding& f = findings_[i];
        const std::string text =
            std::to_string(f.place.line) + ":" + std::to_string(f.place.column) + ": " + f.message;
        // A selectable as tall as the wrapped message, the message drawn over it.
        const ImVec2 at = ImGui::GetCursorPos();
        const float wrap = ImGui::GetContentRegionAvail().x;
        const float height = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap).y;
        const std::string id = "##warning" + std::to_string(i);
        if (ImGui::Selectable(id.c_str(), panel_.selected == f.item, 0, ImVec2(0.0f, height))) {
            panel_.selected = f.item;
            ++revision_;
        }
        note_item(ui_.widgets, "warning." + std::to_string(i));
        ImGui::SetCursorPos(at);
        ImGui::PushTextWrapPos(at.x + wrap);
        ImGui::TextUnformatted(text.c_str());
        ImGui::PopTextWrapPos();
    }
    ImGui::PopStyleColor();
    if (shown < findings_.size())
        ImGui::TextWrapped("... and %zu more (rt-render SCENE --check lists them all)",
                           findings_.size() - shown);
}

FrameOutput SceneEditor::draw(const FrameInput& in) {
    ui_.widgets.clear();
    update_findings(in.render_width, in.render_height);
    FrameOutput out;
    const LayoutFrame frame =
        arrange(layout_, in.window_width, in.window_height, in.scale, options_.scene_panel);
    out.viewport = frame.viewport;
    out.outcome |= draw_panels(in, frame, out.screenshot);
    const PixelRect& v = frame.viewport;
    const ImagePlacement image{float(v.x), float(v.y), 1.0f, in.render_width, in.render_height};
    if (options_.scene_panel && !layout_.ui_hidden) draw_light_markers(doc_, in.view, image, panel_.selected);
    draw_error_banner(reload_error_, v);
    // The pixel inspector at the cursor, over the image only (not a panel).
    const ImGuiIO& io = ImGui::GetIO();
    if ((ui_.inspector || in.inspect_held) && in.job && !io.WantCaptureMouse && v.width > 0 && v.height > 0) {
        const double sx = double(in.render_width) / v.width, sy = double(in.render_height) / v.height;
        const int x = int(std::floor((io.MousePos.x - v.x) * sx)),
                  y = int(std::floor((io.MousePos.y - v.y) * sy));
        if (x >= 0 && y >= 0 && x < in.render_width && y < in.render_height && x < in.job->camera.width &&
            y < in.job->camera.height)
            draw_inspector(inspector_, doc_, *in.job, x, y);
    }
    out.outcome |= draw_question();
    if (!ImGui::IsAnyItemActive()) end_edit(doc_);
    return out;
}

EditorOutcome SceneEditor::draw_file_section() {
    EditorOutcome out;
    if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return out;
    const Camera before = doc_.state.scene.camera;
    WidgetRects& rects = ui_.widgets;
    const bool save_now = ImGui::SmallButton("Save (Ctrl+S)");
    note_item(rects, "file.save");
    ImGui::SameLine();
    const bool undo_now = ImGui::SmallButton("Undo (Ctrl+Z)");
    note_item(rects, "file.undo");
    ImGui::SameLine();
    const bool redo_now = ImGui::SmallButton("Redo");
    note_item(rects, "file.redo");
    if (save_now) out |= save();
    if (undo_now && undo(doc_)) out |= after_history_change(before);
    if (redo_now && redo(doc_)) out |= after_history_change(before);

    const float field = ImGui::GetContentRegionAvail().x * 0.72f;
    ImGui::SetNextItemWidth(field);
    const bool save_enter =
        ImGui::InputText("##save as", save_path_, sizeof save_path_, ImGuiInputTextFlags_EnterReturnsTrue);
    note_item(rects, "file.save-as-path");
    ImGui::SameLine();
    if (ImGui::SmallButton("Save as") || save_enter) out |= save_to(save_path_);
    note_item(rects, "file.save-as");

    ImGui::SetNextItemWidth(field);
    const bool open_enter = ImGui::InputTextWithHint("##open", "path/to/scene.rt", open_path_,
                                                     sizeof open_path_, ImGuiInputTextFlags_EnterReturnsTrue);
    note_item(rects, "file.open-path");
    ImGui::SameLine();
    if ((ImGui::SmallButton("Open") || open_enter) && open_path_[0]) out |= open(open_path_);
    note_item(rects, "file.open");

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
    enum { none, save_answer, discard, cancel } answer = none;
    if (ImGui::Button("Save")) answer = save_answer;
    note_item(ui_.widgets, "question.save");
    ImGui::SameLine();
    if (ImGui::Button("Discard")) answer = discard;
    note_item(ui_.widgets, "question.discard");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) answer = cancel;
    note_item(ui_.widgets, "question.cancel");
    if (answer == save_answer) {
        save();
        if (is_dirty(doc_)) answer = cancel;  // the save failed (the status says why): stay
    }
    if (answer != none) {
        ImGui::CloseCurrentPopup();
        const Pending pending = pending_;
        pending_ = Pending::none;
        ++revision_;
        if (answer != cancel && pending == Pending::close) out.quit = true;
        if (answer != cancel && pending == Pending::open) out |= open_now(pending_path_);
    }
    ImGui::EndPopup();
    return out;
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
    if (!rt::update_mask(mask_, doc_.lit, doc_.scene_revision, item, view, width, height)) return false;
    mask_shown_ = !mask_.mask.empty();
    return true;
}

}  // namespace rt

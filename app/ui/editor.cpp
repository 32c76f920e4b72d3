#include "ui/editor.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "document/user_state.h"
#include "scene/parser.h"
#include "ui/imgui_input.h"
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

// Draws `contents` in the current panel with the status line at its foot when `shown`: the line
// keeps its own place, apart from every button.
template <class Contents>
void SceneEditor::with_status_footer(bool shown, Contents&& contents) {
    if (!shown || status_.empty()) {
        contents();
        return;
    }
    const float wrap = ImGui::GetContentRegionAvail().x;
    const ImGuiStyle& style = ImGui::GetStyle();
    const float footer =
        ImGui::CalcTextSize(status_.c_str(), nullptr, false, wrap).y + style.ItemSpacing.y * 2.0f + 1.0f;
    ImGui::BeginChild("##panel body", ImVec2(0.0f, -footer), false);
    contents();
    ImGui::EndChild();
    ImGui::Separator();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(status_.c_str());
    ImGui::PopTextWrapPos();
    note_item(ui_.widgets, "status");
}

void SceneEditor::show_load_error(const std::string& error) {
    reload_error_ = error;
    say("cannot load " + error);
}

void SceneEditor::note_dropped_steps() {
    if (doc_.dropped_steps == 0 || said_dropped_) return;
    said_dropped_ = true;
    say("undo history over " + std::to_string(doc_.history_cap >> 20) +
        " MiB: the oldest steps were dropped");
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
    note_dropped_steps();
    if (!error.empty() || doc_.revision == revision) return {};
    return {true, doc_.state.scene.camera != before, false};
}

EditorOutcome SceneEditor::edit(const SmallEdit& change, const std::string& key) {
    return edit([&] { return apply_small_edit(doc_, change, key); });
}

EditorOutcome SceneEditor::edit(SceneChange change, const std::string& key) {
    return edit([&] { return apply_change(doc_, std::move(change), key); });
}

EditorOutcome SceneEditor::resolve(std::size_t index, bool use_theirs) {
    const Camera before = doc_.state.scene.camera;
    const std::uint64_t revision = doc_.revision;
    const std::string error = resolve_conflict(doc_, index, use_theirs);
    ++revision_;
    if (!error.empty()) say("cannot take the file's version: " + error);
    if (doc_.revision == revision) return {};
    return {true, doc_.state.scene.camera != before, false};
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
            return undo(doc_, &panel_.selected) ? after_history_change(before) : EditorOutcome{};
        case Shortcut::redo:
            return redo(doc_, &panel_.selected) ? after_history_change(before) : EditorOutcome{};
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
    SceneChange change;
    const std::string why = removing(doc_.state.scene, panel_.selected, change);
    if (!why.empty()) {
        panel_.message = why;
        ++revision_;
        return {};
    }
    panel_.selected = {};
    return edit(std::move(change), {});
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

EditorOutcome SceneEditor::after_reload(const ReloadResult& r, bool was_loaded) {
    // The banner and the status line say the same: the last good scene stays on screen.
    if (!r.error.empty()) {
        if (r.error != reload_error_)
            say(was_loaded ? "reload failed (the last good scene stays): " + r.error
                           : "cannot load " + r.error);
        reload_error_ = r.error;
        return {};
    }
    const bool was_broken = !reload_error_.empty();
    reload_error_.clear();
    if (!item_exists(doc_.state.scene, panel_.selected)) panel_.selected = {};
    if (!was_loaded) {
        say("loaded " + doc_.path);
        mask_ = {};
        return {true, true, false};
    }
    if (r.conflicts > 0) {
        say("the file changed where you have unsaved edits: " + std::to_string(r.conflicts) +
            (r.conflicts == 1 ? " element keeps" : " elements keep") +
            " your version (see the bar over the image)");
    } else if (r.merged && r.changed) {
        say("merged the file's change with your unsaved edits: " + doc_.path);
    } else if (r.changed) {
        say("reloaded " + doc_.path);
    } else if (was_broken) {
        say("the file loads again: " + doc_.path);
    }
    if (!r.changed) return {};
    return {true, r.camera_changed, false};
}

EditorOutcome SceneEditor::poll_file() {
    const FileStamp now = file_stamp(doc_.path);
    // A missing file is usually an editor between delete and write: wait for it to come back.
    if (now == stamp_ || !now.exists) return {};
    stamp_ = now;
    const bool loaded = doc_.loaded;
    return after_reload(reload_document(doc_, &panel_.selected), loaded);
}

EditorOutcome SceneEditor::reload_from_text(const std::string& text) {
    const bool loaded = doc_.loaded;
    return after_reload(reload_document_text(doc_, text, &panel_.selected), loaded);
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
    // The status line goes to the foot of the Scene panel, else of the Controls panel.
    const bool status_right = options_.scene_panel && frame.right_open;
    if (frame.left_open) {
        const float width = layout_.left.width;
        const bool shown = begin_side_panel("Controls", Edge::left, frame.left, frame.left_max, w, h,
                                            in.scale, layout_.left);
        if (layout_.left.width != width) layout_.left_last = true;  // resized: it keeps its width longest
        if (shown) {
            PanelInfo info{in.threads,    in.render_width,    in.render_height,
                           in.view_scale, in.reference_ready, in.reference_running};
            with_status_footer(!status_right, [&] {
                ControlsEdit c = draw_controls(ui_, doc_, in.progress, info, {});
                if (c.edited) out |= edit(c.change, c.key);
                screenshot = c.screenshot;
            });
        }
        end_side_panel();
    } else if (frame.left > 0) {
        if (draw_panel_strip("Controls", Edge::left, frame.left, w, h, layout_.left))
            layout_.left_last = true;
    }
    if (!options_.scene_panel) return out;
    if (frame.right_open) {
        // The warnings' count in the title (groups, and the items they cover when more); "###Scene"
        // keeps the window's identity as it changes.
        const std::size_t items = warned_items(findings_);
        std::string title = "Scene";
        if (!findings_.empty()) {
            title +=
                " (" + with_thousands(findings_.size()) + (findings_.size() == 1 ? " warning" : " warnings");
            if (items > findings_.size()) title += ", " + with_thousands(items) + " items";
            title += ")";
        }
        title += "###Scene";
        const float width = layout_.right.width;
        const bool shown = begin_side_panel(title.c_str(), Edge::right, frame.right, frame.right_max, w, h,
                                            in.scale, layout_.right);
        if (layout_.right.width != width) layout_.left_last = false;
        if (shown) {
            with_status_footer(true, [&] {
                // The warnings sit above the selection's fields, so selecting one never moves them.
                ScenePanelResult r =
                    draw_scene_panel(panel_, doc_, in.view, ui_.widgets, [&] { draw_findings(); });
                if (r.edited)
                    out |= r.change.apply ? edit(r.change, r.key) : edit(std::move(r.structure), r.key);
                out |= draw_file_section();
            });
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
            // Said on stdout as the window's other background events are (a test waits for it).
            std::printf("doctor: %zu warnings, %zu items\n", findings_.size(), warned_items(findings_));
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
            findings_ = run_doctor(doctor_request(doc_, now, 0));
            ++revision_;
            return;
        }
        doctor_requested_ = false;  // a drag's every frame is a new state: wait for it to end
        doctor_due_ = std::chrono::steady_clock::now() + kDoctorDelay;
    }
    // One request at a time: each holds a copy of the scene (100 MB at a million spheres).
    if (background && !doctor_requested_ && std::chrono::steady_clock::now() >= doctor_due_ &&
        !(doctor_ && doctor_->busy())) {
        if (!doctor_) doctor_ = std::make_unique<DoctorThread>(options_.wake);
        doctor_->request(doctor_request(doc_, findings_for_, ++doctor_tag_));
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
    std::size_t line = 0;  // widgets "warning.0", "warning.1", ... in the order shown
    // A selectable as tall as the wrapped text, the text drawn over it.
    auto entry = [&](const std::string& text, SceneItem item) {
        const ImVec2 at = ImGui::GetCursorPos();
        const float wrap = ImGui::GetContentRegionAvail().x;
        const float height = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap).y;
        const std::string id = "##warning" + std::to_string(line);
        if (ImGui::Selectable(id.c_str(), panel_.selected == item, 0, ImVec2(0.0f, height))) {
            panel_.selected = item;
            ++revision_;
        }
        note_item(ui_.widgets, "warning." + std::to_string(line++));
        ImGui::SetCursorPos(at);
        ImGui::PushTextWrapPos(at.x + wrap);
        ImGui::TextUnformatted(text.c_str());
        ImGui::PopTextWrapPos();
    };
    // Each kind's first examples, then one line for all of that kind (it selects the first).
    for (const FindingGroup& g : findings_) {
        for (const Finding& f : g.examples)
            entry(std::to_string(f.place.line) + ":" + std::to_string(f.place.column) + ": " + f.message,
                  f.item);
        if (!g.summary.empty()) entry(g.summary, g.examples.front().item);
    }
    ImGui::PopStyleColor();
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
    draw_error_banner(reload_error_, v, doc_.loaded);
    out.outcome |= draw_conflict_bar(v);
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
    if (undo_now && undo(doc_, &panel_.selected)) out |= after_history_change(before);
    if (redo_now && redo(doc_, &panel_.selected)) out |= after_history_change(before);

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
    return out;
}

// The file's changes that met unsaved edits on the same elements, across the top of the image:
// each with the file's version to take or ours to keep.
EditorOutcome SceneEditor::draw_conflict_bar(const PixelRect& viewport) {
    EditorOutcome out;
    if (doc_.conflicts.empty()) return out;
    const float width = std::min(float(viewport.width) - 20.0f, 900.0f);
    ImGui::SetNextWindowPos(
        ImVec2(float(viewport.x) + float(viewport.width) * 0.5f, float(viewport.y) + 10.0f), ImGuiCond_Always,
        ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Always);
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.45f, 0.3f, 0.02f, 0.95f));
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 1.0f, 1.0f, 1.0f));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_AlwaysAutoResize;
    if (ImGui::Begin("##conflicts", nullptr, flags)) {
        ImGui::PushTextWrapPos(width - 12.0f);
        ImGui::TextUnformatted("The file changed on disk where you have unsaved edits; yours are kept:");
        ImGui::PopTextWrapPos();
        // A long list scrolls within a few rows.
        constexpr std::size_t kRows = 6;
        const float row = ImGui::GetFrameHeightWithSpacing();
        const std::size_t n = doc_.conflicts.size();
        ImGui::BeginChild("##conflict rows", ImVec2(0.0f, row * float(std::min(n, kRows))), false);
        std::optional<std::pair<std::size_t, bool>> choice;
        for (std::size_t i = 0; i < n; ++i) {
            ImGui::PushID(int(i));
            ImGui::AlignTextToFramePadding();
            ImGui::TextUnformatted(describe(doc_.conflicts[i]).c_str());
            ImGui::SameLine(std::max(ImGui::GetContentRegionAvail().x - 170.0f, 260.0f));
            if (ImGui::SmallButton("use theirs")) choice = {i, true};
            note_item(ui_.widgets, "conflict." + std::to_string(i) + ".theirs");
            ImGui::SameLine();
            if (ImGui::SmallButton("keep mine")) choice = {i, false};
            note_item(ui_.widgets, "conflict." + std::to_string(i) + ".mine");
            ImGui::PopID();
        }
        ImGui::EndChild();
        if (choice) out |= resolve(choice->first, choice->second);
    }
    ImGui::End();
    ImGui::PopStyleColor(2);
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
    if (ImGui::Button("Cancel") || imgui_input::pressed(imgui_input::Key::escape)) answer = cancel;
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

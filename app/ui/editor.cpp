#include "ui/editor.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "document/structural_edits.h"
#include "scene/parser.h"
#include "ui/side_panel.h"

namespace rt {

SceneEditor::SceneEditor(SceneDocument doc, EditorOptions options)
    : doc_(std::move(doc)), options_(std::move(options)) {
    doc_.pause_readers = options_.pause_readers;
    ui_.deterministic = options_.deterministic;
    stamp_ = file_stamp(doc_.path);
    files_ = make_file_section(options_.recent_path, doc_.path);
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

EditorOutcome SceneEditor::image_drag_edit(const SmallEdit& change, const std::string& key) {
    image_drag_ = true;
    return edit(change, key);
}

EditorOutcome SceneEditor::image_drag_edit(SceneChange change, const std::string& key) {
    image_drag_ = true;
    return edit(std::move(change), key);
}

void SceneEditor::end_image_drag() {
    image_drag_ = false;
    end_edit(doc_);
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

EditorOutcome SceneEditor::shortcut(Shortcut s, bool text_input, const Camera* view) {
    if (text_input || asking(question_)) return {};
    const Camera before = doc_.state.scene.camera;
    switch (s) {
        case Shortcut::duplicate:
            return duplicate_selection(view ? *view : before);
        case Shortcut::copy:
            return copy_selection();
        case Shortcut::paste:
            return paste(view ? *view : before);
        case Shortcut::undo:
            return undo(doc_, &panel_.selected) ? after_history_change(before) : EditorOutcome{};
        case Shortcut::redo:
            return redo(doc_, &panel_.selected) ? after_history_change(before) : EditorOutcome{};
        case Shortcut::save:
            return save();
        case Shortcut::clear_selection:
            select({});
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
    const std::string why = removing_all(doc_.state.scene, selection(), change);
    if (!why.empty()) {
        panel_.message = why;
        ++revision_;
        return {};
    }
    select({});
    return edit(std::move(change), {});
}

void SceneEditor::pick_at(const Camera& view, int width, int height, int x, int y, bool add) {
    const SceneItem hit = pick(*doc_.lit, view, width, height, x, y, kLightMarkerRadius);
    if (add) {
        if (hit.kind != ItemKind::none) toggle_selection(panel_.selected, panel_.others, hit);
    } else {
        select(hit);
    }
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
    remember(files_, doc_.path);
    say("saved " + doc_.path);
    return {};
}

EditorOutcome SceneEditor::open(const std::string& path) {
    if (is_dirty(doc_)) {
        ask(question_, UnsavedQuestion::Reason::open, path);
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
    remember(files_, doc_.path);
    show_document_path(files_, doc_.path);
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
    ask(question_, UnsavedQuestion::Reason::close);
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
        const std::string title = scene_panel_title(doctor_.findings);
        const float width = layout_.right.width;
        const bool shown = begin_side_panel(title.c_str(), Edge::right, frame.right, frame.right_max, w, h,
                                            in.scale, layout_.right);
        if (layout_.right.width != width) layout_.left_last = false;
        if (shown) {
            with_status_footer(true, [&] {
                // The warnings sit above the selection's fields, so selecting one never moves them.
                ScenePanelResult r = draw_scene_panel(panel_, doc_, in.view, ui_.widgets, [&] {
                    if (draw_warnings(doctor_.findings, panel_.selected, ui_.widgets)) ++revision_;
                });
                if (r.edited)
                    out |= r.change.apply ? edit(r.change, r.key) : edit(std::move(r.structure), r.key);
                out |= handle_file_section();
            });
        }
        end_side_panel();
    } else if (frame.right > 0) {
        if (draw_panel_strip("Scene", Edge::right, frame.right, w, h, layout_.right))
            layout_.left_last = false;
    }
    return out;
}

void SceneEditor::update_findings(int width, int height) {
    if (!options_.scene_panel) return;  // nothing shows them
    if (update_doctor_panel(doctor_, doc_, width, height, options_.deterministic, options_.wake)) ++revision_;
}

FrameOutput SceneEditor::draw(const FrameInput& in) {
    ui_.widgets.clear();
    // The others name items by index: an add or delete anywhere (an undo, a reload) drops them.
    if (panel_.others_layout != doc_.layout_revision) {
        panel_.others.clear();
        panel_.others_layout = doc_.layout_revision;
    }
    update_findings(in.render_width, in.render_height);
    FrameOutput out;
    const LayoutFrame frame =
        arrange(layout_, in.window_width, in.window_height, in.scale, options_.scene_panel);
    out.viewport = frame.viewport;
    out.outcome |= draw_panels(in, frame, out.screenshot);
    const PixelRect& v = frame.viewport;
    const ImagePlacement image{float(v.x), float(v.y), 1.0f, in.render_width, in.render_height};
    if (options_.scene_panel && !layout_.ui_hidden) draw_light_markers(doc_, in.view, image, selection());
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
    out.outcome |= handle_question();
    if (!ImGui::IsAnyItemActive() && !image_drag_) end_edit(doc_);
    return out;
}

EditorOutcome SceneEditor::handle_file_section() {
    const FileRequest request = draw_file_section(files_, ui_.widgets);
    EditorOutcome out;
    const Camera before = doc_.state.scene.camera;
    if (request.save) out |= save();
    if (request.undo && undo(doc_, &panel_.selected)) out |= after_history_change(before);
    if (request.redo && redo(doc_, &panel_.selected)) out |= after_history_change(before);
    if (request.save_as) out |= save_to(*request.save_as);
    if (request.open) out |= open(*request.open);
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

EditorOutcome SceneEditor::handle_question() {
    const std::string open_path = question_.open_path;
    const QuestionAnswer answer = draw_unsaved_question(
        question_, doc_.path,
        [&] {
            save();
            return !is_dirty(doc_);
        },
        ui_.widgets);
    EditorOutcome out;
    if (answer.answered) ++revision_;
    if (answer.go_ahead == UnsavedQuestion::Reason::close) out.quit = true;
    if (answer.go_ahead == UnsavedQuestion::Reason::open) out |= open_now(open_path);
    return out;
}

bool SceneEditor::update_mask(const Camera& view, int width, int height, bool moving) {
    std::vector<SceneItem> objects = selection();
    std::erase_if(objects, [](SceneItem i) {
        return i.kind != ItemKind::sphere && i.kind != ItemKind::plane && i.kind != ItemKind::cylinder &&
               i.kind != ItemKind::cone;
    });
    if (moving || objects.empty()) {
        const bool had = mask_shown_;
        mask_ = {};
        mask_shown_ = false;
        return had;
    }
    if (!rt::update_mask(mask_, doc_.lit, doc_.scene_revision, objects, view, width, height)) return false;
    mask_shown_ = !mask_.mask.empty();
    return true;
}

}  // namespace rt

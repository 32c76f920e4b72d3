#include "ui/scene_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <type_traits>

#include "document/item_names.h"
#include "document/selection.h"
#include "document/structural_edits.h"
#include "scene/parameters.h"
#include "scene/scene_visit.h"
#include "ui/parameter_widget.h"
#include "ui/scene_list.h"

namespace rt {

namespace {

// One frame's worth of edits: the first changed widget wins (ImGui changes one per frame).
struct Editor {
    ScenePanelState& panel;
    WidgetRects& rects;
    ScenePanelResult result;
    std::string prefix;  // "sphere.2."

    // A widget's name: the item's prefix and its label, spaces as dashes ("sphere.2.checker-colour").
    std::string key(const char* label) const {
        std::string k = prefix + label;
        std::replace(k.begin(), k.end(), ' ', '-');
        return k;
    }

    void changed(const char* field) {
        result.edited = true;
        result.key = key(field);
    }

    void position(const char* label, Vec3& v) {
        const UiRect frame = next_item_frame();
        if (parameter_drag(param::coordinate, label, &v.x, 3, 0.05f)) changed(label);
        note_vector(rects, key(label), frame, 3);
    }

    void size(const char* label, double& v) {
        rects[key(label)] = next_item_frame();
        if (parameter_drag(param::size, label, &v, 1, 0.02f)) changed(label);
    }

    void ratio(const Parameter& p, const char* label, double& v) {
        if (parameter_slider(p, label, v, rects[key(label)])) changed(label);
    }

    // Dragged or typed components stay raw while the widget is active; the scene gets them
    // normalised, and a zero vector (which the parser refuses) is never applied.
    void direction(const char* label, Vec3& v) {
        const unsigned id = ImGui::GetID(label);
        if (panel.direction_id != id) {
            panel.direction[0] = v.x, panel.direction[1] = v.y, panel.direction[2] = v.z;
        }
        const UiRect frame = next_item_frame();
        const bool edited = parameter_drag(param::direction, label, panel.direction, 3, 0.01f);
        note_vector(rects, key(label), frame, 3);
        panel.direction_id = ImGui::IsItemActive() ? id : (panel.direction_id == id ? 0 : panel.direction_id);
        if (!edited) return;
        const Vec3 raw(panel.direction[0], panel.direction[1], panel.direction[2]);
        if (!(glm::dot(raw, raw) >= param::kMinDirectionLength2)) {
            panel.message = std::string(label) + ": a direction must not be zero";
            return;
        }
        v = raw;
        changed(label);
    }

    void colour(const char* label, Color8& c) {
        float f[3] = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f};
        const UiRect frame = next_item_frame();
        const bool edited =
            ImGui::ColorEdit3(label, f, ImGuiColorEditFlags_Uint8 | ImGuiColorEditFlags_DisplayRGB);
        note_colour(rects, key(label), frame);
        if (!edited) return;
        auto to8 = [](float x) {
            return std::clamp(int(std::lround(x * 255.0f)), 0, int(param::colour.hard.high));
        };
        const Color8 next{to8(f[0]), to8(f[1]), to8(f[2])};
        if (next == c) return;
        c = next;
        changed(label);
    }

    void options(ObjectOptions& o) {
        bool checker = o.checker.has_value();
        if (ImGui::Checkbox("checker", &checker)) {
            o.checker = checker ? std::optional<Color8>(Color8{40, 40, 40}) : std::nullopt;
            changed("checker");
        }
        note_item(rects, key("checker"));
        if (o.checker) colour("checker colour", *o.checker);

        // The path is applied on Enter or when the field loses focus, not per keystroke (a
        // half-typed path would fail to load).
        const unsigned id = ImGui::GetID("bump map");
        if (panel.bump_id != id)
            std::snprintf(panel.bump_path, sizeof panel.bump_path, "%s", o.bump_path.c_str());
        rects[key("bump map")] = next_item_frame();
        ImGui::InputText("bump map", panel.bump_path, sizeof panel.bump_path);
        const bool active = ImGui::IsItemActive();
        const bool commit = ImGui::IsItemDeactivatedAfterEdit();
        panel.bump_id = active ? id : (panel.bump_id == id ? 0 : panel.bump_id);
        if (commit && o.bump_path != panel.bump_path) {
            o.bump_path = panel.bump_path;
            changed("bump");
        }
    }
};

// The view with the digits the camera's fields show (its direction is normalised on apply).
Camera rounded_camera(const Camera& view) {
    Camera c;
    auto round3 = [](const Parameter& p, const Vec3& v) {
        return Vec3(round_to_digits(p, v.x), round_to_digits(p, v.y), round_to_digits(p, v.z));
    };
    c.position = round3(param::coordinate, view.position);
    c.direction = round3(param::direction, view.direction);
    if (!(glm::dot(c.direction, c.direction) >= param::kMinDirectionLength2)) c.direction = view.direction;
    c.fov_degrees = round_to_digits(param::fov, view.fov_degrees);
    return c;
}

// Each object's own fields, then its colour and options.
template <class Object>
void edit_surface(Editor& e, Object& o) {
    e.colour("colour", o.color);
    e.options(o.options);
}

void edit_object(Editor& e, Sphere& o) {
    e.position("centre", o.center);
    e.size("diameter", o.diameter);
    edit_surface(e, o);
}

void edit_object(Editor& e, Plane& o) {
    e.position("point", o.point);
    e.direction("normal", o.normal);
    edit_surface(e, o);
}

template <class Body>  // a cylinder or a cone
void edit_object(Editor& e, Body& b) {
    e.position("centre", b.center);
    e.direction("axis", b.axis);
    e.size("diameter", b.diameter);
    e.size("height", b.height);
    edit_surface(e, b);
}

// The widgets edit a copy of one value of the scene (of `object`, or of none for the ambient
// light, the camera and the lights); a frame where one of them changed it returns the change of
// that value alone (at a million objects a copy of the state is 70 MB).
template <class T, class Widgets, class Place>
void edit_copy(Editor& e, SceneItem object, const T& value, Widgets&& widgets, Place place) {
    T copy = value;
    widgets(copy);
    if (!e.result.edited) return;
    e.result.change = {object,
                       [copy = std::move(copy), place](EditState& state) { place(state.scene) = copy; }};
}

void edit_ambient(Editor& e, Ambient& a) {
    e.ratio(param::ambient, "ratio", a.ratio);
    e.colour("colour", a.color);
}

// The camera's fields and the button that makes the view (rounded) the scene's camera.
void edit_camera(Editor& e, Camera& c, const Camera& view) {
    e.position("position", c.position);
    e.direction("direction", c.direction);
    e.rects[e.key("fov")] = next_item_frame();
    if (parameter_drag(param::fov, "fov", &c.fov_degrees, 1, 0.2f)) e.changed("fov");
    if (ImGui::Button("Use the view as the scene camera")) {
        c = rounded_camera(view);
        e.changed("view");
        e.result.key.clear();
    }
    note_item(e.rects, e.key("use-view"));
}

void edit_light(Editor& e, Light& l) {
    e.position("position", l.position);
    e.ratio(param::light_brightness, "brightness", l.brightness);
    e.colour("colour", l.color);
}

void edit_item(Editor& e, const EditState& current, SceneItem item, const Camera& view) {
    if (item.kind == ItemKind::none) {
        ImGui::TextDisabled("Click an object in the image or the list.");
        return;
    }
    const SceneItem object = is_object(item.kind) ? item : SceneItem{};  // what the edit selects
    with_element(current.scene, item, [&](const auto& value) {
        using T = std::remove_cvref_t<decltype(value)>;
        auto widgets = [&](T& copy) {
            if constexpr (std::is_same_v<T, Ambient>) {
                edit_ambient(e, copy);
            } else if constexpr (std::is_same_v<T, Camera>) {
                edit_camera(e, copy, view);
            } else if constexpr (std::is_same_v<T, Light>) {
                edit_light(e, copy);
            } else {
                edit_object(e, copy);
            }
        };
        edit_copy(e, object, value, widgets, [i = item.index](Scene& s) -> T& { return element<T>(s, i); });
    });
}

void list_entry(ScenePanelState& panel, WidgetRects& rects, SceneItem item, const char* detail) {
    const std::string label = item_label(item) + "  " + detail + "##" + item_label(item);
    const bool on = panel.selected == item ||
                    std::find(panel.others.begin(), panel.others.end(), item) != panel.others.end();
    if (ImGui::Selectable(label.c_str(), on)) {
        if (ImGui::GetIO().KeyShift) {
            toggle_selection(panel.selected, panel.others, item);
        } else {
            panel.selected = item;
            panel.others.clear();
        }
    }
    note_item(rects, "list." + item_key(item));
}

// The filter field over the list and its count of rows ("12 of 200"); the rows it keeps are found
// again only when its text or the document changed.
void draw_filter(ScenePanelState& panel, WidgetRects& rects, const SceneDocument& doc) {
    const ListRows rows{doc.state.scene};
    const std::string total = std::to_string(rows.count()), all = total + " rows";
    // Room for the widest count, so the field keeps its width while typing.
    const float count_width =
        std::max(ImGui::CalcTextSize(all.c_str()).x, ImGui::CalcTextSize((total + " of " + total).c_str()).x);
    ImGui::SetNextItemWidth(
        std::max(ImGui::GetContentRegionAvail().x - count_width - ImGui::GetStyle().ItemSpacing.x, 40.0f));
    ImGui::InputTextWithHint("##filter", "filter: kind, index, colour", panel.filter, sizeof panel.filter);
    note_item(rects, "list.filter");
    const std::string_view text = panel.filter;
    const bool filtering = text.find_first_not_of(' ') != std::string_view::npos;
    if (!filtering) {
        panel.filtered_rows.clear();
        panel.filtered_text.clear();
    } else if (text != panel.filtered_text || doc.revision != panel.filtered_revision) {
        panel.filtered_rows = filter_rows(doc.state.scene, text);
        panel.filtered_text = text;
        panel.filtered_revision = doc.revision;
    }
    ImGui::SameLine();
    const std::string count = filtering ? std::to_string(panel.filtered_rows.size()) + " of " + total : all;
    ImGui::TextDisabled("%s", count.c_str());
}

// Only the visible rows are drawn (ImGuiListClipper): a million objects cost what a screenful does.
void draw_list(ScenePanelState& panel, WidgetRects& rects, const Scene& s) {
    const ListRows rows{s};
    const bool filtering = !panel.filtered_text.empty();
    const std::vector<std::size_t>& kept = panel.filtered_rows;
    const float row_height = ImGui::GetTextLineHeightWithSpacing();
    // A pick in the image brings its entry into view once (when the filter keeps it).
    if (panel.selected.kind != ItemKind::none && !(panel.scrolled_to == panel.selected)) {
        std::size_t at = rows.row_of(panel.selected);
        const auto it = std::lower_bound(kept.begin(), kept.end(), at);
        const bool shown = !filtering || (it != kept.end() && *it == at);
        if (filtering) at = std::size_t(it - kept.begin());
        const float y = float(at) * row_height;
        const float top = ImGui::GetScrollY(), bottom = top + ImGui::GetWindowHeight() - row_height;
        if (shown && (y < top || y > bottom)) ImGui::SetScrollY(y - 0.5f * ImGui::GetWindowHeight());
        panel.scrolled_to = panel.selected;
    }
    ImGuiListClipper clipper;
    clipper.Begin(int(filtering ? kept.size() : rows.count()), row_height);
    while (clipper.Step()) {
        for (int n = clipper.DisplayStart; n < clipper.DisplayEnd; ++n) {
            const SceneItem item = rows.item(filtering ? kept[std::size_t(n)] : std::size_t(n));
            list_entry(panel, rects, item, rows.detail(item).c_str());
        }
    }
}

// Add buttons and Delete; new items go where the view's centre ray meets the scene.
void draw_structure(ScenePanelState& panel, Editor& e, const EditState& current, const Camera& view,
                    const PreparedScene& lit) {
    struct Add {
        const char* label;
        ItemKind kind;
        const char* widget;
    };
    static constexpr Add kAdd[] = {{"+sp", ItemKind::sphere, "add.sphere"},
                                   {"+pl", ItemKind::plane, "add.plane"},
                                   {"+cy", ItemKind::cylinder, "add.cylinder"},
                                   {"+co", ItemKind::cone, "add.cone"},
                                   {"+L", ItemKind::light, "add.light"}};
    for (const Add& a : kAdd) {
        if (ImGui::SmallButton(a.label)) {
            e.result.structure = adding(current.scene, a.kind, view, lit, panel.selected);
            e.changed("add");
            e.result.key.clear();
        }
        note_item(e.rects, a.widget);
        ImGui::SameLine();
    }
    const bool remove = ImGui::SmallButton("Delete");
    note_item(e.rects, "delete");
    if (remove) {
        SceneChange change;
        const std::string why =
            removing_all(current.scene, selected_items(panel.selected, panel.others), change);
        if (why.empty()) {
            e.result.structure = std::move(change);
            panel.selected = {};
            panel.others.clear();
            e.changed("delete");
            e.result.key.clear();
        } else {
            panel.message = why;
        }
    }
}

}  // namespace

ScenePanelResult draw_scene_panel(ScenePanelState& panel, const SceneDocument& doc, const Camera& view,
                                  WidgetRects& rects, const std::function<void()>& between) {
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6.0f, 3.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4.0f, 2.0f));
    Editor e{panel, rects, {}, {}};
    if (!item_exists(doc.state.scene, panel.selected)) panel.selected = {};
    {
        draw_filter(panel, rects, doc);
        ImGui::BeginChild("list", ImVec2(0, std::max(60.0f, ImGui::GetContentRegionAvail().y * 0.4f)), true);
        draw_list(panel, rects, doc.state.scene);
        ImGui::EndChild();
        draw_structure(panel, e, doc.state, view, *doc.lit);
        ImGui::PopStyleVar(2);
        if (between) between();
        ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6.0f, 3.0f));
        ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4.0f, 2.0f));
        ImGui::Separator();
        const SceneItem item = panel.selected;
        ImGui::TextUnformatted(item.kind == ItemKind::none ? "no selection" : item_label(item).c_str());
        ImGui::PushID(item_label(item).c_str());
        ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.66f);
        e.prefix = item_key(item) + ".";
        if (!e.result.edited) edit_item(e, doc.state, item, view);
        ImGui::PopItemWidth();
        ImGui::PopID();
        if (!panel.message.empty())
            ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", panel.message.c_str());
    }
    ImGui::PopStyleVar(2);
    return e.result;
}

void draw_light_markers(const SceneDocument& doc, const Camera& view, const ImagePlacement& image,
                        const std::vector<SceneItem>& selected) {
    if (image.width <= 0 || image.height <= 0) return;
    const CameraBasis cam = make_camera_basis(view, image.width, image.height);
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    for (std::size_t i = 0; i < doc.state.scene.lights.size(); ++i) {
        double px = 0, py = 0;
        if (!project_point(cam, doc.state.scene.lights[i].position, px, py)) continue;
        if (px < 0 || py < 0 || px > image.width || py > image.height) continue;
        const ImVec2 c(image.x + float(px) * image.scale, image.y + float(py) * image.scale);
        const bool on =
            std::find(selected.begin(), selected.end(), SceneItem{ItemKind::light, i}) != selected.end();
        const ImU32 colour = on ? IM_COL32(255, 158, 31, 255) : IM_COL32(255, 255, 255, 230);
        // A dark outline under the ring: a light marker shows on a white wall as on the sky.
        const ImU32 outline = IM_COL32(0, 0, 0, 200);
        draw->AddCircle(c, kLightMarkerRadius, outline, 16, on ? 4.5f : 3.5f);
        draw->AddCircleFilled(c, 3.0f, outline);
        draw->AddCircle(c, kLightMarkerRadius, colour, 16, on ? 2.5f : 1.5f);
        draw->AddCircleFilled(c, 2.0f, colour);
    }
}

void draw_error_banner(const std::string& error, const PixelRect& viewport, bool loaded) {
    if (error.empty()) return;
    const float width = std::min(float(viewport.width) - 20.0f, 900.0f);
    ImGui::SetNextWindowPos(
        ImVec2(float(viewport.x) + float(viewport.width) * 0.5f, float(viewport.y + viewport.height) - 10.0f),
        ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Always);
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.55f, 0.08f, 0.08f, 0.94f));
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 1.0f, 1.0f, 1.0f));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_AlwaysAutoResize;
    if (ImGui::Begin("##reload error", nullptr, flags)) {
        ImGui::PushTextWrapPos(width - 12.0f);
        ImGui::TextUnformatted(loaded ? "The scene file does not load; showing the last good scene:"
                                      : "The scene file does not load:");
        ImGui::TextUnformatted(error.c_str());
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
    ImGui::PopStyleColor(2);
}

}  // namespace rt

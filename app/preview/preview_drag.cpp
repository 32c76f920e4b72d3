// The preview's hands on the selection in the image: a press on the selected object or light (or
// on its gizmo) and a drag moves it, the ring turns its direction, Ctrl+wheel sizes it. Every
// change goes to the editor as a panel field's would; one drag is one undo step.
#include <algorithm>
#include <cmath>

#include "document/item_names.h"
#include "document/selection.h"
#include "preview/imgui_platform.h"
#include "preview/preview.h"
#include "render/pick.h"

namespace rt {

namespace {

std::string drag_key(SceneItem item) {
    return "drag." + item_key(item);
}

// A field edit of `item` that `apply` makes: lights are not objects (SmallEdit::object).
SmallEdit edit_of(SceneItem item, std::function<void(EditState&)> apply) {
    return {item.kind == ItemKind::light ? SceneItem{} : item, std::move(apply)};
}

}  // namespace

bool Preview::to_render_pixel(double wx, double wy, double& px, double& py) const {
    if (viewport_.width <= 0 || viewport_.height <= 0) return false;
    const double scale = double(window_settings_.width) / viewport_.width;
    px = (wx - viewport_.x) * scale;
    py = (wy - viewport_.y) * scale;
    return px >= 0 && py >= 0 && px < window_settings_.width && py < window_settings_.height;
}

// The selected item the image shows at a window point (a light: within its marker's radius), or
// none.
SceneItem Preview::selected_at(double wx, double wy) const {
    double px = 0, py = 0;
    if (!to_render_pixel(wx, wy, px, py)) return {};
    const SceneItem hit =
        pick(*editor_.doc().lit, nav_.camera(), window_settings_.width, window_settings_.height,
             int(std::floor(px)), int(std::floor(py)), kLightMarkerRadius);
    const std::vector<SceneItem> all = editor_.selection();
    return is_light_or_object(hit.kind) && std::find(all.begin(), all.end(), hit) != all.end() ? hit
                                                                                               : SceneItem{};
}

// The selection's gizmo; the scene camera's is its ring alone, around the image's centre.
std::optional<Gizmo> Preview::selection_gizmo() const {
    const SceneItem selected = editor_.selected();
    const Scene& scene = editor_.doc().state.scene;
    if (editor_.layout().ui_hidden || viewport_.width <= 0) return std::nullopt;
    const CameraBasis camera =
        make_camera_basis(nav_.camera(), window_settings_.width, window_settings_.height);
    const ImageOnScreen image{float(viewport_.x), float(viewport_.y),
                              float(viewport_.width) / float(window_settings_.width)};
    if (selected.kind == ItemKind::camera) {
        std::optional<Gizmo> g =
            make_gizmo(camera, camera.position + camera.forward, true, image, window_.content_scale());
        if (g) g->handle = 0, g->arrow[0] = g->arrow[1] = g->arrow[2] = false;
        return g;
    }
    const std::optional<Vec3> anchor = item_anchor(scene, selected);
    if (!anchor) return std::nullopt;
    return make_gizmo(camera, *anchor, item_direction(scene, selected).has_value(), image,
                      window_.content_scale());
}

// A left press on the selection or its gizmo starts a drag of it (true); anywhere else it is the
// camera's. `add`: Shift is held (the horizontal plane; without a move, a Shift+click).
bool Preview::begin_item_drag(double wx, double wy, bool add) {
    // The gizmo is the panel's item's; a press on any selected item grabs that one.
    SceneItem selected = editor_.selected();
    GizmoPart part = GizmoPart::none;
    if (const std::optional<Gizmo> g = selection_gizmo()) part = gizmo_part_at(*g, float(wx), float(wy));
    if (part == GizmoPart::none) {
        selected = selected_at(wx, wy);
        if (selected.kind != ItemKind::none) part = GizmoPart::centre;
    }
    const Scene& scene = editor_.doc().state.scene;
    const bool camera = selected.kind == ItemKind::camera;
    if (camera && part != GizmoPart::ring) return false;  // a press elsewhere orbits the view
    const CameraBasis view =
        make_camera_basis(nav_.camera(), window_settings_.width, window_settings_.height);
    const std::optional<Vec3> anchor = camera ? view.position + view.forward : item_anchor(scene, selected);
    double px = 0, py = 0;
    if (!anchor || part == GizmoPart::none || !to_render_pixel(wx, wy, px, py)) return false;
    const bool ring = part == GizmoPart::ring;
    ItemDrag d;
    d.item = selected;
    d.part = part;
    d.camera = view;
    d.start = ring ? *item_direction(scene, selected) : *anchor;
    d.press_x = px, d.press_y = py;
    d.add = add;
    project_point(d.camera, *anchor, d.centre_x, d.centre_y);
    // The rest of the selection moves (or turns) with it.
    for (const SceneItem& other : editor_.selection()) {
        const std::optional<Vec3> v = ring ? item_direction(scene, other) : item_anchor(scene, other);
        if (other != selected && v) d.others.push_back({other, *v});
    }
    press_x_ = wx, press_y_ = wy;
    item_drag_ = d;
    return true;
}

// One edit of the drag's items: each one's value at the press through `moved`; one item is a field
// edit, several one change of as many elements.
void Preview::apply_item_drag(const ItemDrag& d, const std::function<Vec3(const Vec3&)>& moved, double now) {
    const bool ring = d.part == GizmoPart::ring;
    auto set = [ring](Scene& s, SceneItem item, const Vec3& v) {
        if (ring) {
            set_item_direction(s, item, v);
        } else {
            set_item_anchor(s, item, v);
        }
    };
    const SceneItem item = d.item;
    const Vec3 v = moved(d.start);
    if (d.others.empty()) {
        apply(editor_.image_drag_edit(edit_of(item, [=](EditState& s) { set(s.scene, item, v); }),
                                      drag_key(item)),
              now);
        return;
    }
    const Scene& scene = editor_.doc().state.scene;
    SceneChange change;
    change.hunks.push_back(edited_element(scene, item, [&](Scene& one, SceneItem i) { set(one, i, v); }));
    for (const auto& [other, start] : d.others) {
        const Vec3 w = moved(start);
        change.hunks.push_back(
            edited_element(scene, other, [&](Scene& one, SceneItem i) { set(one, i, w); }));
    }
    apply(editor_.image_drag_edit(std::move(change), drag_key(item)), now);
}

// The drag's edit for the pointer at a window point: X, Y or Z tapped, an arrow's axis, Shift's
// horizontal plane, else the image's plane. Nothing moves until the pointer leaves the click
// distance.
void Preview::update_item_drag(double wx, double wy, double now) {
    ItemDrag& d = *item_drag_;
    if (!d.moved && std::hypot(wx - press_x_, wy - press_y_) < kClickPixels) return;
    d.moved = true;
    const double scale = viewport_.width > 0 ? double(window_settings_.width) / viewport_.width : 1.0;
    const double px = (wx - viewport_.x) * scale, py = (wy - viewport_.y) * scale;
    const bool shift =
        imgui_.platform->down(GLFW_KEY_LEFT_SHIFT) || imgui_.platform->down(GLFW_KEY_RIGHT_SHIFT);
    DragAxis axis = d.tapped != DragAxis::free ? d.tapped : axis_of(d.part);
    if (d.part == GizmoPart::ring) {
        apply_item_drag(
            d,
            [&](const Vec3& start) {
                return turned_direction(d.camera, start, axis, d.centre_x, d.centre_y, d.press_x, d.press_y,
                                        px, py);
            },
            now);
        return;
    }
    if (axis == DragAxis::free && shift) axis = DragAxis::horizontal;
    const std::optional<Vec3> p = dragged_anchor(d.camera, d.start, axis, d.press_x, d.press_y, px, py);
    if (!p) return;  // the plane is edge-on: the items stay where they were
    // The rest of the selection keeps its offsets from the grabbed item.
    const Vec3 delta = *p - d.start;
    apply_item_drag(
        d, [&](const Vec3& start) { return rounded_anchor(start + delta); }, now);
}

// Ends the drag; a cancelled one puts the items back, which takes its undo step away too. A press
// that never moved is a click: it selects what it hits (with Shift, that leaves the selection).
void Preview::end_item_drag(bool cancel, double now) {
    const ItemDrag d = *item_drag_;
    if (cancel && d.moved) {
        apply_item_drag(
            d, [](const Vec3& start) { return start; }, now);
        editor_.say("drag cancelled");
    }
    editor_.end_image_drag();
    item_drag_.reset();
    drag_button_ = -1;
    if (!cancel && !d.moved) pick_at(press_x_, press_y_, d.add);
}

// During a drag: Escape cancels it, X, Y or Z constrains it to that world axis (the same key again
// frees it). True when the key was the drag's.
bool Preview::on_item_drag_key(const InputEvent& e, double now) {
    const int printed = printed_key(e.key, e.scancode);
    if (printed == GLFW_KEY_ESCAPE) {
        end_item_drag(true, now);
        return true;
    }
    const DragAxis axis = printed == GLFW_KEY_X   ? DragAxis::x
                          : printed == GLFW_KEY_Y ? DragAxis::y
                          : printed == GLFW_KEY_Z ? DragAxis::z
                                                  : DragAxis::free;
    if (axis == DragAxis::free || (e.mods & (GLFW_MOD_CONTROL | GLFW_MOD_SUPER))) return false;
    item_drag_->tapped = item_drag_->tapped == axis ? DragAxis::free : axis;
    update_item_drag(pointer_x_, pointer_y_, now);
    return true;
}

// Ctrl+wheel over the selection: its diameter; with Shift, its height. True when it sized something.
bool Preview::resize_selection(double steps, bool height, double now) {
    const SceneItem item = editor_.selected();
    const bool sized =
        item.kind == ItemKind::sphere || item.kind == ItemKind::cylinder || item.kind == ItemKind::cone;
    if (!sized || !pointer_known_ || selected_at(pointer_x_, pointer_y_) != item) return false;
    apply(editor_.edit(edit_of(item, [=](EditState& s) { resize_item(s.scene, item, steps, height); }),
                       "size." + item_key(item)),
          now);
    return true;
}

void Preview::draw_selection_gizmo() {
    const std::optional<Gizmo> g = selection_gizmo();
    if (!g) return;
    GizmoPart hot = item_drag_ ? item_drag_->part : GizmoPart::none;
    const ImGuiIO& io = ImGui::GetIO();
    if (!item_drag_ && !io.WantCaptureMouse) hot = gizmo_part_at(*g, io.MousePos.x, io.MousePos.y);
    draw_gizmo(*g, hot, editor_.ui().widgets);
}

}  // namespace rt

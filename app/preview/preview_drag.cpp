// The preview's hands on the selection in the image: a press on the selected object or light (or
// on its gizmo) and a drag moves it, the ring turns its direction, Ctrl+wheel sizes it. Every
// change goes to the editor as a panel field's would; one drag is one undo step.
#include <algorithm>
#include <cmath>

#include "preview/imgui_platform.h"
#include "preview/preview.h"
#include "render/pick.h"

namespace rt {

namespace {

// The items a drag moves: objects and lights.
bool movable(SceneItem item) {
    return item.kind != ItemKind::none && item.kind != ItemKind::ambient && item.kind != ItemKind::camera;
}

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

// Whether the selected item is what the image shows at a window point (a light: within its
// marker's radius).
bool Preview::over_selection(double wx, double wy) const {
    double px = 0, py = 0;
    const SceneItem selected = editor_.selected();
    if (!movable(selected) || !to_render_pixel(wx, wy, px, py)) return false;
    return pick(*editor_.doc().lit, nav_.camera(), window_settings_.width, window_settings_.height,
                int(std::floor(px)), int(std::floor(py)), kLightMarkerRadius) == selected;
}

std::optional<Gizmo> Preview::selection_gizmo() const {
    const SceneItem selected = editor_.selected();
    const Scene& scene = editor_.doc().state.scene;
    const std::optional<Vec3> anchor = item_anchor(scene, selected);
    if (!anchor || editor_.layout().ui_hidden || viewport_.width <= 0) return std::nullopt;
    const CameraBasis camera =
        make_camera_basis(nav_.camera(), window_settings_.width, window_settings_.height);
    const ImageOnScreen image{float(viewport_.x), float(viewport_.y),
                              float(viewport_.width) / float(window_settings_.width)};
    return make_gizmo(camera, *anchor, item_direction(scene, selected).has_value(), image,
                      window_.content_scale());
}

// A left press on the selection or its gizmo starts a drag of it (true); anywhere else it is the
// camera's.
bool Preview::begin_item_drag(double wx, double wy) {
    const SceneItem selected = editor_.selected();
    const Scene& scene = editor_.doc().state.scene;
    const std::optional<Vec3> anchor = item_anchor(scene, selected);
    if (!anchor) return false;
    GizmoPart part = GizmoPart::none;
    if (const std::optional<Gizmo> g = selection_gizmo()) part = gizmo_part_at(*g, float(wx), float(wy));
    if (part == GizmoPart::none && over_selection(wx, wy)) part = GizmoPart::centre;
    double px = 0, py = 0;
    if (part == GizmoPart::none || !to_render_pixel(wx, wy, px, py)) return false;
    ItemDrag d;
    d.item = selected;
    d.part = part;
    d.camera = make_camera_basis(nav_.camera(), window_settings_.width, window_settings_.height);
    d.start = part == GizmoPart::ring ? *item_direction(scene, selected) : *anchor;
    d.press_x = px, d.press_y = py;
    project_point(d.camera, *anchor, d.centre_x, d.centre_y);
    item_drag_ = d;
    return true;
}

// The drag's edit for the pointer at a window point: X, Y or Z tapped, an arrow's axis, Shift's
// horizontal plane, else the image's plane.
void Preview::update_item_drag(double wx, double wy, double now) {
    const ItemDrag& d = *item_drag_;
    const double scale = viewport_.width > 0 ? double(window_settings_.width) / viewport_.width : 1.0;
    const double px = (wx - viewport_.x) * scale, py = (wy - viewport_.y) * scale;
    const bool shift =
        imgui_.platform->down(GLFW_KEY_LEFT_SHIFT) || imgui_.platform->down(GLFW_KEY_RIGHT_SHIFT);
    DragAxis axis = d.tapped != DragAxis::free ? d.tapped : axis_of(d.part);
    const SceneItem item = d.item;
    if (d.part == GizmoPart::ring) {
        const Vec3 v =
            turned_direction(d.camera, d.start, axis, d.centre_x, d.centre_y, d.press_x, d.press_y, px, py);
        apply(editor_.image_drag_edit(
                  edit_of(item, [=](EditState& s) { set_item_direction(s.scene, item, v); }), drag_key(item)),
              now);
        return;
    }
    if (axis == DragAxis::free && shift) axis = DragAxis::horizontal;
    const std::optional<Vec3> p = dragged_anchor(d.camera, d.start, axis, d.press_x, d.press_y, px, py);
    if (!p) return;  // the plane is edge-on: the item stays where it was
    apply(editor_.image_drag_edit(edit_of(item, [=](EditState& s) { set_item_anchor(s.scene, item, *p); }),
                                  drag_key(item)),
          now);
}

// Ends the drag; a cancelled one puts the item back, which takes its undo step away too.
void Preview::end_item_drag(bool cancel, double now) {
    const ItemDrag d = *item_drag_;
    if (cancel) {
        const SceneItem item = d.item;
        const Vec3 v = d.start;
        const bool ring = d.part == GizmoPart::ring;
        apply(editor_.image_drag_edit(edit_of(item,
                                              [=](EditState& s) {
                                                  if (ring) {
                                                      set_item_direction(s.scene, item, v);
                                                  } else {
                                                      set_item_anchor(s.scene, item, v);
                                                  }
                                              }),
                                      drag_key(item)),
              now);
        editor_.say("drag cancelled");
    }
    editor_.end_image_drag();
    item_drag_.reset();
    drag_button_ = -1;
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
    if (!sized || !pointer_known_ || !over_selection(pointer_x_, pointer_y_)) return false;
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

#include "preview/gizmo.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "render/pick.h"

namespace rt {

namespace {

constexpr float kArrowPixels = 70.0f;  // an arrow's length on screen at content scale 1
constexpr float kHandlePixels = 7.0f;  // the centre handle's radius
constexpr float kRingPixels = 95.0f;   // the ring's radius: outside the arrows' reach
constexpr float kGrabPixels = 6.0f;    // how near a stroke a press grabs it

float distance_to_segment(float px, float py, float ax, float ay, float bx, float by) {
    const float dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    const float t = len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0f, 1.0f) : 0.0f;
    return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

const ImU32 kAxisColours[3] = {IM_COL32(235, 70, 70, 255), IM_COL32(90, 210, 80, 255),
                               IM_COL32(80, 140, 255, 255)};

}  // namespace

std::optional<Gizmo> make_gizmo(const CameraBasis& camera, const Vec3& anchor, bool turns,
                                const ImageOnScreen& image, float content_scale) {
    double px = 0, py = 0;
    if (!project_point(camera, anchor, px, py)) return std::nullopt;
    Gizmo g;
    g.x = image.x + float(px) * image.scale;
    g.y = image.y + float(py) * image.scale;
    g.handle = kHandlePixels * content_scale;
    g.ring_radius = kRingPixels * content_scale;
    g.width = 2.0f * content_scale;
    g.ring = turns;
    // World units per window pixel at the anchor's depth, so every arrow spans kArrowPixels
    // when it lies in the image plane.
    const double depth = glm::dot(anchor - camera.position, camera.forward);
    const double units = depth * 2.0 * camera.tan_x / (double(camera.width) * image.scale);
    const double length = units * kArrowPixels * content_scale;
    for (int k = 0; k < 3; ++k) {
        Vec3 axis(0.0);
        axis[k] = length;
        double tx = 0, ty = 0;
        if (!project_point(camera, anchor + axis, tx, ty)) continue;
        g.tip[k][0] = image.x + float(tx) * image.scale;
        g.tip[k][1] = image.y + float(ty) * image.scale;
        g.arrow[k] = std::hypot(g.tip[k][0] - g.x, g.tip[k][1] - g.y) > 3.0f * g.handle;
    }
    return g;
}

GizmoPart gizmo_part_at(const Gizmo& g, float x, float y) {
    const float grab = kGrabPixels * g.width / 2.0f;
    if (std::hypot(x - g.x, y - g.y) <= g.handle + grab) return GizmoPart::centre;
    for (int k = 0; k < 3; ++k) {
        if (g.arrow[k] && distance_to_segment(x, y, g.x, g.y, g.tip[k][0], g.tip[k][1]) <= grab)
            return GizmoPart(int(GizmoPart::x) + k);
    }
    if (g.ring && std::abs(std::hypot(x - g.x, y - g.y) - g.ring_radius) <= grab) return GizmoPart::ring;
    return GizmoPart::none;
}

DragAxis axis_of(GizmoPart part) {
    switch (part) {
        case GizmoPart::x:
            return DragAxis::x;
        case GizmoPart::y:
            return DragAxis::y;
        case GizmoPart::z:
            return DragAxis::z;
        default:
            return DragAxis::free;
    }
}

void draw_gizmo(const Gizmo& g, GizmoPart hot, WidgetRects& rects) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const ImU32 outline = IM_COL32(0, 0, 0, 190);
    const float w = g.width;
    const ImVec2 c(g.x, g.y);
    auto note = [&](const char* name, float x, float y) { rects[name] = {x - 2, y - 2, x + 2, y + 2}; };
    if (g.ring) {
        const float width = hot == GizmoPart::ring ? 1.5f * w : w;
        draw->AddCircle(c, g.ring_radius, outline, 64, width + 2.0f * w);
        draw->AddCircle(c, g.ring_radius, IM_COL32(240, 200, 60, hot == GizmoPart::ring ? 255 : 200), 64,
                        width);
        note("gizmo.ring", g.x + g.ring_radius, g.y);
    }
    static constexpr const char* kNames[3] = {"gizmo.x", "gizmo.y", "gizmo.z"};
    for (int k = 0; k < 3; ++k) {
        if (!g.arrow[k]) continue;
        const ImVec2 tip(g.tip[k][0], g.tip[k][1]);
        const float dx = tip.x - c.x, dy = tip.y - c.y, len = std::hypot(dx, dy);
        const float ux = dx / len, uy = dy / len, head = 4.0f * w;
        const ImVec2 base(tip.x - ux * 2.5f * head, tip.y - uy * 2.5f * head);
        const ImVec2 left(base.x - uy * head, base.y + ux * head),
            right(base.x + uy * head, base.y - ux * head);
        const bool on = hot == GizmoPart(int(GizmoPart::x) + k);
        const ImU32 colour = on ? IM_COL32(255, 255, 255, 255) : kAxisColours[k];
        draw->AddLine(c, base, outline, (on ? 1.5f : 1.0f) * w + 2.0f * w);
        draw->AddTriangleFilled(tip, left, right, outline);
        draw->AddLine(c, base, colour, (on ? 1.5f : 1.0f) * w);
        draw->AddTriangleFilled(ImVec2(tip.x - ux * w, tip.y - uy * w),
                                ImVec2(left.x + ux * w * 0.5f, left.y + uy * w * 0.5f),
                                ImVec2(right.x + ux * w * 0.5f, right.y + uy * w * 0.5f), colour);
        // Scripts grab an arrow a little inside its tip, on the shaft.
        note(kNames[k], tip.x - ux * 3.0f * head, tip.y - uy * 3.0f * head);
    }
    if (g.handle <= 0) return;  // the camera's gizmo: the ring alone
    const bool on = hot == GizmoPart::centre;
    draw->AddCircleFilled(c, g.handle + w, outline, 20);
    draw->AddCircleFilled(c, g.handle, on ? IM_COL32(255, 255, 255, 255) : IM_COL32(255, 158, 31, 255), 20);
    note("gizmo.centre", g.x, g.y);
}

}  // namespace rt

#include "ui/inspector.h"

#include <imgui.h>

#include <cstdio>

#include "lighting/lighting_utils.h"

namespace rt {
namespace {

std::string format(const char* f, double a, double b = 0.0, double c = 0.0) {
    char text[160];
    std::snprintf(text, sizeof text, f, a, b, c);
    return text;
}

// " (line N)" of the element, or "".
std::string line_note(const ScenePlaces* places, SceneItem item) {
    const int line = places ? place_of(*places, item).line : 0;
    return line > 0 ? " (line " + std::to_string(line) + ")" : "";
}

}  // namespace

std::vector<std::string> inspection_lines(const PixelInspection& in, const ScenePlaces* places) {
    std::vector<std::string> lines;
    const std::string pixel = "pixel " + std::to_string(in.x) + "," + std::to_string(in.y);
    if (!in.hit) {
        lines.push_back(pixel + ": nothing hit (background)");
        return lines;
    }
    lines.push_back(pixel + ": " + std::string(kind_name(item_kind(in.prim.kind))) + " " +
                    std::to_string(in.prim.index) + line_note(places, item_of(in.prim)) + ", rgb " +
                    std::to_string(to_byte(in.color.r)) + "," + std::to_string(to_byte(in.color.g)) + "," +
                    std::to_string(to_byte(in.color.b)));
    lines.push_back(format("point %.4g, %.4g, %.4g", in.point.x, in.point.y, in.point.z) +
                    format(", distance %.4g", in.distance));
    lines.push_back(format("normal %.3f, %.3f, %.3f", in.normal.x, in.normal.y, in.normal.z));
    for (std::size_t i = 0; i < in.lights.size(); ++i) {
        const LightInspection& l = in.lights[i];
        const std::string name = "light " + std::to_string(i) + line_note(places, {ItemKind::light, i});
        if (!l.reaches) {
            lines.push_back(name + ": not visible (" + (l.brightness > 0.0 ? "behind the surface" : "off") +
                            format(", n.l %.3f)", l.diffuse));
            continue;
        }
        lines.push_back(name + format(": visible, diffuse %.3f, specular %.3f", l.diffuse, l.specular));
        std::string shadow = format("  blocked %.0f of %.0f", l.blocked, l.samples) +
                             format(" (%.3f, ", l.fraction()) + l.set +
                             (l.occluders ? "" : ", nothing can block") + ")";
        lines.push_back(shadow + format(", bias offset %.3g", l.bias_offset));
        if (l.error > 0.0 || in.error > 0.0)
            lines.push_back(
                format("  est. error %.2f levels, %.0f shadow rays", l.error, double(l.shadow_rays)));
        else
            lines.push_back(format("  %.0f shadow rays", double(l.shadow_rays)));
    }
    if (in.error > 0.0) lines.push_back(format("pixel's est. error %.2f levels", in.error));
    return lines;
}

void draw_inspector(InspectorCache& cache, const SceneDocument& doc, const FrameJob& job, int x, int y) {
    if (cache.generation != job.generation || cache.x != x || cache.y != y) {
        cache.inspection = inspect_pixel(job, x, y);
        cache.generation = job.generation, cache.x = x, cache.y = y;
    }
    if (cache.places_revision != doc.revision) {
        // The places of the text a save would write, as the doctor's warnings give them.
        cache.places_revision = doc.revision;
        try {
            cache.places = parse_scene(document_text(doc), doc.path).places;
            cache.places_known = true;
        } catch (const SceneError&) {
            cache.places_known = false;
        }
    }
    ImGui::BeginTooltip();
    for (const std::string& line :
         inspection_lines(cache.inspection, cache.places_known ? &cache.places : nullptr))
        ImGui::TextUnformatted(line.c_str());
    ImGui::EndTooltip();
}

}  // namespace rt

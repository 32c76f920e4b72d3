#include "inspect_json.h"

#include <cmath>
#include <cstdio>

#include "lighting/lighting_utils.h"

namespace rt {
namespace {

// Shortest text that reads back the same double (%.17g), JSON-safe (no inf or nan).
std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

std::string vec(const Vec3& v) {
    // Appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on a literal plus a temporary.
    std::string text = "[";
    for (int k = 0; k < 3; ++k) {
        if (k) text += ',';
        text += number(v[k]);
    }
    return text + "]";
}

}  // namespace

std::string inspection_json(const PixelInspection& in, const ScenePlaces& places) {
    std::string j = "{\"pixel\":[" + std::to_string(in.x) + "," + std::to_string(in.y) +
                    "],\"hit\":" + (in.hit ? "true" : "false");
    if (!in.hit) return j + "}";
    j += ",\"object\":{\"kind\":\"" + std::string(kind_name(item_kind(in.prim.kind))) +
         "\",\"index\":" + std::to_string(in.prim.index) +
         ",\"line\":" + std::to_string(place_of(places, item_of(in.prim)).line) +
         "},\"point\":" + vec(in.point) + ",\"normal\":" + vec(in.normal) +
         ",\"shading_normal\":" + vec(in.shading_normal) + ",\"distance\":" + number(in.distance) +
         ",\"object_color\":" + vec(in.object_color) + ",\"color\":" + vec(in.color) + ",\"rgb\":[" +
         std::to_string(to_byte(in.color.r)) + "," + std::to_string(to_byte(in.color.g)) + "," +
         std::to_string(to_byte(in.color.b)) + "],\"error\":" + number(in.error) + ",\"lights\":[";
    for (std::size_t i = 0; i < in.lights.size(); ++i) {
        const LightInspection& l = in.lights[i];
        const int line = place_of(places, {ItemKind::light, i}).line;
        j += std::string(i ? "," : "") + "{\"light\":" + std::to_string(i) +
             ",\"line\":" + std::to_string(line) + ",\"visible\":" + (l.reaches ? "true" : "false") +
             ",\"diffuse\":" + number(l.diffuse) + ",\"specular\":" + number(l.specular) +
             ",\"brightness\":" + number(l.brightness);
        if (l.reaches) {
            j += ",\"bias_offset\":" + number(l.bias_offset) + ",\"origin\":" + vec(l.origin) +
                 ",\"occluders\":" + (l.occluders ? "true" : "false") +
                 ",\"blocked\":" + number(l.fraction()) +
                 ",\"blocked_samples\":" + std::to_string(l.blocked) +
                 ",\"samples\":" + std::to_string(l.samples) + ",\"set\":\"" + l.set +
                 "\",\"settled\":" + (l.settled ? "true" : "false") + ",\"error\":" + number(l.error) +
                 ",\"shadow_rays\":" + std::to_string(l.shadow_rays);
        }
        j += "}";
    }
    return j + "]}";
}

}  // namespace rt

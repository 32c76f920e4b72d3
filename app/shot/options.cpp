#include "options.h"

#include <charconv>

#include "cli_number.h"

namespace rt {

const char* const kShotUsage =
    "Usage: rt-shot SCENE.rt -o OUT.png [options]\n"
    "Renders the preview window's image, Controls panel included, headless (OSMesa or EGL).\n"
    "\n"
    "  -o, --output FILE        PNG to write (atomically; nothing is left on error)\n"
    "  --width W, --height H    window and render size (default 1280x720)\n"
    "  --ui on|off              draw the Controls panel (default on); with off the panel still\n"
    "                           takes scripted input, it is just not drawn\n"
    "  --converge               wait for the render to converge, then capture (the default)\n"
    "  --frames N               capture after N frames without waiting for convergence\n"
    "  --set NAME=VALUE         a panel setting: samples, radius, bias, ambient, sampler,\n"
    "                           brightness.N (light N from 0); may be repeated\n"
    "  --drag-slider NAME:F     press on slider NAME's left end, drag to fraction F of its width\n"
    "                           and release, through ImGui's mouse input (may be repeated)\n"
    "  --select KIND:INDEX      select a scene item as a click does: sphere, plane, cylinder,\n"
    "                           cone or light with its index from 0, or camera, ambient\n"
    "  --pick X,Y               select what the image pixel X,Y shows (as a click there)\n"
    "  --reload-from FILE       after the first frame, reload the scene as if its file now held\n"
    "                           FILE's text; a file that does not parse shows the error banner\n"
    "  --scene-panel on|off     draw the Scene panel and the light markers (default off)\n"
    "  --threads T              render threads (default: all hardware threads)\n"
    "  --shaders DIR            folder of the presenter's shaders (default: next to the binary,\n"
    "                           then the source tree)\n"
    "  --gl osmesa|egl          the headless GL (default: OSMesa when libOSMesa.so.8 loads, else\n"
    "                           EGL's surfaceless platform)\n"
    "  --scale S                the UI's content scale, 0.5 to 4 (default 1; 2 as on a HiDPI\n"
    "                           display: fonts and sizes doubled)\n"
    "  --stats                  print one JSON line (samples, lut_version, ...) on stdout\n"
    "  -h, --help               show this help\n"
    "\n"
    "Exit status: 0 success, 1 scene error (or the PNG could not be written), 2 usage error.\n";

namespace {

int integer(const std::string& option, const std::string& text, int lo, int hi) {
    if (const auto value = parse_number_in(text, lo, hi)) return *value;
    throw ShotUsageError(option + ": expected an integer in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "], found '" + text + "'");
}

float scale(const std::string& text) {
    float value = 0.0f;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec == std::errc() && ptr == end && value >= 0.5f && value <= 4.0f) return value;
    throw ShotUsageError("--scale: expected a number in [0.5, 4], found '" + text + "'");
}

SliderDrag slider_drag(const std::string& text) {
    const std::size_t colon = text.rfind(':');
    SliderDrag d;
    if (colon != std::string::npos && colon > 0) {
        d.name = text.substr(0, colon);
        const char* begin = text.data() + colon + 1;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(begin, end, d.fraction);
        if (ec == std::errc() && ptr == end && d.fraction >= 0.0f && d.fraction <= 1.0f) return d;
    }
    throw ShotUsageError("--drag-slider: expected NAME:FRACTION with FRACTION in [0, 1], found '" + text +
                         "'");
}

}  // namespace

ShotOptions parse_shot_options(const std::vector<std::string>& args) {
    ShotOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw ShotUsageError(a + ": expected a value, found end of arguments");
            return args[++i];
        };
        if (a == "-h" || a == "--help") {
            o.help = true;
        } else if (a == "-o" || a == "--output") {
            o.output_path = value();
        } else if (a == "--width") {
            o.width = integer(a, value(), 1, 16384);
        } else if (a == "--height") {
            o.height = integer(a, value(), 1, 16384);
        } else if (a == "--threads") {
            o.threads = integer(a, value(), 1, 1024);
        } else if (a == "--ui") {
            const std::string& v = value();
            if (v != "on" && v != "off")
                throw ShotUsageError("--ui: expected 'on' or 'off', found '" + v + "'");
            o.ui = v == "on";
        } else if (a == "--frames") {
            o.frames = integer(a, value(), 1, 100000);
            o.converge = false;
        } else if (a == "--converge") {
            o.converge = true;
            o.frames = 0;
        } else if (a == "--set") {
            o.sets.push_back(value());
        } else if (a == "--drag-slider") {
            o.drags.push_back(slider_drag(value()));
        } else if (a == "--shaders") {
            o.shader_dir = value();
        } else if (a == "--select") {
            o.select = value();
        } else if (a == "--pick") {
            const std::string& v = value();
            const std::size_t comma = v.find(',');
            const auto x =
                comma == std::string::npos ? std::nullopt : parse_number_in(v.substr(0, comma), 0, 16383);
            const auto y =
                comma == std::string::npos ? std::nullopt : parse_number_in(v.substr(comma + 1), 0, 16383);
            if (!x || !y) throw ShotUsageError("--pick: expected X,Y (pixel coordinates), found '" + v + "'");
            o.pick_x = *x;
            o.pick_y = *y;
        } else if (a == "--reload-from") {
            o.reload_from = value();
        } else if (a == "--scene-panel") {
            const std::string& v = value();
            if (v != "on" && v != "off")
                throw ShotUsageError("--scene-panel: expected 'on' or 'off', found '" + v + "'");
            o.scene_panel = v == "on";
        } else if (a == "--gl") {
            const std::string& v = value();
            if (v != "osmesa" && v != "egl")
                throw ShotUsageError("--gl: expected 'osmesa' or 'egl', found '" + v + "'");
            o.gl = v;
        } else if (a == "--scale") {
            o.scale = scale(value());
        } else if (a == "--stats") {
            o.stats = true;
        } else if (a.size() > 1 && a[0] == '-') {
            throw ShotUsageError("unknown option '" + a + "'");
        } else if (o.scene_path.empty()) {
            o.scene_path = a;
        } else {
            throw ShotUsageError("expected one scene file, found a second: '" + a + "'");
        }
    }
    if (o.help) return o;
    if (const std::string e = pixel_count_error(o.width, o.height); !e.empty()) throw ShotUsageError(e);
    if (o.scene_path.empty()) throw ShotUsageError("expected a scene file (SCENE.rt)");
    if (o.output_path.empty()) throw ShotUsageError("expected an output file (-o OUT.png)");
    return o;
}

}  // namespace rt

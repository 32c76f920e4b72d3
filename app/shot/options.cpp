#include "options.h"

#include <charconv>
#include <cstdio>

namespace rt {

namespace {

bool on_off(const std::string& option, const std::string& v) {
    if (v != "on" && v != "off")
        throw cli::UsageError(option + ": expected 'on' or 'off', found '" + v + "'");
    return v == "on";
}

ScriptStep slider_drag(const std::string& text) {
    const std::size_t colon = text.rfind(':');
    ScriptStep d{ScriptStep::Kind::drag_slider};
    if (colon != std::string::npos && colon > 0) {
        d.widget = text.substr(0, colon);
        const char* begin = text.data() + colon + 1;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(begin, end, d.fraction);
        if (ec == std::errc() && ptr == end && d.fraction >= 0.0f && d.fraction <= 1.0f) return d;
    }
    throw cli::UsageError("--drag-slider: expected NAME:FRACTION with FRACTION in [0, 1], found '" + text +
                          "'");
}

ScriptStep typing(const std::string& text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw cli::UsageError("--type: expected WIDGET=TEXT, found '" + text + "'");
    return {ScriptStep::Kind::type, text.substr(0, eq), 0.0f, text.substr(eq + 1)};
}

// --pick X,Y: a pixel of the image.
void pixel_to_pick(const std::string& v, ShotOptions& o) {
    const std::size_t comma = v.find(',');
    const Range pixel{0, 16383, false, false, "a pixel coordinate"};
    if (comma == std::string::npos)
        throw cli::UsageError("--pick: expected X,Y (pixel coordinates), found '" + v + "'");
    try {
        o.pick_x = cli::integer_value("--pick", v.substr(0, comma), pixel);
        o.pick_y = cli::integer_value("--pick", v.substr(comma + 1), pixel);
    } catch (const cli::UsageError&) {
        throw cli::UsageError("--pick: expected X,Y (pixel coordinates), found '" + v + "'");
    }
}

// --inspect X,Y: a pixel column and row from 0.
void pixel_to_inspect(const std::string& v, ShotOptions& o) {
    char end = 0;
    if (std::sscanf(v.c_str(), "%d,%d%c", &o.inspect_x, &o.inspect_y, &end) != 2 || o.inspect_x < 0 ||
        o.inspect_y < 0)
        throw cli::UsageError("--inspect: expected X,Y (pixel column and row from 0), found '" + v + "'");
}

// The options are added in the order --help lists them: the capture (file, size, when), then the
// input (settings, the script, editing), then the drawing and what is printed.

void add_capture_options(cli::Parser& parser, ShotOptions& o) {
    parser.text("output", "FILE",
                "image to write (.png, .bmp, .tga, .jpg, .ppm, or - for PNG on standard "
                "output), atomically: nothing is left on error",
                o.output_path, 'o');
    parser.render_settings(o.window, {&param::width, &param::height, &param::threads, &param::error_target});
    parser.add({"ui", 0, "on|off",
                "show the panels (default on); off is the state Tab gives: the render fills the window",
                [&](const std::string& v) { o.ui = on_off("--ui", v); }});
    parser.add({"converge", 0, "", "wait for the render to converge, then capture (the default)",
                [&](const std::string&) {
                    o.converge = true;
                    o.frames = 0;
                }});
    parser.add({"frames", 0, "N", "capture after N frames without waiting for convergence",
                [&](const std::string& v) {
                    o.frames = cli::integer_value("--frames", v,
                                                  {1, 100000, false, false, "an integer in [1, 100000]"});
                    o.converge = false;
                }});
}

void add_input_options(cli::Parser& parser, ShotOptions& o) {
    parser.assignments(o.sets);
    parser.add(
        {"drag-slider", 0, "NAME:F",
         "press on slider NAME's left end, drag to fraction F of its width and release, through ImGui's "
         "mouse input",
         [&](const std::string& v) { o.script.push_back(slider_drag(v)); }});
    parser.add({"type", 0, "WIDGET=TEXT",
                "Ctrl+click the field WIDGET (a slider, drag field or text field), select all, type TEXT and "
                "press Return",
                [&](const std::string& v) { o.script.push_back(typing(v)); }});
    parser.add({"click", 0, "WIDGET", "click the widget (a button, checkbox, list entry, ...)",
                [&](const std::string& v) {
                    o.script.push_back({ScriptStep::Kind::click, v});
                }});
    parser.text("select", "KIND:INDEX",
                "select a scene item as a click does: sphere, plane, cylinder, cone or light with its index "
                "from 0, or camera, ambient",
                o.select);
    parser.add({"pick", 0, "X,Y", "select what the image pixel X,Y shows (as a click there)",
                [&](const std::string& v) { pixel_to_pick(v, o); }});
    parser.text(
        "reload-from", "FILE",
        "after the first frame, reload the scene as if its file now held FILE's text; a file that does "
        "not parse shows the error banner",
        o.reload_from);
    parser.add({"scene-panel", 0, "on|off", "draw the Scene panel and the light markers (default off)",
                [&](const std::string& v) { o.scene_panel = on_off("--scene-panel", v); }});
    parser.text("save", "FILE",
                "after the scripted input, save the document to FILE as Ctrl+S does (keeping the scene "
                "file's layout)",
                o.save_path);
}

void add_display_options(cli::Parser& parser, ShotOptions& o) {
    parser.text("shaders", "DIR",
                "folder of the presenter's shaders (default: next to the binary, then the install's "
                "share/rtpreview/shaders, then the source tree)",
                o.shader_dir);
    parser.add(
        {"gl", 0, "osmesa|egl",
         "the headless GL (default: OSMesa when libOSMesa.so.8 loads, else EGL's surfaceless platform)",
         [&](const std::string& v) {
             if (v != "osmesa" && v != "egl")
                 throw cli::UsageError("--gl: expected 'osmesa' or 'egl', found '" + v + "'");
             o.gl = v;
         }});
    parser.add({"scale", 0, "S", "the UI's content scale, 0.5 to 4 (default 1; 2 as on a HiDPI display)",
                [&](const std::string& v) {
                    const Range scale{0.5, 4.0, false, false, "a number in [0.5, 4]"};
                    o.scale = float(cli::real_value("--scale", v, scale));
                }});
    parser.add({"view", 0, "NAME",
                "what the viewport shows, as the Render section's view selector: image, normals, blocked.N, "
                "rays, error or difference (with --reference)",
                [&](const std::string& v) { o.view = cli::view_value("--view", v, true); }});
    parser.flag("reference", "render the difference view's reference (4096 samples) before the capture",
                o.reference);
    parser.add({"inspect", 0, "X,Y",
                "show the pixel inspector's tooltip for the image pixel X,Y (the pointer there)",
                [&](const std::string& v) { pixel_to_inspect(v, o); }});
    parser.flag("stats", "print one JSON line (samples, lut_version, viewport, ...) on standard output",
                o.stats);
    parser.flag("widgets", "print the names and rects of the last frame's widgets, one a line", o.widgets);
}

}  // namespace

ShotOptions parse_shot_options(const std::vector<std::string>& args) {
    ShotOptions o;
    cli::Parser parser("rt-shot", "SCENE.rt -o OUT.png [options]",
                       "Renders the preview window's image, panels included, headless. The widgets'\nnames "
                       "for the scripted input: --stats with --widgets lists them.");
    add_capture_options(parser, o);
    add_input_options(parser, o);
    add_display_options(parser, o);
    parser.epilogue(
        "Exit status: 0 success, 1 scene error (or the image could not be written),\n2 usage error.\n");
    const std::vector<std::string> positional = parser.parse(args);
    o.info = parser.info();
    if (!o.info.empty()) return o;
    o.scene_path = cli::scene_argument(positional);
    cli::check_pixel_count(o.window.width, o.window.height);
    cli::check_output_path(o.output_path);
    if (o.stats && o.output_path == "-")
        throw cli::UsageError(
            "--stats: the image goes to standard output (-o -); write it to a file to see the stats");
    return o;
}

}  // namespace rt

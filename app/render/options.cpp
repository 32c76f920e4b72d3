#include "options.h"

#include <cstdio>

namespace rt {
namespace {

RenderOptions::Pixel pixel_argument(const std::string& v) {
    RenderOptions::Pixel p;
    char end = 0;
    if (std::sscanf(v.c_str(), "%d,%d%c", &p.x, &p.y, &end) != 2 || p.x < 0 || p.y < 0)
        throw cli::UsageError("--inspect: expected X,Y (pixel column and row from 0), found '" + v + "'");
    return p;
}

// The options are added in the order --help lists them: the image and how it is rendered, then
// what else is printed or written instead.

void add_image_options(cli::Parser& parser, RenderOptions& o) {
    parser.text("output", "FILE",
                "image to write, in the format of its extension (.png, .bmp, .tga, .jpg, .ppm), or - for "
                "PNG on standard output; written atomically, nothing is left on error",
                o.output_path, 'o');
    parser.render_settings(o.settings, {&param::width, &param::height, &param::samples, &param::radius,
                                        &param::bias, &param::brightness, &param::sampler, &param::adaptive,
                                        &param::error_target, &param::threads});
    parser.assignments(o.sets);
    parser.flag("progressive",
                "render through the preview's pass sequence; the image is byte for byte the one-shot image",
                o.progressive);
    parser.add({"dump-passes", 0, "DIR",
                "implies --progressive; writes the image after every pass as DIR/pass-000.png, ...",
                [&](const std::string& v) {
                    o.dump_passes_dir = v;
                    o.progressive = true;
                }});
    parser.flag("stats", "print one JSON line of timings and ray counts on standard output", o.stats);
}

void add_report_options(cli::Parser& parser, RenderOptions& o) {
    parser.add({"inspect", 0, "X,Y",
                "print why pixel X,Y looks as it does, as one JSON line on standard output: the object hit, "
                "the point, normal and distance, and per light its Phong terms, shadow offset and blocked "
                "samples (may be repeated; -o is then optional)",
                [&](const std::string& v) { o.inspect.push_back(pixel_argument(v)); }});
    parser.add({"view", 0, "NAME",
                "write a view of the render instead of the image: normals, blocked.N (light N's blocked "
                "fraction, white lit), rays (shadow rays per pixel, a heat map) or error (the estimated "
                "error, a heat map; with --error-target)",
                [&](const std::string& v) { o.view = cli::view_value("--view", v, false); }});
    parser.flag("quiet",
                "no progress line (on a terminal, a render that takes over a second shows pass k of n, "
                "percent and time left on standard error)",
                o.quiet);
    parser.flag("check",
                "only load the scene (its bump maps too) and print its warnings, at --width x --height "
                "with the shadow options given; no image, no -o needed",
                o.check);
    parser.flag("no-warnings", "do not print the scene's warnings", o.no_warnings);
    parser.epilogue(
        "Exit status: 0 success (with --check: the scene loads, warnings or not),\n"
        "1 scene error (or the image could not be written), 2 usage error.\n");
}

// What the options given together must agree on, past the scene and the image's size.
void check_outputs(const RenderOptions& o) {
    if (o.check) return;  // writes nothing: -o and --stats change nothing
    for (const RenderOptions::Pixel& p : o.inspect) {
        if (p.x >= o.settings.width || p.y >= o.settings.height)
            throw cli::UsageError("--inspect: pixel " + std::to_string(p.x) + "," + std::to_string(p.y) +
                                  " is outside the " + std::to_string(o.settings.width) + "x" +
                                  std::to_string(o.settings.height) + " image");
    }
    if (!o.inspect.empty() && o.output_path.empty()) return;  // inspection only
    cli::check_output_path(o.output_path);
    if (o.stats && o.output_path == "-")
        throw cli::UsageError(
            "--stats: the image goes to standard output (-o -); write it to a file to see the stats");
}

}  // namespace

RenderOptions parse_render_options(const std::vector<std::string>& args) {
    RenderOptions o;
    cli::Parser parser("rt-render",
                       "SCENE.rt -o OUT.png [options]\n       rt-render SCENE.rt --check [options]",
                       "Renders a .rt scene to an image without a display. Warnings about the scene (a\n"
                       "camera inside an object, a light in a plane, nothing in view, ...) go to\n"
                       "standard error first.");
    add_image_options(parser, o);
    add_report_options(parser, o);
    const std::vector<std::string> positional = parser.parse(args);
    o.info = parser.info();
    if (!o.info.empty()) return o;
    o.scene_path = cli::scene_argument(positional);
    cli::check_pixel_count(o.settings.width, o.settings.height);
    check_outputs(o);
    return o;
}

}  // namespace rt

#include "options.h"

#include <cmath>

#include "cli_number.h"

namespace rt {

const char* const kRenderUsage =
    "Usage: rt-render SCENE.rt -o OUT.png [options]\n"
    "Renders a .rt scene to a PNG without a display.\n"
    "\n"
    "  -o, --output FILE   PNG to write (written atomically; nothing is left on error)\n"
    "  --width W           image width in pixels, 1..16384 (default 1280)\n"
    "  --height H          image height in pixels, 1..16384 (default 720); W x H <= 33554432\n"
    "  --samples N         shadow samples per pixel, 1..4096, shared by the lights (default 16)\n"
    "  --radius R          light disc radius in world units (default 0.6)\n"
    "  --bias B            base shadow bias (default 0.001)\n"
    "  --brightness K      scale every light's brightness by K (default 1)\n"
    "  --sampler NAME      shadow sampler: rotated (default), fibonacci, hammersley, or seed (the "
    "original's)\n"
    "  --threads T         worker threads (default: all hardware threads)\n"
    "  --progressive       render through the preview's pass sequence; the converged image is\n"
    "                      identical to the default one-shot render\n"
    "  --dump-passes DIR   with --progressive (implied): write the image after every pass as\n"
    "                      DIR/pass-000.png, pass-001.png, ... (DIR is created if missing)\n"
    "  --stats             print one JSON line of timings and ray counts on stdout\n"
    "  -h, --help          show this help\n"
    "\n"
    "Exit status: 0 success, 1 scene error (or the PNG could not be written), 2 usage error.\n";

namespace {

template <class T>
T number(const std::string& option, const std::string& text, T lo, T hi, const char* what) {
    if (const auto value = parse_number_in(text, lo, hi)) return *value;
    throw UsageError(option + ": expected " + what + ", found '" + text + "'");
}

}  // namespace

RenderOptions parse_render_options(const std::vector<std::string>& args) {
    RenderOptions o;
    RenderSettings& s = o.settings;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw UsageError(a + ": expected a value, found end of arguments");
            return args[++i];
        };
        if (a == "-h" || a == "--help") {
            o.help = true;
        } else if (a == "-o" || a == "--output") {
            o.output_path = value();
        } else if (a == "--width") {
            s.width = number(a, value(), 1, 16384, "an integer in [1, 16384]");
        } else if (a == "--height") {
            s.height = number(a, value(), 1, 16384, "an integer in [1, 16384]");
        } else if (a == "--samples") {
            s.samples = number(a, value(), 1, 4096, "an integer in [1, 4096]");
        } else if (a == "--radius") {
            s.radius = number(a, value(), 0.0, 1e7, "a number in [0, 10000000]");
        } else if (a == "--bias") {
            s.bias = number(a, value(), 0.0, 1e7, "a number in [0, 10000000]");
        } else if (a == "--brightness") {
            s.brightness = number(a, value(), 0.0, 1000.0, "a number in [0, 1000]");
        } else if (a == "--threads") {
            s.threads = number(a, value(), 1, 1024, "an integer in [1, 1024]");
        } else if (a == "--sampler") {
            const std::string& name = value();
            const auto sampler = sampler_from_name(name);
            if (!sampler)
                throw UsageError(a + ": expected one of " + rt::sampler_names() + ", found '" + name + "'");
            s.sampler = *sampler;
        } else if (a == "--progressive") {
            o.progressive = true;
        } else if (a == "--dump-passes") {
            o.dump_passes_dir = value();
            o.progressive = true;
        } else if (a == "--stats") {
            o.stats = true;
        } else if (a.size() > 1 && a[0] == '-') {
            throw UsageError("unknown option '" + a + "'");
        } else if (o.scene_path.empty()) {
            o.scene_path = a;
        } else {
            throw UsageError("expected one scene file, found a second: '" + a + "'");
        }
    }
    if (o.help) return o;
    if (const std::string e = pixel_count_error(s.width, s.height); !e.empty()) throw UsageError(e);
    if (o.scene_path.empty()) throw UsageError("expected a scene file (SCENE.rt)");
    if (o.output_path.empty()) throw UsageError("expected an output file (-o OUT.png)");
    return o;
}

}  // namespace rt

#include "preview/options.h"

#include <filesystem>

#include "cli_number.h"

namespace rt {

const char* const kPreviewUsage =
    "Usage: rt-preview [SCENE.rt] [options]\n"
    "Opens the scene (default: scenes/default.rt) in a window where the image refines while the\n"
    "Controls panel retunes lighting and shadows. Without a display it runs rt-shot instead.\n"
    "\n"
    "  --width W, --height H            window and render size (default 1280x720)\n"
    "  --set NAME=VALUE                 a panel setting: samples, radius, bias, ambient, sampler,\n"
    "                                   brightness.N (light N from 0); may be repeated\n"
    "  --shaders DIR                    folder of present.vert/present.frag\n"
    "  --screenshot-after-converge OUT  save the window (UI included) once the render converged\n"
    "  --quit-after-converge            exit after that screenshot\n"
    "  -h, --help                       show this help\n"
    "\n"
    "Keys: left drag orbit, right/middle drag pan, wheel dolly, W A S D Q E fly, R reset camera,\n"
    "P save a screenshot (<scene>-YYYYmmdd-HHMMSS.png in the working directory).\n";

namespace {

int integer(const std::string& option, const std::string& text, int lo, int hi) {
    if (const auto value = parse_number_in(text, lo, hi)) return *value;
    throw PreviewUsageError(option + ": expected an integer in [" + std::to_string(lo) + ", " +
                            std::to_string(hi) + "], found '" + text + "'");
}

}  // namespace

PreviewOptions parse_preview_options(const std::vector<std::string>& args) {
    PreviewOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size())
                throw PreviewUsageError(a + ": expected a value, found end of arguments");
            return args[++i];
        };
        if (a == "-h" || a == "--help") {
            o.help = true;
        } else if (a == "--width") {
            o.width = integer(a, value(), 1, 16384);
        } else if (a == "--height") {
            o.height = integer(a, value(), 1, 16384);
        } else if (a == "--set") {
            o.sets.push_back(value());
        } else if (a == "--shaders") {
            o.shader_dir = value();
        } else if (a == "--screenshot-after-converge") {
            o.screenshot_after_converge = value();
        } else if (a == "--quit-after-converge") {
            o.quit_after_converge = true;
        } else if (a.size() > 1 && a[0] == '-') {
            throw PreviewUsageError("unknown option '" + a + "'");
        } else if (o.scene_path.empty()) {
            o.scene_path = a;
        } else {
            throw PreviewUsageError("expected at most one scene file, found a second: '" + a + "'");
        }
    }
    if (const std::string e = pixel_count_error(o.width, o.height); !e.empty()) throw PreviewUsageError(e);
    if (o.scene_path.empty()) o.scene_path = default_scene_path();
    return o;
}

std::string default_scene_path() {
    const std::filesystem::path source = std::filesystem::path(RT_SOURCE_DIR) / "scenes" / "default.rt";
    std::error_code ec;
    return std::filesystem::is_regular_file(source, ec) ? source.string() : "scenes/default.rt";
}

}  // namespace rt

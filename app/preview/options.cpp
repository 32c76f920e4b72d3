#include "preview/options.h"

#include <filesystem>

#include "cli/data_dir.h"

namespace rt {

PreviewOptions parse_preview_options(const std::vector<std::string>& args) {
    PreviewOptions o;
    cli::Parser parser("rt-preview", "[SCENE.rt] [options]",
                       "Opens the scene (default: scenes/default.rt) in a window where the image\n"
                       "refines while the Controls panel retunes lighting and shadows. Without a\n"
                       "display it runs rt-shot instead.");
    parser.render_settings(o.window, {&param::width, &param::height});
    parser.assignments(o.sets);
    parser.text("shaders", "DIR", "folder of present.vert/present.frag", o.shader_dir);
    parser.text("screenshot-after-converge", "OUT", "save the window (UI included) once the render converged",
                o.screenshot_after_converge);
    parser.flag("quit-after-converge", "exit after that screenshot", o.quit_after_converge);
    parser.text(
        "frame-log", "FILE",
        "write a CSV with one row per UI frame: t_ms (when it began, since launch) and frame_ms (the UI "
        "thread's time for it, from its events to the buffer swap)",
        o.frame_log);
    parser.text("widgets", "FILE",
                "after every frame, write the viewport and each widget's name and rect (window pixels) to "
                "FILE, for scripted tests (xdotool)",
                o.widgets);
    parser.epilogue(
        "Keys: left drag orbit, right/middle drag pan, wheel dolly, W A S D fly, E up,\n"
        "Q down, R reset the camera, P save a screenshot (<scene>-YYYYmmdd-HHMMSS.png in\n"
        "the working directory), Tab hide or show the panels; the Keys section of the\n"
        "Controls panel lists the rest.\n");
    const std::vector<std::string> positional = parser.parse(args);
    o.info = parser.info();
    if (!o.info.empty()) return o;
    o.scene_path = cli::scene_argument(positional, /*optional=*/true);
    cli::check_pixel_count(o.window.width, o.window.height);
    if (o.scene_path.empty()) o.scene_path = default_scene_path();
    return o;
}

std::string default_scene_path() {
    if (const std::filesystem::path data = cli::installed_data_dir(); !data.empty())
        return (data / "scenes" / "default.rt").string();
    const std::filesystem::path source = std::filesystem::path(RT_SOURCE_DIR) / "scenes" / "default.rt";
    std::error_code ec;
    return std::filesystem::is_regular_file(source, ec) ? source.string() : "scenes/default.rt";
}

}  // namespace rt

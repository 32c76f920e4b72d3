// rt-preview: the scene in a window (preview/preview.h); without a display, rt-shot's picture of
// it instead.
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>

#include "document/user_state.h"
#include "preview/options.h"
#include "preview/preview.h"
#include "preview/window.h"
#include "scene/parser.h"

extern char** environ;

namespace rt {
namespace {

// Ctrl-C or a kill ends the loop like closing the window, so the state is still saved.
volatile int g_stop = 0;
void request_stop(int) {
    g_stop = 1;
}

// No display: the same picture through rt-shot (next to this binary), UI included. Returns its
// exit status.
int run_headless(const PreviewOptions& o) {
    std::fprintf(stderr, "rt-preview: no display; rendering headless with rt-shot\n");
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::string shot = (ec ? std::filesystem::path("rt-shot") : exe.parent_path() / "rt-shot").string();
    const std::string out =
        !o.screenshot_after_converge.empty()
            ? o.screenshot_after_converge
            : "rt-preview-" + std::filesystem::path(o.scene_path).stem().string() + ".png";
    std::vector<std::string> args = {shot,
                                     o.scene_path,
                                     "-o",
                                     out,
                                     "--converge",
                                     "--width",
                                     std::to_string(o.window.width),
                                     "--height",
                                     std::to_string(o.window.height)};
    for (const std::string& s : o.sets) args.insert(args.end(), {"--set", s});
    if (!o.shader_dir.empty()) args.insert(args.end(), {"--shaders", o.shader_dir});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    std::fflush(nullptr);
    pid_t pid = 0;
    if (const int err = posix_spawn(&pid, shot.c_str(), nullptr, nullptr, argv.data(), environ); err != 0) {
        std::fprintf(stderr, "rt-preview: cannot run %s: %s\n", shot.c_str(), std::strerror(err));
        return 1;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    if (code == 0) std::printf("saved %s\n", out.c_str());
    return code;
}

}  // namespace
}  // namespace rt

int main(int argc, char** argv) {
    return rt::cli::run_with_options(
        "rt-preview", argc, argv, rt::parse_preview_options, [](const rt::PreviewOptions& options) {
            // Render settings: the defaults, then what the last session left, then the command line.
            // The window refines to an error target unless told otherwise (the smoke test's capture,
            // like the picture without a display, shows rt-shot's defaults).
            const std::string state_folder = rt::prepare_state_folder();
            rt::RenderSettings settings;
            if (options.screenshot_after_converge.empty()) settings.error_target = rt::kWindowErrorTarget;
            rt::load_render_settings(rt::state_file(state_folder, "settings.txt"), settings);
            settings.width = options.window.width;
            settings.height = options.window.height;
            // A scene that does not load still opens the window (a file manager shows no stderr): the
            // banner says why, and the file is watched until it loads.
            std::optional<rt::SceneError> load_failure;
            rt::SceneDocument doc;
            try {
                doc = rt::open_document(options.scene_path, settings);
            } catch (const rt::SceneError& e) {
                load_failure = e;
                doc = rt::unloaded_document(options.scene_path, settings);
            }
            if (const std::string error = rt::apply_assignments(doc, settings, options.sets); !error.empty())
                throw rt::cli::UsageError("--set " + error);
            const std::string title =
                "rt-preview - " + std::filesystem::path(options.scene_path).filename().string();
            const std::unique_ptr<rt::Window> window =
                rt::Window::open(settings.width, settings.height, title);
            if (!window) {
                if (load_failure)
                    throw *load_failure;  // no window to show it in: a scene error, as rt-render says it
                return rt::run_headless(options);
            }
            if (load_failure) std::fprintf(stderr, "rt-preview: %s\n", load_failure->what());
            std::signal(SIGINT, rt::request_stop);
            std::signal(SIGTERM, rt::request_stop);
            rt::Preview preview(options, *window, std::move(doc), settings, state_folder);
            if (load_failure) preview.show_load_error(load_failure->what());
            const int status = preview.run(rt::g_stop);
            rt::save_render_settings(rt::state_file(state_folder, "settings.txt"), preview.settings());
            return status;
        });
}

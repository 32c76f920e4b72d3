// The command line of rt-preview (README, "The window").
#pragma once

#include <string>
#include <vector>

#include "cli/options.h"

namespace rt {

struct PreviewOptions {
    std::string scene_path;         // the default scene when none is given
    RenderSettings window;          // its size (rt-render's defaults: one scene gives one image everywhere)
    std::vector<std::string> sets;  // name=value, applied in order
    std::string shader_dir;
    std::string screenshot_after_converge;  // the smoke test's capture of the window
    bool quit_after_converge = false;
    std::string frame_log;  // CSV of the UI frames' times, for the frame-time benchmark
    std::string widgets;    // where each frame's widget rects go, for scripted tests with xdotool
    std::string info;       // --help or --version was given: print this and exit
};

// Throws cli::UsageError.
PreviewOptions parse_preview_options(const std::vector<std::string>& args);

// The window refines every image to this estimated shadow error (levels) unless the settings file
// or the command line says otherwise (rt-render and rt-shot do not refine by default).
constexpr double kWindowErrorTarget = 0.5;

// scenes/default.rt of the installed data (cli/data_dir.h), else of the source tree (RT_SOURCE_DIR)
// when it exists, else relative to the working directory.
std::string default_scene_path();

}  // namespace rt

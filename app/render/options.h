// The command line of rt-render (README, "rt-render").
#pragma once

#include <string>
#include <vector>

#include "cli/options.h"
#include "render/views.h"

namespace rt {

struct RenderOptions {
    std::string scene_path;
    std::string output_path;  // "-": PNG on standard output
    RenderSettings settings;
    std::vector<std::string> sets;  // --set NAME=VALUE, applied once the scene is read
    bool stats = false;
    bool quiet = false;  // no progress line on a terminal
    bool progressive = false;
    bool check = false;           // parse, load the bump maps and print the scene's warnings; no image
    bool no_warnings = false;     // do not print the scene's warnings (core/doctor/diagnose.h) on stderr
    std::string dump_passes_dir;  // non-empty: write pass-000.png, pass-001.png, ... there
    struct Pixel {
        int x = 0, y = 0;
    };
    std::vector<Pixel> inspect;  // --inspect X,Y: print each pixel's inspection as JSON
    ViewChoice view;             // --view NAME: write this view of the render instead of the image
    std::string info;            // --help or --version was given: print this and exit
};

// Throws cli::UsageError.
RenderOptions parse_render_options(const std::vector<std::string>& args);

}  // namespace rt

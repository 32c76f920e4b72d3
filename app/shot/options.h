// The command line of rt-shot (README, "rt-shot").
#pragma once

#include <string>
#include <vector>

#include "cli/options.h"
#include "input_script.h"

namespace rt {

struct ShotOptions {
    std::string scene_path;
    std::string output_path;
    RenderSettings window;  // its size and threads (rt-render's defaults: one scene, one image)
    bool ui = true;
    int frames = 0;  // > 0: capture after this many frames without waiting
    bool converge = true;
    std::vector<std::string> sets;  // name=value, applied in order
    std::string shader_dir;
    std::vector<ScriptStep> script;  // --drag-slider, --type, --click, in order
    // Editing: select an item ("sphere:0", "light:1", "camera") or pick the pixel X,Y; reload the
    // document from another file's text (a file that does not parse shows the error banner);
    // draw the Scene panel and the light markers; save the document after the script.
    std::string select;
    int pick_x = -1, pick_y = -1;
    std::string reload_from;
    bool scene_panel = false;
    std::string save_path;
    std::string gl;      // "osmesa", "egl", or "" for OSMesa when it loads, else EGL
    float scale = 1.0f;  // the UI's content scale (fonts and sizes), as a HiDPI display gives
    bool stats = false;
    bool widgets = false;
    ViewChoice view;                     // --view: what the viewport shows (render/views.h)
    bool reference = false;              // render the difference view's reference before the capture
    int inspect_x = -1, inspect_y = -1;  // --inspect: the pixel inspector's tooltip for this image pixel
    std::string info;                    // --help or --version was given: print this and exit
};

// Throws cli::UsageError.
ShotOptions parse_shot_options(const std::vector<std::string>& args);

}  // namespace rt

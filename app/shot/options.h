// Command line of rt-shot.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace rt {

struct SliderDrag {
    std::string name;       // a --set name: samples, radius, bias, ambient, brightness.N
    float fraction = 0.0f;  // where to release, as a fraction of the slider's width
};

struct ShotOptions {
    std::string scene_path;
    std::string output_path;
    int width = 1280;  // rt-render's defaults, so one scene gives one image everywhere
    int height = 720;
    int threads = 0;  // 0 = all hardware threads
    bool ui = true;
    int frames = 0;  // > 0: capture after this many frames without waiting
    bool converge = true;
    std::vector<std::string> sets;  // name=value, applied in order
    std::string shader_dir;
    std::vector<SliderDrag> drags;
    // Editing: select an item ("sphere:0", "light:1", "camera") or pick the pixel X,Y; reload the
    // document from another file's text (a file that does not parse shows the error banner);
    // draw the Scene panel and the light markers.
    std::string select;
    int pick_x = -1, pick_y = -1;
    std::string reload_from;
    bool scene_panel = false;
    std::string gl;      // "osmesa", "egl", or "" for OSMesa when it loads, else EGL
    float scale = 1.0f;  // the UI's content scale (fonts and sizes), as a HiDPI display gives
    bool stats = false;
    bool help = false;
};

struct ShotUsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

ShotOptions parse_shot_options(const std::vector<std::string>& args);

extern const char* const kShotUsage;

}  // namespace rt

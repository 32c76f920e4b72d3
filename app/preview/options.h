// Command line of rt-preview (DESIGN §4).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace rt {

struct PreviewOptions {
    std::string scene_path;  // empty: the default scene
    int width = 1280;        // rt-render's defaults, so one scene gives one image everywhere
    int height = 720;
    std::vector<std::string> sets;  // name=value, applied in order
    std::string shader_dir;
    std::string screenshot_after_converge;  // the smoke test's capture of the window
    bool quit_after_converge = false;
    bool help = false;
};

struct PreviewUsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

PreviewOptions parse_preview_options(const std::vector<std::string>& args);

// scenes/default.rt of the source tree (RT_SOURCE_DIR) when it exists, else relative to the
// working directory.
std::string default_scene_path();

extern const char* const kPreviewUsage;

}  // namespace rt

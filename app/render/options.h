// Command line of rt-render (DESIGN §4).
#pragma once

#include <string>
#include <vector>

#include "render/render.h"

namespace rt {

struct RenderOptions {
    std::string scene_path;
    std::string output_path;
    RenderSettings settings;
    bool stats = false;
    bool help = false;
    bool progressive = false;
    std::string dump_passes_dir;  // non-empty: write pass-000.png, pass-001.png, ... there
};

// Thrown for a usage error (exit code 2).
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

RenderOptions parse_render_options(const std::vector<std::string>& args);

extern const char* const kRenderUsage;

}  // namespace rt

// The render settings every front end shares (one struct for rt-render, rt-preview, rt-shot and
// rt-bench), and the one way to set a tunable parameter by name: --set, the command-line options
// and the per-user state file all go through set_parameter. Ranges and defaults come from the
// parameter table (scene/parameters.h).
#pragma once

#include <string>
#include <string_view>

#include "lighting/shadow_sampling.h"
#include "scene/parameters.h"
#include "scene/scene.h"

namespace rt {

struct RenderSettings {
    int width = int(param::width.default_value);
    int height = int(param::height.default_value);
    int samples = int(param::samples.default_value);
    double radius = param::radius.default_value;
    double bias = param::bias.default_value;
    double brightness = param::brightness.default_value;  // scales every light of the scene
    Sampler sampler = kDefaultSampler;
    bool adaptive = param::adaptive.default_value != 0.0;     // adaptive penumbra sampling
    double error_target = param::error_target.default_value;  // levels; 0: no refinement after the samples
    int threads = 0;  // size of a new renderer's pool (0: every CPU this process may use)
    bool operator==(const RenderSettings&) const = default;
};

// Sets the tunable parameter `name` from its text: render settings in `settings`, scene fields
// (ambient, brightness.N) in `scene`. Returns "" on success, else "NAME: expected ..., found
// '...'" (numbers as std::from_chars reads them, within the parameter's hard range).
std::string set_parameter(RenderSettings& settings, Scene& scene, std::string_view name,
                          std::string_view value);
// The same for "name=value".
std::string set_parameter(RenderSettings& settings, Scene& scene, std::string_view assignment);

// A render setting's value as set_parameter reads it back ("16", "0.6", "rotated").
std::string parameter_text(const RenderSettings& settings, const Parameter& p);

}  // namespace rt

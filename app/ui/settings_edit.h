// The names of the Controls panel's settings, shared by the UI, rt-shot's --set and rt-preview.
#pragma once

#include "lighting/lit_scene.h"
#include "render/render.h"

#include <string>
#include <string_view>

namespace rt {

// Applies `name=value` as the panel would: samples (1..4096), radius, bias, ambient (0..1),
// sampler (fibonacci|seed), brightness.N (light N counted from 0, 0..1). Returns an empty string
// on success, else a message saying what was expected and what was found.
std::string apply_setting(RenderSettings& settings, const LitScene& scene, std::string_view name,
                          std::string_view value);

// Splits "name=value" and applies it; same return as apply_setting.
std::string apply_setting(RenderSettings& settings, const LitScene& scene, std::string_view assignment);

// The brightness light `i` renders with under `settings` (its own override, else the file's
// value scaled by settings.brightness).
double light_brightness(const RenderSettings& settings, const LitScene& scene, std::size_t i);

// Sets light `i`'s brightness, first turning the file's values into per-light overrides.
void set_light_brightness(RenderSettings& settings, const LitScene& scene, std::size_t i, double value);

}  // namespace rt

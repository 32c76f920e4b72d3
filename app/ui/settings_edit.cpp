#include "ui/settings_edit.h"

#include <charconv>

namespace rt {

namespace {

template <class T>
bool parse_number(std::string_view text, T lo, T hi, T& out) {
    T value{};
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !(value >= lo && value <= hi)) return false;
    out = value;
    return true;
}

std::string expected(std::string_view name, const char* what, std::string_view value) {
    return std::string(name) + ": expected " + what + ", found '" + std::string(value) + "'";
}

}  // namespace

double light_brightness(const RenderSettings& settings, const LitScene& scene, std::size_t i) {
    if (i < settings.light_brightness.size()) return settings.light_brightness[i];
    return i < scene.lights.size() ? scene.lights[i].brightness * settings.brightness : 0.0;
}

void set_light_brightness(RenderSettings& settings, const LitScene& scene, std::size_t i, double value) {
    // Fill every light so the overrides no longer depend on settings.brightness.
    while (settings.light_brightness.size() < scene.lights.size()) {
        settings.light_brightness.push_back(light_brightness(settings, scene, settings.light_brightness.size()));
    }
    if (i < settings.light_brightness.size()) settings.light_brightness[i] = value;
}

std::string apply_setting(RenderSettings& s, const LitScene& scene, std::string_view name, std::string_view value) {
    if (name == "samples") {
        if (!parse_number(value, 1, 4096, s.samples)) return expected(name, "an integer in [1, 4096]", value);
    } else if (name == "radius") {
        if (!parse_number(value, 0.0, 1e7, s.radius)) return expected(name, "a number in [0, 10000000]", value);
    } else if (name == "bias") {
        if (!parse_number(value, 0.0, 1e7, s.bias)) return expected(name, "a number in [0, 10000000]", value);
    } else if (name == "ambient") {
        double ratio = 0.0;
        if (!parse_number(value, 0.0, 1.0, ratio)) return expected(name, "a number in [0, 1]", value);
        s.ambient_ratio = ratio;
    } else if (name == "sampler") {
        const auto sampler = sampler_from_name(value);
        if (!sampler) return expected(name, ("one of " + sampler_names()).c_str(), value);
        s.sampler = *sampler;
    } else if (name.starts_with("brightness.")) {
        const std::string_view index = name.substr(11);
        std::size_t light = 0;
        if (scene.lights.empty() || !parse_number(index, std::size_t(0), scene.lights.size() - 1, light)) {
            return std::string(name) + ": expected a light index in [0, " + std::to_string(scene.lights.size()) +
                   "), found '" + std::string(index) + "'";
        }
        double brightness = 0.0;
        if (!parse_number(value, 0.0, 1.0, brightness)) return expected(name, "a number in [0, 1]", value);
        set_light_brightness(s, scene, light, brightness);
    } else {
        return "expected a setting (samples, radius, bias, ambient, sampler, brightness.N), found '" +
               std::string(name) + "'";
    }
    return {};
}

std::string apply_setting(RenderSettings& settings, const LitScene& scene, std::string_view assignment) {
    const std::size_t eq = assignment.find('=');
    if (eq == std::string_view::npos) {
        return "expected name=value, found '" + std::string(assignment) + "'";
    }
    return apply_setting(settings, scene, assignment.substr(0, eq), assignment.substr(eq + 1));
}

}  // namespace rt

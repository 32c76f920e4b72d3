#include "render/settings.h"

#include <charconv>

namespace rt {
namespace {

template <class T>
bool parse_in(std::string_view text, const Range& range, T& out) {
    T value{};
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !range.contains(double(value))) return false;
    out = value;
    return true;
}

std::string expected(std::string_view name, std::string_view what, std::string_view value) {
    return std::string(name) + ": expected " + std::string(what) + ", found '" + std::string(value) + "'";
}

// The render settings that number parameters name.
template <class T>
struct SettingField {
    const Parameter* parameter;
    T RenderSettings::*member;
};
constexpr SettingField<double> kRealFields[] = {{&param::radius, &RenderSettings::radius},
                                                {&param::bias, &RenderSettings::bias},
                                                {&param::brightness, &RenderSettings::brightness},
                                                {&param::error_target, &RenderSettings::error_target}};
constexpr SettingField<int> kIntegerFields[] = {{&param::samples, &RenderSettings::samples},
                                                {&param::width, &RenderSettings::width},
                                                {&param::height, &RenderSettings::height},
                                                {&param::threads, &RenderSettings::threads}};

// The field of `s` that `p` names in `fields` (null: none); Settings: RenderSettings or const.
template <class T, std::size_t N, class Settings>
auto* field_of(const SettingField<T> (&fields)[N], const Parameter& p, Settings& s) {
    decltype(&(s.*fields[0].member)) field = nullptr;
    for (const SettingField<T>& f : fields)
        if (f.parameter == &p) field = &(s.*f.member);
    return field;
}

}  // namespace

std::string set_parameter(RenderSettings& s, Scene& scene, std::string_view name, std::string_view value) {
    const Parameter* p = find_parameter(name);
    if (!p) {
        std::string names;
        for (const Parameter* t : param::kTunable)
            names += (names.empty() ? "" : ", ") + std::string(t->name);
        return "expected a setting (" + names + "), found '" + std::string(name) + "'";
    }
    if (p == &param::sampler) {
        const auto sampler = sampler_from_name(value);
        if (!sampler) return expected(name, "one of " + sampler_names(), value);
        s.sampler = *sampler;
        return {};
    }
    if (p == &param::adaptive) {
        if (value == "on" || value == "1" || value == "true")
            s.adaptive = true;
        else if (value == "off" || value == "0" || value == "false")
            s.adaptive = false;
        else
            return expected(name, "on or off", value);
        return {};
    }
    if (p == &param::light_brightness) {
        const std::string_view index = name.substr(name.find('.') + 1);
        std::size_t light = 0;
        const Range lights{0, double(scene.lights.size()), false, true};
        if (!parse_in(index, lights, light))
            return std::string(name) + ": expected a light index in [0, " +
                   std::to_string(scene.lights.size()) + "), found '" + std::string(index) + "'";
        double brightness = 0.0;
        if (!parse_in(value, p->hard, brightness)) return expected(name, p->hard.text, value);
        scene.lights[light].brightness = brightness;
        return {};
    }
    if (int* field = field_of(kIntegerFields, *p, s)) {
        if (!parse_in(value, p->hard, *field)) return expected(name, p->hard.text, value);
        return {};
    }
    double* field = p == &param::ambient ? &scene.ambient.ratio : field_of(kRealFields, *p, s);
    if (!field || !parse_in(value, p->hard, *field)) return expected(name, p->hard.text, value);
    return {};
}

std::string set_parameter(RenderSettings& settings, Scene& scene, std::string_view assignment) {
    const std::size_t eq = assignment.find('=');
    if (eq == std::string_view::npos) return "expected name=value, found '" + std::string(assignment) + "'";
    return set_parameter(settings, scene, assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::string parameter_text(const RenderSettings& s, const Parameter& p) {
    if (&p == &param::sampler) return std::string(sampler_name(s.sampler));
    if (&p == &param::adaptive) return s.adaptive ? "on" : "off";
    if (const int* field = field_of(kIntegerFields, p, s)) return std::to_string(*field);
    const double* field = field_of(kRealFields, p, s);
    if (!field) return {};
    char text[64];
    const auto end = std::to_chars(text, text + sizeof text, *field).ptr;  // shortest that reads back
    return std::string(text, end);
}

}  // namespace rt

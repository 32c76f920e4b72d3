#include "cli/parameter_table.h"

#include <cstdio>

#include "lighting/shadow_sampling.h"
#include "scene/parameters.h"

namespace rt::cli {

namespace {

// The shortest decimal that reads back as `v` (0.001, 1e-05, 1280).
std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.15g", v);
    return text;
}

// A table cell's text: a '|' inside it would end the cell.
std::string cell(std::string_view text) {
    std::string out;
    for (const char c : text) {
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}

std::string accepts(const Parameter& p) {
    if (p.type == ParamType::choice) return sampler_names();
    return p.hard.text;
}

std::string slider(const Parameter& p) {
    if (p.slider.low == p.slider.high) return "–";
    return number(p.slider.low) + " .. " + number(p.slider.high) + (p.logarithmic ? " (log)" : "");
}

std::string default_text(const Parameter& p) {
    if (p.kind == ParamKind::scene_field) return "from the file";
    if (p.type == ParamType::choice) return std::string(sampler_name(kDefaultSampler));
    if (p.type == ParamType::flag) return p.default_value != 0.0 ? "on" : "off";
    if (&p == &param::threads) return "the CPUs it may run on";
    return number(p.default_value);
}

std::string where(const Parameter& p) {
    if (p.kind == ParamKind::render_setting)
        return p.option ? "`--" + std::string(p.name) + "`, `--set`" : "`--set`";
    for (const Parameter* t : param::kTunable) {
        if (t == &p) return "scene, `--set`";
    }
    return "scene";
}

}  // namespace

std::string parameter_table_markdown() {
    static const Parameter* const kAll[] = {&param::samples,    &param::radius,   &param::bias,
                                            &param::sampler,    &param::adaptive, &param::error_target,
                                            &param::brightness, &param::width,    &param::height,
                                            &param::threads,    &param::ambient,  &param::light_brightness,
                                            &param::coordinate, &param::size,     &param::fov,
                                            &param::direction,  &param::colour};
    std::string t =
        "| name | set by | accepted | slider | default | meaning |\n"
        "|---|---|---|---|---|---|\n";
    for (const Parameter* p : kAll) {
        t += "| `" + std::string(p->name) + "` | " + where(*p) + " | " + accepts(*p) + " | " + slider(*p) +
             " | " + default_text(*p) + " | " + cell(p->help) + " |\n";
    }
    return t;
}

}  // namespace rt::cli

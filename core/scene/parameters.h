// Every parameter of a scene or a render in one table: its name (for --set, the command-line
// options and the Controls panel), the hard range the parser and the command line enforce, the
// range and scale of its slider, its default and the digits a field shows and a save writes.
// The sliders, --set, the command-line options, the parser's limits and README's option table
// are all made from this table, so they cannot disagree. It lives in the lowest layer so that
// the parser can read it.
#pragma once

#include <span>
#include <string_view>

namespace rt {

// A closed or open interval, with the words error messages use for it.
struct Range {
    double low = 0.0, high = 0.0;
    bool low_open = false, high_open = false;
    const char* text = "";  // "a number in [0, 1]"

    constexpr bool contains(double v) const {
        const bool above = low_open ? v > low : v >= low;
        const bool below = high_open ? v < high : v <= high;
        return above && below;
    }
};

// Where a parameter's value lives: in the scene (a .rt file holds it, Save writes it) or in the
// render settings (the command line and per-user state hold it).
enum class ParamKind : unsigned char { scene_field, render_setting };
enum class ParamType : unsigned char { integer, real, choice, flag };

struct Parameter {
    std::string_view name{};  // "samples"; "brightness.N" stands for brightness.0, brightness.1, ...
    ParamKind kind = ParamKind::render_setting;
    ParamType type = ParamType::real;
    Range hard{};                   // what the parser, --set and the command line accept
    Range slider{};                 // what the panel's slider spans (within hard; empty: no slider)
    double default_value = 0.0;     // render settings only; a scene field's value comes from its file
    bool logarithmic = false;       // the slider moves by ratios (the bias spans decades)
    int digits = 3;                 // decimals a panel field shows; an edit is rounded to them
    bool option = false;            // also a command-line option --NAME (else only --set NAME=VALUE)
    std::string_view value_name{};  // in help texts: --samples N
    std::string_view help{};
};

namespace param {

using K = ParamKind;
using T = ParamType;

// ---- Render settings ------------------------------------------------------------------------------
inline constexpr Parameter samples{.name = "samples",
                                   .type = T::integer,
                                   .hard = {1, 4096, false, false, "an integer in [1, 4096]"},
                                   .slider = {1, 256},
                                   .default_value = 16,
                                   .digits = 0,
                                   .option = true,
                                   .value_name = "N",
                                   .help =
                                       "shadow samples per pixel, shared by the lights: each light "
                                       "gets ceil(N / lights)"};
inline constexpr Parameter radius{.name = "radius",
                                  .hard = {0, 1e7, false, false, "a number in [0, 10000000]"},
                                  .slider = {0, 5},
                                  .default_value = 0.6,
                                  .digits = 2,
                                  .option = true,
                                  .value_name = "R",
                                  .help =
                                      "radius of each light's disc in world units (the original's "
                                      "softness 0.3 x 2)"};
inline constexpr Parameter bias{
    .name = "bias",
    .hard = {0, 1e7, false, false, "a number in [0, 10000000]"},
    .slider = {1e-5, 1e-1},
    .default_value = 0.001,
    .logarithmic = true,
    .digits = 5,
    .option = true,
    .value_name = "B",
    .help =
        "base shadow bias at 30 units from the camera; the offset along the normal is "
        "B (d / 30) (1 + 2 (1 - |n.l|)) at a distance d"};
inline constexpr Parameter brightness{.name = "brightness",
                                      .hard = {0, 1000, false, false, "a number in [0, 1000]"},
                                      .default_value = 1.0,
                                      .option = true,
                                      .value_name = "K",
                                      .help = "multiplies every light's brightness"};
inline constexpr Parameter sampler{.name = "sampler",
                                   .type = T::choice,
                                   .digits = 0,
                                   .option = true,
                                   .value_name = "NAME",
                                   .help = "shadow sampler (docs/lighting.md, The LUT and the samplers)"};
inline constexpr Parameter adaptive{
    .name = "adaptive",
    .type = T::flag,
    .hard = {0, 1, false, false, "on or off"},
    .default_value = 0,
    .digits = 0,
    .option = true,
    .help =
        "adaptive penumbra sampling: a light whose first samples, or its disc's rim, disagree is "
        "counted again with 8 to 1024 samples"};
inline constexpr Parameter error_target{
    .name = "error-target",
    .hard = {0, 255, false, false, "a number in [0, 255]"},
    .slider = {0, 2},
    .default_value = 0,
    .digits = 2,
    .option = true,
    .value_name = "E",
    .help =
        "after the samples, refine until every pixel's estimated shadow error is at most E levels "
        "(8-bit), or 4096 samples per light; 0: off (rt-preview's default is 0.5)"};
inline constexpr Parameter width{.name = "width",
                                 .type = T::integer,
                                 .hard = {1, 16384, false, false, "an integer in [1, 16384]"},
                                 .default_value = 1280,
                                 .digits = 0,
                                 .option = true,
                                 .value_name = "W",
                                 .help = "image width in pixels"};
inline constexpr Parameter height{.name = "height",
                                  .type = T::integer,
                                  .hard = {1, 16384, false, false, "an integer in [1, 16384]"},
                                  .default_value = 720,
                                  .digits = 0,
                                  .option = true,
                                  .value_name = "H",
                                  .help = "image height in pixels"};
inline constexpr Parameter threads{.name = "threads",
                                   .type = T::integer,
                                   .hard = {1, 1024, false, false, "an integer in [1, 1024]"},
                                   .default_value = 0,
                                   .digits = 0,
                                   .option = true,
                                   .value_name = "T",
                                   .help = "worker threads (default: the CPUs this process may run on)"};

// ---- Scene fields that the Controls panel and --set reach ----------------------------------------
inline constexpr Parameter ambient{.name = "ambient",
                                   .kind = K::scene_field,
                                   .hard = {0, 1, false, false, "a number in [0, 1]"},
                                   .slider = {0, 1},
                                   .value_name = "RATIO",
                                   .help = "the ambient ratio (the A line)"};
inline constexpr Parameter light_brightness{
    .name = "brightness.N",
    .kind = K::scene_field,
    .hard = {0, 1, false, false, "a number in [0, 1]"},
    .slider = {0, 1},
    .value_name = "B",
    .help = "the brightness of light N, counted from 0 (the L lines)"};

// ---- The scene format's other fields: the parser's limits and the Scene panel's fields ----------
inline constexpr Parameter coordinate{.name = "coordinate",
                                      .kind = K::scene_field,
                                      .hard = {-1e7, 1e7, false, false, "a number in [-10000000, 10000000]"},
                                      .help = "a position's components"};
inline constexpr Parameter size{.name = "size",
                                .kind = K::scene_field,
                                .hard = {0, 1e7, true, false, "a number > 0 and <= 10000000"},
                                .help = "diameters and heights"};
inline constexpr Parameter fov{.name = "fov",
                               .kind = K::scene_field,
                               .hard = {0, 180, true, true, "a number > 0 and < 180"},
                               .digits = 2,
                               .help = "the camera's horizontal field of view in degrees"};
inline constexpr Parameter direction{.name = "direction",
                                     .kind = K::scene_field,
                                     .hard = {-1, 1, false, false, "a number in [-1, 1]"},
                                     .help = "a direction's components (normalised on load)"};
inline constexpr Parameter colour{.name = "colour",
                                  .kind = K::scene_field,
                                  .type = T::integer,
                                  .hard = {0, 255, false, false, "an integer in [0, 255]"},
                                  .digits = 0,
                                  .help = "a colour component"};

// A direction shorter than this squared length (the original's EPSILON squared) is "zero".
inline constexpr double kMinDirectionLength2 = 1e-8;

// The parameters --set and the command line know, in help order.
inline constexpr const Parameter* kTunable[] = {&samples,          &radius,       &bias,       &sampler,
                                                &adaptive,         &error_target, &brightness, &ambient,
                                                &light_brightness, &width,        &height,     &threads};

}  // namespace param

// The tunable parameter named `name` ("brightness.2" finds brightness.N), or null.
const Parameter* find_parameter(std::string_view name);

// The value rounded to the parameter's digits, as its panel field shows it and a save writes it.
double round_to_digits(const Parameter& p, double value);

}  // namespace rt

#include "scene/parameters.h"

#include <cmath>

namespace rt {

const Parameter* find_parameter(std::string_view name) {
    for (const Parameter* p : param::kTunable) {
        if (p->name == name) return p;
    }
    // brightness.N: a light index follows the dot.
    if (name.starts_with("brightness.") && name.size() > 11) return &param::light_brightness;
    return nullptr;
}

double round_to_digits(const Parameter& p, double value) {
    if (p.type != ParamType::real) return std::round(value);
    const double scale = std::pow(10.0, p.digits);
    // An integer over a power of ten is the double nearest to the decimal the field shows, so a
    // save writes exactly those digits.
    const double rounded = std::round(value * scale) / scale;
    return std::isfinite(rounded) ? rounded : value;
}

}  // namespace rt

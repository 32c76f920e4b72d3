#include "embree_config.h"

#include <stdexcept>

namespace rtbench {

std::string describe(const EmbreeConfig& c) {
    static const char* const kQuality[] = {"low", "medium", "high"};
    if (c.float_shading)
        return std::string("float renderer, ") + (c.robust ? "robust" : "default flags") + ", " +
               kQuality[int(c.quality)] + " build";
    const std::string rays = c.width == 0   ? "streams"
                             : c.width == 1 ? "single rays"
                                            : "packets of " + std::to_string(c.width);
    return std::string(c.robust ? "robust" : "default flags") + ", " + kQuality[int(c.quality)] + " build, " +
           (c.builtin_spheres ? "built-in spheres" : "user spheres") + ", " + rays;
}

EmbreeConfig parse_embree_config(const std::string& words) {
    EmbreeConfig c;
    std::size_t begin = 0;
    while (begin <= words.size()) {
        std::size_t end = words.find(',', begin);
        if (end == std::string::npos) end = words.size();
        const std::string w = words.substr(begin, end - begin);
        begin = end + 1;
        if (w.empty()) continue;
        if (w == "robust")
            c.robust = true;
        else if (w == "low")
            c.quality = EmbreeQuality::low;
        else if (w == "medium")
            c.quality = EmbreeQuality::medium;
        else if (w == "high")
            c.quality = EmbreeQuality::high;
        else if (w == "builtin")
            c.builtin_spheres = true;
        else if (w == "user")
            c.builtin_spheres = false;
        else if (w == "stream")
            c.width = 0;
        else if (w == "float")
            c.float_shading = true;
        else if (w == "1" || w == "4" || w == "8" || w == "16")
            c.width = std::stoi(w);
        else
            throw std::invalid_argument(
                "Embree configuration: expected robust, low, medium, high, builtin, user, 1, 4, 8, 16, "
                "stream or float, "
                "found '" +
                w + "'");
    }
    return c;
}

}  // namespace rtbench

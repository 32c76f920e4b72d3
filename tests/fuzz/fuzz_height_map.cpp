// libFuzzer target for the height-map decoder (PNG through stb_image, XPM by our own parser): any
// input either decodes to a well-formed map or throws std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "texture/height_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const rt::HeightMap map = rt::decode_height_map(bytes, "fuzz.xpm");
        if (map.width <= 0 || map.height <= 0 ||
            map.heights.size() != std::size_t(map.width) * std::size_t(map.height))
            std::abort();
        for (float h : map.heights)
            if (!(h >= 0.0f && h <= 1.0f)) std::abort();
        (void)map.at(-1, -1);
    } catch (const std::runtime_error&) {
    }
    return 0;
}

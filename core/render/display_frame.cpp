#include "render/display_frame.h"

namespace rt {

Image to_image(const DisplayFrame& frame) {
    Image image(frame.width, frame.height);
    for (std::size_t i = 0; i < frame.rgba.size(); ++i) {
        image.rgb[3 * i + 0] = std::uint8_t(frame.rgba[i]);
        image.rgb[3 * i + 1] = std::uint8_t(frame.rgba[i] >> 8);
        image.rgb[3 * i + 2] = std::uint8_t(frame.rgba[i] >> 16);
    }
    return image;
}

}  // namespace rt

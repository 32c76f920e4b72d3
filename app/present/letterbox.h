// Where the image goes in a framebuffer of another shape: scaled to fit, aspect kept, centred.
#pragma once

namespace rt {

// A rectangle in GL window coordinates (origin bottom-left), as glViewport takes it.
struct ViewRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool operator==(const ViewRect&) const = default;
};

// The largest rect of the image's aspect that fits the framebuffer, centred (letterbox or
// pillarbox). Equal sizes give the whole framebuffer, so the draw is 1:1.
ViewRect letterbox(int image_width, int image_height, int fb_width, int fb_height);

}  // namespace rt

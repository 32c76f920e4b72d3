// The GL 3.3 core presenter shared by rt-preview and rt-shot: keeps the CPU image in a texture
// (uploaded only when it changed, and then only the changed regions) and draws it letterboxed,
// with the selection overlay, with the shader programs of shaders/.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"
#include "present/gl_api.h"
#include "present/letterbox.h"
#include "present/selection_overlay.h"
#include "render/display_frame.h"

namespace rt {

class Presenter {
public:
    // Needs a current GL 3.3 core context and its entry points. Loads present.vert, present.frag
    // and selection.frag from `shader_dir` (see find_shader_dir). Throws std::runtime_error with
    // the GL info log on failure.
    Presenter(const GlApi& gl, const std::string& shader_dir);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // Uploads the frame unless the texture already holds this (generation, version): only its
    // changed regions (frame.changed) when the texture has its size. Returns whether it uploaded.
    // An empty frame (nothing displayable yet) is ignored.
    bool upload(const DisplayFrame& frame);

    // Clears the framebuffer to black and draws the image letterboxed into `area` (GL window
    // coordinates, origin bottom-left; the whole framebuffer when omitted), then the selection
    // overlay over the overlay's box only. Sets the GL state it needs, so it may follow ImGui's
    // draw of the previous frame.
    void draw(int fb_width, int fb_height);
    void draw(int fb_width, int fb_height, const ViewRect& area);

    bool has_image() const { return tex_width_ > 0; }

    // The selection overlay: one byte per image pixel (row 0 at the top, 255 = selected), drawn
    // as an outline just outside, and a tint inside while `set_selection_tint(true)` (the pointer
    // is over it), over the image and without re-rendering it. An empty mask, or one of another
    // size than the image, draws no overlay.
    void set_selection_mask(int width, int height, const std::uint8_t* pixels);
    void clear_selection_mask() { overlay_box_ = {}; }
    void set_selection_tint(bool on) { tint_ = on; }

private:
    GlApi gl_;
    unsigned image_program_ = 0;
    unsigned selection_program_ = 0;
    unsigned vao_ = 0;
    unsigned texture_ = 0;
    unsigned overlay_texture_ = 0;
    int overlay_width_ = 0, overlay_height_ = 0;
    ImageRegion overlay_box_;  // empty (0 x 0): no overlay
    bool tint_ = false;
    int tint_location_ = -1;
    int tex_width_ = 0, tex_height_ = 0;
    std::uint64_t generation_ = 0, version_ = 0;
    bool uploaded_ = false;
};

// The framebuffer's pixels, top row first, alpha dropped (glReadPixels is bottom-up).
Image read_framebuffer(const GlApi& gl, int width, int height);

}  // namespace rt

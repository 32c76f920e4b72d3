// The GL 3.3 core presenter shared by rt-preview and rt-shot: keeps the CPU image in a texture
// (uploaded only when it changed) and draws it letterboxed with the shader pair of shaders/.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"
#include "present/letterbox.h"
#include "render/progressive.h"

namespace rt {

class Presenter {
public:
    // Needs a current GL 3.3 core context. Loads present.vert/present.frag from `shader_dir`
    // (see find_shader_dir). Throws std::runtime_error with the GL info log on failure.
    explicit Presenter(const std::string& shader_dir);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // Uploads the frame unless the texture already holds this (generation, version): only its
    // changed regions (frame.changed) when the texture has its size. Returns whether it uploaded.
    // An empty frame (nothing displayable yet) is ignored.
    bool upload(const DisplayFrame& frame);

    // Clears the framebuffer to black and draws the image letterboxed into `area` (GL window
    // coordinates, origin bottom-left; the whole framebuffer when omitted). Sets the GL state it
    // needs, so it may follow ImGui's draw of the previous frame.
    void draw(int fb_width, int fb_height);
    void draw(int fb_width, int fb_height, const ViewRect& area);

    bool has_image() const { return tex_width_ > 0; }

    // The selection overlay: one byte per image pixel (row 0 at the top, 255 = selected), which
    // the shader draws as a tint inside and an outline just outside, over the image and without
    // re-rendering it. An empty mask, or one of another size than the image, draws no overlay.
    void set_selection_mask(int width, int height, const std::uint8_t* pixels);
    void clear_selection_mask() { mask_width_ = mask_height_ = 0; }

private:
    unsigned program_ = 0;
    unsigned vao_ = 0;
    unsigned texture_ = 0;
    unsigned mask_texture_ = 0;
    int mask_width_ = 0, mask_height_ = 0;
    int has_mask_location_ = -1;
    int tex_width_ = 0, tex_height_ = 0;
    std::uint64_t generation_ = 0, version_ = 0;
    bool uploaded_ = false;
};

// The framebuffer's pixels, top row first, alpha dropped (glReadPixels is bottom-up).
Image read_framebuffer(int width, int height);

}  // namespace rt

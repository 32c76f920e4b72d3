#include "present/presenter.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "present/gl_program.h"

namespace rt {

namespace {

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read shader " + path.string());
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The program of present.vert and `fragment` from `dir`, its samplers on texture units 0 and 1.
GLuint load_program(const GlApi& gl, const std::filesystem::path& dir, const char* fragment,
                    const char* image, const char* overlay) {
    const std::filesystem::path vs = dir / "present.vert", fs = dir / fragment;
    const GLuint program = link_program(gl, read_text(vs), vs.string(), read_text(fs), fs.string());
    gl.UseProgram(program);
    gl.Uniform1i(gl.GetUniformLocation(program, image), 0);
    if (overlay) gl.Uniform1i(gl.GetUniformLocation(program, overlay), 1);
    gl.UseProgram(0);
    return program;
}

// The part of `r` inside a width x height image (0 x 0 when none is).
ImageRegion clip(const ImageRegion& r, int width, int height) {
    const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
    const int x1 = std::min(r.x + r.width, width), y1 = std::min(r.y + r.height, height);
    if (x1 <= x0 || y1 <= y0) return {};
    return {x0, y0, x1 - x0, y1 - y0};
}

// NEAREST: at 1:1 each output pixel is exactly one texel (no blur, exact goldens).
GLuint make_texture(const GlApi& gl) {
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

// The framebuffer pixels that show image pixels `r` when the image fills `view`: the smallest
// whole-pixel rect covering them, in GL's bottom-up coordinates.
ViewRect framebuffer_rect(const ImageRegion& r, int image_width, int image_height, const ViewRect& view) {
    const double sx = double(view.width) / image_width, sy = double(view.height) / image_height;
    const int x0 = int(std::floor(r.x * sx)), x1 = int(std::ceil((r.x + r.width) * sx));
    const int top = int(std::floor(r.y * sy)), bottom = int(std::ceil((r.y + r.height) * sy));
    return {view.x + x0, view.y + view.height - bottom, x1 - x0, bottom - top};
}

}  // namespace

Presenter::Presenter(const GlApi& gl, const std::string& shader_dir) : gl_(gl) {
    image_program_ = load_program(gl_, shader_dir, "present.frag", "u_image", nullptr);
    try {
        selection_program_ = load_program(gl_, shader_dir, "selection.frag", "u_image", "u_overlay");
        tint_location_ = gl_.GetUniformLocation(selection_program_, "u_tint");
    } catch (...) {
        gl_.DeleteProgram(image_program_);
        throw;
    }
    gl_.GenVertexArrays(1, &vao_);  // core profile: a draw needs a VAO, even an empty one
    texture_ = make_texture(gl_);
    overlay_texture_ = make_texture(gl_);
}

Presenter::~Presenter() {
    gl_.DeleteTextures(1, &overlay_texture_);
    gl_.DeleteTextures(1, &texture_);
    gl_.DeleteVertexArrays(1, &vao_);
    gl_.DeleteProgram(selection_program_);
    gl_.DeleteProgram(image_program_);
}

bool Presenter::upload(const DisplayFrame& frame) {
    if (frame.width <= 0 || frame.height <= 0 || frame.rgba.empty()) return false;
    if (uploaded_ && frame.generation == generation_ && frame.version == version_) return false;
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, texture_);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    // R in the lowest byte of each uint32 is byte order R,G,B,A on a little-endian machine,
    // which GL_RGBA/GL_UNSIGNED_BYTE takes without conversion (llvmpipe's fastest upload).
    if (frame.width != tex_width_ || frame.height != tex_height_) {
        gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, frame.width, frame.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                       frame.rgba.data());
        tex_width_ = frame.width;
        tex_height_ = frame.height;
    } else if (frame.changed.empty() || generation_ != frame.generation) {
        gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, frame.width, frame.height, GL_RGBA, GL_UNSIGNED_BYTE,
                          frame.rgba.data());
    } else {
        // Only what landed since the last fetch, each region straight from the frame: the row
        // length steps GL over the rest of each row.
        gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, frame.width);
        for (const ImageRegion& changed : frame.changed) {
            const ImageRegion r = clip(changed, frame.width, frame.height);
            if (r.width <= 0 || r.height <= 0) continue;
            gl_.TexSubImage2D(GL_TEXTURE_2D, 0, r.x, r.y, r.width, r.height, GL_RGBA, GL_UNSIGNED_BYTE,
                              &frame.rgba[std::size_t(r.y) * std::size_t(frame.width) + std::size_t(r.x)]);
        }
        gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    }
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    generation_ = frame.generation;
    version_ = frame.version;
    uploaded_ = true;
    return true;
}

void Presenter::set_selection_mask(int width, int height, const std::uint8_t* pixels) {
    const SelectionOverlay overlay = make_selection_overlay(width, height, pixels);
    overlay_box_ = overlay.box;
    if (overlay.empty()) return;
    gl_.ActiveTexture(GL_TEXTURE1);
    gl_.BindTexture(GL_TEXTURE_2D, overlay_texture_);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of one byte per pixel are not 4-aligned
    gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE,
                   overlay.classes.data());
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    gl_.ActiveTexture(GL_TEXTURE0);
    overlay_width_ = width;
    overlay_height_ = height;
}

void Presenter::draw(int fb_width, int fb_height) {
    draw(fb_width, fb_height, ViewRect{0, 0, fb_width, fb_height});
}

void Presenter::draw(int fb_width, int fb_height, const ViewRect& area) {
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_CULL_FACE);
    gl_.Viewport(0, 0, fb_width, fb_height);
    gl_.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
    if (!has_image()) return;
    const ViewRect fit = letterbox(tex_width_, tex_height_, area.width, area.height);
    const ViewRect view{area.x + fit.x, area.y + fit.y, fit.width, fit.height};
    gl_.Viewport(view.x, view.y, view.width, view.height);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, texture_);
    gl_.BindSampler(0, 0);  // a bound sampler object would override the texture's NEAREST
    gl_.BindVertexArray(vao_);
    const bool overlay =
        overlay_box_.width > 0 && overlay_width_ == tex_width_ && overlay_height_ == tex_height_;
    // Outside the overlay's box the overlay shader gives the image's own pixels, so the cheap
    // image pass draws them; over most of the image one overlay pass does it all at less cost.
    const bool overlay_covers_most = overlay && 2 * std::int64_t(overlay_box_.width) * overlay_box_.height >
                                                    std::int64_t(tex_width_) * tex_height_;
    if (!overlay_covers_most) {
        gl_.UseProgram(image_program_);
        gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    if (overlay) {
        const ViewRect s =
            overlay_covers_most ? view : framebuffer_rect(overlay_box_, tex_width_, tex_height_, view);
        gl_.Enable(GL_SCISSOR_TEST);
        gl_.Scissor(s.x, s.y, s.width, s.height);
        gl_.ActiveTexture(GL_TEXTURE1);
        gl_.BindTexture(GL_TEXTURE_2D, overlay_texture_);
        gl_.BindSampler(1, 0);
        gl_.UseProgram(selection_program_);
        gl_.Uniform1i(tint_location_, tint_ ? 1 : 0);
        gl_.DrawArrays(GL_TRIANGLES, 0, 3);
        gl_.BindTexture(GL_TEXTURE_2D, 0);
        gl_.ActiveTexture(GL_TEXTURE0);
        gl_.Disable(GL_SCISSOR_TEST);
    }
    gl_.BindVertexArray(0);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    gl_.UseProgram(0);
    gl_.Viewport(0, 0, fb_width, fb_height);
}

Image read_framebuffer(const GlApi& gl, int width, int height) {
    std::vector<std::uint8_t> rgba(std::size_t(width) * std::size_t(height) * 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* src = &rgba[std::size_t(height - 1 - y) * std::size_t(width) * 4];
        for (int x = 0; x < width; ++x) {
            std::uint8_t* dst = image.pixel(x, y);
            dst[0] = src[4 * x];
            dst[1] = src[4 * x + 1];
            dst[2] = src[4 * x + 2];
        }
    }
    return image;
}

}  // namespace rt

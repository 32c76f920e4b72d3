#include "present/presenter.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "present/gl_api.h"

namespace rt {

namespace {

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read shader " + path.string());
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

GLuint compile(GLenum kind, const std::filesystem::path& path) {
    const std::string source = read_text(path);
    const char* text = source.c_str();
    const GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[2048] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw std::runtime_error("shader " + path.string() + " does not compile:\n" + log);
    }
    return shader;
}

GLuint link(const std::filesystem::path& dir) {
    const GLuint vs = compile(GL_VERTEX_SHADER, dir / "present.vert");
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, dir / "present.frag");
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[2048] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        glDeleteProgram(program);
        throw std::runtime_error("shaders in " + dir.string() + " do not link:\n" + log);
    }
    return program;
}

}  // namespace

Presenter::Presenter(const std::string& shader_dir) {
    program_ = link(shader_dir);
    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "u_image"), 0);
    glUniform1i(glGetUniformLocation(program_, "u_mask"), 1);
    has_mask_location_ = glGetUniformLocation(program_, "u_has_mask");
    glUseProgram(0);
    glGenVertexArrays(1, &vao_);  // core profile: a draw needs a VAO, even an empty one
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    // NEAREST: at 1:1 each output pixel is exactly one image pixel (no blur, exact goldens).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenTextures(1, &mask_texture_);
    glBindTexture(GL_TEXTURE_2D, mask_texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
}

Presenter::~Presenter() {
    glDeleteTextures(1, &mask_texture_);
    glDeleteTextures(1, &texture_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

bool Presenter::upload(const DisplayFrame& frame) {
    if (frame.width <= 0 || frame.height <= 0 || frame.rgba.empty()) return false;
    if (uploaded_ && frame.generation == generation_ && frame.version == version_) return false;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    // R in the lowest byte of each uint32 is byte order R,G,B,A on a little-endian machine,
    // which GL_RGBA/GL_UNSIGNED_BYTE takes without conversion (the fastest upload, STACK.md §6).
    if (frame.width != tex_width_ || frame.height != tex_height_) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, frame.width, frame.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     frame.rgba.data());
        tex_width_ = frame.width;
        tex_height_ = frame.height;
    } else if (frame.changed.empty() || generation_ != frame.generation) {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, frame.width, frame.height, GL_RGBA, GL_UNSIGNED_BYTE,
                        frame.rgba.data());
    } else {
        // Only what landed since the last fetch: a tile's rows within the whole image's.
        glPixelStorei(GL_UNPACK_ROW_LENGTH, frame.width);
        for (const ImageRegion& r : frame.changed) {
            glTexSubImage2D(GL_TEXTURE_2D, 0, r.x, r.y, r.width, r.height, GL_RGBA, GL_UNSIGNED_BYTE,
                            frame.rgba.data() + std::size_t(r.y) * std::size_t(frame.width) + std::size_t(r.x));
        }
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    generation_ = frame.generation;
    version_ = frame.version;
    uploaded_ = true;
    return true;
}

void Presenter::set_selection_mask(int width, int height, const std::uint8_t* pixels) {
    if (width <= 0 || height <= 0 || !pixels) {
        clear_selection_mask();
        return;
    }
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, mask_texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of one byte per pixel are not 4-aligned
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    mask_width_ = width;
    mask_height_ = height;
}

void Presenter::draw(int fb_width, int fb_height) {
    draw(fb_width, fb_height, ViewRect{0, 0, fb_width, fb_height});
}

void Presenter::draw(int fb_width, int fb_height, const ViewRect& area) {
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glViewport(0, 0, fb_width, fb_height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!has_image()) return;
    const ViewRect fit = letterbox(tex_width_, tex_height_, area.width, area.height);
    glViewport(area.x + fit.x, area.y + fit.y, fit.width, fit.height);
    glUseProgram(program_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glBindSampler(0, 0);  // ImGui's backend may leave a sampler bound; ours is the texture's state
    const bool mask = mask_width_ == tex_width_ && mask_height_ == tex_height_;
    glUniform1i(has_mask_location_, mask ? 1 : 0);
    if (mask) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, mask_texture_);
        glBindSampler(1, 0);
        glActiveTexture(GL_TEXTURE0);
    }
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    if (mask) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, 0);
        glActiveTexture(GL_TEXTURE0);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glViewport(0, 0, fb_width, fb_height);
}

Image read_framebuffer(int width, int height) {
    std::vector<std::uint8_t> rgba(std::size_t(width) * std::size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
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

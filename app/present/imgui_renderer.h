// Draws Dear ImGui's output (ImDrawData) with GL 3.3 core through the GL table: the font atlas
// as a texture, one shader pair, vertex and index buffers refilled per frame, a scissor rect per
// draw command. It takes the place of ImGui's OpenGL3 backend, whose build needs a source file
// from Debian's documentation folder and whose own GL loader cannot reach an OSMesa context.
#pragma once

#include "present/gl_api.h"

struct ImDrawData;

namespace rt {

class ImGuiRenderer {
public:
    // Needs the current ImGui context and a current GL 3.3 core context. Uploads the font atlas
    // (build the fonts first, e.g. with setup_ui_style). Throws std::runtime_error when the
    // shaders do not compile.
    explicit ImGuiRenderer(const GlApi& gl);
    ~ImGuiRenderer();
    ImGuiRenderer(const ImGuiRenderer&) = delete;
    ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

    // Uploads the font atlas again: call after the fonts changed (a new content scale).
    void upload_fonts();

    // Draws over the framebuffer (after ImGui::Render()); leaves blending and the scissor test
    // off and nothing bound.
    void render(const ImDrawData* data);

private:
    GlApi gl_;
    unsigned program_ = 0;
    int scale_location_ = -1, offset_location_ = -1;
    unsigned vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
    unsigned font_texture_ = 0;
};

}  // namespace rt

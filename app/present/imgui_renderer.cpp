#include "present/imgui_renderer.h"

#include <imgui.h>

#include <cstddef>
#include <cstdint>

#include "present/gl_program.h"

namespace rt {

namespace {

// Display coordinates (pixels, origin top-left) to clip space by a scale and an offset, the
// vertex colour times the font atlas (white texels for everything but glyphs).
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_scale;
uniform vec2 u_offset;
out vec2 v_uv;
out vec4 v_color;
void main() {
    v_uv = a_uv;
    v_color = a_color;
    gl_Position = vec4(a_position * u_scale + u_offset, 0.0, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_font;
out vec4 frag_color;
void main() {
    frag_color = v_color * texture(u_font, v_uv);
}
)";

ImTextureID texture_id(GLuint texture) {
    return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture));
}

}  // namespace

ImGuiRenderer::ImGuiRenderer(const GlApi& gl) : gl_(gl) {
    program_ = link_program(gl_, kVertexShader, "imgui.vert", kFragmentShader, "imgui.frag");
    scale_location_ = gl_.GetUniformLocation(program_, "u_scale");
    offset_location_ = gl_.GetUniformLocation(program_, "u_offset");
    gl_.UseProgram(program_);
    gl_.Uniform1i(gl_.GetUniformLocation(program_, "u_font"), 0);
    gl_.UseProgram(0);

    // The vertex layout is fixed, so the VAO records it once; each frame refills the buffers.
    gl_.GenVertexArrays(1, &vao_);
    gl_.GenBuffers(1, &vertex_buffer_);
    gl_.GenBuffers(1, &index_buffer_);
    gl_.BindVertexArray(vao_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
    const GLsizei stride = sizeof(ImDrawVert);
    gl_.EnableVertexAttribArray(0);
    gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(ImDrawVert, pos));
    gl_.EnableVertexAttribArray(1);
    gl_.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(ImDrawVert, uv));
    gl_.EnableVertexAttribArray(2);
    gl_.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, (void*)offsetof(ImDrawVert, col));
    gl_.BindVertexArray(0);
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);

    ImGuiIO& io = ImGui::GetIO();
    io.BackendRendererName = "rtpreview-gl33";
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;  // lists over 64k vertices
    upload_fonts();
}

ImGuiRenderer::~ImGuiRenderer() {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->SetTexID(nullptr);
    io.BackendRendererName = nullptr;
    io.BackendFlags &= ~ImGuiBackendFlags_RendererHasVtxOffset;
    gl_.DeleteTextures(1, &font_texture_);
    gl_.DeleteBuffers(1, &index_buffer_);
    gl_.DeleteBuffers(1, &vertex_buffer_);
    gl_.DeleteVertexArrays(1, &vao_);
    gl_.DeleteProgram(program_);
}

void ImGuiRenderer::upload_fonts() {
    ImGuiIO& io = ImGui::GetIO();
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    if (!font_texture_) gl_.GenTextures(1, &font_texture_);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, font_texture_);
    // LINEAR: glyphs are drawn at sub-pixel positions.
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    io.Fonts->SetTexID(texture_id(font_texture_));
}

void ImGuiRenderer::render(const ImDrawData* data) {
    if (!data || data->CmdListsCount == 0) return;
    const ImVec2 pos = data->DisplayPos, size = data->DisplaySize, scale = data->FramebufferScale;
    const int fb_width = int(size.x * scale.x), fb_height = int(size.y * scale.y);
    if (fb_width <= 0 || fb_height <= 0) return;

    // The panels over the image by their alpha; the framebuffer's alpha accumulates coverage.
    gl_.Enable(GL_BLEND);
    gl_.BlendEquation(GL_FUNC_ADD);
    gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl_.Disable(GL_CULL_FACE);
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_STENCIL_TEST);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Viewport(0, 0, fb_width, fb_height);
    gl_.UseProgram(program_);
    // x from [left, right] to [-1, 1]; y from [top, bottom] to [1, -1].
    const float left = pos.x, right = pos.x + size.x, top = pos.y, bottom = pos.y + size.y;
    gl_.Uniform2f(scale_location_, 2.0f / (right - left), 2.0f / (top - bottom));
    gl_.Uniform2f(offset_location_, (right + left) / (left - right), (top + bottom) / (bottom - top));
    gl_.BindVertexArray(vao_);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindSampler(0, 0);

    const GLenum index_type = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
    for (int n = 0; n < data->CmdListsCount; ++n) {
        const ImDrawList* list = data->CmdLists[n];
        gl_.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
        gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(list->VtxBuffer.Size) * GLsizeiptr(sizeof(ImDrawVert)),
                       list->VtxBuffer.Data, GL_STREAM_DRAW);
        gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                       GLsizeiptr(list->IdxBuffer.Size) * GLsizeiptr(sizeof(ImDrawIdx)), list->IdxBuffer.Data,
                       GL_STREAM_DRAW);
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback) {  // the reset marker needs nothing: the state above holds all frame
                if (cmd.UserCallback != ImDrawCallback_ResetRenderState) cmd.UserCallback(list, &cmd);
                continue;
            }
            // The clip rect in framebuffer pixels; GL's scissor counts rows from the bottom.
            const float x0 = (cmd.ClipRect.x - pos.x) * scale.x, y0 = (cmd.ClipRect.y - pos.y) * scale.y;
            const float x1 = (cmd.ClipRect.z - pos.x) * scale.x, y1 = (cmd.ClipRect.w - pos.y) * scale.y;
            if (x1 <= x0 || y1 <= y0) continue;
            gl_.Scissor(int(x0), int(fb_height - y1), int(x1 - x0), int(y1 - y0));
            gl_.BindTexture(GL_TEXTURE_2D, GLuint(reinterpret_cast<std::intptr_t>(cmd.GetTexID())));
            gl_.DrawElementsBaseVertex(GL_TRIANGLES, GLsizei(cmd.ElemCount), index_type,
                                       (void*)(cmd.IdxOffset * sizeof(ImDrawIdx)), GLint(cmd.VtxOffset));
        }
    }
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Disable(GL_BLEND);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    gl_.BindVertexArray(0);
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl_.UseProgram(0);
}

}  // namespace rt

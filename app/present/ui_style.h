// The look rt-preview and rt-shot share: ImGui's dark style and a TrueType font, both at a
// content scale (1 on a normal display, 2 on one with twice the pixel density).
#pragma once

namespace rt {

// The UI font (Debian package fonts-dejavu-core) and its size in pixels at content scale 1.
constexpr const char* kUiFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kUiFontPixels = 13.0f;

// Resets the current ImGui context's style to the dark one scaled by `content_scale` and
// rebuilds its fonts: kUiFontPath at kUiFontPixels x content_scale, or ImGui's built-in bitmap
// font at that size, with a warning on stderr, when the file cannot be loaded. Call before the
// ImGui renderer is made, or follow it with ImGuiRenderer::upload_fonts().
void setup_ui_style(float content_scale);

}  // namespace rt

#include "present/ui_style.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace rt {

namespace {

// The font file's bytes when they start like a TrueType or OpenType font, else empty. ImGui
// 1.86 aborts (an assertion) on a file it cannot open or does not recognise, so we check first.
std::vector<char> read_font(const char* path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> data(std::istreambuf_iterator<char>(in), {});
    static const char* const kSignatures[] = {"\x00\x01\x00\x00", "true", "OTTO"};
    for (const char* signature : kSignatures) {
        if (data.size() > 12 && std::memcmp(data.data(), signature, 4) == 0) return data;
    }
    return {};
}

}  // namespace

void setup_ui_style(float content_scale) {
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();  // ScaleAllSizes multiplies: start again from the unscaled sizes
    ImGui::StyleColorsDark(&style);
    style.ScaleAllSizes(content_scale);

    ImFontAtlas& fonts = *ImGui::GetIO().Fonts;
    fonts.Clear();
    // Whole pixels: a fractional size blurs every glyph's baseline.
    const float pixels = std::round(kUiFontPixels * content_scale);
    if (const std::vector<char> data = read_font(kUiFontPath); !data.empty()) {
        // The atlas frees the copy with ImGui's allocator.
        void* owned = ImGui::MemAlloc(data.size());
        std::memcpy(owned, data.data(), data.size());
        fonts.AddFontFromMemoryTTF(owned, int(data.size()), pixels);
        return;
    }
    std::fprintf(stderr,
                 "warning: cannot load the UI font %s (package fonts-dejavu-core); using ImGui's built-in "
                 "font\n",
                 kUiFontPath);
    ImFontConfig config;
    config.SizePixels = pixels;
    fonts.AddFontDefault(&config);
}

}  // namespace rt

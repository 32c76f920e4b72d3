// rt-shot: the preview window's image, Controls panel included, rendered headless (OSMesa or
// EGL) and written as a PNG. Deterministic: a fixed 1/60 s frame clock, no wall-clock text,
// no imgui.ini, fixed panel layout, and by default the capture waits for convergence.
#include <imgui.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "headless_context.h"
#include "lighting/lit_scene.h"
#include "mouse_script.h"
#include "options.h"
#include "present/imgui_renderer.h"
#include "present/presenter.h"
#include "present/shader_dir.h"
#include "present/ui_style.h"
#include "render/progressive.h"
#include "scene/parser.h"
#include "ui/controls.h"
#include "ui/scene_edit.h"
#include "ui/scene_file.h"
#include "ui/scene_panel.h"
#include "ui/settings_edit.h"

namespace {

constexpr float kFrameSeconds = 1.0f / 60.0f;

// Owns the ImGui context and its renderer for the lifetime of a run.
struct ImGuiSession {
    ImGuiSession(const rt::GlApi& gl, int width, int height, float scale) {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;  // a saved layout would be read back on the next run
        io.LogFilename = nullptr;
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.ConfigInputTextCursorBlink = false;  // the caret would differ from frame to frame
        rt::setup_ui_style(scale);
        try {
            renderer = std::make_unique<rt::ImGuiRenderer>(gl);
        } catch (...) {
            ImGui::DestroyContext();
            throw;
        }
    }
    ~ImGuiSession() {
        renderer.reset();
        ImGui::DestroyContext();
    }
    std::unique_ptr<rt::ImGuiRenderer> renderer;
};

void print_stats(const rt::ShotOptions& o, const rt::UiState& ui, const rt::RenderProgress& p, int threads,
                 int frames, const rt::LitScene& scene, const std::string& selected, long mask_pixels,
                 const char* gl) {
    const rt::RenderSettings& s = ui.settings;
    std::string brightness;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        char v[32];
        std::snprintf(v, sizeof v, "%s%g", i ? "," : "", rt::light_brightness(s, scene, i));
        brightness += v;
    }
    std::printf(
        "{\"samples\":%d,\"lut_version\":%llu,\"generation\":%llu,\"radius\":%g,\"bias\":%g,\"ambient\":%g,"
        "\"sampler\":\"%s\",\"brightness\":[%s],\"width\":%d,\"height\":%d,\"threads\":%d,\"frames\":%d,"
        "\"passes\":%d,\"converged\":%s,\"primary_rays\":%llu,\"shadow_rays\":%llu,\"ui\":%s,"
        "\"selected\":\"%s\",\"selection_pixels\":%ld,\"gl\":\"%s\",\"scale\":%g}\n",
        s.samples, static_cast<unsigned long long>(p.lut_version),
        static_cast<unsigned long long>(p.generation), s.radius, s.bias,
        s.ambient_ratio.value_or(scene.ambient_ratio), std::string(rt::sampler_name(s.sampler)).c_str(),
        brightness.c_str(), s.width, s.height, threads, frames, p.passes_done, p.converged ? "true" : "false",
        static_cast<unsigned long long>(p.primary_rays), static_cast<unsigned long long>(p.shadow_rays),
        o.ui ? "true" : "false", selected.c_str(), mask_pixels, gl, double(o.scale));
}

void run(const rt::ShotOptions& o, rt::SceneDocument& doc) {
    const int w = o.width, h = o.height;
    const std::unique_ptr<rt::HeadlessContext> context = rt::open_headless_context(o.gl, w, h);
    const rt::GlApi& gl = context->gl();
    ImGuiSession imgui(gl, w, h, o.scale);
    rt::Presenter presenter(gl, rt::find_shader_dir(o.shader_dir));
    rt::ProgressiveRenderer renderer(doc.state.settings.threads);

    rt::UiState ui;
    ui.settings = doc.state.settings;
    ui.deterministic = true;
    ui.frame_ms.assign(rt::kFrameHistory,
                       kFrameSeconds * 1000.0f);  // the fixed clock, whatever the frame count
    rt::PanelInfo info;
    info.threads = renderer.threads();
    info.x *= o.scale;  // the panel's place and width follow the content scale as its contents do
    info.y *= o.scale;
    info.width *= o.scale;
    rt::Camera camera = doc.state.scene.camera;
    renderer.restart(doc.lit, camera, ui.settings);

    rt::ScenePanelState panel;
    panel.selected = rt::parse_item(o.select);
    if (!o.select.empty() && !rt::item_exists(doc.state.scene, panel.selected))
        throw rt::ShotUsageError("--select: expected KIND:INDEX naming an item of the scene, found '" +
                                 o.select + "'");
    if (o.pick_x >= 0) {
        if (o.pick_x >= w || o.pick_y >= h)
            throw rt::ShotUsageError("--pick: the pixel is outside the " + std::to_string(w) + "x" +
                                     std::to_string(h) + " image");
        panel.selected = rt::pick(*doc.lit, camera, w, h, o.pick_x, o.pick_y, rt::kLightMarkerRadius);
    }
    std::string reload_error;
    rt::MaskCache mask;

    rt::DisplayFrame frame;
    int frames = 0;
    // One frame as the window draws it. The panel runs even with --ui off (its input still
    // drives the settings); only its drawing is skipped.
    auto draw_frame = [&](const rt::MouseFrame& mouse) {
        ImGuiIO& io = ImGui::GetIO();
        io.DeltaTime = kFrameSeconds;
        io.MousePos = ImVec2(mouse.x, mouse.y);
        io.MouseDown[0] = mouse.down;
        renderer.fetch_display(frame);
        presenter.upload(frame);
        if (rt::update_mask(mask, doc.lit, panel.selected, camera, w, h))
            presenter.set_selection_mask(mask.mask.width, mask.mask.height,
                                         mask.mask.empty() ? nullptr : mask.mask.pixels.data());
        ImGui::NewFrame();
        if (rt::draw_controls(ui, renderer.progress(), *doc.lit, info))
            renderer.restart(doc.lit, camera, ui.settings);
        if (o.scene_panel) {
            const rt::ScenePanelResult edit = rt::draw_scene_panel(panel, doc, camera, 300.0f * o.scale);
            if (edit.edited && rt::apply_edit(doc, edit.next, edit.key).empty()) {
                adopt_lighting(ui.settings, doc.state.settings);
                renderer.restart(doc.lit, camera, ui.settings);
            }
            rt::draw_light_markers(doc, camera, rt::ImagePlacement{0, 0, 1, w, h}, panel.selected);
        }
        rt::draw_error_banner(reload_error);
        ImGui::Render();
        presenter.draw(w, h);
        if (o.ui) imgui.renderer->render(ImGui::GetDrawData());
        rt::push_frame_time(ui, kFrameSeconds * 1000.0f);
        ++frames;
    };

    const rt::MouseFrame parked;
    draw_frame(parked);  // lays out the panel, so the script knows where the sliders are
    if (!o.reload_from.empty()) {
        // As the preview's watcher does when the file changed: a good file replaces the scene
        // (and the camera, if its line changed); a bad one keeps the scene and shows the error.
        const rt::ReloadResult r = rt::reload_document_text(doc, rt::read_text_file(o.reload_from));
        reload_error = r.error;
        if (r.camera_changed) camera = doc.state.scene.camera;
        if (r.changed) renderer.restart(doc.lit, camera, ui.settings);
    }
    rt::DragScript script(o.drags);
    while (!script.done()) draw_frame(script.next(ui.slider_rects));
    if (o.converge) {
        renderer.wait_until_converged();
        // Two frames after convergence: the converged image is fetched, and the panel shows the
        // final stats (a window's first frame can lack what the next one shows).
        draw_frame(parked);
        draw_frame(parked);
    } else {
        while (frames < o.frames) draw_frame(parked);
    }
    gl.Finish();
    const rt::Image image = rt::read_framebuffer(gl, w, h);
    rt::write_png_atomic(o.output_path, image);
    long mask_pixels = 0;
    for (const std::uint8_t m : mask.mask.pixels) mask_pixels += m != 0;
    if (o.stats)
        print_stats(o, ui, renderer.progress(), renderer.threads(), frames, *doc.lit,
                    panel.selected.kind == rt::ItemKind::none ? "" : rt::item_label(panel.selected),
                    mask_pixels, context->provider());
    if (!reload_error.empty()) std::fprintf(stderr, "%s\n", reload_error.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a test reading our stdout sees each line at once
    rt::ShotOptions options;
    try {
        options = rt::parse_shot_options(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const rt::ShotUsageError& e) {
        std::cerr << "rt-shot: " << e.what() << "\nTry 'rt-shot --help'.\n";
        return 2;
    }
    if (options.help) {
        std::cout << rt::kShotUsage;
        return 0;
    }
    try {
        rt::RenderSettings settings;
        settings.width = options.width;
        settings.height = options.height;
        settings.threads = options.threads;
        rt::SceneDocument doc = rt::open_document(options.scene_path, settings);
        for (const std::string& set : options.sets) {
            if (const std::string error = rt::apply_setting(settings, *doc.lit, set); !error.empty()) {
                std::cerr << "rt-shot: --set " << error << "\nTry 'rt-shot --help'.\n";
                return 2;
            }
        }
        doc.state.settings = settings;  // the starting point, not an edit
        run(options, doc);
    } catch (const rt::ShotUsageError& e) {
        std::cerr << "rt-shot: " << e.what() << "\nTry 'rt-shot --help'.\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "Error\n" << e.what() << "\n";
        return 1;
    }
    return 0;
}

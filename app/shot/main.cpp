// rt-shot: the preview window's image, Controls panel included, rendered headless through
// OSMesa and written as a PNG. Deterministic: a fixed 1/60 s frame clock, no wall-clock text,
// no imgui.ini, fixed panel layout, and by default the capture waits for convergence.
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "lighting/lit_scene.h"
#include "mouse_script.h"
#include "options.h"
#include "osmesa_context.h"
#include "present/gl_api.h"
#include "present/presenter.h"
#include "present/shader_dir.h"
#include "render/progressive.h"
#include "scene/parser.h"
#include "document/document.h"
#include "document/scene_file.h"
#include "ui/controls.h"
#include "ui/scene_panel.h"

namespace {

constexpr float kFrameSeconds = 1.0f / 60.0f;

// Owns the ImGui context and its OpenGL3 backend for the lifetime of a run.
struct ImGuiSession {
    ImGuiSession(int width, int height) {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;  // never read or write imgui.ini (STACK.md §5)
        io.LogFilename = nullptr;
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.ConfigInputTextCursorBlink = false;
        ImGui::StyleColorsDark();
        if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
            ImGui::DestroyContext();
            throw std::runtime_error("ImGui's OpenGL3 backend failed to initialise");
        }
    }
    ~ImGuiSession() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui::DestroyContext();
    }
};

void print_stats(const rt::ShotOptions& o, const rt::SceneDocument& doc, const rt::RenderSettings& s,
                 const rt::RenderProgress& p, int threads, int frames, const std::string& selected,
                 long mask_pixels) {
    const rt::Scene& scene = doc.state.scene;
    std::string brightness;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        char v[32];
        std::snprintf(v, sizeof v, "%s%g", i ? "," : "", scene.lights[i].brightness * s.brightness);
        brightness += v;
    }
    std::printf(
        "{\"samples\":%d,\"lut_version\":%llu,\"generation\":%llu,\"radius\":%g,\"bias\":%g,\"ambient\":%g,"
        "\"sampler\":\"%s\",\"brightness\":[%s],\"width\":%d,\"height\":%d,\"threads\":%d,\"frames\":%d,"
        "\"passes\":%d,\"converged\":%s,\"primary_rays\":%llu,\"shadow_rays\":%llu,\"ui\":%s,"
        "\"selected\":\"%s\",\"selection_pixels\":%ld}\n",
        s.samples, static_cast<unsigned long long>(p.lut_version),
        static_cast<unsigned long long>(p.generation), s.radius, s.bias,
        scene.ambient.ratio, std::string(rt::sampler_name(s.sampler)).c_str(),
        brightness.c_str(), s.width, s.height, threads, frames, p.passes_done, p.converged ? "true" : "false",
        static_cast<unsigned long long>(p.primary_rays), static_cast<unsigned long long>(p.shadow_rays),
        o.ui ? "true" : "false", selected.c_str(), mask_pixels);
}

void run(const rt::ShotOptions& o, rt::SceneDocument& doc, const rt::RenderSettings& window) {
    const int w = window.width, h = window.height;
    rt::OsmesaContext gl(w, h);
    ImGuiSession imgui(w, h);
    rt::Presenter presenter(rt::find_shader_dir(o.shader_dir));
    rt::ProgressiveRenderer renderer(window.threads);

    rt::UiState ui;
    ui.deterministic = true;
    ui.frame_ms.assign(rt::kFrameHistory,
                       kFrameSeconds * 1000.0f);  // the fixed clock, whatever the frame count
    rt::PanelInfo info;
    info.threads = renderer.threads();
    info.width = w;
    info.height = h;
    rt::Camera camera = doc.state.scene.camera;
    auto restart = [&] { renderer.restart(doc.lit, camera, rt::render_settings(doc, window)); };
    restart();

    rt::ScenePanelState panel;
    panel.selected = rt::parse_item(o.select);
    if (!o.select.empty() && !rt::item_exists(doc.state.scene, panel.selected))
        throw rt::cli::UsageError("--select: expected KIND:INDEX naming an item of the scene, found '" +
                                 o.select + "'");
    if (o.pick_x >= 0) {
        if (o.pick_x >= w || o.pick_y >= h)
            throw rt::cli::UsageError("--pick: the pixel is outside the " + std::to_string(w) + "x" +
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
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        const rt::ControlsEdit controls = rt::draw_controls(ui, doc, renderer.progress(), info);
        if (controls.edited && rt::apply_edit(doc, controls.next, controls.key).empty()) restart();
        if (o.scene_panel) {
            const rt::ScenePanelResult edit = rt::draw_scene_panel(panel, doc, camera);
            if (edit.edited && rt::apply_edit(doc, edit.next, edit.key).empty()) restart();
            rt::draw_light_markers(doc, camera, rt::ImagePlacement{0, 0, 1, w, h}, panel.selected);
        }
        rt::draw_error_banner(reload_error);
        ImGui::Render();
        presenter.draw(w, h);
        if (o.ui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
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
        if (r.changed) restart();
    }
    rt::DragScript script(o.drags);
    while (!script.done()) draw_frame(script.next(ui.slider_rects));
    if (o.converge) {
        renderer.wait_until_converged();
        // Two frames after convergence: the converged image is fetched, and the panel shows the
        // final stats (STACK.md §5: never capture a window's first frame).
        draw_frame(parked);
        draw_frame(parked);
    } else {
        while (frames < o.frames) draw_frame(parked);
    }
    glFinish();
    const rt::Image image = rt::read_framebuffer(w, h);
    rt::write_image(o.output_path, image);
    long mask_pixels = 0;
    for (const std::uint8_t m : mask.mask.pixels) mask_pixels += m != 0;
    if (o.stats)
        print_stats(o, doc, rt::render_settings(doc, window), renderer.progress(), renderer.threads(), frames,
                    panel.selected.kind == rt::ItemKind::none ? "" : rt::item_label(panel.selected),
                    mask_pixels);
    if (!reload_error.empty()) std::fprintf(stderr, "%s\n", reload_error.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a test reading our stdout sees each line at once
    return rt::cli::run_program("rt-shot", [&] {
        const rt::ShotOptions options = rt::parse_shot_options(std::vector<std::string>(argv + 1, argv + argc));
        if (options.help || options.version) {
            std::cout << (options.help ? options.help_text : options.version_text);
            return 0;
        }
        rt::RenderSettings window = options.window;
        rt::SceneDocument doc = rt::open_document(options.scene_path, window);
        if (const std::string error = rt::apply_assignments(doc, window, options.sets); !error.empty())
            throw rt::cli::UsageError("--set " + error);
        run(options, doc, window);
        return 0;
    });
}

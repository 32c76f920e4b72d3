// rt-shot: the preview window's image, Controls panel included, rendered headless through
// OSMesa and written as a PNG. Deterministic: a fixed 1/60 s frame clock, no wall-clock text,
// no imgui.ini, fixed panel layout, and by default the capture waits for convergence.
#include "lighting/lit_scene.h"
#include "mouse_script.h"
#include "options.h"
#include "osmesa_context.h"
#include "present/gl_api.h"
#include "present/presenter.h"
#include "present/shader_dir.h"
#include "render/progressive.h"
#include "scene/parser.h"
#include "ui/controls.h"
#include "ui/settings_edit.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <iostream>
#include <memory>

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

void print_stats(const rt::ShotOptions& o, const rt::UiState& ui, const rt::RenderProgress& p, int threads,
                 int frames, const rt::LitScene& scene) {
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
        "\"passes\":%d,\"converged\":%s,\"primary_rays\":%llu,\"shadow_rays\":%llu,\"ui\":%s}\n",
        s.samples, static_cast<unsigned long long>(p.lut_version), static_cast<unsigned long long>(p.generation),
        s.radius, s.bias, s.ambient_ratio.value_or(scene.ambient_ratio), std::string(rt::sampler_name(s.sampler)).c_str(),
        brightness.c_str(), s.width, s.height, threads, frames, p.passes_done, p.converged ? "true" : "false",
        static_cast<unsigned long long>(p.primary_rays), static_cast<unsigned long long>(p.shadow_rays),
        o.ui ? "true" : "false");
}

void run(const rt::ShotOptions& o, const rt::Camera& camera, std::shared_ptr<const rt::LitScene> scene,
         const rt::RenderSettings& settings) {
    const int w = o.width, h = o.height;
    rt::OsmesaContext gl(w, h);
    ImGuiSession imgui(w, h);
    rt::Presenter presenter(rt::find_shader_dir(o.shader_dir));
    rt::ProgressiveRenderer renderer(settings.threads);

    rt::UiState ui;
    ui.settings = settings;
    ui.deterministic = true;
    ui.frame_ms.assign(rt::kFrameHistory, kFrameSeconds * 1000.0f);  // the fixed clock, whatever the frame count
    rt::PanelInfo info;
    info.threads = renderer.threads();
    renderer.restart(scene, camera, ui.settings);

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
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        if (rt::draw_controls(ui, renderer.progress(), *scene, info)) renderer.restart(scene, camera, ui.settings);
        ImGui::Render();
        presenter.draw(w, h);
        if (o.ui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        rt::push_frame_time(ui, kFrameSeconds * 1000.0f);
        ++frames;
    };

    const rt::MouseFrame parked;
    draw_frame(parked);  // lays out the panel, so the script knows where the sliders are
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
    rt::write_png_atomic(o.output_path, image);
    if (o.stats) print_stats(o, ui, renderer.progress(), renderer.threads(), frames, *scene);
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
        const rt::ParsedScene parsed = rt::parse_scene_file(options.scene_path);
        const auto scene = std::make_shared<const rt::LitScene>(rt::prepare_scene(parsed, options.scene_path));
        rt::RenderSettings settings;
        settings.width = options.width;
        settings.height = options.height;
        settings.threads = options.threads;
        for (const std::string& set : options.sets) {
            if (const std::string error = rt::apply_setting(settings, *scene, set); !error.empty()) {
                std::cerr << "rt-shot: --set " << error << "\nTry 'rt-shot --help'.\n";
                return 2;
            }
        }
        run(options, parsed.scene.camera, scene, settings);
    } catch (const rt::ShotUsageError& e) {
        std::cerr << "rt-shot: " << e.what() << "\nTry 'rt-shot --help'.\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "Error\n" << e.what() << "\n";
        return 1;
    }
    return 0;
}

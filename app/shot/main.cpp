// rt-shot: the preview window's image, panels included, rendered headless (OSMesa or EGL) and
// written as an image. The same editor and layout as the window (ui/editor.h); deterministic: a
// fixed 1/60 s frame clock, no wall-clock text, no per-user state, and by default the capture
// waits for convergence.
#include <imgui.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "document/document.h"
#include "document/scene_file.h"
#include "headless_context.h"
#include "input_script.h"
#include "lighting/lit_scene.h"
#include "options.h"
#include "present/imgui_renderer.h"
#include "present/presenter.h"
#include "present/shader_dir.h"
#include "present/ui_style.h"
#include "render/progressive.h"
#include "scene/parser.h"
#include "ui/editor.h"
#include "ui/imgui_input.h"
#include "ui/render_status.h"
#include "ui/view_display.h"

namespace {

constexpr float kFrameSeconds = 1.0f / 60.0f;

// Owns the ImGui context and its renderer for the lifetime of a run.
struct ImGuiSession {
    ImGuiSession(const rt::GlApi& gl, int width, int height, float scale) {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;  // never read or write imgui.ini: a saved layout would change the frame
        io.LogFilename = nullptr;
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.ConfigInputTextCursorBlink = false;  // the caret would differ from frame to frame
        // As the window's platform layer: panels resize by their edges, and the script's keys.
        io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;
        io.ConfigWindowsResizeFromEdges = true;
        rt::imgui_input::setup(io);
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

void print_stats(const rt::ShotOptions& o, const rt::SceneEditor& editor, const rt::RenderSettings& s,
                 const rt::RenderProgress& p, int threads, int frames, const rt::PixelRect& v,
                 const char* gl) {
    const rt::Scene& scene = editor.doc().state.scene;
    std::string brightness;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        char value[32];
        std::snprintf(value, sizeof value, "%s%g", i ? "," : "", scene.lights[i].brightness * s.brightness);
        brightness += value;
    }
    long mask_pixels = 0;
    for (const std::uint8_t m : editor.mask().pixels) mask_pixels += m != 0;
    const rt::SceneItem selected = editor.selected();
    std::printf(
        "{\"samples\":%d,\"lut_version\":%llu,\"generation\":%llu,\"radius\":%g,\"bias\":%g,\"ambient\":%g,"
        "\"sampler\":\"%s\",\"adaptive\":%s,\"brightness\":[%s],\"width\":%d,\"height\":%d,\"threads\":%d,"
        "\"frames\":%d,"
        "\"passes\":%d,\"converged\":%s,\"primary_rays\":%llu,\"shadow_rays\":%llu,\"ui\":%s,"
        "\"selected\":\"%s\",\"selection_pixels\":%ld,\"viewport\":[%d,%d,%d,%d],\"dirty\":%s,"
        "\"warnings\":%zu,\"warned_items\":%zu,\"conflicts\":%zu,\"gl\":\"%s\",\"scale\":%g}\n",
        s.samples, static_cast<unsigned long long>(p.lut_version),
        static_cast<unsigned long long>(p.generation), s.radius, s.bias, scene.ambient.ratio,
        std::string(rt::sampler_name(s.sampler)).c_str(), s.adaptive ? "true" : "false", brightness.c_str(),
        s.width, s.height, threads, frames, p.passes_done, p.converged ? "true" : "false",
        static_cast<unsigned long long>(p.primary_rays), static_cast<unsigned long long>(p.shadow_rays),
        o.ui ? "true" : "false", selected.kind == rt::ItemKind::none ? "" : rt::item_label(selected).c_str(),
        mask_pixels, v.x, v.y, v.width, v.height, rt::is_dirty(editor.doc()) ? "true" : "false",
        editor.findings().size(), rt::warned_items(editor.findings()), editor.doc().conflicts.size(), gl,
        double(o.scale));
}

// The scripted frame's input: the pointer, the left button, Ctrl and a key tap (down in this
// frame, up in the next: every key that is not tapped now is reported up).
void feed(const rt::ScriptFrame& f) {
    namespace in = rt::imgui_input;
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = kFrameSeconds;
    in::modifiers(io, {.ctrl = f.ctrl || f.key == rt::ScriptFrame::Key::select_all});
    in::mouse_pos(io, f.x, f.y);
    in::mouse_button(io, 0, f.down);
    in::key(io, in::Key::a, f.key == rt::ScriptFrame::Key::select_all);
    in::key(io, in::Key::enter, f.key == rt::ScriptFrame::Key::enter);
    for (const char c : f.chars) in::character(io, static_cast<unsigned char>(c));
}

void run(const rt::ShotOptions& o, rt::SceneDocument doc, const rt::RenderSettings& window) {
    const int w = window.width, h = window.height;
    const std::unique_ptr<rt::HeadlessContext> context = rt::open_headless_context(o.gl, w, h);
    const rt::GlApi& gl = context->gl();
    ImGuiSession imgui(gl, w, h, o.scale);
    rt::Presenter presenter(gl, rt::find_shader_dir(o.shader_dir));
    rt::ProgressiveRenderer renderer(window.threads);
    rt::SceneEditor editor(std::move(doc), {o.scene_panel, true, "", {}, [&renderer] { renderer.pause(); }});
    editor.layout().ui_hidden = !o.ui;
    editor.ui().frame_ms.assign(rt::kFrameHistory, kFrameSeconds * 1000.0f);  // the fixed clock
    rt::Camera camera = editor.doc().state.scene.camera;

    rt::PixelRect viewport = editor.viewport(w, h, o.scale);
    rt::RenderSettings render = window;
    rt::ViewDisplay views;
    editor.ui().view = o.view;
    editor.ui().inspector = o.inspect_x >= 0;
    views.needs_restart(renderer, o.view);
    auto restart = [&] {
        render = rt::render_settings(editor.doc(), window);
        render.width = viewport.width;
        render.height = viewport.height;
        renderer.restart(editor.doc().lit, camera, render);
    };
    restart();

    const rt::SceneItem selected = rt::parse_item(o.select);
    if (!o.select.empty() && !rt::item_exists(editor.doc().state.scene, selected))
        throw rt::cli::UsageError("--select: expected KIND:INDEX naming an item of the scene, found '" +
                                  o.select + "'");
    if (!o.select.empty()) editor.select(selected);
    if (o.pick_x >= 0) {
        if (o.pick_x >= viewport.width || o.pick_y >= viewport.height)
            throw rt::cli::UsageError("--pick: the pixel is outside the " + std::to_string(viewport.width) +
                                      "x" + std::to_string(viewport.height) + " image");
        editor.pick_at(camera, viewport.width, viewport.height, o.pick_x, o.pick_y);
    }

    rt::DisplayFrame frame;
    int frames = 0;
    // One frame as the window draws it.
    auto draw_frame = [&](const rt::ScriptFrame& input) {
        feed(input);
        const bool fetched = renderer.fetch_display(frame);
        presenter.upload(views.frame(frame, renderer, editor.ui().view, fetched));
        if (editor.update_mask(camera, render.width, render.height, false))
            presenter.set_selection_mask(editor.mask().width, editor.mask().height,
                                         editor.mask().empty() ? nullptr : editor.mask().pixels.data());
        ImGui::NewFrame();
        const rt::FrameOutput out =
            editor.draw({camera, renderer.progress(), w, h, o.scale, renderer.threads(), render.width,
                         render.height, renderer.displayed_job(), false, views.scale(),
                         views.reference_ready(), views.reference_running()});
        const bool resized = out.viewport.width != viewport.width || out.viewport.height != viewport.height;
        viewport = out.viewport;
        if (out.outcome.camera_reset) camera = editor.doc().state.scene.camera;
        if (out.outcome.scene_changed || out.outcome.camera_reset || resized ||
            views.needs_restart(renderer, editor.ui().view))
            restart();
        if (editor.ui().reference_requested) {
            editor.ui().reference_requested = false;
            views.start_reference(editor.doc().lit, camera, render, 0, renderer.threads());
            views.wait_for_reference();  // deterministic: the frame after the click shows it
        }
        ImGui::Render();
        presenter.draw(w, h, {viewport.x, h - viewport.y - viewport.height, viewport.width, viewport.height});
        imgui.renderer->render(ImGui::GetDrawData());
        rt::push_frame_time(editor.ui(), kFrameSeconds * 1000.0f);
        ++frames;
    };

    // The pointer rests outside the window, or on the inspected pixel.
    rt::ScriptFrame parked;
    if (o.inspect_x >= 0) {
        if (o.inspect_x >= viewport.width || o.inspect_y >= viewport.height)
            throw rt::cli::UsageError("--inspect: the pixel is outside the " +
                                      std::to_string(viewport.width) + "x" + std::to_string(viewport.height) +
                                      " image");
        parked.x = float(viewport.x + o.inspect_x) + 0.5f;
        parked.y = float(viewport.y + o.inspect_y) + 0.5f;
    }
    draw_frame(parked);  // lays out the panels, so the script knows where the widgets are
    if (!o.reload_from.empty()) {
        // As the preview's watcher does when the file changed: a good file replaces the scene (and
        // the view, if its camera line changed); a bad one keeps the scene and shows the error.
        const rt::EditorOutcome r = editor.reload_from_text(rt::read_text_file(o.reload_from));
        if (r.camera_reset) camera = editor.doc().state.scene.camera;
        if (r.scene_changed || r.camera_reset) restart();
    }
    rt::InputScript script(o.script);
    while (!script.done()) draw_frame(script.next(editor.ui().widgets));
    if (!o.save_path.empty()) editor.save_as(o.save_path);
    if (o.reference) {
        views.start_reference(editor.doc().lit, camera, render, 0, renderer.threads());
        views.wait_for_reference();
    }
    if (o.converge) {
        renderer.wait_until_converged();
        // Two frames after convergence: the converged image is fetched, and the panel shows the
        // final stats (a window's first frame is never complete).
        draw_frame(parked);
        draw_frame(parked);
    } else {
        while (frames < o.frames) draw_frame(parked);
    }
    gl.Finish();
    rt::write_image(o.output_path, rt::read_framebuffer(gl, w, h));
    if (o.stats)
        print_stats(o, editor, render, renderer.progress(), renderer.threads(), frames, viewport,
                    context->provider());
    if (o.widgets) {
        for (const auto& [name, r] : editor.ui().widgets)
            std::printf("%s %g %g %g %g\n", name.c_str(), r.x0, r.y0, r.x1, r.y1);
    }
    if (!editor.reload_error().empty()) std::fprintf(stderr, "%s\n", editor.reload_error().c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a test reading our stdout sees each line at once
    return rt::cli::run_program("rt-shot", [&] {
        const rt::ShotOptions options =
            rt::parse_shot_options(std::vector<std::string>(argv + 1, argv + argc));
        if (!options.info.empty()) {
            std::cout << options.info;
            return 0;
        }
        rt::RenderSettings window = options.window;
        rt::SceneDocument doc = rt::open_document(options.scene_path, window);
        if (const std::string error = rt::apply_assignments(doc, window, options.sets); !error.empty())
            throw rt::cli::UsageError("--set " + error);
        run(options, std::move(doc), window);
        return 0;
    });
}

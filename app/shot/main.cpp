// rt-shot: the preview window's image, panels included, rendered headless (OSMesa or EGL) and
// written as an image. The same editor and layout as the window (ui/editor.h); deterministic: a
// fixed 1/60 s frame clock, no wall-clock text, no per-user state, and by default the capture
// waits for convergence.
#include <imgui.h>

#include <cstdio>
#include <memory>

#include "document/document.h"
#include "document/item_names.h"
#include "document/scene_file.h"
#include "headless_context.h"
#include "input_script.h"
#include "lighting/prepared_scene.h"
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

// One run's window: the headless GL context, ImGui, the presenter, the renderer and the editor,
// with the view and the render's settings as the window has them.
struct Shot {
    Shot(const rt::ShotOptions& options, rt::SceneDocument doc, const rt::RenderSettings& window_settings);
    const rt::ShotOptions& o;
    const rt::RenderSettings window;
    const int w, h;
    const std::unique_ptr<rt::HeadlessContext> context;
    const rt::GlApi& gl;
    ImGuiSession imgui;
    rt::Presenter presenter;
    rt::ProgressiveRenderer renderer;
    rt::SceneEditor editor;
    rt::Camera camera;
    rt::PixelRect viewport;
    rt::RenderSettings render;
    rt::ViewDisplay views;
    rt::DisplayFrame frame;
    int frames = 0;
};

// Restarts the render of the document at the viewport's size, as the window does after a change.
void restart(Shot& s) {
    s.render = rt::render_settings(s.editor.doc(), s.window);
    s.render.width = s.viewport.width;
    s.render.height = s.viewport.height;
    s.renderer.restart(s.editor.doc().lit, s.camera, s.render);
}

Shot::Shot(const rt::ShotOptions& options, rt::SceneDocument doc, const rt::RenderSettings& window_settings)
    : o(options),
      window(window_settings),
      w(window.width),
      h(window.height),
      context(rt::open_headless_context(o.gl, w, h)),
      gl(context->gl()),
      imgui(gl, w, h, o.scale),
      presenter(gl, rt::find_shader_dir(o.shader_dir)),
      renderer(window.threads),
      editor(std::move(doc), {o.scene_panel, true, "", {}, [this] { renderer.pause(); }, {}, {}}),
      camera(editor.doc().state.scene.camera),
      render(window) {
    editor.layout().ui_hidden = !o.ui;
    viewport = editor.viewport(w, h, o.scale);
    editor.ui().frame_ms.assign(rt::kFrameHistory, kFrameSeconds * 1000.0f);  // the fixed clock
    editor.ui().view = o.view;
    editor.ui().inspector = o.inspect_x >= 0;
    views.needs_restart(renderer, o.view);
    restart(*this);
}

// --select and --pick.
void select_items(Shot& s) {
    const rt::ShotOptions& o = s.o;
    const rt::SceneItem selected = rt::parse_item(o.select);
    if (!o.select.empty() && !rt::item_exists(s.editor.doc().state.scene, selected))
        throw rt::cli::UsageError("--select: expected KIND:INDEX naming an item of the scene, found '" +
                                  o.select + "'");
    if (!o.select.empty()) s.editor.select(selected);
    if (o.pick_x >= 0) {
        if (o.pick_x >= s.viewport.width || o.pick_y >= s.viewport.height)
            throw rt::cli::UsageError("--pick: the pixel is outside the " + std::to_string(s.viewport.width) +
                                      "x" + std::to_string(s.viewport.height) + " image");
        s.editor.pick_at(s.camera, s.viewport.width, s.viewport.height, o.pick_x, o.pick_y);
    }
}

// One frame as the window draws it.
void draw_frame(Shot& s, const rt::ScriptFrame& input) {
    feed(input);
    const bool fetched = s.renderer.fetch_display(s.frame);
    s.presenter.upload(s.views.frame(s.frame, s.renderer, s.editor.ui().view, fetched));
    const rt::SelectionMask& mask = s.editor.mask();
    if (s.editor.update_mask(s.camera, s.render.width, s.render.height, false))
        s.presenter.set_selection_mask(mask.width, mask.height, mask.empty() ? nullptr : mask.pixels.data());
    ImGui::NewFrame();
    const rt::FrameOutput out =
        s.editor.draw({s.camera, s.renderer.progress(), s.w, s.h, s.o.scale, s.renderer.threads(),
                       s.render.width, s.render.height, s.renderer.displayed_job(), false, s.views.scale(),
                       s.views.reference_ready(), s.views.reference_running()});
    const bool resized = out.viewport.width != s.viewport.width || out.viewport.height != s.viewport.height;
    s.viewport = out.viewport;
    if (out.outcome.camera_reset) s.camera = s.editor.doc().state.scene.camera;
    if (out.outcome.scene_changed || out.outcome.camera_reset || resized ||
        s.views.needs_restart(s.renderer, s.editor.ui().view))
        restart(s);
    if (s.editor.ui().reference_requested) {
        s.editor.ui().reference_requested = false;
        s.views.start_reference(s.editor.doc().lit, s.camera, s.render, 0, s.renderer.threads());
        s.views.wait_for_reference();  // deterministic: the frame after the click shows it
    }
    ImGui::Render();
    const rt::PixelRect& v = s.viewport;
    s.presenter.draw(s.w, s.h, {v.x, s.h - v.y - v.height, v.width, v.height});
    s.imgui.renderer->render(ImGui::GetDrawData());
    rt::push_frame_time(s.editor.ui(), kFrameSeconds * 1000.0f);
    ++s.frames;
}

// The pointer rests outside the window, or on the inspected pixel (--inspect).
rt::ScriptFrame parked_pointer(const Shot& s) {
    rt::ScriptFrame parked;
    if (s.o.inspect_x < 0) return parked;
    if (s.o.inspect_x >= s.viewport.width || s.o.inspect_y >= s.viewport.height)
        throw rt::cli::UsageError("--inspect: the pixel is outside the " + std::to_string(s.viewport.width) +
                                  "x" + std::to_string(s.viewport.height) + " image");
    parked.x = float(s.viewport.x + s.o.inspect_x) + 0.5f;
    parked.y = float(s.viewport.y + s.o.inspect_y) + 0.5f;
    return parked;
}

// --reload-from, as the preview's watcher does when the file changed: a good file replaces the
// scene (and the view, if its camera line changed); a bad one keeps the scene and shows the error.
void reload_from(Shot& s, const std::string& path) {
    const rt::EditorOutcome r = s.editor.reload_from_text(rt::read_text_file(path));
    if (r.camera_reset) s.camera = s.editor.doc().state.scene.camera;
    if (r.scene_changed || r.camera_reset) restart(s);
}

// The frames after the script: until convergence (--converge) or --frames in all.
void draw_last_frames(Shot& s, const rt::ScriptFrame& parked) {
    if (s.o.reference) {
        s.views.start_reference(s.editor.doc().lit, s.camera, s.render, 0, s.renderer.threads());
        s.views.wait_for_reference();
    }
    if (s.o.converge) {
        s.renderer.wait_until_converged();
        // Two frames after convergence: the converged image is fetched, and the panel shows the
        // final stats (a window's first frame is never complete).
        draw_frame(s, parked);
        draw_frame(s, parked);
    } else {
        while (s.frames < s.o.frames) draw_frame(s, parked);
    }
}

// The image, then what was asked for on stdout (--stats, --widgets) and the load error on stderr.
void write_results(Shot& s) {
    s.gl.Finish();
    rt::write_image(s.o.output_path, rt::read_framebuffer(s.gl, s.w, s.h));
    if (s.o.stats)
        print_stats(s.o, s.editor, s.render, s.renderer.progress(), s.renderer.threads(), s.frames,
                    s.viewport, s.context->provider());
    if (s.o.widgets) {
        for (const auto& [name, r] : s.editor.ui().widgets)
            std::printf("%s %g %g %g %g\n", name.c_str(), r.x0, r.y0, r.x1, r.y1);
    }
    if (!s.editor.reload_error().empty()) std::fprintf(stderr, "%s\n", s.editor.reload_error().c_str());
}

void run(const rt::ShotOptions& o, rt::SceneDocument doc, const rt::RenderSettings& window) {
    Shot s(o, std::move(doc), window);
    select_items(s);
    const rt::ScriptFrame parked = parked_pointer(s);
    draw_frame(s, parked);  // lays out the panels, so the script knows where the widgets are
    if (!o.reload_from.empty()) reload_from(s, o.reload_from);
    rt::InputScript script(o.script);
    while (!script.done()) draw_frame(s, script.next(s.editor.ui().widgets));
    if (!o.save_path.empty()) s.editor.save_as(o.save_path);
    draw_last_frames(s, parked);
    write_results(s);
}

}  // namespace

int main(int argc, char** argv) {
    return rt::cli::run_with_options(
        "rt-shot", argc, argv, rt::parse_shot_options, [](const rt::ShotOptions& options) {
            rt::RenderSettings window = options.window;
            rt::SceneDocument doc = rt::open_document(options.scene_path, window);
            if (const std::string error = rt::apply_assignments(doc, window, options.sets); !error.empty())
                throw rt::cli::UsageError("--set " + error);
            run(options, std::move(doc), window);
            return 0;
        });
}

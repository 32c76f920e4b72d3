// What the viewport shows when the Render section's view selector is not on the image: the
// renderer records its views (render/views.h) from the next job on, and each fetched frame is turned
// into the chosen view; and the difference view's reference, a dense render of the same scene,
// camera and size on a renderer of its own, dropped when any of them changes. rt-preview and rt-shot
// share it.
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "image/image.h"
#include "render/progressive.h"
#include "render/views.h"

namespace rt {

// What a reference shows, hashed: the scene's revision, the camera and the settings that change the
// true image (size, radius, bias, brightness).
std::uint64_t reference_key(std::uint64_t scene_revision, const Camera& camera,
                            const RenderSettings& settings);

class ViewDisplay {
public:
    // The samples of the reference (the parameter's largest count, on the Hammersley set).
    static constexpr int kReferenceSamples = 4096;

    // Whether `renderer` must restart to show `view` (it records no views yet); asks it to record
    // them from then on, or to stop when the image is shown.
    bool needs_restart(ProgressiveRenderer& renderer, const ViewChoice& view);

    // The frame to upload: `image` itself, or its view made from the renderer's displayed job (whole
    // frame changed). `changed`: `image` was fetched anew.
    const DisplayFrame& frame(const DisplayFrame& image, const ProgressiveRenderer& renderer,
                              const ViewChoice& view, bool changed);
    const ViewScale& scale() const { return scale_; }

    // Starts the reference of `settings` (the image's: its size, radius, bias, brightness) for
    // the scene and camera; `key` names what it shows (an older one is dropped). `wake`, when
    // given, is called from a worker once it is rendered.
    void start_reference(std::shared_ptr<const PreparedScene> scene, const Camera& camera,
                         RenderSettings settings, std::uint64_t key, int threads,
                         std::function<void()> wake = {});
    // Takes the reference once rendered; drops it (and ignores the one rendering) when `key`
    // differs from the one it was started for.
    void update_reference(std::uint64_t key);
    bool reference_ready() const { return reference_.has_value(); }
    bool reference_running() const { return running_; }
    // Blocks until the reference is rendered (rt-shot).
    void wait_for_reference();

private:
    bool recording_ = false;
    ViewChoice shown_;
    DisplayFrame view_frame_;
    ViewScale scale_;
    std::unique_ptr<ProgressiveRenderer> reference_renderer_;
    std::uint64_t reference_key_ = 0;
    bool running_ = false;                              // rendering the reference of reference_key_
    int reference_version_ = 0, shown_reference_ = -1;  // the view frame was made with that one
    std::optional<Image> reference_;
};

}  // namespace rt

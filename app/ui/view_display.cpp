#include "ui/view_display.h"

#include <cstring>

namespace rt {

std::uint64_t reference_key(std::uint64_t scene_revision, const Camera& camera, const RenderSettings& s) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull ^ scene_revision;
    auto mix = [&h](std::uint64_t v) {
        h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        h *= 0xbf58476d1ce4e5b9ull;
    };
    auto real = [&mix](double d) {
        std::uint64_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        mix(bits);
    };
    for (int k = 0; k < 3; ++k) real(camera.position[k]), real(camera.direction[k]);
    real(camera.fov_degrees);
    real(s.radius), real(s.bias), real(s.brightness);
    mix(std::uint64_t(s.width) << 32 | std::uint32_t(s.height));
    return h;
}

bool ViewDisplay::needs_restart(ProgressiveRenderer& renderer, const ViewChoice& view) {
    const bool wanted = view.kind != ViewKind::image && view.kind != ViewKind::difference;
    if (wanted == recording_) return false;
    recording_ = wanted;
    renderer.record_views(wanted);
    return wanted;  // the image alone needs no new job: the next one records nothing
}

const DisplayFrame& ViewDisplay::frame(const DisplayFrame& image, const ProgressiveRenderer& renderer,
                                       const ViewChoice& view, bool changed) {
    if (view.kind == ViewKind::image) {
        scale_ = {};
        return image;
    }
    if (changed || !(view == shown_) || shown_reference_ != reference_version_ ||
        view_frame_.generation != image.generation || view_frame_.width != image.width ||
        view_frame_.height != image.height) {
        const std::shared_ptr<const ViewBuffers> views = renderer.views();
        view_frame_.width = image.width;
        view_frame_.height = image.height;
        view_frame_.generation = image.generation;
        view_frame_.passes_done = image.passes_done;
        ++view_frame_.version;
        const bool same_size = views && views->width == image.width && views->height == image.height;
        view_frame_.rgba = view_rgba(same_size ? views.get() : nullptr, view, image.rgba,
                                     reference_ ? &*reference_ : nullptr, scale_);
        view_frame_.changed.assign(1, ImageRegion{0, 0, image.width, image.height});
        shown_ = view;
        shown_reference_ = reference_version_;
    } else {
        view_frame_.changed.clear();
    }
    return view_frame_;
}

void ViewDisplay::start_reference(std::shared_ptr<const PreparedScene> scene, const Camera& camera,
                                  RenderSettings settings, std::uint64_t key, int threads,
                                  std::function<void()> wake) {
    settings.samples = kReferenceSamples;
    settings.sampler = Sampler::hammersley;
    settings.adaptive = false;
    settings.error_target = 0.0;
    reference_.reset();
    reference_key_ = key;
    running_ = true;
    if (!reference_renderer_) reference_renderer_ = std::make_unique<ProgressiveRenderer>(threads, true);
    reference_renderer_->set_pass_notifier(std::move(wake));
    reference_renderer_->restart(std::move(scene), camera, settings, RenderMode::one_shot);
}

void ViewDisplay::update_reference(std::uint64_t key) {
    if (key != reference_key_) {  // the scene, camera or size changed: what it renders is of no use
        if (reference_) ++reference_version_;
        reference_.reset();
        running_ = false;
        return;
    }
    if (running_ && reference_renderer_->progress().converged) {
        reference_ = reference_renderer_->converged_image();
        ++reference_version_;
        running_ = false;
    }
}

void ViewDisplay::wait_for_reference() {
    if (!running_) return;
    reference_renderer_->wait_until_converged();
    reference_ = reference_renderer_->converged_image();
    running_ = false;
}

}  // namespace rt

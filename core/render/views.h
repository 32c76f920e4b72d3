// The lighting at work, pixel by pixel: what a job records beside its image when asked
// (ProgressiveRenderer::record_views), written by the same passes that write the image, and the
// views the Render section shows instead of the image: surface normals, each light's blocked
// fraction in grey, shadow rays per pixel (on a logarithmic scale) and the estimated error as heat
// maps, and the difference from a reference image. A job that records nothing pays nothing.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.h"
#include "lighting/lighting.h"

namespace rt {

enum class ViewKind : std::uint8_t { image, normals, blocked, rays, error, difference };
constexpr ViewKind kAllViews[] = {ViewKind::image, ViewKind::normals, ViewKind::blocked,
                                  ViewKind::rays,  ViewKind::error,   ViewKind::difference};

// "image", "normals", "blocked", "rays", "error", "difference": the names of --set view=.
std::string_view view_name(ViewKind kind);
std::optional<ViewKind> view_from_name(std::string_view name);

// Which view, and for `blocked` which light.
struct ViewChoice {
    ViewKind kind = ViewKind::image;
    int light = 0;
    bool operator==(const ViewChoice&) const = default;
};

// Per pixel of a job's image, written by the workers (relaxed atomics; a pixel is written by the
// one worker that owns its tile in a pass, and read once a pass has completed).
constexpr float kUnknownError = 1e30f;

struct ViewBuffers {
    static constexpr std::uint16_t kUnlit = 0xffff;  // the light does not reach the surface

    ViewBuffers(int width, int height, int lights);

    int width = 0, height = 0, lights = 0;
    std::unique_ptr<std::atomic<std::uint32_t>[]> normal;  // RGB8 of (n + 1) / 2; 0: nothing hit
    std::unique_ptr<std::atomic<std::uint16_t>[]>
        blocked;                                          // per pixel and light: fraction * 65534, or kUnlit
    std::unique_ptr<std::atomic<std::uint32_t>[]> rays;   // shadow rays, every pass added
    std::unique_ptr<std::atomic<float>[]> error;          // estimated error, levels (0 without a target)
    std::unique_ptr<std::atomic<float>[]> channel_error;  // the same per channel (3 per pixel)
    std::unique_ptr<std::atomic<float>[]> rounding;       // per channel: 255 c - its 8-bit value

    // A shaded pixel: its shading normal (null: as before), each light's term and blocked
    // fraction, the shadow rays this pass cast for it.
    void write(std::uint32_t pixel, const Vec3* normal, const LightTerm* terms, const double* shadows,
               std::uint64_t rays_added) const;
    // A pixel's estimated error (the largest channel's, as refinement reads it, and per channel;
    // kUnknownError where a penumbra has no count to estimate it from yet).
    void write_error(std::uint32_t pixel, double error, const Vec3& per_channel) const;
    // The pixel's colour (a unit colour, clamped): how far 8-bit rounding moved each channel.
    void write_color(std::uint32_t pixel, const Vec3& color) const;
};

// The scale of a heat map: its values from 0 to `top`, in `unit`.
struct ViewScale {
    double top = 0.0;
    std::string unit;
};

// The view as RGBA8 (R in the lowest byte), `buffers`' size. `reference`, when given, is what
// the difference view compares `image` with. A view the buffers cannot show (none recorded, no
// reference) shows the image.
std::vector<std::uint32_t> view_rgba(const ViewBuffers* buffers, const ViewChoice& view,
                                     const std::vector<std::uint32_t>& image, const Image* reference,
                                     ViewScale& scale);

// The heat map's colour of t in [0, 1]: black, violet, red, orange, pale yellow.
std::uint32_t heat_color(double t);

}  // namespace rt

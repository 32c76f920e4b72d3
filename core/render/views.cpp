#include "render/views.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "base/enum_names.h"
#include "lighting/lighting_utils.h"

namespace rt {
namespace {

std::uint32_t pack(int r, int g, int b) {
    return std::uint32_t(r) | std::uint32_t(g) << 8 | std::uint32_t(b) << 16 | 0xff000000u;
}

// A byte of x in [0, 1].
int byte_of(double x) {
    return int(std::clamp(x, 0.0, 1.0) * 255.0 + 0.5);
}

// Brightest channel difference between a display pixel and the reference, in levels.
int channel_difference(std::uint32_t rgba, const std::uint8_t* ref) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int((rgba >> (8 * k)) & 0xff) - int(ref[k])));
    return d;
}

}  // namespace

constexpr std::string_view kViewNames[] = {"image", "normals", "blocked", "rays", "error", "difference"};
static_assert(std::size(kViewNames) == std::size(kAllViews));

std::string_view view_name(ViewKind kind) {
    return enum_name(kViewNames, kind);
}

std::optional<ViewKind> view_from_name(std::string_view name) {
    return enum_from_name<ViewKind>(kViewNames, name);
}

ViewBuffers::ViewBuffers(int w, int h, int l)
    : width(w),
      height(h),
      lights(l),
      normal(std::make_unique<std::atomic<std::uint32_t>[]>(std::size_t(w) * std::size_t(h))),
      blocked(
          std::make_unique<std::atomic<std::uint16_t>[]>(std::size_t(w) * std::size_t(h) * std::size_t(l))),
      rays(std::make_unique<std::atomic<std::uint32_t>[]>(std::size_t(w) * std::size_t(h))),
      error(std::make_unique<std::atomic<float>[]>(std::size_t(w) * std::size_t(h))),
      channel_error(std::make_unique<std::atomic<float>[]>(std::size_t(w) * std::size_t(h) * 3)),
      rounding(std::make_unique<std::atomic<float>[]>(std::size_t(w) * std::size_t(h) * 3)) {
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    for (std::size_t p = 0; p < pixels; ++p) {
        normal[p].store(0, std::memory_order_relaxed);
        rays[p].store(0, std::memory_order_relaxed);
        error[p].store(0.0f, std::memory_order_relaxed);
        for (int k = 0; k < 3; ++k) {
            channel_error[3 * p + std::size_t(k)].store(0.0f, std::memory_order_relaxed);
            rounding[3 * p + std::size_t(k)].store(0.0f, std::memory_order_relaxed);
        }
    }
    for (std::size_t i = 0; i < pixels * std::size_t(l); ++i)
        blocked[i].store(kUnlit, std::memory_order_relaxed);
}

void ViewBuffers::write(std::uint32_t pixel, const Vec3* n, const LightTerm* terms, const double* shadows,
                        std::uint64_t rays_added) const {
    if (n)
        normal[pixel].store(
            pack(byte_of(0.5 * n->x + 0.5), byte_of(0.5 * n->y + 0.5), byte_of(0.5 * n->z + 0.5)),
            std::memory_order_relaxed);
    for (int i = 0; i < lights; ++i) {
        const std::uint16_t b =
            terms[i].lit ? std::uint16_t(std::lround(std::clamp(shadows[i], 0.0, 1.0) * 65534.0)) : kUnlit;
        blocked[std::size_t(pixel) * std::size_t(lights) + std::size_t(i)].store(b,
                                                                                 std::memory_order_relaxed);
    }
    rays[pixel].fetch_add(std::uint32_t(std::min<std::uint64_t>(rays_added, 0xffffffffu)),
                          std::memory_order_relaxed);
}

void ViewBuffers::write_error(std::uint32_t pixel, double e, const Vec3& per_channel) const {
    error[pixel].store(float(std::min(e, double(kUnknownError))), std::memory_order_relaxed);
    for (int k = 0; k < 3; ++k)
        channel_error[3 * std::size_t(pixel) + std::size_t(k)].store(
            float(std::min(per_channel[k], double(kUnknownError))), std::memory_order_relaxed);
}

void ViewBuffers::write_color(std::uint32_t pixel, const Vec3& color) const {
    for (int k = 0; k < 3; ++k)
        rounding[3 * std::size_t(pixel) + std::size_t(k)].store(float(color[k] * 255.0 - to_byte(color[k])),
                                                                std::memory_order_relaxed);
}

std::uint32_t heat_color(double t) {
    static constexpr double kStops[][3] = {
        {0.0, 0.0, 0.0}, {0.35, 0.05, 0.55}, {0.85, 0.15, 0.25}, {1.0, 0.6, 0.05}, {1.0, 1.0, 0.75}};
    constexpr int kLast = int(std::size(kStops)) - 1;
    const double x = std::clamp(t, 0.0, 1.0) * kLast;
    const int i = std::min(int(x), kLast - 1);
    const double f = x - i;
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = byte_of(kStops[i][k] + (kStops[i + 1][k] - kStops[i][k]) * f);
    return pack(c[0], c[1], c[2]);
}

namespace {

// Each pixel's largest channel difference from the reference's, as heat up to the largest one.
void difference_view(const std::vector<std::uint32_t>& image, const Image& reference, std::uint32_t* out,
                     ViewScale& scale) {
    const std::size_t pixels = image.size();
    int top = 1;
    for (std::size_t p = 0; p < pixels; ++p)
        top = std::max(top, channel_difference(image[p], &reference.rgb[3 * p]));
    scale = {double(top), "levels"};
    for (std::size_t p = 0; p < pixels; ++p)
        out[p] = heat_color(double(channel_difference(image[p], &reference.rgb[3 * p])) / top);
}

void normals_view(const ViewBuffers& b, std::size_t pixels, std::uint32_t* out) {
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint32_t n = b.normal[p].load(std::memory_order_relaxed);
        out[p] = n ? n : pack(0, 0, 0);
    }
}

// Light `light`'s blocked fraction in grey, white lit; blue where it does not reach the surface.
void blocked_view(const ViewBuffers& b, int light_index, std::size_t pixels, std::uint32_t* out,
                  ViewScale& scale) {
    const std::size_t light = std::size_t(std::clamp(light_index, 0, std::max(b.lights - 1, 0)));
    if (b.lights == 0) return;
    for (std::size_t p = 0; p < pixels; ++p) {
        if (!b.normal[p].load(std::memory_order_relaxed)) continue;  // background
        const std::uint16_t v = b.blocked[p * std::size_t(b.lights) + light].load(std::memory_order_relaxed);
        if (v == ViewBuffers::kUnlit) {
            out[p] = pack(20, 30, 70);  // the light does not reach the surface
        } else {
            const int grey = byte_of(1.0 - double(v) / 65534.0);  // white: lit, black: blocked
            out[p] = pack(grey, grey, grey);
        }
    }
    scale = {1.0, "blocked fraction"};
}

// Shadow rays per pixel as heat on a logarithmic scale: most pixels cast a few rays, a penumbra's
// a thousand.
void rays_view(const ViewBuffers& b, std::size_t pixels, std::uint32_t* out, ViewScale& scale) {
    std::uint32_t top = 1;
    for (std::size_t p = 0; p < pixels; ++p) top = std::max(top, b.rays[p].load(std::memory_order_relaxed));
    scale = {double(top), "shadow rays (log)"};
    const double log_top = std::log1p(double(top));
    for (std::size_t p = 0; p < pixels; ++p)
        out[p] = heat_color(std::log1p(double(b.rays[p].load(std::memory_order_relaxed))) / log_top);
}

// The estimated error as heat up to the largest finite one (a penumbra not yet counted has none).
void error_view(const ViewBuffers& b, std::size_t pixels, std::uint32_t* out, ViewScale& scale) {
    double top = 0.0;
    for (std::size_t p = 0; p < pixels; ++p) {
        const double e = b.error[p].load(std::memory_order_relaxed);
        if (e < kUnknownError) top = std::max(top, e);
    }
    top = std::max(top, 1e-9);
    scale = {top, "levels"};
    for (std::size_t p = 0; p < pixels; ++p)
        out[p] = heat_color(double(b.error[p].load(std::memory_order_relaxed)) / top);
}

}  // namespace

std::vector<std::uint32_t> view_rgba(const ViewBuffers* b, const ViewChoice& view,
                                     const std::vector<std::uint32_t>& image, const Image* reference,
                                     ViewScale& scale) {
    scale = {};
    const ViewKind kind = view.kind;
    const bool difference = kind == ViewKind::difference && reference && !image.empty() &&
                            reference->rgb.size() == image.size() * 3;
    if (kind == ViewKind::image || (kind == ViewKind::difference && !difference) ||
        (kind != ViewKind::difference && !b))
        return image;
    const std::size_t pixels = image.size();
    std::vector<std::uint32_t> out(pixels, pack(0, 0, 0));
    if (difference) {
        difference_view(image, *reference, out.data(), scale);
        return out;
    }
    if (std::size_t(b->width) * std::size_t(b->height) != pixels) return image;
    switch (kind) {
        case ViewKind::normals:
            normals_view(*b, pixels, out.data());
            break;
        case ViewKind::blocked:
            blocked_view(*b, view.light, pixels, out.data(), scale);
            break;
        case ViewKind::rays:
            rays_view(*b, pixels, out.data(), scale);
            break;
        case ViewKind::error:
            error_view(*b, pixels, out.data(), scale);
            break;
        case ViewKind::image:
        case ViewKind::difference:
            break;
    }
    return out;
}

}  // namespace rt

// Soft shadows: how much of a disc light a point sees (the original's shadow_calc).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "accel/accel.h"
#include "lighting/shadow_config.h"

namespace rt {

// bias = base_bias * unit * (1 + 2 * (1 - |n.l|)): grazing light needs a larger offset. `unit` is
// the scene's bias unit (LitScene::bias_unit, 1 at ordinary sizes), so the slider keeps its meaning
// when a scene is scaled. The result is never below the rounding error of a hit point found by a
// ray from a point of magnitude `coordinates` (LitScene::coordinate_scale: o + t d is off by a few
// ulps of |o| + t); shadow_ray_origin adds the same floor for the hit point's own magnitude.
inline double calculate_shadow_bias(double base_bias, double n_dot_l, double unit = 1.0,
                                    double coordinates = 0.0) {
    const double a = n_dot_l < 0.0 ? -n_dot_l : n_dot_l;
    const double bias = base_bias * unit * (1.0 + 2.0 * (1.0 - a));
    const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * coordinates;
    return bias > rounding ? bias : rounding;
}

// The point a shadow ray starts from: `point` moved off the surface along `normal` by the bias,
// and never by less than the rounding error of the coordinates (large scenes stay acne-free).
// Inline: every lit light of every primary hit needs one.
inline Vec3 shadow_ray_origin(const Vec3& point, const Vec3& normal, double bias) {
    const double scale = std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z)});
    const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * scale;
    return point + normal * std::max(bias, rounding);
}

// Where shadow sample `i` of `config`'s LUT lies on the light disc, seen from `origin` in
// `pixel` (the rotated sampler turns the disc by an angle hashed from it; the functions below
// take it for the same reason, and ignore it with the other samplers).
Vec3 shadow_sample_position(const ShadowConfig& config, const Vec3& light_pos, const Vec3& origin, int i,
                            std::uint32_t pixel = 0);

// What can block the shadow rays from `origin` to a light's disc: the bounded shapes (positions
// in Accel::bounded) reaching into the cone toward the disc, and the planes cutting the rays'
// box. Empty means every sample is lit.
struct Occluders {
    std::vector<std::uint32_t> bounded;
    std::vector<std::uint32_t> planes;
    bool empty() const { return bounded.empty() && planes.empty(); }
};

// A pool of occluders as gather_occluders_among reads it: the shapes, with their bounding balls
// lane by lane (filtering them for each point is one SIMD loop), padded to whole blocks of
// kLanes. The spare lanes hold finite values whose results are ignored.
struct PoolView {
    static constexpr std::size_t kLanes = 4;
    static constexpr std::size_t padded(std::size_t n) { return (n + kLanes - 1) / kLanes * kLanes; }
    std::span<const std::uint32_t> bounded, planes;
    const double *x = nullptr, *y = nullptr, *z = nullptr, *r = nullptr;
    std::size_t lanes = 0;  // bounded.size() rounded up to whole blocks
    bool empty() const { return bounded.empty() && planes.empty(); }
};

// Occluders that own their pool's balls.
struct OccluderPool : Occluders {
    std::vector<double> ball_x, ball_y, ball_z, ball_r;
    operator PoolView() const {
        return {bounded, planes, ball_x.data(), ball_y.data(), ball_z.data(), ball_r.data(), ball_x.size()};
    }
};

// Many small pools back to back in shared arrays (TilePools' regions), each a Range of them.
struct PoolArena {
    struct Range {
        std::uint32_t offset = 0, count = 0;              // of bounded and the balls (offset: a whole block)
        std::uint32_t plane_offset = 0, plane_count = 0;  // of planes
    };
    std::vector<std::uint32_t> bounded, planes;  // bounded is padded like the balls
    std::vector<double> x, y, z, r;
    std::size_t used = 0;  // of bounded and the balls, which only grow (resizing them often is slow)

    PoolView view(const Range& range) const {
        return {{bounded.data() + range.offset, range.count},
                {planes.data() + range.plane_offset, range.plane_count},
                x.data() + range.offset,
                y.data() + range.offset,
                z.data() + range.offset,
                r.data() + range.offset,
                PoolView::padded(range.count)};
    }
    Range add(const OccluderPool& pool);
    void clear();
    void make_room(std::size_t lanes);  // for `lanes` more entries of bounded and the balls
};

// Fills the pool's balls from its bounded shapes (after they were gathered or changed).
void set_pool_balls(const Accel& accel, OccluderPool& pool);

void gather_occluders(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                      const ShadowConfig& config, Occluders& out);

// gather_occluders restricted to `pool`, which holds every shape a shadow ray from `origin` to
// the light's disc can hit (say, a tile's pool below, or the union of nearby points' answers):
// the same blocked counts, found without a BVH traversal.
void gather_occluders_among(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                            const ShadowConfig& config, const PoolView& pool, Occluders& out);

// Every shape a shadow ray from a point inside the box `origins` (the shadow ray origins of a
// tile) to the light's disc can hit, and the planes that may block one: a pool for
// gather_occluders_among, and an empty answer means every origin in the box sees the whole
// light. False when the pool would hold more than `limit` bounded shapes: then each origin is
// better off with its own gather_occluders.
bool gather_occluders_from_box(const Accel& accel, const Aabb& origins, const Vec3& light_pos,
                               const ShadowConfig& config, std::size_t limit, OccluderPool& out);

// The shapes of `pool` (gathered for a box holding `origins`) whose bounding balls reach into
// the hull of the shadow rays from `origins`, and its planes that may block one: a pool for
// `origins` found without a BVH walk. The pool may keep a cylinder or cone that
// gather_occluders_from_box would drop for its box; each point's filter tests it.
// The result is added to `arena`, which holds `pool`.
PoolArena::Range narrow_pool(const Accel& accel, PoolArena& arena, const PoolArena::Range& pool,
                             const Aabb& origins, const Vec3& light_pos, const ShadowConfig& config);

// Blocked samples among [first, end) of the light, testing only the given occluders (the ones
// gather_occluders found for this origin and light). The same answer as is_in_shadow per ray.
int count_blocked_by(const Accel& accel, std::span<const std::uint32_t> planes,
                     std::span<const std::uint32_t> bounded, const Vec3& origin, const Vec3& light_pos,
                     const ShadowConfig& config, int first, int end, std::uint32_t pixel = 0);

// Blocked shadow rays among samples [first, end) of the light (each sample counted once).
int count_blocked_samples(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                          const ShadowConfig& config, int first, int end, std::uint32_t pixel = 0);

// Fraction of the light's samples (samples_per_light) that are blocked: 0 lit, 1 in shadow.
// Adds the number of shadow rays cast to `shadow_rays`.
double calculate_shadow_factor(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                               const ShadowConfig& config, std::uint64_t& shadow_rays,
                               std::uint32_t pixel = 0);

}  // namespace rt

// The renderer's shadow query: how many of one light's samples are blocked, seen from one point
// after another, counted through occluder culling (lighting/occluders.h) and packets of rays
// tested together (lighting/shadow_ray_packet.h). It counts exactly what is_in_shadow finds ray by
// ray (calculate_shadow_factor, the reference's form), only faster.
#pragma once

#include <cstdint>

#include "lighting/lighting.h"
#include "lighting/occluders.h"

namespace rt {

// Samples [first, end) of a light's LUT in one pass, asked for the shadow ray origins
// (shadow_ray_origin) of many points. Each point's rays are tested only against its occluders,
// found among a pool that holds every shape they can hit (a tile's pool, or the union of a
// pixel's earlier answers), or through the BVH when there is no pool. A pool with nothing in it
// means the point sees the whole light: no ray is tested.
class ShadowQuery {
public:
    ShadowQuery(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos, int first, int end)
        : ShadowQuery(accel, config, *config.lut, light_pos, first, end) {}
    // Samples [first, end) of another set of the config's light discs (its rim or penumbra set).
    ShadowQuery(const Accel& accel, const ShadowConfig& config, const ShadowLut& set, const Vec3& light_pos,
                int first, int end)
        : accel_(accel), config_(config), set_(set), light_pos_(light_pos), first_(first), end_(end) {}

    int samples() const { return end_ - first_; }

    // The blocked samples seen from `origin` in `pixel` (the rotated sampler turns its disc by
    // it), each segment ending `gap` (the origin's shadow_offset) before its sample. `found` receives the
    // occluders tested; when the pool is empty nothing is tested and `found` is left as it was, so a caller
    // that keeps the occluders passes it in empty. Inline: most points on open ground end at the first test,
    // and the calls would cost more than their whole shading.
    // With `surface` (the hit the origin was made for), its own shape leaves `found` where it cannot
    // block (drop_own_shape). With `strata`, the blocked samples are also added to them by stratum
    // (count_blocked_strata).
    int count_blocked(const Vec3& origin, double gap, std::uint32_t pixel, const PoolView* pool,
                      Occluders& found, const SurfaceHit* surface = nullptr,
                      std::uint16_t* strata = nullptr) const {
        if (pool && pool->empty()) return 0;
        find_occluders(origin, pool, found);
        if (surface)
            drop_own_shape(accel_, surface->prim, surface->point, surface->normal, origin, gap, light_pos_,
                           config_.reach(), found);
        if (found.empty()) return 0;
        return strata ? count_blocked_strata(origin, gap, pixel, found, strata)
                      : count_blocked_among(origin, gap, pixel, found);
    }

    // The occluders seen from `origin`: among `pool`, or through the BVH when it is null.
    void find_occluders(const Vec3& origin, const PoolView* pool, Occluders& out) const;

    // The blocked samples seen from `origin`, testing only `occluders` (found for this origin and
    // light, or a superset).
    int count_blocked_among(const Vec3& origin, double gap, std::uint32_t pixel,
                            const OccluderSpans& occluders) const;

    // count_blocked_among that also adds each sample's blocked ray to strata[sample % kStrata]
    // (lighting/shadow_error_estimate.h: the strata estimate the count's error).
    int count_blocked_strata(const Vec3& origin, double gap, std::uint32_t pixel,
                             const OccluderSpans& occluders, std::uint16_t* strata) const;

private:
    const Accel& accel_;
    const ShadowConfig& config_;
    const ShadowLut& set_;
    const Vec3& light_pos_;
    int first_, end_;
};

}  // namespace rt

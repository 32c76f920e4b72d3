// Occluder culling for shadow rays: which shapes the rays from a point (or a box of points) to a
// disc light can hit, found through the BVH or among a smaller pool gathered before. The
// renderer's shadow query (lighting/shadow_query.h) tests only these; an empty answer means the
// point sees the whole light without a ray test.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "accel/culling.h"
#include "lighting/shadow_sampling.h"

namespace rt {

// A list of occluders as the shadow packets read it: planes (indices into Accel::planes) and
// bounded shapes (positions in Accel::bounded).
struct OccluderSpans {
    std::span<const std::uint32_t> planes, bounded;
    bool empty() const { return bounded.empty() && planes.empty(); }
};

// What can block the shadow rays from `origin` to a light's disc: the bounded shapes (positions
// in Accel::bounded) reaching into the cone toward the disc, and the planes cutting the rays'
// box. Empty means every sample is lit.
struct Occluders {
    std::vector<std::uint32_t> bounded;
    std::vector<std::uint32_t> planes;
    bool empty() const { return bounded.empty() && planes.empty(); }
    void clear() {
        bounded.clear();
        planes.clear();
    }
    operator OccluderSpans() const { return {planes, bounded}; }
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

// Whether `p` lies inside (or on) the bounded shape `prim`.
bool shape_contains(const Accel& accel, PrimId prim, const Vec3& p);

// Removes from `found` the shape a hit lies on when it provably blocks none of the segments from
// `origin` (the hit's shadow ray origin, `gap` above it) to a disc of radius `reach` around
// `light_pos`: the origin lies outside it and the disc, shrunk by the gap, wholly above the hit's
// tangent plane, below which the whole convex shape lies. A cylinder's or cone's bounds reach
// into the shadow rays of every point on it, and each such occluder costs a ray test per sample.
void drop_own_shape(const Accel& accel, PrimId prim, const Vec3& point, const Vec3& normal,
                    const Vec3& origin, double gap, const Vec3& light_pos, double reach, Occluders& found);

}  // namespace rt

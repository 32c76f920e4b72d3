// A packet of shadow rays from one origin (the samples of one pixel toward one light), stored
// lane by lane so that each occluder is tested against all of them in one SIMD loop.
#pragma once

#include <cstdint>

#include "accel/accel.h"

namespace rt {

struct ShadowPacket {
    static constexpr int kLanes = 16;

    // Unit directions and lengths of the rays; lanes at and beyond `count` are unused and
    // start blocked so they never count as open.
    alignas(64) double dx[kLanes], dy[kLanes], dz[kLanes], dist[kLanes];
    alignas(64) std::int64_t blocked[kLanes];
    Vec3 origin{0.0};
    int count = 0;

    // Blocked lanes among the first `count` (every lane counted once).
    int blocked_count() const;
    bool all_blocked() const { return blocked_count() == count; }
};

// Marks the rays of the packet that hit the shape. Each test runs the same arithmetic as the
// shape's intersect() with t in (0, dist], so a lane is blocked exactly when is_in_shadow
// would find its ray blocked.
void block_by_sphere(const SphereShape& s, ShadowPacket& p);
void block_by_plane(const PlaneShape& plane, ShadowPacket& p);
void block_by_cylinder(const CylinderShape& c, ShadowPacket& p);
void block_by_cone(const ConeShape& c, ShadowPacket& p);
void block_by_prim(const Accel& accel, PrimId prim, ShadowPacket& p);  // any kind

}  // namespace rt

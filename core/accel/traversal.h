// Rays through the acceleration structure: the nearest hit and any hit through the BVH (or a
// linear scan of a tiny scene), and the nearest hit among gathered candidates.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/accel.h"

namespace rt {

// Tests one primitive; `part` is set for capped shapes.
bool intersect_prim(const Accel& accel, PrimId prim, const Ray& ray, double t_min, double t_max, double& t,
                    ShapePart& part);

// Nearest hit with t_min < t <= t_max; ties at equal t go to the lowest PrimId::order(), so
// the BVH and a linear scan pick the same primitive.
bool closest_hit(const Accel& accel, const Ray& ray, double t_min, double t_max, Hit& hit);

// closest_hit for up to kPacketRays rays from one origin (a block of camera rays), hits[k] that of
// directions[k]: the same answers, found in one walk of the BVH for all of them, each node's box
// tested for every ray at once and each leaf's shapes by the rays whose own box test reached it.
// Bit k of the result: closest_hit's answer for ray k.
constexpr int kPacketRays = 16;
unsigned closest_hits(const Accel& accel, const Vec3& origin, const Vec3* directions, int count, double t_min,
                      double t_max, Hit* hits);

// Whether anything is hit with t_min < t <= t_max.
bool any_hit(const Accel& accel, const Ray& ray, double t_min, double t_max);

// closest_hit restricted to the bounded shapes at `candidates` (positions in `accel.bounded`)
// and the planes: the same answer as closest_hit for a ray whose candidates these are.
bool closest_hit_among(const Accel& accel, const std::vector<std::uint32_t>& candidates, const Ray& ray,
                       double t_min, double t_max, Hit& hit);

// The parts of the sphere and plane tests that depend only on a shared ray origin (the camera,
// for the primary rays of a tile), for the given candidates and for every plane. The sphere
// candidates are kept lane by lane, so that a ray tests them all in one SIMD loop.
struct OriginTerms {
    static constexpr std::size_t kLanes = 4;
    // Per sphere candidate, padded to whole blocks of kLanes: origin - centre, |f|^2 - r^2, r^2.
    std::vector<double> fx, fy, fz, c, radius_sq;
    std::vector<PrimId> spheres;  // the sphere candidates, in candidate order
    std::vector<PrimId> others;   // the other candidates, in candidate order
    std::vector<double> planes;
};
void compute_origin_terms(const Accel& accel, const std::vector<std::uint32_t>& candidates,
                          const Vec3& origin, OriginTerms& out);

// closest_hit_among for rays from the origin `terms` were computed for: the same answer.
bool closest_hit_among(const Accel& accel, const std::vector<std::uint32_t>& candidates,
                       const OriginTerms& terms, const Ray& ray, double t_min, double t_max, Hit& hit);

}  // namespace rt

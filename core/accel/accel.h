// The acceleration structure: the scene's shapes in intersection form, a BVH over the bounded
// ones, and the planes kept apart (they have no bounds and are tested linearly).
#pragma once

#include "accel/bvh.h"
#include "geometry/intersect.h"
#include "scene/scene.h"

#include <vector>

namespace rt {

// How traversal runs: through the BVH when the scene has more bounded shapes than a threshold
// (tiny scenes are cheaper by brute force), or always by brute force (for reference tests).
enum class AccelMode { automatic, brute_force };

struct Accel {
    std::vector<SphereShape> spheres;
    std::vector<PlaneShape> planes;
    std::vector<CylinderShape> cylinders;
    std::vector<ConeShape> cones;

    std::vector<PrimId> bounded;      // every sphere, cylinder and cone, in BVH leaf order
    std::vector<Aabb> bounded_boxes;  // their boxes, same order
    Bvh bvh;                          // its items are positions in `bounded`
    bool use_bvh = false;
};

// Above this many bounded shapes traversal goes through the BVH (measured with rt-render on the
// seed scenes: brute force wins below it).
constexpr std::size_t kBvhThreshold = 4;

Accel build_accel(const Scene& scene, AccelMode mode = AccelMode::automatic);

// Tests one primitive; `part` is set for capped shapes.
bool intersect_prim(const Accel& accel, PrimId prim, const Ray& ray, double t_min, double t_max, double& t,
                    ShapePart& part);

// Nearest hit with t_min < t <= t_max; ties at equal t go to the lowest PrimId::order(), so
// the BVH and brute force pick the same primitive.
bool closest_hit(const Accel& accel, const Ray& ray, double t_min, double t_max, Hit& hit);

// Whether anything is hit with t_min < t <= t_max.
bool any_hit(const Accel& accel, const Ray& ray, double t_min, double t_max);

// Positions in `accel.bounded` of the shapes whose boxes overlap `box` (appended to `out`).
void gather_overlapping(const Accel& accel, const Aabb& box, std::vector<std::uint32_t>& out);

}  // namespace rt

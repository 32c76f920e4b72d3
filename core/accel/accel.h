// The acceleration structure: the scene's shapes in intersection form, a BVH over the bounded
// ones, and the planes kept apart (they have no bounds and are tested linearly), and its build.
// Queries: accel/traversal.h (rays), accel/culling.h (what a cone or hull of rays may meet).
#pragma once

#include <cstdint>
#include <vector>

#include "accel/bvh.h"
#include "geometry/intersect.h"
#include "scene/scene.h"

namespace rt {

struct BoundingSphere {
    Vec3 center{0.0};
    double radius = 0.0;
};

// A BoundingSphere in floats, in half its bytes: rounded so that it holds the ball it was made
// from, and converted back to double exactly by the culling tests. A ball beyond float's range
// becomes the ball around everything (radius infinite).
struct FloatBall {
    float x = 0.0f, y = 0.0f, z = 0.0f, radius = 0.0f;

    FloatBall() = default;
    explicit FloatBall(const BoundingSphere& ball);
    BoundingSphere ball() const { return {Vec3(x, y, z), double(radius)}; }
    Aabb box() const {
        const Vec3 c(x, y, z);
        return {c - double(radius), c + double(radius)};
    }
    bool operator==(const FloatBall&) const = default;
};

// A bounded shape's PrimId in 4 bytes (its kind in the top 2 bits), for the list of every one;
// scene/scene.h's kMaxObjectsOfAKind keeps indices below 2^30.
class BoundedRef {
public:
    BoundedRef() = default;
    explicit BoundedRef(PrimId prim) : bits_((std::uint32_t(prim.kind) << kIndexBits) | prim.index) {}
    operator PrimId() const { return {ShapeKind(bits_ >> kIndexBits), bits_ & kIndexMask}; }

private:
    static constexpr int kIndexBits = 30;
    static constexpr std::uint32_t kIndexMask = (1u << kIndexBits) - 1;
    std::uint32_t bits_ = 0;
};

// What build_accel makes: everything, or the shapes alone, without the BVH and the bounded
// lists, for a renderer that brings its own acceleration structure (rt-bench's Embree backend):
// our queries then see the planes only.
enum class AccelMode { automatic, shapes_only };

struct Accel {
    std::vector<SphereShape> spheres;
    std::vector<PlaneShape> planes;
    std::vector<CylinderShape> cylinders;
    std::vector<ConeShape> cones;
    std::vector<double> plane_scales;  // largest |coordinate| of each plane's point, for rounding margins

    // The culling data, in floats (a million spheres keep about 100 bytes each, not 200).
    std::vector<BoundedRef> bounded;       // every sphere, cylinder and cone, in BVH leaf order
    std::vector<FloatBall> bounded_balls;  // balls around them, same order
    // The boxes of the cylinders and cones, by index; a sphere's box is its ball's.
    std::vector<FloatBox> cylinder_boxes, cone_boxes;
    Bvh bvh;  // a leaf's items are positions in `bounded` (its `items` list is dropped)
    std::vector<FloatBall> node_balls;  // around each BVH node's box, for cone culling
    bool use_bvh = false;  // traverse the BVH (else scan `bounded` linearly: tiny scenes are cheaper so)
};

// Calls f(shape) with the shape `prim` names and returns what f returns: code over every kind of
// shape is written once (f overloaded, or generic), and compiles to the switch it replaces.
template <class F>
decltype(auto) with_shape(const Accel& accel, PrimId prim, F&& f) {
    switch (prim.kind) {
        case ShapeKind::sphere:
            return f(accel.spheres[prim.index]);
        case ShapeKind::plane:
            return f(accel.planes[prim.index]);
        case ShapeKind::cylinder:
            return f(accel.cylinders[prim.index]);
        case ShapeKind::cone:
            break;
    }
    return f(accel.cones[prim.index]);
}

// The same for a bounded shape (a sphere, cylinder or cone: never a plane), for f that has no
// plane case.
template <class F>
decltype(auto) with_bounded_shape(const Accel& accel, PrimId prim, F&& f) {
    if (prim.kind == ShapeKind::sphere) return f(accel.spheres[prim.index]);
    if (prim.kind == ShapeKind::cylinder) return f(accel.cylinders[prim.index]);
    return f(accel.cones[prim.index]);
}

// Above this many bounded shapes, candidates are gathered and rays traversed through the BVH
// rather than a linear scan. Measured with callgrind at 480x300 on seed scenes: with 3-4 shapes
// the scan is 0.1-0.3% cheaper, with 5-6 shapes the BVH is 2-3% cheaper, with 20 spheres they are
// within 1%; beyond that the BVH wins by its log-time gathers.
constexpr std::size_t kBvhThreshold = 4;

Accel build_accel(const Scene& scene, AccelMode mode = AccelMode::automatic);
// build_accel in its two steps, for a caller that frees the scene in between (prepare_scene of a
// scene it owns): the shapes (all AccelMode::shapes_only has), then the BVH and culling data.
Accel accel_shapes(const Scene& scene);
void build_culling(Accel& accel);

// What build_accel stores per bounded shape and per node (rounded to floats), computed from the
// shapes: a shape's padded box and enclosing sphere, the sphere around a node's box, a plane's
// rounding scale. accel/refit.h recomputes them after an edit.
Aabb bounds_of(const Accel& accel, PrimId prim);
BoundingSphere bounding_sphere(const Accel& accel, PrimId prim);
BoundingSphere node_sphere(const Aabb& box);
double plane_scale(const Plane& plane);

}  // namespace rt

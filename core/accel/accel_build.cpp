#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "accel/accel.h"
#include "base/fork_join.h"
#include "base/fresh_memory.h"

namespace rt {
namespace {

template <class Object, class Shape>
void make_shapes(const std::vector<Object>& objects, std::vector<Shape>& shapes, int threads) {
    reserve_fresh(shapes, objects.size());
    shapes.resize(objects.size());
    for_each_slice(objects.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) shapes[i] = make_shape(objects[i]);
    });
}

// Spheres enclosing each shape, padded like the boxes (relative 1e-9).
BoundingSphere padded(Vec3 center, double radius) {
    const double scale = std::max({std::abs(center.x), std::abs(center.y), std::abs(center.z)}) + radius;
    return {center, radius + scale * 1e-9};
}

BoundingSphere padded_sphere(const SphereShape& s) {
    return padded(s.center, s.radius);
}
BoundingSphere padded_sphere(const CylinderShape& c) {
    return padded(c.center, std::sqrt(c.half_height * c.half_height + c.radius_sq));
}
BoundingSphere padded_sphere(const ConeShape& c) {
    const double h = c.height * 0.5;
    return padded(c.center, std::sqrt(h * h + c.radius_sq));
}

}  // namespace

Aabb bounds_of(const Accel& accel, PrimId prim) {
    return with_bounded_shape(accel, prim, [](const auto& shape) { return bounds_of(shape); });
}

BoundingSphere bounding_sphere(const Accel& accel, PrimId prim) {
    return with_bounded_shape(accel, prim, [](const auto& shape) { return padded_sphere(shape); });
}

FloatBall::FloatBall(const BoundingSphere& b) {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    const double limit = std::numeric_limits<float>::max();
    const Vec3& c = b.center;
    if (!(std::abs(c.x) <= limit && std::abs(c.y) <= limit && std::abs(c.z) <= limit)) {
        radius = kInf;  // centred at 0
        return;
    }
    x = float(c.x), y = float(c.y), z = float(c.z);
    // The rounded centre moved by at most the sum of its components' shifts (each exact in double);
    // the factor covers the three roundings of the sum and its own.
    const double shift = (std::abs(c.x - double(x)) + std::abs(c.y - double(y))) + std::abs(c.z - double(z));
    radius = round_up((b.radius + shift) * (1.0 + 0x1p-50));
}

BoundingSphere node_sphere(const Aabb& box) {
    return {box.center(), 0.5 * glm::length(box.hi - box.lo)};
}

double plane_scale(const Plane& plane) {
    return std::max({std::abs(plane.point.x), std::abs(plane.point.y), std::abs(plane.point.z)});
}

Accel build_accel(const Scene& scene, AccelMode mode) {
    Accel a = accel_shapes(scene);
    if (mode == AccelMode::automatic) build_culling(a);
    return a;
}

Accel accel_shapes(const Scene& scene) {
    Accel a;
    // Every loop over the objects runs on all threads.
    const int threads = available_threads();
    make_shapes(scene.spheres, a.spheres, threads);
    make_shapes(scene.planes, a.planes, threads);
    make_shapes(scene.cylinders, a.cylinders, threads);
    make_shapes(scene.cones, a.cones, threads);
    reserve_fresh(a.plane_scales, scene.planes.size());
    for (const auto& p : scene.planes) a.plane_scales.push_back(plane_scale(p));
    return a;
}

void build_culling(Accel& a) {
    const int threads = available_threads();
    // The bounded shapes numbered spheres first, then cylinders, then cones.
    const std::size_t n_spheres = a.spheres.size(), n_cylinders = a.cylinders.size();
    const std::size_t count = n_spheres + n_cylinders + a.cones.size();
    auto prim_of = [&](std::size_t i) -> PrimId {
        if (i < n_spheres) return {ShapeKind::sphere, std::uint32_t(i)};
        if (i < n_spheres + n_cylinders) return {ShapeKind::cylinder, std::uint32_t(i - n_spheres)};
        return {ShapeKind::cone, std::uint32_t(i - n_spheres - n_cylinders)};
    };
    Bvh bvh = build_bvh(
        count, [&](std::uint32_t i) { return bounds_of(a, prim_of(i)); }, 4, threads);
    // Store shapes in leaf order so that a leaf's items are contiguous in memory.
    reserve_fresh(a.bounded, count);
    reserve_fresh(a.bounded_balls, count);
    a.bounded.resize(count);
    a.bounded_balls.resize(count);
    // The shapes are read in leaf order, all over memory, so each is fetched 16 items ahead
    // (perf, a million spheres: this loop took 20% of build_accel's samples, now 4%).
    constexpr std::size_t kAhead = 16;
    auto shape_address = [&](PrimId prim) {
        return with_bounded_shape(a, prim, [](const auto& shape) -> const void* { return &shape; });
    };
    for_each_slice(count, threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            if (i + kAhead < end) __builtin_prefetch(shape_address(prim_of(bvh.items[i + kAhead])));
            a.bounded[i] = BoundedRef(prim_of(bvh.items[i]));
            a.bounded_balls[i] = FloatBall(bounding_sphere(a, a.bounded[i]));
        }
    });
    std::vector<std::uint32_t>().swap(bvh.items);  // a leaf's items are now positions in `bounded`
    reserve_fresh(a.node_balls, bvh.nodes.size());
    a.node_balls.resize(bvh.nodes.size());
    for_each_slice(bvh.nodes.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            a.node_balls[i] = FloatBall(node_sphere(bvh.nodes[i].box.aabb()));
    });
    for (const CylinderShape& c : a.cylinders) a.cylinder_boxes.push_back(FloatBox(bounds_of(c)));
    for (const ConeShape& c : a.cones) a.cone_boxes.push_back(FloatBox(bounds_of(c)));
    a.bvh = std::move(bvh);
    a.use_bvh = a.bounded.size() > kBvhThreshold;
}

}  // namespace rt

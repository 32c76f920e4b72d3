// The acceleration structure: the scene's shapes in intersection form, a BVH over the bounded
// ones, and the planes kept apart (they have no bounds and are tested linearly).
#pragma once

#include <cstdint>
#include <vector>

#include "accel/bvh.h"
#include "geometry/intersect.h"
#include "geometry/lanes.h"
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

// A cone of rays from one apex (the rays of a tile, or shadow rays toward a disc light), no
// longer than max_distance.
struct RayCone {
    Vec3 apex{0.0};
    Vec3 axis{0.0, 0.0, 1.0};  // unit
    double cos_angle = 1.0;    // of the half angle, which is below pi / 2
    double sin_angle = 0.0;
    double max_distance = kInfinity;
};

// The cone around `count` unit directions from `apex`, widened by a margin for rounding; false
// when they spread too far (half angle near pi / 2) for a cone to help.
bool make_ray_cone(const Vec3& apex, const Vec3* directions, int count, double max_distance, RayCone& cone);

// The cone from `apex` that holds the ball of radius `radius` around `center` (and every ray
// from the apex to a point of it), widened by the same margin; false when it is too wide.
bool make_ray_cone_to_ball(const Vec3& apex, const Vec3& center, double radius, RayCone& cone);

// Above this many bounded shapes, candidates are gathered and rays traversed through the BVH
// rather than a linear scan. Measured with callgrind at 480x300 on seed scenes: with 3-4 shapes
// the scan is 0.1-0.3% cheaper, with 5-6 shapes the BVH is 2-3% cheaper, with 20 spheres they are
// within 1%; beyond that the BVH wins by its log-time gathers.
constexpr std::size_t kBvhThreshold = 4;

Accel build_accel(const Scene& scene, AccelMode mode = AccelMode::automatic);

// What build_accel stores per bounded shape and per node (rounded to floats), computed from the
// shapes: a shape's padded box and enclosing sphere, the sphere around a node's box, a plane's
// rounding scale. accel/refit.h recomputes them after an edit.
Aabb bounds_of(const Accel& accel, PrimId prim);
BoundingSphere bounding_sphere(const Accel& accel, PrimId prim);
BoundingSphere node_sphere(const Aabb& box);
double plane_scale(const Plane& plane);

// Tests one primitive; `part` is set for capped shapes.
bool intersect_prim(const Accel& accel, PrimId prim, const Ray& ray, double t_min, double t_max, double& t,
                    ShapePart& part);

// Nearest hit with t_min < t <= t_max; ties at equal t go to the lowest PrimId::order(), so
// the BVH and a linear scan pick the same primitive.
bool closest_hit(const Accel& accel, const Ray& ray, double t_min, double t_max, Hit& hit);

// Whether anything is hit with t_min < t <= t_max.
bool any_hit(const Accel& accel, const Ray& ray, double t_min, double t_max);

// Positions in `accel.bounded` of the shapes whose bounding spheres reach into `cone` and whose
// boxes overlap `within` (appended to `out`): the only shapes a ray inside both can hit. False,
// with `out` incomplete, if there are more than `limit`.
bool gather_in_cone(const Accel& accel, const RayCone& cone, const Aabb& within,
                    std::vector<std::uint32_t>& out, std::size_t limit = SIZE_MAX);

// Whether the ball reaches into the cone (conservatively: it may lie just beyond its length).
bool reaches_into(const RayCone& cone, const BoundingSphere& ball);

// The convex hull of two balls: every segment from a point of one to a point of the other (the
// shadow rays from a group of points to a disc light lie in the hull of their ball and the light's).
struct BallHull {
    BoundingSphere a, b;
};

// Whether balls may reach into a hull (conservatively: one may lie just beside it), with the
// hull's terms computed once. The hull is the union of the balls of radius
// r(s) = ra + (rb - ra) s around a + (b - a) s, s in [0, 1]. With L = |b - a|, t and h the
// projection of a ball's centre q on the axis (as a fraction of L) and its distance from it,
// and sin(alpha) = (rb - ra) / L, Cauchy-Schwarz gives |q - c(s)| >= h cos(alpha) + (rb - ra)(s - t)
// for every s, so a ball of radius R reaches the hull only if h cos(alpha) <= ra + (rb - ra) t + R:
// its distance to the hull's tangent cone. The capsule of the larger radius bounds the ends.
class HullTest {
public:
    explicit HullTest(const BallHull& hull);
    bool reaches(const BoundingSphere& ball) const {
        return reaches(ball.center.x, ball.center.y, ball.center.z, ball.radius);
    }
    bool reaches(double x, double y, double z, double radius) const;
    // Four balls at once, stored lane by lane.
    Mask4 reaches(Lanes4 x, Lanes4 y, Lanes4 z, Lanes4 radius) const;

private:
    static double clamp01(double t) { return std::min(std::max(t, 0.0), 1.0); }
    static Lanes4 clamp01(Lanes4 t) {
        const Mask4 bits = Mask4(t) & (t > 0.0);  // +0 where t <= 0 (or NaN)
        const Mask4 above = Lanes4(bits) > 1.0;
        return Lanes4((bits & ~above) | (Mask4(Lanes4{} + 1.0) & above));
    }
    // The same arithmetic for one ball (T = double) or four (T = Lanes4).
    template <class T>
    auto test(T x, T y, T z, T radius) const {
        const T qx = x - a_.x, qy = y - a_.y, qz = z - a_.z;
        const T t = (qx * to_fraction_.x + qy * to_fraction_.y) + qz * to_fraction_.z;
        const T s = clamp01(t);
        const T nx = qx - ab_.x * s, ny = qy - ab_.y * s, nz = qz - ab_.z * s;
        const T ox = qx - ab_.x * t, oy = qy - ab_.y * t, oz = qz - ab_.z * t;
        const T wide = wide_ + radius, reach = ra_ + delta_ * t + radius;
        return ((nx * nx + ny * ny) + nz * nz <= wide * wide) & (reach >= 0.0) &
               (((ox * ox + oy * oy) + oz * oz) * cos_sq_ <= reach * reach);
    }

    Vec3 a_, ab_, to_fraction_;
    double ra_, delta_, wide_, cos_sq_;
};

inline bool HullTest::reaches(double x, double y, double z, double radius) const {
    return test(x, y, z, radius);
}
inline Mask4 HullTest::reaches(Lanes4 x, Lanes4 y, Lanes4 z, Lanes4 radius) const {
    return test(x, y, z, radius);
}

// Whether the box the culling tests use for the shape at position `pos` of `accel.bounded`
// overlaps `box`: a cylinder's or cone's own box, a sphere's ball's (it holds bounds_of's box).
bool bounded_box_overlaps(const Accel& accel, std::uint32_t pos, const Aabb& box);

// A box that holds everything.
inline Aabb everywhere() {
    return Aabb{Vec3(-kInfinity), Vec3(kInfinity)};
}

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

// Positions in `accel.bounded` of the shapes whose boxes overlap `box` (appended to `out`);
// false, with `out` incomplete, if there are more than `limit`.
bool gather_overlapping(const Accel& accel, const Aabb& box, std::vector<std::uint32_t>& out,
                        std::size_t limit = SIZE_MAX);

// gather_overlapping restricted to the shapes whose bounding spheres reach into `hull`: far
// fewer than the box holds when the hull runs diagonally through it.
bool gather_in_hull(const Accel& accel, const BallHull& hull, const Aabb& box,
                    std::vector<std::uint32_t>& out, std::size_t limit = SIZE_MAX);

}  // namespace rt

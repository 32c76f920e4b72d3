// Culling: which bounded shapes a cone of rays (a tile's camera rays, a point's shadow rays)
// or the hull of a group of points and a disc light may meet, gathered through the BVH with
// conservative ball and box tests.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "accel/accel.h"
#include "geometry/lanes.h"

namespace rt {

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

// Positions in `accel.bounded` of the shapes whose boxes overlap `box` (appended to `out`);
// false, with `out` incomplete, if there are more than `limit`.
bool gather_overlapping(const Accel& accel, const Aabb& box, std::vector<std::uint32_t>& out,
                        std::size_t limit = SIZE_MAX);

// gather_overlapping restricted to the shapes whose bounding spheres reach into `hull`: far
// fewer than the box holds when the hull runs diagonally through it.
bool gather_in_hull(const Accel& accel, const BallHull& hull, const Aabb& box,
                    std::vector<std::uint32_t>& out, std::size_t limit = SIZE_MAX);

}  // namespace rt

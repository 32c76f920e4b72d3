// Shadow packets: every lane of block_by_cylinder and block_by_cone is blocked exactly when the
// scalar intersect() finds a hit in (0, dist] on the same ray (the reference's is_in_shadow).
#include <gtest/gtest.h>

#include <random>

#include "geometry/bounds.h"
#include "geometry/intersect.h"
#include "lighting/shadow_ray_packet.h"

namespace rt {
namespace {

// Packs `rays` (unit directions and lengths from one origin) into a packet, runs `block` on it
// and checks each lane against `scalar_hit`.
template <class Block, class Scalar>
int check_packet(const Vec3& origin, const std::vector<std::pair<Vec3, double>>& rays, Block block,
                 Scalar scalar_hit) {
    int hits = 0;
    for (std::size_t start = 0; start < rays.size(); start += ShadowPacket::kLanes) {
        ShadowPacket p;
        p.origin = origin;
        p.count = int(std::min<std::size_t>(ShadowPacket::kLanes, rays.size() - start));
        for (int i = 0; i < ShadowPacket::kLanes; ++i) {
            const bool used = i < p.count;
            const Vec3 d = used ? rays[start + std::size_t(i)].first : Vec3(1.0);
            p.dx[i] = d.x, p.dy[i] = d.y, p.dz[i] = d.z;
            p.dist[i] = used ? rays[start + std::size_t(i)].second : 1.0;
            p.blocked[i] = used ? 0 : 1;
        }
        block(p);
        for (int i = 0; i < p.count; ++i) {
            const auto& [d, dist] = rays[start + std::size_t(i)];
            const bool expected = scalar_hit(Ray{origin, d}, dist);
            EXPECT_EQ(p.blocked[i] != 0, expected)
                << "origin " << origin.x << "," << origin.y << "," << origin.z << " dir " << d.x << "," << d.y
                << "," << d.z << " dist " << dist;
            hits += expected;
        }
    }
    return hits;
}

// Rays from `origin`: random directions and lengths, the axis both ways, and rays aimed at
// `targets` (points on the surface: rims, the apex) ending before, on and after them.
std::vector<std::pair<Vec3, double>> rays_from(const Vec3& origin, const std::vector<Vec3>& targets,
                                               const Vec3& axis, std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> len(0.01, 20.0);
    std::vector<std::pair<Vec3, double>> rays;
    for (int i = 0; i < 200; ++i) rays.push_back({glm::normalize(Vec3(g(rng), g(rng), g(rng))), len(rng)});
    rays.push_back({axis, 10.0});
    rays.push_back({-axis, 10.0});
    for (const Vec3& t : targets) {
        const Vec3 to = t - origin;
        const double l = glm::length(to);
        if (!(l > 0.0)) continue;
        for (double k : {0.5, 1.0, 1.0 + 1e-12, 2.0}) rays.push_back({to / l, l * k});
    }
    return rays;
}

// Checks `block` (a packet test against `shape`) lane by lane against intersect(shape) on the rays
// `rays_for(origin)` from each origin, and that both answers occur often.
template <class Shape, class Block, class Rays>
void expect_lanes_match(const Shape& shape, const std::vector<Vec3>& origins, Rays rays_for, Block block) {
    int hits = 0, rays = 0;
    for (const Vec3& o : origins) {
        const std::vector<std::pair<Vec3, double>> r = rays_for(o);
        rays += int(r.size());
        hits += check_packet(
            o, r, [&](ShadowPacket& p) { block(shape, p); },
            [&](const Ray& ray, double dist) {
                double t;
                ShapePart part;
                return intersect(shape, ray, 0.0, dist, t, part);
            });
    }
    EXPECT_GT(hits, rays / 10);
    EXPECT_LT(hits, rays - rays / 10);
}

TEST(ShadowPacket, CylinderLanesMatchTheScalarTest) {
    std::mt19937_64 rng(7);
    const Vec3 axis = glm::normalize(Vec3(1.0, 0.5, 0.4));
    const CylinderShape c = make_shape(Cylinder{Vec3(1.0, 2.0, -1.0), axis, 3.0, 4.0, {}, {}});
    const Vec3 side = glm::normalize(glm::cross(axis, Vec3(0, 0, 1)));
    const std::vector<Vec3> targets = {c.center + axis * 2.0 + side * 1.5, c.center - axis * 2.0 - side * 1.5,
                                       c.center + side * 1.5, c.center + axis * 2.0};
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::vector<Vec3> origins = {c.center, c.center + side * 1.5 + axis * 3.0, c.center + axis * 2.0,
                                 c.center + side * 4.0};
    for (int i = 0; i < 40; ++i) origins.push_back(c.center + Vec3(u(rng), u(rng), u(rng)));
    expect_lanes_match(
        c, origins, [&](const Vec3& o) { return rays_from(o, targets, axis, rng); },
        [](const CylinderShape& s, ShadowPacket& p) { block_by_cylinder(s, p); });
}

TEST(ShadowPacket, ConeLanesMatchTheScalarTest) {
    std::mt19937_64 rng(11);
    const Vec3 axis = glm::normalize(Vec3(0.3, 1.0, 0.0));
    const ConeShape c = make_shape(Cone{Vec3(-1.0, 2.0, 3.0), axis, 4.0, 3.0, {}, {}});
    const Vec3 side = glm::normalize(glm::cross(axis, Vec3(0, 0, 1)));
    const Vec3 rim = c.apex - axis * c.height + side * c.radius;
    const std::vector<Vec3> targets = {c.apex, rim, c.apex - axis * c.height - side * c.radius,
                                       c.apex - axis * (0.5 * c.height) + side * (0.5 * c.radius)};
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    // The apex, a point on the side's line beyond the apex (its rays along the line give a = 0), the
    // base's centre, and random points.
    std::vector<Vec3> origins = {c.apex, c.apex + (c.apex - rim) * 0.5, c.apex - axis * c.height};
    for (int i = 0; i < 40; ++i) origins.push_back(c.center + Vec3(u(rng), u(rng), u(rng)));
    const auto rays_for = [&](const Vec3& o) {
        auto r = rays_from(o, targets, axis, rng);
        r.push_back({glm::normalize(rim - c.apex), 10.0});  // along the side's line
        return r;
    };
    expect_lanes_match(c, origins, rays_for,
                       [](const ConeShape& s, ShadowPacket& p) { block_by_cone(s, p); });
}

}  // namespace
}  // namespace rt

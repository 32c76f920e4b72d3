#include "embree_backend.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/fork_join.h"
#include "embree_float.h"
#include "geometry/bounds.h"
#include "geometry/lanes.h"
#include "lighting/lighting.h"
#include "lighting/lighting_utils.h"
#include "lighting/shadow_calc.h"
#include "render/render.h"

namespace rtbench {
namespace {

constexpr int kPacket = 16;                                      // rays per rtcIntersect16 and rtcOccluded16
constexpr int kBlock = 4;                                        // camera rays of 4 x 4 pixels make a packet
constexpr rt::PrimId kNoPrim{rt::ShapeKind::cone, 0xffffffffu};  // loses every tie, as in our search

// The next float up from a finite one (std::nextafter without the library call).
float next_up(float f) {
    if (f == 0.0f) return std::numeric_limits<float>::denorm_min();
    const auto bits = std::bit_cast<std::uint32_t>(f);
    return std::bit_cast<float>(f > 0.0f ? bits + 1 : bits - 1);
}

// Floats on the outer side of a double, for boxes that hold what the double box holds and ray
// lengths that reach as far as the double ones.
float above(double v) {
    const float f = float(v);
    return double(f) < v && std::isfinite(f) ? next_up(f) : f;
}
float below(double v) {
    return -above(-v);
}
// above() for a length (positive and finite), without a branch: a ray's length is as often
// rounded down as up.
float above_length(double v) {
    const float f = float(v);
    return std::bit_cast<float>(std::bit_cast<std::uint32_t>(f) + std::uint32_t(double(f) < v));
}

// One geometry: the shapes of one kind. Embree's float rays stray from our double ones by a few
// float ulps of the coordinates, so the boxes it culls with are grown by `pad` (a millionth of
// the scene's coordinate scale, several times that) and the callbacks test the exact rays.
struct ShapeSet {
    const rt::Accel* accel = nullptr;
    rt::ShapeKind kind = rt::ShapeKind::sphere;
    double pad = 0.0;
};

// The exact rays behind Embree's float ones, read by the callbacks. RTCIntersectContext comes
// first: Embree hands its address back.
struct PrimaryContext {
    RTCIntersectContext base;
    rt::Ray ray[kPacket];
    rt::Hit hit[kPacket];
};

struct ShadowContext {
    RTCIntersectContext base;
    rt::Vec3 origin;
    rt::Vec3 direction[kPacket];
    double distance[kPacket];
};

void bounds_callback(const RTCBoundsFunctionArguments* args) {
    const ShapeSet& set = *static_cast<const ShapeSet*>(args->geometryUserPtr);
    const rt::Accel& a = *set.accel;
    const unsigned i = args->primID;
    const rt::Aabb box = set.kind == rt::ShapeKind::sphere     ? rt::bounds_of(a.spheres[i])
                         : set.kind == rt::ShapeKind::cylinder ? rt::bounds_of(a.cylinders[i])
                                                               : rt::bounds_of(a.cones[i]);
    RTCBounds& out = *args->bounds_o;
    out.lower_x = below(box.lo.x - set.pad), out.lower_y = below(box.lo.y - set.pad);
    out.lower_z = below(box.lo.z - set.pad);
    out.upper_x = above(box.hi.x + set.pad), out.upper_y = above(box.hi.y + set.pad);
    out.upper_z = above(box.hi.z + set.pad);
}

// The sphere test written out for the callbacks, on the exact ray: the arithmetic of
// geometry/intersect.h's intersect_from in the same order (so the same bits: the images equal
// ours), inlined into the callback. The nearest root in (0, t_max], or false.
inline bool hit_sphere(const rt::SphereShape& s, const rt::Vec3& o, const rt::Vec3& d, double t_max,
                       double& t) {
    const double fx = o.x - s.center.x, fy = o.y - s.center.y, fz = o.z - s.center.z;
    const double a = (d.x * d.x + d.y * d.y) + d.z * d.z;
    const double b = (fx * d.x + fy * d.y) + fz * d.z;
    const double c = ((fx * fx + fy * fy) + fz * fz) - s.radius_sq;
    if (c > 0.0 && b > 0.0) return false;  // outside and moving away
    const double k = b / a;
    const double lx = fx - d.x * k, ly = fy - d.y * k, lz = fz - d.z * k;
    const double disc = a * (s.radius_sq - ((lx * lx + ly * ly) + lz * lz));
    if (!(disc >= 0.0)) return false;
    if (a == 0.0) {  // a zero direction: the rare linear case, as our test solves it
        double roots[2];
        const int n = rt::solve_half_quadratic(a, b, c, disc, roots);
        for (int i = 0; i < n; ++i) {
            if (roots[i] > 0.0 && roots[i] <= t_max) return t = roots[i], true;
        }
        return false;
    }
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    double r0 = 0.0, r1 = 0.0;
    if (q != 0.0) {
        r0 = q / a, r1 = c / q;
        if (r0 > r1) std::swap(r0, r1);
    }
    if (r0 > 0.0 && r0 <= t_max) return t = r0, true;
    if (r1 > 0.0 && r1 <= t_max) return t = r1, true;
    return false;
}

void sphere_intersect_callback(const RTCIntersectFunctionNArguments* args) {
    const ShapeSet& set = *static_cast<const ShapeSet*>(args->geometryUserPtr);
    auto& context = *reinterpret_cast<PrimaryContext*>(args->context);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    const rt::SphereShape& sphere = set.accel->spheres[args->primID];
    const rt::PrimId prim{rt::ShapeKind::sphere, args->primID};
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const unsigned lane = RTCRayN_id(rays, args->N, i);
        rt::Hit& hit = context.hit[lane];
        double t = 0.0;
        if (!hit_sphere(sphere, context.ray[lane].origin, context.ray[lane].direction, hit.t, t) ||
            !hit.closer(t, prim))
            continue;
        hit.t = t;
        hit.prim = prim;
        hit.part = rt::ShapePart::side;
        RTCRayN_tfar(rays, args->N, i) = above(t);  // Embree culls beyond it; our record decides
    }
}

void sphere_occluded_callback(const RTCOccludedFunctionNArguments* args) {
    const ShapeSet& set = *static_cast<const ShapeSet*>(args->geometryUserPtr);
    const auto& context = *reinterpret_cast<const ShadowContext*>(args->context);
    const rt::SphereShape& sphere = set.accel->spheres[args->primID];
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const unsigned lane = RTCRayN_id(args->ray, args->N, i);
        double t = 0.0;
        if (hit_sphere(sphere, context.origin, context.direction[lane], context.distance[lane], t))
            RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
    }
}

// Cylinders and cones: our intersection routines (no seed scene has enough of them to matter).
void intersect_callback(const RTCIntersectFunctionNArguments* args) {
    const ShapeSet& set = *static_cast<const ShapeSet*>(args->geometryUserPtr);
    auto& context = *reinterpret_cast<PrimaryContext*>(args->context);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    const rt::PrimId prim{set.kind, args->primID};
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const unsigned lane = RTCRayN_id(rays, args->N, i);
        rt::Hit& hit = context.hit[lane];
        double t = 0.0;
        rt::ShapePart part = rt::ShapePart::side;
        if (!rt::intersect_prim(*set.accel, prim, context.ray[lane], 0.0, hit.t, t, part) ||
            !hit.closer(t, prim))
            continue;
        hit.t = t;
        hit.prim = prim;
        hit.part = part;
        RTCRayN_tfar(rays, args->N, i) = above(t);
    }
}

void occluded_callback(const RTCOccludedFunctionNArguments* args) {
    const ShapeSet& set = *static_cast<const ShapeSet*>(args->geometryUserPtr);
    const auto& context = *reinterpret_cast<const ShadowContext*>(args->context);
    const rt::PrimId prim{set.kind, args->primID};
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const unsigned lane = RTCRayN_id(args->ray, args->N, i);
        double t = 0.0;
        rt::ShapePart part = rt::ShapePart::side;
        if (rt::intersect_prim(*set.accel, prim, {context.origin, context.direction[lane]}, 0.0,
                               context.distance[lane], t, part))
            RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
    }
}

// Up to 16 rays in Embree's floats, lane by lane, and (for camera rays) what Embree hit.
struct FloatRays {
    alignas(64) int valid[kPacket];
    alignas(64) float ox[kPacket], oy[kPacket], oz[kPacket];
    alignas(64) float dx[kPacket], dy[kPacket], dz[kPacket], tfar[kPacket];
    alignas(64) unsigned geom[kPacket], prim[kPacket];
};

// Embree's packet types and calls of one width, and by width.
template <class RayN, class RayHitN, auto Intersect, auto Occluded>
struct PacketCallsOf {
    using Ray = RayN;
    using RayHit = RayHitN;
    static constexpr auto intersect = Intersect;
    static constexpr auto occluded = Occluded;
};
template <int N>
struct PacketCalls;
template <>
struct PacketCalls<4> : PacketCallsOf<RTCRay4, RTCRayHit4, rtcIntersect4, rtcOccluded4> {};
template <>
struct PacketCalls<8> : PacketCallsOf<RTCRay8, RTCRayHit8, rtcIntersect8, rtcOccluded8> {};
template <>
struct PacketCalls<16> : PacketCallsOf<RTCRay16, RTCRayHit16, rtcIntersect16, rtcOccluded16> {};

// Lanes [from, from + N) of `in` into a packet's rays (N-wide struct of arrays).
template <class RayN, int N>
void fill_packet(RayN& r, const FloatRays& in, int from) {
    for (int k = 0; k < N; ++k) {
        const int lane = from + k;
        r.org_x[k] = in.ox[lane], r.org_y[k] = in.oy[lane], r.org_z[k] = in.oz[lane];
        r.dir_x[k] = in.dx[lane], r.dir_y[k] = in.dy[lane], r.dir_z[k] = in.dz[lane];
        r.tnear[k] = 0.0f, r.tfar[k] = in.tfar[lane], r.time[k] = 0.0f;
        r.mask[k] = 0xffffffffu, r.id[k] = unsigned(lane), r.flags[k] = 0;
    }
}

void fill_ray(RTCRay& r, const FloatRays& in, int lane) {
    r.org_x = in.ox[lane], r.org_y = in.oy[lane], r.org_z = in.oz[lane];
    r.dir_x = in.dx[lane], r.dir_y = in.dy[lane], r.dir_z = in.dz[lane];
    r.tnear = 0.0f, r.tfar = in.tfar[lane], r.time = 0.0f;
    r.mask = 0xffffffffu, r.id = unsigned(lane), r.flags = 0;
}

// Nearest hits of the valid lanes of `rays` (their tfar, geom and prim on return) in calls of N.
template <int N>
void intersect_packets(RTCScene scene, RTCIntersectContext* context, FloatRays& rays) {
    using Calls = PacketCalls<N>;
    for (int from = 0; from < kPacket; from += N) {
        alignas(64) typename Calls::RayHit rh;
        fill_packet<decltype(rh.ray), N>(rh.ray, rays, from);
        for (int k = 0; k < N; ++k) rh.hit.geomID[k] = rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        Calls::intersect(rays.valid + from, scene, context, &rh);
        for (int k = 0; k < N; ++k) {
            rays.tfar[from + k] = rh.ray.tfar[k];
            rays.geom[from + k] = rh.hit.geomID[k], rays.prim[from + k] = rh.hit.primID[k];
        }
    }
}

// The same in calls of `width` rays: 16, 8 or 4 (packets), 1 (single rays) or 0 (a stream).
void intersect_rays(int width, RTCScene scene, RTCIntersectContext* context, FloatRays& rays) {
    switch (width) {
        case 16:
            return intersect_packets<16>(scene, context, rays);
        case 8:
            return intersect_packets<8>(scene, context, rays);
        case 4:
            return intersect_packets<4>(scene, context, rays);
        default:
            break;
    }
    RTCRayHit stream[kPacket];
    int lanes[kPacket], m = 0;
    for (int lane = 0; lane < kPacket; ++lane) {
        if (rays.valid[lane] != -1) continue;
        RTCRayHit& rh = stream[m];
        fill_ray(rh.ray, rays, lane);
        rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        if (width == 1) rtcIntersect1(scene, context, &rh);
        lanes[m++] = lane;
    }
    if (width == 0 && m > 0) rtcIntersect1M(scene, context, stream, unsigned(m), sizeof(RTCRayHit));
    for (int i = 0; i < m; ++i) {
        rays.tfar[lanes[i]] = stream[i].ray.tfar;
        rays.geom[lanes[i]] = stream[i].hit.geomID, rays.prim[lanes[i]] = stream[i].hit.primID;
    }
}

// Whether each valid lane of the first `count` of `rays` is blocked (its tfar -inf on return).
template <int N>
void occluded_packets(RTCScene scene, RTCIntersectContext* context, FloatRays& rays, int count) {
    using Calls = PacketCalls<N>;
    for (int from = 0; from < count; from += N) {
        alignas(64) typename Calls::Ray r;
        fill_packet<decltype(r), N>(r, rays, from);
        Calls::occluded(rays.valid + from, scene, context, &r);
        for (int k = 0; k < N; ++k) rays.tfar[from + k] = r.tfar[k];
    }
}

void occluded_rays(int width, RTCScene scene, RTCIntersectContext* context, FloatRays& rays, int count) {
    switch (width) {
        case 16:
            return occluded_packets<16>(scene, context, rays, count);
        case 8:
            return occluded_packets<8>(scene, context, rays, count);
        case 4:
            return occluded_packets<4>(scene, context, rays, count);
        default:
            break;
    }
    RTCRay stream[kPacket];
    int lanes[kPacket], m = 0;
    for (int lane = 0; lane < count; ++lane) {
        if (rays.valid[lane] != -1) continue;
        fill_ray(stream[m], rays, lane);
        if (width == 1) rtcOccluded1(scene, context, &stream[m]);
        lanes[m++] = lane;
    }
    if (width == 0 && m > 0) rtcOccluded1M(scene, context, stream, unsigned(m), sizeof(RTCRay));
    for (int i = 0; i < m; ++i) rays.tfar[lanes[i]] = stream[i].tfar;
}

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Where shadow sample `i` lies: shadow_sample_position, written out for the seed sampler (a
// disc in world XY, no per-point frame: what the independent Embree reference in docs/performance.md used),
// whose placement it repeats (BenchEmbree.ImagesEqualOurs in tests/test_bench.cpp compares images).
rt::Vec3 sample_target(const rt::ShadowConfig& shadow, const rt::Vec3& light, const rt::Vec3& origin, int i,
                       std::uint32_t pixel) {
    if (shadow.sampler != rt::Sampler::seed)
        return rt::shadow_sample_position(shadow, light, origin, i, pixel);
    const glm::dvec2 off = shadow.lut->offsets[std::size_t(i)] * shadow.radius;
    return light + rt::Vec3(off.x, off.y, 0.0);
}

double largest_coordinate(const rt::Vec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// Whether plane `p` may block a shadow ray from `origin` to a point within `reach` of `light`.
// Not when the origin and that whole ball lie on one side of it, clear of it by far more than
// the rounding of the terms: the exact test then rejects every such ray (the crossing lies
// behind the origin or beyond the sample). As our renderer culls its planes per point.
bool may_block(const rt::PlaneShape& p, const rt::Vec3& origin, const rt::Vec3& light, double reach) {
    const double below = rt::plane_origin_term(p, origin);  // the test's numerator: minus the origin's height
    const double height = glm::dot(light - p.point, p.normal);
    const double margin = 1e-9 * (std::abs(below) + std::abs(height) + reach + largest_coordinate(light) +
                                  largest_coordinate(origin) + largest_coordinate(p.point));
    if (below < 0.0) return !(height - reach > margin);
    if (below > 0.0) return !(height + reach < -margin);
    return true;
}

// One device for the process, made on first use: its start (and its threads') is not a build.
struct Device {
    RTCDevice device = nullptr;
    std::string error;  // the first error message since the last check
    explicit Device(int threads) {
        const std::string config = "threads=" + std::to_string(threads);
        device = rtcNewDevice(config.c_str());
        if (!device) throw std::runtime_error("Embree: rtcNewDevice failed");
        rtcSetDeviceErrorFunction(
            device,
            [](void* user, RTCError, const char* message) {
                auto& error = *static_cast<std::string*>(user);
                if (error.empty()) error = message ? message : "unknown error";
            },
            &error);
    }
    ~Device() { rtcReleaseDevice(device); }
    void check(const char* what) {
        if (rtcGetDeviceError(device) == RTC_ERROR_NONE && error.empty()) return;
        const std::string message = std::string("Embree: ") + what + ": " + error;
        error.clear();
        throw std::runtime_error(message);
    }
};

Device& device(int threads) {
    static Device d(threads);
    return d;
}

// A packet's shadow rays from `origin` to samples start.. start + count - 1 of `light`: unit
// directions and the lengths of their segments, `gap` short of the sample. Made as
// count_blocked_by makes them (glm's length and division lane by lane: the same roundings), four
// lanes per SIMD block; the lanes past `count` point along z.
struct PacketSegments {
    alignas(32) double dx[kPacket], dy[kPacket], dz[kPacket], distance[kPacket];
};

PacketSegments packet_segments(const rt::ShadowConfig& shadow, const rt::Vec3& light, const rt::Vec3& origin,
                               int start, int count, std::uint32_t pixel, double gap) {
    alignas(32) double tx[kPacket], ty[kPacket], tz[kPacket];
    for (int lane = 0; lane < kPacket; ++lane) {
        const rt::Vec3 to = lane < count ? sample_target(shadow, light, origin, start + lane, pixel) - origin
                                         : rt::Vec3(0.0, 0.0, 1.0);
        tx[lane] = to.x, ty[lane] = to.y, tz[lane] = to.z;
    }
    PacketSegments out;
    for (int k = 0; k < kPacket; k += 4) {
        const rt::Lanes4 x = rt::load_lanes(tx + k), y = rt::load_lanes(ty + k), z = rt::load_lanes(tz + k);
        const rt::Lanes4 length = rt::sqrt_lanes((x * x + y * y) + z * z);
        const rt::Lanes4 ux = x / length, uy = y / length, uz = z / length;
        std::memcpy(out.dx + k, &ux, sizeof ux), std::memcpy(out.dy + k, &uy, sizeof uy);
        const rt::Lanes4 segment = length - gap;
        std::memcpy(out.dz + k, &uz, sizeof uz), std::memcpy(out.distance + k, &segment, sizeof segment);
    }
    return out;
}

}  // namespace

struct EmbreeScene::State {
    std::shared_ptr<const rt::PreparedScene> lit;
    EmbreeConfig config;
    int threads = 1;
    Device* device = nullptr;
    RTCScene scene = nullptr;
    ShapeSet sets[3];
    unsigned builtin_geometry = RTC_INVALID_GEOMETRY_ID;  // the built-in spheres' geometry, if any
    std::unique_ptr<FloatScene> float_scene;              // with float_shading
    double build_ms = 0.0;

    ~State() {
        if (scene) rtcReleaseScene(scene);
    }

    // The fraction of the light's samples blocked from `origin`: planes here, the rest by Embree.
    // Each segment ends `gap` before its sample, as shadow_segment's (lighting/shadow_ray.h).
    double blocked_fraction(const rt::LightingSettings& lighting, const rt::Vec3& light,
                            const rt::Vec3& origin, double gap, std::uint32_t pixel) const {
        const rt::Accel& accel = lit->accel;
        const rt::ShadowConfig& shadow = lighting.shadow;
        const int n = shadow.samples_per_light();
        int blocked = 0;
        ShadowContext context;
        rtcInitIntersectContext(&context.base);
        context.origin = origin;
        thread_local std::vector<const rt::PlaneShape*> planes;
        planes.clear();
        const double reach = shadow.lut->max_radius * shadow.radius;
        for (const rt::PlaneShape& p : accel.planes) {
            if (may_block(p, origin, light, reach)) planes.push_back(&p);
        }
        const float ox = float(origin.x), oy = float(origin.y), oz = float(origin.z);
        for (int start = 0; start < n; start += kPacket) {
            const int count = std::min(kPacket, n - start);
            const PacketSegments segments = packet_segments(shadow, light, origin, start, count, pixel, gap);
            const double* distance = segments.distance;
            FloatRays rays;
            for (int lane = 0; lane < kPacket; ++lane) {
                const rt::Vec3 d(segments.dx[lane], segments.dy[lane], segments.dz[lane]);
                bool open = lane < count && distance[lane] > 0.0;  // a sample at the point itself is lit
                double t = 0.0;
                for (std::size_t i = 0; open && i < planes.size(); ++i) {
                    if (rt::intersect(*planes[i], {origin, d}, 0.0, distance[lane], t)) {
                        ++blocked;
                        open = false;
                    }
                }
                rays.valid[lane] = open ? -1 : 0;
                context.direction[lane] = d;
                context.distance[lane] = distance[lane];
                rays.ox[lane] = ox, rays.oy[lane] = oy, rays.oz[lane] = oz;
                rays.dx[lane] = float(d.x), rays.dy[lane] = float(d.y), rays.dz[lane] = float(d.z);
                rays.tfar[lane] = above_length(distance[lane]);
            }
            occluded_rays(config.width, scene, &context.base, rays, count);
            for (int lane = 0; lane < count; ++lane)
                blocked += rays.valid[lane] == -1 && rays.tfar[lane] == -INFINITY;
        }
        return double(blocked) / double(n);
    }

    // The nearest hits of a block of up to 16 camera rays: the planes here, the rest by Embree.
    void trace(PrimaryContext& context, int count) const {
        const rt::Accel& accel = lit->accel;
        rtcInitIntersectContext(&context.base);
        context.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        FloatRays rays;
        for (int lane = 0; lane < kPacket; ++lane) {
            const rt::Ray& ray = context.ray[lane < count ? lane : 0];
            rt::Hit& hit = context.hit[lane];
            hit.t = rt::kInfinity;
            hit.prim = kNoPrim;
            double t = 0.0;
            for (std::uint32_t i = 0; i < accel.planes.size() && lane < count; ++i) {
                const rt::PrimId plane{rt::ShapeKind::plane, i};
                if (rt::intersect(accel.planes[i], ray, 0.0, hit.t, t) && hit.closer(t, plane)) {
                    hit.t = t;
                    hit.prim = plane;
                    hit.part = rt::ShapePart::side;
                }
            }
            rays.valid[lane] = lane < count ? -1 : 0;
            rays.ox[lane] = float(ray.origin.x), rays.oy[lane] = float(ray.origin.y);
            rays.oz[lane] = float(ray.origin.z);
            rays.dx[lane] = float(ray.direction.x), rays.dy[lane] = float(ray.direction.y);
            rays.dz[lane] = float(ray.direction.z);
            rays.tfar[lane] = above(hit.t);
            rays.geom[lane] = RTC_INVALID_GEOMETRY_ID;
        }
        intersect_rays(config.width, scene, &context.base, rays);
        if (builtin_geometry == RTC_INVALID_GEOMETRY_ID) return;
        // Embree's own sphere test found the sphere and its float distance; the distance is made
        // exact again in double (where that test misses, as it may at a grazing hit, the float
        // one stays).
        for (int lane = 0; lane < count; ++lane) {
            if (rays.geom[lane] != builtin_geometry) continue;
            rt::Hit& hit = context.hit[lane];
            double t = rays.tfar[lane];
            if (!hit_sphere(accel.spheres[rays.prim[lane]], context.ray[lane].origin,
                            context.ray[lane].direction, rt::kInfinity, t))
                t = rays.tfar[lane];
            hit.t = t;
            hit.prim = {rt::ShapeKind::sphere, rays.prim[lane]};
            hit.part = rt::ShapePart::side;
        }
    }

    // The unit colour of a camera ray's hit (black where it missed).
    rt::Vec3 shade(const rt::FrameJob& job, const rt::Ray& ray, const rt::Hit& hit, std::uint32_t pixel,
                   std::vector<rt::LightTerm>& terms, std::vector<double>& shadows) const {
        if (hit.prim == kNoPrim) return rt::Vec3(0.0);
        const rt::SurfaceHit surface = rt::make_surface_hit(lit->accel, ray, hit);
        const rt::Vec3 color = rt::prepare_lighting(*lit, job.lighting, surface, terms.data());
        for (std::size_t i = 0; i < terms.size(); ++i) {
            shadows[i] = terms[i].lit ? blocked_fraction(job.lighting, lit->lights[i].position,
                                                         terms[i].origin, terms[i].gap, pixel)
                                      : 0.0;
        }
        return rt::combine_lighting(*lit, job.lighting, color, terms.data(), shadows.data());
    }

    RTCBuildQuality build_quality() const {
        switch (config.quality) {
            case EmbreeQuality::low:
                return RTC_BUILD_QUALITY_LOW;
            case EmbreeQuality::high:
                return RTC_BUILD_QUALITY_HIGH;
            default:
                return RTC_BUILD_QUALITY_MEDIUM;
        }
    }

    // The spheres as Embree's own geometry: centre and radius in floats, the radius rounded up.
    void attach_builtin_spheres(const std::vector<rt::SphereShape>& spheres) {
        RTCGeometry g = rtcNewGeometry(device->device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                              4 * sizeof(float), spheres.size()));
        if (!v) return device->check("allocating the spheres");
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            const rt::SphereShape& s = spheres[i];
            v[4 * i] = float(s.center.x), v[4 * i + 1] = float(s.center.y), v[4 * i + 2] = float(s.center.z);
            v[4 * i + 3] = above(s.radius);
        }
        rtcSetGeometryBuildQuality(g, build_quality());
        rtcCommitGeometry(g);
        builtin_geometry = rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
    }
};

EmbreeScene::EmbreeScene(std::shared_ptr<const rt::PreparedScene> scene, int threads,
                         const EmbreeConfig& config)
    : state_(new State) {
    State& s = *state_;
    s.lit = std::move(scene);
    s.config = config;
    s.threads = std::max(1, threads);
    s.device = &device(s.threads);
    const auto start = std::chrono::steady_clock::now();
    s.scene = rtcNewScene(s.device->device);
    rtcSetSceneFlags(s.scene, config.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
    rtcSetSceneBuildQuality(s.scene, s.build_quality());
    const rt::Accel& a = s.lit->accel;
    if (config.float_shading) {
        s.float_scene = attach_float_scene(s.device->device, s.scene, *s.lit, s.build_quality());
        rtcCommitScene(s.scene);
        s.build_ms = ms_since(start);
        s.device->check("building the scene");
        return;
    }
    const std::size_t counts[3] = {a.spheres.size(), a.cylinders.size(), a.cones.size()};
    const rt::ShapeKind kinds[3] = {rt::ShapeKind::sphere, rt::ShapeKind::cylinder, rt::ShapeKind::cone};
    for (int k = 0; k < 3; ++k) {
        s.sets[k] = {&a, kinds[k], 1e-6 * std::max(s.lit->coordinate_scale, 1.0)};
        if (counts[k] == 0) continue;
        if (k == 0 && config.builtin_spheres) {
            s.attach_builtin_spheres(a.spheres);
            continue;
        }
        RTCGeometry g = rtcNewGeometry(s.device->device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, unsigned(counts[k]));
        rtcSetGeometryUserData(g, &s.sets[k]);
        rtcSetGeometryBuildQuality(g, s.build_quality());
        rtcSetGeometryBoundsFunction(g, bounds_callback, nullptr);
        rtcSetGeometryIntersectFunction(g, k == 0 ? sphere_intersect_callback : intersect_callback);
        rtcSetGeometryOccludedFunction(g, k == 0 ? sphere_occluded_callback : occluded_callback);
        rtcCommitGeometry(g);
        rtcAttachGeometry(s.scene, g);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(s.scene);
    s.build_ms = ms_since(start);
    s.device->check("building the scene");
}

EmbreeScene::~EmbreeScene() = default;

double EmbreeScene::build_ms() const {
    return state_->build_ms;
}

double EmbreeScene::render(const rt::Camera& camera, const rt::RenderSettings& settings,
                           rt::Image& image) const {
    const State& s = *state_;
    if (image.width != settings.width || image.height != settings.height)
        image = rt::Image(settings.width, settings.height);
    const auto start = std::chrono::steady_clock::now();
    const rt::FrameJob job = rt::make_frame_job(s.lit, camera, settings);
    if (s.float_scene) {
        render_float(*s.float_scene, s.scene, job, s.threads, image);
        const double ms = ms_since(start);
        s.device->check("rendering");
        return ms;
    }
    const std::vector<rt::Tile> tiles = rt::make_tiles(settings.width, settings.height);
    rt::fork_join(int(tiles.size()), s.threads, [&](int index) {
        const rt::Tile& tile = tiles[std::size_t(index)];
        std::vector<rt::LightTerm> terms(s.lit->lights.size());
        std::vector<double> shadows(terms.size());
        PrimaryContext context;
        int xs[kBlock];
        rt::Vec3 directions[kBlock];
        // Blocks of 4 x 4 pixels, each one packet of camera rays; a row's directions four per SIMD
        // block, as our renderer makes them.
        for (int by = tile.y0; by < tile.y1; by += kBlock) {
            for (int bx = tile.x0; bx < tile.x1; bx += kBlock) {
                const int w = std::min(kBlock, tile.x1 - bx), h = std::min(kBlock, tile.y1 - by);
                for (int i = 0; i < w; ++i) xs[i] = bx + i;
                for (int j = 0; j < h; ++j) {
                    rt::primary_directions(job.camera, xs, w, by + j, directions);
                    for (int i = 0; i < w; ++i) context.ray[j * w + i] = {job.camera.position, directions[i]};
                }
                s.trace(context, w * h);
                for (int j = 0; j < h; ++j) {
                    for (int i = 0; i < w; ++i) {
                        const int x = bx + i, y = by + j;
                        const rt::Vec3 c = s.shade(job, context.ray[j * w + i], context.hit[j * w + i],
                                                   std::uint32_t(y * settings.width + x), terms, shadows);
                        std::uint8_t* p = image.pixel(x, y);
                        p[0] = std::uint8_t(rt::to_byte(c.r));
                        p[1] = std::uint8_t(rt::to_byte(c.g));
                        p[2] = std::uint8_t(rt::to_byte(c.b));
                    }
                }
            }
        }
    });
    const double ms = ms_since(start);
    s.device->check("rendering");
    return ms;
}

}  // namespace rtbench

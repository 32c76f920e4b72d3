#include "embree_float.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "base/fork_join.h"
#include "lighting/shadow_calc.h"

namespace rtbench {
namespace {

constexpr int kPacket = 16;  // rays per rtcIntersect16 and rtcOccluded16
constexpr int kBlock = 4;    // camera rays of 4 x 4 pixels make a packet

// Compiled for AVX-512, AVX2 and the base level, the copy for this CPU chosen when the program
// loads (the independent program this stands for was built with -march=native): the callbacks
// and the shading loop, with their helpers inlined.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__SANITIZE_THREAD__)
#define RT_FLOAT_CLONES __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define RT_FLOAT_CLONES
#endif
#define RT_INLINE inline __attribute__((always_inline))

struct V3 {
    float x, y, z;
};
RT_INLINE V3 operator+(V3 a, V3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
RT_INLINE V3 operator-(V3 a, V3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
RT_INLINE V3 operator*(V3 a, float s) {
    return {a.x * s, a.y * s, a.z * s};
}
RT_INLINE float dot(V3 a, V3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
RT_INLINE V3 normalize(V3 a) {
    return a * (1.0f / std::sqrt(dot(a, a)));
}

// The rays of a callback's lane.
struct LaneRay {
    V3 o, d;
    float tnear, tfar;
};
RT_INLINE LaneRay lane_ray(RTCRayN* r, unsigned n, unsigned i) {
    return {{RTCRayN_org_x(r, n, i), RTCRayN_org_y(r, n, i), RTCRayN_org_z(r, n, i)},
            {RTCRayN_dir_x(r, n, i), RTCRayN_dir_y(r, n, i), RTCRayN_dir_z(r, n, i)},
            RTCRayN_tnear(r, n, i),
            RTCRayN_tfar(r, n, i)};
}

// A cap disc at axial offset `offset` (f, d: origin offset and direction along and across the axis).
RT_INLINE bool cap_t(float offset, float f_axial, float d_axial, V3 f_perp, V3 d_perp, float radius_sq,
                     const LaneRay& r, float& best) {
    if (d_axial == 0.0f) return false;
    const float t = (offset - f_axial) / d_axial;
    if (!(t > r.tnear && t < best)) return false;
    const V3 q = f_perp + d_perp * t;
    if (dot(q, q) > radius_sq) return false;
    best = t;
    return true;
}

// The nearest hit of a capped cylinder in (tnear, tfar), its normal (unnormalised) in n, or -1.
RT_INLINE float cylinder_t(const FloatScene::Cylinder& c, const LaneRay& r, V3& n) {
    const V3 axis{c.ax, c.ay, c.az};
    const V3 f = r.o - V3{c.cx, c.cy, c.cz};
    const float d_axial = dot(r.d, axis), f_axial = dot(f, axis);
    const V3 d_perp = r.d - axis * d_axial, f_perp = f - axis * f_axial;
    float best = r.tfar;
    bool found = false;
    const float a = dot(d_perp, d_perp);
    if (a > 0.0f) {
        const float b = dot(f_perp, d_perp), cc = dot(f_perp, f_perp) - c.radius_sq;
        const float disc = b * b - a * cc;
        if (disc >= 0.0f) {
            const float s = std::sqrt(disc);
            for (const float t : {(-b - s) / a, (-b + s) / a}) {
                if (t > r.tnear && t < best && std::abs(f_axial + t * d_axial) <= c.half_height) {
                    best = t;
                    n = f_perp + d_perp * t;
                    found = true;
                    break;
                }
            }
        }
    }
    if (cap_t(c.half_height, f_axial, d_axial, f_perp, d_perp, c.radius_sq, r, best)) n = axis, found = true;
    if (cap_t(-c.half_height, f_axial, d_axial, f_perp, d_perp, c.radius_sq, r, best))
        n = axis * -1.0f, found = true;
    return found ? best : -1.0f;
}

// The same for a capped cone (its apex at axial offset 0, its base at -height).
RT_INLINE float cone_t(const FloatScene::Cone& c, const LaneRay& r, V3& n) {
    const V3 axis{c.ax, c.ay, c.az};
    const V3 x = r.o - V3{c.px, c.py, c.pz};
    const float d_axial = dot(r.d, axis), x_axial = dot(x, axis);
    float best = r.tfar;
    bool found = false;
    const float a = dot(r.d, r.d) - c.k2 * d_axial * d_axial;
    const float b = dot(r.d, x) - c.k2 * d_axial * x_axial;
    const float cc = dot(x, x) - c.k2 * x_axial * x_axial;
    const float disc = b * b - a * cc;
    if (disc >= 0.0f && a != 0.0f) {
        const float s = std::sqrt(disc);
        float t0 = (-b - s) / a, t1 = (-b + s) / a;
        if (t0 > t1) std::swap(t0, t1);
        for (const float t : {t0, t1}) {
            const float m = x_axial + t * d_axial;
            if (t > r.tnear && t < best && m >= -c.height && m <= 0.0f) {
                best = t;
                const V3 w = x + r.d * t;
                n = normalize(w - axis * dot(w, axis)) + axis * c.slope;
                found = true;
                break;
            }
        }
    }
    const V3 x_perp = x - axis * x_axial, d_perp = r.d - axis * d_axial;
    if (cap_t(-c.height, x_axial, d_axial, x_perp, d_perp, c.radius_sq, r, best))
        n = axis * -1.0f, found = true;
    return found ? best : -1.0f;
}

// Records a hit of lane i: Embree culls beyond tfar, and the normal goes to the shading.
RT_INLINE void report(const RTCIntersectFunctionNArguments* args, unsigned i, float t, V3 n) {
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    const unsigned N = args->N;
    RTCRayN_tfar(rays, N, i) = t;
    RTCHitN_Ng_x(hits, N, i) = n.x, RTCHitN_Ng_y(hits, N, i) = n.y, RTCHitN_Ng_z(hits, N, i) = n.z;
    RTCHitN_u(hits, N, i) = RTCHitN_v(hits, N, i) = 0.0f;
    RTCHitN_primID(hits, N, i) = args->primID;
    RTCHitN_geomID(hits, N, i) = args->geomID;
    RTCHitN_instID(hits, N, i, 0) = args->context->instID[0];
}

// sphere_t for every lane of a callback, without branches (the loop becomes SIMD): the hit
// distance per lane, -1 where it misses or the lane is not valid.
RT_INLINE void sphere_lanes(const FloatScene::Sphere& s, const int* valid, RTCRayN* rays, unsigned n,
                            float* out) {
    const float* org_x = &RTCRayN_org_x(rays, n, 0);  // N floats per field, field after field
    const float *org_y = org_x + n, *org_z = org_x + 2 * n, *tnear = org_x + 3 * n, *dir_x = org_x + 4 * n,
                *dir_y = org_x + 5 * n, *dir_z = org_x + 6 * n, *tfar = org_x + 8 * n;
    for (unsigned i = 0; i < n; ++i) {
        const float fx = org_x[i] - s.x, fy = org_y[i] - s.y, fz = org_z[i] - s.z;
        const float dx = dir_x[i], dy = dir_y[i], dz = dir_z[i];
        const float a = dx * dx + dy * dy + dz * dz, b = fx * dx + fy * dy + fz * dz;
        const float k = b / a;
        const float lx = fx - dx * k, ly = fy - dy * k, lz = fz - dz * k;
        const float disc = a * (s.radius_sq - (lx * lx + ly * ly + lz * lz));
        const float root = std::sqrt(std::max(disc, 0.0f));
        const float q = -(b + (b < 0.0f ? -root : root));
        const float c = fx * fx + fy * fy + fz * fz - s.radius_sq;
        const float r0 = q / a, r1 = c / q;
        const float t0 = std::min(r0, r1), t1 = std::max(r0, r1);
        const bool ok0 = t0 > tnear[i] && t0<tfar[i], ok1 = t1> tnear[i] && t1 < tfar[i];
        const float t = ok0 ? t0 : (ok1 ? t1 : -1.0f);
        out[i] = valid[i] == -1 && disc >= 0.0f ? t : -1.0f;
    }
}

RT_FLOAT_CLONES void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto& s = static_cast<const FloatScene*>(args->geometryUserPtr)->spheres[args->primID];
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    alignas(64) float t[kPacket];  // Embree calls with N of 16 at most (rtcIntersect16)
    sphere_lanes(s, args->valid, rays, std::min(args->N, unsigned(kPacket)), t);
    for (unsigned i = 0; i < args->N; ++i) {
        if (t[i] < 0.0f) continue;
        const LaneRay r = lane_ray(rays, args->N, i);
        report(args, i, t[i], (r.o + r.d * t[i]) - V3{s.x, s.y, s.z});
    }
}

RT_FLOAT_CLONES void sphere_occluded(const RTCOccludedFunctionNArguments* args) {
    const auto& s = static_cast<const FloatScene*>(args->geometryUserPtr)->spheres[args->primID];
    alignas(64) float t[kPacket];
    sphere_lanes(s, args->valid, args->ray, std::min(args->N, unsigned(kPacket)), t);
    float* tfar = &RTCRayN_tfar(args->ray, args->N, 0);
    for (unsigned i = 0; i < args->N; ++i) tfar[i] = t[i] >= 0.0f ? -INFINITY : tfar[i];
}

// A cylinder's or cone's callbacks: `shape_t` (cylinder_t or cone_t) on each valid lane, for the
// primitive of `FloatScene::*shapes` (cylinders or cones) the call is for.
template <auto shapes, auto shape_t>
RT_INLINE void intersect_lanes(const RTCIntersectFunctionNArguments* args) {
    const auto& shape = (static_cast<const FloatScene*>(args->geometryUserPtr)->*shapes)[args->primID];
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        V3 n{};
        const float t = shape_t(shape, lane_ray(rays, args->N, i), n);
        if (t >= 0.0f) report(args, i, t, n);
    }
}
template <auto shapes, auto shape_t>
RT_INLINE void occluded_lanes(const RTCOccludedFunctionNArguments* args) {
    const auto& shape = (static_cast<const FloatScene*>(args->geometryUserPtr)->*shapes)[args->primID];
    for (unsigned i = 0; i < args->N; ++i) {
        V3 n;
        if (args->valid[i] == -1 && shape_t(shape, lane_ray(args->ray, args->N, i), n) >= 0.0f)
            RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
    }
}

RT_FLOAT_CLONES void cylinder_intersect(const RTCIntersectFunctionNArguments* args) {
    intersect_lanes<&FloatScene::cylinders, cylinder_t>(args);
}
RT_FLOAT_CLONES void cylinder_occluded(const RTCOccludedFunctionNArguments* args) {
    occluded_lanes<&FloatScene::cylinders, cylinder_t>(args);
}
RT_FLOAT_CLONES void cone_intersect(const RTCIntersectFunctionNArguments* args) {
    intersect_lanes<&FloatScene::cones, cone_t>(args);
}
RT_FLOAT_CLONES void cone_occluded(const RTCOccludedFunctionNArguments* args) {
    occluded_lanes<&FloatScene::cones, cone_t>(args);
}

// Boxes in floats, padded by a few ulps of the coordinates for the callbacks' rounding.
void set_box(RTCBounds& b, V3 lo, V3 hi) {
    const float pad = 1e-6f * std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x),
                                        std::abs(hi.y), std::abs(hi.z), 1.0f});
    b.lower_x = lo.x - pad, b.lower_y = lo.y - pad, b.lower_z = lo.z - pad;
    b.upper_x = hi.x + pad, b.upper_y = hi.y + pad, b.upper_z = hi.z + pad;
}

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
    const auto& s = static_cast<const FloatScene*>(args->geometryUserPtr)->spheres[args->primID];
    const float r = std::sqrt(s.radius_sq);
    set_box(*args->bounds_o, {s.x - r, s.y - r, s.z - r}, {s.x + r, s.y + r, s.z + r});
}

// A disc of radius r around c, perpendicular to the unit axis a: its extent along each axis.
V3 disc_extent(V3 a, float r) {
    return {r * std::sqrt(std::max(0.0f, 1.0f - a.x * a.x)), r * std::sqrt(std::max(0.0f, 1.0f - a.y * a.y)),
            r * std::sqrt(std::max(0.0f, 1.0f - a.z * a.z))};
}

void cylinder_bounds(const RTCBoundsFunctionArguments* args) {
    const auto& c = static_cast<const FloatScene*>(args->geometryUserPtr)->cylinders[args->primID];
    const V3 a{c.ax, c.ay, c.az}, e = disc_extent(a, std::sqrt(c.radius_sq)), h = a * c.half_height;
    const V3 p{c.cx, c.cy, c.cz}, top = p + h, bottom = p - h;
    set_box(
        *args->bounds_o,
        {std::min(top.x, bottom.x) - e.x, std::min(top.y, bottom.y) - e.y, std::min(top.z, bottom.z) - e.z},
        {std::max(top.x, bottom.x) + e.x, std::max(top.y, bottom.y) + e.y, std::max(top.z, bottom.z) + e.z});
}

void cone_bounds(const RTCBoundsFunctionArguments* args) {
    const auto& c = static_cast<const FloatScene*>(args->geometryUserPtr)->cones[args->primID];
    const V3 a{c.ax, c.ay, c.az}, e = disc_extent(a, std::sqrt(c.radius_sq));
    const V3 apex{c.px, c.py, c.pz}, base = apex - a * c.height;
    set_box(*args->bounds_o,
            {std::min(apex.x, base.x - e.x), std::min(apex.y, base.y - e.y), std::min(apex.z, base.z - e.z)},
            {std::max(apex.x, base.x + e.x), std::max(apex.y, base.y + e.y), std::max(apex.z, base.z + e.z)});
}

V3 to_v3(const rt::Vec3& v) {
    return {float(v.x), float(v.y), float(v.z)};
}

void attach(RTCDevice device, RTCScene scene, FloatScene& fs, rt::ShapeKind kind, std::size_t count,
            RTCBuildQuality quality, RTCBoundsFunction bounds, RTCIntersectFunctionN intersect,
            RTCOccludedFunctionN occluded) {
    if (count == 0) return;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(count));
    rtcSetGeometryUserData(g, &fs);
    rtcSetGeometryBuildQuality(g, quality);
    rtcSetGeometryBoundsFunction(g, bounds, nullptr);
    rtcSetGeometryIntersectFunction(g, intersect);
    rtcSetGeometryOccludedFunction(g, occluded);
    rtcCommitGeometry(g);
    fs.geometry[int(kind)] = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
}

// The nearest plane hit in (0, tfar) of a camera ray, tested linearly beside Embree.
RT_INLINE void hit_planes(const FloatScene& fs, V3 o, V3 d, float& tfar, int& plane) {
    for (std::size_t i = 0; i < fs.planes.size(); ++i) {
        const FloatScene::Plane& p = fs.planes[i];
        const V3 n{p.nx, p.ny, p.nz};
        const float denom = dot(n, d);
        if (denom == 0.0f) continue;
        const float t = dot(V3{p.px, p.py, p.pz} - o, n) / denom;
        if (t > 0.0f && t < tfar) tfar = t, plane = int(i);
    }
}

struct FrameTerms {
    const FloatScene& fs;
    RTCScene scene;
    const rt::FrameJob& job;
    int width;
    const float* seed_offsets;  // the seed sampler's offsets times the radius (x, y), or null
    // The camera's forward, right * tan_x and up * tan_y, for the float camera rays.
    V3 forward, right, up;
};

// The blocked fraction of a light's samples from `origin`: planes here, the shapes by Embree.
// Lane loops without branches, which become SIMD.
RT_INLINE float shadow_fraction(const FrameTerms& f, const rt::LitLight& light, V3 origin, float gap,
                                std::uint32_t pixel) {
    const rt::ShadowConfig& shadow = f.job.lighting.shadow;
    const int n = shadow.samples_per_light();
    const V3 lp = to_v3(light.position);
    int blocked = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int start = 0; start < n; start += kPacket) {
        const int count = std::min(kPacket, n - start);
        alignas(64) int valid[kPacket];
        alignas(64) float tx[kPacket], ty[kPacket], tz[kPacket];
        alignas(64) RTCRay16 r;
        if (f.seed_offsets) {  // the seed disc in world XY: the same offsets for every point
            for (int k = 0; k < kPacket; ++k) {
                tx[k] = lp.x + f.seed_offsets[2 * (start + k)] - origin.x;
                ty[k] = lp.y + f.seed_offsets[2 * (start + k) + 1] - origin.y;
                tz[k] = lp.z - origin.z;
            }
        } else {
            for (int k = 0; k < kPacket; ++k) {
                const V3 to = to_v3(rt::shadow_sample_position(shadow, light.position,
                                                               rt::Vec3(origin.x, origin.y, origin.z),
                                                               start + std::min(k, count - 1), pixel)) -
                              origin;
                tx[k] = to.x, ty[k] = to.y, tz[k] = to.z;
            }
        }
        for (int k = 0; k < kPacket; ++k) {
            const float length = std::sqrt(tx[k] * tx[k] + ty[k] * ty[k] + tz[k] * tz[k]);
            const float inv = 1.0f / length;
            r.org_x[k] = origin.x, r.org_y[k] = origin.y, r.org_z[k] = origin.z;
            r.dir_x[k] = tx[k] * inv, r.dir_y[k] = ty[k] * inv, r.dir_z[k] = tz[k] * inv;
            r.tnear[k] = 0.0f, r.tfar[k] = length - gap, r.time[k] = 0.0f;
            r.mask[k] = 0xffffffffu, r.id[k] = unsigned(k), r.flags[k] = 0;
            valid[k] = k < count && r.tfar[k] > 0.0f ? -1 : 0;
        }
        for (const FloatScene::Plane& p : f.fs.planes) {
            const float hx = p.px - origin.x, hy = p.py - origin.y, hz = p.pz - origin.z;
            const float height = hx * p.nx + hy * p.ny + hz * p.nz;
            for (int k = 0; k < kPacket; ++k) {
                const float denom = p.nx * r.dir_x[k] + p.ny * r.dir_y[k] + p.nz * r.dir_z[k];
                const float t = height / denom;
                const bool hit = valid[k] == -1 && denom != 0.0f && t > 0.0f && t < r.tfar[k];
                blocked += hit;
                valid[k] = hit ? 0 : valid[k];
            }
        }
        rtcOccluded16(valid, f.scene, &context, &r);
        for (int k = 0; k < kPacket; ++k) blocked += valid[k] == -1 && r.tfar[k] == -INFINITY;
    }
    return float(blocked) / float(n);
}

RT_INLINE float pow32(float x) {
    x *= x, x *= x, x *= x, x *= x;
    return x * x;
}

RT_INLINE std::uint8_t byte_of(float c) {
    return std::uint8_t(int(std::min(std::max(c, 0.0f), 1.0f) * 255.0f + 0.5f));
}

// The camera rays of a 4 x 4 block at (bx, by), w x h of it inside the image, through the pixels'
// centres, each with its nearest plane (planes[k], -1 for none) already found.
RT_INLINE void camera_packet(const FrameTerms& f, int bx, int by, int w, int h, int* valid, RTCRayHit16& rh,
                             int* planes) {
    const rt::CameraBasis& cam = f.job.camera;
    const V3 eye = to_v3(cam.position);
    for (int k = 0; k < kPacket; ++k) {
        const int i = k % kBlock, j = k / kBlock;
        valid[k] = i < w && j < h ? -1 : 0;
        const float sx = 2.0f * (float(bx + i) + 0.5f) / float(cam.width) - 1.0f;
        const float sy = 1.0f - 2.0f * (float(by + j) + 0.5f) / float(cam.height);
        const V3 d = normalize(f.forward + f.right * sx + f.up * sy);
        float tfar = INFINITY;
        planes[k] = -1;
        hit_planes(f.fs, eye, d, tfar, planes[k]);
        rh.ray.org_x[k] = eye.x, rh.ray.org_y[k] = eye.y, rh.ray.org_z[k] = eye.z;
        rh.ray.dir_x[k] = d.x, rh.ray.dir_y[k] = d.y, rh.ray.dir_z[k] = d.z;
        rh.ray.tnear[k] = 0.0f, rh.ray.tfar[k] = tfar, rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = 0xffffffffu, rh.ray.id[k] = unsigned(k), rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
}

// The lights' diffuse and specular light at hit point `p` (normal `n` facing the ray `d`, at
// distance `t`), each dimmed by its shadow; `pixel` seeds the shadow samples.
RT_INLINE V3 direct_light(const FrameTerms& f, V3 p, V3 n, V3 d, float t, std::uint32_t pixel) {
    const rt::PreparedScene& lit = *f.job.scene;
    const float base_bias = float(f.job.lighting.shadow.base_bias);
    const V3 view = d * -1.0f;
    // The bias of docs/lighting.md, scaled with the distance as ours is, never below the point's
    // float rounding.
    const float unit = t * float(1.0 / rt::kBiasReferenceDistance);
    const float scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    V3 acc{0.0f, 0.0f, 0.0f};
    for (std::size_t l = 0; l < f.fs.lights.size(); ++l) {
        const FloatScene::Light& light = f.fs.lights[l];
        const V3 ldir = normalize(V3{light.x, light.y, light.z} - p);
        const float n_dot_l = dot(n, ldir);
        if (!(n_dot_l > 0.0f) || f.job.lighting.brightness[l] <= 0.0) continue;
        const V3 r = n * (2.0f * n_dot_l) - ldir;
        const float specular = pow32(std::max(0.0f, dot(r, view))) * 0.5f;
        const float bias = std::max(base_bias * unit * (1.0f + 2.0f * (1.0f - n_dot_l)), 64e-7f * scale);
        const float shadow = shadow_fraction(f, lit.lights[l], p + n * bias, bias, pixel);
        const float weight = (n_dot_l + specular) * (1.0f - shadow) * float(f.job.lighting.brightness[l]);
        acc = acc + V3{light.r, light.g, light.b} * weight;
    }
    return acc;
}

// One 4 x 4 block of pixels at (bx, by), w x h of it inside the image: one packet of camera rays,
// then each hit shaded with its lights' shadow packets.
RT_FLOAT_CLONES void render_block(const FrameTerms& f, int bx, int by, int w, int h, rt::Image& image) {
    const V3 eye = to_v3(f.job.camera.position);
    alignas(64) int valid[kPacket];
    alignas(64) RTCRayHit16 rh;
    int planes[kPacket];
    camera_packet(f, bx, by, w, h, valid, rh, planes);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, f.scene, &context, &rh);
    const V3 ambient_rgb = to_v3(f.job.scene->ambient_color) * float(f.job.lighting.ambient_ratio);
    for (int k = 0; k < kPacket; ++k) {
        const int i = k % kBlock, j = k / kBlock;
        if (i >= w || j >= h) continue;
        const int x = bx + i, y = by + j;
        std::uint8_t* px = image.pixel(x, y);
        int kind = -1;
        unsigned prim = 0;
        V3 n{};
        const unsigned geom = rh.hit.geomID[k];
        if (geom != RTC_INVALID_GEOMETRY_ID) {
            for (int g = 0; g < 4; ++g) kind = f.fs.geometry[g] == geom ? g : kind;
            prim = rh.hit.primID[k];
            n = {rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]};
        } else if (planes[k] >= 0) {
            kind = int(rt::ShapeKind::plane);
            prim = unsigned(planes[k]);
            const FloatScene::Plane& p = f.fs.planes[prim];
            n = {p.nx, p.ny, p.nz};
        }
        if (kind < 0) {
            px[0] = px[1] = px[2] = 0;
            continue;
        }
        const float t = rh.ray.tfar[k];
        const V3 d{rh.ray.dir_x[k], rh.ray.dir_y[k], rh.ray.dir_z[k]};
        n = normalize(n);
        if (dot(n, d) > 0.0f) n = n * -1.0f;  // facing the ray
        const float* rgb = f.fs.colors[kind].data() + 3 * prim;
        const V3 acc = direct_light(f, eye + d * t, n, d, t, std::uint32_t(y * f.width + x));
        px[0] = byte_of(rgb[0] * (ambient_rgb.x + acc.x));
        px[1] = byte_of(rgb[1] * (ambient_rgb.y + acc.y));
        px[2] = byte_of(rgb[2] * (ambient_rgb.z + acc.z));
    }
}

}  // namespace

std::unique_ptr<FloatScene> attach_float_scene(RTCDevice device, RTCScene scene, const rt::PreparedScene& lit,
                                               RTCBuildQuality quality) {
    auto fs = std::make_unique<FloatScene>();
    const rt::Accel& a = lit.accel;
    for (const auto* looks : {&lit.sphere_looks, &lit.plane_looks, &lit.cylinder_looks, &lit.cone_looks}) {
        for (const rt::SurfaceLook& look : *looks) {
            if (look.has_checker || look.bump_map >= 0)
                throw std::runtime_error(
                    "Embree float renderer: the scene has checkers or bump maps, which it "
                    "does not draw");
        }
    }
    auto colors = [](const std::vector<rt::SurfaceLook>& looks, std::vector<float>& out) {
        for (const rt::SurfaceLook& look : looks) {
            const rt::Vec3 c = look.color();
            out.insert(out.end(), {float(c.r), float(c.g), float(c.b)});
        }
    };
    colors(lit.sphere_looks, fs->colors[int(rt::ShapeKind::sphere)]);
    colors(lit.plane_looks, fs->colors[int(rt::ShapeKind::plane)]);
    colors(lit.cylinder_looks, fs->colors[int(rt::ShapeKind::cylinder)]);
    colors(lit.cone_looks, fs->colors[int(rt::ShapeKind::cone)]);
    for (const rt::SphereShape& s : a.spheres)
        fs->spheres.push_back({float(s.center.x), float(s.center.y), float(s.center.z), float(s.radius_sq)});
    for (const rt::PlaneShape& p : a.planes)
        fs->planes.push_back({float(p.point.x), float(p.point.y), float(p.point.z), float(p.normal.x),
                              float(p.normal.y), float(p.normal.z)});
    for (const rt::CylinderShape& c : a.cylinders)
        fs->cylinders.push_back({float(c.center.x), float(c.center.y), float(c.center.z), float(c.axis.x),
                                 float(c.axis.y), float(c.axis.z), float(c.radius_sq), float(c.half_height)});
    for (const rt::ConeShape& c : a.cones)
        fs->cones.push_back({float(c.apex.x), float(c.apex.y), float(c.apex.z), float(c.axis.x),
                             float(c.axis.y), float(c.axis.z), float(c.radius_sq), float(c.height),
                             float(1.0 + c.slope_sq), float(c.radius / c.height)});
    for (const rt::LitLight& l : lit.lights)
        fs->lights.push_back({float(l.position.x), float(l.position.y), float(l.position.z), float(l.color.r),
                              float(l.color.g), float(l.color.b)});
    attach(device, scene, *fs, rt::ShapeKind::sphere, fs->spheres.size(), quality, sphere_bounds,
           sphere_intersect, sphere_occluded);
    attach(device, scene, *fs, rt::ShapeKind::cylinder, fs->cylinders.size(), quality, cylinder_bounds,
           cylinder_intersect, cylinder_occluded);
    attach(device, scene, *fs, rt::ShapeKind::cone, fs->cones.size(), quality, cone_bounds, cone_intersect,
           cone_occluded);
    return fs;
}

void render_float(const FloatScene& fs, RTCScene scene, const rt::FrameJob& job, int threads,
                  rt::Image& image) {
    const std::vector<rt::Tile> tiles = rt::make_tiles(image.width, image.height);
    const rt::ShadowConfig& shadow = job.lighting.shadow;
    std::vector<float> seed;
    if (shadow.sampler == rt::Sampler::seed) {
        // Padded to whole packets: the spare lanes' rays are not valid.
        const int n = shadow.samples_per_light(), padded = (n + kPacket - 1) / kPacket * kPacket;
        for (int i = 0; i < padded; ++i) {
            const glm::dvec2 off = shadow.lut->offsets[std::size_t(std::min(i, n - 1))];
            seed.insert(seed.end(), {float(off.x * shadow.radius), float(off.y * shadow.radius)});
        }
    }
    const rt::CameraBasis& c = job.camera;
    const FrameTerms f{fs,
                       scene,
                       job,
                       image.width,
                       seed.empty() ? nullptr : seed.data(),
                       to_v3(c.forward),
                       to_v3(c.right * c.tan_x),
                       to_v3(c.up * c.tan_y)};
    rt::fork_join(int(tiles.size()), threads, [&](int index) {
        const rt::Tile& tile = tiles[std::size_t(index)];
        for (int by = tile.y0; by < tile.y1; by += kBlock) {
            for (int bx = tile.x0; bx < tile.x1; bx += kBlock)
                render_block(f, bx, by, std::min(kBlock, tile.x1 - bx), std::min(kBlock, tile.y1 - by),
                             image);
        }
    });
}

}  // namespace rtbench

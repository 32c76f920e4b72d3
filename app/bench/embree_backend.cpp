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

#include "geometry/bounds.h"
#include "geometry/lanes.h"
#include "lighting/lighting.h"
#include "lighting/lighting_utils.h"
#include "lighting/shadow_calc.h"
#include "render/render.h"
#include "base/fork_join.h"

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
        RTCRayN_tfar(rays, args->N, i) = above(t);  // Embree culls beyond it; our record decides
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

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Where shadow sample `i` lies: shadow_sample_position, written out for the seed sampler (a
// disc in world XY, no per-point frame: what the Embree reference of issue 6 used), whose
// placement it repeats (BenchEmbree.ImagesEqualOurs in tests/test_bench.cpp compares images).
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

}  // namespace

struct EmbreeScene::State {
    std::shared_ptr<const rt::LitScene> lit;
    int threads = 1;
    Device* device = nullptr;
    RTCScene scene = nullptr;
    ShapeSet sets[3];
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
        for (int start = 0; start < n; start += kPacket) {
            const int count = std::min(kPacket, n - start);
            // The rays to the samples, as count_blocked_by makes them (glm's length and division
            // lane by lane: the same roundings), four lanes per SIMD block.
            alignas(32) double tx[kPacket], ty[kPacket], tz[kPacket];
            for (int lane = 0; lane < kPacket; ++lane) {
                const rt::Vec3 to = lane < count
                                        ? sample_target(shadow, light, origin, start + lane, pixel) - origin
                                        : rt::Vec3(0.0, 0.0, 1.0);
                tx[lane] = to.x, ty[lane] = to.y, tz[lane] = to.z;
            }
            alignas(32) double dx[kPacket], dy[kPacket], dz[kPacket], distance[kPacket];
            for (int k = 0; k < kPacket; k += 4) {
                const rt::Lanes4 x = rt::load_lanes(tx + k), y = rt::load_lanes(ty + k),
                                 z = rt::load_lanes(tz + k);
                const rt::Lanes4 length = rt::sqrt_lanes((x * x + y * y) + z * z);
                const rt::Lanes4 ux = x / length, uy = y / length, uz = z / length;
                std::memcpy(dx + k, &ux, sizeof ux), std::memcpy(dy + k, &uy, sizeof uy);
                const rt::Lanes4 segment = length - gap;
                std::memcpy(dz + k, &uz, sizeof uz), std::memcpy(distance + k, &segment, sizeof segment);
            }
            alignas(64) int valid[kPacket];
            alignas(64) RTCRay16 rays;
            for (int lane = 0; lane < kPacket; ++lane) {
                const rt::Vec3 d(dx[lane], dy[lane], dz[lane]);
                bool open = lane < count && distance[lane] > 0.0;  // a sample at the point itself is lit
                double t = 0.0;
                for (std::size_t i = 0; open && i < planes.size(); ++i) {
                    if (rt::intersect(*planes[i], {origin, d}, 0.0, distance[lane], t)) {
                        ++blocked;
                        open = false;
                    }
                }
                valid[lane] = open ? -1 : 0;
                context.direction[lane] = d;
                context.distance[lane] = distance[lane];
                rays.org_x[lane] = float(origin.x), rays.org_y[lane] = float(origin.y);
                rays.org_z[lane] = float(origin.z);
                rays.dir_x[lane] = float(d.x), rays.dir_y[lane] = float(d.y), rays.dir_z[lane] = float(d.z);
                rays.tnear[lane] = 0.0f, rays.tfar[lane] = above_length(distance[lane]),
                rays.time[lane] = 0.0f;
                rays.mask[lane] = 0xffffffffu, rays.id[lane] = unsigned(lane), rays.flags[lane] = 0;
            }
            rtcOccluded16(valid, scene, &context.base, &rays);
            for (int lane = 0; lane < kPacket; ++lane)
                blocked += valid[lane] == -1 && rays.tfar[lane] == -INFINITY;
        }
        return double(blocked) / double(n);
    }

    // The nearest hits of a block of up to 16 camera rays: the planes here, the rest by Embree.
    void trace(PrimaryContext& context, int count) const {
        const rt::Accel& accel = lit->accel;
        rtcInitIntersectContext(&context.base);
        context.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        alignas(64) int valid[kPacket];
        alignas(64) RTCRayHit16 rh;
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
            valid[lane] = lane < count ? -1 : 0;
            rh.ray.org_x[lane] = float(ray.origin.x), rh.ray.org_y[lane] = float(ray.origin.y);
            rh.ray.org_z[lane] = float(ray.origin.z);
            rh.ray.dir_x[lane] = float(ray.direction.x), rh.ray.dir_y[lane] = float(ray.direction.y);
            rh.ray.dir_z[lane] = float(ray.direction.z);
            rh.ray.tnear[lane] = 0.0f, rh.ray.tfar[lane] = above(hit.t), rh.ray.time[lane] = 0.0f;
            rh.ray.mask[lane] = 0xffffffffu, rh.ray.id[lane] = unsigned(lane), rh.ray.flags[lane] = 0;
            rh.hit.geomID[lane] = rh.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &context.base, &rh);
    }

    // The linear colour of a camera ray's hit (black where it missed).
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
};

EmbreeScene::EmbreeScene(std::shared_ptr<const rt::LitScene> scene, int threads) : state_(new State) {
    State& s = *state_;
    s.lit = std::move(scene);
    s.threads = std::max(1, threads);
    s.device = &device(s.threads);
    const auto start = std::chrono::steady_clock::now();
    s.scene = rtcNewScene(s.device->device);
    rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
    const rt::Accel& a = s.lit->accel;
    const std::size_t counts[3] = {a.spheres.size(), a.cylinders.size(), a.cones.size()};
    const rt::ShapeKind kinds[3] = {rt::ShapeKind::sphere, rt::ShapeKind::cylinder, rt::ShapeKind::cone};
    for (int k = 0; k < 3; ++k) {
        s.sets[k] = {&a, kinds[k], 1e-6 * std::max(s.lit->coordinate_scale, 1.0)};
        if (counts[k] == 0) continue;
        RTCGeometry g = rtcNewGeometry(s.device->device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, unsigned(counts[k]));
        rtcSetGeometryUserData(g, &s.sets[k]);
        rtcSetGeometryBoundsFunction(g, bounds_callback, nullptr);
        rtcSetGeometryIntersectFunction(g, intersect_callback);
        rtcSetGeometryOccludedFunction(g, occluded_callback);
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

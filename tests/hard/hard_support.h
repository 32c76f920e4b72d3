// Helpers of the hard-case tests: scenes built in code, transformed copies, whole-image scans.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "../test_support.h"
#include "image/image.h"
#include "lighting/prepared_scene.h"
#include "render/render.h"
#include "scene/parser.h"

namespace rt::hard {

inline Scene parse(const std::string& text) {
    return parse_scene(text, "hard.rt").scene;
}

inline std::shared_ptr<const PreparedScene> lit(const Scene& scene) {
    return std::make_shared<const PreparedScene>(prepare_scene(ParsedScene{scene, {}, {}}, "hard.rt"));
}

inline Image render(const Scene& scene, const RenderSettings& settings) {
    return render_image(*lit(scene), scene.camera, settings);
}

// The scene scaled by `s` about the origin, then moved by `t`: positions, sizes and the light
// disc (its radius is part of the scene's geometry, passed in the settings).
inline Scene transformed(Scene scene, double s, const Vec3& t) {
    auto move = [&](Vec3& p) { p = p * s + t; };
    move(scene.camera.position);
    for (auto& l : scene.lights) move(l.position);
    for (auto& o : scene.spheres) move(o.center), o.diameter *= s;
    for (auto& o : scene.planes) move(o.point);
    for (auto& o : scene.cylinders) move(o.center), o.diameter *= s, o.height *= s;
    for (auto& o : scene.cones) move(o.center), o.diameter *= s, o.height *= s;
    return scene;
}

// Fraction of pixels whose channels all lie within `levels` of the other image's.
inline double fraction_within(const Image& a, const Image& b, int levels) {
    long ok = 0;
    const long n = long(a.width) * a.height;
    for (long i = 0; i < n; ++i) {
        bool close = true;
        for (int c = 0; c < 3; ++c)
            close &= std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c])) <= levels;
        ok += close;
    }
    return double(ok) / double(n);
}

inline int grey(const Image& img, int x, int y) {
    const std::uint8_t* p = img.pixel(x, y);
    return int(p[0]) + int(p[1]) + int(p[2]);
}

// With RT_HARD_DUMP=DIR set, writes the image there for a look (a debugging aid).
inline void dump(const Image& img, const std::string& name) {
    if (const char* dir = std::getenv("RT_HARD_DUMP"))
        write_png_atomic(std::string(dir) + "/" + name + ".png", img);
}

// Which primitive each pixel's primary ray hits (-1: none), row by row.
inline std::vector<long long> prim_map(const Scene& scene, const RenderSettings& settings) {
    const FrameJob job = make_frame_job(lit(scene), scene.camera, settings);
    std::vector<long long> ids(std::size_t(settings.width) * std::size_t(settings.height), -1);
    for (int y = 0; y < settings.height; ++y)
        for (int x = 0; x < settings.width; ++x) {
            Hit hit;
            if (trace_pixel(job, x, y, hit))
                ids[std::size_t(y) * std::size_t(settings.width) + std::size_t(x)] =
                    (long long)(hit.prim.order() * 4 + std::uint64_t(hit.part));
        }
    return ids;
}

// Isolated dark speckles on a surface: a pixel whose 8 neighbours all show the same part of the
// same object and at least 7 of them are much brighter (over twice and by 30 levels). Shadow edges
// have dark neighbours along them and silhouettes other objects, so only acne counts.
inline long dark_speckles(const Image& img, const std::vector<long long>& ids) {
    long count = 0;
    for (int y = 1; y + 1 < img.height; ++y) {
        for (int x = 1; x + 1 < img.width; ++x) {
            const auto id = [&](int px, int py) {
                return ids[std::size_t(py) * std::size_t(img.width) + std::size_t(px)];
            };
            if (id(x, y) < 0) continue;
            const int v = grey(img, x, y);
            int brighter = 0;
            bool same = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if (!dx && !dy) continue;
                    same &= id(x + dx, y + dy) == id(x, y);
                    const int n = grey(img, x + dx, y + dy);
                    brighter += n > 2 * v && n > v + 90;
                }
            if (same && brighter >= 7) {
                ++count;
                if (std::getenv("RT_HARD_DUMP")) std::printf("[ info ] speckle at %d,%d\n", x, y);
            }
        }
    }
    return count;
}

// Every value the renderer computes for a pixel, checked for NaN and infinity: the primary ray,
// the hit distance, point and normal, and the lit colour before clamping.
struct FiniteScan {
    long pixels = 0;
    long hits = 0;
    long non_finite = 0;
};

inline bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline FiniteScan scan_finite(const Scene& scene, const RenderSettings& settings) {
    const FrameJob job = make_frame_job(lit(scene), scene.camera, settings);
    FiniteScan out;
    std::uint64_t rays = 0;
    for (int y = 0; y < settings.height; ++y) {
        for (int x = 0; x < settings.width; ++x) {
            ++out.pixels;
            const Ray ray = primary_ray(job.camera, x, y);
            if (!finite(ray.origin) || !finite(ray.direction)) ++out.non_finite;
            Hit hit;
            if (!trace_pixel(job, x, y, hit)) continue;
            ++out.hits;
            const SurfaceHit s = surface_of(job, x, y, hit);
            const Vec3 c = apply_lighting(*job.scene, job.lighting, s, rays);
            if (!std::isfinite(hit.t) || !finite(s.point) || !finite(s.normal) || !finite(c))
                ++out.non_finite;
        }
    }
    return out;
}

}  // namespace rt::hard

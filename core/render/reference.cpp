#include "render/reference.h"

#include "lighting/adaptive_shadow.h"
#include "lighting/lighting_utils.h"
#include "lighting/shadow_calc.h"

namespace rt {
namespace {

// The nearest hit among every shape: the bounded kinds first, then the planes in index order, the
// order in which Hit::closer's tie between coincident planes keeps the lower one (as closest_hit).
bool closest_hit_of_all(const Accel& accel, const Ray& ray, Hit& hit) {
    hit = Hit{};
    double t;
    ShapePart part = ShapePart::side;
    auto keep = [&](ShapeKind kind, std::uint32_t i) {
        if (hit.closer(t, {kind, i})) hit = Hit{t, {kind, i}, part};
    };
    for (std::uint32_t i = 0; i < accel.spheres.size(); ++i)
        if (intersect(accel.spheres[i], ray, 0.0, hit.t, t)) keep(ShapeKind::sphere, i);
    for (std::uint32_t i = 0; i < accel.cylinders.size(); ++i)
        if (intersect(accel.cylinders[i], ray, 0.0, hit.t, t, part)) keep(ShapeKind::cylinder, i);
    for (std::uint32_t i = 0; i < accel.cones.size(); ++i)
        if (intersect(accel.cones[i], ray, 0.0, hit.t, t, part)) keep(ShapeKind::cone, i);
    part = ShapePart::side;
    for (std::uint32_t i = 0; i < accel.planes.size(); ++i)
        if (intersect(accel.planes[i], ray, 0.0, hit.t, t)) keep(ShapeKind::plane, i);
    return hit.found();
}

FrameJob reference_job(const PreparedScene& scene, const Camera& camera, const RenderSettings& settings) {
    return make_frame_job(
        std::shared_ptr<const PreparedScene>(std::shared_ptr<const PreparedScene>(), &scene), camera,
        settings);
}

}  // namespace

ReferencePixel reference_pixel(const PreparedScene& scene, const Camera& camera,
                               const RenderSettings& settings, int x, int y) {
    const FrameJob job = reference_job(scene, camera, settings);
    const Ray ray = primary_ray(job.camera, x, y);
    Hit hit;
    ReferencePixel r;
    if (!closest_hit_of_all(scene.accel, ray, hit)) return r;
    const SurfaceHit s = make_surface_hit(scene.accel, ray, hit);
    r.hit = true;
    r.prim = hit.prim;
    r.point = s.point;
    r.normal = s.normal;
    r.distance = s.distance;
    const Vec3 n = shading_normal(scene, s);
    const Vec3 color = surface_color(scene, s);
    const std::uint32_t pixel = std::uint32_t(y * settings.width + x);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const LitLight& light = scene.lights[i];
        const Vec3 l = glm::normalize(light.position - s.point);
        const double n_dot_l = glm::dot(n, l);
        const Vec3 reflected = 2.0 * n_dot_l * n - l;
        const double specular = fast_pow32(std::max(0.0, glm::dot(reflected, s.view_dir))) * 0.5;
        const double bias =
            calculate_shadow_bias(settings.bias, n_dot_l, bias_unit_at(s.distance), scene.coordinate_scale);
        const double gap = shadow_offset(s.point, bias);
        r.diffuse.push_back(n_dot_l);
        r.specular.push_back(specular);
        r.offset.push_back(gap);
        std::uint64_t rays = 0;
        const bool lit = n_dot_l > 0.0 && job.lighting.brightness[i] > 0.0;
        r.shadow.push_back(
            lit ? calculate_shadow_factor(
                      scene.accel, shadow_ray_origin(s.point, s.normal, bias), gap, light.position,
                      job.lighting.shadow, rays, pixel,
                      shadow_levels(color, n_dot_l + specular, job.lighting.brightness[i], light.color))
                : 0.0);
    }
    std::uint64_t rays = 0;
    r.color = apply_lighting(scene, job.lighting, s, rays, pixel);
    return r;
}

Image render_reference(const PreparedScene& scene, const Camera& camera, const RenderSettings& settings) {
    // A frame job only for what the settings make: the camera basis, the lights' brightness, the
    // ambient ratio and the LUT, as the fast renderer gets them.
    const FrameJob job =
        make_frame_job(std::shared_ptr<const PreparedScene>(std::shared_ptr<const PreparedScene>(), &scene),
                       camera, settings);
    Image image(settings.width, settings.height);
    std::uint64_t shadow_rays = 0;
    for (int y = 0; y < settings.height; ++y) {
        for (int x = 0; x < settings.width; ++x) {
            const Ray ray = primary_ray(job.camera, x, y);
            Hit hit;
            if (!closest_hit_of_all(scene.accel, ray, hit)) continue;  // the background is black
            const std::uint32_t pixel = std::uint32_t(y * settings.width + x);
            const Vec3 c = apply_lighting(scene, job.lighting, make_surface_hit(scene.accel, ray, hit),
                                          shadow_rays, pixel);
            std::uint8_t* out = image.pixel(x, y);
            for (int k = 0; k < 3; ++k) out[k] = std::uint8_t(to_byte(c[k]));
        }
    }
    return image;
}

}  // namespace rt

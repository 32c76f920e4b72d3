#include "lighting/prepared_scene.h"

#include <filesystem>
#include <map>
#include <type_traits>

#include "accel/refit.h"
#include "geometry/bounds.h"
#include "lighting/lighting_utils.h"
#include "scene/parser.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

std::string resolve_bump_path(const std::string& path, const std::string& scene_file) {
    const fs::path p(path);
    if (p.is_absolute()) return path;
    const fs::path beside_scene = fs::path(scene_file).parent_path() / p;
    std::error_code ec;
    if (fs::exists(beside_scene, ec)) return beside_scene.string();
    return path;  // relative to the working directory
}

class BumpLoader {
public:
    BumpLoader(const ParsedScene& parsed, const std::string& scene_file, std::vector<HeightMap>& maps)
        : parsed_(parsed), scene_file_(scene_file), maps_(maps) {}

    int index_of(const std::string& path) {
        if (path.empty()) return -1;
        if (auto it = loaded_.find(path); it != loaded_.end()) return it->second;
        try {
            maps_.push_back(load_height_map(resolve_bump_path(path, scene_file_)));
        } catch (const std::exception& e) {
            const BumpReference* ref = reference_of(path);
            throw SceneError(scene_file_, ref ? ref->line : 0, ref ? ref->column : 0,
                             std::string("bump map: ") + e.what());
        }
        const int index = int(maps_.size()) - 1;
        loaded_.emplace(path, index);
        return index;
    }

private:
    const BumpReference* reference_of(const std::string& path) const {
        for (const auto& ref : parsed_.bump_references) {
            if (ref.path == path) return &ref;
        }
        return nullptr;
    }

    const ParsedScene& parsed_;
    const std::string& scene_file_;
    std::vector<HeightMap>& maps_;
    std::map<std::string, int> loaded_;
};

// A colour of a scene: the parser keeps every channel in 0..255.
SurfaceLook::Rgb rgb_of(const Color8& c) {
    return {std::uint8_t(c.r), std::uint8_t(c.g), std::uint8_t(c.b)};
}

// An object's colours; its bump map is looked up by the caller.
template <class Object>
SurfaceLook colours_of(const Object& o) {
    SurfaceLook look;
    look.rgb = rgb_of(o.color);
    if (o.options.checker) {
        look.has_checker = true;
        look.checker_rgb = rgb_of(*o.options.checker);
    }
    return look;
}

template <class Object>
std::vector<SurfaceLook> looks_of(const std::vector<Object>& objects, BumpLoader& bumps) {
    std::vector<SurfaceLook> looks;
    looks.reserve(objects.size());
    for (const auto& o : objects) {
        SurfaceLook look = colours_of(o);
        look.bump_map = bumps.index_of(o.options.bump_path);
        looks.push_back(look);
    }
    return looks;
}

void set_lights(PreparedScene& lit, const Scene& scene) {
    lit.lights.clear();
    for (const auto& l : scene.lights) lit.lights.push_back({l.position, to_unit(l.color), l.brightness});
    lit.ambient_color = to_unit(scene.ambient.color);
    lit.ambient_ratio = scene.ambient.ratio;
}

// Calls f(objects of before, objects of after, kind) for each object kind.
template <class F>
void for_each_kind(const Scene& before, const Scene& after, F&& f) {
    f(before.spheres, after.spheres, ItemKind::sphere);
    f(before.planes, after.planes, ItemKind::plane);
    f(before.cylinders, after.cylinders, ItemKind::cylinder);
    f(before.cones, after.cones, ItemKind::cone);
}

// An object's share of coordinate_scale (geometry/bounds.h): the largest |coordinate| of its box,
// of a plane's point.
template <class Object>
double magnitude_of(const Object& o) {
    if constexpr (std::is_same_v<Object, Plane>) {
        return plane_scale(o);
    } else {
        const Aabb b = bounds_of(make_shape(o));
        const Vec3 m = glm::max(glm::abs(b.lo), glm::abs(b.hi));
        return std::max({m.x, m.y, m.z});
    }
}

double magnitude_of(const Camera& camera) {
    const Vec3 m = glm::abs(camera.position);
    return std::max({m.x, m.y, m.z});
}

// Tracks coordinate_scale, a maximum, through changed parts: only a part that held the maximum
// and shrank calls for a scan of the whole scene.
struct ScaleUpdate {
    double scale;
    bool rescan = false;
    void change(double before, double after) {
        if (before >= scale && after < before) rescan = true;
        scale = std::max(scale, after);
    }
};

}  // namespace

namespace {

// Everything but the BVH: the looks, lights, scale and shapes.
PreparedScene prepare_shapes(const ParsedScene& parsed, const std::string& scene_file) {
    const Scene& scene = parsed.scene;
    PreparedScene lit;
    BumpLoader bumps(parsed, scene_file, lit.height_maps);
    lit.sphere_looks = looks_of(scene.spheres, bumps);
    lit.plane_looks = looks_of(scene.planes, bumps);
    lit.cylinder_looks = looks_of(scene.cylinders, bumps);
    lit.cone_looks = looks_of(scene.cones, bumps);
    set_lights(lit, scene);
    lit.coordinate_scale = coordinate_scale(scene);
    lit.accel = accel_shapes(scene);
    return lit;
}

}  // namespace

PreparedScene prepare_scene(const ParsedScene& parsed, const std::string& scene_file, AccelMode mode) {
    PreparedScene lit = prepare_shapes(parsed, scene_file);
    if (mode == AccelMode::automatic) build_culling(lit.accel);
    return lit;
}

PreparedScene prepare_scene(ParsedScene&& parsed, const std::string& scene_file) {
    PreparedScene lit = prepare_shapes(parsed, scene_file);
    parsed = ParsedScene();  // freed here, before the BVH's memory
    build_culling(lit.accel);
    return lit;
}

std::optional<std::vector<SceneItem>> changed_objects(const Scene& before, const Scene& after,
                                                      std::size_t limit) {
    std::vector<SceneItem> changed;
    bool fits = true;
    for_each_kind(before, after, [&](const auto& old_list, const auto& new_list, ItemKind kind) {
        if (!fits) return;
        if (old_list.size() != new_list.size()) {
            fits = false;
            return;
        }
        for (std::size_t i = 0; i < old_list.size() && fits; ++i) {
            if (old_list[i] == new_list[i]) continue;
            changed.push_back({kind, i});
            fits = changed.size() <= limit;
        }
    });
    if (!fits) return std::nullopt;
    return changed;
}

bool can_update_prepared_scene(const PreparedScene& lit, const Scene& before, const Scene& after,
                               const std::vector<SceneItem>& changed) {
    const Accel& a = lit.accel;
    if (a.bounded.size() != a.spheres.size() + a.cylinders.size() + a.cones.size())
        return false;  // shapes only
    bool fits = true;
    for_each_kind(before, after, [&](const auto& old_list, const auto& new_list, ItemKind kind) {
        fits = fits && old_list.size() == new_list.size() &&
               PreparedScene::looks_of_kind(lit, shape_kind(kind)).size() == new_list.size();
        for (const SceneItem& item : changed) {
            if (fits && item.kind == kind)
                fits = item.index < new_list.size() &&
                       old_list[item.index].options.bump_path == new_list[item.index].options.bump_path;
        }
    });
    return fits;
}

bool update_prepared_scene(PreparedScene& lit, const Scene& before, const Scene& after,
                           const std::vector<SceneItem>& changed) {
    // Everything that can refuse is checked before anything changes.
    if (!can_update_prepared_scene(lit, before, after, changed)) return false;

    ScaleUpdate scale{lit.coordinate_scale};
    scale.change(magnitude_of(before.camera), magnitude_of(after.camera));
    for_each_kind(before, after, [&](const auto& old_list, const auto& new_list, ItemKind kind) {
        std::vector<SurfaceLook>& looks = PreparedScene::looks_of_kind(lit, shape_kind(kind));
        for (const SceneItem& item : changed) {
            if (item.kind != kind) continue;
            const int bump_map = looks[item.index].bump_map;  // the same path: the same map
            looks[item.index] = colours_of(new_list[item.index]);
            looks[item.index].bump_map = bump_map;
            scale.change(magnitude_of(old_list[item.index]), magnitude_of(new_list[item.index]));
            refit_object(lit.accel, after, item);
        }
    });
    lit.coordinate_scale = scale.rescan ? coordinate_scale(after) : scale.scale;
    set_lights(lit, after);
    return true;
}

}  // namespace rt

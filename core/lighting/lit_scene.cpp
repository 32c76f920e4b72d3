#include "lighting/lit_scene.h"

#include <filesystem>
#include <map>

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

template <class Object>
std::vector<SurfaceLook> looks_of(const std::vector<Object>& objects, BumpLoader& bumps) {
    std::vector<SurfaceLook> looks;
    looks.reserve(objects.size());
    for (const auto& o : objects) {
        SurfaceLook look;
        look.color = to_linear(o.color);
        if (o.options.checker) {
            look.has_checker = true;
            look.checker_color = to_linear(*o.options.checker);
        }
        look.bump_map = bumps.index_of(o.options.bump_path);
        looks.push_back(look);
    }
    return looks;
}

}  // namespace

LitScene prepare_scene(const ParsedScene& parsed, const std::string& scene_file, AccelMode mode) {
    const Scene& scene = parsed.scene;
    LitScene lit;
    BumpLoader bumps(parsed, scene_file, lit.height_maps);
    lit.sphere_looks = looks_of(scene.spheres, bumps);
    lit.plane_looks = looks_of(scene.planes, bumps);
    lit.cylinder_looks = looks_of(scene.cylinders, bumps);
    lit.cone_looks = looks_of(scene.cones, bumps);
    for (const auto& l : scene.lights) lit.lights.push_back({l.position, to_linear(l.color), l.brightness});
    lit.ambient_color = to_linear(scene.ambient.color);
    lit.ambient_ratio = scene.ambient.ratio;
    lit.coordinate_scale = coordinate_scale(scene);
    lit.accel = build_accel(scene, mode);
    return lit;
}

}  // namespace rt

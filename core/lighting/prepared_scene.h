// The prepared scene: what prepare_scene makes of a Scene for the renderer and the lighting
// module (the acceleration structure, per-object looks in unit colour, the loaded height maps and
// the lights). Built once per scene, changed in place by an edit of a few objects.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "scene/scene.h"
#include "scene/scene_item.h"
#include "texture/height_map.h"

namespace rt {

struct ParsedScene;  // scene/parser.h: the scene with the places of its bump options

// How an object looks: its colours as the file gives them (0..255) and its options, in 12 bytes
// (a million-object scene keeps one per object); color() and checker_color() are unit colours (0..1).
struct SurfaceLook {
    using Rgb = std::array<std::uint8_t, 3>;
    Rgb rgb{255, 255, 255};
    Rgb checker_rgb{0, 0, 0};
    bool has_checker = false;
    std::int32_t bump_map = -1;  // index into PreparedScene::height_maps, -1 for none

    Vec3 color() const { return unit(rgb); }
    Vec3 checker_color() const { return unit(checker_rgb); }
    // to_unit's values (c / 255.0, rounded alike at compile time), looked up: three loads per
    // shaded point as when the look kept them, where dividing cost 1% of a frame's instructions.
    static constexpr std::array<double, 256> kUnit = [] {
        std::array<double, 256> v{};
        for (int i = 0; i < 256; ++i) v[std::size_t(i)] = double(i) / 255.0;
        return v;
    }();
    static Vec3 unit(const Rgb& c) { return {kUnit[c[0]], kUnit[c[1]], kUnit[c[2]]}; }
};

struct LitLight {
    Vec3 position{0.0};
    Vec3 color{1.0};          // a unit colour (0..1)
    double brightness = 1.0;  // as in the file
};

struct PreparedScene {
    Accel accel;
    std::vector<SurfaceLook> sphere_looks, plane_looks, cylinder_looks, cone_looks;
    std::vector<HeightMap> height_maps;
    std::vector<LitLight> lights;
    Vec3 ambient_color{1.0};  // a unit colour (0..1); its ratio is a lighting setting
    double ambient_ratio = 0.0;
    double coordinate_scale = 0.0;  // largest coordinate of the objects and the camera: rounding's scale

    // The looks of one kind of shape (Self: PreparedScene or const PreparedScene).
    template <class Self>
    static auto& looks_of_kind(Self& self, ShapeKind kind) {
        constexpr std::vector<SurfaceLook> PreparedScene::*kLooks[] = {
            // in ShapeKind order
            &PreparedScene::sphere_looks, &PreparedScene::plane_looks, &PreparedScene::cylinder_looks,
            &PreparedScene::cone_looks};
        return self.*kLooks[int(kind)];
    }
    const SurfaceLook& look(PrimId prim) const { return looks_of_kind(*this, prim.kind)[prim.index]; }
};

// Builds the prepared scene and loads every bump map once (a map used twice is loaded once). A bump
// path is looked up relative to the scene file's folder first, then the working directory. A map
// that cannot be loaded throws SceneError at the place of its bump option in `scene_file`.
PreparedScene prepare_scene(const ParsedScene& parsed, const std::string& scene_file,
                            AccelMode mode = AccelMode::automatic);
// The same from a parsed scene it owns, which it frees once the shapes and looks are made, before
// the BVH is built: a million spheres then never hold the parsed scene (100 MB), the shapes and
// the build's own memory at once.
PreparedScene prepare_scene(ParsedScene&& parsed, const std::string& scene_file);

// The objects that differ between two scenes with as many objects of each kind; nothing when
// the counts differ or more than `limit` objects changed. Lights, ambient and camera are not listed.
std::optional<std::vector<SceneItem>> changed_objects(const Scene& before, const Scene& after,
                                                      std::size_t limit);

// Brings `lit`, prepared from `before`, up to `after` in place, where `after` differs from
// `before` in the objects `changed` (changed_objects) and in any lights, ambient or camera:
// their shapes are replaced and the BVH refitted (accel/refit.h), their looks recomputed. The
// result renders exactly as prepare_scene(after) does. False, with `lit` unchanged, when that
// needs prepare_scene: object counts differ, a bump path changed (its map is not loaded), or
// `lit` was prepared with AccelMode::shapes_only. No renderer may read `lit` meanwhile
// (ProgressiveRenderer::pause).
bool update_prepared_scene(PreparedScene& lit, const Scene& before, const Scene& after,
                           const std::vector<SceneItem>& changed);
// Whether update_prepared_scene would bring `lit` up to `after` (and not refuse).
bool can_update_prepared_scene(const PreparedScene& lit, const Scene& before, const Scene& after,
                               const std::vector<SceneItem>& changed);

}  // namespace rt

// The selection overlay's mask, kept in step with what it depends on.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "lighting/prepared_scene.h"
#include "render/pick.h"
#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

// Keeps the selection mask (of every selected object) in step with the selection, the scene and
// the view; recomputing it costs one primary ray per pixel inside the objects' projected bounds.
struct MaskCache {
    struct Key {  // what the mask depends on
        std::vector<SceneItem> items;
        std::shared_ptr<const PreparedScene> lit;  // held, so a new scene never reuses its address
        std::uint64_t scene_revision = 0;          // a prepared scene changed in place keeps its address
        Camera camera;
        int width = 0, height = 0;
        bool operator==(const Key&) const = default;
    } key;
    SelectionMask mask;
};

// Recomputes the mask when anything it depends on changed; returns whether it did.
bool update_mask(MaskCache& cache, const std::shared_ptr<const PreparedScene>& lit,
                 std::uint64_t scene_revision, const std::vector<SceneItem>& items, const Camera& camera,
                 int width, int height);

}  // namespace rt

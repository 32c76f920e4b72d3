#include "document/mask_cache.h"

namespace rt {

bool update_mask(MaskCache& cache, const std::shared_ptr<const PreparedScene>& lit,
                 std::uint64_t scene_revision, const std::vector<SceneItem>& items, const Camera& camera,
                 int width, int height) {
    MaskCache::Key key{items, lit, scene_revision, camera, width, height};
    if (cache.key == key) return false;
    cache.key = std::move(key);
    cache.mask = {};
    for (const SceneItem& item : items) {
        SelectionMask m = selection_mask(*lit, camera, width, height, item);
        if (cache.mask.empty()) {
            cache.mask = std::move(m);
        } else if (!m.empty()) {
            for (std::size_t i = 0; i < m.pixels.size(); ++i) cache.mask.pixels[i] |= m.pixels[i];
        }
    }
    return true;
}

}  // namespace rt

#include "accel/bvh.h"

#include <algorithm>
#include <array>

namespace rt {
namespace {

constexpr int kBins = 16;
constexpr double kTraversalCost = 1.0;  // relative to one shape test
// SAH may keep up to this many items in a leaf when splitting does not pay; bigger sets are halved.
constexpr std::uint32_t kMaxLeafItems = 16;
// Beyond this depth only median splits: the tree stays shallower than kMaxBvhDepth for any input.
constexpr int kMaxSahDepth = 48;

struct Builder {
    const std::vector<Aabb>& boxes;
    std::vector<Vec3> centers;
    std::vector<std::uint32_t>& items;
    std::vector<BvhNode>& nodes;
    int max_leaf;

    void build(std::uint32_t begin, std::uint32_t end, int depth) {
        const std::uint32_t node_index = std::uint32_t(nodes.size());
        nodes.emplace_back();
        Aabb box, centroid_box;
        for (std::uint32_t i = begin; i < end; ++i) {
            box.grow(boxes[items[i]]);
            centroid_box.grow(centers[items[i]]);
        }
        nodes[node_index].box = box;
        const std::uint32_t count = end - begin;

        std::uint32_t mid = 0;
        int axis = 0;
        const bool sah_split = count > std::uint32_t(max_leaf) && depth < kMaxSahDepth &&
                               split(begin, end, box, centroid_box, mid, axis);
        if (!sah_split) {
            if (count <= kMaxLeafItems) {
                make_leaf(node_index, begin, count);
                return;
            }
            median_split(begin, end, centroid_box, mid, axis);
        }
        nodes[node_index].axis = std::uint8_t(axis);
        build(begin, mid, depth + 1);
        nodes[node_index].offset = std::uint32_t(nodes.size());
        build(mid, end, depth + 1);
    }

    void make_leaf(std::uint32_t node_index, std::uint32_t begin, std::uint32_t count) {
        nodes[node_index].offset = begin;
        nodes[node_index].count = std::uint16_t(count);
    }

    // Binned SAH split; false when keeping a leaf is cheaper (or the centroids coincide).
    bool split(std::uint32_t begin, std::uint32_t end, const Aabb& box, const Aabb& centroid_box,
               std::uint32_t& mid, int& best_axis) {
        const std::uint32_t count = end - begin;
        double best_cost = double(count);  // cost of a leaf, in shape tests
        int best_bin = -1;
        best_axis = -1;
        const double inv_area = 1.0 / std::max(box.surface_area(), 1e-300);
        for (int axis = 0; axis < 3; ++axis) {
            const double lo = centroid_box.lo[axis], extent = centroid_box.hi[axis] - lo;
            if (!(extent > 0.0)) continue;
            std::array<Aabb, kBins> bin_box;
            std::array<std::uint32_t, kBins> bin_count{};
            for (std::uint32_t i = begin; i < end; ++i) {
                const int b = bin_of(centers[items[i]][axis], lo, extent);
                bin_box[b].grow(boxes[items[i]]);
                ++bin_count[b];
            }
            // Sweep from the right to get suffix areas, then from the left.
            std::array<double, kBins> right_area{};
            std::array<std::uint32_t, kBins> right_count{};
            Aabb acc;
            std::uint32_t n = 0;
            for (int b = kBins - 1; b > 0; --b) {
                acc.grow(bin_box[b]);
                n += bin_count[b];
                right_area[b] = acc.surface_area();
                right_count[b] = n;
            }
            acc = Aabb{};
            n = 0;
            for (int b = 0; b < kBins - 1; ++b) {
                acc.grow(bin_box[b]);
                n += bin_count[b];
                if (n == 0 || right_count[b + 1] == 0) continue;
                const double cost =
                    kTraversalCost +
                    (acc.surface_area() * n + right_area[b + 1] * right_count[b + 1]) * inv_area;
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = axis;
                    best_bin = b;
                }
            }
        }
        if (best_axis < 0) return false;
        const double lo = centroid_box.lo[best_axis], extent = centroid_box.hi[best_axis] - lo;
        auto* first = items.data() + begin;
        auto* middle = std::partition(first, items.data() + end, [&](std::uint32_t item) {
            return bin_of(centers[item][best_axis], lo, extent) <= best_bin;
        });
        mid = std::uint32_t(middle - items.data());
        return mid != begin && mid != end;
    }

    // Fallback for a node too big for a leaf that SAH will not split: halve by centroid order.
    void median_split(std::uint32_t begin, std::uint32_t end, const Aabb& centroid_box, std::uint32_t& mid,
                      int& axis) {
        const Vec3 e = centroid_box.hi - centroid_box.lo;
        axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
        mid = begin + (end - begin) / 2;
        std::nth_element(
            items.data() + begin, items.data() + mid, items.data() + end,
            [&](std::uint32_t a, std::uint32_t b) { return centers[a][axis] < centers[b][axis]; });
    }

    static int bin_of(double c, double lo, double extent) {
        const int b = int((c - lo) / extent * kBins);
        return std::clamp(b, 0, kBins - 1);
    }
};

int depth_from(const Bvh& bvh, std::uint32_t node) {
    const BvhNode& n = bvh.nodes[node];
    if (n.leaf()) return 1;
    return 1 + std::max(depth_from(bvh, node + 1), depth_from(bvh, n.offset));
}

}  // namespace

Bvh build_bvh(const std::vector<Aabb>& boxes, int max_leaf_size) {
    Bvh bvh;
    if (boxes.empty()) return bvh;
    bvh.items.resize(boxes.size());
    for (std::uint32_t i = 0; i < bvh.items.size(); ++i) bvh.items[i] = i;
    std::vector<Vec3> centers(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) centers[i] = boxes[i].center();
    bvh.nodes.reserve(2 * boxes.size());
    Builder builder{boxes, std::move(centers), bvh.items, bvh.nodes, std::max(1, max_leaf_size)};
    builder.build(0, std::uint32_t(boxes.size()), 0);
    return bvh;
}

int bvh_depth(const Bvh& bvh) {
    return bvh.nodes.empty() ? 0 : depth_from(bvh, 0);
}

}  // namespace rt

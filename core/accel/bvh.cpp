#include "accel/bvh.h"

#include <algorithm>
#include <array>

#include "geometry/lanes.h"
#include "scene/fork_join.h"
#include "scene/fresh_memory.h"

namespace rt {
namespace {

constexpr int kBins = 16;
constexpr double kTraversalCost = 1.0;  // relative to one shape test
// SAH may keep up to this many items in a leaf when splitting does not pay; bigger sets are halved.
constexpr std::uint32_t kMaxLeafItems = 16;
// Beyond this depth only median splits: the tree stays shallower than kMaxBvhDepth for any input.
constexpr int kMaxSahDepth = 48;
// A node of fewer items is a subtree that one thread builds whole; bigger nodes (the top of the
// tree) are split one by one with each pass over their items cut among the threads. The tree
// does not depend on it, nor on the thread count.
constexpr std::uint32_t kSubtreeItems = 1u << 15;
// Passes over fewer items than this run on one thread.
constexpr std::uint32_t kParallelPassItems = 1u << 14;

// An item's box and index as the passes read them: four lanes for the box's low corner and the
// index (lane 3, an exact double), four for its high corner (lane 3 zero). A node's items lie
// in order, so every pass reads memory in order, and the partition moves them whole.
struct Ref {
    Lanes4 lo, hi;
    Lanes4 center() const { return (lo + hi) * 0.5; }
    std::uint32_t index() const { return std::uint32_t(lo[3]); }
};

// std::min and std::max lane by lane (the second operand only when it is strictly beyond).
Lanes4 min_lanes(Lanes4 a, Lanes4 b) {
    return b < a ? b : a;
}
Lanes4 max_lanes(Lanes4 a, Lanes4 b) {
    return a < b ? b : a;
}

// A box in lanes (lane 3 unused), grown like Aabb::grow.
struct LaneBox {
    Lanes4 lo = Lanes4{} + Aabb::kEmptyLo, hi = Lanes4{} + Aabb::kEmptyHi;
    void grow(Lanes4 l, Lanes4 h) {
        lo = min_lanes(lo, l);
        hi = max_lanes(hi, h);
    }
    void grow(const LaneBox& b) { grow(b.lo, b.hi); }
    Aabb aabb() const { return {Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])}; }
};

struct Range {
    std::uint32_t begin = 0, end = 0;
    std::uint32_t count() const { return end - begin; }
};

// The boxes of a node's items and of their centres.
struct NodeBounds {
    LaneBox box, centroids;
    void grow(const NodeBounds& o) {
        box.grow(o.box);
        centroids.grow(o.centroids);
    }
};

// Per axis and bin, the items' boxes and counts.
struct Bins {
    std::array<std::array<LaneBox, kBins>, 3> box;
    std::array<std::array<std::uint32_t, kBins>, 3> count{};
    void grow(const Bins& o) {
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < kBins; ++b) {
                box[a][b].grow(o.box[a][b]);
                count[a][b] += o.count[a][b];
            }
        }
    }
};

// The bins of a centre on the three axes (lane 3 unused): (c - lo) / extent * kBins, clamped.
struct Binning {
    Lanes4 lo{}, extent = Lanes4{} + 1.0;
    explicit Binning(const LaneBox& centroids) {
        for (int a = 0; a < 3; ++a) {
            lo[a] = centroids.lo[a];
            extent[a] = centroids.hi[a] - centroids.lo[a];
        }
    }
    static int clamp(double b) { return std::clamp(int(b), 0, kBins - 1); }
    Lanes4 scaled(const Ref& r) const { return (r.center() - lo) / extent * double(kBins); }
};

struct Split {
    int axis = -1, bin = -1;  // axis -1: keeping a leaf is cheaper (or the centroids coincide)
};

// A subtree's nodes in depth-first order, numbered from 0; leaves point into the shared refs.
struct Subtree {
    Range range;
    int depth = 0;
    std::vector<BvhNode> nodes;
};

class Builder {
public:
    Builder(std::vector<Ref>& refs, int max_leaf, int threads)
        : refs_(refs), max_leaf_(std::uint32_t(std::max(1, max_leaf))), threads_(std::max(1, threads)) {}

    // The tree over all refs, which end in leaf order.
    std::vector<BvhNode> build() {
        split_top({0, std::uint32_t(refs_.size())}, 0);
        fork_join(int(subtrees_.size()), threads_, [&](int i) {
            Subtree& t = subtrees_[std::size_t(i)];
            build_subtree(t.range, t.depth, t.nodes);
        });
        std::vector<BvhNode> nodes;
        std::size_t total = top_.size();
        for (const Subtree& t : subtrees_) total += t.nodes.size();
        reserve_fresh(nodes, total);
        append_top(0, nodes);
        return nodes;
    }

private:
    // ---- The passes over a node's items ----

    NodeBounds bounds_of(Range r) const {
        return reduce<NodeBounds>(r, [&](Range part, NodeBounds& out) {
            for (std::uint32_t i = part.begin; i < part.end; ++i) {
                const Ref& ref = refs_[i];
                out.box.grow(ref.lo, ref.hi);
                const Lanes4 c = ref.center();
                out.centroids.grow(c, c);
            }
        });
    }

    Bins bins_of(Range r, const LaneBox& centroids) const {
        const Binning binning(centroids);
        bool binned[3];
        for (int axis = 0; axis < 3; ++axis) binned[axis] = binning.extent[axis] > 0.0;
        return reduce<Bins>(r, [&](Range part, Bins& out) {
            for (std::uint32_t i = part.begin; i < part.end; ++i) {
                const Ref& ref = refs_[i];
                const Lanes4 b = binning.scaled(ref);
                for (int axis = 0; axis < 3; ++axis) {
                    if (!binned[axis]) continue;
                    const int bin = Binning::clamp(b[axis]);
                    out.box[axis][bin].grow(ref.lo, ref.hi);
                    ++out.count[axis][bin];
                }
            }
        });
    }

    // pass(part, partial) over slices of `r` on the threads (one slice below
    // kParallelPassItems), the partial results joined in slice order. Joins are unions of boxes
    // and sums of counts, so the result does not depend on the slicing.
    template <class T, class Pass>
    T reduce(Range r, Pass&& pass) const {
        const int slices = r.count() < kParallelPassItems ? 1 : threads_;
        if (slices == 1) {
            T out;
            pass(r, out);
            return out;
        }
        std::vector<T> partial(static_cast<std::size_t>(slices));
        fork_join(slices, threads_, [&](int s) {
            const std::uint64_t n = r.count();
            pass(Range{r.begin + std::uint32_t(n * std::uint64_t(s) / std::uint64_t(slices)),
                       r.begin + std::uint32_t(n * std::uint64_t(s + 1) / std::uint64_t(slices))},
                 partial[std::size_t(s)]);
        });
        for (int s = 1; s < slices; ++s) partial[0].grow(partial[std::size_t(s)]);
        return partial[0];
    }

    // ---- Decisions (the same for a node of the top and of a subtree) ----

    // Binned SAH: the cheapest split, or none when a leaf is cheaper.
    static Split choose(const Bins& bins, const NodeBounds& b, std::uint32_t count) {
        Split best;
        double best_cost = double(count);  // cost of a leaf, in shape tests
        const double inv_area = 1.0 / std::max(b.box.aabb().surface_area(), 1e-300);
        for (int axis = 0; axis < 3; ++axis) {
            if (!(b.centroids.hi[axis] - b.centroids.lo[axis] > 0.0)) continue;
            const auto& bin_box = bins.box[axis];
            const auto& bin_count = bins.count[axis];
            // Sweep from the right to get suffix areas, then from the left.
            std::array<double, kBins> right_area{};
            std::array<std::uint32_t, kBins> right_count{};
            Aabb acc;
            std::uint32_t n = 0;
            for (int i = kBins - 1; i > 0; --i) {
                acc.grow(bin_box[i].aabb());
                n += bin_count[i];
                right_area[i] = acc.surface_area();
                right_count[i] = n;
            }
            acc = Aabb{};
            n = 0;
            for (int i = 0; i < kBins - 1; ++i) {
                acc.grow(bin_box[i].aabb());
                n += bin_count[i];
                if (n == 0 || right_count[i + 1] == 0) continue;
                const double cost =
                    kTraversalCost +
                    (acc.surface_area() * n + right_area[i + 1] * right_count[i + 1]) * inv_area;
                if (cost < best_cost) {
                    best_cost = cost;
                    best = {axis, i};
                }
            }
        }
        return best;
    }

    // Splits `r` at its SAH split or, for a node too big for a leaf that SAH will not split, at
    // the median centroid on the longest axis. Returns the split point (r.begin: make a leaf).
    std::uint32_t split(Range r, int depth, const NodeBounds& b, int& axis) {
        const std::uint32_t count = r.count();
        if (count > max_leaf_ && depth < kMaxSahDepth) {
            const Split s = choose(bins_of(r, b.centroids), b, count);
            if (s.axis >= 0) {
                const Binning binning(b.centroids);
                Ref* middle = std::partition(
                    refs_.data() + r.begin, refs_.data() + r.end,
                    [&](const Ref& ref) { return Binning::clamp(binning.scaled(ref)[s.axis]) <= s.bin; });
                const auto mid = std::uint32_t(middle - refs_.data());
                axis = s.axis;
                if (mid != r.begin && mid != r.end) return mid;
            }
        }
        if (count <= kMaxLeafItems) return r.begin;
        const Lanes4 e = b.centroids.hi - b.centroids.lo;
        axis = e[0] >= e[1] && e[0] >= e[2] ? 0 : (e[1] >= e[2] ? 1 : 2);
        const std::uint32_t mid = r.begin + count / 2;
        std::nth_element(refs_.data() + r.begin, refs_.data() + mid, refs_.data() + r.end,
                         [&](const Ref& x, const Ref& y) { return x.center()[axis] < y.center()[axis]; });
        return mid;
    }

    // ---- The tree ----

    // The top: nodes of kSubtreeItems or more, built here; smaller ones become subtrees.
    void split_top(Range r, int depth) {
        const auto index = std::uint32_t(top_.size());
        top_.emplace_back();
        if (r.count() < kSubtreeItems) {
            top_[index].count = 0;
            top_[index].offset = std::uint32_t(subtrees_.size());  // stands for subtree `offset`
            top_[index].axis = kSubtreeMark;
            subtrees_.push_back({r, depth, {}});
            return;
        }
        const NodeBounds b = bounds_of(r);
        top_[index].box = b.box.aabb();
        int axis = 0;
        const std::uint32_t mid = split(r, depth, b, axis);  // never a leaf: too many items
        top_[index].axis = std::uint8_t(axis);
        split_top({r.begin, mid}, depth + 1);
        top_[index].offset = std::uint32_t(top_.size());
        split_top({mid, r.end}, depth + 1);
    }

    void build_subtree(Range r, int depth, std::vector<BvhNode>& nodes) {
        if (nodes.empty()) reserve_fresh(nodes, 2 * std::size_t(r.count()));  // a tree of one-item leaves
        const auto index = std::uint32_t(nodes.size());
        nodes.emplace_back();
        const NodeBounds b = bounds_of(r);
        nodes[index].box = b.box.aabb();
        int axis = 0;
        const std::uint32_t mid = split(r, depth, b, axis);
        if (mid == r.begin) {
            nodes[index].offset = r.begin;
            nodes[index].count = std::uint16_t(r.count());
            return;
        }
        nodes[index].axis = std::uint8_t(axis);
        build_subtree({r.begin, mid}, depth + 1, nodes);
        nodes[index].offset = std::uint32_t(nodes.size());
        build_subtree({mid, r.end}, depth + 1, nodes);
    }

    // Appends the top node `index` and everything below it, subtrees spliced in, depth first.
    void append_top(std::uint32_t index, std::vector<BvhNode>& out) const {
        const BvhNode& n = top_[index];
        if (n.axis == kSubtreeMark) {
            const auto base = std::uint32_t(out.size());
            for (BvhNode node : subtrees_[n.offset].nodes) {
                if (!node.leaf()) node.offset += base;
                out.push_back(node);
            }
            return;
        }
        const auto at = out.size();
        out.push_back(n);
        append_top(index + 1, out);
        out[at].offset = std::uint32_t(out.size());
        append_top(n.offset, out);
    }

    static constexpr std::uint8_t kSubtreeMark = 0xff;

    std::vector<Ref>& refs_;
    std::uint32_t max_leaf_;
    int threads_;
    std::vector<BvhNode> top_;
    std::vector<Subtree> subtrees_;
};

int depth_from(const Bvh& bvh, std::uint32_t node) {
    const BvhNode& n = bvh.nodes[node];
    if (n.leaf()) return 1;
    return 1 + std::max(depth_from(bvh, node + 1), depth_from(bvh, n.offset));
}

}  // namespace

Bvh build_bvh(const std::vector<Aabb>& boxes, int max_leaf_size, int threads) {
    Bvh bvh;
    if (boxes.empty()) return bvh;
    if (threads <= 0) threads = available_threads();
    std::vector<Ref> refs;
    reserve_fresh(refs, boxes.size());
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
        const Aabb& b = boxes[i];
        refs.push_back({Lanes4{b.lo.x, b.lo.y, b.lo.z, double(i)}, Lanes4{b.hi.x, b.hi.y, b.hi.z, 0.0}});
    }
    bvh.nodes = Builder(refs, max_leaf_size, threads).build();
    reserve_fresh(bvh.items, refs.size());
    for (const Ref& r : refs) bvh.items.push_back(r.index());
    return bvh;
}

int bvh_depth(const Bvh& bvh) {
    return bvh.nodes.empty() ? 0 : depth_from(bvh, 0);
}

}  // namespace rt

#include "accel/bvh.h"

#include <algorithm>
#include <array>
#include <memory>

#include "base/fork_join.h"
#include "base/fresh_memory.h"
#include "geometry/lanes.h"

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
// index (lane 3, an exact double), four for its high corner and, in lane 3, the item's bins on the
// three axes as the last binning pass found them (4 bits each), which the partition after it reads
// instead of binning again. A node's items lie in order, so every pass reads memory in order, and
// the partition moves them whole.
struct Ref {
    Lanes4 lo, hi;
    Lanes4 center() const { return (lo + hi) * 0.5; }
    std::uint32_t index() const { return std::uint32_t(lo[3]); }
    int bin(int axis) const { return int(hi[3]) >> (4 * axis) & 15; }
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
// Per axis and bin, the items' boxes and counts.
struct Bins {
    std::array<bool, 3> binned{};  // axes whose centroids spread: the others' bins stay unset
    std::array<std::array<LaneBox, kBins>, 3> box;
    std::array<std::array<std::uint32_t, kBins>, 3> count;

    // Empty bins for the binned axes only: a small node pays for 16 bins an axis it splits on.
    explicit Bins(const std::array<bool, 3>& axes) : binned(axes) {
        for (int a = 0; a < 3; ++a) {
            count[a].fill(0);
            if (binned[a]) box[a].fill(LaneBox{});
        }
    }
    void add(int axis, int bin, Lanes4 lo, Lanes4 hi) {
        box[axis][bin].grow(lo, hi);
        ++count[axis][bin];
    }
    void grow(const Bins& o) {
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < kBins && binned[a]; ++b) {
                box[a][b].grow(o.box[a][b]);
                count[a][b] += o.count[a][b];
            }
        }
    }
};

// The bins of a centre on the three axes (lane 3 unused): (c - lo) * (kBins / extent), clamped.
// A multiplication per item and pass, not a division (the 1M-sphere build: 435 -> 388 ms).
struct Binning {
    using Ints4 = std::int32_t __attribute__((vector_size(16)));
    Lanes4 lo{}, extent{}, scale{};  // lane 3 (the index) scales to 0; so does an axis of no extent
    explicit Binning(const LaneBox& centroids) {
        for (int a = 0; a < 3; ++a) {
            lo[a] = centroids.lo[a];
            extent[a] = centroids.hi[a] - centroids.lo[a];
            scale[a] = extent[a] > 0.0 ? double(kBins) / extent[a] : 0.0;
        }
    }
    Lanes4 scaled(const Ref& r) const { return (r.center() - lo) * scale; }
    // The three axes' bins at once: truncated, clamped to [0, kBins).
    Ints4 bins(const Ref& r) const {
        Ints4 b = __builtin_convertvector(scaled(r), Ints4);
        b = b < 0 ? 0 : b;
        return b > kBins - 1 ? kBins - 1 : b;
    }
};

struct Split {
    int axis = -1, bin = -1;  // axis -1: keeping a leaf is cheaper (or the centroids coincide)
};

// How a node's items were cut: [begin, mid) and [mid, end), along `axis`; mid == begin for a
// leaf. The halves' bounds come with it when the partition found them.
struct Cut {
    std::uint32_t mid = 0;
    int axis = 0;
    bool bounded = false;
    NodeBounds left, right;
};

// std::partition (libstdc++'s algorithm, so the items end in the same order) that also grows
// the bounds of each half by every item as it takes its place there.
template <class Pred>
Ref* partition_with_bounds(Ref* first, Ref* last, Pred&& pred, NodeBounds& left, NodeBounds& right) {
    auto grow = [](NodeBounds& b, const Ref& r) {
        b.box.grow(r.lo, r.hi);
        const Lanes4 c = r.center();
        b.centroids.grow(c, c);
    };
    for (;;) {
        for (;; ++first) {
            if (first == last) return first;
            if (!pred(*first)) break;
            grow(left, *first);
        }
        for (--last;; --last) {
            if (first == last) {
                grow(right, *first);
                return first;
            }
            if (pred(*last)) break;
            grow(right, *last);
        }
        std::swap(*first, *last);
        grow(left, *first);
        grow(right, *last);
        ++first;
    }
}

// A subtree's nodes in depth-first order, numbered from 0; leaves point into the shared refs.
struct Subtree {
    Range range;
    int depth = 0;
    NodeBounds bounds;
    bool bounded = false;
    std::vector<BvhNode> nodes;
};

class Builder {
public:
    Builder(Ref* refs, std::uint32_t count, int max_leaf, int threads)
        : refs_(refs),
          count_(count),
          max_leaf_(std::uint32_t(std::max(1, max_leaf))),
          threads_(std::max(1, threads)) {}

    // The tree over all refs, which end in leaf order.
    std::vector<BvhNode> build() {
        split_top({0, count_}, 0, nullptr);
        fork_join(int(subtrees_.size()), threads_, [&](int i) {
            Subtree& t = subtrees_[std::size_t(i)];
            build_subtree(t.range, t.depth, t.bounded ? &t.bounds : nullptr, t.nodes);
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
        NodeBounds bounds;
        reduce(r, bounds, [&](Range part, NodeBounds& out) {
            for (std::uint32_t i = part.begin; i < part.end; ++i) {
                const Ref& ref = refs_[i];
                out.box.grow(ref.lo, ref.hi);
                const Lanes4 c = ref.center();
                out.centroids.grow(c, c);
            }
        });
        return bounds;
    }

    // Adds the items of `r` to `bins` (made for the node's centroids) and notes each item's bins
    // in it (Ref::bin).
    void bin(Range r, const Binning& binning, Bins& bins) {
        static_assert(kBins == 16, "Ref::bin holds 4 bits an axis");
        reduce(r, bins, [&](Range part, Bins& out) {
            for (std::uint32_t i = part.begin; i < part.end; ++i) {
                // The item is read once and its bins are stored last: a load of the high corner
                // after the store into it waited for the store (no forwarding), a third of the build.
                const Ref ref = refs_[i];
                const Binning::Ints4 b = binning.bins(ref);
                for (int axis = 0; axis < 3; ++axis) {
                    if (out.binned[axis]) out.add(axis, b[axis], ref.lo, ref.hi);
                }
                refs_[i].hi[3] = double(b[0] | b[1] << 4 | b[2] << 8);
            }
        });
    }

    // pass(part, partial) over slices of `r` on the threads (one slice below
    // kParallelPassItems), the partial results joined in slice order. Joins are unions of boxes
    // and sums of counts, so the result does not depend on the slicing.
    // Every partial result starts as `out` is given (empty).
    template <class T, class Pass>
    void reduce(Range r, T& out, Pass&& pass) const {
        const int slices = r.count() < kParallelPassItems ? 1 : threads_;
        if (slices == 1) {
            pass(r, out);
            return;
        }
        std::vector<T> partial(static_cast<std::size_t>(slices), out);
        fork_join(slices, threads_, [&](int s) {
            const std::uint64_t n = r.count();
            pass(Range{r.begin + std::uint32_t(n * std::uint64_t(s) / std::uint64_t(slices)),
                       r.begin + std::uint32_t(n * std::uint64_t(s + 1) / std::uint64_t(slices))},
                 partial[std::size_t(s)]);
        });
        for (const T& p : partial) out.grow(p);
    }

    // ---- Decisions (the same for a node of the top and of a subtree) ----

    // Binned SAH: the cheapest split, or none when a leaf is cheaper.
    // Only the filled bins are swept: an empty bin leaves both sides' boxes and counts as they
    // are, so a cut after it costs what the cut before it costs and never wins (the first of
    // equal costs does). The choice is the one a sweep over all bins makes.
    static Split choose(const Bins& bins, const NodeBounds& b, std::uint32_t count) {
        Split best;
        double best_cost = double(count);  // cost of a leaf, in shape tests
        const double inv_area = 1.0 / std::max(b.box.aabb().surface_area(), 1e-300);
        for (int axis = 0; axis < 3; ++axis) {
            if (!bins.binned[axis]) continue;
            int filled[kBins];
            int m = 0;
            for (int i = 0; i < kBins; ++i) {
                if (bins.count[axis][i] > 0) filled[m++] = i;
            }
            auto bin = [&](int j) -> const LaneBox& { return bins.box[axis][filled[j]]; };
            // Sweep from the right to get suffix areas, then from the left.
            double right_area[kBins];
            std::uint32_t right_count[kBins];
            LaneBox acc;
            std::uint32_t n = 0;
            for (int j = m - 1; j > 0; --j) {
                acc.grow(bin(j));
                n += bins.count[axis][filled[j]];
                right_area[j] = acc.aabb().surface_area();
                right_count[j] = n;
            }
            acc = LaneBox{};
            n = 0;
            for (int j = 0; j + 1 < m; ++j) {
                acc.grow(bin(j));
                n += bins.count[axis][filled[j]];
                const double cost =
                    kTraversalCost +
                    (acc.aabb().surface_area() * n + right_area[j + 1] * right_count[j + 1]) * inv_area;
                if (cost < best_cost) {
                    best_cost = cost;
                    best = {axis, filled[j]};
                }
            }
        }
        return best;
    }

    // Cuts `r` at its SAH split or, for a node too big for a leaf that SAH will not split, at
    // the median centroid on the longest axis.
    Cut split(Range r, int depth, const NodeBounds& b) {
        const std::uint32_t count = r.count();
        Cut cut;
        cut.mid = r.begin;
        if (count > max_leaf_ && depth < kMaxSahDepth) {
            const Binning binning(b.centroids);
            Bins bins({binning.extent[0] > 0.0, binning.extent[1] > 0.0, binning.extent[2] > 0.0});
            bin(r, binning, bins);
            const Split s = choose(bins, b, count);
            if (s.axis >= 0) {
                const Ref* middle = partition_with_bounds(
                    refs_ + r.begin, refs_ + r.end, [&](const Ref& ref) { return ref.bin(s.axis) <= s.bin; },
                    cut.left, cut.right);
                cut.mid = std::uint32_t(middle - refs_);
                cut.axis = s.axis;
                cut.bounded = true;
                if (cut.mid != r.begin && cut.mid != r.end) return cut;
            }
        }
        cut.bounded = false;
        cut.mid = r.begin;
        if (count <= kMaxLeafItems) return cut;
        const Lanes4 e = b.centroids.hi - b.centroids.lo;
        const int axis = e[0] >= e[1] && e[0] >= e[2] ? 0 : (e[1] >= e[2] ? 1 : 2);
        cut.axis = axis;
        cut.mid = r.begin + count / 2;
        std::nth_element(refs_ + r.begin, refs_ + cut.mid, refs_ + r.end,
                         [&](const Ref& x, const Ref& y) { return x.center()[axis] < y.center()[axis]; });
        return cut;
    }

    // ---- The tree ----

    // The top: nodes of kSubtreeItems or more, built here; smaller ones become subtrees.
    // `known`: the node's bounds when its parent's partition found them.
    void split_top(Range r, int depth, const NodeBounds* known) {
        const auto index = std::uint32_t(top_.size());
        top_.emplace_back();
        if (r.count() < kSubtreeItems) {
            top_[index].count = 0;
            top_[index].offset = std::uint32_t(subtrees_.size());  // stands for subtree `offset`
            top_[index].axis = kSubtreeMark;
            subtrees_.push_back({r, depth, known ? *known : NodeBounds{}, known != nullptr, {}});
            return;
        }
        const NodeBounds b = known ? *known : bounds_of(r);
        top_[index].box = FloatBox(b.box.aabb());
        const Cut cut = split(r, depth, b);  // never a leaf: too many items
        top_[index].axis = std::uint8_t(cut.axis);
        split_top({r.begin, cut.mid}, depth + 1, cut.bounded ? &cut.left : nullptr);
        top_[index].offset = std::uint32_t(top_.size());
        split_top({cut.mid, r.end}, depth + 1, cut.bounded ? &cut.right : nullptr);
    }

    void build_subtree(Range r, int depth, const NodeBounds* known, std::vector<BvhNode>& nodes) {
        if (nodes.empty()) nodes.reserve(r.count());  // about 0.7 nodes an item: the vector rarely grows
        const auto index = std::uint32_t(nodes.size());
        nodes.emplace_back();
        const NodeBounds b = known ? *known : bounds_of(r);
        nodes[index].box = FloatBox(b.box.aabb());
        const Cut cut = split(r, depth, b);
        if (cut.mid == r.begin) {
            nodes[index].offset = r.begin;
            nodes[index].count = std::uint16_t(r.count());
            return;
        }
        nodes[index].axis = std::uint8_t(cut.axis);
        build_subtree({r.begin, cut.mid}, depth + 1, cut.bounded ? &cut.left : nullptr, nodes);
        nodes[index].offset = std::uint32_t(nodes.size());
        build_subtree({cut.mid, r.end}, depth + 1, cut.bounded ? &cut.right : nullptr, nodes);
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

    Ref* refs_;
    std::uint32_t count_;
    std::uint32_t max_leaf_;
    int threads_;
    std::vector<BvhNode> top_;
    std::vector<Subtree> subtrees_;
};

}  // namespace

Bvh build_bvh_here(std::size_t count, const std::function<Aabb(std::uint32_t)>& box_of, int max_leaf_size,
                   int threads) {
    Bvh bvh;
    if (count == 0) return bvh;
    if (threads <= 0) threads = available_threads();
    // Filled on the threads; new[] leaves the pages untouched until each thread writes its slice.
    const auto n = std::uint32_t(count);
    std::unique_ptr<Ref[]> refs(new Ref[n]);
    advise_huge_pages(refs.get(), n * sizeof(Ref));
    for_each_slice(n, threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Aabb b = box_of(std::uint32_t(i));
            refs[i] = {Lanes4{b.lo.x, b.lo.y, b.lo.z, double(i)}, Lanes4{b.hi.x, b.hi.y, b.hi.z, 0.0}};
        }
    });
    bvh.nodes = Builder(refs.get(), n, max_leaf_size, threads).build();
    reserve_fresh(bvh.items, n);
    bvh.items.resize(n);
    for_each_slice(n, threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) bvh.items[i] = refs[i].index();
    });
    return bvh;
}

}  // namespace rt

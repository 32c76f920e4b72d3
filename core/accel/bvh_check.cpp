#include "accel/bvh_check.h"

#include <vector>

namespace rt {

namespace {

struct Checker {
    const Bvh& bvh;
    const std::function<Aabb(std::uint32_t)>& box_of;
    BoxFit fit;
    std::vector<std::uint8_t> seen;
    std::string fault;

    bool contains(const FloatBox& outer, const FloatBox& inner) const {
        for (int k = 0; k < 3; ++k)
            if (inner.lo[k] < outer.lo[k] || inner.hi[k] > outer.hi[k]) return false;
        return true;
    }

    // The union of the items' boxes below `node`; sets `fault` at the first problem.
    Aabb check(std::uint32_t node, int depth) {
        Aabb box;
        if (!fault.empty()) return box;
        if (node >= bvh.nodes.size()) return fail("a child index past the nodes", node), box;
        if (depth > kMaxBvhDepth) return fail("deeper than kMaxBvhDepth", node), box;
        const BvhNode& n = bvh.nodes[node];
        if (n.leaf()) {
            if (std::size_t(n.offset) + n.count > bvh.items.size())
                return fail("a leaf past the items", node), box;
            for (std::uint32_t i = n.offset; i < n.offset + n.count; ++i) {
                const std::uint32_t item = bvh.items[i];
                if (item >= seen.size()) return fail("an item index past the count", node), box;
                if (seen[item]++) return fail("an item in two leaves", node), box;
                box.grow(box_of(item));
            }
        } else {
            if (n.offset <= node + 1) return fail("the right child before the left one", node), box;
            if (n.axis >= 3) return fail("a split axis over 2", node), box;
            box.grow(check(node + 1, depth + 1));
            box.grow(check(n.offset, depth + 1));
        }
        const FloatBox holds(box);
        const bool ok = fit == BoxFit::exact ? holds == n.box : contains(n.box, holds);
        if (!ok && fault.empty())
            fail(fit == BoxFit::exact ? "a box not its items' bounds" : "a box that misses an item", node);
        return box;
    }

    void fail(const char* what, std::uint32_t node) {
        if (fault.empty()) fault = std::string(what) + " (node " + std::to_string(node) + ")";
    }
};

}  // namespace

std::string bvh_fault(const Bvh& bvh, std::size_t count, const std::function<Aabb(std::uint32_t)>& box_of,
                      BoxFit fit) {
    if (bvh.nodes.empty())
        return count == 0 ? std::string() : "no nodes over " + std::to_string(count) + " items";
    Checker c{bvh, box_of, fit, std::vector<std::uint8_t>(count, 0), {}};
    c.check(0, 1);
    if (c.fault.empty() && bvh.items.size() != count) c.fault = "items not the count given";
    for (std::size_t i = 0; i < count && c.fault.empty(); ++i)
        if (c.seen[i] != 1) c.fault = "item " + std::to_string(i) + " in no leaf";
    return c.fault;
}

}  // namespace rt

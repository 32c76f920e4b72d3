#include "document/scene_change.h"

#include <algorithm>
#include <string>

#include "base/invariants.h"
#include "document/alignment.h"

namespace rt {

namespace {

// A hunk's run as it is removed and as it is put in, for a direction.
template <class T>
const std::vector<T>& removed(const Run<T>& r, Direction d) {
    return d == Direction::forward ? r.before : r.after;
}
template <class T>
const std::vector<T>& put(const Run<T>& r, Direction d) {
    return d == Direction::forward ? r.after : r.before;
}

// list[index, index + remove) becomes `in`, moving the tail once.
template <class T>
void splice(std::vector<T>& list, std::size_t index, std::size_t remove, const std::vector<T>& in) {
    const std::size_t common = std::min(remove, in.size());
    std::copy_n(in.begin(), common, list.begin() + std::ptrdiff_t(index));
    const auto at = list.begin() + std::ptrdiff_t(index + common);
    if (remove > common) {
        list.erase(at, at + std::ptrdiff_t(remove - common));
    } else if (in.size() > common) {
        list.insert(at, in.begin() + std::ptrdiff_t(common), in.end());
    }
}

// "" when `list` holds `expected` at `index`, as a hunk's before (or, backward, its after) must.
template <class T>
std::string hunk_fault(const std::vector<T>& list, std::size_t index, const std::vector<T>& expected) {
    if (index + expected.size() > list.size())
        return "elements [" + std::to_string(index) + ", " + std::to_string(index + expected.size()) +
               ") of " + std::to_string(list.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        if (!(list[index + i] == expected[i])) return "element " + std::to_string(index + i) + " differs";
    return {};
}

template <class T>
void apply_one(Scene& scene, std::size_t index, const Run<T>& run, Direction d) {
    if constexpr (std::is_same_v<T, Ambient>) {
        scene.ambient = put(run, d).front();
    } else if constexpr (std::is_same_v<T, Camera>) {
        scene.camera = put(run, d).front();
    } else {
        RT_CHECK_INVARIANT("a hunk applies to the list it was made for",
                           hunk_fault(elements<T>(scene), index, removed(run, d)));
        splice(elements<T>(scene), index, removed(run, d).size(), put(run, d));
    }
}

// The hunks of one kind increase and do not overlap, so that every index is the element's place
// in the list the change makes: then they apply in one pass over the list.
template <class T>
bool in_one_pass_order(const std::vector<const Hunk*>& hunks) {
    for (std::size_t i = 1; i < hunks.size(); ++i) {
        if (hunks[i]->index < hunks[i - 1]->index + std::get<Run<T>>(hunks[i - 1]->run).after.size())
            return false;
    }
    return true;
}

template <class T>
void apply_in_one_pass(std::vector<T>& list, const std::vector<const Hunk*>& hunks, Direction d) {
    std::vector<T> out;
    std::size_t size = list.size();
    for (const Hunk* h : hunks) {
        const Run<T>& r = std::get<Run<T>>(h->run);
        size = size - removed(r, d).size() + put(r, d).size();
    }
    out.reserve(size);
    std::size_t from = 0;  // in `list`
    for (const Hunk* h : hunks) {
        const Run<T>& r = std::get<Run<T>>(h->run);
        // Forward, the index is a place in `out`; backward, a place in `list`.
        const std::size_t keep = d == Direction::forward ? h->index - out.size() : h->index - from;
        out.insert(out.end(), list.begin() + std::ptrdiff_t(from),
                   list.begin() + std::ptrdiff_t(from + keep));
        from += keep + removed(r, d).size();
        out.insert(out.end(), put(r, d).begin(), put(r, d).end());
    }
    out.insert(out.end(), list.begin() + std::ptrdiff_t(from), list.end());
    list = std::move(out);
}

// More structural hunks of one kind than this go through apply_in_one_pass (each splice moves the
// list's tail: a reload that deletes every tenth line of a million would take minutes).
constexpr std::size_t kOnePassHunks = 16;

template <class T>
void apply_kind(Scene& scene, const SceneChange& change, Direction d) {
    std::vector<const Hunk*> hunks;
    for (const Hunk& h : change.hunks) {
        if (std::holds_alternative<Run<T>>(h.run)) hunks.push_back(&h);
    }
    if (hunks.empty()) return;
    if constexpr (kIsList<T>) {
        if (hunks.size() > kOnePassHunks && in_one_pass_order<T>(hunks)) {
            apply_in_one_pass(elements<T>(scene), hunks, d);
            return;
        }
    }
    if (d == Direction::backward) std::reverse(hunks.begin(), hunks.end());
    for (const Hunk* h : hunks) apply_one(scene, h->index, std::get<Run<T>>(h->run), d);
}

template <class T>
void diff_one(const T& from, const T& to, std::vector<Hunk>& out) {
    if (!(from == to)) out.push_back(make_hunk<T>(0, {from}, {to}));
}

// Where place p goes through a hunk replacing r elements at s with w.
std::optional<std::size_t> through(std::size_t p, std::size_t s, std::size_t r, std::size_t w,
                                   bool position) {
    if (p < s || (position && p == s)) return p;
    if (p >= s + r) return p + w - r;
    if (position) return s + std::min(p - s, w);
    if (p - s < w) return p;  // paired by position: the same element, changed
    return std::nullopt;
}

template <class T>
std::size_t string_bytes(const T& e) {
    if constexpr (requires { e.options.bump_path; }) {
        const std::string& s = e.options.bump_path;
        return s.capacity() > std::string().capacity() ? s.capacity() + 1 : 0;
    } else {
        return 0;
    }
}

}  // namespace

std::size_t Hunk::before_size() const {
    return std::visit([](const auto& r) { return r.before.size(); }, run);
}

std::size_t Hunk::after_size() const {
    return std::visit([](const auto& r) { return r.after.size(); }, run);
}

void apply_change(Scene& scene, const SceneChange& change, Direction d) {
    // Kinds are independent lists, so each kind's hunks apply on their own, in their order.
    apply_kind<Ambient>(scene, change, d);
    apply_kind<Camera>(scene, change, d);
    apply_kind<Light>(scene, change, d);
    apply_kind<Sphere>(scene, change, d);
    apply_kind<Plane>(scene, change, d);
    apply_kind<Cylinder>(scene, change, d);
    apply_kind<Cone>(scene, change, d);
}

template <class T>
void diff_lists(const std::vector<T>& from, const std::vector<T>& to, std::vector<Hunk>& out) {
    for_each_stretch(
        equal_runs(from, to), from.size(), to.size(),
        [&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1) {
            out.push_back(make_hunk<T>(j0,
                                       {from.begin() + std::ptrdiff_t(i0), from.begin() + std::ptrdiff_t(i1)},
                                       {to.begin() + std::ptrdiff_t(j0), to.begin() + std::ptrdiff_t(j1)}));
        },
        [](std::size_t, std::size_t, std::size_t) {});
}

template void diff_lists(const std::vector<Light>&, const std::vector<Light>&, std::vector<Hunk>&);
template void diff_lists(const std::vector<Sphere>&, const std::vector<Sphere>&, std::vector<Hunk>&);
template void diff_lists(const std::vector<Plane>&, const std::vector<Plane>&, std::vector<Hunk>&);
template void diff_lists(const std::vector<Cylinder>&, const std::vector<Cylinder>&, std::vector<Hunk>&);
template void diff_lists(const std::vector<Cone>&, const std::vector<Cone>&, std::vector<Hunk>&);

SceneChange diff_scenes(const Scene& from, const Scene& to) {
    SceneChange c;
    diff_one(from.ambient, to.ambient, c.hunks);
    diff_one(from.camera, to.camera, c.hunks);
    diff_lists(from.lights, to.lights, c.hunks);
    diff_lists(from.spheres, to.spheres, c.hunks);
    diff_lists(from.planes, to.planes, c.hunks);
    diff_lists(from.cylinders, to.cylinders, c.hunks);
    diff_lists(from.cones, to.cones, c.hunks);
    return c;
}

std::optional<SceneItem> remap_item(SceneItem item, const SceneChange& change, Direction d, bool position) {
    std::size_t p = item.index;
    auto step = [&](const Hunk& h) {
        if (h.kind() != item.kind || item.kind == ItemKind::ambient || item.kind == ItemKind::camera)
            return true;
        const std::size_t r = d == Direction::forward ? h.before_size() : h.after_size();
        const std::size_t w = d == Direction::forward ? h.after_size() : h.before_size();
        const std::optional<std::size_t> q = through(p, h.index, r, w, position);
        if (!q) return false;
        p = *q;
        return true;
    };
    if (d == Direction::forward) {
        for (const Hunk& h : change.hunks)
            if (!step(h)) return std::nullopt;
    } else {
        for (auto h = change.hunks.rbegin(); h != change.hunks.rend(); ++h)
            if (!step(*h)) return std::nullopt;
    }
    return SceneItem{item.kind, p};
}

std::optional<std::vector<SceneItem>> objects_changed_in_place(const SceneChange& change) {
    std::vector<SceneItem> items;
    for (const Hunk& h : change.hunks) {
        const ItemKind k = h.kind();
        if (k == ItemKind::ambient || k == ItemKind::camera || k == ItemKind::light) continue;
        if (h.before_size() != h.after_size()) return std::nullopt;
        for (std::size_t i = 0; i < h.after_size(); ++i) {
            const SceneItem item{k, h.index + i};
            if (std::find(items.begin(), items.end(), item) == items.end()) items.push_back(item);
        }
    }
    return items;
}

std::vector<SceneItem> inserted_items(const SceneChange& change, Direction d) {
    std::vector<SceneItem> out;
    const std::size_t n = change.hunks.size();
    if (n > 64) return out;  // only small changes (an edit of a few elements) are asked this
    for (std::size_t i = 0; i < n; ++i) {
        const Hunk& h = change.hunks[i];
        const std::size_t r = d == Direction::forward ? h.before_size() : h.after_size();
        const std::size_t w = d == Direction::forward ? h.after_size() : h.before_size();
        if (r != 0) continue;
        SceneChange rest;  // the hunks applied after this one, in the direction's order
        if (d == Direction::forward) {
            rest.hunks.assign(change.hunks.begin() + std::ptrdiff_t(i + 1), change.hunks.end());
        } else {
            rest.hunks.assign(change.hunks.begin(), change.hunks.begin() + std::ptrdiff_t(i));
        }
        for (std::size_t k = 0; k < w; ++k) {
            if (const auto item = remap_item({h.kind(), h.index + k}, rest, d)) out.push_back(*item);
        }
    }
    return out;
}

bool changes_bump_paths(const SceneChange& change) {
    for (const Hunk& h : change.hunks) {
        const bool changes = std::visit(
            [](const auto& r) {
                using T = typename std::decay_t<decltype(r.before)>::value_type;
                if constexpr (requires(const T& t) { t.options.bump_path; }) {
                    if (r.before.size() != r.after.size()) {
                        return std::any_of(r.after.begin(), r.after.end(),
                                           [](const T& t) { return !t.options.bump_path.empty(); });
                    }
                    for (std::size_t i = 0; i < r.before.size(); ++i) {
                        if (r.before[i].options.bump_path != r.after[i].options.bump_path) return true;
                    }
                }
                return false;
            },
            h.run);
        if (changes) return true;
    }
    return false;
}

std::size_t change_bytes(const SceneChange& change) {
    std::size_t bytes = change.hunks.capacity() * sizeof(Hunk);
    for (const Hunk& h : change.hunks) {
        bytes += std::visit(
            [](const auto& r) {
                using T = typename std::decay_t<decltype(r.before)>::value_type;
                std::size_t b = (r.before.capacity() + r.after.capacity()) * sizeof(T);
                for (const T& e : r.before) b += string_bytes(e);
                for (const T& e : r.after) b += string_bytes(e);
                return b;
            },
            h.run);
    }
    return bytes;
}

}  // namespace rt

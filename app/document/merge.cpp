#include "document/merge.h"

#include <algorithm>
#include <cstdint>

#include "document/document.h"
#include "document/item_names.h"
#include "scene/alignment.h"

namespace rt {

namespace {

// One side (ours or theirs) against the base, per element.
struct SideMap {
    std::vector<std::int64_t> to_side;    // per base element: its index on the side, -1 deleted
    std::vector<std::int64_t> from_base;  // per side element: the base element it is, -1 inserted
    std::vector<bool> modified;           // per base element: its value differs on the side
    std::vector<bool> moved;              // per base element: it stands elsewhere on the side
};

// Beyond this many comparisons, deleted and inserted elements are not searched for moves.
constexpr double kMaxMoveComparisons = 1e6;

template <class T>
SideMap side_map(const std::vector<T>& base, const std::vector<T>& side) {
    SideMap m;
    m.to_side.assign(base.size(), -1);
    m.from_base.assign(side.size(), -1);
    m.modified.assign(base.size(), false);
    m.moved.assign(base.size(), false);
    auto link = [&](std::size_t i, std::size_t j) {
        m.to_side[i] = std::int64_t(j);
        m.from_base[j] = std::int64_t(i);
        m.modified[i] = !(base[i] == side[j]);
    };
    for_each_stretch(
        equal_runs(base, side), base.size(), side.size(),
        [&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1) {
            for (std::size_t k = 0; k < std::min(i1 - i0, j1 - j0); ++k) link(i0 + k, j0 + k);
        },
        [&](std::size_t i0, std::size_t j0, std::size_t length) {
            for (std::size_t k = 0; k < length; ++k) link(i0 + k, j0 + k);
        });
    // An element deleted in one place and inserted, unchanged, in another was moved.
    std::vector<std::size_t> deleted, inserted;
    for (std::size_t i = 0; i < base.size(); ++i)
        if (m.to_side[i] < 0) deleted.push_back(i);
    for (std::size_t j = 0; j < side.size(); ++j)
        if (m.from_base[j] < 0) inserted.push_back(j);
    if (double(deleted.size()) * double(inserted.size()) > kMaxMoveComparisons) return m;
    for (const std::size_t i : deleted) {
        for (const std::size_t j : inserted) {
            if (m.from_base[j] >= 0 || !(base[i] == side[j])) continue;
            m.to_side[i] = std::int64_t(j);
            m.from_base[j] = std::int64_t(i);
            m.moved[i] = true;
            break;
        }
    }
    return m;
}

// A hunk being gathered from consecutive replaced, deleted and inserted elements.
template <class T>
struct OpenHunk {
    explicit OpenHunk(std::vector<Hunk>& to) : out(to) {}
    std::vector<Hunk>& out;
    bool open = false;
    std::size_t index = 0;
    Run<T> run;
    void add(std::size_t at, const T* removed, const T* inserted) {
        if (!open) {
            open = true;
            index = at;
        }
        if (removed) run.before.push_back(*removed);
        if (inserted) run.after.push_back(*inserted);
    }
    void close() {
        if (!open) return;
        out.push_back({index, std::move(run)});
        run = {};
        open = false;
    }
};

// last[i]: ours' index of the last base element up to i that ours keeps in its place, -1 none.
std::vector<std::int64_t> last_kept(const SideMap& o) {
    const std::size_t n = o.to_side.size();
    std::vector<std::int64_t> last(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const bool kept = o.to_side[i] >= 0 && !o.moved[i];
        last[i] = kept ? o.to_side[i] : (i > 0 ? last[i - 1] : -1);
    }
    return last;
}

// What goes in front of ours' element `place`: theirs' insertions and moves (with their value)
// and the places of elements ours deleted and theirs changed (a conflict), in theirs' order.
template <class T>
struct Extra {
    std::size_t place, order;
    const T* value;
    bool conflict;
};

// The extras sorted by place, then theirs' order; `moved_away` marks ours' elements that theirs
// moved elsewhere.
template <class T>
std::vector<Extra<T>> theirs_extras(const SideMap& o, const SideMap& t, const std::vector<T>& ours,
                                    const std::vector<T>& theirs, std::vector<bool>& moved_away) {
    const std::vector<std::int64_t> last_o = last_kept(o);
    // Ours' place for what theirs put after base element `anchor` (-1: at the start): after ours'
    // element for it, before ours' own insertions there.
    auto place_after = [&](std::int64_t anchor) {
        return anchor < 0 ? std::size_t(0) : std::size_t(last_o[std::size_t(anchor)] + 1);
    };
    std::vector<Extra<T>> extras;
    std::int64_t anchor = -1;
    for (std::size_t k = 0; k < theirs.size(); ++k) {
        const std::int64_t i = t.from_base[k];
        if (i >= 0 && !t.moved[std::size_t(i)]) {
            anchor = i;
            continue;
        }
        if (i < 0) {
            extras.push_back({place_after(anchor), k, &theirs[k], false});
            continue;
        }
        const std::int64_t j = o.to_side[std::size_t(i)];
        if (j < 0) continue;  // ours deleted what theirs only moved
        moved_away[std::size_t(j)] = true;
        extras.push_back(
            {place_after(anchor), k, o.modified[std::size_t(i)] ? &ours[std::size_t(j)] : &theirs[k], false});
    }
    for (std::size_t i = 0; i < o.to_side.size(); ++i) {
        if (o.to_side[i] < 0 && t.to_side[i] >= 0 && t.modified[i])
            extras.push_back({place_after(std::int64_t(i)), std::size_t(t.to_side[i]),
                              &theirs[std::size_t(t.to_side[i])], true});
    }
    std::sort(extras.begin(), extras.end(), [](const Extra<T>& a, const Extra<T>& b) {
        return a.place != b.place ? a.place < b.place : a.order < b.order;
    });
    return extras;
}

// The merge written while walking ours in order: hunks over ours, and the conflicts, at merged
// index `at`.
template <class T>
struct MergeWalk {
    ItemKind kind;
    const SideMap &o, &t;
    const std::vector<T>&ours, &theirs;
    const std::vector<bool>& moved_away;
    MergeResult& result;
    OpenHunk<T> hunk;
    std::size_t at = 0;

    void conflict(Conflict::Kind k, const T* value) {
        Run<T> r;
        if (value) r.after.push_back(*value);
        result.conflicts.push_back({k, {kind, at}, {at, std::move(r)}});
    }

    void extra(const Extra<T>& e) {
        if (!e.conflict) {
            hunk.add(at++, nullptr, e.value);
            return;
        }
        hunk.close();
        conflict(Conflict::Kind::deleted_here, e.value);
    }

    // Ours' element j with what theirs did to it.
    void element(std::size_t j) {
        const std::int64_t i = o.from_base[j];
        const bool ours_changed = i >= 0 && o.modified[std::size_t(i)];
        if (moved_away[j]) {
            hunk.add(at, &ours[j], nullptr);
            return;
        }
        if (i < 0) {  // ours inserted it
            hunk.close();
            ++at;
            return;
        }
        const std::int64_t k = t.to_side[std::size_t(i)];
        if (k < 0) {  // theirs deleted it
            if (!ours_changed) {
                hunk.add(at, &ours[j], nullptr);
                return;
            }
            hunk.close();
            conflict(Conflict::Kind::deleted_in_file, nullptr);
            ++at;
            return;
        }
        const T& their = theirs[std::size_t(k)];
        if (t.modified[std::size_t(i)] && !ours_changed) {
            hunk.add(at++, &ours[j], &their);
            return;
        }
        hunk.close();
        if (t.modified[std::size_t(i)] && !(ours[j] == their))
            conflict(Conflict::Kind::changed_on_both_sides, &their);
        ++at;
    }
};

template <class T>
void merge_list(ItemKind kind, const std::vector<T>& base, const std::vector<T>& ours,
                const std::vector<T>& theirs, MergeResult& result) {
    const SideMap o = side_map(base, ours), t = side_map(base, theirs);
    std::vector<bool> moved_away(ours.size(), false);
    const std::vector<Extra<T>> extras = theirs_extras(o, t, ours, theirs, moved_away);
    MergeWalk<T> walk{kind, o, t, ours, theirs, moved_away, result, OpenHunk<T>(result.change.hunks)};
    auto extra = extras.begin();
    for (std::size_t j = 0; j <= ours.size(); ++j) {
        for (; extra != extras.end() && extra->place == j; ++extra) walk.extra(*extra);
        if (j == ours.size()) break;
        walk.element(j);
    }
    walk.hunk.close();
}

template <class T>
void merge_one(ItemKind kind, const T& base, const T& ours, const T& theirs, MergeResult& result) {
    if (ours == theirs || theirs == base) return;
    if (ours == base) {
        result.change.hunks.push_back(make_hunk<T>(0, {ours}, {theirs}));
        return;
    }
    result.conflicts.push_back(
        {Conflict::Kind::changed_on_both_sides, {kind, 0}, make_hunk<T>(0, {}, {theirs})});
}

}  // namespace

MergeResult merge_scenes(const Scene& base, const Scene& ours, const Scene& theirs) {
    MergeResult r;
    merge_one(ItemKind::ambient, base.ambient, ours.ambient, theirs.ambient, r);
    merge_one(ItemKind::camera, base.camera, ours.camera, theirs.camera, r);
    merge_list(ItemKind::light, base.lights, ours.lights, theirs.lights, r);
    merge_list(ItemKind::sphere, base.spheres, ours.spheres, theirs.spheres, r);
    merge_list(ItemKind::plane, base.planes, ours.planes, theirs.planes, r);
    merge_list(ItemKind::cylinder, base.cylinders, ours.cylinders, theirs.cylinders, r);
    merge_list(ItemKind::cone, base.cones, ours.cones, theirs.cones, r);
    return r;
}

std::string describe(const Conflict& c) {
    const std::string name = item_label(c.item);
    switch (c.kind) {
        case Conflict::Kind::changed_on_both_sides:
            return name + ": changed here and in the file";
        case Conflict::Kind::deleted_in_file:
            return name + ": changed here, deleted in the file";
        case Conflict::Kind::deleted_here:
            break;
    }
    return name + ": deleted here, changed in the file";
}

}  // namespace rt

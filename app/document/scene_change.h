// A change of a scene by element: what an undo step holds (the changed elements before and after,
// never the whole state), what a reload and a merge apply. A change is a list of hunks, each a run
// of elements of one kind replaced by another run: a field edit is a hunk of one element, an added
// object a hunk with nothing before, a deleted one a hunk with nothing after, a paste or a
// multi-selection drag several hunks in one change.
#pragma once

#include <cstddef>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_item.h"
#include "scene/scene_visit.h"

namespace rt {

template <class T>
struct Run {
    std::vector<T> before, after;
    bool operator==(const Run&) const = default;
};

// The variant's alternatives follow ItemKind's order (ambient first): kind() is index() + 1.
using AnyRun =
    std::variant<Run<Ambient>, Run<Camera>, Run<Light>, Run<Sphere>, Run<Plane>, Run<Cylinder>, Run<Cone>>;

// [index, index + before.size()) of the kind's list becomes `after`; the ambient light and the
// camera are lists of one (index 0, one element before and after).
struct Hunk {
    std::size_t index = 0;
    AnyRun run;
    ItemKind kind() const { return ItemKind(run.index() + 1); }
    std::size_t before_size() const;
    std::size_t after_size() const;
    bool operator==(const Hunk&) const = default;
};

// The hunks apply in order, each index counted in the list as the hunks before it left it.
struct SceneChange {
    std::vector<Hunk> hunks;
    bool empty() const { return hunks.empty(); }
    bool operator==(const SceneChange&) const = default;
};

enum class Direction { forward, backward };

template <class T>
Hunk make_hunk(std::size_t index, std::vector<T> before, std::vector<T> after) {
    return {index, Run<T>{std::move(before), std::move(after)}};
}

// Makes the change (forward) or takes it back (backward). The scene must be the one it was made
// for (forward) or the one it made (backward).
void apply_change(Scene& scene, const SceneChange& change, Direction direction);

// The change that makes `to` of `from`: per kind, the elements are matched in order
// (scene/alignment.h); between matched runs, elements are paired by position (changed), the rest
// deleted or inserted. Hunks come per kind in ItemKind order, by increasing index.
SceneChange diff_scenes(const Scene& from, const Scene& to);
template <class T>
void diff_lists(const std::vector<T>& from, const std::vector<T>& to, std::vector<Hunk>& out);

// Where an element (or, with `position`, an insertion place) of the scene before the change is
// in the scene after it (backward: the other way); none when the change deleted it.
std::optional<SceneItem> remap_item(SceneItem item, const SceneChange& change, Direction direction,
                                    bool position = false);

// The objects the change replaces in place (each hunk as many after as before), by index; none
// when it adds or deletes objects.
std::optional<std::vector<SceneItem>> objects_changed_in_place(const SceneChange& change);

// The elements the change leaves where it inserted them (backward: those it deleted, as they come
// back), in the scene it makes.
std::vector<SceneItem> inserted_items(const SceneChange& change, Direction direction);

// Whether any hunk of an object changes its bump map path (its map must be loaded then).
bool changes_bump_paths(const SceneChange& change);

// Heap bytes the change holds (its vectors and any out-of-line strings).
std::size_t change_bytes(const SceneChange& change);

}  // namespace rt

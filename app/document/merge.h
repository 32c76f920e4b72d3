// The three-way merge of a scene file that changed on disk while the document has unsaved edits:
// base (the text last loaded or saved), ours (the document) and theirs (the file now). Elements
// are matched per kind and in order (scene/alignment.h) against the base on each side, an element that
// moved (deleted in one place, the same element inserted in another) counts as moved. Changes to
// different elements are all kept; an element changed on both sides to different values, or
// changed on one side and deleted on the other, is a conflict: ours is kept and the conflict
// says how to take theirs instead.
#pragma once

#include <string>
#include <vector>

#include "document/scene_change.h"

namespace rt {

struct Conflict {
    enum class Kind {
        changed_on_both_sides,  // ours kept; theirs is `theirs`
        deleted_in_file,        // ours (changed) kept; theirs deleted it
        deleted_here,           // ours deleted it (kept deleted); theirs changed it to `theirs`
    };
    Kind kind = Kind::changed_on_both_sides;
    // The element in the document (deleted_here: the place where theirs would go back).
    SceneItem item;
    // Theirs' version as a hunk at item.index: one element after (none for deleted_in_file); its
    // `before` is filled from the document when it is taken.
    Hunk theirs;
    bool operator==(const Conflict&) const = default;
};

struct MergeResult {
    SceneChange change;  // what the merge does to ours
    std::vector<Conflict> conflicts;
};

MergeResult merge_scenes(const Scene& base, const Scene& ours, const Scene& theirs);

// "sphere 2: changed here and in the file", for the conflict bar.
std::string describe(const Conflict& conflict);

}  // namespace rt

// The writer that keeps a file's layout, which a save uses: the file's own text with only what
// changed rewritten (writer.h writes the changed lines), and the bump map paths of a scene saved
// into another folder.
#pragma once

#include <string>

#include "scene/parser.h"
#include "scene/scene.h"

namespace rt {

// `old_text` (a scene file that parses) with the elements of `scene` in place of its own, matched
// per kind and in order (scene/alignment.h): an unchanged element's line keeps its spacing and comment,
// a changed one becomes the writer's line, a deleted one goes and a new one follows the element
// before it (a kind's first new element goes at the end). Comments and blank lines stay. The
// writer's whole text when the result would not read back to `scene` (or `old_text` does not
// parse). `name` is the file name errors would carry. `places`, when given, gets where the result's
// elements stand.
std::string write_keeping_layout(const std::string& old_text, const Scene& scene, const std::string& name,
                                 ScenePlaces* places = nullptr);

// A bump map path of a scene file at `from_file`, for the same map from a file at `to_file`: an
// absolute path stays, a relative one that finds the map from to_file's folder stays, any other
// relative one that finds it (from from_file's folder, else the working directory, as the loader
// looks) becomes relative to to_file's folder. A path that finds nothing, or whose new form would
// not be one token of the format (a space or '#'), stays as it is.
std::string rebased_bump_path(const std::string& path, const std::string& from_file,
                              const std::string& to_file);

}  // namespace rt

// The .rt parser. Every error names FILE:LINE:COLUMN, what was expected and what was found.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

// A scene error: bad syntax, a value out of range, a missing element, an unreadable file or
// bump map. what() is "FILE:LINE:COLUMN: message"; line 0 means the error has no place in the text
// (e.g. the file cannot be opened) and what() is then "FILE: message". A missing element is reported
// at the file's last line, column 1.
class SceneError : public std::runtime_error {
public:
    SceneError(std::string file, int line, int column, const std::string& message);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }
    const std::string& message() const { return message_; }

private:
    std::string file_;
    int line_;
    int column_;
    std::string message_;
};

// Where a bump option was written, so a map that fails to load can point at it.
struct BumpReference {
    std::string path;  // as written
    int line = 0;
    int column = 0;  // column of the path's first character
};

// Where an element was written: the line and the column of its identifier.
struct SourcePlace {
    int line = 0;
    int column = 0;
    bool operator==(const SourcePlace&) const = default;
};

// The place of every element, by kind and in the scene's order (lights[i] is scene.lights[i]),
// so that messages about a parsed scene (a bump map that fails to load, a scene warning) can
// point at its line.
struct ScenePlaces {
    SourcePlace ambient, camera;
    std::vector<SourcePlace> lights, spheres, planes, cylinders, cones;
};

// The places of a kind that forms a list: a light or an object kind (P: ScenePlaces or const).
template <class P>
auto& place_list(P& places, ItemKind kind) {
    constexpr std::vector<SourcePlace> ScenePlaces::*kLists[] = {
        // in ItemKind order from `light`
        &ScenePlaces::lights, &ScenePlaces::spheres, &ScenePlaces::planes, &ScenePlaces::cylinders,
        &ScenePlaces::cones};
    return places.*kLists[int(kind) - int(ItemKind::light)];
}

// Where `item` was written; line 0 for an item the places do not hold.
inline SourcePlace place_of(const ScenePlaces& places, SceneItem item) {
    if (item.kind == ItemKind::ambient) return places.ambient;
    if (item.kind == ItemKind::camera) return places.camera;
    if (item.kind == ItemKind::none) return {};
    const std::vector<SourcePlace>& list = place_list(places, item.kind);
    return item.index < list.size() ? list[item.index] : SourcePlace{};
}

struct ParsedScene {
    Scene scene;
    std::vector<BumpReference> bump_references;
    ScenePlaces places;
};

// How parse_scene splits the text: into `parts` pieces at line ends, parsed on all hardware
// threads and joined in order (0: one part per thread for a big text, a single part for a small
// one). Every split gives the same scene, places, bump references and first error.
// `fragment`: the text is a piece of a scene (a paste), so no element is required; A and C may
// still appear at most once (their places' line 0 says they are absent) and every other rule holds.
struct ParseOptions {
    int parts = 0;
    bool fragment = false;
};

// Parses .rt text; `file_name` is used in error messages only. Throws SceneError.
ParsedScene parse_scene(std::string_view text, const std::string& file_name,
                        const ParseOptions& options = {});

// Reads and parses a file (any name is accepted; bump files are not opened). Throws SceneError;
// a file that is missing, a directory or blank says so ("FILE: does not exist", "FILE: is a
// directory, not a scene file", "FILE: " + kEmptySceneFile).
ParsedScene parse_scene_file(const std::string& path);
inline constexpr const char* kEmptySceneFile = "is empty: expected a scene (an A, a C and an L line)";

}  // namespace rt

// The views Ctrl+1..9 stores and 1..9 recalls, per scene file, kept in one file of the state
// folder ("views.txt") with a line per stored view:
//     <slot> <position x y z> <direction x y z> <fov> <pivot distance> <absolute scene path>
// The numbers are written in the shortest form that reads back to the same double, so a recalled
// view is the stored one to the last bit. Lines that do not parse are skipped (a hand edit, a
// file of another version): what parses still loads.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace rt {

constexpr int kViewSlots = 9;

struct SavedView {
    Camera camera;
    double pivot_distance = 1.0;  // how far ahead of the camera orbiting turned about
    bool operator==(const SavedView&) const = default;
};

using ViewSlots = std::array<std::optional<SavedView>, kViewSlots>;  // slot 1 at [0]
using StoredViews = std::map<std::string, ViewSlots>;                // by the scene's absolute path

// The key of a scene file: its absolute path, normalised ("a/./b.rt" and "a/b.rt" are one file).
std::string view_key(const std::string& scene_path);

StoredViews parse_stored_views(std::string_view text);
std::string stored_views_text(const StoredViews& views);

// The file's views; none when it is missing or unreadable (`file` empty: no state folder).
StoredViews load_stored_views(const std::string& file);

// The view in `slot` (1..9) of the scene, if one was stored.
std::optional<SavedView> saved_view(const StoredViews& views, const std::string& scene_path, int slot);

// Stores `view` in `slot` (1..9) of the scene: in `views`, and in `file` read again first (another
// window may have stored views since) and written atomically. Throws std::runtime_error when the
// file cannot be written (`views` holds the view all the same); `file` empty: `views` only.
void store_view(const std::string& file, StoredViews& views, const std::string& scene_path, int slot,
                const SavedView& view);

}  // namespace rt

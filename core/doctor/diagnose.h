// The scene doctor: warnings about a scene that parses and renders, but not as its author most
// likely meant (a camera inside a sphere, a light in a plane, nothing in view...). A pure function
// of the parsed scene, the image size and the shadow settings; a warning never blocks a render.
// Every warning is certain: it is given only where the renderer's own arithmetic and tolerances
// make its consequence true (README "Scene doctor").
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "lighting/shadow_sampling.h"
#include "scene/parser.h"
#include "scene/scene_item.h"

namespace rt {

// What the checks need to know of the render that will follow.
struct DiagnoseSettings {
    int width = 1280, height = 720;     // image size: what "smaller than a pixel" is measured against
    double radius = 0.6;                // of each light's disc
    double bias = 0.001;                // base shadow bias
    Sampler sampler = kDefaultSampler;  // with `samples`: how far from its light a shadow sample lies
    int samples = 16;
};

struct Finding {
    std::string name;     // short and stable, e.g. "camera-inside-object" (README lists them all)
    SceneItem item;       // the element the warning is about
    SourcePlace place;    // its line and the column of its identifier
    std::string message;  // "<what>; <consequence>"
    bool operator==(const Finding&) const = default;
};

// Every finding, in the order of their places in the file.
std::vector<Finding> diagnose_scene(const ParsedScene& parsed, const DiagnoseSettings& settings);

// The first `per_kind` findings of each name (those diagnose_scene lists first, in its order) and
// how many each name found in all: a field of a million tiny spheres keeps ten findings, not a
// million of 250 bytes each.
struct DiagnoseSummary {
    std::vector<Finding> findings;
    std::vector<std::pair<std::string, std::size_t>> counts;  // by name, in name order
};
DiagnoseSummary diagnose_scene(const ParsedScene& parsed, const DiagnoseSettings& settings,
                               std::size_t per_kind);

// The findings of one kind (one name): a field of a million small spheres has hundreds of
// thousands, which no one reads one by one. The first few in file order are its examples; past
// them, one line says how many there are ("589,437 spheres are smaller than a pixel at 1280x720").
constexpr std::size_t kExamplesPerGroup = 3;
struct FindingGroup {
    std::string name;
    std::vector<Finding> examples;  // the first kExamplesPerGroup, in file order
    std::size_t count = 0;          // findings of this kind, examples included
    std::string summary;            // "" when the examples are all of them
    bool operator==(const FindingGroup&) const = default;
};

// diagnose_scene's findings grouped by name, the groups in the order of their first examples;
// findings past a group's examples are counted, not kept (as diagnose_scene with a per_kind).
std::vector<FindingGroup> diagnose_grouped(const ParsedScene& parsed, const DiagnoseSettings& settings);
// How many findings the groups cover.
std::size_t warned_items(const std::vector<FindingGroup>& groups);

// "FILE:LINE:COL: warning: MESSAGE", like the parser's errors.
std::string format_finding(const std::string& file, const Finding& finding);
// "FILE: warning: SUMMARY" of a group that has one.
std::string format_summary(const std::string& file, const FindingGroup& group);

// 589437 as "589,437".
std::string with_thousands(std::size_t n);

// The renderer's lengths near the point `at`, in one place so that every check follows the
// renderer's shadow offset, which is local: it grows with the distance from the camera.
struct Tolerances {
    // How far a computed hit point may lie off the surface: calculate_shadow_bias's rounding floor,
    // 64 ulps of the largest coordinate (of the objects, the camera and `at`).
    double rounding = 0.0;
    // The shortest offset of a shadow ray's origin from its surface (calculate_shadow_bias at
    // n.l = 1, never below `rounding`): the renderer does not tell apart a point and a surface
    // closer than this.
    double surface = 0.0;
    double offset = 0.0;  // the longest such offset (calculate_shadow_bias at n.l = 0)
    double reach = 0.0;   // the farthest any shadow sample lies from its light's centre
};
Tolerances renderer_tolerances(const Scene& scene, const DiagnoseSettings& settings, const Vec3& at);

}  // namespace rt

// The scenes rt-bench measures: the original's perf scenes and stress scene, a mixed scene of all
// four primitives with checker and bump, and seeded fields of N spheres above a plane, generated
// in memory, or written to a temporary .rt file and parsed from it (never stored).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/parser.h"

namespace rtbench {

struct BenchScene {
    std::string name;
    rt::ParsedScene parsed;
    std::string file;            // what bump paths are resolved against (a virtual path for generated scenes)
    double radius = 0.6;         // light radius to render with (generated fields scale it with their size)
    double parse_ms = 0.0;       // parse_scene_file of its file (median); 0 for a scene made in memory
    std::size_t file_bytes = 0;  // the file's size
    std::size_t primitives() const { return parsed.scene.object_count(); }
};

// The folder of the original's scenes rt-bench reads: $RT_SCENES, else the installed data's `bench`
// (cli/data_dir.h), else tests/seed-scenes of the source tree.
std::filesystem::path seed_scene_dir();

// The original's perf scenes, from seed_scene_dir()/perf.
std::vector<std::string> perf_scene_names();

// Every scene of a full report, and the few of --quick.
std::vector<std::string> all_scene_names();
std::vector<std::string> quick_scene_names();

// The Embree reference renderer's frame time for a scene with a speed target (docs/performance.md)
// (1440x900, 16 samples, seed), or 0 when it has none.
double embree_reference_ms(const std::string& name);

// N spheres of radius 0.5..1 on or above the plane y = 0, spread so that the density is the same
// for every N, a camera framing the field and `lights` lights above it. Same seed, same scene.
rt::Scene make_sphere_field(std::size_t spheres, int lights, std::uint64_t seed);

// The field with the spheres' centres and diameters rounded to thousandths, as a file would give
// them: 43 bytes a sphere as .rt text (1M spheres: 43 MB).
rt::Scene round_sphere_field(rt::Scene field);

// Spheres, cylinders and cones on a checker plane, one of them bump-mapped, two lights.
rt::Scene make_mixed_scene();

// Scenes hard for adaptive penumbra sampling (its widened sweep): a room lit from inside, whose
// objects' penumbrae cover much of the floor and walls ("room_inside"); 300 small spheres floating
// under a broad light ("small_spheres"); a light just beside a large sphere, whose penumbra spreads
// over the floor ("light_near_occluder").
std::vector<std::string> hard_scene_names();
rt::Scene make_hard_scene(const std::string& name);

// Every valid seed scene by the name make_scene takes: valid/ and the top-level scenes by their file
// names, perf/ as perf_scene_names().
std::vector<std::string> seed_scene_names();

// A scene by name: a perf scene ("perf_spheres_20"), a seed scene of seed_scene_names(), "mixed", a
// hard scene of hard_scene_names(), or
// "spheres_<N>_<L>L" with N as 100, 1k, 10k, 100k, 1M (or a plain number); "spheres_<N>_<L>L_file"
// is that field rounded (round_sphere_field), written to a temporary file and parsed from it
// (parse_ms median of `parse_repeats`); "NAME@rR" is that scene rendered with light radius R.
// Throws std::invalid_argument for other names and rt::SceneError when a file does not parse.
BenchScene make_scene(const std::string& name, int parse_repeats = 1);

// Writes the field "spheres_<N>_<L>L" (rounded, as its _file scene) to `path`, so that other
// programs (rt-render, rt-preview) can be measured on the very file rt-bench parses. Throws
// std::invalid_argument for other names and std::runtime_error when the file cannot be written.
void write_field_file(const std::string& name, const std::filesystem::path& path);

// Throws std::invalid_argument when make_scene does not know the name (without making the scene).
void check_scene_name(const std::string& name);

}  // namespace rtbench

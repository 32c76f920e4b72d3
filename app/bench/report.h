// The report: Markdown tables for stdout and docs/performance.md, the CSV, and a log-log SVG plot of error
// against time per sampler (written by hand, no dependencies).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rtbench {

// One scene of the speed table (1440x900, 16 samples, default sampler).
struct SpeedRow {
    std::string scene;
    std::size_t primitives = 0;
    int lights = 0;
    double parse_ms = 0.0;       // parsing the scene's file, median; 0 for a scene made in memory
    std::size_t file_bytes = 0;  // its size
    double build_ms = 0.0;       // BVH (acceleration structure) build, median
    double frame_ms = 0.0, frame_min_ms = 0.0, frame_max_ms = 0.0;  // the default sampler
    double seed_frame_ms = 0.0;                                     // the seed sampler, median
    double progressive_ms = 0.0;  // the default sampler rendered progressively to convergence, median
    // Embree's frame (seed), median: measured by the Embree backend when embree_measured, else
    // the typed-in independent Embree reference where it has one, else 0.
    double reference_ms = 0.0;
    bool embree_measured = false;
    double embree_build_ms = 0.0, embree_peak_mib = 0.0;
    double embree_rmse = 0.0;  // its image against our seed image, 8-bit levels
    int embree_max_diff = 0;
    // The same for the Embree float renderer ("Embree at its best", embree_float.h), when it ran
    // (not on scenes with checkers or bump maps): build, frame median, its image against ours.
    bool embree_float_measured = false;
    double embree_float_build_ms = 0.0, embree_float_ms = 0.0, embree_float_rmse = 0.0;
    int embree_float_max_diff = 0, embree_float_pixels = 0;
    int repeats = 0;
    double primary_mrays_s = 0.0, shadow_mrays_s = 0.0;
    double peak_mib = 0.0;
    double bytes_per_prim = 0.0;
    double edit_ms = 0.0;          // edit to first coarse pass (update + coarse), median
    double coarse_ms = 0.0;        // of which the coarse pass
    bool edit_refitted = false;    // the edit updated the prepared scene in place (else rebuilt it)
    int edit_fresh_max_diff = -1;  // edited frame against a fresh build's, max channel difference
};

// One point of the speed-against-error sweep.
struct ErrorRow {
    std::string scene;
    std::string sampler;
    int samples = 0;
    double ms = 0.0;  // median time per converged frame at the sweep size
    double rmse = 0.0, max_err = 0.0, banding = 0.0, band_levels = 0.0, rmse_all = 0.0;
    std::size_t penumbra_px = 0;
    double penumbra_rays = 0.0;  // mean shadow rays per penumbra pixel
};

// Per sampler and sample count over all scenes: geometric means of ms and rmse (scenes with an
// empty penumbra left out), mean max_err, banding and band_levels.
std::vector<ErrorRow> summarize(const std::vector<ErrorRow>& rows);

std::string speed_table(const std::vector<SpeedRow>& rows);
// Our build, frame (seed) and peak RSS beside the Embree backend's and the images' difference;
// without the backend, the typed-in reference frame times, saying so.
std::string embree_table(const std::vector<SpeedRow>& rows);
std::string error_table(const std::vector<ErrorRow>& rows, bool with_scene);

// Largest |offset| of each sampler's unit-disc LUT at each count (1 = the disc's rim): the
// samplers other than seed must keep every point inside.
std::string disc_table(const std::vector<int>& counts);

// Adaptive sampling's target: a point of the adaptive rows with penumbra RMSE <= 0.5 levels
// within 1.5x the time of the default sampler's 16-sample frame, on each scene.
inline constexpr double kAdaptiveTargetRmse = 0.5, kAdaptiveTimeRatio = 1.5;
inline constexpr const char* kAdaptiveRow = "adaptive";  // the sweep's name for the adaptive rows

// Per scene: the default 16-sample frame, the fastest adaptive row within the RMSE target (else
// the most accurate), their time ratio and whether the target is met.
std::string adaptive_table(const std::vector<ErrorRow>& rows);

inline constexpr const char* kCsvHeader =
    "scene,sampler,samples,ms,rmse,max_err,banding,band_levels,rmse_all,penumbra_px,penumbra_rays";
std::string error_csv(const std::vector<ErrorRow>& rows);

// Small multiples: the summary panel first ("all scenes", geometric means), then one panel per
// scene; x = ms per frame, y = rmse in 8-bit levels, both logarithmic, one line per sampler.
std::string error_svg(const std::vector<ErrorRow>& rows, const std::string& caption);

// Writes `text` to `path` through a temporary file and rename(); throws std::runtime_error.
void write_text_file(const std::string& path, const std::string& text);

// Replaces the text between "<!-- rt-bench:begin -->" and "<!-- rt-bench:end -->" of `document`;
// returns false (and leaves it) when the markers are missing.
bool replace_marked_section(std::string& document, const std::string& body);

}  // namespace rtbench

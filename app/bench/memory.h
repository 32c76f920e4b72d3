// Memory: the process's peak resident set (Linux /proc) and the bytes the scene's data structures
// hold, estimated from the capacities of their vectors (core has no memory query).
#pragma once

#include <cstddef>

#include "lighting/prepared_scene.h"

namespace rtbench {

// VmHWM of /proc/self/status in bytes (0 where unavailable).
std::size_t peak_rss_bytes();
// VmRSS in bytes (0 where unavailable).
std::size_t current_rss_bytes();
// Resets VmHWM to the current RSS (writes 5 to /proc/self/clear_refs), so the next
// peak_rss_bytes() covers only what follows; false where the kernel does not allow it.
bool reset_peak_rss();

// Heap bytes of the acceleration structure (shapes, BVH, bounds) and of a prepared scene (its accel,
// looks and height maps).
std::size_t accel_bytes(const rt::Accel& accel);
std::size_t prepared_scene_bytes(const rt::PreparedScene& scene);

}  // namespace rtbench

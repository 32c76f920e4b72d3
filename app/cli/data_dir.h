// Where an installed program finds its data: the shaders, the default scene and its textures, and
// rt-bench's scenes live in `share/rtpreview` of the prefix the programs are installed to.
#pragma once

#include <filesystem>

namespace rt::cli {

// The folder of the running binary (from /proc/self/exe), or empty when that cannot be read.
std::filesystem::path executable_dir();

// `<folder of the running binary>/../share/rtpreview` (the install layout's own relative path) when
// that folder exists, else empty: a program run from the build tree uses the source tree instead.
// Relative to the binary, so a prefix that is moved or unpacked elsewhere still works.
std::filesystem::path installed_data_dir();

}  // namespace rt::cli

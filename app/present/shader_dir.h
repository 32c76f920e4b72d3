// Where the presenter's GLSL sources are found at run time.
#pragma once

#include <string>

namespace rt {

// The folder holding the presenter's shaders (present.vert, present.frag, selection.frag): `override_dir`
// when given (--shaders DIR), else `<folder of the running binary>/shaders`, else the source tree's
// SHADER_DIR. Throws std::runtime_error naming every path it tried.
std::string find_shader_dir(const std::string& override_dir);

}  // namespace rt

// Turns a Scene back into .rt text that parse_scene reads back to an equal Scene.
#pragma once

#include <string>

#include "scene/scene.h"

namespace rt {

std::string write_scene(const Scene& scene);

// One element's line as write_scene writes it, line end included, appended to `out`.
void write_element(std::string& out, const Ambient& ambient);
void write_element(std::string& out, const Camera& camera);
void write_element(std::string& out, const Light& light);
void write_element(std::string& out, const Sphere& sphere);
void write_element(std::string& out, const Plane& plane);
void write_element(std::string& out, const Cylinder& cylinder);
void write_element(std::string& out, const Cone& cone);

}  // namespace rt

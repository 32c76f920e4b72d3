// Joins the parsed parts of a text, in text order, into the scene that one part covering the
// whole text gives: the same elements and places, and the first error by line, including those
// that only the whole text shows (a second A or C, a missing element, too many objects).
#pragma once

#include <string>
#include <vector>

#include "scene/parser.h"
#include "scene/part_parser.h"

namespace rt::parsing {

// `objects` holds every part's objects and their places (lines counted in each part); it is
// moved into the result. Throws the first SceneError, its line counted from the text's start.
// A `fragment` needs no A, C or L line.
ParsedScene assemble_scene(std::vector<PartResult>& parts, ParsedScene& objects, const std::string& file,
                           bool fragment = false);

}  // namespace rt::parsing

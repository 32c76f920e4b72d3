// Parses one part of a .rt text (a run of whole lines) into its elements. The objects go
// straight into lists made for every part at once, each part filling its own slots of them, so
// that no object is held twice or copied (a million spheres are 100 MB).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/element_kinds.h"
#include "scene/parser.h"

namespace rt::parsing {

// An A or C line. Whether it is the text's first is only known once the parts are joined.
struct Declaration {
    const Identifier* id;
    int line, column;
};

// What parsing a part of the text gives, with lines counted from 1 in the part. Parsing stops
// at the part's first error. The objects and their places go into the whole scene's lists
// (`objects`), from the part's first slot of each kind on; the rest is the part's own.
struct PartResult {
    ParsedScene parsed;  // ambient, camera, lights and bump references, with their places
    ParsedScene* objects = nullptr;
    ElementCounts first, filled;  // slots of each kind of object: the part's first, and filled
    std::vector<Declaration> declarations;
    int lines = 0;
    std::optional<SceneError> error;
};

// Makes `counts` slots of each kind of object, and of their places, in `objects`.
void make_slots(ParsedScene& objects, const ElementCounts& counts);

// Parses `text` into `out`, whose `objects` and `first` are set; the first error goes into
// out.error. `file` names the text in messages.
void parse_part(std::string_view text, const std::string& file, PartResult& out);

}  // namespace rt::parsing

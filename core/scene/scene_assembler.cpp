// Parts count their lines from 1; the join shifts every line by the lines of the parts before.
#include "scene/scene_assembler.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <iterator>
#include <string>
#include <utility>

namespace rt::parsing {

namespace {

int line_at(std::int64_t offset, int line) {
    return int(std::min<std::int64_t>(offset + line, INT_MAX));
}

template <class T>
void append(std::vector<T>& to, std::vector<T>& from) {
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

class SceneAssembler {
public:
    SceneAssembler(const std::string& file, bool fragment) : file_(file), fragment_(fragment) {}

    ParsedScene assemble(std::vector<PartResult>& parts, ParsedScene& objects) {
        result_ = std::move(objects);
        std::int64_t offset = 0;  // lines before the part
        for (PartResult& part : parts) {
            check_declarations(part, offset);
            if (part.error) {
                const SceneError& e = *part.error;
                throw SceneError(file_, line_at(offset, e.line()), e.column(), e.message());
            }
            append_part(part, offset);
            offset += part.lines;
        }
        check_complete(std::max(line_at(offset, 0), 1));
        return std::move(result_);
    }

private:
    // A and C may appear once; the error points at the second one and names the first. It comes
    // before any error of the second one's fields, on its line or after.
    void check_declarations(const PartResult& part, std::int64_t offset) {
        for (const Declaration& d : part.declarations) {
            if (part.error && d.line > part.error->line()) break;
            const int line = line_at(offset, d.line);
            int& first_line = d.id->kind == ItemKind::ambient ? ambient_line_ : camera_line_;
            if (first_line != 0) {
                throw SceneError(file_, line, d.column,
                                 std::string(d.id->name) + ": expected one '" + std::string(d.id->text) +
                                     "' line, found a second one (already declared at line " +
                                     std::to_string(first_line) + ")");
            }
            first_line = line;
        }
    }

    void append_part(PartResult& result, std::int64_t offset) {
        ParsedScene& part = result.parsed;
        auto shifted = [&](SourcePlace p) { return SourcePlace{line_at(offset, p.line), p.column}; };
        // The part's objects are in place already; their lines count from the text's start now.
        auto shift_slots = [&](std::vector<SourcePlace>& places, ItemKind kind) {
            const std::size_t first = result.first[kind], end = first + result.filled[kind];
            if (offset != 0)
                for (std::size_t i = first; i < end; ++i) places[i] = shifted(places[i]);
        };
        Scene& s = result_.scene;
        ScenePlaces& places = result_.places;
        if (part.places.ambient.line != 0) {
            s.ambient = part.scene.ambient;
            places.ambient = shifted(part.places.ambient);
        }
        if (part.places.camera.line != 0) {
            s.camera = part.scene.camera;
            places.camera = shifted(part.places.camera);
        }
        append(s.lights, part.scene.lights);
        for (const SourcePlace& p : part.places.lights) places.lights.push_back(shifted(p));
        shift_slots(places.spheres, ItemKind::sphere);
        shift_slots(places.planes, ItemKind::plane);
        shift_slots(places.cylinders, ItemKind::cylinder);
        shift_slots(places.cones, ItemKind::cone);
        for (BumpReference& b : part.bump_references) {
            b.line = line_at(offset, b.line);
            result_.bump_references.push_back(std::move(b));
        }
    }

    void check_complete(int last_line) const {
        const Scene& s = result_.scene;
        const char* missing = nullptr;
        if (ambient_line_ == 0)
            missing = "an ambient 'A' line";
        else if (camera_line_ == 0)
            missing = "a camera 'C' line";
        else if (s.lights.empty())
            missing = "at least one light 'L' line";
        // No object is fine: the image is the background, and a scene can be built from nothing.
        // A fragment is a piece of a scene: the scene it goes into has the required elements.
        if (missing && !fragment_) {
            throw SceneError(file_, last_line, 1, std::string("expected ") + missing + ", found end of file");
        }
        const ScenePlaces& p = result_.places;
        for (const auto& [places, name] : {std::pair{&p.spheres, "spheres"},
                                           {&p.planes, "planes"},
                                           {&p.cylinders, "cylinders"},
                                           {&p.cones, "cones"}}) {
            if (places->size() > kMaxObjectsOfAKind) {
                throw SceneError(
                    file_, (*places)[kMaxObjectsOfAKind].line, 1,
                    "expected at most " + std::to_string(kMaxObjectsOfAKind) + " " + name + ", found more");
            }
        }
    }

    const std::string& file_;
    const bool fragment_;
    ParsedScene result_;
    int ambient_line_ = 0;
    int camera_line_ = 0;
};

}  // namespace

ParsedScene assemble_scene(std::vector<PartResult>& parts, ParsedScene& objects, const std::string& file,
                           bool fragment) {
    return SceneAssembler(file, fragment).assemble(parts, objects);
}

}  // namespace rt::parsing

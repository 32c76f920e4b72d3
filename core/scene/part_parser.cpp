// Each line is tokenized, its identifier gives the element's kind, and the element's fields are
// read in the format's order into its place: the part's own (A, C, L) or the object's slot.
#include "scene/part_parser.h"

#include <climits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "base/fresh_memory.h"
#include "scene/field_reader.h"
#include "scene/line_tokenizer.h"
#include "scene/parameters.h"

namespace rt::parsing {

namespace {

// The format's ranges come from the parameter table (scene/parameters.h).
constexpr const Range& kSize = param::size.hard;
constexpr const Range& kAmbientRatio = param::ambient.hard;
constexpr const Range& kBrightness = param::light_brightness.hard;
constexpr const Range& kFov = param::fov.hard;

template <class T>
void make_slots(std::vector<T>& list, std::size_t n) {
    reserve_fresh(list, n);
    list.resize(n);
}

class PartParser {
public:
    PartParser(const std::string& file, PartResult& out) : file_(file), out_(out) {}

    void parse(std::string_view text) {
        try {
            for_each_line(text, [&](std::string_view line) {
                if (out_.lines < INT_MAX) ++out_.lines;
                parse_line(line, out_.lines);
            });
        } catch (SceneError& e) {
            out_.error = std::move(e);
        }
    }

private:
    void parse_line(std::string_view line, int number) {
        if (line.size() > kMaxLineLength) {
            throw SceneError(
                file_, number, static_cast<int>(kMaxLineLength) + 1,
                "line too long: expected at most 4096 characters, found " + std::to_string(line.size()));
        }
        const int end_column = tokenize(line, tokens_, file_, number);
        if (tokens_.empty()) return;
        const Identifier* id = find_identifier(tokens_[0].text);
        if (!id) {
            throw SceneError(
                file_, number, tokens_[0].column,
                "expected an element identifier (A, C, L, sp, pl, cy, co), found " + quoted(tokens_[0].text));
        }
        if (id->kind == ItemKind::ambient || id->kind == ItemKind::camera)
            out_.declarations.push_back({id, number, tokens_[0].column});
        FieldReader reader(file_, number, tokens_, end_column, id->name);
        parse_element(id->kind, reader);
        place_of(id->kind) = SourcePlace{number, tokens_[0].column};
    }

    // The slot of the next object of its kind, in `list` (the objects' or their places'). The
    // counts the slots were made from are those of the parse (count_elements), so a slot past
    // the part's own would mean they disagree: refused rather than written out of bounds.
    template <class T>
    T& slot(std::vector<T>& list, ItemKind kind) {
        const std::size_t k = std::size_t(kind), i = out_.first.of[k] + out_.filled.of[k];
        if (i >= list.size()) throw std::logic_error("parse_scene: more objects than counted");
        return list[i];
    }

    // The place of the element just parsed (its list already holds it).
    SourcePlace& place_of(ItemKind kind) {
        ScenePlaces& p = out_.parsed.places;
        if (kind == ItemKind::ambient) return p.ambient;
        if (kind == ItemKind::camera) return p.camera;
        if (kind == ItemKind::light) return p.lights.emplace_back();
        SourcePlace& place = slot(place_list(out_.objects->places, kind), kind);  // an object
        ++out_.filled.of[std::size_t(kind)];
        return place;
    }

    void parse_element(ItemKind kind, FieldReader& in) {
        Scene& s = out_.parsed.scene;
        Scene& objects = out_.objects->scene;
        auto& bumps = out_.parsed.bump_references;
        switch (kind) {
            case ItemKind::ambient: {
                s.ambient.ratio = in.number("ratio", kAmbientRatio);
                s.ambient.color = in.colour("colour");
                in.expect_end();
                break;
            }
            case ItemKind::camera: {
                s.camera.position = in.position("position");
                s.camera.direction = in.direction("direction");
                s.camera.fov_degrees = in.number("fov", kFov);
                in.expect_end();
                break;
            }
            case ItemKind::light: {
                Light light;
                light.position = in.position("position");
                light.brightness = in.number("brightness", kBrightness);
                light.color = in.colour("colour");
                in.expect_end();
                s.lights.push_back(light);
                break;
            }
            case ItemKind::sphere: {
                Sphere& sp = slot(objects.spheres, kind);
                sp.center = in.position("centre");
                sp.diameter = in.number("diameter", kSize);
                sp.color = in.colour("colour");
                sp.options = in.options(bumps);
                break;
            }
            case ItemKind::plane: {
                Plane& pl = slot(objects.planes, kind);
                pl.point = in.position("point");
                pl.normal = in.direction("normal");
                pl.color = in.colour("colour");
                pl.options = in.options(bumps);
                break;
            }
            case ItemKind::cylinder:
                read_body(in, slot(objects.cylinders, kind));
                break;
            case ItemKind::cone:
                read_body(in, slot(objects.cones, kind));
                break;
            case ItemKind::none:
                break;
        }
    }

    // Cylinders and cones share their fields.
    template <class Body>
    void read_body(FieldReader& in, Body& body) {
        body.center = in.position("centre");
        body.axis = in.direction("axis");
        body.diameter = in.number("diameter", kSize);
        body.height = in.number("height", kSize);
        body.color = in.colour("colour");
        body.options = in.options(out_.parsed.bump_references);
    }

    const std::string& file_;
    PartResult& out_;
    std::vector<Token> tokens_;  // reused for every line
};

}  // namespace

void make_slots(ParsedScene& p, const ElementCounts& n) {
    make_slots(p.scene.spheres, n[ItemKind::sphere]);
    make_slots(p.scene.planes, n[ItemKind::plane]);
    make_slots(p.scene.cylinders, n[ItemKind::cylinder]);
    make_slots(p.scene.cones, n[ItemKind::cone]);
    make_slots(p.places.spheres, n[ItemKind::sphere]);
    make_slots(p.places.planes, n[ItemKind::plane]);
    make_slots(p.places.cylinders, n[ItemKind::cylinder]);
    make_slots(p.places.cones, n[ItemKind::cone]);
}

void parse_part(std::string_view text, const std::string& file, PartResult& out) {
    PartParser(file, out).parse(text);
}

}  // namespace rt::parsing

#include "document/document.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <string_view>

#include "accel/traversal.h"
#include "document/scene_file.h"
#include "lighting/lighting.h"
#include "scene/parameters.h"
#include "scene/parser.h"
#include "scene/writer.h"

namespace rt {

namespace {

// The document's settings: the window's size and threads left at their defaults.
RenderSettings document_settings(RenderSettings s) {
    const RenderSettings defaults;
    s.width = defaults.width;
    s.height = defaults.height;
    s.threads = defaults.threads;
    return s;
}

// The scene exactly as a save reads it back, prepared for rendering. Throws SceneError.
std::shared_ptr<LitScene> canonicalize(Scene& scene, const std::string& path) {
    ParsedScene parsed = parse_scene(write_scene(scene), path);
    auto lit = std::make_shared<LitScene>(prepare_scene(parsed, path));
    scene = std::move(parsed.scene);
    return lit;
}

// Calls f(a's list, b's list) of the objects of `kind` (a sphere, plane, cylinder or cone).
template <class A, class B, class F>
void with_lists(A& a, B& b, ItemKind kind, F&& f) {
    switch (kind) {
        case ItemKind::sphere:
            return f(a.spheres, b.spheres);
        case ItemKind::plane:
            return f(a.planes, b.planes);
        case ItemKind::cylinder:
            return f(a.cylinders, b.cylinders);
        default:
            return f(a.cones, b.cones);
    }
}

// The ambient light, the camera, the lights and the objects `items` of `scene` (in their order),
// as a scene of its own.
Scene part_of(const Scene& scene, const std::vector<SceneItem>& items) {
    Scene part;
    part.ambient = scene.ambient;
    part.camera = scene.camera;
    part.lights = scene.lights;
    for (const SceneItem& item : items) {
        with_lists(part, scene, item.kind,
                   [&](auto& to, const auto& from) { to.push_back(from[item.index]); });
    }
    return part;
}

// Puts a part_of(scene, items) back.
void put_part(Scene& scene, const std::vector<SceneItem>& items, Scene part) {
    scene.ambient = part.ambient;
    scene.camera = part.camera;
    scene.lights = std::move(part.lights);
    std::size_t taken[8] = {};  // of each kind in `part`, by ItemKind
    for (const SceneItem& item : items) {
        with_lists(scene, part, item.kind,
                   [&](auto& to, auto& from) { to[item.index] = std::move(from[taken[int(item.kind)]++]); });
    }
}

// The objects `changed` of `next` (changed_objects) and its lights, ambient and camera as a save
// reads them back: written and parsed alone, the other objects being as the parser left them.
// Throws SceneError.
void canonicalize_changed(Scene& next, const std::vector<SceneItem>& changed, const std::string& path) {
    put_part(next, changed, parse_scene(write_scene(part_of(next, changed)), path).scene);
}

// No undo or redo step shares the current lit scene: it is about to change in place. They
// prepare theirs again when restored.
void detach_current_lit(SceneDocument& doc) {
    for (auto* steps : {&doc.undo, &doc.redo}) {
        for (SceneDocument::Step& step : *steps)
            if (step.lit == doc.lit) step.lit = nullptr;
    }
}

bool can_update_in_place(const SceneDocument& doc, const Scene& target,
                         const std::vector<SceneItem>& changed) {
    return doc.pause_readers && doc.lit && can_update_lit_scene(*doc.lit, doc.state.scene, target, changed);
}

// Brings the current lit scene from `from` (the scene it was prepared for) to `target` in place
// (the objects `changed` differ); the caller checked can_update_in_place.
void update_in_place(SceneDocument& doc, const Scene& from, const Scene& target,
                     const std::vector<SceneItem>& changed) {
    doc.pause_readers();
    detach_current_lit(doc);
    update_lit_scene(*doc.lit, from, target, changed);
}

SceneDocument::Step current_step(const SceneDocument& doc) {
    return {doc.state, doc.lit, doc.revision, doc.scene_revision};
}

// Makes `step` the current state. A step whose lit scene was changed in place since gets the
// current one brought to its scene, in place where it can, else prepared anew. Throws
// SceneError (a bump map that no longer loads), with nothing changed.
void restore(SceneDocument& doc, SceneDocument::Step& step) {
    if (!step.lit) {
        const std::optional<std::vector<SceneItem>> changed =
            changed_objects(doc.state.scene, step.state.scene, kInPlaceObjects);
        if (changed && can_update_in_place(doc, step.state.scene, *changed)) {
            update_in_place(doc, doc.state.scene, step.state.scene, *changed);
            step.lit = doc.lit;
        } else {
            step.lit = std::make_shared<LitScene>(prepare_scene({step.state.scene, {}, {}}, doc.path));
        }
    }
    doc.state = std::move(step.state);
    doc.lit = std::move(step.lit);
    doc.revision = step.revision;
    doc.scene_revision = step.scene_revision;
}

void push_undo(SceneDocument& doc) {
    doc.undo.push_back(current_step(doc));
    doc.redo.clear();
}

Vec3 rounded_position(const Vec3& p) {
    const double m = param::coordinate.hard.high;
    const Vec3 c = glm::clamp(p, Vec3(-m), Vec3(m));
    return {round_to_digits(param::coordinate, c.x), round_to_digits(param::coordinate, c.y),
            round_to_digits(param::coordinate, c.z)};
}

// The size a new item of `kind` keeps from the surface it is put on (its bounding radius; a
// plane and a light a unit).
double clearance(ItemKind kind) {
    switch (kind) {
        case ItemKind::sphere:
            return 1.0;
        case ItemKind::cylinder:
        case ItemKind::cone:
            return std::sqrt(0.5 * 0.5 + 1.0 * 1.0);
        default:
            return 1.0;
    }
}

// Where a new item goes (see add_item).
Vec3 placement(ItemKind kind, const Camera& view, const LitScene& lit) {
    const Ray ray{view.position, view.direction};
    Hit hit;
    if (!closest_hit(lit.accel, ray, 0.0, kInfinity, hit)) return view.position + view.direction * 8.0;
    // A light goes back along the ray toward the camera: nothing lies between the camera and the
    // first hit, so it is never inside an object or on a surface (unless the camera itself is).
    if (kind == ItemKind::light)
        return view.position +
               view.direction * (hit.t > 2.0 * clearance(kind) ? hit.t - clearance(kind) : hit.t / 2.0);
    const SurfaceHit surface = make_surface_hit(lit.accel, ray, hit);
    return surface.point + surface.normal * clearance(kind);
}

template <class T>
SceneItem append(std::vector<T>& list, T value, ItemKind kind) {
    list.push_back(std::move(value));
    return {kind, list.size() - 1};
}

template <class T>
void erase_at(std::vector<T>& list, std::size_t i) {
    list.erase(list.begin() + std::ptrdiff_t(i));
}

std::vector<std::string_view> split_lines(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        lines.push_back(text.substr(pos, end - pos));
        pos = end + 1;
    }
    return lines;
}

// The identifier a line starts with ("" for blank and comment lines).
std::string_view identifier_of(std::string_view line) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos || line[start] == '#') return {};
    const std::size_t end = line.find_first_of(" \t\r#", start);
    return line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
}

constexpr std::string_view kIds[] = {"A", "C", "L", "sp", "pl", "cy", "co"};

// The writer's lines of a scene, grouped by identifier (write_scene emits them in kIds order).
std::vector<std::vector<std::string_view>> lines_by_id(std::string_view written) {
    std::vector<std::vector<std::string_view>> out(std::size(kIds));
    for (std::string_view line : split_lines(written)) {
        const std::string_view id = identifier_of(line);
        for (std::size_t k = 0; k < std::size(kIds); ++k) {
            if (id == kIds[k]) out[k].push_back(line);
        }
    }
    return out;
}

// The file's own text with only what changed rewritten: an element line whose element is the
// same keeps its spacing and comment, a changed one becomes the writer's line, a deleted one goes
// and new ones are appended; comments and blank lines stay. Falls back to the writer's text when
// the result would not read back to `scene` (e.g. the old text does not parse).
std::string write_keeping_layout(const std::string& old_text, const Scene& scene, const std::string& name) {
    const std::string written = write_scene(scene);
    try {
        const std::string old_written = write_scene(parse_scene(old_text, name).scene);
        const auto old_lines = lines_by_id(old_written), new_lines = lines_by_id(written);
        std::vector<std::size_t> seen(std::size(kIds), 0);
        std::string out;
        for (std::string_view line : split_lines(old_text)) {
            const std::string_view id = identifier_of(line);
            const auto k = std::size_t(std::find(std::begin(kIds), std::end(kIds), id) - std::begin(kIds));
            if (k == std::size(kIds)) {
                out.append(line).append("\n");
                continue;
            }
            const std::size_t i = seen[k]++;
            if (i >= new_lines[k].size()) continue;  // deleted
            const bool same = i < old_lines[k].size() && old_lines[k][i] == new_lines[k][i];
            out.append(same ? line : new_lines[k][i]).append("\n");
        }
        for (std::size_t k = 0; k < std::size(kIds); ++k) {
            for (std::size_t i = seen[k]; i < new_lines[k].size(); ++i)
                out.append(new_lines[k][i]).append("\n");
        }
        if (parse_scene(out, name).scene == scene) return out;
    } catch (const SceneError&) {
    }
    return written;
}

}  // namespace

SceneDocument open_document(const std::string& path, const RenderSettings& settings) {
    SceneDocument doc;
    doc.path = path;
    std::string text;
    try {
        text = read_text_file(path);
    } catch (const std::exception&) {
        parse_scene_file(path);  // throws the parser's own "cannot open file: <reason>"
        throw SceneError(path, 0, 0, "cannot open file");
    }
    const ParsedScene parsed = parse_scene(text, path);
    doc.lit = std::make_shared<LitScene>(prepare_scene(parsed, path));
    doc.state = {parsed.scene, document_settings(settings)};
    doc.file_text = std::move(text);
    doc.file_camera = parsed.scene.camera;
    return doc;
}

bool is_dirty(const SceneDocument& doc) {
    return doc.scene_revision != doc.saved_revision;
}

std::string apply_edit(SceneDocument& doc, EditState next, const std::string& key) {
    next.settings = document_settings(next.settings);
    const bool same_scene = next.scene == doc.state.scene;
    if (same_scene && next.settings == doc.state.settings) return {};
    std::shared_ptr<LitScene> lit = doc.lit;
    // The objects to update in place, once the undo step is kept.
    std::optional<std::vector<SceneItem>> in_place;
    if (!same_scene) {
        try {
            std::optional<std::vector<SceneItem>> changed =
                changed_objects(doc.state.scene, next.scene, kInPlaceObjects);
            if (changed) {
                canonicalize_changed(next.scene, *changed, doc.path);
                if (can_update_in_place(doc, next.scene, *changed))
                    in_place = std::move(changed);
                else
                    lit = std::make_shared<LitScene>(prepare_scene({next.scene, {}, {}}, doc.path));
            } else {
                lit = canonicalize(next.scene, doc.path);
            }
        } catch (const SceneError& e) {
            return e.message();
        } catch (const std::exception& e) {
            return e.what();
        }
    }
    const bool coalesce = !key.empty() && key == doc.open_key && !doc.undo.empty();
    if (coalesce) {
        doc.redo.clear();
        // A drag that ends where it started is no edit at all.
        SceneDocument::Step& before = doc.undo.back();
        if (before.state.scene == next.scene && before.state.settings == next.settings) {
            try {
                restore(doc, before);
            } catch (const SceneError& e) {
                return e.message();
            }
            doc.undo.pop_back();
            doc.open_key.clear();
            return {};
        }
    } else {
        // The current state moves into the step (it is replaced below): a copy of a million
        // objects costs a tenth of a second.
        doc.undo.push_back({std::move(doc.state), doc.lit, doc.revision, doc.scene_revision});
        doc.redo.clear();
    }
    if (in_place)
        update_in_place(doc, coalesce ? doc.state.scene : doc.undo.back().state.scene, next.scene, *in_place);
    doc.state = std::move(next);
    doc.lit = std::move(lit);
    doc.revision = doc.next_revision++;
    if (!same_scene) doc.scene_revision = doc.revision;
    doc.open_key = key;
    return {};
}

std::string apply_small_edit(SceneDocument& doc, const SmallEdit& edit, const std::string& key) {
    const bool coalesce = !key.empty() && key == doc.open_key && !doc.undo.empty();
    std::vector<SceneItem> objects;
    const ItemKind kind = edit.object.kind;
    if (kind == ItemKind::sphere || kind == ItemKind::plane || kind == ItemKind::cylinder ||
        kind == ItemKind::cone)
        objects.push_back(edit.object);
    auto as_whole_edit = [&] {
        EditState next = doc.state;
        edit.apply(next);
        return apply_edit(doc, std::move(next), key);
    };
    if (!coalesce || !doc.pause_readers || !doc.lit) return as_whole_edit();

    // In place: the first edit of the key kept the state before it in an undo step.
    const RenderSettings old_settings = doc.state.settings;
    Scene old_part = part_of(doc.state.scene, objects);
    edit.apply(doc.state);
    doc.state.settings = document_settings(doc.state.settings);
    Scene part = part_of(doc.state.scene, objects);
    const bool same_scene = part == old_part;
    if (same_scene && doc.state.settings == old_settings) return {};
    auto take_back = [&] {
        put_part(doc.state.scene, objects, std::move(old_part));
        doc.state.settings = old_settings;
    };
    if (!same_scene) {
        try {
            part = parse_scene(write_scene(part), doc.path).scene;
        } catch (const SceneError& e) {
            take_back();
            return e.message();
        } catch (const std::exception& e) {
            take_back();
            return e.what();
        }
        put_part(doc.state.scene, objects, std::move(part));
        if (!can_update_lit_scene(*doc.lit, doc.state.scene, doc.state.scene, objects)) {
            take_back();
            return as_whole_edit();
        }
        // The bump map an object's look keeps must not change in place.
        if (!objects.empty()) {
            bool same_bump = true;
            with_lists(
                old_part, doc.state.scene, objects[0].kind, [&](const auto& old_list, const auto& list) {
                    same_bump = old_list[0].options.bump_path == list[objects[0].index].options.bump_path;
                });
            if (!same_bump) {
                take_back();
                return as_whole_edit();
            }
        }
        doc.pause_readers();
        detach_current_lit(doc);
        update_lit_scene(*doc.lit, doc.state.scene, doc.state.scene, objects);
        // update_lit_scene saw no old values: the scale of the scene is measured again.
        doc.lit->coordinate_scale = coordinate_scale(doc.state.scene);
    }
    doc.redo.clear();
    // A drag that ends where it started is no edit at all: the state is the step's again.
    const SceneDocument::Step& before = doc.undo.back();
    if (before.state.settings == doc.state.settings &&
        part_of(before.state.scene, objects) == part_of(doc.state.scene, objects)) {
        doc.revision = before.revision;
        doc.scene_revision = before.scene_revision;
        doc.undo.pop_back();
        doc.open_key.clear();
        return {};
    }
    doc.revision = doc.next_revision++;
    if (!same_scene) doc.scene_revision = doc.revision;
    return {};
}

void end_edit(SceneDocument& doc) {
    doc.open_key.clear();
}

namespace {

// Moves the newest step of `from` to the current state and the current state onto `to`; false,
// with nothing changed, when the step's scene no longer prepares (a bump map gone since).
bool step_back_or_forth(SceneDocument& doc, std::vector<SceneDocument::Step>& from,
                        std::vector<SceneDocument::Step>& to) {
    end_edit(doc);
    if (from.empty()) return false;
    to.push_back(current_step(doc));  // first: a change in place of the current lit detaches it
    try {
        restore(doc, from.back());
    } catch (const std::exception&) {
        to.pop_back();
        return false;
    }
    from.pop_back();
    return true;
}

}  // namespace

bool undo(SceneDocument& doc) {
    return step_back_or_forth(doc, doc.undo, doc.redo);
}

bool redo(SceneDocument& doc) {
    return step_back_or_forth(doc, doc.redo, doc.undo);
}

std::string document_text(const SceneDocument& doc) {
    return write_keeping_layout(doc.file_text, doc.state.scene, doc.path);
}

void save_document(SceneDocument& doc, const std::string& path) {
    std::string text = write_keeping_layout(doc.file_text, doc.state.scene, path);
    save_text_atomic(path, text);
    doc.path = path;
    doc.file_text = std::move(text);
    doc.file_camera = doc.state.scene.camera;
    doc.saved_revision = doc.scene_revision;
    end_edit(doc);
}

ReloadResult reload_document(SceneDocument& doc) {
    std::string text;
    try {
        text = read_text_file(doc.path);
    } catch (const std::exception& e) {
        return {false, false, e.what()};
    }
    return reload_document_text(doc, text);
}

ReloadResult reload_document_text(SceneDocument& doc, const std::string& text) {
    if (text == doc.file_text) return {};
    ParsedScene parsed;
    std::shared_ptr<LitScene> lit;
    try {
        parsed = parse_scene(text, doc.path);
        lit = std::make_shared<LitScene>(prepare_scene(parsed, doc.path));
    } catch (const std::exception& e) {
        return {false, false, e.what()};
    }
    ReloadResult result;
    result.camera_changed = parsed.scene.camera != doc.file_camera;
    doc.file_text = text;
    doc.file_camera = parsed.scene.camera;
    end_edit(doc);
    if (parsed.scene != doc.state.scene) {
        push_undo(doc);
        doc.state.scene = std::move(parsed.scene);
        doc.lit = std::move(lit);
        doc.revision = doc.scene_revision = doc.next_revision++;
        result.changed = true;
    }
    doc.saved_revision = doc.scene_revision;
    return result;
}

RenderSettings render_settings(const SceneDocument& doc, const RenderSettings& window) {
    RenderSettings s = doc.state.settings;
    s.width = window.width;
    s.height = window.height;
    s.threads = window.threads;
    return s;
}

std::string apply_assignments(SceneDocument& doc, RenderSettings& window,
                              const std::vector<std::string>& sets) {
    EditState next = doc.state;
    RenderSettings settings = render_settings(doc, window);
    for (const std::string& set : sets) {
        if (std::string error = set_parameter(settings, next.scene, set); !error.empty()) return error;
    }
    next.settings = settings;
    if (std::string error = apply_edit(doc, next); !error.empty()) return error;
    end_edit(doc);
    window = settings;
    return {};
}

SceneItem add_item(EditState& state, ItemKind kind, const Camera& view, const LitScene& lit) {
    Scene& s = state.scene;
    const Vec3 at = rounded_position(placement(kind, view, lit));
    const Color8 grey{200, 200, 200};
    switch (kind) {
        case ItemKind::light:
            return append(s.lights, Light{at, 0.5, {255, 255, 255}}, kind);
        case ItemKind::sphere:
            return append(s.spheres, Sphere{at, 2.0, grey, {}}, kind);
        case ItemKind::plane:  // facing the view
            return append(s.planes, Plane{at, -view.direction, grey, {}}, kind);
        case ItemKind::cylinder:
            return append(s.cylinders, Cylinder{at, Vec3(0, 1, 0), 1.0, 2.0, grey, {}}, kind);
        case ItemKind::cone:
            return append(s.cones, Cone{at, Vec3(0, 1, 0), 1.0, 2.0, grey, {}}, kind);
        default:
            return {};
    }
}

std::string remove_item(EditState& state, SceneItem item) {
    Scene& s = state.scene;
    if (!item_exists(s, item)) return "nothing to delete";
    if (item.kind == ItemKind::light) {
        if (s.lights.size() <= 1) return "a scene needs at least one light";
        erase_at(s.lights, item.index);
        return {};
    }
    if (item.kind == ItemKind::ambient || item.kind == ItemKind::camera)
        return "the ambient light and the camera cannot be deleted";
    switch (item.kind) {
        case ItemKind::sphere:
            erase_at(s.spheres, item.index);
            break;
        case ItemKind::plane:
            erase_at(s.planes, item.index);
            break;
        case ItemKind::cylinder:
            erase_at(s.cylinders, item.index);
            break;
        default:
            erase_at(s.cones, item.index);
            break;
    }
    return {};
}

bool item_exists(const Scene& s, SceneItem item) {
    switch (item.kind) {
        case ItemKind::none:
            return false;
        case ItemKind::ambient:
        case ItemKind::camera:
            return true;
        case ItemKind::light:
            return item.index < s.lights.size();
        case ItemKind::sphere:
            return item.index < s.spheres.size();
        case ItemKind::plane:
            return item.index < s.planes.size();
        case ItemKind::cylinder:
            return item.index < s.cylinders.size();
        case ItemKind::cone:
            return item.index < s.cones.size();
    }
    return false;
}

std::string item_label(SceneItem item) {
    static const char* const kNames[] = {"none",   "ambient", "camera",   "light",
                                         "sphere", "plane",   "cylinder", "cone"};
    const std::string name = kNames[int(item.kind)];
    if (item.kind == ItemKind::none || item.kind == ItemKind::ambient || item.kind == ItemKind::camera)
        return name;
    return name + " " + std::to_string(item.index);
}

std::string item_key(SceneItem item) {
    std::string key = item_label(item);
    std::replace(key.begin(), key.end(), ' ', '.');
    return key;
}

SceneItem parse_item(const std::string& text) {
    static constexpr std::pair<const char*, ItemKind> kKinds[] = {
        {"ambient", ItemKind::ambient}, {"camera", ItemKind::camera}, {"light", ItemKind::light},
        {"sphere", ItemKind::sphere},   {"plane", ItemKind::plane},   {"cylinder", ItemKind::cylinder},
        {"cone", ItemKind::cone}};
    const std::size_t colon = text.find(':');
    const std::string name = text.substr(0, colon);
    for (const auto& [word, kind] : kKinds) {
        if (name != word) continue;
        const bool single = kind == ItemKind::ambient || kind == ItemKind::camera;
        if (single) return colon == std::string::npos ? SceneItem{kind, 0} : SceneItem{};
        if (colon == std::string::npos) return {};
        const std::string digits = text.substr(colon + 1);
        std::size_t index = 0;
        const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
        if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size()) return {};
        return {kind, index};
    }
    return {};
}

bool update_mask(MaskCache& cache, const std::shared_ptr<const LitScene>& lit, std::uint64_t scene_revision,
                 SceneItem item, const Camera& camera, int width, int height) {
    if (cache.item == item && cache.lit == lit && cache.scene_revision == scene_revision &&
        cache.camera == camera && cache.width == width && cache.height == height)
        return false;
    cache.item = item;
    cache.lit = lit;
    cache.scene_revision = scene_revision;
    cache.camera = camera;
    cache.width = width;
    cache.height = height;
    cache.mask = selection_mask(*lit, camera, width, height, item);
    return true;
}

}  // namespace rt

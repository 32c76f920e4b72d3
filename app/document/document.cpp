#include "document/document.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "document/scene_file.h"
#include "geometry/bounds.h"
#include "scene/layout_writer.h"
#include "scene/parser.h"
#include "scene/scene_visit.h"
#include "scene/writer.h"

namespace rt {

namespace {

// What an unloaded document shows: nothing, lit as a new scene would be.
const char* const kEmptySceneText =
    "A 0.2 255,255,255\n"
    "C 0,0,-10 0,0,1 70\n"
    "L -10,10,-10 0.7 255,255,255\n";

// The document's settings: the window's size and threads left at their defaults.
RenderSettings document_settings(RenderSettings s) {
    const RenderSettings defaults;
    s.width = defaults.width;
    s.height = defaults.height;
    s.threads = defaults.threads;
    return s;
}

Direction opposite(Direction d) {
    return d == Direction::forward ? Direction::backward : Direction::forward;
}

// prepare_scene of the scene, which is lent to it (not copied: a million objects are 100 MB).
std::shared_ptr<PreparedScene> prepare(Scene& scene, const std::string& path) {
    ParsedScene parsed;
    parsed.scene = std::move(scene);
    try {
        auto lit = std::make_shared<PreparedScene>(prepare_scene(parsed, path));
        scene = std::move(parsed.scene);
        return lit;
    } catch (...) {
        scene = std::move(parsed.scene);
        throw;
    }
}

void drop_no_ops(SceneChange& change) {
    std::erase_if(change.hunks, [](const Hunk& h) {
        return std::visit([](const auto& r) { return r.before == r.after; }, h.run);
    });
}

// The change's elements as a save reads them back: the ambient light, the camera and the lights
// the change leaves, and the objects it puts in, written and parsed as a scene of their own.
// Throws SceneError.
void canonicalize(SceneChange& change, const Scene& scene, const std::string& path) {
    Scene part;
    part.ambient = scene.ambient;
    part.camera = scene.camera;
    part.lights = scene.lights;
    SceneChange others;
    for (const Hunk& h : change.hunks) {
        if (is_object(h.kind())) {
            std::visit(
                [&](const auto& r) {
                    using T = typename std::decay_t<decltype(r.after)>::value_type;
                    if constexpr (kIsList<T>)
                        elements<T>(part).insert(elements<T>(part).end(), r.after.begin(), r.after.end());
                },
                h.run);
        } else {
            others.hunks.push_back(h);
        }
    }
    apply_change(part, others, Direction::forward);
    Scene canon = parse_scene(write_scene(part), path).scene;

    SceneChange out;
    if (!(canon.ambient == scene.ambient))
        out.hunks.push_back(make_hunk<Ambient>(0, {scene.ambient}, {canon.ambient}));
    if (!(canon.camera == scene.camera))
        out.hunks.push_back(make_hunk<Camera>(0, {scene.camera}, {canon.camera}));
    diff_lists(scene.lights, canon.lights, out.hunks);
    std::size_t taken[8] = {};  // of each kind's canonical objects, by ItemKind
    for (Hunk& h : change.hunks) {
        if (!is_object(h.kind())) continue;
        std::visit(
            [&](auto& r) {
                using T = typename std::decay_t<decltype(r.after)>::value_type;
                if constexpr (kIsList<T>) {
                    for (T& e : r.after) e = elements<T>(canon)[taken[int(h.kind())]++];
                }
            },
            h.run);
        out.hunks.push_back(std::move(h));
    }
    change = std::move(out);
}

// The largest coordinate of the objects `items` and the camera (geometry/bounds.h).
double part_scale(const Scene& scene, const std::vector<SceneItem>& items) {
    Scene part;
    part.camera = scene.camera;
    for (const SceneItem& item : items) {
        with_type(item.kind, [&](auto t) {
            using T = decltype(t);
            if constexpr (kIsList<T>) elements<T>(part).push_back(elements<T>(scene)[item.index]);
        });
    }
    return coordinate_scale(part);
}

// Makes the change (or takes it back) in the document's scene and brings the prepared scene along: in
// place when it replaces a few objects and readers can be paused, else `prepared` (the scene
// after it, made by the caller) or a scene prepared anew. On an error (a bump map that does not
// load) nothing is changed and the message is returned.
std::string apply_to_document(SceneDocument& doc, const SceneChange& change, Direction d,
                              std::shared_ptr<PreparedScene> prepared = nullptr) {
    Scene& scene = doc.state.scene;
    const bool moves = std::any_of(change.hunks.begin(), change.hunks.end(),
                                   [](const Hunk& h) { return h.before_size() != h.after_size(); });
    if (moves) ++doc.layout_revision;  // elements added or deleted: the file's places no longer fit
    const std::optional<std::vector<SceneItem>> items = objects_changed_in_place(change);
    if (!prepared && doc.pause_readers && doc.lit && items && items->size() <= kInPlaceObjects &&
        !changes_bump_paths(change)) {
        const double old_part = part_scale(scene, *items);
        apply_change(scene, change, d);
        if (can_update_prepared_scene(*doc.lit, scene, scene, *items)) {
            const double old_scale = doc.lit->coordinate_scale, new_part = part_scale(scene, *items);
            doc.pause_readers();
            update_prepared_scene(*doc.lit, scene, scene, *items);
            // update_prepared_scene saw no old values: only a part that held the largest coordinate and
            // shrank calls for measuring the whole scene again.
            doc.lit->coordinate_scale = old_part >= old_scale && new_part < old_part
                                            ? coordinate_scale(scene)
                                            : std::max(old_scale, new_part);
            return {};
        }
    } else {
        apply_change(scene, change, d);
    }
    if (prepared) {
        doc.lit = std::move(prepared);
        return {};
    }
    try {
        doc.lit = prepare(scene, doc.path);
    } catch (const std::exception& e) {
        apply_change(scene, change, opposite(d));
        const auto* scene_error = dynamic_cast<const SceneError*>(&e);
        return scene_error ? scene_error->message() : e.what();
    }
    return {};
}

std::size_t step_bytes(const EditStep& s) {
    std::size_t bytes = sizeof(EditStep) + change_bytes(s.change);
    for (const Conflict& c : s.conflicts) bytes += sizeof(Conflict) + change_bytes({{c.theirs}});
    return bytes;
}

// Drops the oldest steps while the history holds more than its cap.
void enforce_cap(SceneDocument& doc) {
    auto total = [&] {
        std::size_t sum = 0;
        for (const auto* steps : {&doc.undo, &doc.redo})
            for (const EditStep& s : *steps) sum += s.bytes;
        return sum;
    };
    doc.history_bytes = total();
    while (doc.history_bytes > doc.history_cap && !(doc.undo.empty() && doc.redo.empty())) {
        std::deque<EditStep>& from = doc.undo.empty() ? doc.redo : doc.undo;
        doc.history_bytes -= from.front().bytes;
        from.pop_front();
        ++doc.dropped_steps;
    }
}

// Conflicts follow their elements through a change; one whose element the change deleted goes.
void remap_conflicts(SceneDocument& doc, const SceneChange& change, Direction d) {
    std::vector<Conflict> kept;
    for (Conflict& c : doc.conflicts) {
        const bool place = c.kind == Conflict::Kind::deleted_here;
        if (const auto item = remap_item(c.item, change, d, place)) {
            c.item = *item;
            c.theirs.index = item->index;
            kept.push_back(std::move(c));
        }
    }
    doc.conflicts = std::move(kept);
}

// Adds a later change of a coalescing edit to its step: a hunk that replaces what one of the
// step's hunks put in (the same elements, as many) takes that hunk's place, so a drag stays one
// element. The search stops at a hunk of the kind that adds or deletes (indices move there).
void absorb(SceneChange& into, SceneChange more) {
    for (Hunk& h : more.hunks) {
        Hunk* same = nullptr;
        if (h.before_size() == h.after_size()) {
            for (auto g = into.hunks.rbegin(); g != into.hunks.rend() && !same; ++g) {
                if (g->kind() != h.kind()) continue;
                if (g->before_size() != g->after_size()) break;
                if (g->index == h.index && g->after_size() == h.after_size()) {
                    same = &*g;
                } else if (g->index < h.index + h.after_size() && h.index < g->index + g->after_size()) {
                    break;  // overlapping runs: kept in order
                }
            }
        }
        if (!same) {
            into.hunks.push_back(std::move(h));
            continue;
        }
        std::visit(
            [&](auto& r) {
                using R = std::decay_t<decltype(r)>;
                r.after = std::move(std::get<R>(h.run).after);
            },
            same->run);
    }
    drop_no_ops(into);
}

enum class StepKind { edit, merge, resolution };

struct CommitOptions {
    StepKind kind = StepKind::edit;
    bool canonical = false;                   // the elements came from the parser: no writer round
    std::shared_ptr<PreparedScene> prepared;  // the prepared scene after the change, when the caller has it
    std::optional<Conflict> resolved;         // StepKind::resolution
    std::vector<Conflict> conflicts_before;   // StepKind::merge
};

// Adds `change`, made, to the open undo step (a drag's frames are one step). False when the step
// then changes nothing: it is dropped.
bool absorb_into_open_step(SceneDocument& doc, SceneChange change, const RenderSettings& settings,
                           bool scene_changed) {
    EditStep& s = doc.undo.back();
    absorb(s.change, std::move(change));
    s.settings_after = settings;
    // A drag that ends where it started is no edit at all.
    if (s.change.empty() && s.settings_before == s.settings_after) {
        doc.revision = s.revision_before;
        doc.scene_revision = s.scene_revision_before;
        doc.undo.pop_back();
        doc.open_key.clear();
        return false;
    }
    doc.revision = doc.next_revision++;
    if (scene_changed) doc.scene_revision = doc.revision;
    s.revision_after = doc.revision;
    s.scene_revision_after = doc.scene_revision;
    s.bytes = step_bytes(s);
    return true;
}

// Records `change`, made, as a new undo step.
void push_step(SceneDocument& doc, SceneChange change, const RenderSettings& settings_before,
               const RenderSettings& settings, bool scene_changed, CommitOptions& o) {
    EditStep s;
    s.change = std::move(change);
    s.settings_before = settings_before;
    s.settings_after = settings;
    s.revision_before = doc.revision;
    s.scene_revision_before = doc.scene_revision;
    doc.revision = doc.next_revision++;
    if (scene_changed) doc.scene_revision = doc.revision;
    s.revision_after = doc.revision;
    s.scene_revision_after = doc.scene_revision;
    s.merge = o.kind == StepKind::merge;
    s.resolved = std::move(o.resolved);
    if (s.merge) s.conflicts = std::move(o.conflicts_before);
    s.bytes = step_bytes(s);
    doc.undo.push_back(std::move(s));
}

// Writes the change's elements as a save would and parses them back (canonicalize); the error,
// if they do not parse.
std::string make_canonical(SceneChange& change, const SceneDocument& doc) {
    try {
        canonicalize(change, doc.state.scene, doc.path);
    } catch (const SceneError& e) {
        return e.message();
    } catch (const std::exception& e) {
        return e.what();
    }
    drop_no_ops(change);
    return {};
}

// Makes `change` and `settings` the current state as one undo step (or part of the open one).
std::string commit(SceneDocument& doc, SceneChange change, RenderSettings settings, const std::string& key,
                   CommitOptions o = {}) {
    settings = document_settings(settings);
    drop_no_ops(change);
    if (change.empty() && settings == doc.state.settings && o.kind == StepKind::edit) return {};
    if (!change.empty() && !o.canonical) {
        if (std::string error = make_canonical(change, doc); !error.empty()) return error;
        if (change.empty() && settings == doc.state.settings && o.kind == StepKind::edit) return {};
    }
    if (!change.empty()) {
        if (std::string error = apply_to_document(doc, change, Direction::forward, std::move(o.prepared));
            !error.empty())
            return error;
    }
    const bool scene_changed = !change.empty();
    const RenderSettings settings_before = doc.state.settings;
    if (!scene_changed && settings == settings_before) return {};  // a merge that changes nothing
    doc.state.settings = settings;
    remap_conflicts(doc, change, Direction::forward);
    doc.redo.clear();

    const bool coalesce = o.kind == StepKind::edit && !key.empty() && key == doc.open_key &&
                          !doc.undo.empty() && doc.undo.back().merge == false && !doc.undo.back().resolved;
    if (!coalesce) {
        push_step(doc, std::move(change), settings_before, settings, scene_changed, o);
    } else if (!absorb_into_open_step(doc, std::move(change), settings, scene_changed)) {
        enforce_cap(doc);
        return {};
    }
    doc.open_key = key;
    enforce_cap(doc);
    return {};
}

// The selection after a step was made (forward) or taken back: it follows its element, and an
// element the step brings back becomes the selection.
void follow(SceneItem* selection, const SceneChange& change, Direction d) {
    if (!selection) return;
    if (selection->kind != ItemKind::none)
        *selection = remap_item(*selection, change, d).value_or(SceneItem{});
    const std::vector<SceneItem> back = inserted_items(change, d);
    if (!back.empty()) *selection = back.back();
}

// Moves the newest step of `from` to `to`, made (forward) or taken back (backward).
bool step_back_or_forth(SceneDocument& doc, std::deque<EditStep>& from, std::deque<EditStep>& to, Direction d,
                        SceneItem* selection) {
    end_edit(doc);
    if (from.empty()) return false;
    EditStep& s = from.back();
    if (!s.change.empty() && !apply_to_document(doc, s.change, d).empty()) return false;
    const bool forward = d == Direction::forward;
    doc.state.settings = forward ? s.settings_after : s.settings_before;
    doc.revision = forward ? s.revision_after : s.revision_before;
    doc.scene_revision = forward ? s.scene_revision_after : s.scene_revision_before;
    if (s.merge) {
        // s.conflicts holds the other side's list: those before (when made) or after (taken back).
        std::swap(doc.conflicts, s.conflicts);
    } else {
        if (s.resolved && forward) std::erase(doc.conflicts, *s.resolved);
        remap_conflicts(doc, s.change, d);
        if (s.resolved && !forward) doc.conflicts.push_back(*s.resolved);
    }
    follow(selection, s.change, d);
    to.push_back(std::move(s));
    from.pop_back();
    return true;
}

}  // namespace

namespace {

// The scene of a file's text that did not parse because it is blank: "is empty" from the parser's
// file reader, which says what the file is.
[[noreturn]] void throw_file_problem(const std::string& path) {
    parse_scene_file(path);  // throws "does not exist", "is a directory", "is empty", ...
    throw SceneError(path, 0, 0, "cannot open file");
}

}  // namespace

SceneDocument open_document(const std::string& path, const RenderSettings& settings) {
    SceneDocument doc;
    doc.path = path;
    std::string text;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw_file_problem(path);
    try {
        text = read_text_file(path);
    } catch (const std::exception&) {
        throw_file_problem(path);
    }
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw_file_problem(path);
    ParsedScene parsed = parse_scene(text, path);
    doc.lit = std::make_shared<PreparedScene>(prepare_scene(parsed, path));
    doc.file_camera = parsed.scene.camera;
    doc.state = {std::move(parsed.scene), document_settings(settings)};
    doc.file_text = std::move(text);
    doc.file_places = std::make_shared<const ScenePlaces>(std::move(parsed.places));
    return doc;
}

SceneDocument unloaded_document(const std::string& path, const RenderSettings& settings) {
    SceneDocument doc;
    doc.path = path;
    const ParsedScene parsed = parse_scene(kEmptySceneText, path);
    doc.lit = std::make_shared<PreparedScene>(prepare_scene(parsed, path));
    doc.state = {parsed.scene, document_settings(settings)};
    doc.file_camera = parsed.scene.camera;
    doc.loaded = false;
    return doc;
}

bool is_dirty(const SceneDocument& doc) {
    return doc.scene_revision != doc.saved_revision;
}

std::string apply_change(SceneDocument& doc, SceneChange change, const std::string& key) {
    return commit(doc, std::move(change), doc.state.settings, key);
}

std::string apply_edit(SceneDocument& doc, EditState next, const std::string& key) {
    return commit(doc, diff_scenes(doc.state.scene, next.scene), next.settings, key);
}

std::string apply_small_edit(SceneDocument& doc, const SmallEdit& edit, const std::string& key) {
    Scene& s = doc.state.scene;
    const SceneItem object =
        is_object(edit.object.kind) && item_exists(s, edit.object) ? edit.object : SceneItem{};
    // What the edit may touch, kept to compare and to put back before the change is made.
    const Ambient ambient = s.ambient;
    const Camera camera = s.camera;
    std::vector<Light> lights = s.lights;
    const RenderSettings settings = doc.state.settings;
    SceneChange change;
    std::function<void()> put_back_object = [] {};
    with_type(object.kind, [&](auto t) {
        using T = decltype(t);
        if constexpr (kIsList<T>) {
            T old = elements<T>(s)[object.index];
            put_back_object = [&, old, i = object.index]() mutable {
                T& now = elements<T>(s)[i];
                if (!(now == old)) change.hunks.push_back(make_hunk<T>(i, {old}, {now}));
                std::swap(now, old);
            };
        }
    });
    edit.apply(doc.state);
    const RenderSettings next_settings = doc.state.settings;
    if (!(s.ambient == ambient)) change.hunks.push_back(make_hunk<Ambient>(0, {ambient}, {s.ambient}));
    if (!(s.camera == camera)) change.hunks.push_back(make_hunk<Camera>(0, {camera}, {s.camera}));
    diff_lists(lights, s.lights, change.hunks);
    put_back_object();
    s.ambient = ambient;
    s.camera = camera;
    s.lights = std::move(lights);
    doc.state.settings = settings;
    return commit(doc, std::move(change), next_settings, key);
}

void end_edit(SceneDocument& doc) {
    doc.open_key.clear();
}

bool undo(SceneDocument& doc, SceneItem* selection) {
    return step_back_or_forth(doc, doc.undo, doc.redo, Direction::backward, selection);
}

bool redo(SceneDocument& doc, SceneItem* selection) {
    return step_back_or_forth(doc, doc.redo, doc.undo, Direction::forward, selection);
}

std::string resolve_conflict(SceneDocument& doc, std::size_t index, bool use_theirs) {
    if (index >= doc.conflicts.size()) return "no such conflict";
    const Conflict c = doc.conflicts[index];
    doc.conflicts.erase(doc.conflicts.begin() + std::ptrdiff_t(index));
    if (!use_theirs) return {};
    Hunk h = c.theirs;
    h.index = c.item.index;
    bool found = true;
    std::visit(
        [&](auto& r) {
            using T = typename std::decay_t<decltype(r.after)>::value_type;
            if constexpr (std::is_same_v<T, Ambient>) {
                r.before = {doc.state.scene.ambient};
            } else if constexpr (std::is_same_v<T, Camera>) {
                r.before = {doc.state.scene.camera};
            } else if (c.kind != Conflict::Kind::deleted_here) {
                const std::vector<T>& list = elements<T>(doc.state.scene);
                found = h.index < list.size();
                if (found) r.before = {list[h.index]};
            } else {
                found = h.index <= elements<T>(doc.state.scene).size();
            }
        },
        h.run);
    std::string error = found ? std::string() : "the element is gone";
    if (found) {
        end_edit(doc);
        CommitOptions o;
        o.kind = StepKind::resolution;
        o.resolved = c;
        error = commit(doc, SceneChange{{std::move(h)}}, doc.state.settings, {}, std::move(o));
    }
    if (!error.empty()) doc.conflicts.insert(doc.conflicts.begin() + std::ptrdiff_t(index), c);
    return error;
}

std::string document_text(const SceneDocument& doc) {
    return write_keeping_layout(doc.file_text, doc.state.scene, doc.path);
}

namespace {

// Rewrites the objects' bump map paths with `rebase` (in `scene`, or in a change's elements);
// calls `changed(kind, index, old path)` for each path of the scene it changed.
template <class Rebase, class Changed>
void rebase_paths(Scene& scene, Rebase&& rebase, Changed&& changed) {
    auto list = [&](auto& objects, ItemKind kind) {
        for (std::size_t i = 0; i < objects.size(); ++i) {
            std::string& path = objects[i].options.bump_path;
            if (path.empty()) continue;
            std::string now = rebase(path);
            if (now == path) continue;
            changed(kind, i, path);
            path = std::move(now);
        }
    };
    list(scene.spheres, ItemKind::sphere);
    list(scene.planes, ItemKind::plane);
    list(scene.cylinders, ItemKind::cylinder);
    list(scene.cones, ItemKind::cone);
}

template <class Rebase>
void rebase_paths(SceneChange& change, Rebase&& rebase) {
    for (Hunk& h : change.hunks) {
        std::visit(
            [&](auto& r) {
                using T = typename std::decay_t<decltype(r.after)>::value_type;
                if constexpr (requires(T & t) { t.options.bump_path; }) {
                    for (auto* run : {&r.before, &r.after})
                        for (T& e : *run)
                            if (!e.options.bump_path.empty())
                                e.options.bump_path = rebase(e.options.bump_path);
                }
            },
            h.run);
    }
}

}  // namespace

void save_document(SceneDocument& doc, const std::string& path) {
    if (!doc.loaded && !is_dirty(doc) && path == doc.path)
        throw std::runtime_error("'" + path + "' did not load: nothing of it to save (fix it in an editor)");
    // Relative bump map paths for the new file, each worked out once.
    std::map<std::string, std::string> rebased;
    auto rebase = [&](const std::string& p) {
        auto it = rebased.find(p);
        if (it == rebased.end()) it = rebased.emplace(p, rebased_bump_path(p, doc.path, path)).first;
        return it->second;
    };
    struct OldPath {
        ItemKind kind;
        std::size_t index;
        std::string path;
    };
    std::vector<OldPath> old_paths;
    if (path != doc.path)
        rebase_paths(doc.state.scene, rebase, [&](ItemKind k, std::size_t i, const std::string& p) {
            old_paths.push_back({k, i, p});
        });
    std::string text;
    ScenePlaces places;
    try {
        text =
            write_keeping_layout(doc.loaded ? doc.file_text : std::string(), doc.state.scene, path, &places);
        save_text_atomic(path, text);
    } catch (...) {
        for (const OldPath& o : old_paths) {
            with_type(o.kind, [&](auto t) {
                using T = decltype(t);
                if constexpr (kIsList<T>) {
                    if constexpr (requires(T & e) { e.options.bump_path; })
                        elements<T>(doc.state.scene)[o.index].options.bump_path = o.path;
                }
            });
        }
        throw;
    }
    if (!old_paths.empty()) {
        for (auto* steps : {&doc.undo, &doc.redo})
            for (EditStep& s : *steps) rebase_paths(s.change, rebase);
    }
    doc.path = path;
    doc.file_text = std::move(text);
    doc.file_camera = doc.state.scene.camera;
    doc.file_places = std::make_shared<const ScenePlaces>(std::move(places));
    doc.file_layout_revision = doc.layout_revision;
    doc.saved_revision = doc.scene_revision;
    doc.loaded = true;
    end_edit(doc);
}

ReloadResult reload_document(SceneDocument& doc, SceneItem* selection) {
    std::string text;
    try {
        text = read_text_file(doc.path);
    } catch (const std::exception& e) {
        return {false, false, false, 0, e.what()};
    }
    return reload_document_text(doc, text, selection);
}

namespace {

// The file loads at last: it is the document, with nothing to undo. The error, if its scene
// cannot be prepared.
std::string load_at_last(SceneDocument& doc, ParsedScene& theirs, SceneItem* selection) {
    try {
        doc.lit = std::make_shared<PreparedScene>(prepare_scene(theirs, doc.path));
    } catch (const std::exception& e) {
        return e.what();
    }
    doc.state.scene = std::move(theirs.scene);
    doc.undo.clear();
    doc.redo.clear();
    doc.conflicts.clear();
    doc.history_bytes = 0;
    doc.revision = doc.scene_revision = doc.saved_revision = doc.next_revision++;
    if (selection) *selection = {};
    return {};
}

// The change that makes the file's scene `theirs` the document's: a diff when the document is
// clean, else a three-way merge with the unsaved edits (their base the file's last text). The
// error, if a prepared scene prepared for it fails.
std::string file_change(const SceneDocument& doc, const ParsedScene& theirs, bool dirty, MergeResult& m,
                        CommitOptions& o) {
    o.canonical = !dirty;  // the file's elements, as parsed; a merge goes through the writer
    if (dirty) {
        const Scene base = parse_scene(doc.loaded ? doc.file_text : kEmptySceneText, doc.path).scene;
        m = merge_scenes(base, doc.state.scene, theirs.scene);
        o.kind = StepKind::merge;
        o.conflicts_before = doc.conflicts;
        return {};
    }
    m.change = diff_scenes(doc.state.scene, theirs.scene);
    // A whole new scene is prepared from the parse, so a bump map error names its place.
    if (!objects_changed_in_place(m.change) || changes_bump_paths(m.change)) {
        try {
            o.prepared = std::make_shared<PreparedScene>(prepare_scene(theirs, doc.path));
        } catch (const std::exception& e) {
            return e.what();
        }
    }
    return {};
}

// Makes the file's change an undo step of the document (a merge's conflicts replace older ones
// about the same elements) and says so in `result`. The error, if it cannot be made.
std::string apply_file_change(SceneDocument& doc, const ParsedScene& theirs, bool dirty, SceneItem* selection,
                              ReloadResult& result) {
    CommitOptions o;
    MergeResult m;
    if (std::string error = file_change(doc, theirs, dirty, m, o); !error.empty()) return error;
    const std::uint64_t revision = doc.revision;
    if (std::string error = commit(doc, m.change, doc.state.settings, {}, std::move(o)); !error.empty())
        return "the file's change cannot be merged with the unsaved edits: " + error;
    result.changed = doc.revision != revision;
    if (dirty) {
        for (const Conflict& c : m.conflicts) {
            std::erase_if(doc.conflicts, [&](const Conflict& old) { return old.item == c.item; });
            doc.conflicts.push_back(c);
        }
        result.merged = true;
        result.conflicts = m.conflicts.size();
    } else {
        doc.conflicts.clear();
    }
    if (selection) follow(selection, m.change, Direction::forward);
    return {};
}

}  // namespace

ReloadResult reload_document_text(SceneDocument& doc, const std::string& text, SceneItem* selection) {
    if (doc.loaded && text == doc.file_text) return {};
    ReloadResult result;
    ParsedScene theirs;
    try {
        if (text.find_first_not_of(" \t\r\n") == std::string::npos)
            throw SceneError(doc.path, 0, 0, kEmptySceneFile);
        theirs = parse_scene(text, doc.path);
    } catch (const std::exception& e) {
        result.error = e.what();
        return result;
    }
    end_edit(doc);
    const bool dirty = is_dirty(doc);
    const Camera camera_before = doc.state.scene.camera;
    const bool first_load = !doc.loaded && !dirty;
    if (std::string error = first_load ? load_at_last(doc, theirs, selection)
                                       : apply_file_change(doc, theirs, dirty, selection, result);
        !error.empty()) {
        result.error = std::move(error);  // nothing else was set
        return result;
    }
    if (first_load) result.changed = true;
    doc.file_text = text;
    doc.file_camera = doc.state.scene.camera;
    doc.loaded = true;
    // Clean when the document holds what the file does; its elements then stand where the file's do.
    const bool same = !dirty || doc.state.scene == theirs.scene;
    doc.saved_revision = same ? doc.scene_revision : doc.next_revision++;
    doc.file_places = same ? std::make_shared<const ScenePlaces>(std::move(theirs.places)) : nullptr;
    doc.file_layout_revision = doc.layout_revision;
    result.camera_changed = doc.state.scene.camera != camera_before;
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
    // --set reaches only the ambient light, the lights and the settings: they are tried on a
    // copy of those, and applied together once all are valid.
    Scene part;
    part.ambient = doc.state.scene.ambient;
    part.lights = doc.state.scene.lights;
    RenderSettings settings = render_settings(doc, window);
    for (const std::string& set : sets) {
        if (std::string error = set_parameter(settings, part, set); !error.empty()) return error;
    }
    const SmallEdit edit{{}, [&](EditState& s) {
                             s.scene.ambient = part.ambient;
                             s.scene.lights = part.lights;
                             s.settings = settings;
                         }};
    if (std::string error = apply_small_edit(doc, edit, {}); !error.empty()) return error;
    end_edit(doc);
    window = settings;
    return {};
}

}  // namespace rt

#include "scene/layout_writer.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <string_view>
#include <vector>

#include "scene/alignment.h"
#include "scene/parser.h"
#include "scene/scene_item.h"
#include "scene/writer.h"

namespace rt {

namespace {

namespace fs = std::filesystem;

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

// The writer's lines of a scene, grouped by kind (write_scene emits them in kElementKinds' order).
std::vector<std::vector<std::string_view>> lines_by_id(std::string_view written) {
    std::vector<std::vector<std::string_view>> out(std::size(kElementKinds));
    for (std::string_view line : split_lines(written)) {
        if (const ElementKind* k = find_identifier(identifier_of(line)))
            out[std::size_t(k->kind) - 1].push_back(line);
    }
    return out;
}

// What becomes of one kind's old lines: each kept (-1), dropped (-2) or replaced by new element
// j's line (j >= 0), and the new elements that follow old element `after` (-1: before the first).
struct KindPlan {
    std::vector<std::int64_t> old_line;
    std::vector<std::pair<std::int64_t, std::size_t>> inserts;  // (after, new element), in order
};

template <class T>
KindPlan plan_kind(const std::vector<T>& old_list, const std::vector<T>& new_list) {
    KindPlan p;
    p.old_line.assign(old_list.size(), -1);
    for_each_stretch(
        equal_runs(old_list, new_list), old_list.size(), new_list.size(),
        [&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1) {
            const std::size_t paired = std::min(i1 - i0, j1 - j0);
            for (std::size_t k = 0; k < paired; ++k) p.old_line[i0 + k] = std::int64_t(j0 + k);
            for (std::size_t i = i0 + paired; i < i1; ++i) p.old_line[i] = -2;
            for (std::size_t j = j0 + paired; j < j1; ++j)
                p.inserts.push_back({std::int64_t(i0 + paired) - 1, j});
        },
        [](std::size_t, std::size_t, std::size_t) {});
    return p;
}

std::vector<KindPlan> plan(const Scene& old_scene, const Scene& scene) {
    std::vector<KindPlan> plans;
    auto one = [](const auto& a, const auto& b) {
        KindPlan p;
        p.old_line.assign(1, a == b ? -1 : 0);
        return p;
    };
    plans.push_back(one(old_scene.ambient, scene.ambient));
    plans.push_back(one(old_scene.camera, scene.camera));
    plans.push_back(plan_kind(old_scene.lights, scene.lights));
    plans.push_back(plan_kind(old_scene.spheres, scene.spheres));
    plans.push_back(plan_kind(old_scene.planes, scene.planes));
    plans.push_back(plan_kind(old_scene.cylinders, scene.cylinders));
    plans.push_back(plan_kind(old_scene.cones, scene.cones));
    return plans;
}

bool is_one_token(const std::string& s) {
    return !s.empty() && s.find_first_of(" \t\r\n#") == std::string::npos;
}

}  // namespace

std::string write_keeping_layout(const std::string& old_text, const Scene& scene, const std::string& name,
                                 ScenePlaces* places) {
    const std::string written = write_scene(scene);
    try {
        const Scene old_scene = parse_scene(old_text, name).scene;
        const auto new_lines = lines_by_id(written);
        const std::vector<KindPlan> plans = plan(old_scene, scene);
        constexpr std::size_t kKinds = std::size(kElementKinds);
        std::vector<std::size_t> seen(kKinds, 0), inserted(kKinds, 0);
        std::string out;
        out.reserve(written.size() + written.size() / 8);
        auto insert_after = [&](std::size_t k, std::int64_t after) {
            const auto& ins = plans[k].inserts;
            for (std::size_t& n = inserted[k]; n < ins.size() && ins[n].first == after; ++n)
                out.append(new_lines[k][ins[n].second]).append("\n");
        };
        for (std::string_view line : split_lines(old_text)) {
            const ElementKind* kind = find_identifier(identifier_of(line));
            if (!kind) {
                out.append(line).append("\n");
                continue;
            }
            const std::size_t k = std::size_t(kind->kind) - 1;
            const std::size_t i = seen[k]++;
            if (i == 0) insert_after(k, -1);
            const std::int64_t what = i < plans[k].old_line.size() ? plans[k].old_line[i] : -2;
            if (what == -1) out.append(line).append("\n");
            if (what >= 0) out.append(new_lines[k][std::size_t(what)]).append("\n");
            insert_after(k, std::int64_t(i));
        }
        // A kind the old text had none of: its elements at the end.
        for (std::size_t k = 0; k < kKinds; ++k) insert_after(k, -1);
        ParsedScene check = parse_scene(out, name);
        if (check.scene == scene) {
            if (places) *places = std::move(check.places);
            return out;
        }
    } catch (const SceneError&) {
    }
    if (places) *places = parse_scene(written, name).places;
    return written;
}

std::string rebased_bump_path(const std::string& path, const std::string& from_file,
                              const std::string& to_file) {
    const fs::path p(path);
    if (path.empty() || p.is_absolute()) return path;
    std::error_code ec;
    const fs::path from_dir = fs::absolute(fs::path(from_file), ec).parent_path();
    const fs::path to_dir = fs::absolute(fs::path(to_file), ec).parent_path();
    fs::path target = from_dir / p;  // where the loader finds it: beside the scene, else the cwd
    if (!fs::exists(target, ec)) target = fs::absolute(p, ec);
    if (!fs::exists(target, ec)) return path;
    if (fs::exists(to_dir / p, ec) && fs::equivalent(to_dir / p, target, ec)) return path;
    const fs::path normal = target.lexically_normal();
    fs::path relative = normal.lexically_relative(to_dir.lexically_normal());
    if (relative.empty()) relative = normal;
    const std::string out = relative.generic_string();
    return is_one_token(out) ? out : path;
}

}  // namespace rt

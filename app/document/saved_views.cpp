#include "document/saved_views.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "document/scene_file.h"

namespace rt {

namespace {

void append_number(std::string& out, double v) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, v).ptr;  // shortest exact form
    out.append(text, end);
    out += ' ';
}

// The next space-separated number of `line` from `at`; false unless it is a finite double.
bool read_number(std::string_view line, std::size_t& at, double& v) {
    while (at < line.size() && line[at] == ' ') ++at;
    const char* begin = line.data() + at;
    const auto [end, ec] = std::from_chars(begin, line.data() + line.size(), v);
    if (ec != std::errc() || !std::isfinite(v)) return false;
    at += std::size_t(end - begin);
    return at < line.size() && line[at] == ' ';
}

std::optional<std::pair<int, SavedView>> parse_line(std::string_view line, std::string& path) {
    double n[9];
    std::size_t at = 0;
    for (double& v : n) {
        if (!read_number(line, at, v)) return std::nullopt;
    }
    path = std::string(line.substr(at + 1));
    if (path.ends_with('\r')) path.pop_back();  // a file edited on Windows
    if (!(n[0] >= 1 && n[0] <= kViewSlots) || n[0] != std::floor(n[0])) return std::nullopt;
    const SavedView view{{Vec3(n[1], n[2], n[3]), Vec3(n[4], n[5], n[6]), n[7]}, n[8]};
    const bool valid = glm::length(view.camera.direction) > 0.0 && view.camera.fov_degrees > 0.0 &&
                       view.camera.fov_degrees < 180.0 && view.pivot_distance > 0.0 &&
                       std::filesystem::path(path).is_absolute();
    if (!valid) return std::nullopt;
    return std::pair{int(n[0]), view};
}

}  // namespace

std::string view_key(const std::string& scene_path) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(scene_path, ec);
    return ec ? scene_path : p.lexically_normal().string();
}

StoredViews parse_stored_views(std::string_view text) {
    StoredViews views;
    std::string path;
    while (!text.empty()) {
        const std::size_t end = std::min(text.find('\n'), text.size());
        if (const auto parsed = parse_line(text.substr(0, end), path))
            views[path][std::size_t(parsed->first - 1)] = parsed->second;
        text.remove_prefix(std::min(end + 1, text.size()));
    }
    return views;
}

std::string stored_views_text(const StoredViews& views) {
    std::string text;
    for (const auto& [path, slots] : views) {
        if (path.find('\n') != std::string::npos) continue;  // no line can hold it
        for (int slot = 1; slot <= kViewSlots; ++slot) {
            const std::optional<SavedView>& v = slots[std::size_t(slot - 1)];
            if (!v) continue;
            text += std::to_string(slot) + ' ';
            const Camera& c = v->camera;
            for (const double x : {c.position.x, c.position.y, c.position.z, c.direction.x, c.direction.y,
                                   c.direction.z, c.fov_degrees, v->pivot_distance})
                append_number(text, x);
            text += path + '\n';
        }
    }
    return text;
}

StoredViews load_stored_views(const std::string& file) {
    if (file.empty()) return {};
    try {
        return parse_stored_views(read_text_file(file));
    } catch (const std::exception&) {
        return {};
    }
}

std::optional<SavedView> saved_view(const StoredViews& views, const std::string& scene_path, int slot) {
    const auto it = views.find(view_key(scene_path));
    if (it == views.end() || slot < 1 || slot > kViewSlots) return std::nullopt;
    return it->second[std::size_t(slot - 1)];
}

void store_view(const std::string& file, StoredViews& views, const std::string& scene_path, int slot,
                const SavedView& view) {
    if (slot < 1 || slot > kViewSlots) return;
    const std::string key = view_key(scene_path);
    if (!file.empty() && std::filesystem::exists(file)) views = load_stored_views(file);
    views[key][std::size_t(slot - 1)] = view;
    if (!file.empty()) save_text_atomic(file, stored_views_text(views));
}

}  // namespace rt

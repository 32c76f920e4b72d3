#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "lighting/shadow_sampling.h"

namespace rtbench {
namespace {

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// Names in order of first appearance.
std::vector<std::string> distinct(const std::vector<ErrorRow>& rows, std::string ErrorRow::*field) {
    std::vector<std::string> out;
    for (const ErrorRow& r : rows) {
        if (std::find(out.begin(), out.end(), r.*field) == out.end()) out.push_back(r.*field);
    }
    return out;
}

const char* const kColors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"};

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}

struct Panel {
    double x, y, w, h;          // plot area in SVG units
    double lx0, lx1, ly0, ly1;  // log10 ranges
    double px(double v) const { return x + (std::log10(v) - lx0) / (lx1 - lx0) * w; }
    double py(double v) const { return y + h - (std::log10(v) - ly0) / (ly1 - ly0) * h; }
};

void range_of(const std::vector<double>& v, double& lo, double& hi) {
    lo = std::floor(std::log10(*std::min_element(v.begin(), v.end())) * 4.0) / 4.0;
    hi = std::ceil(std::log10(*std::max_element(v.begin(), v.end())) * 4.0) / 4.0;
    if (hi - lo < 0.5) lo -= 0.25, hi += 0.25;
}

// The default sampler's 16-sample row of `rows` (one scene's, or the summary), or null.
const ErrorRow* default_16(const std::vector<ErrorRow>& rows) {
    for (const ErrorRow& r : rows)
        if (r.sampler == rt::sampler_name(rt::kDefaultSampler) && r.samples == 16) return &r;
    return nullptr;
}

// Grid at 1, 2, 5 x 10^k.
void draw_grid(std::string& svg, const Panel& p) {
    for (int axis = 0; axis < 2; ++axis) {
        const double lo = axis == 0 ? p.lx0 : p.ly0, hi = axis == 0 ? p.lx1 : p.ly1;
        for (int k = int(std::floor(lo)); k <= int(std::ceil(hi)); ++k) {
            for (double m : {1.0, 2.0, 5.0}) {
                const double v = m * std::pow(10.0, k), l = std::log10(v);
                if (l < lo - 1e-9 || l > hi + 1e-9) continue;
                const std::string label = v >= 1.0 ? fmt("%g", v) : fmt("%.3g", v);
                if (axis == 0) {
                    const double X = p.px(v);
                    svg += std::string("<line x1=\"") + fmt("%.1f", X) + "\" y1=\"" + fmt("%.1f", p.y) +
                           "\" x2=\"" + fmt("%.1f", X) + "\" y2=\"" + fmt("%.1f", p.y + p.h) +
                           "\" stroke=\"#ddd\"/>\n";
                    svg += std::string("<text x=\"") + fmt("%.1f", X) + "\" y=\"" +
                           fmt("%.1f", p.y + p.h + 13) + "\" text-anchor=\"middle\" font-size=\"10\">" +
                           label + "</text>\n";
                } else {
                    const double Y = p.py(v);
                    svg += std::string("<line x1=\"") + fmt("%.1f", p.x) + "\" y1=\"" + fmt("%.1f", Y) +
                           "\" x2=\"" + fmt("%.1f", p.x + p.w) + "\" y2=\"" + fmt("%.1f", Y) +
                           "\" stroke=\"#ddd\"/>\n";
                    svg += std::string("<text x=\"") + fmt("%.1f", p.x - 4) + "\" y=\"" + fmt("%.1f", Y + 3) +
                           "\" text-anchor=\"end\" font-size=\"10\">" + label + "</text>\n";
                }
            }
        }
    }
}

// The axes' names.
void draw_axis_names(std::string& svg, const Panel& p, double ox) {
    svg += std::string("<text x=\"") + fmt("%.1f", p.x + p.w / 2) + "\" y=\"" + fmt("%.1f", p.y + p.h + 26) +
           "\" text-anchor=\"middle\" font-size=\"10\">ms per frame</text>\n";
    svg += std::string("<text transform=\"translate(") + fmt("%.1f", ox + 12) + "," +
           fmt("%.1f", p.y + p.h / 2) +
           ") rotate(-90)\" text-anchor=\"middle\" font-size=\"10\">RMSE, 8-bit levels (penumbra)</text>\n";
}

// Adaptive sampling's target as a dashed corner at (`ms`, kAdaptiveTargetRmse).
void draw_target(std::string& svg, const Panel& p, double ms) {
    const double X = p.px(ms), Y = p.py(kAdaptiveTargetRmse);
    svg += std::string("<path d=\"M") + fmt("%.1f", p.x) + "," + fmt("%.1f", Y) + " H" + fmt("%.1f", X) +
           " V" + fmt("%.1f", p.y + p.h) + "\" fill=\"none\" stroke=\"#444\" stroke-dasharray=\"4,3\"/>\n";
    svg += std::string("<text x=\"") + fmt("%.1f", p.x + 3) + "\" y=\"" + fmt("%.1f", Y - 3) +
           "\" font-size=\"9\" fill=\"#444\">target</text>\n";
}

// Each sampler's points joined, coloured by sampler; the last one's with their sample counts when
// `label_counts`.
void draw_curves(std::string& svg, const Panel& p, const std::vector<ErrorRow>& rows,
                 const std::vector<std::string>& samplers, bool label_counts) {
    for (std::size_t si = 0; si < samplers.size(); ++si) {
        const char* color = kColors[si % std::size(kColors)];
        std::string points;
        for (const ErrorRow& r : rows) {
            if (r.sampler != samplers[si] || !(r.ms > 0.0 && r.rmse > 0.0)) continue;
            const double X = p.px(r.ms), Y = p.py(r.rmse);
            points += fmt("%.1f", X) + "," + fmt("%.1f", Y) + " ";
            svg += std::string("<circle cx=\"") + fmt("%.1f", X) + "\" cy=\"" + fmt("%.1f", Y) +
                   "\" r=\"2.5\" fill=\"" + color + "\"/>\n";
            if (label_counts && si + 1 == samplers.size()) {
                svg += std::string("<text x=\"") + fmt("%.1f", X + 3) + "\" y=\"" + fmt("%.1f", Y + 11) +
                       "\" font-size=\"9\" fill=\"" + color + "\">" + std::to_string(r.samples) + "</text>\n";
            }
        }
        svg += std::string("<polyline fill=\"none\" stroke=\"") + std::string(color) +
               "\" stroke-width=\"1.5\" points=\"" + points + "\"/>\n";
    }
}

void draw_panel(std::string& svg, const std::vector<ErrorRow>& rows, const std::vector<std::string>& samplers,
                const std::string& title, double ox, double oy, bool label_counts) {
    std::vector<double> xs, ys;
    for (const ErrorRow& r : rows) {
        if (r.ms > 0.0 && r.rmse > 0.0) xs.push_back(r.ms), ys.push_back(r.rmse);
    }
    // Adaptive sampling's target (docs/performance.md, "Adaptive penumbrae"): RMSE <= 0.5 within
    // 1.5x the default 16-sample frame.
    const ErrorRow* base = default_16(rows);
    const bool target = base && !xs.empty() && base->ms > 0.0;
    if (target) xs.push_back(kAdaptiveTimeRatio * base->ms), ys.push_back(kAdaptiveTargetRmse);
    svg += std::string("<text x=\"") + fmt("%.1f", ox + 170) + "\" y=\"" + fmt("%.1f", oy + 16) +
           "\" text-anchor=\"middle\" font-weight=\"bold\">" + escape(title) + "</text>\n";
    if (xs.empty()) {
        svg += std::string("<text x=\"") + fmt("%.1f", ox + 170) + "\" y=\"" + fmt("%.1f", oy + 110) +
               "\" text-anchor=\"middle\" fill=\"#888\">no penumbra pixels</text>\n";
        return;
    }
    Panel p{ox + 50, oy + 26, 270, 170, 0, 0, 0, 0};
    range_of(xs, p.lx0, p.lx1);
    range_of(ys, p.ly0, p.ly1);
    svg += std::string("<rect x=\"") + fmt("%.1f", p.x) + "\" y=\"" + fmt("%.1f", p.y) + "\" width=\"" +
           fmt("%.1f", p.w) + "\" height=\"" + fmt("%.1f", p.h) + "\" fill=\"none\" stroke=\"#888\"/>\n";
    draw_grid(svg, p);
    draw_axis_names(svg, p, ox);
    if (target) draw_target(svg, p, kAdaptiveTimeRatio * base->ms);
    draw_curves(svg, p, rows, samplers, label_counts);
}

// "| a | b |" and a line end.
std::string table_row(std::initializer_list<std::string> cells) {
    std::string row = "|";
    for (const std::string& c : cells) {
        row += ' ';
        row += c;
        row += " |";
    }
    return row + "\n";
}

// "41.2 (1049)": the parse in ms and MB/s; "–" for a scene made in memory.
std::string parse_cell(const SpeedRow& r) {
    if (r.file_bytes == 0) return "–";
    const double mb_per_s = r.parse_ms > 0.0 ? double(r.file_bytes) * 1e-6 / (r.parse_ms * 1e-3) : 0.0;
    return fmt(r.parse_ms < 1.0 ? "%.3f" : "%.1f", r.parse_ms) + " (" + fmt("%.0f", mb_per_s) + ")";
}

// How the edit was made and whether its converged frame equals a fresh build's: "refit, equal".
std::string edit_cell(const SpeedRow& r) {
    const std::string how = r.edit_refitted ? "refit" : "rebuilt";
    if (r.edit_fresh_max_diff < 0) return how;
    return how + (r.edit_fresh_max_diff == 0 ? ", equal" : ", max " + std::to_string(r.edit_fresh_max_diff));
}

}  // namespace

std::vector<ErrorRow> summarize(const std::vector<ErrorRow>& rows) {
    std::vector<ErrorRow> out;
    for (const std::string& sampler : distinct(rows, &ErrorRow::sampler)) {
        std::map<int, std::vector<const ErrorRow*>> by_count;
        for (const ErrorRow& r : rows) {
            if (r.sampler == sampler && r.penumbra_px > 0) by_count[r.samples].push_back(&r);
        }
        for (const auto& [samples, list] : by_count) {
            ErrorRow s;
            s.scene = "all";
            s.sampler = sampler;
            s.samples = samples;
            double lms = 0.0, lrmse = 0.0;
            for (const ErrorRow* r : list) {
                lms += std::log(std::max(r->ms, 1e-6));
                lrmse += std::log(std::max(r->rmse, 1e-6));
                s.max_err += r->max_err;
                s.banding += r->banding;
                s.band_levels += r->band_levels;
                s.rmse_all += r->rmse_all;
                s.penumbra_px += r->penumbra_px;
                s.penumbra_rays += r->penumbra_rays;
            }
            const double n = double(list.size());
            s.ms = std::exp(lms / n);
            s.rmse = std::exp(lrmse / n);
            s.max_err /= n;
            s.banding /= n;
            s.band_levels /= n;
            s.rmse_all /= n;
            s.penumbra_rays /= n;
            out.push_back(s);
        }
    }
    return out;
}

std::string speed_table(const std::vector<SpeedRow>& rows) {
    std::string t =
        "| scene | prims | lights | parse ms (MB/s) | BVH build ms | frame ms (median) | min | max | seed ms "
        "| progressive / one-shot | n | primary Mrays/s | shadow Mrays/s | peak RSS MiB | bytes/prim "
        "| edit to coarse ms | of which coarse | edited vs fresh |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SpeedRow& r : rows) {
        t += table_row({r.scene, std::to_string(r.primitives), std::to_string(r.lights), parse_cell(r),
                        fmt("%.2f", r.build_ms), fmt("%.1f", r.frame_ms), fmt("%.1f", r.frame_min_ms),
                        fmt("%.1f", r.frame_max_ms), fmt("%.1f", r.seed_frame_ms),
                        fmt("%.2f", r.progressive_ms / std::max(r.frame_ms, 1e-9)), std::to_string(r.repeats),
                        fmt("%.1f", r.primary_mrays_s), fmt("%.1f", r.shadow_mrays_s),
                        fmt("%.0f", r.peak_mib), fmt("%.0f", r.bytes_per_prim), fmt("%.1f", r.edit_ms),
                        fmt("%.1f", r.coarse_ms), edit_cell(r)});
    }
    return t;
}

std::string embree_table(const std::vector<SpeedRow>& rows) {
    if (std::none_of(rows.begin(), rows.end(), [](const SpeedRow& r) { return r.embree_measured; })) {
        std::string t =
            "rt-bench was built without Embree 3 (CMake did not find libembree-dev): the Embree column "
            "holds the frame times typed in from an independent Embree 3 renderer (docs/performance.md), "
            "where it has one; "
            "its sphere fields were its own.\n\n"
            "| scene | prims | seed ms | Embree ms (typed in) |\n|---|---:|---:|---:|\n";
        for (const SpeedRow& r : rows) {
            t += table_row({r.scene, std::to_string(r.primitives), fmt("%.1f", r.seed_frame_ms),
                            r.reference_ms > 0 ? fmt("%.0f", r.reference_ms) : "–"});
        }
        return t;
    }
    std::string t =
        "| scene | prims | BVH build ms | Embree build ms | seed ms | Embree ms | peak RSS MiB | "
        "Embree peak MiB | image RMSE | max | Embree float ms | float build ms | float RMSE | max | pixels "
        "differing |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SpeedRow& r : rows) {
        const bool f = r.embree_float_measured;
        t += table_row(
            {r.scene, std::to_string(r.primitives), fmt("%.2f", r.build_ms), fmt("%.2f", r.embree_build_ms),
             fmt("%.1f", r.seed_frame_ms), fmt("%.1f", r.reference_ms), fmt("%.0f", r.peak_mib),
             fmt("%.0f", r.embree_peak_mib), fmt("%.3f", r.embree_rmse), std::to_string(r.embree_max_diff),
             f ? fmt("%.1f", r.embree_float_ms) : "–", f ? fmt("%.2f", r.embree_float_build_ms) : "–",
             f ? fmt("%.3f", r.embree_float_rmse) : "–", f ? std::to_string(r.embree_float_max_diff) : "–",
             f ? std::to_string(r.embree_float_pixels) : "–"});
    }
    return t;
}

std::string error_table(const std::vector<ErrorRow>& rows, bool with_scene) {
    std::string t = with_scene ? "| scene " : "";
    t += "| sampler | samples | ms | RMSE | max | banding | band levels | RMSE whole image | rays per "
         "penumbra px |\n";
    t += with_scene ? "|---" : "";
    t += "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const ErrorRow& r : rows) {
        if (with_scene) t += std::string("| ") + r.scene + " ";
        t += std::string("| ") + r.sampler + " | " + std::to_string(r.samples) + " | " + fmt("%.2f", r.ms) +
             " | " + fmt("%.2f", r.rmse) + " | " + fmt("%.1f", r.max_err) + " | " + fmt("%.2f", r.banding) +
             " | " + fmt("%.2f", r.band_levels) + " | " + fmt("%.2f", r.rmse_all) + " | " +
             fmt("%.0f", r.penumbra_rays) + " |\n";
    }
    return t;
}

std::string disc_table(const std::vector<int>& counts) {
    std::string t = "| sampler |";
    for (int n : counts) {
        t += ' ';
        t += std::to_string(n);
        t += " |";
    }
    t += "\n|---|";
    for (std::size_t i = 0; i < counts.size(); ++i) t += "---:|";
    t += "\n";
    for (rt::Sampler sampler : rt::kAllSamplers) {
        t += "| ";
        t += rt::sampler_name(sampler);
        t += " |";
        for (int n : counts) {
            double r = 0.0;
            for (const auto& o : rt::make_disc_offsets(sampler, n))
                r = std::max(r, std::sqrt(o.x * o.x + o.y * o.y));
            t += ' ';
            t += fmt("%.3f", r);  // appended piece by piece: GCC 12 warns (-Wrestrict) on "x" + string
            t += " |";
        }
        t += "\n";
    }
    return t;
}

std::string adaptive_table(const std::vector<ErrorRow>& rows) {
    std::string t =
        "| scene | penumbra px | " + std::string(rt::sampler_name(rt::kDefaultSampler)) +
        " 16 ms | RMSE | adaptive: samples | ms | x default | RMSE | rays per penumbra px | target |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const std::string& scene : distinct(rows, &ErrorRow::scene)) {
        std::vector<ErrorRow> mine;
        for (const ErrorRow& r : rows)
            if (r.scene == scene) mine.push_back(r);
        const ErrorRow* base = default_16(mine);
        // The fastest adaptive row within the RMSE target, else the most accurate one.
        const ErrorRow* best = nullptr;
        for (const ErrorRow& r : mine) {
            if (r.sampler != kAdaptiveRow) continue;
            const bool ok = r.rmse <= kAdaptiveTargetRmse,
                       best_ok = best && best->rmse <= kAdaptiveTargetRmse;
            if (!best || (ok && (!best_ok || r.ms < best->ms)) || (!ok && !best_ok && r.rmse < best->rmse))
                best = &r;
        }
        if (!base || !best) continue;
        const double ratio = best->ms / std::max(base->ms, 1e-9);
        const bool met =
            best->penumbra_px == 0 || (best->rmse <= kAdaptiveTargetRmse && ratio <= kAdaptiveTimeRatio);
        t += table_row({scene, std::to_string(best->penumbra_px), fmt("%.2f", base->ms),
                        fmt("%.2f", base->rmse), std::to_string(best->samples), fmt("%.2f", best->ms),
                        fmt("%.2f", ratio), fmt("%.2f", best->rmse), fmt("%.0f", best->penumbra_rays),
                        met ? "met" : "**missed**"});
    }
    return t;
}

std::string error_csv(const std::vector<ErrorRow>& rows) {
    std::string t = std::string(kCsvHeader) + "\n";
    for (const ErrorRow& r : rows) {
        t += r.scene + "," + r.sampler + "," + std::to_string(r.samples) + "," + fmt("%.4f", r.ms) + "," +
             fmt("%.4f", r.rmse) + "," + fmt("%.3f", r.max_err) + "," + fmt("%.4f", r.banding) + "," +
             fmt("%.4f", r.band_levels) + "," + fmt("%.4f", r.rmse_all) + "," +
             std::to_string(r.penumbra_px) + "," + fmt("%.1f", r.penumbra_rays) + "\n";
    }
    return t;
}

std::string error_svg(const std::vector<ErrorRow>& rows, const std::string& caption) {
    const std::vector<std::string> samplers = distinct(rows, &ErrorRow::sampler);
    const std::vector<std::string> scenes = distinct(rows, &ErrorRow::scene);
    const int cols = 3, panels = int(scenes.size()) + 1;
    const int rows_n = (panels + cols - 1) / cols;
    const double pw = 350, ph = 240, top = 50;
    const double width = pw * cols, height = top + ph * rows_n + 10;
    std::string svg = std::string("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"") + fmt("%.0f", width) +
                      "\" height=\"" + fmt("%.0f", height) + "\" viewBox=\"0 0 " + fmt("%.0f", width) + " " +
                      fmt("%.0f", height) +
                      "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
                      "fill=\"white\"/>\n";
    svg += std::string("<text x=\"10\" y=\"18\" font-size=\"13\">") + escape(caption) + "</text>\n";
    double lx = 10;
    for (std::size_t si = 0; si < samplers.size(); ++si) {
        const char* color = kColors[si % std::size(kColors)];
        svg += std::string("<line x1=\"") + fmt("%.0f", lx) + "\" y1=\"36\" x2=\"" + fmt("%.0f", lx + 24) +
               "\" y2=\"36\" stroke=\"" + color + "\" stroke-width=\"2\"/>";
        svg += std::string("<text x=\"") + fmt("%.0f", lx + 28) + "\" y=\"40\">" + escape(samplers[si]) +
               "</text>\n";
        lx += 40 + 8.0 * double(samplers[si].size()) + 20;
    }
    draw_panel(svg, summarize(rows), samplers, "all scenes (geometric mean)", 0, top, true);
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        std::vector<ErrorRow> mine;
        for (const ErrorRow& r : rows) {
            if (r.scene == scenes[i]) mine.push_back(r);
        }
        const int k = int(i) + 1;
        draw_panel(svg, mine, samplers, scenes[i], pw * (k % cols), top + ph * (k / cols), false);
    }
    svg += "</svg>\n";
    return svg;
}

void write_text_file(const std::string& path, const std::string& text) {
    const std::filesystem::path p(path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out.flush()) {
            std::filesystem::remove(tmp);
            throw std::runtime_error(std::string("cannot write ") + path);
        }
    }
    std::filesystem::rename(tmp, p);
}

bool replace_marked_section(std::string& document, const std::string& body) {
    const std::string begin = "<!-- rt-bench:begin -->", end = "<!-- rt-bench:end -->";
    const std::size_t b = document.find(begin);
    const std::size_t e = document.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b) return false;
    document.replace(b + begin.size(), e - b - begin.size(), "\n" + body);
    return true;
}

}  // namespace rtbench

#include "cli/options.h"

#include <charconv>
#include <cstdlib>
#include <iostream>

#include "image/image.h"
#include "render/kernel_dispatch.h"

namespace rt::cli {
namespace {

template <class T>
T number_value(const std::string& option, const std::string& text, const Range& range) {
    T value{};
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !range.contains(double(value)))
        throw UsageError(option + ": expected " + range.text + ", found '" + text + "'");
    return value;
}

std::string option_words(const Option& o) {
    std::string words = o.short_name ? std::string("-") + o.short_name + ", " : std::string("    ");
    words += "--" + o.name;
    if (!o.value_name.empty()) words += " " + o.value_name;
    return words;
}

}  // namespace

int integer_value(const std::string& option, const std::string& text, const Range& range) {
    return number_value<int>(option, text, range);
}

double real_value(const std::string& option, const std::string& text, const Range& range) {
    return number_value<double>(option, text, range);
}

void check_pixel_count(long long width, long long height) {
    if (width * height > kMaxImagePixels)
        throw UsageError("--width x --height: expected at most " + std::to_string(kMaxImagePixels) +
                         " pixels (width x height), found " + std::to_string(width * height));
}

std::string scene_argument(const std::vector<std::string>& positional, bool optional) {
    if (positional.size() > 1)
        throw UsageError(std::string(optional ? "expected at most one" : "expected one") +
                         " scene file, found a second: '" + positional[1] + "'");
    if (positional.empty() && !optional) throw UsageError("expected a scene file (SCENE.rt)");
    return positional.empty() ? std::string() : positional[0];
}

ViewChoice view_value(const std::string& option, const std::string& text, bool difference) {
    ViewChoice c;
    std::string name = text;
    const std::string names = difference ? "image, normals, blocked.N, rays, error or difference"
                                         : "image, normals, blocked.N, rays or error";
    auto bad = [&] { return UsageError(option + ": expected " + names + ", found '" + text + "'"); };
    if (text.rfind("blocked.", 0) == 0) {
        const std::string index = text.substr(8);
        const auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), c.light);
        if (index.empty() || ec != std::errc() || end != index.data() + index.size() || c.light < 0)
            throw bad();
        name = "blocked";
    }
    const auto kind = view_from_name(name);
    if (!kind || (*kind == ViewKind::difference && !difference) ||
        (*kind == ViewKind::blocked && name == text))
        throw bad();
    c.kind = *kind;
    return c;
}

void check_output_path(const std::string& path) {
    if (path.empty()) throw UsageError("expected an output file (-o OUT.png)");
    if (!image_format_for(path))
        throw UsageError(
            "--output: expected a file ending in .png, .bmp, .tga, .jpg, .jpeg or .ppm, or -, found '" +
            path + "'");
}

Parser::Parser(std::string program, std::string usage, std::string about)
    : program_(std::move(program)), usage_(std::move(usage)), about_(std::move(about)) {}

Parser& Parser::add(Option option) {
    options_.push_back(std::move(option));
    return *this;
}

Parser& Parser::flag(std::string name, std::string help, bool& target) {
    return add({std::move(name), 0, "", std::move(help), [&target](const std::string&) { target = true; }});
}

Parser& Parser::text(std::string name, std::string value_name, std::string help, std::string& target,
                     char short_name) {
    return add({std::move(name), short_name, std::move(value_name), std::move(help),
                [&target](const std::string& value) { target = value; }});
}

Parser& Parser::render_settings(RenderSettings& settings, std::initializer_list<const Parameter*> which) {
    for (const Parameter* p : which) {
        std::string help(p->help);
        if (p == &param::sampler)
            help += ": " + sampler_names() + " (default " + std::string(sampler_name(kDefaultSampler)) + ")";
        else if (p != &param::threads)
            help += " (default " + parameter_text(RenderSettings{}, *p) + ")";
        add({std::string(p->name), 0, std::string(p->value_name), help,
             [&settings, p](const std::string& value) {
                 Scene no_scene;  // render settings only
                 const std::string error =
                     set_parameter(settings, no_scene, p->name, p->type == ParamType::flag ? "on" : value);
                 if (!error.empty()) throw UsageError("--" + error);
             }});
    }
    return *this;
}

Parser& Parser::assignments(std::vector<std::string>& sets) {
    std::string names;
    for (const Parameter* p : param::kTunable) names += (names.empty() ? "" : ", ") + std::string(p->name);
    return add({"set", 0, "NAME=VALUE", "set a parameter by name (" + names + "); may be repeated",
                [&sets](const std::string& value) {
                    if (value.find('=') == std::string::npos)
                        throw UsageError("--set: expected NAME=VALUE, found '" + value + "'");
                    sets.push_back(value);
                }});
}

Parser& Parser::epilogue(std::string text) {
    epilogue_ = std::move(text);
    return *this;
}

const Option* Parser::find(std::string_view name) const {
    for (const Option& o : options_) {
        if (o.name == name) return &o;
    }
    return nullptr;
}

const Option* Parser::find_short(char c) const {
    for (const Option& o : options_) {
        if (o.short_name == c) return &o;
    }
    return nullptr;
}

std::vector<std::string> Parser::parse(const std::vector<std::string>& args) {
    std::vector<std::string> positional;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--") {
            positional.insert(positional.end(), args.begin() + std::ptrdiff_t(i) + 1, args.end());
            break;
        }
        if (a == "-h" || a == "--help") {
            help_ = true;
            continue;
        }
        if (a == "--version") {
            version_ = true;
            continue;
        }
        if (a.size() < 2 || a[0] != '-') {  // "-" alone is a value (standard output)
            positional.push_back(a);
            continue;
        }
        const bool is_long = a[1] == '-';
        const std::size_t eq = is_long ? a.find('=') : std::string::npos;
        const std::string name =
            is_long ? a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2) : "";
        const Option* o = is_long ? find(name) : (a.size() == 2 ? find_short(a[1]) : nullptr);
        if (!o) throw UsageError("unknown option '" + (is_long ? "--" + name : a) + "'");
        const std::string shown = is_long ? "--" + name : a;
        std::string value;
        if (o->value_name.empty()) {
            if (eq != std::string::npos)
                throw UsageError(shown + ": expected no value, found '" + a.substr(eq + 1) + "'");
        } else if (eq != std::string::npos) {
            value = a.substr(eq + 1);
        } else if (i + 1 < args.size()) {
            value = args[++i];
        } else {
            throw UsageError(shown + ": expected a value (" + o->value_name + "), found end of arguments");
        }
        o->apply(value);
    }
    return positional;
}

std::vector<std::string> Parser::parse(int argc, char** argv) {
    return parse(std::vector<std::string>(argv + 1, argv + argc));
}

std::string Parser::help() const {
    std::string out = "Usage: " + program_ + " " + usage_ + "\n" + about_ + "\n\nOptions:\n";
    std::size_t width = 0;
    for (const Option& o : options_) width = std::max(width, option_words(o).size());
    // Help texts wrap at 79 columns, under their own column.
    const std::size_t indent = width + 4, columns = 79;
    auto line = [&](const std::string& words, const std::string& help) {
        std::string text = "  " + words + std::string(width + 2 - words.size(), ' ');
        std::size_t at = 0;
        while (at < help.size()) {
            std::size_t end = help.size();
            if (indent + (end - at) > columns) {
                end = help.rfind(' ', at + (columns - indent));
                if (end == std::string::npos || end <= at) end = help.find(' ', at + (columns - indent));
                if (end == std::string::npos) end = help.size();
            }
            text += help.substr(at, end - at) + "\n";
            at = end + (end < help.size() ? 1 : 0);
            if (at < help.size()) text += std::string(indent, ' ');
        }
        out += help.empty() ? text + "\n" : text;
    };
    for (const Option& o : options_) line(option_words(o), o.help);
    line("-h, --help", "show this help and exit");
    line("    --version", "show the version and exit");
    if (!epilogue_.empty()) out += "\n" + epilogue_;
    return out;
}

std::string Parser::version() const {
    return program_ + " (rtpreview) " RT_VERSION "\n";
}

std::string Parser::info() const {
    return help_ ? help() : version_ ? version() : std::string();
}

void use_isa_from_environment() {
    const char* value = std::getenv("RT_ISA");
    if (!value || !*value) return;
    const std::string what = "RT_ISA=" + std::string(value);
    const std::optional<IsaLevel> level = parse_isa(value);
    if (!level) throw std::runtime_error(what + ": expected base or avx2");
    if (!use_isa_level(*level)) {
        std::string available;
        for (IsaLevel l : available_isa_levels())
            available += (available.empty() ? "" : ", ") + std::string(isa_name(l));
        throw std::runtime_error(what + ": this build or CPU has no such kernels (it has " + available + ")");
    }
}

int run_program(const std::string& program, const std::function<int()>& body) {
    try {
        use_isa_from_environment();
        return body();
    } catch (const UsageError& e) {
        std::cerr << program << ": " << e.what() << "\nTry '" << program << " --help'.\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "Error\n" << e.what() << "\n";
        return 1;
    }
}

}  // namespace rt::cli

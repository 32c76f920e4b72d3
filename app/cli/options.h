// One command-line parser for the four programs (rt-render, rt-shot, rt-preview, rt-bench), in the
// GNU style: `--name value` and `--name=value`, `-o value`, `--` ends the options, `-h/--help`,
// `--version`. The render settings' options and --set come from the parameter table
// (scene/parameters.h), so every program spells and bounds them alike. A usage error is a
// UsageError (the program prints it and exits with status 2, see run_program).
#pragma once

#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "render/settings.h"
#include "render/views.h"

namespace rt::cli {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Option {
    std::string name;        // long name without dashes: "output"
    char short_name = 0;     // 'o', or 0
    std::string value_name;  // "FILE"; empty for a flag
    std::string help;
    // Called with the option's value ("" for a flag); throws UsageError for a bad value.
    std::function<void(const std::string& value)> apply;
};

class Parser {
public:
    // `usage`: the synopsis after "Usage: PROGRAM "; `about`: one or two sentences.
    Parser(std::string program, std::string usage, std::string about);

    Parser& add(Option option);
    Parser& flag(std::string name, std::string help, bool& target);
    // --NAME VALUE stored as given in `target`.
    Parser& text(std::string name, std::string value_name, std::string help, std::string& target,
                 char short_name = 0);
    // --NAME VALUE for each of the table's render settings given, into `settings`.
    Parser& render_settings(RenderSettings& settings, std::initializer_list<const Parameter*> which);
    // --set NAME=VALUE (repeatable), collected in order; applied later with the scene at hand.
    Parser& assignments(std::vector<std::string>& sets);
    // Text after the options in --help (exit status, examples).
    Parser& epilogue(std::string text);

    // Parses the arguments (without the program name) and returns the positional ones. After it,
    // help_requested() or version_requested() may be set; the caller prints help() or version().
    std::vector<std::string> parse(const std::vector<std::string>& args);
    std::vector<std::string> parse(int argc, char** argv);

    bool help_requested() const { return help_; }
    bool version_requested() const { return version_; }
    std::string help() const;
    std::string version() const;  // "rt-render (rtpreview) 1.2.0"
    // After parse(): the text to print before exiting with status 0 when --help or --version was
    // given (the help or the version), else empty.
    std::string info() const;
    const std::string& program() const { return program_; }

private:
    const Option* find(std::string_view name) const;
    const Option* find_short(char c) const;

    std::string program_, usage_, about_, epilogue_;
    std::vector<Option> options_;
    bool help_ = false, version_ = false;
};

// A strict number for an option: the whole text in `range` (numbers as std::from_chars reads them).
int integer_value(const std::string& option, const std::string& text, const Range& range);
double real_value(const std::string& option, const std::string& text, const Range& range);

// Width and height are each at most 16384 and together at most this many pixels (8192 x 4096): the
// frame's buffers grow with the pixel count. Throws UsageError beyond it.
constexpr long long kMaxImagePixels = 1LL << 25;
void check_pixel_count(long long width, long long height);

// The one scene file among the positional arguments: throws UsageError for a second one, and
// for none unless `optional` (then it returns "").
std::string scene_argument(const std::vector<std::string>& positional, bool optional = false);

// An image path for -o: present, and "-" or a file of a format write_image knows.
void check_output_path(const std::string& path);

// --view NAME (render/views.h): image, normals, blocked.N (light N), rays, error, and with
// `difference` the difference from a reference. Throws UsageError naming `option`.
ViewChoice view_value(const std::string& option, const std::string& text, bool difference);

// RT_ISA=base|avx2 in the environment makes the renderer call that level's kernels
// (render/kernel_dispatch.h); throws for an unknown level or one this build or CPU lacks.
void use_isa_from_environment();

// The main() of a program: applies RT_ISA (use_isa_from_environment), runs `body`, turns a UsageError into
// "PROGRAM: message" and "Try 'PROGRAM --help'." on stderr with exit status 2, and any other exception into
// "Error" and its message with status 1 (scene errors: FILE:LINE:COLUMN: message).
int run_program(const std::string& program, const std::function<int()>& body);

// run_program for a program whose options hold an `info` text (--help, --version): its stdout
// line-buffered (a test reading it sees each line at once), argv[1..] parsed by `parse`, the info
// printed if asked for (status 0), else what run(options) returns.
template <class Parse, class Run>
int run_with_options(const std::string& program, int argc, char** argv, Parse&& parse, Run&& run) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    return run_program(program, [&] {
        auto options = parse(std::vector<std::string>(argv + 1, argv + argc));
        if (!options.info.empty()) {
            std::fputs(options.info.c_str(), stdout);
            return 0;
        }
        return run(options);
    });
}

}  // namespace rt::cli

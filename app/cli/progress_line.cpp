#include "cli/progress_line.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace rt::cli {

ProgressLine::ProgressLine(std::string program, bool wanted)
    : program_(std::move(program)), on_(wanted && isatty(STDERR_FILENO)) {}

ProgressLine::~ProgressLine() {
    clear();
}

void ProgressLine::clear() {
    if (shown_) std::fputs("\r\033[K", stderr);
    shown_ = false;
}

void ProgressLine::update(const std::string& step, double fraction, double elapsed_ms) {
    if (!on_ || elapsed_ms < 1000.0 || fraction <= 0.0) return;
    const double left_s = elapsed_ms * (1.0 - fraction) / fraction * 1e-3;
    std::fprintf(stderr, "\r%s: %s, %3.0f%%, about %.0f s left\033[K", program_.c_str(), step.c_str(),
                 100.0 * fraction, left_s);
    std::fflush(stderr);
    shown_ = true;
}

}  // namespace rt::cli

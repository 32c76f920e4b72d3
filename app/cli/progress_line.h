// Progress of long work on stderr: one line, rewritten in place and cleared at the end, shown only
// when stderr is a terminal and the work has run for over a second (README, rt-render).
#pragma once

#include <string>

namespace rt::cli {

class ProgressLine {
public:
    // `wanted`: false for --quiet.
    ProgressLine(std::string program, bool wanted);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    // "PROGRAM: STEP, NN%, about S s left" with the time left extrapolated from `elapsed_ms` at
    // `fraction` (0..1) of the work done; nothing before a second or before any work is done.
    void update(const std::string& step, double fraction, double elapsed_ms);
    // Removes the line (the destructor does too); later updates show it again.
    void clear();
    bool on() const { return on_; }

private:
    std::string program_;
    bool on_, shown_ = false;
};

}  // namespace rt::cli

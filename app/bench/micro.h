// rt-bench --micro: the Google Benchmark cases (micro.cpp).
#pragma once

namespace rtbench {

// Runs Google Benchmark with `argv` (its --benchmark_* options); returns the exit status.
int run_micro(int argc, char** argv);

}  // namespace rtbench

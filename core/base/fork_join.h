// Independent tasks on a few threads, for loading and building big scenes (the renderer has its
// own persistent pool).
#pragma once

#include <cstddef>
#include <functional>

namespace rt {

// Runs task(0) ... task(count - 1), each once, on up to `threads` threads (the calling one among
// them) that take the tasks in order as they finish the last; returns when all are done. Where
// no thread can be started, the calling thread runs them all. An exception thrown by a task is
// rethrown here once every task has run (the first one caught, if several throw).
void fork_join(int count, int threads, const std::function<void(int)>& task);

// body(begin, end) for contiguous slices of [0, count), one per thread (a single slice for fewer
// than kMinSliceItems items, where starting a thread costs more than it saves).
constexpr std::size_t kMinSliceItems = std::size_t(1) << 14;
void for_each_slice(std::size_t count, int threads,
                    const std::function<void(std::size_t, std::size_t)>& body);

// The CPUs of this process's affinity mask (taskset, cgroups' cpusets), at least 1; the machine's
// hardware threads when the mask cannot be read. Worker pools and fork_join are sized by it.
int available_threads();

}  // namespace rt

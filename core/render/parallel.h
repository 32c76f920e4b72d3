// Runs numbered work items on a set of threads that take the next item as they finish one.
#pragma once

#include <functional>

namespace rt {

// Number of hardware threads (at least 1).
int hardware_threads();

// Calls work(item, thread) for every item in [0, count) on `threads` threads (the calling
// thread is one of them); returns when all are done. Exceptions from `work` are rethrown.
void parallel_for(int count, int threads, const std::function<void(int item, int thread)>& work);

}  // namespace rt

#include "base/fork_join.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace rt {

void fork_join(int count, int threads, const std::function<void(int)>& task) {
    std::atomic<int> next{0};
    std::mutex error_mutex;
    std::exception_ptr error;
    auto work = [&] {
        for (int i; (i = next.fetch_add(1)) < count;) {
            try {
                task(i);
            } catch (...) {
                std::lock_guard lock(error_mutex);
                if (!error) error = std::current_exception();
            }
        }
    };
    std::vector<std::thread> helpers;
    const int wanted = std::min(threads, count) - 1;
    for (int i = 0; i < wanted; ++i) {
        try {
            helpers.emplace_back(work);
        } catch (const std::system_error&) {
            break;  // out of threads: the ones started and this one share the tasks
        }
    }
    work();
    for (std::thread& t : helpers) t.join();
    if (error) std::rethrow_exception(error);
}

void for_each_slice(std::size_t count, int threads,
                    const std::function<void(std::size_t, std::size_t)>& body) {
    const int slices = count < kMinSliceItems ? 1 : std::max(threads, 1);
    // Small work runs here, without fork_join's set-up. (With fork_join for the few objects of
    // a test scene, rt-shot under ASan ended in a LeakSanitizer crash, "Tracer caught signal 11"
    // while scanning a stale dynamic TLS block, in 5 of 6 runs of two tests side by side; without
    // it, in none. The cause is not understood; Shot.ScaleTwoDoublesThePanel showed it.)
    if (slices == 1) {
        body(0, count);
        return;
    }
    fork_join(slices, slices, [&](int s) {
        body(count * std::size_t(s) / std::size_t(slices), count * std::size_t(s + 1) / std::size_t(slices));
    });
}

int available_threads() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    return std::max(1, int(std::thread::hardware_concurrency()));
}

}  // namespace rt

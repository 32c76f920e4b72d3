#include "render/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace rt {

int hardware_threads() { return std::max(1, int(std::thread::hardware_concurrency())); }

void parallel_for(int count, int threads, const std::function<void(int, int)>& work) {
    threads = std::clamp(threads, 1, std::max(count, 1));
    std::atomic<int> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto run = [&](int thread) {
        try {
            for (int item; (item = next.fetch_add(1, std::memory_order_relaxed)) < count;) work(item, thread);
        } catch (...) {
            std::lock_guard lock(error_mutex);
            if (!error) error = std::current_exception();
            next.store(count);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(run, t);
    run(0);
    for (auto& th : pool) th.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace rt

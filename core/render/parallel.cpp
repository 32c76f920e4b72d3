#include "render/parallel.h"

#include <algorithm>
#include <thread>

namespace rt {

int hardware_threads() {
    return std::max(1, int(std::thread::hardware_concurrency()));
}

}  // namespace rt

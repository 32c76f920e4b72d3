// The machine's thread count, for sizing worker pools.
#pragma once

namespace rt {

// Number of hardware threads (at least 1).
int hardware_threads();

}  // namespace rt

// The number of CPUs this process may run on, for sizing worker pools.
#pragma once

namespace rt {

// The CPUs of this process's affinity mask (taskset, cgroups' cpusets), at least 1; the machine's
// hardware threads when the mask cannot be read.
int hardware_threads();

}  // namespace rt

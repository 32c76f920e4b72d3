#include "base/invariants.h"

#include <cstdio>
#include <cstdlib>

namespace rt {

void invariant_failed(const char* what, const char* detail, const char* file, int line) {
    std::fprintf(stderr, "%s:%d: invariant broken: %s: %s\n", file, line, what, detail);
    std::abort();
}

}  // namespace rt

// Runs a test's body on each kernel level this CPU has (base/isa_level.h).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/isa_level.h"

namespace rt::test {

// Calls `f(" [level]")` with the renderer on each available kernel level, then restores the
// default (the highest).
template <class F>
void for_each_isa_level(F&& f) {
    const std::vector<IsaLevel> levels = available_isa_levels();
    for (IsaLevel level : levels) {
        ASSERT_TRUE(use_isa_level(level));
        f(" [" + std::string(isa_name(level)) + "]");
    }
    use_isa_level(levels.back());
}

}  // namespace rt::test

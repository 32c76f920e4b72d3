// Four doubles computed together (the vector extensions GCC and Clang share): the type of the
// small branch-free filter loops, which then compile to one AVX2 block (or two SSE2 halves) per
// four items without the loop set-up an auto-vectorised loop of a few items pays. The helpers
// below also take a plain double, so that one template states a formula for one value and for
// four (a comparison `a < b ? x : y` selects lane by lane on Lanes4, as on doubles).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#ifdef __AVX__
#include <immintrin.h>
#endif

namespace rt {

using Lanes4 = double __attribute__((vector_size(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32)));  // comparisons: -1 true, 0 false

inline Lanes4 load_lanes(const double* p) {
    Lanes4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// Three coordinates of four points (or vectors), lane by lane: the Vec3 of four hits.
struct Lanes3 {
    Lanes4 x, y, z;
};

// |v| lane by lane, as std::abs: the sign bit cleared.
inline Lanes4 abs_lanes(Lanes4 v) {
    return Lanes4(Mask4(v) & std::numeric_limits<std::int64_t>::max());
}

// Square roots lane by lane (correctly rounded, as std::sqrt).
inline Lanes4 sqrt_lanes(Lanes4 v) {
#ifdef __AVX__
    return Lanes4(_mm256_sqrt_pd(__m256d(v)));
#else
    return Lanes4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}

// The same for one value, so that one template states a formula for a double and for Lanes4.
inline double abs_lanes(double v) {
    return std::abs(v);
}
inline double sqrt_lanes(double v) {
    return std::sqrt(v);
}

// Bit i is set when lane i is true: one movemask with AVX (the lanes' sign bits), else per lane.
inline unsigned lane_bits(Mask4 m) {
#ifdef __AVX__
    return unsigned(_mm256_movemask_pd(__m256d(m)));
#else
    return unsigned((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8));
#endif
}

// The same for the first `count` lanes only (the others are spare lanes of a padded block).
inline unsigned lane_bits(Mask4 m, std::size_t count) {
    return count < 4 ? lane_bits(m) & ((1u << count) - 1) : lane_bits(m);
}

}  // namespace rt

// Two lists of one element kind matched in order, as a line diff matches lines: the runs of equal
// elements of a longest common subsequence (Myers' O((N+M)D) algorithm after the common prefix
// and suffix are taken off). What lies between two runs was changed: the document pairs those
// elements by position (a changed element), the rest were deleted or inserted.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rt {

// a[a_begin, a_begin + length) == b[b_begin, b_begin + length).
struct EqualRun {
    std::size_t a_begin = 0, b_begin = 0, length = 0;
    bool operator==(const EqualRun&) const = default;
};

// Beyond this many insertions and deletions between the common prefix and suffix (or this much
// comparing), the middle is left unmatched: its elements are then paired by position. A regenerated
// file of a million changed objects costs a pass, not hours.
constexpr std::size_t kMaxAlignmentEdits = 1000;
constexpr std::size_t kMaxAlignmentWork = std::size_t(1) << 26;

// Myers' rounds' furthest points: round d holds v[-d .. d].
using MyersTrace = std::vector<std::vector<std::int64_t>>;

// Myers' greedy search of a[0, N) against b[0, M), `same(x, y)` comparing a[x] with b[y], keeping
// each round's furthest points in `trace` to walk the path back. The number of edits of the
// path, or -1 when it needs more than kMaxAlignmentEdits or kMaxAlignmentWork comparisons.
template <class Same>
std::ptrdiff_t myers_search(std::ptrdiff_t N, std::ptrdiff_t M, Same&& same, MyersTrace& trace) {
    const std::ptrdiff_t max_d = std::min<std::ptrdiff_t>(N + M, std::ptrdiff_t(kMaxAlignmentEdits));
    std::vector<std::int64_t> v(std::size_t(2 * max_d + 3), 0);
    const std::ptrdiff_t off = max_d + 1;
    std::size_t work = 0;
    std::ptrdiff_t found = -1;
    for (std::ptrdiff_t d = 0; d <= max_d && found < 0 && work <= kMaxAlignmentWork; ++d) {
        for (std::ptrdiff_t k = -d; k <= d; k += 2) {
            const bool down =
                k == -d || (k != d && v[std::size_t(off + k - 1)] < v[std::size_t(off + k + 1)]);
            std::ptrdiff_t x = down ? v[std::size_t(off + k + 1)] : v[std::size_t(off + k - 1)] + 1;
            std::ptrdiff_t y = x - k;
            while (x < N && y < M && same(x, y)) ++x, ++y, ++work;
            v[std::size_t(off + k)] = x;
            if (x >= N && y >= M) found = d;
        }
        trace.emplace_back(v.begin() + (off - d), v.begin() + (off + d + 1));
    }
    return found;
}

// The equal runs of the path myers_search found (`found` edits to (N, M)), walked back through
// its trace, in increasing order, each shifted by `pre` on both sides.
inline std::vector<EqualRun> myers_runs(const MyersTrace& trace, std::ptrdiff_t found, std::ptrdiff_t N,
                                        std::ptrdiff_t M, std::size_t pre) {
    std::vector<EqualRun> middle;
    std::ptrdiff_t x = N, y = M;
    for (std::ptrdiff_t d = found; d >= 0; --d) {
        const std::ptrdiff_t k = x - y;
        if (d == 0) {
            if (x > 0) middle.push_back({pre, pre, std::size_t(x)});
            continue;
        }
        const std::vector<std::int64_t>& p = trace[std::size_t(d - 1)];
        auto prev = [&](std::ptrdiff_t kk) { return std::ptrdiff_t(p[std::size_t(kk + d - 1)]); };
        const bool down = k == -d || (k != d && prev(k - 1) < prev(k + 1));
        const std::ptrdiff_t prev_k = down ? k + 1 : k - 1;
        const std::ptrdiff_t prev_x = prev(prev_k);
        const std::ptrdiff_t start_x = down ? prev_x : prev_x + 1;
        if (x > start_x)
            middle.push_back(
                {pre + std::size_t(start_x), pre + std::size_t(start_x - k), std::size_t(x - start_x)});
        x = prev_x;
        y = prev_x - prev_k;
    }
    return {middle.rbegin(), middle.rend()};
}

// `runs` with adjacent ones (the prefix and the middle's first) made one.
inline std::vector<EqualRun> joined_runs(const std::vector<EqualRun>& runs) {
    std::vector<EqualRun> out;
    for (const EqualRun& r : runs) {
        if (!out.empty() && out.back().a_begin + out.back().length == r.a_begin &&
            out.back().b_begin + out.back().length == r.b_begin) {
            out.back().length += r.length;
        } else {
            out.push_back(r);
        }
    }
    return out;
}

// The runs in increasing order, none empty, never two adjacent ones that could be one.
template <class T>
std::vector<EqualRun> equal_runs(const std::vector<T>& a, const std::vector<T>& b) {
    const std::size_t n = a.size(), m = b.size();
    std::size_t pre = 0;
    while (pre < n && pre < m && a[pre] == b[pre]) ++pre;
    std::size_t suf = 0;
    while (suf < n - pre && suf < m - pre && a[n - 1 - suf] == b[m - 1 - suf]) ++suf;
    std::vector<EqualRun> runs;
    if (pre > 0) runs.push_back({0, 0, pre});
    // The middle, a[pre, n - suf) against b[pre, m - suf).
    const std::ptrdiff_t N = std::ptrdiff_t(n - suf - pre), M = std::ptrdiff_t(m - suf - pre);
    if (N > 0 && M > 0) {
        auto same = [&](std::ptrdiff_t x, std::ptrdiff_t y) {
            return a[pre + std::size_t(x)] == b[pre + std::size_t(y)];
        };
        MyersTrace trace;
        const std::ptrdiff_t found = myers_search(N, M, same, trace);
        if (found >= 0) {
            const std::vector<EqualRun> middle = myers_runs(trace, found, N, M, pre);
            runs.insert(runs.end(), middle.begin(), middle.end());
        }
    }
    if (suf > 0) runs.push_back({n - suf, m - suf, suf});
    return joined_runs(runs);
}

// Calls gap(a_begin, a_end, b_begin, b_end) for each stretch between the runs (also before the
// first and after the last), and same(a_begin, b_begin, length) for each run, in order.
template <class Gap, class Same>
void for_each_stretch(const std::vector<EqualRun>& runs, std::size_t n, std::size_t m, Gap&& gap,
                      Same&& same) {
    std::size_t i = 0, j = 0;
    for (const EqualRun& r : runs) {
        if (i < r.a_begin || j < r.b_begin) gap(i, r.a_begin, j, r.b_begin);
        same(r.a_begin, r.b_begin, r.length);
        i = r.a_begin + r.length;
        j = r.b_begin + r.length;
    }
    if (i < n || j < m) gap(i, n, j, m);
}

}  // namespace rt

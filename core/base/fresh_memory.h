// Reserving big arrays that are about to be filled. The first write to a fresh 4 KiB page costs
// a page fault, and on the virtual machines this project is measured on a fault costs about
// 15 us: filling 96 MB of spheres took 350 ms, of which 30 ms were the writes. Asking for
// transparent huge pages on the reserved block turns 512 faults into one.
#pragma once

#include <cstddef>
#include <vector>

namespace rt {

// Advises the kernel to back [data, data + bytes) with huge pages where it holds whole aligned
// ones; nothing happens for small blocks or where the advice is not available (it is advice only:
// the memory stays valid either way).
void advise_huge_pages(void* data, std::size_t bytes);

// v.reserve(n), with huge pages advised for the new block before anything touches it.
template <class T>
void reserve_fresh(std::vector<T>& v, std::size_t n) {
    if (n <= v.capacity()) return;
    v.reserve(n);
    advise_huge_pages(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(T));
}

}  // namespace rt

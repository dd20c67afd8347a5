// huge_pages.h — an allocator for the scene's big arrays (records and nodes) and the build's scratch.
//
// Rays that are not coherent touch the records and nodes of a large scene all over: on the
// 2M-triangle terrain that is 150 MB, about 37,000 pages of 4 KiB, far more than a CPU's TLB
// holds, so nearly every node visited costs a page walk besides its cache miss. Linux backs a
// region with 2 MiB pages when asked (madvise MADV_HUGEPAGE; "madvise" is the usual setting of
// /sys/kernel/mm/transparent_hugepage/enabled). Arrays of at least kHugeFrom bytes are
// therefore allocated 2 MiB-aligned, rounded up to whole 2 MiB pages, and the pages they fill
// advised (the partial last one is not). Elsewhere,
// or when the kernel declines, this is a plain aligned allocation: nothing but speed depends
// on it.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sensorsim {

constexpr size_t kHugePage = size_t(2) << 20;
constexpr size_t kHugeFrom = size_t(4) << 20;  // smaller arrays fit the TLB's reach anyway

template <typename T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(size_t n) {
        if (n > (size_t(-1) >> 2) / sizeof(T)) throw std::bad_alloc();  // (bytes and their rounding fit a ptrdiff_t)
        const size_t bytes = n * sizeof(T);
        const bool huge = bytes >= kHugeFrom;
        const size_t align = huge ? kHugePage : (alignof(T) > 64 ? alignof(T) : 64);
        const size_t rounded = (bytes + align - 1) / align * align;
        void* p = std::aligned_alloc(align, rounded == 0 ? align : rounded);
        if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
        if (huge) {  // advice only: a refusal changes nothing
            // Whole huge pages for the whole ones the array fills; its last, partial one in 4 KiB
            // pages, so that only what the array uses becomes resident (a huge page there put
            // up to 2 MiB more in memory: +6 bytes a triangle on the 300k-triangle street).
            const size_t whole = bytes / kHugePage * kHugePage;
            madvise(p, whole, MADV_HUGEPAGE);
#if defined(MADV_NOHUGEPAGE)
            if (rounded > whole) madvise(static_cast<char*>(p) + whole, rounded - whole, MADV_NOHUGEPAGE);
#endif
        }
#endif
        return static_cast<T*>(p);
    }
    void deallocate(T* p, size_t) { std::free(p); }

    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const { return true; }
    template <typename U>
    bool operator!=(const HugePageAllocator<U>&) const { return false; }
};

/// A vector whose storage may be backed by huge pages (see above).
template <typename T>
using PageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace sensorsim

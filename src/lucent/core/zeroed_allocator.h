// SPDX-License-Identifier: MIT
// An allocator for the per-pixel arrays of a render (sums, progress, the developed image) whose
// default value is all zero bits: the memory comes zeroed from the kernel, so a vector of n
// elements is not written at construction. At 1024x1024 the sums and progress are 96 MiB, and
// writing them once on one thread cost more than rendering an SPD scene; now each page is
// zeroed where a render thread first touches it, on huge pages where the kernel allows.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace lucent {

template <typename T>
struct ZeroedAllocator {
    static_assert(std::is_trivially_copyable_v<T>, "zero bits must be a valid value");
    using value_type = T;
    static constexpr size_t kLarge = size_t(1) << 20;  // mmap from here up
    static constexpr size_t kHugePage = size_t(2) << 20;

    ZeroedAllocator() = default;
    template <typename U>
    ZeroedAllocator(const ZeroedAllocator<U>&) {}
    template <typename U>
    struct rebind {
        using other = ZeroedAllocator<U>;
    };

    T* allocate(size_t n) {
        size_t bytes = n * sizeof(T);
#if defined(__linux__)
        if (bytes >= kLarge) {
            void* p =
                mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
            if (p == MAP_FAILED) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
            if (bytes >= kHugePage) madvise(p, bytes, MADV_HUGEPAGE);
#endif
            return static_cast<T*>(p);
        }
#endif
        void* p = std::calloc(n ? n : 1, sizeof(T));  // calloc's memory is zeroed too
        if (!p) throw std::bad_alloc();
        return static_cast<T*>(p);
    }
    void deallocate(T* p, size_t n) {
#if defined(__linux__)
        if (n * sizeof(T) >= kLarge) {
            munmap(p, n * sizeof(T));
            return;
        }
#endif
        std::free(p);
    }
    /// Value-initialisation writes nothing: freshly allocated memory is already zero, and the
    /// element types that use this allocator hold their default value in all-zero bytes
    /// (checked in zeroed_allocator_test). Growing a vector after shrinking it would therefore
    /// bring back old values: these vectors are made at their size and never resized.
    template <typename U>
    void construct(U*) noexcept {}
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    template <typename U>
    bool operator==(const ZeroedAllocator<U>&) const {
        return true;
    }
};

/// A fixed-size array of per-pixel values, zero at construction without being written.
template <typename T>
using ZeroedVector = std::vector<T, ZeroedAllocator<T>>;

}  // namespace lucent

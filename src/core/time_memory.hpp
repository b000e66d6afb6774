// SPDX-License-Identifier: MIT
// Memory of the time-series functions (differentiation, integration, trajectories). Every
// allocation goes through allocate_bytes(), so a test-only hook can make it fail; failure is a
// std::bad_alloc, which the C layer's guard turns into QC_ERR_NOMEM. Containers own their memory
// (RAII), so a failure part-way leaks nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

namespace quatcalc {

// The one place where time-series memory is obtained. When hook is set (tests only), it decides
// whether an allocation of `bytes` may proceed (true) or fails (false).
struct AllocationHook {
    static bool (*&hook())(std::size_t) {
        static bool (*h)(std::size_t) = nullptr;
        return h;
    }
};

// Requests above 2^47 bytes (the user address space of x86-64 and 48-bit AArch64) cannot
// succeed: refused here, without asking an allocator that might abort instead (sanitizers).
constexpr std::size_t kMaxAllocationBytes = std::size_t(1) << 47;

inline void* allocate_bytes(std::size_t bytes) {
    if (bytes > kMaxAllocationBytes) throw std::bad_alloc();
    auto h = AllocationHook::hook();
    if (h != nullptr && !h(bytes)) throw std::bad_alloc();
    void* p = ::operator new(bytes, std::nothrow);
    if (p == nullptr) throw std::bad_alloc();
    return p;
}
inline void release_bytes(void* p) noexcept { ::operator delete(p); }

template <class T>
struct TimeAllocator {
    using value_type = T;
    TimeAllocator() = default;
    template <class U>
    TimeAllocator(const TimeAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_alloc();
        return static_cast<T*>(allocate_bytes(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t) noexcept { release_bytes(p); }
    template <class U>
    bool operator==(const TimeAllocator<U>&) const noexcept {
        return true;
    }
    template <class U>
    bool operator!=(const TimeAllocator<U>&) const noexcept {
        return false;
    }
};

template <class T>
using TimeVector = std::vector<T, TimeAllocator<T>>;

}  // namespace quatcalc

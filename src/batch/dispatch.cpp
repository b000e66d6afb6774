// SPDX-License-Identifier: MIT
// Run-time choice of the batch kernels: CPU detection once (thread-safe static init), the
// QUATCALC_DISPATCH environment variable at that first use, and explicit selection later.
#include <atomic>
#include <cstdlib>
#include <cstring>

#include "table.hpp"

namespace quatcalc {
namespace batch {
namespace {

// Portable path: no kernels, every element through the scalar core.
const Kernels kPortable{"portable", 1};

#if defined(__x86_64__) || defined(_M_X64)
// __builtin_cpu_supports also checks that the OS saves the wider registers (XCR0).
bool cpu_avx2() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }
bool cpu_avx512() {
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && cpu_avx2();
}
#endif

const Kernels* best() {
#if defined(__x86_64__) || defined(_M_X64)
    if (cpu_avx512()) return &kAvx512;
    if (cpu_avx2()) return &kAvx2;
#endif
    return &kPortable;
}

// nullptr: unknown name; *ok = whether it runs here.
const Kernels* lookup(const char* name, bool* ok) {
    if (std::strcmp(name, "portable") == 0) {
        *ok = true;
        return &kPortable;
    }
#if defined(__x86_64__) || defined(_M_X64)
    if (std::strcmp(name, "avx2") == 0) {
        *ok = cpu_avx2();
        return &kAvx2;
    }
    if (std::strcmp(name, "avx512") == 0) {
        *ok = cpu_avx512();
        return &kAvx512;
    }
#else
    if (std::strcmp(name, "avx2") == 0 || std::strcmp(name, "avx512") == 0) {
        *ok = false;
        return &kPortable;
    }
#endif
    if (std::strcmp(name, "auto") == 0) {
        *ok = true;
        return best();
    }
    *ok = false;
    return nullptr;
}

const Kernels* initial() {
    const char* env = std::getenv("QUATCALC_DISPATCH");
    if (env != nullptr) {
        bool ok = false;
        const Kernels* k = lookup(env, &ok);
        if (k != nullptr && ok) return k;
    }
    return best();
}

}  // namespace

namespace detail {
std::atomic<const Kernels*> g_active{nullptr};  // constant-initialised

// The automatic choice (QUATCALC_DISPATCH or the CPU), unless select() came first.
const Kernels& first_active() {
    const Kernels* expected = nullptr;
    g_active.compare_exchange_strong(expected, initial(), std::memory_order_acq_rel);
    return *g_active.load(std::memory_order_acquire);
}
}  // namespace detail

bool select(const char* name, bool* unknown) {
    bool ok = false;
    const Kernels* k = lookup(name, &ok);
    *unknown = k == nullptr;
    if (k == nullptr || !ok) return false;
    detail::g_active.store(k, std::memory_order_release);
    return true;
}

bool supported(const char* name, bool* unknown) {
    bool ok = false;
    *unknown = lookup(name, &ok) == nullptr;
    return ok;
}

}  // namespace batch
}  // namespace quatcalc

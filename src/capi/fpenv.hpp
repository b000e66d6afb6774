// SPDX-License-Identifier: MIT
// The floating-point environment of the C boundary. Every entry point computes in the default
// environment (round to nearest, no flush-to-zero or denormals-are-zero, every exception
// masked) whatever its caller set: the algorithms (argument reduction by the 1.5 2^52 trick,
// error-free transformations, bitwise agreement of the batch kernels with the scalar core) are
// correct in that environment only. Reading the control register costs a few cycles; only a
// caller whose environment differs pays for switching, and gets its environment back exactly
// (sticky flags as they were at entry) when the call returns. User callbacks run in the
// caller's own environment (CallerEnv).
#pragma once

#include <cstdint>

#if defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#define QC_FPENV_MXCSR 1
#else
#include <cfenv>
#endif

namespace quatcalc {
namespace capi {
namespace fpenv {

#if defined(QC_FPENV_MXCSR)
// MXCSR: bits 0-5 sticky flags, 6 DAZ, 7-12 exception masks, 13-14 rounding, 15 FTZ.
constexpr unsigned kFlags = 0x3F;
constexpr unsigned kDefault = 0x1F80;  // all masked, round to nearest, no FTZ / DAZ
using State = unsigned;
inline State current() { return _mm_getcsr(); }
inline bool is_default(State s) { return (s & ~kFlags) == kDefault; }
inline void set_default() { _mm_setcsr(kDefault); }
inline void restore(State s) { _mm_setcsr(s); }
#else
// Elsewhere the whole environment through <cfenv>, saved and replaced by FE_DFL_ENV on every
// call (<cfenv> cannot compare two environments).
using State = std::fenv_t;
inline State current() {
    State s;
    std::fegetenv(&s);
    return s;
}
inline bool is_default(const State&) { return false; }
inline void set_default() { std::fesetenv(FE_DFL_ENV); }
inline void restore(const State& s) { std::fesetenv(&s); }
#endif

// The caller's environment while an entry point runs in the default one (null otherwise):
// what a user callback is called in. One per thread; nested entry points (a callback calling
// back into the library) save and restore it.
extern thread_local const State* t_caller;

// Switches to the default environment for the lifetime of the object (the caller's was s).
class Switched {
   public:
    explicit Switched(const State& s) noexcept : saved_(s), outer_(t_caller) {
        set_default();
        t_caller = &saved_;
        // no load or store of the body moves to before the switch or after the restore
        asm volatile("" ::: "memory");
    }
    ~Switched() {
        asm volatile("" ::: "memory");
        t_caller = outer_;
        restore(saved_);
    }
    Switched(const Switched&) = delete;
    Switched& operator=(const Switched&) = delete;

   private:
    State saved_;
    const State* outer_;
};

// Around a user callback: the caller's environment while it runs, the default one after.
// A callback that leaves by longjmp leaves the caller's environment in place and no stale
// t_caller behind.
class CallerEnv {
   public:
    CallerEnv() noexcept : outer_(t_caller) {
        if (outer_ == nullptr) return;
        t_caller = nullptr;
        asm volatile("" ::: "memory");
        restore(*outer_);
    }
    ~CallerEnv() {
        if (outer_ == nullptr) return;
        set_default();
        asm volatile("" ::: "memory");
        t_caller = outer_;
    }
    CallerEnv(const CallerEnv&) = delete;
    CallerEnv& operator=(const CallerEnv&) = delete;

   private:
    const State* outer_;
};

}  // namespace fpenv
}  // namespace capi
}  // namespace quatcalc

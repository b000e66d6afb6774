// SPDX-License-Identifier: MIT
// The C boundary's machinery: the per-thread error message, the guard that keeps C++
// exceptions from crossing into C, and argument checks that fail with a status and a sentence.
// The entry points (*_api.cpp) only check, convert and call into the core; no math here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>

#include "../core/numerics.hpp"
#include "../core/tolerances.hpp"
#include "../core/types.hpp"
#include "fpenv.hpp"
#include "quatcalc.h"

namespace quatcalc {
namespace capi {

// Records "fn: <message>" as the calling thread's last error and returns code. printf-style.
[[gnu::cold]] qc_status fail(const char* fn, qc_status code, const char* fmt, ...)
    __attribute__((format(printf, 3, 4)));

// Formats up to n doubles as "[a, b, c]" into buf (for messages).
const char* format_values(char* buf, std::size_t size, const double* p, int n);

// Argument checks, chained: the first failure wins and later checks do nothing.
//   Args a("qc_rotate");
//   a.ptr(q, "q").ptr(v, "v").ptr(out, "out").finite(q, 4, "q").finite(v, 3, "v");
//   Quat qq; a.unit(q, "q", qq);
//   if (!a) return a.status;
struct Args {
    const char* fn;
    qc_status status = QC_OK;

    explicit Args(const char* f) : fn(f) {}
    explicit operator bool() const { return status == QC_OK; }

    Args& ptr(const void* p, const char* name) {
        if (status == QC_OK && p == nullptr) null_pointer(name);
        return *this;
    }
    Args& finite(const double* p, int n, const char* name) {
        if (status == QC_OK && !all_finite(p, n)) not_finite(p, n, name);
        return *this;
    }
    Args& finite(double x, const char* name) { return finite(&x, 1, name); }
    // A quaternion usable as a rotation: | |q| - 1 | <= qc_unit_tolerance(). Loads it into out.
    Args& unit(const double* q, const char* name, Quat& out);
    // A non-zero quaternion (inverse, log, normalize). Loads it into out.
    Args& nonzero(const double* q, const char* name, Quat& out);
    // At least one of the outputs requested (Jacobian pointers that may be NULL).
    Args& any_output(bool any, const char* names);
    Args& fail_with(qc_status code, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

    // Store a result only if it is finite; otherwise QC_ERR_OVERFLOW and nothing written.
    qc_status store(const Quat& r, double* out);
    qc_status store(const Vec3& r, double* out);
    qc_status store(const Mat3& r, double* out);
    qc_status store(double r, double* out);

   private:
    [[gnu::cold]] void null_pointer(const char* name);
    [[gnu::cold]] void not_finite(const double* p, int n, const char* name);
    [[gnu::cold]] void overflow();
};


// Runs body (a callable returning qc_status) and turns any escaping exception into a status.
template <class F>
inline qc_status guard_body(const char* fn, F& body) noexcept {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        return fail(fn, QC_ERR_NOMEM, "out of memory");
    } catch (...) {
        return fail(fn, QC_ERR_INTERNAL, "internal error (unexpected exception)");
    }
}
// The body in a function of its own, so that none of its arithmetic is scheduled across the
// environment switch around the call.
template <class F>
[[gnu::noinline]] qc_status guard_body_outlined(const char* fn, F& body) noexcept {
    return guard_body(fn, body);
}
template <class F>
[[gnu::noinline, gnu::cold]] qc_status guard_switched(const char* fn, F& body,
                                                      const fpenv::State& caller) noexcept {
    const fpenv::Switched env(caller);
    return guard_body_outlined(fn, body);
}

// Every entry point runs through this: body in the default floating-point environment
// (fpenv.hpp), no exception escaping.
template <class F>
inline qc_status guard(const char* fn, F&& body) noexcept {
    const fpenv::State caller = fpenv::current();
    if (__builtin_expect(fpenv::is_default(caller), 1)) return guard_body(fn, body);
    return guard_switched(fn, body, caller);
}

}  // namespace capi
}  // namespace quatcalc

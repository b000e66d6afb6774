// SPDX-License-Identifier: MIT
// The C boundary's machinery: the per-thread error message, the entry helper that keeps C++
// exceptions from crossing into C, argument checks that fail with a status and a sentence, and
// the one way results reach the caller (commit: all outputs finite, or none written).
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>

#include "../core/numerics.hpp"
#include "../core/types.hpp"
#include "fpenv.hpp"
#include "quatcalc.h"

namespace quatcalc {
namespace capi {

// Records "fn: <message>" as the calling thread's last error and returns code. printf-style.
[[gnu::cold]] qc_status fail(const char* fn, qc_status code, const char* fmt, ...)
    __attribute__((format(printf, 3, 4)));
// The calling thread's last error message and the part of it after "fn: ".
const char* last_message();
const char* last_message_body();

// Formats up to n doubles as "[a, b, c]" into buf (for messages).
const char* format_values(char* buf, std::size_t size, const double* p, int n);

// One output of an entry point: its destination (null: not wanted) and its value, n doubles
// (row-major for matrices): a scalar or a quaternion held here, a matrix or vector by pointer
// (valid while the full expression that commits it lasts).
class Out {
   public:
    Out(double* dst, double x) : dst_(dst), n_(1) { v_[0] = x; }
    Out(double* dst, const Quat& q) : dst_(dst), n_(4) {
        v_[0] = q.w;
        v_[1] = q.v.x();
        v_[2] = q.v.y();
        v_[3] = q.v.z();
    }
    template <int R, int C, int O>
    Out(double* dst, const Eigen::Matrix<double, R, C, O>& m)
        : dst_(dst), src_(m.data()), n_(R * C) {}

    // Finite, or not wanted.
    bool ok() const { return dst_ == nullptr || all_finite(data(), n_); }
    void write() const {
        if (dst_ != nullptr)
            for (int i = 0; i < n_; ++i) dst_[i] = data()[i];
    }

   private:
    const double* data() const { return src_ != nullptr ? src_ : v_; }
    double* dst_;
    const double* src_ = nullptr;
    int n_;
    double v_[4];
};

// Argument checks, chained: the first failure wins and later checks do nothing.
//   return entry(__func__, [&](Args& a) {
//       Quat x;
//       a.ptr(q, "q").ptr(v, "v").ptr(out, "out").finite(q, 4, "q").finite(v, 3, "v");
//       a.unit(q, "q", x);
//       if (!a) return a.status;
//       return a.commit(Out(out, rotate(x, load3(v))));
//   });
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
    // A rotation matrix (row-major, finite): max |R^T R - I| <= qc_rotation_matrix_tolerance()
    // and det R > 0. Loads it into out.
    Args& rotation(const double* R, const char* name, Mat3& out);
    // A non-zero quaternion (inverse, log, normalize). Loads it into out.
    Args& nonzero(const double* q, const char* name, Quat& out);
    // At least one of the outputs requested (Jacobian pointers that may be NULL).
    Args& any_output(bool any, const char* names);
    Args& fail_with(qc_status code, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

    // Writes every wanted output if all of them are finite; otherwise QC_ERR_OVERFLOW and
    // nothing written (so outputs may alias inputs).
    template <class... O>
    qc_status commit(const O&... outs) {
        if (!(... && outs.ok())) return overflow();
        (outs.write(), ...);
        return QC_OK;
    }
    // commit of one output.
    template <class R>
    qc_status store(const R& r, double* out) {
        return commit(Out(out, r));
    }

   private:
    [[gnu::cold]] void null_pointer(const char* name);
    [[gnu::cold]] void not_finite(const double* p, int n, const char* name);
    [[gnu::cold]] qc_status overflow();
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

// Every entry point runs through this (directly or through entry()): body in the default
// floating-point environment (fpenv.hpp), no exception escaping.
template <class F>
inline qc_status guard(const char* fn, F&& body) noexcept {
    const fpenv::State caller = fpenv::current();
    if (__builtin_expect(fpenv::is_default(caller), 1)) return guard_body(fn, body);
    return guard_switched(fn, body, caller);
}

// An entry point's body: body(Args&) under guard, with fn (the entry point's __func__) named
// once for both.
template <class F>
inline qc_status entry(const char* fn, F&& body) noexcept {
    return guard(fn, [&] {
        Args a(fn);
        return body(a);
    });
}

// An entry point with a quick path (the single calls that have a kernel, and the fast tier's):
// quick() either completes a valid call and returns true, or returns false having written
// nothing, and the entry point then runs as entry(fn, body), whose checks give the status and
// message. quick() is plain arithmetic on the arguments or a kernel call (nothing that throws
// or allocates) and runs only in the default floating-point environment; it saves the Args
// machinery's cost on valid calls.
// body is taken by value and the checked path kept out of line, so that a valid call does not
// build body's closure (capture the arguments by value: [=]).
template <class F>
[[gnu::noinline, gnu::cold]] qc_status entry_cold(const char* fn, F body) noexcept {
    return entry(fn, body);
}
template <class Q, class F>
inline qc_status quick_entry(const char* fn, Q&& quick, F body) noexcept {
    if (__builtin_expect(fpenv::is_default(fpenv::current()), 1) && quick()) return QC_OK;
    return entry_cold(fn, body);
}

inline Vec3 load3(const double* p) { return Vec3(p[0], p[1], p[2]); }

// The header's contract for rotations: an accepted q that is unit to rounding is used as it
// is (so that e.g. slerp's eta = 0 returns q1 exactly), any other as q/|q|.
inline Quat as_rotation(const Quat& q) {
    double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    lanes::as_rotation<Scalar>(c);
    return Quat(c[0], c[1], c[2], c[3]);
}

}  // namespace capi
}  // namespace quatcalc

// SPDX-License-Identifier: MIT
// extern "C" batch entry points (qc_*_n): per element the checks and the core call of the
// single-element function; whole valid blocks go through the SIMD kernel of the active
// dispatch path (src/batch), the rest through the scalar core. See the header's BATCH section.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "../batch/kernels.hpp"
#include "../core/so3.hpp"
#include "elements.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;
using quatcalc::batch::Kernel;

extern "C" const char* qc_last_error_message(void);

namespace {

// Bookkeeping of failing elements: the first one's status and message, and the count.
struct Failures {
    const char* fn;
    std::size_t first = 0, count = 0;
    qc_status status = QC_OK;
    char msg[640];

    explicit Failures(const char* f) : fn(f) { msg[0] = '\0'; }
    [[gnu::cold]] void record(std::size_t i, qc_status st) {
        if (count++ != 0) return;
        first = i;
        status = st;
        // The element's message reads "qc_<fn>: ..." (the batch's or the single-element
        // function's name); keep what follows that prefix.
        const char* m = qc_last_error_message();
        const char* c = std::strstr(m, ": ");
        if (std::strncmp(m, "qc_", 3) == 0 && c != nullptr) m = c + 2;
        std::snprintf(msg, sizeof msg, "%s", m);
    }
    qc_status finish(std::size_t n, std::size_t* first_bad, std::size_t* n_bad) const {
        if (first_bad != nullptr) *first_bad = count != 0 ? first : n;
        if (n_bad != nullptr) *n_bad = count;
        if (count == 0) return QC_OK;
        return fail(fn, status, "element %zu (first of %zu failing): %s", first, count, msg);
    }
};

// The common argument checks: n = 0 succeeds at once; a NULL array with n > 0 fails before
// anything is computed. Returns true when the call is over (*st says how).
bool precheck(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
              std::initializer_list<std::pair<const void*, const char*>> arrays, qc_status* st) {
    *st = QC_OK;
    if (n == 0) {
        if (first_bad != nullptr) *first_bad = 0;
        if (n_bad != nullptr) *n_bad = 0;
        return true;
    }
    Args a(fn);
    for (const auto& p : arrays) a.ptr(p.first, p.second);
    if (a) return false;
    if (first_bad != nullptr) *first_bad = 0;
    if (n_bad != nullptr) *n_bad = n;
    *st = a.status;
    return true;
}

// Runs elem(i) -> qc_status for every i in [0, n), letting the kernel (if has_kernel: step(i)
// runs it from i and returns the first index it did not store) take whole valid blocks first;
// the scalar core then does one block of `width` elements and the kernel resumes.
template <class Step, class Elem>
qc_status run_blocks(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                     bool has_kernel, std::size_t width, Step&& step, Elem&& elem) {
    Failures f(fn);
    std::size_t i = 0;
    while (i < n) {
        if (has_kernel) i = step(i);
        const std::size_t end = has_kernel ? std::min(n, i + width) : n;
        for (; i < end; ++i) {
            const qc_status s = elem(i);
            if (s != QC_OK) f.record(i, s);
        }
    }
    return f.finish(n, first_bad, n_bad);
}

// run_blocks with a Kernel k (may be null) on arrays a, b -> out.
template <class Elem>
qc_status run(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad, Kernel k,
              std::size_t width, const double* a, const double* b, double* out, Elem&& elem) {
    return run_blocks(fn, n, first_bad, n_bad, k != nullptr, width,
                      [&](std::size_t i) { return k(i, n, a, b, out); }, elem);
}

template <class Elem>
qc_status run_scalar(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                     Elem&& elem) {
    return run(fn, n, first_bad, n_bad, nullptr, 1, nullptr, nullptr, nullptr, elem);
}

inline Vec3 load3(const double* p) { return Vec3(p[0], p[1], p[2]); }

// Jacobian pairs need at least one output; fails with Args' message otherwise.
bool no_output(const char* fn, const void* a, const void* b, const char* names, qc_status* st,
               std::size_t n, std::size_t* first_bad, std::size_t* n_bad) {
    Args g(fn);
    g.any_output(a != nullptr || b != nullptr, names);
    if (g) return false;
    if (first_bad != nullptr) *first_bad = 0;
    if (n_bad != nullptr) *n_bad = n;
    *st = g.status;
    return true;
}

}  // namespace

extern "C" {

// ---- compose family -------------------------------------------------------------------------

QC_API qc_status qc_compose_n(size_t n, const double* q, const double* p, double* out,
                              size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_compose_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {p, "p"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.compose_nn, K.width, q, p, out, [&](std::size_t i) {
            Args a(fn);
            a.finite(q + 4 * i, 4, "q").finite(p + 4 * i, 4, "p");
            if (!a) return a.status;
            return a.store(compose(Quat::load(q + 4 * i), Quat::load(p + 4 * i)), out + 4 * i);
        });
    });
}

QC_API qc_status qc_compose_1n(size_t n, const double q[4], const double* p, double* out,
                               size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_compose_1n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {p, "p"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.compose_1n, K.width, q, p, out, [&](std::size_t i) {
            Args a(fn);
            a.finite(q, 4, "q").finite(p + 4 * i, 4, "p");
            if (!a) return a.status;
            return a.store(compose(Quat::load(q), Quat::load(p + 4 * i)), out + 4 * i);
        });
    });
}

QC_API qc_status qc_compose_n1(size_t n, const double* q, const double p[4], double* out,
                               size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_compose_n1";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {p, "p"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.compose_n1, K.width, q, p, out, [&](std::size_t i) {
            Args a(fn);
            a.finite(q + 4 * i, 4, "q").finite(p, 4, "p");
            if (!a) return a.status;
            return a.store(compose(Quat::load(q + 4 * i), Quat::load(p)), out + 4 * i);
        });
    });
}

QC_API qc_status qc_between_n(size_t n, const double* q1, const double* q2, double* out,
                              size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_between_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q1, "q1"}, {q2, "q2"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.between_nn, K.width, q1, q2, out, [&](std::size_t i) {
            return qc_between(q1 + 4 * i, q2 + 4 * i, out + 4 * i);
        });
    });
}

QC_API qc_status qc_inverse_n(size_t n, const double* q, double* out, size_t* first_bad,
                              size_t* n_bad) {
    static const char* const fn = "qc_inverse_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.inverse_n, K.width, q, nullptr, out, [&](std::size_t i) {
            Args a(fn);
            Quat x;
            a.finite(q + 4 * i, 4, "q").nonzero(q + 4 * i, "q", x);
            if (!a) return a.status;
            return a.store(inverse(x), out + 4 * i);
        });
    });
}

QC_API qc_status qc_normalize_n(size_t n, const double* q, double* out, size_t* first_bad,
                                size_t* n_bad) {
    static const char* const fn = "qc_normalize_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.normalize_n, K.width, q, nullptr, out, [&](std::size_t i) {
            Args a(fn);
            Quat x;
            a.finite(q + 4 * i, 4, "q").nonzero(q + 4 * i, "q", x);
            if (!a) return a.status;
            return a.store(normalized(x), out + 4 * i);
        });
    });
}

// ---- rotate family --------------------------------------------------------------------------

}  // extern "C"
namespace {
template <bool BQ, bool INV>
qc_status rotate_common(const char* fn, size_t n, const double* q, const double* v, double* out,
                        size_t* first_bad, size_t* n_bad) {
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {v, "v"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        const Kernel k = INV ? (BQ ? K.rotinv_1n : K.rotinv_nn) : (BQ ? K.rotate_1n : K.rotate_nn);
        return run(fn, n, first_bad, n_bad, k, K.width, q, v, out, [&](std::size_t i) {
            const double* qi = BQ ? q : q + 4 * i;
            Args a(fn);
            Quat x;
            a.finite(qi, 4, "q").finite(v + 3 * i, 3, "v").unit(qi, "q", x);
            if (!a) return a.status;
            const Vec3 u = load3(v + 3 * i);
            return a.store(INV ? rotate_inverse(x, u) : rotate(x, u), out + 3 * i);
        });
    });
}
}  // namespace
extern "C" {

QC_API qc_status qc_rotate_n(size_t n, const double* q, const double* v, double* out,
                             size_t* first_bad, size_t* n_bad) {
    return rotate_common<false, false>("qc_rotate_n", n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_rotate_1n(size_t n, const double q[4], const double* v, double* out,
                              size_t* first_bad, size_t* n_bad) {
    return rotate_common<true, false>("qc_rotate_1n", n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_rotate_inverse_n(size_t n, const double* q, const double* v, double* out,
                                     size_t* first_bad, size_t* n_bad) {
    return rotate_common<false, true>("qc_rotate_inverse_n", n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_rotate_inverse_1n(size_t n, const double q[4], const double* v, double* out,
                                      size_t* first_bad, size_t* n_bad) {
    return rotate_common<true, true>("qc_rotate_inverse_1n", n, q, v, out, first_bad, n_bad);
}

// ---- maps between the group, its tangent space and matrices ---------------------------------

QC_API qc_status qc_expmap_n(size_t n, const double* v, double* q, size_t* first_bad,
                             size_t* n_bad) {
    static const char* const fn = "qc_expmap_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{v, "v"}, {q, "q"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.expmap_n, K.width, v, nullptr, q, [&](std::size_t i) {
            Args a(fn);
            a.finite(v + 3 * i, 3, "v");
            if (!a) return a.status;
            return a.store(expmap(load3(v + 3 * i)), q + 4 * i);
        });
    });
}

QC_API qc_status qc_logmap_n(size_t n, const double* q, double* v, size_t* first_bad,
                             size_t* n_bad) {
    static const char* const fn = "qc_logmap_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {v, "v"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.logmap_n, K.width, q, nullptr, v, [&](std::size_t i) {
            Args a(fn);
            Quat x;
            a.finite(q + 4 * i, 4, "q").unit(q + 4 * i, "q", x);
            if (!a) return a.status;
            return a.store(logmap(x), v + 3 * i);
        });
    });
}

QC_API qc_status qc_to_matrix_n(size_t n, const double* q, double* R, size_t* first_bad,
                                size_t* n_bad) {
    static const char* const fn = "qc_to_matrix_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {R, "R"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.to_matrix_n, K.width, q, nullptr, R, [&](std::size_t i) {
            Args a(fn);
            Quat x;
            a.finite(q + 4 * i, 4, "q").unit(q + 4 * i, "q", x);
            if (!a) return a.status;
            return a.store(to_matrix(x), R + 9 * i);
        });
    });
}

QC_API qc_status qc_from_matrix_n(size_t n, const double* R, double* q, size_t* first_bad,
                                  size_t* n_bad) {
    static const char* const fn = "qc_from_matrix_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{R, "R"}, {q, "q"}}, &st)) return st;
        // The element is qc_from_matrix itself (its rotation test lives there); its message
        // becomes this element's.
        return run_scalar(fn, n, first_bad, n_bad,
                          [&](std::size_t i) { return qc_from_matrix(R + 9 * i, q + 4 * i); });
    });
}

// ---- circle operators, SLERP, Jacobians: the single-element functions themselves ------------
// (so3_calculus_api.cpp holds their checks and conventions, e.g. the use of q/|q| for inputs
// off the unit sphere by more than rounding); each element the kernel does not take is one
// call. between_n's SIMD kernel takes only blocks whose inputs are unit to rounding (where
// that function uses q as is); boxplus_n, boxminus_n and slerp_n's (src/batch/simd_circle.hpp)
// apply the same checks and the q/|q| rule per lane, bitwise as the single calls.

QC_API qc_status qc_boxplus_n(size_t n, const double* q, const double* v, double* out,
                              size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_boxplus_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {v, "v"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.boxplus_n, K.width, q, v, out, [&](std::size_t i) {
            return qc_boxplus(q + 4 * i, v + 3 * i, out + 4 * i);
        });
    });
}

QC_API qc_status qc_boxminus_n(size_t n, const double* q, const double* p, double* out,
                               size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_boxminus_n";
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {p, "p"}, {out, "out"}}, &st)) return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.boxminus_n, K.width, q, p, out, [&](std::size_t i) {
            return qc_boxminus(q + 4 * i, p + 4 * i, out + 3 * i);
        });
    });
}

}  // extern "C"
namespace {
qc_status slerp_common(const char* fn, size_t n, const double* q1, const double* q2,
                       const double* eta, double eta1, double* out, size_t* first_bad,
                       size_t* n_bad) {
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad,
                     {{q1, "q1"}, {q2, "q2"}, {eta == nullptr ? &eta1 : eta, "eta"}, {out, "out"}}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        const batch::SlerpKernel k = K.slerp_n;
        return run_blocks(
            fn, n, first_bad, n_bad, k != nullptr, K.width,
            [&](std::size_t i) { return k(i, n, q1, q2, eta, eta1, out); },
            [&](std::size_t i) {
                return qc_slerp(q1 + 4 * i, q2 + 4 * i, eta == nullptr ? eta1 : eta[i], out + 4 * i);
            });
    });
}

// The Jacobian pairs: F(a_i, b_i, J1_i or NULL, J2_i or NULL).
template <class F>
qc_status jacobian_common(const char* fn, size_t n, const double* a, const char* na, int wa,
                          const double* b, const char* nb, int wb, double* J1, double* J2,
                          const char* names, size_t* first_bad, size_t* n_bad, F f) {
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{a, na}, {b, nb}}, &st)) return st;
        if (no_output(fn, J1, J2, names, &st, n, first_bad, n_bad)) return st;
        return run_scalar(fn, n, first_bad, n_bad, [&](std::size_t i) {
            return f(a + wa * i, b + wb * i, J1 ? J1 + 9 * i : nullptr, J2 ? J2 + 9 * i : nullptr);
        });
    });
}
}  // namespace
extern "C" {

QC_API qc_status qc_slerp_n(size_t n, const double* q1, const double* q2, const double* eta,
                            double* out, size_t* first_bad, size_t* n_bad) {
    if (n > 0 && eta == nullptr) {
        // eta is an array here: NULL is an error, not "use the scalar".
        return guard("qc_slerp_n", [&] {
            size_t* fb = first_bad;
            qc_status st;
            precheck("qc_slerp_n", n, fb, n_bad, {{nullptr, "eta"}}, &st);
            return st;
        });
    }
    return slerp_common("qc_slerp_n", n, q1, q2, eta, 0.0, out, first_bad, n_bad);
}

QC_API qc_status qc_slerp_n_scalar(size_t n, const double* q1, const double* q2, double eta,
                                   double* out, size_t* first_bad, size_t* n_bad) {
    return slerp_common("qc_slerp_n_scalar", n, q1, q2, nullptr, eta, out, first_bad, n_bad);
}

// ---- Jacobians (eq. 67): qc_jacobian_* per element ------------------------------------------

QC_API qc_status qc_jacobian_compose_n(size_t n, const double* q1, const double* q2, double* J1,
                                       double* J2, size_t* first_bad, size_t* n_bad) {
    return jacobian_common("qc_jacobian_compose_n", n, q1, "q1", 4, q2, "q2", 4, J1, J2, "'J1', 'J2'",
                           first_bad, n_bad, qc_jacobian_compose);
}

QC_API qc_status qc_jacobian_rotate_n(size_t n, const double* q, const double* v, double* Jq,
                                      double* Jv, size_t* first_bad, size_t* n_bad) {
    return jacobian_common("qc_jacobian_rotate_n", n, q, "q", 4, v, "v", 3, Jq, Jv, "'Jq', 'Jv'",
                           first_bad, n_bad, qc_jacobian_rotate);
}

QC_API qc_status qc_jacobian_boxplus_n(size_t n, const double* q, const double* v, double* Jq,
                                       double* Jv, size_t* first_bad, size_t* n_bad) {
    return jacobian_common("qc_jacobian_boxplus_n", n, q, "q", 4, v, "v", 3, Jq, Jv, "'Jq', 'Jv'",
                           first_bad, n_bad, qc_jacobian_boxplus);
}

QC_API qc_status qc_jacobian_boxminus_n(size_t n, const double* q, const double* p, double* Jq,
                                        double* Jp, size_t* first_bad, size_t* n_bad) {
    return jacobian_common("qc_jacobian_boxminus_n", n, q, "q", 4, p, "p", 4, Jq, Jp, "'Jq', 'Jp'",
                           first_bad, n_bad, qc_jacobian_boxminus);
}

// ---- dispatch -------------------------------------------------------------------------------

QC_API qc_status qc_batch_set_dispatch(const char* name) {
    return guard("qc_batch_set_dispatch", [&] {
        Args a("qc_batch_set_dispatch");
        a.ptr(name, "name");
        if (!a) return a.status;
        bool unknown = false;
        if (batch::select(name, &unknown)) return QC_OK;
        if (unknown)
            return a.fail_with(QC_ERR_INVALID_ARGUMENT,
                               "argument 'name' = \"%.40s\" is not portable, avx2, avx512 or auto",
                               name).status;
        return a.fail_with(QC_ERR_INVALID_ARGUMENT,
                           "path \"%s\" is not supported by this CPU or build", name).status;
    });
}

QC_API const char* qc_batch_dispatch_name(void) { return batch::active().name; }

QC_API qc_status qc_batch_dispatch_supported(const char* name, int32_t* out) {
    return guard("qc_batch_dispatch_supported", [&] {
        Args a("qc_batch_dispatch_supported");
        a.ptr(name, "name").ptr(out, "out");
        if (!a) return a.status;
        bool unknown = false;
        const bool ok = batch::supported(name, &unknown);
        if (unknown)
            return a.fail_with(QC_ERR_INVALID_ARGUMENT,
                               "argument 'name' = \"%.40s\" is not portable, avx2, avx512 or auto",
                               name).status;
        *out = ok ? 1 : 0;
        return QC_OK;
    });
}

}  // extern "C"

// ---- The element loop of batch forms defined in other files (src/capi/elements.hpp) --------
namespace quatcalc {
namespace capi {
qc_status run_elements(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                       std::initializer_list<std::pair<const void*, const char*>> arrays,
                       ElementFn elem, void* ctx) {
    qc_status st;
    if (precheck(fn, n, first_bad, n_bad, arrays, &st)) return st;
    return run_scalar(fn, n, first_bad, n_bad, [&](std::size_t i) { return elem(ctx, i); });
}
}  // namespace capi
}  // namespace quatcalc

// SPDX-License-Identifier: MIT
// extern "C" batch entry points (qc_*_n): per element the checks and the core call of the
// single-element function; whole valid blocks go through the SIMD kernel of the active
// dispatch path, the rest through the scalar core.
#include "../batch/table.hpp"
#include "../core/rotation.hpp"
#include "batch_entry.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;
using quatcalc::batch::Kernel;

using namespace quatcalc::capi::batch_entry;

extern "C" {

// ---- compose family -------------------------------------------------------------------------

QC_API qc_status qc_compose_n(size_t n, const double* q, const double* p, double* out,
                              size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {p, "p"}, {out, "out"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad,
                        {in_n(q, "q", 4), in_n(p, "p", 4), out_n(out, "out", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.compose_nn, K.width, q, p, out, [&](std::size_t i) {
            Args a(fn);
            a.finite(q + 4 * i, 4, "q").finite(p + 4 * i, 4, "p");
            if (!a) return a.status;
            return a.commit(
                Out(out + 4 * i, compose(Quat::load(q + 4 * i), Quat::load(p + 4 * i))));
        });
    });
}

QC_API qc_status qc_compose_1n(size_t n, const double q[4], const double* p, double* out,
                               size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {p, "p"}, {out, "out"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad,
                        {in_1(q, "q", 4), in_n(p, "p", 4), out_n(out, "out", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.compose_1n, K.width, q, p, out, [&](std::size_t i) {
            Args a(fn);
            a.finite(q, 4, "q").finite(p + 4 * i, 4, "p");
            if (!a) return a.status;
            return a.commit(Out(out + 4 * i, compose(Quat::load(q), Quat::load(p + 4 * i))));
        });
    });
}

QC_API qc_status qc_compose_n1(size_t n, const double* q, const double p[4], double* out,
                               size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {p, "p"}, {out, "out"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad,
                        {in_n(q, "q", 4), in_1(p, "p", 4), out_n(out, "out", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.compose_n1, K.width, q, p, out, [&](std::size_t i) {
            Args a(fn);
            a.finite(q + 4 * i, 4, "q").finite(p, 4, "p");
            if (!a) return a.status;
            return a.commit(Out(out + 4 * i, compose(Quat::load(q + 4 * i), Quat::load(p))));
        });
    });
}

QC_API qc_status qc_between_n(size_t n, const double* q1, const double* q2, double* out,
                              size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q1, "q1"}, {q2, "q2"}, {out, "out"}}, &st))
            return st;
        if (overlapping(fn, n, first_bad, n_bad,
                        {in_n(q1, "q1", 4), in_n(q2, "q2", 4), out_n(out, "out", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.between_nn, K.width, q1, q2, out,
                   [&](std::size_t i) { return qc_between(q1 + 4 * i, q2 + 4 * i, out + 4 * i); });
    });
}

QC_API qc_status qc_inverse_n(size_t n, const double* q, double* out, size_t* first_bad,
                              size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {out, "out"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(out, "out", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.inverse_n, K.width, q, nullptr, out,
                   [&](std::size_t i) {
                       Args a(fn);
                       Quat x;
                       a.finite(q + 4 * i, 4, "q").nonzero(q + 4 * i, "q", x);
                       if (!a) return a.status;
                       return a.commit(Out(out + 4 * i, inverse(x)));
                   });
    });
}

QC_API qc_status qc_normalize_n(size_t n, const double* q, double* out, size_t* first_bad,
                                size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {out, "out"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(out, "out", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.normalize_n, K.width, q, nullptr, out,
                   [&](std::size_t i) {
                       Args a(fn);
                       Quat x;
                       a.finite(q + 4 * i, 4, "q").nonzero(q + 4 * i, "q", x);
                       if (!a) return a.status;
                       return a.commit(Out(out + 4 * i, normalized(x)));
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
        if (overlapping(
                fn, n, first_bad, n_bad,
                {BQ ? in_1(q, "q", 4) : in_n(q, "q", 4), in_n(v, "v", 3), out_n(out, "out", 3)},
                &st))
            return st;
        const batch::Kernels& K = batch::active();
        const Kernel k = INV ? (BQ ? K.rotinv_1n : K.rotinv_nn) : (BQ ? K.rotate_1n : K.rotate_nn);
        return run(fn, n, first_bad, n_bad, k, K.width, q, v, out, [&](std::size_t i) {
            const double* qi = BQ ? q : q + 4 * i;
            Args a(fn);
            Quat x;
            a.finite(qi, 4, "q").finite(v + 3 * i, 3, "v").unit(qi, "q", x);
            if (!a) return a.status;
            const Vec3 u = load3(v + 3 * i);
            return a.commit(Out(out + 3 * i, INV ? rotate_inverse(x, u) : rotate(x, u)));
        });
    });
}
}  // namespace
extern "C" {

QC_API qc_status qc_rotate_n(size_t n, const double* q, const double* v, double* out,
                             size_t* first_bad, size_t* n_bad) {
    return rotate_common<false, false>(__func__, n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_rotate_1n(size_t n, const double q[4], const double* v, double* out,
                              size_t* first_bad, size_t* n_bad) {
    return rotate_common<true, false>(__func__, n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_rotate_inverse_n(size_t n, const double* q, const double* v, double* out,
                                     size_t* first_bad, size_t* n_bad) {
    return rotate_common<false, true>(__func__, n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_rotate_inverse_1n(size_t n, const double q[4], const double* v, double* out,
                                      size_t* first_bad, size_t* n_bad) {
    return rotate_common<true, true>(__func__, n, q, v, out, first_bad, n_bad);
}

// ---- maps between the group, its tangent space and matrices ---------------------------------

QC_API qc_status qc_expmap_n(size_t n, const double* v, double* q, size_t* first_bad,
                             size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{v, "v"}, {q, "q"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad, {in_n(v, "v", 3), out_n(q, "q", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.expmap_n, K.width, v, nullptr, q, [&](std::size_t i) {
            Args a(fn);
            a.finite(v + 3 * i, 3, "v");
            if (!a) return a.status;
            return a.commit(Out(q + 4 * i, expmap(load3(v + 3 * i))));
        });
    });
}

QC_API qc_status qc_logmap_n(size_t n, const double* q, double* v, size_t* first_bad,
                             size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {v, "v"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(v, "v", 3)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.logmap_n, K.width, q, nullptr, v, [&](std::size_t i) {
            Args a(fn);
            Quat x;
            a.finite(q + 4 * i, 4, "q").unit(q + 4 * i, "q", x);
            if (!a) return a.status;
            return a.commit(Out(v + 3 * i, logmap(x)));
        });
    });
}

QC_API qc_status qc_to_matrix_n(size_t n, const double* q, double* R, size_t* first_bad,
                                size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {R, "R"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(R, "R", 9)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.to_matrix_n, K.width, q, nullptr, R,
                   [&](std::size_t i) {
                       Args a(fn);
                       Quat x;
                       a.finite(q + 4 * i, 4, "q").unit(q + 4 * i, "q", x);
                       if (!a) return a.status;
                       return a.commit(Out(R + 9 * i, to_matrix(x)));
                   });
    });
}

QC_API qc_status qc_from_matrix_n(size_t n, const double* R, double* q, size_t* first_bad,
                                  size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{R, "R"}, {q, "q"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad, {in_n(R, "R", 9), out_n(q, "q", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.from_matrix_n, K.width, R, nullptr, q,
                   [&](std::size_t i) {
                       Args a(fn);
                       Mat3 M;
                       a.finite(R + 9 * i, 9, "R").rotation(R + 9 * i, "R", M);
                       if (!a) return a.status;
                       return a.commit(Out(q + 4 * i, from_matrix(M)));
                   });
    });
}

// ---- circle operators, SLERP, Jacobians: the single-element functions themselves ------------
// Each element the kernel does not take is one call of the single-element entry point (which
// holds the checks and conventions, e.g. q/|q| for inputs off the unit sphere by more than
// rounding); the kernels apply the same per lane.

QC_API qc_status qc_boxplus_n(size_t n, const double* q, const double* v, double* out,
                              size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {v, "v"}, {out, "out"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad,
                        {in_n(q, "q", 4), in_n(v, "v", 3), out_n(out, "out", 4)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.boxplus_n, K.width, q, v, out,
                   [&](std::size_t i) { return qc_boxplus(q + 4 * i, v + 3 * i, out + 4 * i); });
    });
}

QC_API qc_status qc_boxminus_n(size_t n, const double* q, const double* p, double* out,
                               size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {p, "p"}, {out, "out"}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad,
                        {in_n(q, "q", 4), in_n(p, "p", 4), out_n(out, "out", 3)}, &st))
            return st;
        const batch::Kernels& K = batch::active();
        return run(fn, n, first_bad, n_bad, K.boxminus_n, K.width, q, p, out,
                   [&](std::size_t i) { return qc_boxminus(q + 4 * i, p + 4 * i, out + 3 * i); });
    });
}

}  // extern "C"
namespace {
qc_status slerp_common(const char* fn, size_t n, const double* q1, const double* q2,
                       const double* eta, double eta1, double* out, size_t* first_bad,
                       size_t* n_bad) {
    const batch::Kernels& K = batch::active();
    return slerp_batch(fn, n, q1, q2, eta, eta1, out, first_bad, n_bad, K.slerp_n, K.width,
                       qc_slerp);
}

// The Jacobian pairs: F(a_i, b_i, J1_i or NULL, J2_i or NULL).
template <class F>
qc_status jacobian_common(const char* fn, size_t n, const double* a, const char* na, int wa,
                          const double* b, const char* nb, int wb, double* J1, double* J2,
                          const char* nJ1, const char* nJ2, const char* names, size_t* first_bad,
                          size_t* n_bad, F f) {
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{a, na}, {b, nb}}, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad,
                        {in_n(a, na, wa), in_n(b, nb, wb), out_n(J1, nJ1, 9), out_n(J2, nJ2, 9)},
                        &st))
            return st;
        if (no_output(fn, J1, J2, names, &st, n, first_bad, n_bad)) return st;
        return run_scalar(fn, n, first_bad, n_bad, [&](std::size_t i) {
            return f(a + wa * i, b + wb * i, row9(J1, i), row9(J2, i));
        });
    });
}

// qc_slerp_j_n and qc_pow_unit_j_n: a (n x 4), b (n x 4, or none for pow), the scalar s and out
// required; the Jacobians (n x 9) and the derivative by s (n x 3) optional. Whole valid blocks
// through the kernel k, every other element through elem(i), the single-element qc_<op>_j.
template <class Elem>
qc_status scalar_jacobian_batch(const char* fn, size_t n, JArg a, JArg b, JArg s, double* out,
                                double* J1, const char* n1, double* J2, const char* n2, double* d,
                                const char* nd, batch::SJKernel k, std::size_t width,
                                size_t* first_bad, size_t* n_bad, Elem&& elem) {
    return guard(fn, [&] {
        qc_status st;
        const bool unary = b.w == 0;
        if (precheck(fn, n, first_bad, n_bad,
                     {{a.p, a.name},
                      {unary ? a.p : b.p, unary ? a.name : b.name},
                      {s.p, s.name},
                      {out, "out"}},
                     &st))
            return st;
        if (overlapping(fn, n, first_bad, n_bad,
                        {in_n(a.p, a.name, a.w), in_n(unary ? nullptr : b.p, b.name, 4),
                         in_n(s.p, s.name, 1), out_n(out, "out", 4), out_n(J1, n1, 9),
                         out_n(J2, n2, 9), out_n(d, nd, 3)},
                        &st))
            return st;
        return run_blocks(
            fn, n, first_bad, n_bad, k != nullptr, width,
            [&](std::size_t i) { return k(i, n, a.p, b.p, s.p, out, J1, J2, d); }, elem);
    });
}

}  // namespace
extern "C" {

QC_API qc_status qc_slerp_n(size_t n, const double* q1, const double* q2, const double* eta,
                            double* out, size_t* first_bad, size_t* n_bad) {
    if (n > 0 && eta == nullptr) return null_eta(__func__, n, first_bad, n_bad);
    return slerp_common(__func__, n, q1, q2, eta, 0.0, out, first_bad, n_bad);
}

QC_API qc_status qc_slerp_n_scalar(size_t n, const double* q1, const double* q2, double eta,
                                   double* out, size_t* first_bad, size_t* n_bad) {
    return slerp_common(__func__, n, q1, q2, nullptr, eta, out, first_bad, n_bad);
}

// ---- Jacobians (eq. 67): qc_jacobian_* per element ------------------------------------------

QC_API qc_status qc_jacobian_compose_n(size_t n, const double* q1, const double* q2, double* J1,
                                       double* J2, size_t* first_bad, size_t* n_bad) {
    return jacobian_common(__func__, n, q1, "q1", 4, q2, "q2", 4, J1, J2, "J1", "J2", "'J1', 'J2'",
                           first_bad, n_bad, qc_jacobian_compose);
}

QC_API qc_status qc_jacobian_rotate_n(size_t n, const double* q, const double* v, double* Jq,
                                      double* Jv, size_t* first_bad, size_t* n_bad) {
    return jacobian_common(__func__, n, q, "q", 4, v, "v", 3, Jq, Jv, "Jq", "Jv", "'Jq', 'Jv'",
                           first_bad, n_bad, qc_jacobian_rotate);
}

QC_API qc_status qc_jacobian_boxplus_n(size_t n, const double* q, const double* v, double* Jq,
                                       double* Jv, size_t* first_bad, size_t* n_bad) {
    return jacobian_common(__func__, n, q, "q", 4, v, "v", 3, Jq, Jv, "Jq", "Jv", "'Jq', 'Jv'",
                           first_bad, n_bad, qc_jacobian_boxplus);
}

QC_API qc_status qc_jacobian_boxminus_n(size_t n, const double* q, const double* p, double* Jq,
                                        double* Jp, size_t* first_bad, size_t* n_bad) {
    return jacobian_common(__func__, n, q, "q", 4, p, "p", 4, Jq, Jp, "Jq", "Jp", "'Jq', 'Jp'",
                           first_bad, n_bad, qc_jacobian_boxminus);
}

// ---- value and Jacobians (eq. 67): qc_<op>_j per element, SIMD kernels on whole blocks -----

#define QC_JN2(op, slot, A, wa, B, wb, wo, nJ1, nJ2)                                            \
    QC_API qc_status qc_##op##_j_n(size_t n, const double* a, const double* b, double* out,     \
                                   double* J1, double* J2, size_t* first_bad, size_t* n_bad) {  \
        const batch::Kernels& K = batch::active();                                              \
        return jacobian_batch(__func__, n, {a, A, wa}, {b, B, wb}, out, "out", wo, J1, nJ1, J2, \
                              nJ2, K.slot, K.width, first_bad, n_bad, [&](std::size_t i) {      \
                                  return qc_##op##_j(a + wa * i, b + wb * i, out + wo * i,      \
                                                     row9(J1, i), row9(J2, i));                 \
                              });                                                               \
    }
#define QC_JN1(op, slot, A, wa, wo, OUT, nJ)                                                       \
    QC_API qc_status qc_##op##_j_n(size_t n, const double* a, double* out, double* J,              \
                                   size_t* first_bad, size_t* n_bad) {                             \
        const batch::Kernels& K = batch::active();                                                 \
        return jacobian_batch(__func__, n, {a, A, wa}, {nullptr, "", 0}, out, OUT, wo, J, nJ,      \
                              nullptr, "", K.slot, K.width, first_bad, n_bad, [&](std::size_t i) { \
                                  return qc_##op##_j(a + wa * i, out + wo * i, row9(J, i));        \
                              });                                                                  \
    }

QC_JN2(compose, compose_j_n, "q1", 4, "q2", 4, 4, "J_q1", "J_q2")
QC_JN2(between, between_j_n, "q1", 4, "q2", 4, 4, "J_q1", "J_q2")
QC_JN2(rotate, rotate_j_n, "q", 4, "v", 3, 3, "J_q", "J_v")
QC_JN2(rotate_inverse, rotinv_j_n, "q", 4, "v", 3, 3, "J_q", "J_v")
QC_JN2(boxplus, boxplus_j_n, "q", 4, "v", 3, 4, "J_q", "J_v")
QC_JN2(boxminus, boxminus_j_n, "q", 4, "p", 4, 3, "J_q", "J_p")
QC_JN1(inverse, inverse_j_n, "q", 4, 4, "out", "J_q")
QC_JN1(expmap, expmap_j_n, "v", 3, 4, "q", "J_v")
QC_JN1(logmap, logmap_j_n, "q", 4, 3, "v", "J_q")

#undef QC_JN2
#undef QC_JN1

QC_API qc_status qc_slerp_j_n(size_t n, const double* q1, const double* q2, const double* eta,
                              double* out, double* J_q1, double* J_q2, double* d_eta,
                              size_t* first_bad, size_t* n_bad) {
    const batch::Kernels& K = batch::active();
    return scalar_jacobian_batch(
        __func__, n, {q1, "q1", 4}, {q2, "q2", 4}, {eta, "eta", 1}, out, J_q1, "J_q1", J_q2, "J_q2",
        d_eta, "d_eta", K.slerp_j_n, K.width, first_bad, n_bad, [&](std::size_t i) {
            return qc_slerp_j(q1 + 4 * i, q2 + 4 * i, eta[i], out + 4 * i, row9(J_q1, i),
                              row9(J_q2, i), row3(d_eta, i));
        });
}

QC_API qc_status qc_pow_unit_j_n(size_t n, const double* q, const double* t, double* out,
                                 double* J_q, double* d_t, size_t* first_bad, size_t* n_bad) {
    const batch::Kernels& K = batch::active();
    return scalar_jacobian_batch(
        __func__, n, {q, "q", 4}, {nullptr, "", 0}, {t, "t", 1}, out, J_q, "J_q", nullptr, "", d_t,
        "d_t", K.pow_unit_j_n, K.width, first_bad, n_bad, [&](std::size_t i) {
            return qc_pow_unit_j(q + 4 * i, t[i], out + 4 * i, row9(J_q, i), row3(d_t, i));
        });
}

// ---- dispatch -------------------------------------------------------------------------------

QC_API qc_status qc_batch_set_dispatch(const char* name) {
    return entry(__func__, [&](Args& a) {
        a.ptr(name, "name");
        if (!a) return a.status;
        bool unknown = false;
        if (batch::select(name, &unknown)) return QC_OK;
        if (unknown)
            return a
                .fail_with(QC_ERR_INVALID_ARGUMENT,
                           "argument 'name' = \"%.40s\" is not portable, avx2, avx512 or auto",
                           name)
                .status;
        return a
            .fail_with(QC_ERR_INVALID_ARGUMENT, "path \"%s\" is not supported by this CPU or build",
                       name)
            .status;
    });
}

QC_API const char* qc_batch_dispatch_name(void) { return batch::active().name; }

QC_API qc_status qc_batch_dispatch_supported(const char* name, int32_t* out) {
    return entry(__func__, [&](Args& a) {
        a.ptr(name, "name").ptr(out, "out");
        if (!a) return a.status;
        bool unknown = false;
        const bool ok = batch::supported(name, &unknown);
        if (unknown)
            return a
                .fail_with(QC_ERR_INVALID_ARGUMENT,
                           "argument 'name' = \"%.40s\" is not portable, avx2, avx512 or auto",
                           name)
                .status;
        *out = ok ? 1 : 0;
        return QC_OK;
    });
}

}  // extern "C"

// ---- The element loop of the array functions of other files (elements.hpp) ---------------------
namespace quatcalc {
namespace capi {
qc_status run_elements(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                       std::initializer_list<Span> arrays, ElementFn elem, void* ctx) {
    qc_status st;
    if (precheck(fn, n, first_bad, n_bad, arrays, &st)) return st;
    if (overlapping(fn, n, first_bad, n_bad, arrays, &st)) return st;
    return run_scalar(fn, n, first_bad, n_bad, [&](std::size_t i) { return elem(ctx, i); });
}
}  // namespace capi
}  // namespace quatcalc

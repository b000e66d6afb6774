// SPDX-License-Identifier: MIT
// extern "C" entry points of the fast tier (qc_fast_*): the same checks, statuses and batch
// contract as the accurate functions, the plain-double formulas of src/lanes/fast.hpp at
// width 1, and the fast kernel table for whole blocks. Each single-element function first
// tries the lanes form's own mask (what a kernel would store) on a quick path (quick_entry)
// and only runs the argument checks, for their status and message, when it declines: valid
// calls pay for the checks of that mask alone. The value-and-Jacobian forms likewise, with the
// checks of the accurate qc_compose_j / qc_rotate_j.
#include <cmath>

#include "../batch/fast_table.hpp"
#include "../core/algebra.hpp"
#include "../core/circle.hpp"
#include "../core/jacobians.hpp"
#include "../core/rotation.hpp"
#include "../lanes/fast.hpp"
#include "../lanes/fast_circle.hpp"
#include "../lanes/fast_jacobians.hpp"
#include "../lanes/fast_rotation.hpp"
#include "batch_entry.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;
using namespace quatcalc::capi::batch_entry;
using quatcalc::lanes::Scalar;

namespace {

// Writes the n values of o to dst when all are finite, else QC_ERR_OVERFLOW and nothing
// written.
qc_status put(Args& a, double* dst, const double* o, int n) {
    if (n == 3) return a.commit(Out(dst, Vec3(o[0], o[1], o[2])));
    if (n == 4) return a.commit(Out(dst, Quat::load(o)));
    return a.commit(Out(dst, Mat3(Eigen::Map<const Mat3>(o))));
}

inline void copy(double* dst, const double* o, int n) {
    for (int i = 0; i < n; ++i) dst[i] = o[i];
}

template <bool INV>
qc_status fast_rotate_one(const char* fn, const double* q, const double* v, double* out) {
    auto quick = [&]() noexcept {
        double o[3];
        if (q == nullptr || v == nullptr || out == nullptr ||
            !lanes::fast_rotate_checked<Scalar, INV>(q, v, o))
            return false;
        copy(out, o, 3);
        return true;
    };
    return quick_entry(fn, quick, [=](Args& a) {
        a.ptr(q, "q").ptr(v, "v").ptr(out, "out");
        if (!a) return a.status;
        double o[3];
        Quat x;
        a.finite(q, 4, "q").finite(v, 3, "v").unit(q, "q", x);
        if (!a) return a.status;
        lanes::fast_rotate<Scalar, INV>(q, v, o);
        return put(a, out, o, 3);
    });
}

// The rotate family's batch forms; BQ: one q for every element, applied through its matrix.
template <bool BQ, bool INV>
qc_status fast_rotate_common(const char* fn, size_t n, const double* q, const double* v,
                             double* out, size_t* first_bad, size_t* n_bad) {
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, {{q, "q"}, {v, "v"}, {out, "out"}}, &st)) return st;
        if (overlapping(
                fn, n, first_bad, n_bad,
                {BQ ? in_1(q, "q", 4) : in_n(q, "q", 4), in_n(v, "v", 3), out_n(out, "out", 3)},
                &st))
            return st;
        const batch::fast::Kernels& K = batch::fast::active();
        auto single = [&](std::size_t i) {
            return fast_rotate_one<INV>(fn, BQ ? q : q + 4 * i, v + 3 * i, out + 3 * i);
        };
        if (!BQ) {
            return run(fn, n, first_bad, n_bad, INV ? K.rotinv_nn : K.rotate_nn, K.width, q, v, out,
                       single);
        }
        Args c(fn);
        Quat x;
        c.finite(q, 4, "q").unit(q, "q", x);
        if (!c) return run_scalar(fn, n, first_bad, n_bad, single);  // every element fails
        double R[9];
        lanes::fast_to_matrix<Scalar>(q, R);
        return run(fn, n, first_bad, n_bad, INV ? K.applyt_1n : K.apply_1n, K.width, R, v, out,
                   [&](std::size_t i) {
                       Args a(fn);
                       a.finite(v + 3 * i, 3, "v");
                       if (!a) return a.status;
                       double o[3];
                       lanes::fast_apply<Scalar, INV>(R, v + 3 * i, o);
                       return put(a, out + 3 * i, o, 3);
                   });
    });
}

// ---- the value-and-Jacobian forms (src/lanes/fast_jacobians.hpp) ---------------------------

// The value (n doubles) and the Jacobians asked for, written by the quick path.
inline void write(double* out, const double* o, int n, double* J1, const double* P, double* J2,
                  const double* Q) {
    copy(out, o, n);
    if (J1 != nullptr) copy(J1, P, 9);
    if (J2 != nullptr) copy(J2, Q, 9);
}

// The lanes forms at width 1: quick (-> mask) and full.
using JForm = bool (*)(const double*, const double*, double*, double*, double*);
bool compose_j_quick(const double* a, const double* b, double* o, double* P, double* Q) {
    return lanes::fast_compose_j_checked<Scalar>(a, b, o, P, Q);
}
bool compose_j_full(const double* a, const double* b, double* o, double* P, double* Q) {
    lanes::fast_compose_j<Scalar>(a, b, o, P, Q);
    return true;
}
bool rotate_j_quick(const double* a, const double* b, double* o, double* P, double* Q) {
    return lanes::fast_rotate_j_checked<Scalar>(a, b, o, P, Q);
}
bool rotate_j_full(const double* a, const double* b, double* o, double* P, double* Q) {
    lanes::fast_rotate_j<Scalar>(a, b, o, P, Q);
    return true;
}

// f: the quick form, full: the full form; N: doubles of the value (4: a quaternion).
template <int N, JForm f, JForm full>
qc_status fast_j(const char* fn, const double* a, const char* na, const double* b, int nb,
                 const char* nbn, double* out, double* J1, double* J2) {
    auto quick = [&]() noexcept {
        double o[4], P[9], Q[9];
        if (a == nullptr || b == nullptr || out == nullptr || !f(a, b, o, P, Q)) return false;
        write(out, o, N, J1, P, J2, Q);
        return true;
    };
    return quick_entry(fn, quick, [=](Args& g) {
        g.ptr(a, na).ptr(b, nbn).ptr(out, "out");
        if (!g) return g.status;
        Quat x, y;
        g.finite(a, 4, na).finite(b, nb, nbn).unit(a, na, x);
        if (nb == 4) g.unit(b, nbn, y);
        if (!g) return g.status;
        double o[4], P[9], Q[9];
        full(a, b, o, P, Q);
        const Mat3 A = Eigen::Map<const Mat3>(P), B = Eigen::Map<const Mat3>(Q);
        const Vec3 v3(o[0], o[1], o[2]);  // (an Out of a vector refers to it)
        const Out value = N == 4 ? Out(out, Quat::load(o)) : Out(out, v3);
        return g.commit(value, Out(J1, A), Out(J2, B));
    });
}

}  // namespace

extern "C" {

// ---- single elements ------------------------------------------------------------------------

QC_API qc_status qc_fast_compose(const double q[4], const double p[4], double out[4]) {
    auto quick = [&]() noexcept {
        if (q == nullptr || p == nullptr || out == nullptr) return false;
        // the dispatch path's one-vector form when it has one
        if (const auto one = batch::fast::active().compose_one) return one(q, p, out);
        double o[4];
        if (!lanes::fast_compose_checked<Scalar>(q, p, o)) return false;
        copy(out, o, 4);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out").finite(q, 4, "q").finite(p, 4, "p");
        if (!a) return a.status;
        double o[4];
        lanes::fast_compose<Scalar>(q, p, o);
        return put(a, out, o, 4);
    });
}

QC_API qc_status qc_fast_between(const double q1[4], const double q2[4], double out[4]) {
    auto quick = [&]() noexcept {
        double o[4];
        if (q1 == nullptr || q2 == nullptr || out == nullptr ||
            !lanes::fast_between_checked<Scalar>(q1, q2, o))
            return false;
        copy(out, o, 4);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        a.ptr(q1, "q1").ptr(q2, "q2").ptr(out, "out");
        if (!a) return a.status;
        double o[4];
        Quat x, y;
        a.finite(q1, 4, "q1").finite(q2, 4, "q2").unit(q1, "q1", x).unit(q2, "q2", y);
        if (!a) return a.status;
        lanes::fast_between<Scalar>(q1, q2, o);
        return put(a, out, o, 4);
    });
}

QC_API qc_status qc_fast_rotate(const double q[4], const double v[3], double out[3]) {
    return fast_rotate_one<false>(__func__, q, v, out);
}

QC_API qc_status qc_fast_rotate_inverse(const double q[4], const double v[3], double out[3]) {
    return fast_rotate_one<true>(__func__, q, v, out);
}

QC_API qc_status qc_fast_to_matrix(const double q[4], double R[9]) {
    auto quick = [&]() noexcept {
        double o[9];
        if (q == nullptr || R == nullptr || !lanes::fast_to_matrix_checked<Scalar>(q, o))
            return false;
        copy(R, o, 9);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        a.ptr(q, "q").ptr(R, "R");
        if (!a) return a.status;
        double o[9];
        Quat x;
        a.finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        lanes::fast_to_matrix<Scalar>(q, o);
        return put(a, R, o, 9);
    });
}

QC_API qc_status qc_fast_normalize(const double q[4], double out[4]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").nonzero(q, "q", x);
        if (!a) return a.status;
        if (!lanes::fast_normalize_direct<Scalar>(q)) return a.commit(Out(out, normalized(x)));
        double o[4];
        lanes::fast_normalize<Scalar>(q, o);
        return put(a, out, o, 4);
    });
}

// ---- batch forms ----------------------------------------------------------------------------

QC_API qc_status qc_fast_compose_n(size_t n, const double* q, const double* p, double* out,
                                   size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(
        __func__, n, first_bad, n_bad, {in_n(q, "q", 4), in_n(p, "p", 4), out_n(out, "out", 4)},
        K.compose_nn, K.width, q, p, out,
        [&](std::size_t i) { return qc_fast_compose(q + 4 * i, p + 4 * i, out + 4 * i); });
}

QC_API qc_status qc_fast_compose_1n(size_t n, const double q[4], const double* p, double* out,
                                    size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(__func__, n, first_bad, n_bad,
                      {in_1(q, "q", 4), in_n(p, "p", 4), out_n(out, "out", 4)}, K.compose_1n,
                      K.width, q, p, out,
                      [&](std::size_t i) { return qc_fast_compose(q, p + 4 * i, out + 4 * i); });
}

QC_API qc_status qc_fast_compose_n1(size_t n, const double* q, const double p[4], double* out,
                                    size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(__func__, n, first_bad, n_bad,
                      {in_n(q, "q", 4), in_1(p, "p", 4), out_n(out, "out", 4)}, K.compose_n1,
                      K.width, q, p, out,
                      [&](std::size_t i) { return qc_fast_compose(q + 4 * i, p, out + 4 * i); });
}

QC_API qc_status qc_fast_between_n(size_t n, const double* q1, const double* q2, double* out,
                                   size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(
        __func__, n, first_bad, n_bad, {in_n(q1, "q1", 4), in_n(q2, "q2", 4), out_n(out, "out", 4)},
        K.between_nn, K.width, q1, q2, out,
        [&](std::size_t i) { return qc_fast_between(q1 + 4 * i, q2 + 4 * i, out + 4 * i); });
}

QC_API qc_status qc_fast_rotate_n(size_t n, const double* q, const double* v, double* out,
                                  size_t* first_bad, size_t* n_bad) {
    return fast_rotate_common<false, false>(__func__, n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_fast_rotate_1n(size_t n, const double q[4], const double* v, double* out,
                                   size_t* first_bad, size_t* n_bad) {
    return fast_rotate_common<true, false>(__func__, n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_fast_rotate_inverse_n(size_t n, const double* q, const double* v, double* out,
                                          size_t* first_bad, size_t* n_bad) {
    return fast_rotate_common<false, true>(__func__, n, q, v, out, first_bad, n_bad);
}
QC_API qc_status qc_fast_rotate_inverse_1n(size_t n, const double q[4], const double* v,
                                           double* out, size_t* first_bad, size_t* n_bad) {
    return fast_rotate_common<true, true>(__func__, n, q, v, out, first_bad, n_bad);
}

QC_API qc_status qc_fast_to_matrix_n(size_t n, const double* q, double* R, size_t* first_bad,
                                     size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(__func__, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(R, "R", 9)},
                      K.to_matrix_n, K.width, q, nullptr, R,
                      [&](std::size_t i) { return qc_fast_to_matrix(q + 4 * i, R + 9 * i); });
}

QC_API qc_status qc_fast_normalize_n(size_t n, const double* q, double* out, size_t* first_bad,
                                     size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(__func__, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(out, "out", 4)},
                      K.normalize_n, K.width, q, nullptr, out,
                      [&](std::size_t i) { return qc_fast_normalize(q + 4 * i, out + 4 * i); });
}

// ---- value and Jacobians -------------------------------------------------------------------

QC_API qc_status qc_fast_compose_j(const double q1[4], const double q2[4], double out[4],
                                   double J_q1[9], double J_q2[9]) {
    return fast_j<4, compose_j_quick, compose_j_full>(__func__, q1, "q1", q2, 4, "q2", out, J_q1,
                                                      J_q2);
}

QC_API qc_status qc_fast_rotate_j(const double q[4], const double v[3], double out[3],
                                  double J_q[9], double J_v[9]) {
    return fast_j<3, rotate_j_quick, rotate_j_full>(__func__, q, "q", v, 3, "v", out, J_q, J_v);
}

QC_API qc_status qc_fast_compose_j_n(size_t n, const double* q1, const double* q2, double* out,
                                     double* J_q1, double* J_q2, size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return jacobian_batch(__func__, n, {q1, "q1", 4}, {q2, "q2", 4}, out, "out", 4, J_q1, "J_q1",
                          J_q2, "J_q2", K.compose_j_nn, K.width, first_bad, n_bad,
                          [&](std::size_t i) {
                              return qc_fast_compose_j(q1 + 4 * i, q2 + 4 * i, out + 4 * i,
                                                       row9(J_q1, i), row9(J_q2, i));
                          });
}

QC_API qc_status qc_fast_rotate_j_n(size_t n, const double* q, const double* v, double* out,
                                    double* J_q, double* J_v, size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return jacobian_batch(__func__, n, {q, "q", 4}, {v, "v", 3}, out, "out", 3, J_q, "J_q", J_v,
                          "J_v", K.rotate_j_nn, K.width, first_bad, n_bad, [&](std::size_t i) {
                              return qc_fast_rotate_j(q + 4 * i, v + 3 * i, out + 3 * i,
                                                      row9(J_q, i), row9(J_v, i));
                          });
}

// ---- the circle functions (src/lanes/fast_circle.hpp) ----------------------------------------
// Beyond the range of the fast formulas (|v_i| >= kTrigMax in Exp and (+)) the accurate
// function's formula, so that every finite input still has its result.

QC_API qc_status qc_fast_expmap(const double v[3], double q[4]) {
    auto quick = [&]() noexcept {
        double o[4];
        if (v == nullptr || q == nullptr || !lanes::fast_expmap_checked<Scalar>(v, o)) return false;
        copy(q, o, 4);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        a.ptr(v, "v").ptr(q, "q").finite(v, 3, "v");
        if (!a) return a.status;
        if (!(lanes::max_abs<Scalar, 3>(v) < lanes::kTrigMax))
            return a.commit(Out(q, expmap(load3(v))));
        double o[4];
        lanes::fast_expmap<Scalar>(v, o);
        return put(a, q, o, 4);
    });
}

QC_API qc_status qc_fast_logmap(const double q[4], double v[3]) {
    auto quick = [&]() noexcept {
        double o[3];
        if (q == nullptr || v == nullptr || !lanes::fast_logmap_checked<Scalar>(q, o)) return false;
        copy(v, o, 3);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(v, "v").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        double o[3];
        lanes::fast_logmap<Scalar>(q, o);
        return put(a, v, o, 3);
    });
}

QC_API qc_status qc_fast_boxplus(const double q[4], const double v[3], double out[4]) {
    auto quick = [&]() noexcept {
        double o[4];
        if (q == nullptr || v == nullptr || out == nullptr ||
            !lanes::fast_boxplus_checked<Scalar>(q, v, o))
            return false;
        copy(out, o, 4);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(v, "v").ptr(out, "out").finite(q, 4, "q").finite(v, 3, "v");
        a.unit(q, "q", x);
        if (!a) return a.status;
        if (!(lanes::max_abs<Scalar, 3>(v) < lanes::kTrigMax))
            return a.commit(Out(out, boxplus(as_rotation(x), load3(v))));
        double o[4];
        lanes::fast_boxplus<Scalar>(q, v, o);
        return put(a, out, o, 4);
    });
}

QC_API qc_status qc_fast_boxminus(const double q[4], const double p[4], double out[3]) {
    auto quick = [&]() noexcept {
        double o[3];
        if (q == nullptr || p == nullptr || out == nullptr ||
            !lanes::fast_boxminus_checked<Scalar>(q, p, o))
            return false;
        copy(out, o, 3);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x, y;
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out").finite(q, 4, "q").finite(p, 4, "p");
        a.unit(q, "q", x).unit(p, "p", y);
        if (!a) return a.status;
        double o[3];
        lanes::fast_boxminus<Scalar>(q, p, o);
        return put(a, out, o, 3);
    });
}

QC_API qc_status qc_fast_expmap_n(size_t n, const double* v, double* q, size_t* first_bad,
                                  size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(__func__, n, first_bad, n_bad, {in_n(v, "v", 3), out_n(q, "q", 4)},
                      K.expmap_n, K.width, v, nullptr, q,
                      [&](std::size_t i) { return qc_fast_expmap(v + 3 * i, q + 4 * i); });
}

QC_API qc_status qc_fast_logmap_n(size_t n, const double* q, double* v, size_t* first_bad,
                                  size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(__func__, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(v, "v", 3)},
                      K.logmap_n, K.width, q, nullptr, v,
                      [&](std::size_t i) { return qc_fast_logmap(q + 4 * i, v + 3 * i); });
}

QC_API qc_status qc_fast_boxplus_n(size_t n, const double* q, const double* v, double* out,
                                   size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(
        __func__, n, first_bad, n_bad, {in_n(q, "q", 4), in_n(v, "v", 3), out_n(out, "out", 4)},
        K.boxplus_n, K.width, q, v, out,
        [&](std::size_t i) { return qc_fast_boxplus(q + 4 * i, v + 3 * i, out + 4 * i); });
}

QC_API qc_status qc_fast_boxminus_n(size_t n, const double* q, const double* p, double* out,
                                    size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(
        __func__, n, first_bad, n_bad, {in_n(q, "q", 4), in_n(p, "p", 4), out_n(out, "out", 3)},
        K.boxminus_n, K.width, q, p, out,
        [&](std::size_t i) { return qc_fast_boxminus(q + 4 * i, p + 4 * i, out + 3 * i); });
}

QC_API qc_status qc_fast_slerp(const double q1[4], const double q2[4], double eta, double out[4]) {
    auto quick = [&]() noexcept {
        double o[4];
        if (q1 == nullptr || q2 == nullptr || out == nullptr ||
            !lanes::fast_slerp_checked<Scalar>(q1, q2, eta, o))
            return false;
        copy(out, o, 4);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x, y;
        a.ptr(q1, "q1").ptr(q2, "q2").ptr(out, "out");
        if (!a) return a.status;
        a.finite(q1, 4, "q1").finite(q2, 4, "q2").finite(eta, "eta");
        a.unit(q1, "q1", x).unit(q2, "q2", y);
        if (!a) return a.status;
        if (!(std::fabs(eta) < lanes::kFastEtaMax)) {
            const Quat r1 = as_rotation(x), r2 = as_rotation(y);
            return a.commit(Out(out, slerp_given(r1, r2, eta, boxminus(r2, r1))));
        }
        double o[4];
        lanes::fast_slerp<Scalar>(q1, q2, eta, o);
        return put(a, out, o, 4);
    });
}

QC_API qc_status qc_fast_slerp_n(size_t n, const double* q1, const double* q2, const double* eta,
                                 double* out, size_t* first_bad, size_t* n_bad) {
    if (n > 0 && eta == nullptr) return null_eta(__func__, n, first_bad, n_bad);
    const batch::fast::Kernels& K = batch::fast::active();
    return slerp_batch(__func__, n, q1, q2, eta, 0.0, out, first_bad, n_bad, K.slerp_n, K.width,
                       qc_fast_slerp);
}

QC_API qc_status qc_fast_slerp_n_scalar(size_t n, const double* q1, const double* q2, double eta,
                                        double* out, size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return slerp_batch(__func__, n, q1, q2, nullptr, eta, out, first_bad, n_bad, K.slerp_n, K.width,
                       qc_fast_slerp);
}

// ---- rotations from matrices ----------------------------------------------------------------

QC_API qc_status qc_fast_from_matrix(const double R[9], double q[4]) {
    auto quick = [&]() noexcept {
        double o[4];
        if (R == nullptr || q == nullptr || !lanes::fast_from_matrix_checked<Scalar>(R, o))
            return false;
        copy(q, o, 4);
        return true;
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Mat3 M;
        a.ptr(R, "R").ptr(q, "q").finite(R, 9, "R").rotation(R, "R", M);
        if (!a) return a.status;
        // (accepted by the accurate check only: within rounding of the tolerance)
        double e[6], o[4];
        lanes::fast_gram_defect<Scalar>(R, e);
        lanes::fast_nearest_rotation<Scalar>(R, e, o);
        return put(a, q, o, 4);
    });
}

QC_API qc_status qc_fast_from_matrix_n(size_t n, const double* R, double* q, size_t* first_bad,
                                       size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return batch_call(__func__, n, first_bad, n_bad, {in_n(R, "R", 9), out_n(q, "q", 4)},
                      K.from_matrix_n, K.width, R, nullptr, q,
                      [&](std::size_t i) { return qc_fast_from_matrix(R + 9 * i, q + 4 * i); });
}

}  // extern "C"

// ---- (+) and (-) with Jacobians (src/lanes/fast_jacobians.hpp) -------------------------------

namespace {

bool boxplus_j_quick(const double* a, const double* b, double* o, double* P, double* Q) {
    return lanes::fast_boxplus_j_checked<Scalar>(a, b, o, P, Q);
}
// Beyond the range of the fast formulas (|v_i| >= kTrigMax) qc_fast_boxplus's value there (the
// accurate formula) with the accurate Jacobians.
bool boxplus_j_full(const double* a, const double* b, double* o, double* P, double* Q) {
    if (lanes::max_abs<Scalar, 3>(b) < lanes::kTrigMax) {
        lanes::fast_boxplus_j<Scalar>(a, b, o, P, Q);
        return true;
    }
    const Quat r = as_rotation(Quat::load(a));
    const Vec3 v = load3(b);
    Mat3 A, B;
    boxplus_j(r, v, &A, &B).store(o);  // (the value is core boxplus's)
    Eigen::Map<Mat3> mp(P), mq(Q);
    mp = A;
    mq = B;
    return true;
}
bool boxminus_j_quick(const double* a, const double* b, double* o, double* P, double* Q) {
    return lanes::fast_boxminus_j_checked<Scalar>(a, b, o, P, Q);
}
bool boxminus_j_full(const double* a, const double* b, double* o, double* P, double* Q) {
    lanes::fast_boxminus_j<Scalar>(a, b, o, P, Q);
    return true;
}

}  // namespace

extern "C" {

QC_API qc_status qc_fast_boxplus_j(const double q[4], const double v[3], double out[4],
                                   double J_q[9], double J_v[9]) {
    return fast_j<4, boxplus_j_quick, boxplus_j_full>(__func__, q, "q", v, 3, "v", out, J_q, J_v);
}

QC_API qc_status qc_fast_boxminus_j(const double q[4], const double p[4], double out[3],
                                    double J_q[9], double J_p[9]) {
    return fast_j<3, boxminus_j_quick, boxminus_j_full>(__func__, q, "q", p, 4, "p", out, J_q, J_p);
}

QC_API qc_status qc_fast_boxplus_j_n(size_t n, const double* q, const double* v, double* out,
                                     double* J_q, double* J_v, size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return jacobian_batch(__func__, n, {q, "q", 4}, {v, "v", 3}, out, "out", 4, J_q, "J_q", J_v,
                          "J_v", K.boxplus_j_nn, K.width, first_bad, n_bad, [&](std::size_t i) {
                              return qc_fast_boxplus_j(q + 4 * i, v + 3 * i, out + 4 * i,
                                                       row9(J_q, i), row9(J_v, i));
                          });
}

QC_API qc_status qc_fast_boxminus_j_n(size_t n, const double* q, const double* p, double* out,
                                      double* J_q, double* J_p, size_t* first_bad, size_t* n_bad) {
    const batch::fast::Kernels& K = batch::fast::active();
    return jacobian_batch(__func__, n, {q, "q", 4}, {p, "p", 4}, out, "out", 3, J_q, "J_q", J_p,
                          "J_p", K.boxminus_j_nn, K.width, first_bad, n_bad, [&](std::size_t i) {
                              return qc_fast_boxminus_j(q + 4 * i, p + 4 * i, out + 3 * i,
                                                        row9(J_q, i), row9(J_p, i));
                          });
}

}  // extern "C"

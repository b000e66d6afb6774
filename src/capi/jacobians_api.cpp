// SPDX-License-Identifier: MIT
// extern "C" entry points of the maps of the Lie algebra (hat, vee, adjoint), the right and left
// Jacobians of Exp and the Jacobians of the operations (eq. 67) with their combined value-and-
// Jacobian forms: check, convert, call.
#include "../batch/table.hpp"
#include "../core/jacobians.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;
using JSlot = batch::JKernel batch::Kernels::*;

namespace {

// J_r^-1's singular points |v| = 2 pi k.
Args& check_log_domain(Args& a, const double* v) {
    if (a && log_coefficient_singular(norm(load3(v))))
        a.fail_with(QC_ERR_DOMAIN,
                    "argument 'v' = [%.17g, %.17g, %.17g] has |v| = %.17g, a multiple of 2 pi "
                    "where J_r is singular",
                    v[0], v[1], v[2], norm(load3(v)));
    return a;
}

// ---- shared bodies of qc_jacobian_X and qc_X_j: outputs computed into locals, committed together
// Each first tries the width-1 kernel of the dispatch path (slot) on a quick path
// (quick_entry), and its checked body tries it again in another floating-point environment;
// the kernel stores the value (into a local for qc_jacobian_X) and the Jacobians asked for
// only when it reproduces the core's result bitwise, and writes nothing otherwise. It runs only
// where no check can fail (every pointer the call needs, at least one Jacobian for
// qc_jacobian_X).

// The kernel of slot at width 1 on a, b: value to out (or a local when need_j: qc_jacobian_X
// returns none), Jacobians to J1 and J2 where non-null.
inline bool try_kernel(JSlot slot, const double* a, const double* b, double* out, double* J1,
                       double* J2, bool need_j) {
    double tmp[4];
    return (need_j ? J1 != nullptr || J2 != nullptr : out != nullptr) &&
           batch::one(slot, a, b, need_j ? tmp : out, J1, J2);
}

template <class F>
qc_status qq_op(const char* fn, JSlot slot, const double* q1, const double* q2, double* out,
                double* J1, double* J2, bool need_j, const char* n1, const char* n2, const char* jn,
                F f) {
    auto quick = [&]() noexcept {
        return q1 != nullptr && q2 != nullptr && try_kernel(slot, q1, q2, out, J1, J2, need_j);
    };
    return quick_entry(fn, quick, [=](Args& a) {
        Quat x, y;
        a.ptr(q1, n1).ptr(q2, n2);
        if (!need_j) a.ptr(out, "out");
        if (!a) return a.status;
        if (try_kernel(slot, q1, q2, out, J1, J2, need_j)) return QC_OK;
        a.finite(q1, 4, n1).finite(q2, 4, n2).unit(q1, n1, x).unit(q2, n2, y);
        if (need_j) a.any_output(J1 || J2, jn);
        if (!a) return a.status;
        Mat3 A = Mat3::Zero(), B = Mat3::Zero();
        const auto val = f(as_rotation(x), as_rotation(y), J1 ? &A : nullptr, J2 ? &B : nullptr);
        return a.commit(Out(need_j ? nullptr : out, val), Out(J1, A), Out(J2, B));
    });
}

template <class F>
qc_status qv_op(const char* fn, JSlot slot, const double* q, const double* v, double* out,
                double* Jq, double* Jv, bool need_j, F f) {
    auto quick = [&]() noexcept {
        return q != nullptr && v != nullptr && try_kernel(slot, q, v, out, Jq, Jv, need_j);
    };
    return quick_entry(fn, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(v, "v");
        if (!need_j) a.ptr(out, "out");
        if (!a) return a.status;
        if (try_kernel(slot, q, v, out, Jq, Jv, need_j)) return QC_OK;
        a.finite(q, 4, "q").finite(v, 3, "v").unit(q, "q", x);
        if (need_j) a.any_output(Jq || Jv, "'J_q', 'J_v'");
        if (!a) return a.status;
        Mat3 A = Mat3::Zero(), B = Mat3::Zero();
        const auto val = f(as_rotation(x), load3(v), Jq ? &A : nullptr, Jv ? &B : nullptr);
        return a.commit(Out(need_j ? nullptr : out, val), Out(Jq, A), Out(Jv, B));
    });
}

// The same for SLERP and pow (the scalar argument s, the derivative by it d).
inline bool try_kernel(batch::SJKernel batch::Kernels::*slot, const double* a, const double* b,
                       const double* s, double* out, double* J1, double* J2, double* d,
                       bool need_j) {
    double tmp[4];
    return (need_j ? J1 != nullptr || J2 != nullptr || d != nullptr : out != nullptr) &&
           batch::one(slot, a, b, s, need_j ? tmp : out, J1, J2, d);
}

qc_status slerp_op(const char* fn, const double* q1, const double* q2, double eta, double* out,
                   double* J1, double* J2, double* de, bool need_j) {
    const auto slot = &batch::Kernels::slerp_j_n;
    auto quick = [&]() noexcept {
        return q1 != nullptr && q2 != nullptr &&
               try_kernel(slot, q1, q2, &eta, out, J1, J2, de, need_j);
    };
    return quick_entry(fn, quick, [=](Args& a) {
        Quat x, y;
        a.ptr(q1, "q1").ptr(q2, "q2");
        if (!need_j) a.ptr(out, "out");
        if (!a) return a.status;
        if (try_kernel(slot, q1, q2, &eta, out, J1, J2, de, need_j)) return QC_OK;
        a.finite(q1, 4, "q1").finite(q2, 4, "q2").finite(eta, "eta");
        a.unit(q1, "q1", x).unit(q2, "q2", y);
        if (need_j) a.any_output(J1 || J2 || de, "'J_q1', 'J_q2', 'd_eta'");
        if (!a) return a.status;
        Mat3 A = Mat3::Zero(), B = Mat3::Zero();
        Vec3 d = Vec3::Zero();
        const Quat val = slerp_j(as_rotation(x), as_rotation(y), eta, J1 ? &A : nullptr,
                                 J2 ? &B : nullptr, de ? &d : nullptr);
        return a.commit(Out(need_j ? nullptr : out, val), Out(J1, A), Out(J2, B), Out(de, d));
    });
}

qc_status pow_op(const char* fn, const double* q, double t, double* out, double* Jq, double* dt,
                 bool need_j) {
    const auto slot = &batch::Kernels::pow_unit_j_n;
    auto quick = [&]() noexcept {
        return q != nullptr && try_kernel(slot, q, nullptr, &t, out, Jq, nullptr, dt, need_j);
    };
    return quick_entry(fn, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q");
        if (!need_j) a.ptr(out, "out");
        if (!a) return a.status;
        if (try_kernel(slot, q, nullptr, &t, out, Jq, nullptr, dt, need_j)) return QC_OK;
        a.finite(q, 4, "q").finite(t, "t").unit(q, "q", x);
        if (need_j) a.any_output(Jq || dt, "'J_q', 'd_t'");
        if (!a) return a.status;
        Mat3 A = Mat3::Zero();
        Vec3 d = Vec3::Zero();
        const Quat val = pow_unit_j(as_rotation(x), t, Jq ? &A : nullptr, dt ? &d : nullptr);
        return a.commit(Out(need_j ? nullptr : out, val), Out(Jq, A), Out(dt, d));
    });
}

// Single-quaternion-in operations with one Jacobian.
template <class F>
qc_status q_op(const char* fn, JSlot slot, const double* q, double* out, double* Jq, bool need_j,
               F f) {
    auto quick = [&]() noexcept {
        return q != nullptr && try_kernel(slot, q, nullptr, out, Jq, nullptr, need_j);
    };
    return quick_entry(fn, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q");
        if (!need_j) a.ptr(out, "out");
        if (!a) return a.status;
        if (try_kernel(slot, q, nullptr, out, Jq, nullptr, need_j)) return QC_OK;
        a.finite(q, 4, "q").unit(q, "q", x);
        if (need_j) a.any_output(Jq != nullptr, "'J_q'");
        if (!a) return a.status;
        Mat3 A = Mat3::Zero();
        const auto val = f(as_rotation(x), Jq ? &A : nullptr);
        return a.commit(Out(need_j ? nullptr : out, val), Out(Jq, A));
    });
}

// Vector-in maps to a 3x3 matrix (J_r and friends, hat).
template <class F>
qc_status v_mat(const char* fn, const double* v, double* M, const char* mname, bool log_domain,
                F f) {
    return entry(fn, [&](Args& a) {
        a.ptr(v, "v").ptr(M, mname).finite(v, 3, "v");
        if (log_domain) check_log_domain(a, v);
        if (!a) return a.status;
        return a.commit(Out(M, f(load3(v))));
    });
}

}  // namespace

extern "C" {

// ---- hat, vee, adjoint ----------------------------------------------------------------------

QC_API qc_status qc_hat(const double v[3], double M[9]) {
    return v_mat(__func__, v, M, "M", false, [](const Vec3& w) { return hat(w); });
}

QC_API qc_status qc_vee(const double M[9], double v[3]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(M, "M").ptr(v, "v").finite(M, 9, "M");
        if (!a) return a.status;
        return a.commit(Out(v, vee_skew(Eigen::Map<const Mat3>(M))));
    });
}

QC_API qc_status qc_adjoint(const double q[4], double Ad[9]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(Ad, "Ad").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(Ad, to_matrix(x)));
    });
}

// ---- right / left Jacobians of Exp --------------------------------------------------------

QC_API qc_status qc_right_jacobian(const double v[3], double J[9]) {
    return v_mat(__func__, v, J, "J", false, [](const Vec3& w) { return right_jacobian(w); });
}
QC_API qc_status qc_right_jacobian_inverse(const double v[3], double J[9]) {
    return v_mat(__func__, v, J, "J", true,
                 [](const Vec3& w) { return right_jacobian_inverse(w); });
}
QC_API qc_status qc_left_jacobian(const double v[3], double J[9]) {
    return v_mat(__func__, v, J, "J", false, [](const Vec3& w) { return left_jacobian(w); });
}
QC_API qc_status qc_left_jacobian_inverse(const double v[3], double J[9]) {
    return v_mat(__func__, v, J, "J", true, [](const Vec3& w) { return left_jacobian_inverse(w); });
}

// ---- Jacobians of the operations and the combined forms -------------------------------------

#define QC_QQ(fname, slot, core, n1, n2, jn)                                                     \
    QC_API qc_status qc_jacobian_##fname(const double a1[4], const double a2[4], double J1[9],   \
                                         double J2[9]) {                                         \
        return qq_op(__func__, &batch::Kernels::slot, a1, a2, nullptr, J1, J2, true, n1, n2, jn, \
                     core);                                                                      \
    }                                                                                            \
    QC_API qc_status qc_##fname##_j(const double a1[4], const double a2[4], double out[4],       \
                                    double J1[9], double J2[9]) {                                \
        return qq_op(__func__, &batch::Kernels::slot, a1, a2, out, J1, J2, false, n1, n2, jn,    \
                     core);                                                                      \
    }

#define QC_QV(fname, slot, core)                                                             \
    QC_API qc_status qc_jacobian_##fname(const double q[4], const double v[3], double Jq[9], \
                                         double Jv[9]) {                                     \
        return qv_op(__func__, &batch::Kernels::slot, q, v, nullptr, Jq, Jv, true, core);    \
    }                                                                                        \
    QC_API qc_status qc_##fname##_j(const double q[4], const double v[3], double* out,       \
                                    double Jq[9], double Jv[9]) {                            \
        return qv_op(__func__, &batch::Kernels::slot, q, v, out, Jq, Jv, false, core);       \
    }

QC_QQ(compose, compose_j_n, compose_j, "q1", "q2", "'J_q1', 'J_q2'")
QC_QQ(between, between_j_n, between_j, "q1", "q2", "'J_q1', 'J_q2'")
QC_QQ(boxminus, boxminus_j_n, boxminus_j, "q", "p", "'J_q', 'J_p'")
QC_QV(rotate, rotate_j_n, rotate_j)
QC_QV(rotate_inverse, rotinv_j_n, rotate_inverse_j)
QC_QV(boxplus, boxplus_j_n, boxplus_j)

#undef QC_QQ
#undef QC_QV

QC_API qc_status qc_jacobian_inverse(const double q[4], double J_q[9]) {
    return q_op(__func__, &batch::Kernels::inverse_j_n, q, nullptr, J_q, true, inverse_j);
}
QC_API qc_status qc_inverse_j(const double q[4], double out[4], double J_q[9]) {
    return q_op(__func__, &batch::Kernels::inverse_j_n, q, out, J_q, false, inverse_j);
}

QC_API qc_status qc_jacobian_logmap(const double q[4], double J_q[9]) {
    return q_op(__func__, &batch::Kernels::logmap_j_n, q, nullptr, J_q, true, logmap_j);
}
QC_API qc_status qc_logmap_j(const double q[4], double v[3], double J_q[9]) {
    return q_op(__func__, &batch::Kernels::logmap_j_n, q, v, J_q, false, logmap_j);
}

QC_API qc_status qc_jacobian_expmap(const double v[3], double J_v[9]) {
    const JSlot slot = &batch::Kernels::expmap_j_n;
    auto quick = [&]() noexcept {
        return v != nullptr && try_kernel(slot, v, nullptr, nullptr, J_v, nullptr, true);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        a.ptr(v, "v");
        if (!a) return a.status;
        if (try_kernel(slot, v, nullptr, nullptr, J_v, nullptr, true)) return QC_OK;
        a.finite(v, 3, "v").any_output(J_v != nullptr, "'J_v'");
        if (!a) return a.status;
        return a.commit(Out(J_v, right_jacobian(load3(v))));
    });
}
QC_API qc_status qc_expmap_j(const double v[3], double q[4], double J_v[9]) {
    const JSlot slot = &batch::Kernels::expmap_j_n;
    auto quick = [&]() noexcept {
        return v != nullptr && try_kernel(slot, v, nullptr, q, J_v, nullptr, false);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        a.ptr(v, "v").ptr(q, "q");
        if (!a) return a.status;
        if (try_kernel(slot, v, nullptr, q, J_v, nullptr, false)) return QC_OK;
        a.finite(v, 3, "v");
        if (!a) return a.status;
        Mat3 J = Mat3::Zero();
        const Quat val = expmap_j(load3(v), J_v ? &J : nullptr);
        return a.commit(Out(q, val), Out(J_v, J));
    });
}

QC_API qc_status qc_jacobian_slerp(const double q1[4], const double q2[4], double eta,
                                   double J_q1[9], double J_q2[9], double d_eta[3]) {
    return slerp_op(__func__, q1, q2, eta, nullptr, J_q1, J_q2, d_eta, true);
}
QC_API qc_status qc_slerp_j(const double q1[4], const double q2[4], double eta, double out[4],
                            double J_q1[9], double J_q2[9], double d_eta[3]) {
    return slerp_op(__func__, q1, q2, eta, out, J_q1, J_q2, d_eta, false);
}

QC_API qc_status qc_jacobian_pow_unit(const double q[4], double t, double J_q[9], double d_t[3]) {
    return pow_op(__func__, q, t, nullptr, J_q, d_t, true);
}
QC_API qc_status qc_pow_unit_j(const double q[4], double t, double out[4], double J_q[9],
                               double d_t[3]) {
    return pow_op(__func__, q, t, out, J_q, d_t, false);
}

}  // extern "C"

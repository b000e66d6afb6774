// SPDX-License-Identifier: MIT
// extern "C" entry points of the SO(3) calculus (circle operators, SLERP, power, hat/vee,
// Jacobians of every operation): check, convert, call src/core/{circle,jacobians}.hpp.
// Every result is computed into locals and checked finite before any output is written, so a
// failure leaves all outputs untouched and outputs may alias inputs.
#include <cfloat>
#include <cmath>

#include "../core/circle.hpp"
#include "../core/jacobians.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

// The header's contract: a near-unit q is used as q/|q|. Inputs unit to rounding (|q| within
// 4 eps of 1) are kept bit for bit, so that e.g. slerp's eta = 0 returns q1 exactly; the
// difference to q/|q| is below the functions' own rounding.
Quat as_rotation(const Quat& q) {
    const double n = norm(q);
    return std::fabs(n - 1.0) <= 4.0 * DBL_EPSILON ? q : normalized(q);
}

bool fin(const Quat& q) { return all_finite(q); }
bool fin(const Vec3& v) { return all_finite(v); }
bool fin(const Mat3& m) { return all_finite(m.data(), 9); }

void put(const Quat& q, double* out) { q.store(out); }
void put(const Vec3& v, double* out) {
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
}
void put(const Mat3& m, double* out) {
    for (int i = 0; i < 9; ++i) out[i] = m.data()[i];
}

// Writes the value and the requested Jacobians (null pointer = not wanted) if all are finite.
template <class V, class A, class B, class C>
qc_status finish(Args& a, const V& val, double* out, const A& j1, double* p1, const B& j2,
                 double* p2, const C& j3, double* p3) {
    if ((out && !fin(val)) || (p1 && !fin(j1)) || (p2 && !fin(j2)) || (p3 && !fin(j3)))
        return a.fail_with(QC_ERR_OVERFLOW, "the result overflows (is not finite)").status;
    if (out) put(val, out);
    if (p1) put(j1, p1);
    if (p2) put(j2, p2);
    if (p3) put(j3, p3);
    return QC_OK;
}
template <class V, class A, class B>
qc_status finish(Args& a, const V& val, double* out, const A& j1, double* p1, const B& j2,
                 double* p2) {
    return finish(a, val, out, j1, p1, j2, p2, Mat3(Mat3::Zero()), nullptr);
}
template <class V, class A>
qc_status finish(Args& a, const V& val, double* out, const A& j1, double* p1) {
    return finish(a, val, out, j1, p1, Mat3(Mat3::Zero()), nullptr, Mat3(Mat3::Zero()), nullptr);
}

Vec3 vec(const double* v) { return Vec3(v[0], v[1], v[2]); }

// J_r^-1's singular points |v| = 2 pi k.
Args& check_log_domain(Args& a, const double* v) {
    if (a && log_coefficient_singular(norm(vec(v))))
        a.fail_with(QC_ERR_DOMAIN,
                    "argument 'v' = [%.17g, %.17g, %.17g] has |v| = %.17g, a multiple of 2 pi "
                    "where J_r is singular",
                    v[0], v[1], v[2], norm(vec(v)));
    return a;
}

// ---- shared bodies of the two-quaternion operations (qc_jacobian_X and qc_X_j) -------------

template <class F>
qc_status qq_op(const char* fn, const double* q1, const double* q2, double* out, double* J1,
                double* J2, bool need_j, const char* n1, const char* n2, const char* jn, F f) {
    return guard(fn, [&] {
        Args a(fn);
        Quat x, y;
        a.ptr(q1, n1).ptr(q2, n2);
        if (!need_j) a.ptr(out, "out");
        a.finite(q1, 4, n1).finite(q2, 4, n2).unit(q1, n1, x).unit(q2, n2, y);
        if (need_j) a.any_output(J1 || J2, jn);
        if (!a) return a.status;
        Mat3 A = Mat3::Zero(), B = Mat3::Zero();
        const auto val = f(as_rotation(x), as_rotation(y), J1 ? &A : nullptr, J2 ? &B : nullptr);
        return finish(a, val, need_j ? nullptr : out, A, J1, B, J2);
    });
}

template <class F>
qc_status qv_op(const char* fn, const double* q, const double* v, double* out, double* Jq,
                double* Jv, bool need_j, F f) {
    return guard(fn, [&] {
        Args a(fn);
        Quat x;
        a.ptr(q, "q").ptr(v, "v");
        if (!need_j) a.ptr(out, "out");
        a.finite(q, 4, "q").finite(v, 3, "v").unit(q, "q", x);
        if (need_j) a.any_output(Jq || Jv, "'J_q', 'J_v'");
        if (!a) return a.status;
        Mat3 A = Mat3::Zero(), B = Mat3::Zero();
        const auto val = f(as_rotation(x), vec(v), Jq ? &A : nullptr, Jv ? &B : nullptr);
        return finish(a, val, need_j ? nullptr : out, A, Jq, B, Jv);
    });
}

qc_status slerp_op(const char* fn, const double* q1, const double* q2, double eta, double* out,
                   double* J1, double* J2, double* de, bool need_j) {
    return guard(fn, [&] {
        Args a(fn);
        Quat x, y;
        a.ptr(q1, "q1").ptr(q2, "q2");
        if (!need_j) a.ptr(out, "out");
        a.finite(q1, 4, "q1").finite(q2, 4, "q2").finite(eta, "eta");
        a.unit(q1, "q1", x).unit(q2, "q2", y);
        if (need_j) a.any_output(J1 || J2 || de, "'J_q1', 'J_q2', 'd_eta'");
        if (!a) return a.status;
        Mat3 A = Mat3::Zero(), B = Mat3::Zero();
        Vec3 d = Vec3::Zero();
        const Quat val = slerp_j(as_rotation(x), as_rotation(y), eta, J1 ? &A : nullptr,
                                 J2 ? &B : nullptr, de ? &d : nullptr);
        return finish(a, val, need_j ? nullptr : out, A, J1, B, J2, d, de);
    });
}

qc_status pow_op(const char* fn, const double* q, double t, double* out, double* Jq, double* dt,
                 bool need_j) {
    return guard(fn, [&] {
        Args a(fn);
        Quat x;
        a.ptr(q, "q");
        if (!need_j) a.ptr(out, "out");
        a.finite(q, 4, "q").finite(t, "t").unit(q, "q", x);
        if (need_j) a.any_output(Jq || dt, "'J_q', 'd_t'");
        if (!a) return a.status;
        Mat3 A = Mat3::Zero();
        Vec3 d = Vec3::Zero();
        const Quat val = pow_unit_j(as_rotation(x), t, Jq ? &A : nullptr, dt ? &d : nullptr);
        return finish(a, val, need_j ? nullptr : out, A, Jq, d, dt);
    });
}

// Single-quaternion-in operations with one Jacobian.
template <class F>
qc_status q_op(const char* fn, const double* q, double* out, double* Jq, bool need_j, F f) {
    return guard(fn, [&] {
        Args a(fn);
        Quat x;
        a.ptr(q, "q");
        if (!need_j) a.ptr(out, "out");
        a.finite(q, 4, "q").unit(q, "q", x);
        if (need_j) a.any_output(Jq != nullptr, "'J_q'");
        if (!a) return a.status;
        Mat3 A = Mat3::Zero();
        const auto val = f(as_rotation(x), Jq ? &A : nullptr);
        return finish(a, val, need_j ? nullptr : out, A, Jq);
    });
}

// Vector-in maps to a 3x3 matrix (J_r and friends, hat).
template <class F>
qc_status v_mat(const char* fn, const double* v, double* M, const char* mname, bool log_domain,
                F f) {
    return guard(fn, [&] {
        Args a(fn);
        a.ptr(v, "v").ptr(M, mname).finite(v, 3, "v");
        if (log_domain) check_log_domain(a, v);
        if (!a) return a.status;
        return a.store(f(vec(v)), M);
    });
}

}  // namespace

extern "C" {

// ---- circle operators -------------------------------------------------------------------

QC_API qc_status qc_boxplus(const double q[4], const double v[3], double out[4]) {
    return qv_op("qc_boxplus", q, v, out, nullptr, nullptr, false,
                 [](const Quat& x, const Vec3& w, Mat3*, Mat3*) { return boxplus(x, w); });
}

QC_API qc_status qc_boxminus(const double q[4], const double p[4], double out[3]) {
    return qq_op("qc_boxminus", q, p, out, nullptr, nullptr, false, "q", "p", "",
                 [](const Quat& x, const Quat& y, Mat3*, Mat3*) { return boxminus(x, y); });
}

QC_API qc_status qc_between(const double q1[4], const double q2[4], double out[4]) {
    return qq_op("qc_between", q1, q2, out, nullptr, nullptr, false, "q1", "q2", "",
                 [](const Quat& x, const Quat& y, Mat3*, Mat3*) { return between(x, y); });
}

QC_API qc_status qc_slerp(const double q1[4], const double q2[4], double eta, double out[4]) {
    return slerp_op("qc_slerp", q1, q2, eta, out, nullptr, nullptr, nullptr, false);
}

QC_API qc_status qc_pow_unit(const double q[4], double t, double out[4]) {
    return pow_op("qc_pow_unit", q, t, out, nullptr, nullptr, false);
}

// ---- hat, vee, adjoint ----------------------------------------------------------------------

QC_API qc_status qc_hat(const double v[3], double M[9]) {
    return v_mat("qc_hat", v, M, "M", false, [](const Vec3& w) { return hat(w); });
}

QC_API qc_status qc_vee(const double M[9], double v[3]) {
    return guard("qc_vee", [&] {
        Args a("qc_vee");
        a.ptr(M, "M").ptr(v, "v").finite(M, 9, "M");
        if (!a) return a.status;
        return a.store(vee_skew(Eigen::Map<const Mat3>(M)), v);
    });
}

QC_API qc_status qc_adjoint(const double q[4], double Ad[9]) {
    return guard("qc_adjoint", [&] {
        Args a("qc_adjoint");
        Quat x;
        a.ptr(q, "q").ptr(Ad, "Ad").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        return a.store(to_matrix(x), Ad);
    });
}

// ---- right / left Jacobians of Exp --------------------------------------------------------

QC_API qc_status qc_right_jacobian(const double v[3], double J[9]) {
    return v_mat("qc_right_jacobian", v, J, "J", false,
                 [](const Vec3& w) { return right_jacobian(w); });
}
QC_API qc_status qc_right_jacobian_inverse(const double v[3], double J[9]) {
    return v_mat("qc_right_jacobian_inverse", v, J, "J", true,
                 [](const Vec3& w) { return right_jacobian_inverse(w); });
}
QC_API qc_status qc_left_jacobian(const double v[3], double J[9]) {
    return v_mat("qc_left_jacobian", v, J, "J", false,
                 [](const Vec3& w) { return left_jacobian(w); });
}
QC_API qc_status qc_left_jacobian_inverse(const double v[3], double J[9]) {
    return v_mat("qc_left_jacobian_inverse", v, J, "J", true,
                 [](const Vec3& w) { return left_jacobian_inverse(w); });
}

// ---- Jacobians of the operations and the combined forms -------------------------------------

#define QC_QQ(fname, core, n1, n2, jn)                                                          \
    QC_API qc_status qc_jacobian_##fname(const double a1[4], const double a2[4], double J1[9], \
                                         double J2[9]) {                                      \
        return qq_op("qc_jacobian_" #fname, a1, a2, nullptr, J1, J2, true, n1, n2, jn, core);  \
    }                                                                                         \
    QC_API qc_status qc_##fname##_j(const double a1[4], const double a2[4], double out[4],    \
                                    double J1[9], double J2[9]) {                             \
        return qq_op("qc_" #fname "_j", a1, a2, out, J1, J2, false, n1, n2, jn, core);         \
    }

#define QC_QV(fname, core)                                                                     \
    QC_API qc_status qc_jacobian_##fname(const double q[4], const double v[3], double Jq[9],   \
                                         double Jv[9]) {                                       \
        return qv_op("qc_jacobian_" #fname, q, v, nullptr, Jq, Jv, true, core);                \
    }                                                                                          \
    QC_API qc_status qc_##fname##_j(const double q[4], const double v[3], double* out,         \
                                    double Jq[9], double Jv[9]) {                              \
        return qv_op("qc_" #fname "_j", q, v, out, Jq, Jv, false, core);                       \
    }

QC_QQ(compose, compose_j, "q1", "q2", "'J_q1', 'J_q2'")
QC_QQ(between, between_j, "q1", "q2", "'J_q1', 'J_q2'")
QC_QQ(boxminus, boxminus_j, "q", "p", "'J_q', 'J_p'")
QC_QV(rotate, rotate_j)
QC_QV(rotate_inverse, rotate_inverse_j)
QC_QV(boxplus, boxplus_j)

#undef QC_QQ
#undef QC_QV

QC_API qc_status qc_jacobian_inverse(const double q[4], double J_q[9]) {
    return q_op("qc_jacobian_inverse", q, nullptr, J_q, true, inverse_j);
}
QC_API qc_status qc_inverse_j(const double q[4], double out[4], double J_q[9]) {
    return q_op("qc_inverse_j", q, out, J_q, false, inverse_j);
}

QC_API qc_status qc_jacobian_logmap(const double q[4], double J_q[9]) {
    return q_op("qc_jacobian_logmap", q, nullptr, J_q, true, logmap_j);
}
QC_API qc_status qc_logmap_j(const double q[4], double v[3], double J_q[9]) {
    return q_op("qc_logmap_j", q, v, J_q, false, logmap_j);
}

QC_API qc_status qc_jacobian_expmap(const double v[3], double J_v[9]) {
    return guard("qc_jacobian_expmap", [&] {
        Args a("qc_jacobian_expmap");
        a.ptr(v, "v").finite(v, 3, "v").any_output(J_v != nullptr, "'J_v'");
        if (!a) return a.status;
        return a.store(right_jacobian(vec(v)), J_v);
    });
}
QC_API qc_status qc_expmap_j(const double v[3], double q[4], double J_v[9]) {
    return guard("qc_expmap_j", [&] {
        Args a("qc_expmap_j");
        a.ptr(v, "v").ptr(q, "q").finite(v, 3, "v");
        if (!a) return a.status;
        Mat3 J = Mat3::Zero();
        const Quat val = expmap_j(vec(v), J_v ? &J : nullptr);
        return finish(a, val, q, J, J_v);
    });
}

QC_API qc_status qc_jacobian_slerp(const double q1[4], const double q2[4], double eta,
                                   double J_q1[9], double J_q2[9], double d_eta[3]) {
    return slerp_op("qc_jacobian_slerp", q1, q2, eta, nullptr, J_q1, J_q2, d_eta, true);
}
QC_API qc_status qc_slerp_j(const double q1[4], const double q2[4], double eta, double out[4],
                            double J_q1[9], double J_q2[9], double d_eta[3]) {
    return slerp_op("qc_slerp_j", q1, q2, eta, out, J_q1, J_q2, d_eta, false);
}

QC_API qc_status qc_jacobian_pow_unit(const double q[4], double t, double J_q[9],
                                      double d_t[3]) {
    return pow_op("qc_jacobian_pow_unit", q, t, nullptr, J_q, d_t, true);
}
QC_API qc_status qc_pow_unit_j(const double q[4], double t, double out[4], double J_q[9],
                               double d_t[3]) {
    return pow_op("qc_pow_unit_j", q, t, out, J_q, d_t, false);
}

}  // extern "C"

// SPDX-License-Identifier: MIT
// extern "C" entry points of the raw-coordinate Jacobians (bridges to the four components) and
// of the derivative rules over time (eq. 39-65): check, convert, call.
#include <cmath>
#include <initializer_list>

#include "../core/raw_jacobians.hpp"
#include "../core/rates.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

Vec3 load3(const double* v) { return Vec3(v[0], v[1], v[2]); }

// Several outputs are written together or not at all: every result is checked for finiteness
// first (a NULL destination means "not wanted" and is skipped).
struct Out {
    const double* src;
    int n;
    double* dst;
};
qc_status store_all(Args& a, std::initializer_list<Out> outs) {
    for (const Out& o : outs)
        if (o.dst != nullptr && !all_finite(o.src, o.n))
            return a.fail_with(QC_ERR_OVERFLOW, "the result overflows (is not finite)").status;
    for (const Out& o : outs)
        if (o.dst != nullptr)
            for (int i = 0; i < o.n; ++i) o.dst[i] = o.src[i];
    return QC_OK;
}

// log is not differentiable on the negative real axis (the branch cut of eq. 5).
Args& differentiable_log(Args& a, const Quat& q, const char* name) {
    if (a && !raw_log_differentiable(q))
        a.fail_with(QC_ERR_DOMAIN,
                    "argument '%s' = [%.17g, 0, 0, 0] is on the negative real axis, where log "
                    "(eq. 5) is discontinuous and has no derivative",
                    name, q.w);
    return a;
}

}  // namespace

extern "C" {

/* ---------------------------------------------------------------- raw-coordinate Jacobians */

QC_API qc_status qc_plus_jacobian_raw(const double q[4], double J[12]) {
    return guard("qc_plus_jacobian_raw", [&] {
        Args a("qc_plus_jacobian_raw");
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        const Mat43 r = raw_plus_jacobian(x);
        return store_all(a, {{r.data(), 12, J}});
    });
}

QC_API qc_status qc_minus_jacobian_raw(const double q[4], double J[12]) {
    return guard("qc_minus_jacobian_raw", [&] {
        Args a("qc_minus_jacobian_raw");
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        const Mat34 r = raw_minus_jacobian(x);
        return store_all(a, {{r.data(), 12, J}});
    });
}

QC_API qc_status qc_jacobian_compose_raw(const double q[4], const double p[4], double J_q[16],
                                         double J_p[16]) {
    return guard("qc_jacobian_compose_raw", [&] {
        Args a("qc_jacobian_compose_raw");
        a.ptr(q, "q").ptr(p, "p").finite(q, 4, "q").finite(p, 4, "p");
        a.any_output(J_q != nullptr || J_p != nullptr, "J_q and J_p");
        if (!a) return a.status;
        const Mat4 jq = right_product_matrix(Quat::load(p));  // q p = Rm(p) q
        const Mat4 jp = left_product_matrix(Quat::load(q));   // q p = L(q) p
        return store_all(a, {{jq.data(), 16, J_q}, {jp.data(), 16, J_p}});
    });
}

QC_API qc_status qc_jacobian_log_raw(const double q[4], double J[16]) {
    return guard("qc_jacobian_log_raw", [&] {
        Args a("qc_jacobian_log_raw");
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q").nonzero(q, "q", x);
        differentiable_log(a, x, "q");
        if (!a) return a.status;
        const Mat4 r = raw_jacobian_log(x);
        return store_all(a, {{r.data(), 16, J}});
    });
}

QC_API qc_status qc_jacobian_exp_raw(const double q[4], double J[16]) {
    return guard("qc_jacobian_exp_raw", [&] {
        Args a("qc_jacobian_exp_raw");
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q");
        if (!a) return a.status;
        const Mat4 r = raw_jacobian_exp(Quat::load(q));
        return store_all(a, {{r.data(), 16, J}});
    });
}

QC_API qc_status qc_jacobian_pow_raw(const double q[4], double t, double J_q[16], double d_t[4]) {
    return guard("qc_jacobian_pow_raw", [&] {
        Args a("qc_jacobian_pow_raw");
        Quat x;
        a.ptr(q, "q").finite(q, 4, "q").finite(t, "t");
        a.any_output(J_q != nullptr || d_t != nullptr, "J_q and d_t").nonzero(q, "q", x);
        differentiable_log(a, x, "q");
        if (!a) return a.status;
        const PowRawJacobians r = raw_jacobian_pow(x, t);
        return store_all(a, {{r.J_q.data(), 16, J_q}, {r.d_t.data(), 4, d_t}});
    });
}

/* ---------------------------------------------------------------- derivative rules */

QC_API qc_status qc_rate_compose(const double q2[4], const double omega1[3],
                                 const double omega2[3], double out[3]) {
    return guard("qc_rate_compose", [&] {
        Args a("qc_rate_compose");
        Quat y;
        a.ptr(q2, "q2").ptr(omega1, "omega1").ptr(omega2, "omega2").ptr(out, "out");
        a.finite(q2, 4, "q2").finite(omega1, 3, "omega1").finite(omega2, 3, "omega2");
        a.unit(q2, "q2", y);
        if (!a) return a.status;
        return a.store(rate_compose(y, load3(omega1), load3(omega2)), out);
    });
}

QC_API qc_status qc_rate_inverse(const double q[4], const double omega[3], double out[3]) {
    return guard("qc_rate_inverse", [&] {
        Args a("qc_rate_inverse");
        Quat x;
        a.ptr(q, "q").ptr(omega, "omega").ptr(out, "out");
        a.finite(q, 4, "q").finite(omega, 3, "omega").unit(q, "q", x);
        if (!a) return a.status;
        return a.store(rate_inverse(x, load3(omega)), out);
    });
}

QC_API qc_status qc_rate_between(const double q1[4], const double q2[4], const double omega1[3],
                                 const double omega2[3], double out[3]) {
    return guard("qc_rate_between", [&] {
        Args a("qc_rate_between");
        Quat x, y;
        a.ptr(q1, "q1").ptr(q2, "q2").ptr(omega1, "omega1").ptr(omega2, "omega2").ptr(out, "out");
        a.finite(q1, 4, "q1").finite(q2, 4, "q2").finite(omega1, 3, "omega1");
        a.finite(omega2, 3, "omega2").unit(q1, "q1", x).unit(q2, "q2", y);
        if (!a) return a.status;
        return a.store(rate_between(x, y, load3(omega1), load3(omega2)), out);
    });
}

QC_API qc_status qc_rate_boxminus(const double q[4], const double p[4], const double omega_q[3],
                                  const double omega_p[3], double out[3]) {
    return guard("qc_rate_boxminus", [&] {
        Args a("qc_rate_boxminus");
        Quat x, y;
        a.ptr(q, "q").ptr(p, "p").ptr(omega_q, "omega_q").ptr(omega_p, "omega_p").ptr(out, "out");
        a.finite(q, 4, "q").finite(p, 4, "p").finite(omega_q, 3, "omega_q");
        a.finite(omega_p, 3, "omega_p").unit(q, "q", x).unit(p, "p", y);
        if (!a) return a.status;
        return a.store(rate_boxminus_tangent(x, y, load3(omega_q), load3(omega_p)), out);
    });
}

QC_API qc_status qc_rate_boxminus_group(const double q[4], const double p[4],
                                        const double omega_q[3], const double omega_p[3],
                                        double out[3]) {
    return guard("qc_rate_boxminus_group", [&] {
        Args a("qc_rate_boxminus_group");
        Quat x, y;
        a.ptr(q, "q").ptr(p, "p").ptr(omega_q, "omega_q").ptr(omega_p, "omega_p").ptr(out, "out");
        a.finite(q, 4, "q").finite(p, 4, "p").finite(omega_q, 3, "omega_q");
        a.finite(omega_p, 3, "omega_p").unit(q, "q", x).unit(p, "p", y);
        if (!a) return a.status;
        return a.store(rate_boxminus_group(x, y, load3(omega_q), load3(omega_p)), out);
    });
}

QC_API qc_status qc_qdot_from_body_rate(const double q[4], const double omega[3], double qdot[4]) {
    return guard("qc_qdot_from_body_rate", [&] {
        Args a("qc_qdot_from_body_rate");
        Quat x;
        a.ptr(q, "q").ptr(omega, "omega").ptr(qdot, "qdot");
        a.finite(q, 4, "q").finite(omega, 3, "omega").unit(q, "q", x);
        if (!a) return a.status;
        return a.store(qdot_from_body_rate(x, load3(omega)), qdot);
    });
}

QC_API qc_status qc_body_rate_from_qdot(const double q[4], const double qdot[4], double omega[3]) {
    return guard("qc_body_rate_from_qdot", [&] {
        Args a("qc_body_rate_from_qdot");
        Quat x;
        a.ptr(q, "q").ptr(qdot, "qdot").ptr(omega, "omega");
        a.finite(q, 4, "q").finite(qdot, 4, "qdot").unit(q, "q", x);
        if (!a) return a.status;
        return a.store(body_rate_from_qdot(x, Quat::load(qdot)), omega);
    });
}

QC_API qc_status qc_world_rate_from_body(const double q[4], const double omega[3],
                                         double omega_world[3]) {
    return guard("qc_world_rate_from_body", [&] {
        Args a("qc_world_rate_from_body");
        Quat x;
        a.ptr(q, "q").ptr(omega, "omega").ptr(omega_world, "omega_world");
        a.finite(q, 4, "q").finite(omega, 3, "omega").unit(q, "q", x);
        if (!a) return a.status;
        return a.store(world_rate_from_body(x, load3(omega)), omega_world);
    });
}

QC_API qc_status qc_body_rate_from_world(const double q[4], const double omega_world[3],
                                         double omega[3]) {
    return guard("qc_body_rate_from_world", [&] {
        Args a("qc_body_rate_from_world");
        Quat x;
        a.ptr(q, "q").ptr(omega_world, "omega_world").ptr(omega, "omega");
        a.finite(q, 4, "q").finite(omega_world, 3, "omega_world").unit(q, "q", x);
        if (!a) return a.status;
        return a.store(body_rate_from_world(x, load3(omega_world)), omega);
    });
}

}  // extern "C"

// SPDX-License-Identifier: MIT
// extern "C" entry points of the derivative rules over time (eq. 39-65): check, convert, call.
#include "../core/rates.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

extern "C" {

QC_API qc_status qc_rate_compose(const double q2[4], const double omega1[3], const double omega2[3],
                                 double out[3]) {
    return entry(__func__, [&](Args& a) {
        Quat y;
        a.ptr(q2, "q2").ptr(omega1, "omega1").ptr(omega2, "omega2").ptr(out, "out");
        a.finite(q2, 4, "q2").finite(omega1, 3, "omega1").finite(omega2, 3, "omega2");
        a.unit(q2, "q2", y);
        if (!a) return a.status;
        return a.commit(Out(out, rate_compose(y, load3(omega1), load3(omega2))));
    });
}

QC_API qc_status qc_rate_inverse(const double q[4], const double omega[3], double out[3]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(omega, "omega").ptr(out, "out");
        a.finite(q, 4, "q").finite(omega, 3, "omega").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, rate_inverse(x, load3(omega))));
    });
}

QC_API qc_status qc_rate_between(const double q1[4], const double q2[4], const double omega1[3],
                                 const double omega2[3], double out[3]) {
    return entry(__func__, [&](Args& a) {
        Quat x, y;
        a.ptr(q1, "q1").ptr(q2, "q2").ptr(omega1, "omega1").ptr(omega2, "omega2").ptr(out, "out");
        a.finite(q1, 4, "q1").finite(q2, 4, "q2").finite(omega1, 3, "omega1");
        a.finite(omega2, 3, "omega2").unit(q1, "q1", x).unit(q2, "q2", y);
        if (!a) return a.status;
        return a.commit(Out(out, rate_between(x, y, load3(omega1), load3(omega2))));
    });
}

QC_API qc_status qc_rate_boxminus(const double q[4], const double p[4], const double omega_q[3],
                                  const double omega_p[3], double out[3]) {
    return entry(__func__, [&](Args& a) {
        Quat x, y;
        a.ptr(q, "q").ptr(p, "p").ptr(omega_q, "omega_q").ptr(omega_p, "omega_p").ptr(out, "out");
        a.finite(q, 4, "q").finite(p, 4, "p").finite(omega_q, 3, "omega_q");
        a.finite(omega_p, 3, "omega_p").unit(q, "q", x).unit(p, "p", y);
        if (!a) return a.status;
        return a.commit(Out(out, rate_boxminus_tangent(x, y, load3(omega_q), load3(omega_p))));
    });
}

QC_API qc_status qc_rate_boxminus_group(const double q[4], const double p[4],
                                        const double omega_q[3], const double omega_p[3],
                                        double out[3]) {
    return entry(__func__, [&](Args& a) {
        Quat x, y;
        a.ptr(q, "q").ptr(p, "p").ptr(omega_q, "omega_q").ptr(omega_p, "omega_p").ptr(out, "out");
        a.finite(q, 4, "q").finite(p, 4, "p").finite(omega_q, 3, "omega_q");
        a.finite(omega_p, 3, "omega_p").unit(q, "q", x).unit(p, "p", y);
        if (!a) return a.status;
        return a.commit(Out(out, rate_boxminus_group(x, y, load3(omega_q), load3(omega_p))));
    });
}

QC_API qc_status qc_qdot_from_body_rate(const double q[4], const double omega[3], double qdot[4]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(omega, "omega").ptr(qdot, "qdot");
        a.finite(q, 4, "q").finite(omega, 3, "omega").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(qdot, qdot_from_body_rate(x, load3(omega))));
    });
}

QC_API qc_status qc_body_rate_from_qdot(const double q[4], const double qdot[4], double omega[3]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(qdot, "qdot").ptr(omega, "omega");
        a.finite(q, 4, "q").finite(qdot, 4, "qdot").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(omega, body_rate_from_qdot(x, Quat::load(qdot))));
    });
}

QC_API qc_status qc_world_rate_from_body(const double q[4], const double omega[3],
                                         double omega_world[3]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(omega, "omega").ptr(omega_world, "omega_world");
        a.finite(q, 4, "q").finite(omega, 3, "omega").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(omega_world, world_rate_from_body(x, load3(omega))));
    });
}

QC_API qc_status qc_body_rate_from_world(const double q[4], const double omega_world[3],
                                         double omega[3]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(omega_world, "omega_world").ptr(omega, "omega");
        a.finite(q, 4, "q").finite(omega_world, 3, "omega_world").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(omega, body_rate_from_world(x, load3(omega_world))));
    });
}

}  // extern "C"

// SPDX-License-Identifier: MIT
// The peer loops, compiled once by GCC and once by Clang (-O3 -march=native); QC_PEER_NS
// names the compiler. Each loop is what a user writes: Eigen with Map and with Quaterniond
// temporaries, the textbook formulas in plain loops (what the hardware does with no
// compensation), and Sophus and manif when their headers are given (QC_HAVE_SOPHUS,
// QC_HAVE_MANIF). The build renames the namespaces Eigen, Sophus and manif per compiler.
#include <Eigen/Geometry>
#include <cmath>
#include <iterator>

#ifdef QC_HAVE_SOPHUS
#include <sophus/interpolate.hpp>
#include <sophus/so3.hpp>
#endif
#ifdef QC_HAVE_MANIF
#include <manif/SO3.h>
#endif

#include "peers.hpp"

namespace qcbench {
#ifdef QC_PEER_DEFINES_COPY
void stream_copy(const double* src, double* dst, std::size_t m) {
    for (std::size_t i = 0; i < m; ++i) dst[i] = src[i];
}
#endif

namespace QC_PEER_NS {
namespace {
using Q = Eigen::Quaterniond;
using V = Eigen::Vector3d;
using M = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
using QMap = Eigen::Map<const Q>;
using VMap = Eigen::Map<const V>;
using MMap = Eigen::Map<const M>;
using QOut = Eigen::Map<Q>;
using VOut = Eigen::Map<V>;
using MOut = Eigen::Map<M>;

// Exp(v) as an Eigen user writes it.
Q eigen_exp(const V& w) {
    const double t = w.norm();
    return t > 0.0 ? Q(Eigen::AngleAxisd(t, w / t)) : Q::Identity();
}
V eigen_log(const Q& q) {
    const Eigen::AngleAxisd aa(q);
    return aa.angle() * aa.axis();
}

// ---- Eigen through Map ----
void eigen_compose(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) QOut(a.out + 4 * i) = QMap(a.q + 4 * i) * QMap(a.p + 4 * i);
}
void eigen_rotate(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) VOut(a.out + 3 * i) = QMap(a.q + 4 * i) * VMap(a.v + 3 * i);
}
void eigen_rotate_inverse(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        VOut(a.out + 3 * i) = QMap(a.q + 4 * i).conjugate() * VMap(a.v + 3 * i);
}
void eigen_to_matrix(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) MOut(a.out + 9 * i) = QMap(a.q + 4 * i).toRotationMatrix();
}
void eigen_from_matrix(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) QOut(a.out + 4 * i) = Q(M(MMap(a.m + 9 * i)));
}
void eigen_expmap(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) QOut(a.out + 4 * i) = eigen_exp(VMap(a.v + 3 * i));
}
void eigen_logmap(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) VOut(a.out + 3 * i) = eigen_log(QMap(a.q + 4 * i));
}
void eigen_slerp(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        QOut(a.out + 4 * i) = QMap(a.q + 4 * i).slerp(a.eta[i], QMap(a.p + 4 * i));
}
void eigen_boxplus(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        QOut(a.out + 4 * i) = QMap(a.q + 4 * i) * eigen_exp(VMap(a.v + 3 * i));
}
void eigen_boxminus(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        VOut(a.out + 3 * i) = eigen_log(QMap(a.p + 4 * i).conjugate() * QMap(a.q + 4 * i));
}
// compose and its Jacobians J_q1 = R(q2)^T, J_q2 = I.
void eigen_compose_j(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const QMap q2(a.p + 4 * i);
        QOut(a.out + 4 * i) = QMap(a.q + 4 * i) * q2;
        MOut(a.J1 + 9 * i) = q2.toRotationMatrix().transpose();
        MOut(a.J2 + 9 * i).setIdentity();
    }
}

// ---- Eigen with local Quaterniond temporaries ----
void eigen_tmp_compose(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const Q q(QMap(a.q + 4 * i)), p(QMap(a.p + 4 * i));
        const Q r = q * p;
        QOut(a.out + 4 * i) = r;
    }
}
void eigen_tmp_rotate(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const Q q(QMap(a.q + 4 * i));
        const V v(VMap(a.v + 3 * i));
        const V r = q * v;
        VOut(a.out + 3 * i) = r;
    }
}

// ---- plain loops: the textbook formulas, no compensation ----
void plain_compose(const Arrays& A, std::size_t n) {
    const double* __restrict a = A.q;
    const double* __restrict b = A.p;
    double* __restrict out = A.out;
    for (std::size_t i = 0; i < n; ++i) {
        const double* q = a + 4 * i;
        const double* p = b + 4 * i;
        double* o = out + 4 * i;
        o[0] = q[0] * p[0] - q[1] * p[1] - q[2] * p[2] - q[3] * p[3];
        o[1] = q[0] * p[1] + q[1] * p[0] + q[2] * p[3] - q[3] * p[2];
        o[2] = q[0] * p[2] + q[2] * p[0] + q[3] * p[1] - q[1] * p[3];
        o[3] = q[0] * p[3] + q[3] * p[0] + q[1] * p[2] - q[2] * p[1];
    }
}
// v' = v + w t + u x t with t = 2 u x v (sign s = -1 for the inverse rotation).
template <int s>
void plain_rotate_signed(const Arrays& A, std::size_t n) {
    const double* __restrict qs = A.q;
    const double* __restrict vs = A.v;
    double* __restrict out = A.out;
    for (std::size_t i = 0; i < n; ++i) {
        const double* q = qs + 4 * i;
        const double* v = vs + 3 * i;
        const double w = q[0], x = s * q[1], y = s * q[2], z = s * q[3];
        const double tx = 2.0 * (y * v[2] - z * v[1]);
        const double ty = 2.0 * (z * v[0] - x * v[2]);
        const double tz = 2.0 * (x * v[1] - y * v[0]);
        out[3 * i + 0] = v[0] + w * tx + (y * tz - z * ty);
        out[3 * i + 1] = v[1] + w * ty + (z * tx - x * tz);
        out[3 * i + 2] = v[2] + w * tz + (x * ty - y * tx);
    }
}
void plain_to_matrix(const Arrays& A, std::size_t n) {
    const double* __restrict qs = A.q;
    double* __restrict out = A.out;
    for (std::size_t i = 0; i < n; ++i) {
        const double* q = qs + 4 * i;
        double* R = out + 9 * i;
        const double w = q[0], x = q[1], y = q[2], z = q[3];
        R[0] = 1 - 2 * (y * y + z * z);
        R[1] = 2 * (x * y - w * z);
        R[2] = 2 * (x * z + w * y);
        R[3] = 2 * (x * y + w * z);
        R[4] = 1 - 2 * (x * x + z * z);
        R[5] = 2 * (y * z - w * x);
        R[6] = 2 * (x * z - w * y);
        R[7] = 2 * (y * z + w * x);
        R[8] = 1 - 2 * (x * x + y * y);
    }
}
// Shepperd's method: the largest of w^2, x^2, y^2, z^2 from the trace and the diagonal.
void plain_from_matrix(const Arrays& A, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double* R = A.m + 9 * i;
        double* q = A.out + 4 * i;
        const double t = R[0] + R[4] + R[8];
        if (t >= R[0] && t >= R[4] && t >= R[8]) {
            const double r = std::sqrt(1 + t), s = 0.5 / r;
            q[0] = 0.5 * r, q[1] = (R[7] - R[5]) * s, q[2] = (R[2] - R[6]) * s,
            q[3] = (R[3] - R[1]) * s;
        } else if (R[0] >= R[4] && R[0] >= R[8]) {
            const double r = std::sqrt(1 + R[0] - R[4] - R[8]), s = 0.5 / r;
            q[0] = (R[7] - R[5]) * s, q[1] = 0.5 * r, q[2] = (R[1] + R[3]) * s,
            q[3] = (R[2] + R[6]) * s;
        } else if (R[4] >= R[8]) {
            const double r = std::sqrt(1 - R[0] + R[4] - R[8]), s = 0.5 / r;
            q[0] = (R[2] - R[6]) * s, q[1] = (R[1] + R[3]) * s, q[2] = 0.5 * r,
            q[3] = (R[5] + R[7]) * s;
        } else {
            const double r = std::sqrt(1 - R[0] - R[4] + R[8]), s = 0.5 / r;
            q[0] = (R[3] - R[1]) * s, q[1] = (R[2] + R[6]) * s, q[2] = (R[5] + R[7]) * s,
            q[3] = 0.5 * r;
        }
    }
}
// Exp and Log with libm: q = [cos(t/2), sin(t/2) v/t], v = 2 atan2(|qv|, w) qv/|qv|.
void plain_expmap(const Arrays& A, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double* v = A.v + 3 * i;
        double* q = A.out + 4 * i;
        const double t = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        const double s = t > 0 ? std::sin(0.5 * t) / t : 0.5;
        q[0] = std::cos(0.5 * t), q[1] = s * v[0], q[2] = s * v[1], q[3] = s * v[2];
    }
}
void plain_logmap(const Arrays& A, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double* q = A.q + 4 * i;
        double* v = A.out + 3 * i;
        const double w = q[0] < 0 ? -q[0] : q[0], g = q[0] < 0 ? -1.0 : 1.0;
        const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        const double f = s > 0 ? g * 2 * std::atan2(s, w) / s : 2 * g;
        v[0] = f * q[1], v[1] = f * q[2], v[2] = f * q[3];
    }
}

#ifdef QC_HAVE_SOPHUS
using S = Sophus::SO3d;
using SMap = Eigen::Map<const S>;
using SOut = Eigen::Map<S>;
void sophus_compose(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) SOut(a.out + 4 * i) = SMap(a.q + 4 * i) * SMap(a.p + 4 * i);
}
void sophus_rotate(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) VOut(a.out + 3 * i) = SMap(a.q + 4 * i) * VMap(a.v + 3 * i);
}
void sophus_rotate_inverse(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        VOut(a.out + 3 * i) = SMap(a.q + 4 * i).inverse() * VMap(a.v + 3 * i);
}
void sophus_to_matrix(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) MOut(a.out + 9 * i) = SMap(a.q + 4 * i).matrix();
}
void sophus_expmap(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) SOut(a.out + 4 * i) = S::exp(VMap(a.v + 3 * i));
}
void sophus_logmap(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) VOut(a.out + 3 * i) = SMap(a.q + 4 * i).log();
}
void sophus_slerp(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        SOut(a.out + 4 * i) =
            Sophus::interpolate(S(SMap(a.q + 4 * i)), S(SMap(a.p + 4 * i)), a.eta[i]);
}
void sophus_boxplus(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        SOut(a.out + 4 * i) = SMap(a.q + 4 * i) * S::exp(VMap(a.v + 3 * i));
}
void sophus_boxminus(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        VOut(a.out + 3 * i) = (SMap(a.p + 4 * i).inverse() * SMap(a.q + 4 * i)).log();
}
// The Jacobians a Sophus user assembles: J_r(v) = J_l(-v), J_r^-1(v) = J_l^-1(-v).
void sophus_compose_j(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const SMap q2(a.p + 4 * i);
        SOut(a.out + 4 * i) = SMap(a.q + 4 * i) * q2;
        MOut(a.J1 + 9 * i) = q2.inverse().matrix();
        MOut(a.J2 + 9 * i).setIdentity();
    }
}
void sophus_expmap_j(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const V v = VMap(a.v + 3 * i);
        SOut(a.out + 4 * i) = S::exp(v);
        MOut(a.J1 + 9 * i) = S::leftJacobian(-v);
    }
}
void sophus_logmap_j(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const V v = SMap(a.q + 4 * i).log();
        VOut(a.out + 3 * i) = v;
        MOut(a.J1 + 9 * i) = S::leftJacobianInverse(-v);
    }
}
void sophus_boxplus_j(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const V v = VMap(a.v + 3 * i);
        const S e = S::exp(v);
        SOut(a.out + 4 * i) = SMap(a.q + 4 * i) * e;
        MOut(a.J1 + 9 * i) = e.inverse().matrix();
        MOut(a.J2 + 9 * i) = S::leftJacobian(-v);
    }
}
void sophus_boxminus_j(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const V d = (SMap(a.p + 4 * i).inverse() * SMap(a.q + 4 * i)).log();
        VOut(a.out + 3 * i) = d;
        MOut(a.J1 + 9 * i) = S::leftJacobianInverse(-d);
        MOut(a.J2 + 9 * i) = -S::leftJacobianInverse(d);
    }
}
// SLERP and pow have no Jacobians in Sophus: a user chains its pieces (eq. 35), d = q2 (-) q1,
// w = eta d: J_q1 = R(Exp w)^T - eta J_r(w) J_l^-1(d), J_q2 = eta J_r(w) J_r^-1(d), d_eta = d;
// pow: v = Log q, J_q = t J_r(t v) J_r^-1(v), d_t = v.
void sophus_slerp_j(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const S q1(SMap(a.q + 4 * i));
        const V d = (q1.inverse() * SMap(a.p + 4 * i)).log(), w = a.eta[i] * d;
        const S e = S::exp(w);
        SOut(a.out + 4 * i) = q1 * e;
        const Eigen::Matrix3d ej = a.eta[i] * S::leftJacobian(-w);
        MOut(a.J1 + 9 * i) = e.inverse().matrix() - ej * S::leftJacobianInverse(d);
        MOut(a.J2 + 9 * i) = ej * S::leftJacobianInverse(-d);
        VOut(a.out + 4 * n + 3 * i) = d;
    }
}
void sophus_pow_unit_j(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double t = a.eta[i];
        const V v = SMap(a.q + 4 * i).log(), w = t * v;
        SOut(a.out + 4 * i) = S::exp(w);
        MOut(a.J1 + 9 * i) = t * S::leftJacobian(-w) * S::leftJacobianInverse(-v);
        VOut(a.out + 4 * n + 3 * i) = v;
    }
}
#endif

#ifdef QC_HAVE_MANIF
using F = manif::SO3d;
using FMap = Eigen::Map<const F>;
using FOut = Eigen::Map<F>;
using T = manif::SO3Tangentd;
using TMap = Eigen::Map<const T>;
using J3 = manif::SO3d::Jacobian;
void manif_compose(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        FOut(a.out + 4 * i) = FMap(a.q + 4 * i).compose(FMap(a.p + 4 * i));
}
void manif_rotate(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        VOut(a.out + 3 * i) = FMap(a.q + 4 * i).act(VMap(a.v + 3 * i));
}
void manif_rotate_inverse(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        VOut(a.out + 3 * i) = FMap(a.q + 4 * i).inverse().act(VMap(a.v + 3 * i));
}
void manif_to_matrix(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) MOut(a.out + 9 * i) = FMap(a.q + 4 * i).rotation();
}
void manif_expmap(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) FOut(a.out + 4 * i) = TMap(a.v + 3 * i).exp();
}
void manif_logmap(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) VOut(a.out + 3 * i) = FMap(a.q + 4 * i).log().coeffs();
}
void manif_slerp(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const FMap q1(a.q + 4 * i);
        FOut(a.out + 4 * i) = q1.plus(FMap(a.p + 4 * i).minus(q1) * a.eta[i]);
    }
}
void manif_boxplus(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        FOut(a.out + 4 * i) = FMap(a.q + 4 * i).plus(TMap(a.v + 3 * i));
}
void manif_boxminus(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        VOut(a.out + 3 * i) = FMap(a.q + 4 * i).minus(FMap(a.p + 4 * i)).coeffs();
}
void manif_compose_j(const Arrays& a, std::size_t n) {
    J3 j1, j2;
    for (std::size_t i = 0; i < n; ++i) {
        FOut(a.out + 4 * i) = FMap(a.q + 4 * i).compose(FMap(a.p + 4 * i), j1, j2);
        MOut(a.J1 + 9 * i) = j1, MOut(a.J2 + 9 * i) = j2;
    }
}
void manif_rotate_j(const Arrays& a, std::size_t n) {
    J3 j1, j2;
    for (std::size_t i = 0; i < n; ++i) {
        VOut(a.out + 3 * i) = FMap(a.q + 4 * i).act(VMap(a.v + 3 * i), j1, j2);
        MOut(a.J1 + 9 * i) = j1, MOut(a.J2 + 9 * i) = j2;
    }
}
void manif_expmap_j(const Arrays& a, std::size_t n) {
    J3 j;
    for (std::size_t i = 0; i < n; ++i) {
        FOut(a.out + 4 * i) = TMap(a.v + 3 * i).exp(j);
        MOut(a.J1 + 9 * i) = j;
    }
}
void manif_logmap_j(const Arrays& a, std::size_t n) {
    J3 j;
    for (std::size_t i = 0; i < n; ++i) {
        VOut(a.out + 3 * i) = FMap(a.q + 4 * i).log(j).coeffs();
        MOut(a.J1 + 9 * i) = j;
    }
}
void manif_boxplus_j(const Arrays& a, std::size_t n) {
    J3 j1, j2;
    for (std::size_t i = 0; i < n; ++i) {
        FOut(a.out + 4 * i) = FMap(a.q + 4 * i).plus(TMap(a.v + 3 * i), j1, j2);
        MOut(a.J1 + 9 * i) = j1, MOut(a.J2 + 9 * i) = j2;
    }
}
void manif_boxminus_j(const Arrays& a, std::size_t n) {
    J3 j1, j2;
    for (std::size_t i = 0; i < n; ++i) {
        VOut(a.out + 3 * i) = FMap(a.q + 4 * i).minus(FMap(a.p + 4 * i), j1, j2).coeffs();
        MOut(a.J1 + 9 * i) = j1, MOut(a.J2 + 9 * i) = j2;
    }
}
// manif has no SLERP and no pow: its pieces with their Jacobians, chained as a user would
// (d = q2 (-) q1, out = q1 (+) eta d; pow: v = Log q, out = Exp(t v)). d_eta = d, d_t = v.
void manif_slerp_j(const Arrays& a, std::size_t n) {
    J3 jd2, jd1, jo1, jow;
    for (std::size_t i = 0; i < n; ++i) {
        const FMap q1(a.q + 4 * i);
        const T d = FMap(a.p + 4 * i).minus(q1, jd2, jd1);
        const double eta = a.eta[i];
        FOut(a.out + 4 * i) = q1.plus(d * eta, jo1, jow);
        const J3 ej = eta * jow;
        MOut(a.J1 + 9 * i) = jo1 + ej * jd1;
        MOut(a.J2 + 9 * i) = ej * jd2;
        VOut(a.out + 4 * n + 3 * i) = d.coeffs();
    }
}
void manif_pow_unit_j(const Arrays& a, std::size_t n) {
    J3 jv, jo;
    for (std::size_t i = 0; i < n; ++i) {
        const T v = FMap(a.q + 4 * i).log(jv);
        const double t = a.eta[i];
        FOut(a.out + 4 * i) = (v * t).exp(jo);
        MOut(a.J1 + 9 * i) = t * jo * jv;
        VOut(a.out + 4 * n + 3 * i) = v.coeffs();
    }
}
#endif

const Peer table[] = {
    {"compose", "eigen", eigen_compose},
    {"compose", "eigen_tmp", eigen_tmp_compose},
    {"compose", "plain", plain_compose},
    {"rotate", "eigen", eigen_rotate},
    {"rotate", "eigen_tmp", eigen_tmp_rotate},
    {"rotate", "plain", plain_rotate_signed<1>},
    {"rotate_inverse", "eigen", eigen_rotate_inverse},
    {"rotate_inverse", "plain", plain_rotate_signed<-1>},
    {"to_matrix", "eigen", eigen_to_matrix},
    {"to_matrix", "plain", plain_to_matrix},
    {"from_matrix", "eigen", eigen_from_matrix},
    {"from_matrix", "plain", plain_from_matrix},
    {"expmap", "eigen", eigen_expmap},
    {"expmap", "plain", plain_expmap},
    {"logmap", "eigen", eigen_logmap},
    {"logmap", "plain", plain_logmap},
    {"slerp", "eigen", eigen_slerp},
    {"boxplus", "eigen", eigen_boxplus},
    {"boxminus", "eigen", eigen_boxminus},
    {"compose_j", "eigen", eigen_compose_j},
#ifdef QC_HAVE_SOPHUS
    {"compose", "sophus", sophus_compose},
    {"rotate", "sophus", sophus_rotate},
    {"rotate_inverse", "sophus", sophus_rotate_inverse},
    {"to_matrix", "sophus", sophus_to_matrix},
    {"expmap", "sophus", sophus_expmap},
    {"logmap", "sophus", sophus_logmap},
    {"slerp", "sophus", sophus_slerp},
    {"boxplus", "sophus", sophus_boxplus},
    {"boxminus", "sophus", sophus_boxminus},
    {"compose_j", "sophus", sophus_compose_j},
    {"expmap_j", "sophus", sophus_expmap_j},
    {"logmap_j", "sophus", sophus_logmap_j},
    {"boxplus_j", "sophus", sophus_boxplus_j},
    {"boxminus_j", "sophus", sophus_boxminus_j},
    {"slerp_j", "sophus", sophus_slerp_j},
    {"pow_unit_j", "sophus", sophus_pow_unit_j},
#endif
#ifdef QC_HAVE_MANIF
    {"compose", "manif", manif_compose},
    {"rotate", "manif", manif_rotate},
    {"rotate_inverse", "manif", manif_rotate_inverse},
    {"to_matrix", "manif", manif_to_matrix},
    {"expmap", "manif", manif_expmap},
    {"logmap", "manif", manif_logmap},
    {"slerp", "manif", manif_slerp},
    {"boxplus", "manif", manif_boxplus},
    {"boxminus", "manif", manif_boxminus},
    {"compose_j", "manif", manif_compose_j},
    {"rotate_j", "manif", manif_rotate_j},
    {"expmap_j", "manif", manif_expmap_j},
    {"logmap_j", "manif", manif_logmap_j},
    {"boxplus_j", "manif", manif_boxplus_j},
    {"boxminus_j", "manif", manif_boxminus_j},
    {"slerp_j", "manif", manif_slerp_j},
    {"pow_unit_j", "manif", manif_pow_unit_j},
#endif
};
}  // namespace

const Peer* peers(std::size_t* count) {
    *count = std::size(table);
    return table;
}
}  // namespace QC_PEER_NS
}  // namespace qcbench

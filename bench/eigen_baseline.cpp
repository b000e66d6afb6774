// SPDX-License-Identifier: MIT
// Eigen baselines (compiled -O3 -march=native): what a C++ user writes with Eigen::Quaterniond.
#include <Eigen/Geometry>

#include "baseline.hpp"

namespace qcbench {
using Q = Eigen::Quaterniond;
using V = Eigen::Vector3d;
using QMap = Eigen::Map<const Q>;
using V3Map = Eigen::Map<const V>;

void eigen_compose(const double* a, const double* b, double* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        Eigen::Map<Q>(out + 4 * i) = QMap(a + 4 * i) * QMap(b + 4 * i);
}
void eigen_rotate(const double* q, const double* v, double* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        Eigen::Map<V>(out + 3 * i) = QMap(q + 4 * i) * V3Map(v + 3 * i);
}
void eigen_expmap(const double* v, double* q, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const V w = V3Map(v + 3 * i);
        const double t = w.norm();
        Eigen::Map<Q>(q + 4 * i) =
            t > 0.0 ? Q(Eigen::AngleAxisd(t, w / t)) : Q::Identity();
    }
}
void eigen_logmap(const double* q, double* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::AngleAxisd aa(QMap(q + 4 * i));
        Eigen::Map<V>(v + 3 * i) = aa.angle() * aa.axis();
    }
}
void eigen_slerp(const double* a, const double* b, const double* eta, double* out,
                 std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        Eigen::Map<Q>(out + 4 * i) = QMap(a + 4 * i).slerp(eta[i], QMap(b + 4 * i));
}
void eigen_boxplus(const double* q, const double* v, double* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const V w = V3Map(v + 3 * i);
        const double t = w.norm();
        const Q e = t > 0.0 ? Q(Eigen::AngleAxisd(t, w / t)) : Q::Identity();
        Eigen::Map<Q>(out + 4 * i) = QMap(q + 4 * i) * e;
    }
}
void eigen_boxminus(const double* q, const double* p, double* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::AngleAxisd aa(QMap(p + 4 * i).conjugate() * QMap(q + 4 * i));
        Eigen::Map<V>(out + 3 * i) = aa.angle() * aa.axis();
    }
}
void eigen_to_matrix(const double* q, double* R, std::size_t n) {
    using M = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
    for (std::size_t i = 0; i < n; ++i) Eigen::Map<M>(R + 9 * i) = QMap(q + 4 * i).toRotationMatrix();
}
void plain_compose(const double* __restrict a, const double* __restrict b,
                   double* __restrict out, std::size_t n) {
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
void plain_rotate(const double* __restrict qs, const double* __restrict vs,
                  double* __restrict out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double* q = qs + 4 * i;
        const double* v = vs + 3 * i;
        // t = 2 u x v, v' = v + w t + u x t
        const double tx = 2.0 * (q[2] * v[2] - q[3] * v[1]);
        const double ty = 2.0 * (q[3] * v[0] - q[1] * v[2]);
        const double tz = 2.0 * (q[1] * v[1] - q[2] * v[0]);
        out[3 * i + 0] = v[0] + q[0] * tx + (q[2] * tz - q[3] * ty);
        out[3 * i + 1] = v[1] + q[0] * ty + (q[3] * tx - q[1] * tz);
        out[3 * i + 2] = v[2] + q[0] * tz + (q[1] * ty - q[2] * tx);
    }
}
void stream_copy(const double* src, double* dst, std::size_t m) {
    for (std::size_t i = 0; i < m; ++i) dst[i] = src[i];
}
}  // namespace qcbench

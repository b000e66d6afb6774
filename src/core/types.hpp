// SPDX-License-Identifier: MIT
// Value types of the core: a quaternion is a scalar and an Eigen 3-vector; matrices are
// row-major so that the C ABI's double[9] maps onto them without a transpose.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "../lanes/trig.hpp"

namespace quatcalc {

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Mat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

using lanes::kPi;

// q = [w, v] (eq. 1). Storage order w, x, y, z is the ABI's.
struct Quat {
    double w = 1.0;
    Vec3 v = Vec3::Zero();

    Quat() = default;
    Quat(double w_, const Vec3& v_) : w(w_), v(v_) {}
    Quat(double w_, double x, double y, double z) : w(w_), v(x, y, z) {}

    static Quat identity() { return Quat(1.0, 0.0, 0.0, 0.0); }
    static Quat load(const double* p) { return Quat(p[0], p[1], p[2], p[3]); }
    void store(double* p) const {
        p[0] = w;
        p[1] = v.x();
        p[2] = v.y();
        p[3] = v.z();
    }
    Quat operator-() const { return Quat(-w, -v); }
    Quat operator*(double s) const { return Quat(w * s, v * s); }
};

}  // namespace quatcalc

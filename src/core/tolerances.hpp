// SPDX-License-Identifier: MIT
// The library's acceptance bounds for rotations, in one place: the C layer checks arguments
// with them and the SIMD batch kernels (which include no Eigen header) repeat the check in
// vector form. Their values are published by qc_unit_tolerance() and
// qc_rotation_matrix_tolerance().
#pragma once

namespace quatcalc {

// A rotation quaternion may be this far from norm 1 (it is then used as q/|q|).
constexpr double kUnitTolerance = 1e-5;
// A rotation matrix may have entries of R^T R - I this large (qc_from_matrix).
constexpr double kRotationMatrixTolerance = 1e-5;

// | n - 1 | <= kUnitTolerance, false for NaN.
constexpr bool within_unit_tolerance(double n) {
    return n - 1.0 <= kUnitTolerance && 1.0 - n <= kUnitTolerance;
}

}  // namespace quatcalc

// SPDX-License-Identifier: MIT
// Baselines compiled -O3 -march=native in eigen_baseline.cpp: Eigen::Quaterniond loops (the
// loops are inside that file, so Eigen's code is inlined in them) and a STREAM-like copy.
#pragma once

#include <cstddef>

namespace qcbench {
// Arrays of n Eigen quaternions (x, y, z, w storage), n 3-vectors, n 9-entry matrices.
void eigen_compose(const double* a, const double* b, double* out, std::size_t n);
void eigen_rotate(const double* q, const double* v, double* out, std::size_t n);
void eigen_expmap(const double* v, double* q, std::size_t n);    // AngleAxis -> Quaternion
void eigen_logmap(const double* q, double* v, std::size_t n);    // Quaternion -> AngleAxis
void eigen_slerp(const double* a, const double* b, const double* eta, double* out,
                 std::size_t n);
void eigen_to_matrix(const double* q, double* R, std::size_t n);
// The circle operators (eq. 32-33) as an Eigen user writes them: q * Quaternion(AngleAxis(v))
// and AngleAxis(p^-1 q) -> angle * axis.
void eigen_boxplus(const double* q, const double* v, double* out, std::size_t n);
void eigen_boxminus(const double* q, const double* p, double* out, std::size_t n);
// The textbook formulas (eq. 3, eq. 17 in Rodrigues' form) in plain loops over w, x, y, z
// arrays, compiled like the Eigen loops: what the hardware does with no compensation at all
// (GCC 12 stores Eigen's quaternion product through the stack, which costs it a stalled
// store-to-load forwarding per element; these loops show the machine without that).
void plain_compose(const double* a, const double* b, double* out, std::size_t n);
void plain_rotate(const double* q, const double* v, double* out, std::size_t n);
// dst[i] = src[i] for m doubles (reads m, writes m doubles).
void stream_copy(const double* src, double* dst, std::size_t m);
}  // namespace qcbench

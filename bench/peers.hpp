// SPDX-License-Identifier: MIT
// The peers of the benchmark: loops over n elements written as a user of each library writes
// them. peers.cpp is compiled twice (GCC and Clang, -O3 -march=native); each object defines
// its table in its own namespace (QC_PEER_NS) and renames the peer libraries' namespaces, so
// the two objects share no inline function (the linker would otherwise keep one compiler's
// copy for both).
#pragma once

#include <cstddef>

namespace qcbench {

// Inputs and outputs of one benchmark: n unit quaternions q and p (w, x, y, z, or x, y, z, w
// for the Eigen-based peers: any order of a unit quaternion is one), n 3-vectors v (rotation
// vectors, 1-5 rad), n rotation matrices m (row-major), n interpolation parameters eta, and
// outputs out (room for n matrices), J1 and J2 (n 3x3 each).
struct Arrays {
    const double *q, *p, *v, *m, *eta;
    double *out, *J1, *J2;
};
using Loop = void (*)(const Arrays&, std::size_t n);

// op: compose, rotate, rotate_inverse, to_matrix, from_matrix, expmap, logmap, slerp,
// boxplus, boxminus, and the value + Jacobian calls compose_j, rotate_j, expmap_j, logmap_j,
// boxplus_j, boxminus_j, slerp_j, pow_unit_j (their d_eta or d_t at out + 4 n). who: eigen,
// eigen_tmp, plain, sophus, manif.
struct Peer {
    const char* op;
    const char* who;
    Loop run;
};

// dst[i] = src[i] for m doubles (the GCC object defines it): the memory-bound baseline.
void stream_copy(const double* src, double* dst, std::size_t m);

namespace gcc {
const Peer* peers(std::size_t* count);
}
namespace clang {
const Peer* peers(std::size_t* count);
}
}  // namespace qcbench

// SPDX-License-Identifier: MIT
// The kernel table of the fast tier (qc_fast_*_n), one per code path like the accurate table
// (table.hpp) and chosen with it: fast::active() is the table of the path batch::active() runs.
// The same contract as the accurate kernels: a kernel stores whole blocks whose every element
// it reproduces and returns the index of the first element it did not store; a null kernel
// means "all scalar". The lanes functions of the fast tier use IEEE operations only, so a
// kernel's results are bitwise those of the single-element functions.
#pragma once

#include "table.hpp"

namespace quatcalc {
namespace batch {
namespace fast {

struct Kernels {
    const char* name;
    std::size_t width;               // elements per block
    Kernel compose_nn = nullptr;     // out_i = a_i b_i
    Kernel compose_1n = nullptr;     // out_i = a b_i
    Kernel compose_n1 = nullptr;     // out_i = a_i b
    Kernel between_nn = nullptr;     // out_i = a_i^* b_i
    Kernel rotate_nn = nullptr;      // out_i = R(a_i) b_i
    Kernel apply_1n = nullptr;       // out_i = R b_i, a = R (9 doubles, row-major)
    Kernel rotinv_nn = nullptr;      // out_i = R(a_i)^T b_i
    Kernel applyt_1n = nullptr;      // out_i = R^T b_i, a = R
    Kernel to_matrix_n = nullptr;    // out_i = R(a_i) (n x 9), b unused
    Kernel normalize_n = nullptr;    // out_i = a_i / |a_i| (direct range), b unused
    JKernel compose_j_nn = nullptr;  // a_i b_i; R(b_i)^T, I
    JKernel rotate_j_nn = nullptr;   // R(a_i) b_i; -R(a_i) [b_i x], R(a_i)
    // qc_fast_compose's quick path in one vector: true when it stored out (the same bits)
    bool (*compose_one)(const double* a, const double* b, double* out) = nullptr;
    // the circle functions (src/lanes/fast_circle.hpp)
    Kernel expmap_n = nullptr;      // out_i = Exp(a_i) (a: n x 3), b unused
    Kernel logmap_n = nullptr;      // out_i = Log(a_i) (out: n x 3), b unused
    Kernel boxplus_n = nullptr;     // out_i = a_i (+) b_i (b: n x 3)
    Kernel boxminus_n = nullptr;    // out_i = a_i (-) b_i (out: n x 3)
    SlerpKernel slerp_n = nullptr;  // out_i = slerp(a_i, b_i, eta_i or eta1)
    // out_i = the quaternion of the rotation nearest to a_i (a: n x 9), b unused
    Kernel from_matrix_n = nullptr;
    JKernel boxplus_j_nn = nullptr;   // a_i (+) b_i; R(Exp b_i)^T, J_r(b_i)
    JKernel boxminus_j_nn = nullptr;  // a_i (-) b_i; J_r^-1(out_i), -J_r^-1(out_i)^T
};

extern const Kernels kPortable;
#if defined(__x86_64__) || defined(_M_X64)
extern const Kernels kAvx2;
extern const Kernels kAvx512;
#endif

// The table of the active dispatch path (never null). Inline, so that a single call reads it
// with the accurate table's one load and two compares (no call).
inline const Kernels& active() {
#if defined(__x86_64__) || defined(_M_X64)
    const batch::Kernels* k = &batch::active();
    if (k == &batch::kAvx512) return kAvx512;
    if (k == &batch::kAvx2) return kAvx2;
#endif
    return kPortable;
}

}  // namespace fast
}  // namespace batch
}  // namespace quatcalc

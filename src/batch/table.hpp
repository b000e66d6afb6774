// SPDX-License-Identifier: MIT
// The batch kernel table: one per code path (portable, AVX2, AVX-512), chosen at run time by
// dispatch.cpp. A kernel handles whole blocks of `width` elements starting at element i while
// every element of the block is one it reproduces, and returns the index of the first element
// it did not store (a block holding such an element, or the tail shorter than a block); the
// caller then runs the scalar core on those elements and calls the kernel again. A null kernel
// means "all scalar". Kernels run the core's own arithmetic (lanes), so their results are
// bitwise those of the single-element functions.
#pragma once

#include <atomic>
#include <cstddef>

namespace quatcalc {
namespace batch {

// (i, n, a, b, out) -> first index not stored. a, b are n x 4 / n x 3 arrays, or a single
// element for the broadcast forms.
using Kernel = std::size_t (*)(std::size_t i, std::size_t n, const double* a, const double* b,
                               double* out);
// (i, n, q1, q2, eta, eta1, out), eta an n-array or null (then eta1 for every element).
using SlerpKernel = std::size_t (*)(std::size_t i, std::size_t n, const double* q1,
                                    const double* q2, const double* eta, double eta1, double* out);

// (i, n, a, b, out, J1, J2) -> first index not stored, for the value-and-Jacobian forms: out
// as for Kernel, J1 and J2 n x 9 (row-major 3x3 per element), each stored only when non-null
// (one-Jacobian operations ignore J2; unary ones b).
using JKernel = std::size_t (*)(std::size_t i, std::size_t n, const double* a, const double* b,
                                double* out, double* J1, double* J2);

// (i, n, a, b, s, out, J1, J2, d) -> first index not stored, for the value-and-Jacobian forms
// with a scalar per element s (an n-array: SLERP's eta, pow's t) and a derivative by it d
// (n x 3) besides the Jacobians (n x 9); each output but out stored only when non-null (b null
// and J2 ignored for pow).
using SJKernel = std::size_t (*)(std::size_t i, std::size_t n, const double* a, const double* b,
                                 const double* s, double* out, double* J1, double* J2, double* d);

// (i, n, seq, in, out) -> first index not stored, for the Euler-angle conversions of a valid
// sequence code seq (src/lanes/euler.hpp): in and out n-arrays of angles (3), quaternions (4) or
// matrices (9).
using EulerKernel = std::size_t (*)(std::size_t i, std::size_t n, int seq, const double* in,
                                    double* out);

// Slots are filled by name; an unfilled slot is null.
struct Kernels {
    const char* name;
    std::size_t width;              // elements per block
    Kernel compose_nn = nullptr;    // out_i = a_i b_i
    Kernel compose_1n = nullptr;    // out_i = a b_i
    Kernel compose_n1 = nullptr;    // out_i = a_i b
    Kernel between_nn = nullptr;    // out_i = a_i^* b_i, a_i and b_i unit
    Kernel rotate_nn = nullptr;     // out_i = R(a_i) b_i
    Kernel rotate_1n = nullptr;     // out_i = R(a) b_i
    Kernel rotinv_nn = nullptr;     // out_i = R(a_i)^T b_i
    Kernel rotinv_1n = nullptr;     // out_i = R(a)^T b_i
    Kernel to_matrix_n = nullptr;   // out_i = R(a_i) (n x 9), b unused
    Kernel inverse_n = nullptr;     // out_i = a_i^-1, b unused
    Kernel normalize_n = nullptr;   // out_i = a_i / |a_i|, b unused
    Kernel expmap_n = nullptr;      // out_i = Exp(a_i) (a: n x 3), b unused
    Kernel logmap_n = nullptr;      // out_i = Log(a_i) (out: n x 3), b unused
    SlerpKernel slerp_n = nullptr;  // out_i = slerp(a_i, b_i, eta_i or eta1)
    Kernel boxminus_n = nullptr;    // out_i = a_i (-) b_i (out: n x 3)
    Kernel boxplus_n = nullptr;     // out_i = a_i (+) b_i (b: n x 3)
    // out_i = the quaternion of the rotation nearest to a_i (a: n x 9), b unused
    Kernel from_matrix_n = nullptr;
    // value and Jacobians (eq. 74-85), a_i, b_i rotations as the C layer uses them:
    JKernel compose_j_n = nullptr;    // a_i b_i; R(b_i)^T, I
    JKernel between_j_n = nullptr;    // a_i^-1 b_i; -R(a_i^-1 b_i)^T, I
    JKernel inverse_j_n = nullptr;    // a_i^-1; -R(a_i)
    JKernel rotate_j_n = nullptr;     // R(a_i) b_i; -R(a_i) [b_i x], R(a_i)
    JKernel rotinv_j_n = nullptr;     // R(a_i)^T b_i; [out_i x], R(a_i)^T
    JKernel expmap_j_n = nullptr;     // Exp(a_i); J_r(a_i)
    JKernel logmap_j_n = nullptr;     // Log(a_i); J_r^-1(out_i)
    JKernel boxplus_j_n = nullptr;    // a_i (+) b_i; R(Exp b_i)^T, J_r(b_i)
    JKernel boxminus_j_n = nullptr;   // a_i (-) b_i; J_r^-1(out_i), -J_r^-1(out_i)^T
    SJKernel slerp_j_n = nullptr;     // slerp(a_i, b_i, s_i); eq. 35's J_q1, J_q2, d = b_i (-) a_i
    SJKernel pow_unit_j_n = nullptr;  // a_i^s_i; s_i J_r(s_i d) J_r^-1(d), d = Log a_i
    // Single-element compose for qc_compose: writes out = a b and returns true, or returns
    // false without writing (operands outside the exact-product range, or a non-finite result)
    // for the scalar core to handle.
    bool (*compose_one)(const double* a, const double* b, double* out) = nullptr;
    // The same for qc_rotate (inverse = false) and qc_rotate_inverse (inverse = true).
    bool (*rotate_one)(const double* q, const double* v, double* out, bool inverse) = nullptr;
    // One-element forms of the kernels above for the single-element entry points: the block of
    // the path's width-1 kernel (the same lanes function, on Fma1) run once, with no block loop
    // (to_matrix_one: single.hpp's 4-lane form); true when out was stored (bitwise the batch
    // element), false (nothing written) to decline. Null on the portable path (the scalar
    // core). Arguments as the slot of the same name (b unused for the unary ones).
    using One = bool (*)(const double* a, const double* b, double* out);
    One between_one = nullptr;
    One to_matrix_one = nullptr;
    One inverse_one = nullptr;
    One normalize_one = nullptr;
    One expmap_one = nullptr;
    One logmap_one = nullptr;
    One boxminus_one = nullptr;
    One boxplus_one = nullptr;
    One from_matrix_one = nullptr;
    bool (*slerp_one)(const double* q1, const double* q2, double eta, double* out) = nullptr;
    // The same kernels at width 1 (the value-and-Jacobian entry points call them with i = 0,
    // n = 1: 1 when stored, 0 when declined), or null (portable: the scalar core).
    const Kernels* single = nullptr;
    // Euler angles of sequence seq (qc_*_euler_n): angles (n x 3) to quaternions (n x 4) or
    // matrices (n x 9), and unit quaternions or rotation matrices to angles.
    EulerKernel from_euler_n = nullptr;
    EulerKernel to_euler_n = nullptr;
    EulerKernel matrix_from_euler_n = nullptr;
    EulerKernel matrix_to_euler_n = nullptr;
    // Rodrigues parameters (src/batch/rodrigues_blocks.hpp), b unused:
    Kernel to_mrp_n = nullptr;        // out_i = sigma(a_i), QC_MRP_SHORTEST (out: n x 3)
    Kernel to_mrp_given_n = nullptr;  // out_i = sigma(a_i), QC_MRP_AS_GIVEN (out: n x 3)
    Kernel from_mrp_n = nullptr;      // out_i = q(a_i) (a: n x 3)
    Kernel mrp_shadow_n = nullptr;    // out_i = -a_i/|a_i|^2 (a, out: n x 3)
    Kernel to_gibbs_n = nullptr;      // out_i = g(a_i) (out: n x 3)
    Kernel from_gibbs_n = nullptr;    // out_i = q(a_i) (a: n x 3)
    // The means' element check: stores nothing, stops at the first block with an element that
    // lanes::mean_element_ok does not accept (a: q, n x 4; b: w, n).
    Kernel mean_ok_n = nullptr;
    // The chordal mean's scatter over the first `blocks` blocks of kReductionLanes elements (q,
    // w, the largest weight wm), added to the partial sums acc (kScatterEntries x
    // kReductionLanes, row-major): lanes::scatter_add per lane.
    void (*scatter_n)(std::size_t blocks, const double* q, const double* w, double wm,
                      double* acc) = nullptr;
    // qc_align_vectors' element check (a, b: n x 3, w: n): stores nothing, stops at the first
    // block with an element that lanes::align_element_ok does not accept.
    std::size_t (*align_ok_n)(std::size_t i, std::size_t n, const double* a, const double* b,
                              const double* w) = nullptr;
    // Wahba's profile (lanes::profile_add per lane) from pair i (a multiple of
    // kReductionLanes) on, in whole blocks of kReductionLanes pairs while profile_exact holds,
    // the data scaled by scale = {2^-ea, 2^-eb, 2^-ew}: the partial sums hi, lo (9 x
    // kReductionLanes each, row-major) updated, *effective and *last as the core counts them.
    // Returns the first pair not added.
    std::size_t (*profile_n)(std::size_t i, std::size_t n, const double* a, const double* b,
                             const double* w, const double* scale, double* hi, double* lo,
                             std::size_t* effective, std::size_t* last) = nullptr;
};

namespace detail {
// The active table, null until the first use; inline so that every entry point reads it with
// one load (no call, no guard of a function-local static).
extern std::atomic<const Kernels*> g_active;
const Kernels& first_active();
}  // namespace detail

// The active table (never null). Thread-safe; the first call makes the automatic choice.
inline const Kernels& active() {
    const Kernels* k = detail::g_active.load(std::memory_order_acquire);
    return k != nullptr ? *k : detail::first_active();
}
// Selects by name ("portable", "avx2", "avx512", "auto"); returns false for an unknown name or
// a path this CPU or build lacks (active table unchanged).
bool select(const char* name, bool* unknown);
// Whether a named path can run here; false with *unknown = true for an unknown name.
bool supported(const char* name, bool* unknown);

// The width-1 form of a kernel slot on the active path: true when it stored out (bitwise the
// core's result), false (nothing written) for the caller's full checks and the scalar core.
// (The value-and-Jacobian slots take their Jacobian outputs after out, null where not wanted.)
template <class K, class... Out>
inline bool one(K Kernels::*slot, const double* a, const double* b, Out*... out) {
    const Kernels* s = active().single;
    return s != nullptr && (s->*slot)(0, 1, a, b, out...) == 1;
}
// The one-element form of a slot (Kernels::One) on the active path: true when it stored out,
// false (nothing written) as for one().
inline bool one_elem(Kernels::One Kernels::*slot, const double* a, const double* b, double* out) {
    const Kernels::One f = active().*slot;
    return f != nullptr && f(a, b, out);
}
inline bool one_slerp(const double* q1, const double* q2, double eta, double* out) {
    const auto f = active().slerp_one;
    return f != nullptr && f(q1, q2, eta, out);
}

#if defined(__x86_64__) || defined(_M_X64)
extern const Kernels kAvx2;
extern const Kernels kAvx512;
#endif

}  // namespace batch
}  // namespace quatcalc

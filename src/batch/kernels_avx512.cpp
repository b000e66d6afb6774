// SPDX-License-Identifier: MIT
// AVX-512 batch kernels (compiled with -mavx512f -mavx512dq -mavx512vl; -ffp-contract=off
// keeps FMA out, so results stay bitwise those of the scalar core). Blocks of 8 elements;
// array-of-structures data is transposed in registers with two-source permutes.
// GCC 12 warns falsely about _mm512_undefined_pd() inside its own intrinsics (clang knows
// neither the warning nor the false positive).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <immintrin.h>

#include <cstddef>
#include <cstring>
#include <type_traits>

#include "../lanes/alignment.hpp"
#include "../lanes/circle.hpp"
#include "../lanes/euler.hpp"
#include "../lanes/fast.hpp"
#include "../lanes/fast_circle.hpp"
#include "../lanes/fast_jacobians.hpp"
#include "../lanes/fast_rotation.hpp"
#include "../lanes/jacobians.hpp"
#include "../lanes/mean.hpp"
#include "../lanes/rodrigues.hpp"
#include "../lanes/rotation.hpp"
#include "fast_table.hpp"
#include "table.hpp"

namespace {

// In this order: each uses the ones before it.
// clang-format off
#include "traits_avx2.hpp"
#include "traits_avx512.hpp"
#include "pair.hpp"
#include "single.hpp"
#include "blocks.hpp"
#include "euler_blocks.hpp"
#include "rodrigues_blocks.hpp"
#include "fast_circle_blocks.hpp"
#include "fast_blocks.hpp"
// clang-format on

// The width-1 kernels of this path, for the single-element entry points.
const quatcalc::batch::Kernels kSingle = make_table<Fma1>("avx512");
}  // namespace

namespace quatcalc {
namespace batch {
const Kernels kAvx512 =
    with_rodrigues<Avx512>(with_euler<Avx512>(make_table<Avx512>("avx512", &kSingle)));
const fast::Kernels fast::kAvx512 = make_fast_table<Avx512>("avx512");
}  // namespace batch
}  // namespace quatcalc

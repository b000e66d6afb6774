// SPDX-License-Identifier: MIT
// AVX2 batch kernels (this file is compiled with -mavx2 -mfma; the library is built with
// -ffp-contract=off, so no FMA is formed and results stay bitwise those of the scalar core).
// Blocks of 4 elements; array-of-structures data is transposed in registers.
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
#include "pair.hpp"
#include "single.hpp"
#include "blocks.hpp"
#include "euler_blocks.hpp"
#include "rodrigues_blocks.hpp"
#include "fast_circle_blocks.hpp"
#include "fast_blocks.hpp"
// clang-format on

// The width-1 kernels of this path, for the single-element entry points.
const quatcalc::batch::Kernels kSingle = make_table<Fma1>("avx2");
}  // namespace

namespace quatcalc {
namespace batch {
const Kernels kAvx2 = with_rodrigues<Avx2>(with_euler<Avx2>(make_table<Avx2>("avx2", &kSingle)));
const fast::Kernels fast::kAvx2 = make_fast_table<Avx2>("avx2");
}  // namespace batch
}  // namespace quatcalc

// SPDX-License-Identifier: MIT
// The fast tier follows the accurate tier's dispatch path (dispatch.cpp): one choice for both.
#include "fast_table.hpp"

namespace quatcalc {
namespace batch {
namespace fast {
namespace {
const Kernels kPortable{"portable", 1};
}

const Kernels& active() {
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

// SPDX-License-Identifier: MIT
// The fast tier follows the accurate tier's dispatch path (dispatch.cpp): one choice for both,
// read by fast::active() (fast_table.hpp).
#include "fast_table.hpp"

namespace quatcalc {
namespace batch {
namespace fast {

const Kernels kPortable{"portable", 1};

}  // namespace fast
}  // namespace batch
}  // namespace quatcalc

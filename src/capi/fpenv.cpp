// SPDX-License-Identifier: MIT
#include "fpenv.hpp"

namespace quatcalc {
namespace capi {
namespace fpenv {
thread_local const State* t_caller = nullptr;
}  // namespace fpenv
}  // namespace capi
}  // namespace quatcalc

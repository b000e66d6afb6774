// SPDX-License-Identifier: MIT
// A C++ exception thrown by a qc_rate_fn callback is the callback's failure, not the library's:
// qc_integrate_rate_fn returns QC_ERR_CALLBACK (not QC_ERR_INTERNAL), with what() in the
// message, q1 untouched, for fixed and adaptive steps and for exceptions not derived from
// std::exception. Plain C++ against the C header (the other suites are C).
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "quatcalc.h"

namespace {
int failures = 0;
void check(bool ok, const char* what) {
    if (!ok) {
        std::printf("FAILED: %s (message: %s)\n", what, qc_last_error_message());
        ++failures;
    }
}
extern "C" int32_t throwing_rate(double t, void* user, double w[3]) {
    w[0] = w[1] = w[2] = 0.1;
    if (t > 0.5) {
        if (user) throw 42;
        throw std::runtime_error("table lookup failed");
    }
    return 0;
}
}  // namespace

int main() {
    const double q0[4] = {1, 0, 0, 0};
    for (int adaptive = 0; adaptive < 2; ++adaptive)
        for (int foreign = 0; foreign < 2; ++foreign) {
            double q1[4] = {7, 7, 7, 7};
            size_t steps = 99;
            const qc_status s = qc_integrate_rate_fn(throwing_rate, foreign ? &failures : nullptr, q0, 0.0, 1.0,
                                                     adaptive ? 0 : 10, adaptive ? 1e-8 : 0.0, q1, &steps);
            check(s == QC_ERR_CALLBACK, "status QC_ERR_CALLBACK");
            check(q1[0] == 7 && q1[1] == 7 && q1[2] == 7 && q1[3] == 7, "q1 untouched");
            check(std::strstr(qc_last_error_message(), "threw") != nullptr, "message says threw");
            if (!foreign)
                check(std::strstr(qc_last_error_message(), "table lookup failed") != nullptr, "message has what()");
        }
    check(std::strstr(qc_status_string(QC_ERR_CALLBACK), "QC_ERR_CALLBACK") != nullptr, "qc_status_string");
    std::printf("callback exceptions: %d failures\n", failures);
    return failures == 0 ? 0 : 1;
}

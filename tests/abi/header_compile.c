/* SPDX-License-Identifier: MIT */
/* The public header must compile as C89 (-pedantic -Werror) and as C++98/C++17: this file is
 * compiled with those flags by tests/abi/CMakeLists.txt. Nothing else may be needed before it. */
#include "quatcalc.h"

int main(void) {
    qc_status s = QC_OK;
    return s == QC_OK && qc_version_number() == QC_VERSION_NUMBER ? 0 : 1;
}

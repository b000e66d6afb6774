/* SPDX-License-Identifier: MIT */
/* Prints the version macros of the header it is compiled with and the version of the library it
 * runs with, for qctools.version check (CTest abi_version). */
#include <stdio.h>

#include <quatcalc.h>

int main(void) {
    printf("macros %d %d %d\n", QC_VERSION_MAJOR, QC_VERSION_MINOR, QC_VERSION_PATCH);
    printf("number %ld\n", (long)QC_VERSION_NUMBER);
    printf("string %s\n", QC_VERSION_STRING);
    printf("library_number %lu\n", (unsigned long)qc_version_number());
    printf("library_string %s\n", qc_version_string());
    return 0;
}

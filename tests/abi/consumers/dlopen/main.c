/* SPDX-License-Identifier: MIT */
/* Consumer (3): loads the library at run time by its SONAME and calls through dlsym, the way
 * plugin hosts and foreign-function interfaces use it. argv[1] is the SONAME. */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>

#include <quatcalc.h>

typedef qc_status (*compose_fn)(const double *, const double *, double *);
typedef uint32_t (*version_fn)(void);

int main(int argc, char **argv) {
    const char *soname = argc > 1 ? argv[1] : "libquatcalc.so.1";
    const double i[4] = {0.0, 1.0, 0.0, 0.0}, j[4] = {0.0, 0.0, 1.0, 0.0};
    double k[4];
    void *h = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
    compose_fn compose;
    version_fn version;
    if (!h) {
        fprintf(stderr, "dlopen(%s): %s\n", soname, dlerror());
        return 1;
    }
    /* POSIX's sanctioned way to convert the object pointer of dlsym to a function pointer */
    *(void **)(&compose) = dlsym(h, "qc_compose");
    *(void **)(&version) = dlsym(h, "qc_version_number");
    if (!compose || !version || version() != QC_VERSION_NUMBER) return 1;
    if (dlsym(h, "_ZN8quatcalc7composeERKNS_4QuatES2_") != NULL) return 1; /* C++ stays hidden */
    if (compose(i, j, k) != QC_OK) return 1; /* i j = k (eq. 2) */
    if (k[0] != 0.0 || k[1] != 0.0 || k[2] != 0.0 || k[3] != 1.0) return 1;
    printf("dlopen consumer: %s OK\n", soname);
    return dlclose(h) == 0 ? 0 : 1;
}

/* SPDX-License-Identifier: MIT */
/* Fuzz harness: every single-element entry point of the header (from the generated table)
 * with arbitrary doubles (NaN, infinities, subnormals, huge, tiny, non-unit and zero
 * quaternions), arbitrary integer arguments, optional outputs dropped, aliased outputs.
 * Input: 2 bytes select the function, then fuzz_common.h's argument encoding. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    static const qa_func *list[1024];
    static size_t nl;
    fz_stream s = {data, size, 0};
    size_t k;
    if (!nl) {
        for (k = 0; k < qa_nfuncs && nl < 1024; ++k) {
            const qa_func *f = &qa_funcs[k];
            int i, plain = f->returns_status && qa_present(f);
            for (i = 0; i < f->np; ++i)
                if (f->p[i].role == QA_COUNT || f->p[i].role == QA_TRAJ_IN || f->p[i].role == QA_TRAJ_OUT) plain = 0;
            if (plain) list[nl++] = f;
        }
        if (!nl) return 0;
    }
    k = (size_t)fz_byte(&s) << 8;
    k |= fz_byte(&s);
    fz_run(list[k % nl], &s, 1, NULL);
    return 0;
}

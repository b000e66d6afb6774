/* SPDX-License-Identifier: MIT */
/* Fuzz harness: trajectory creation from arbitrary arrays (times, keyframes, length, kind,
 * policy: every entry that returns a handle), then evaluations at arbitrary times through every
 * entry that takes one (eval, eval_many, range, info, control Jacobians, ...), with the
 * invariants of fuzz_common.h; on failure the handle pointer must stay untouched. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    static const qa_func *make[64], *use[256];
    static size_t nm, nu, init;
    fz_stream s = {data, size, 0};
    qa_call C, *c = &C;
    tk_rng r = {3};
    const qa_func *f;
    size_t k, n, evals;
    int i;
    void *h = NULL;
    qc_status st;
    if (!init) {
        init = 1;
        for (k = 0; k < qa_nfuncs; ++k) {
            const qa_func *g = &qa_funcs[k];
            if (!g->returns_status || !qa_present(g)) continue;
            for (i = 0; i < g->np; ++i) {
                if (g->p[i].role == QA_TRAJ_OUT && nm < 64) { make[nm++] = g; break; }
                if (g->p[i].role == QA_TRAJ_IN && nu < 256) { use[nu++] = g; break; }
            }
        }
    }
    if (!nm || !qa_traj.destroy) return 0;
    f = make[fz_byte(&s) % nm];
    n = fz_byte(&s) % 24;
    qa_setup(c, f, n, &r);
    fz_fill(c, &s, fz_byte(&s));
    qa_point(c);
    st = fz_call_checked(c); /* failure: the handle slot keeps its canary */
    for (i = 0; i < f->np; ++i)
        if (f->p[i].role == QA_TRAJ_OUT && st == QC_OK) { h = c->hv[i]; c->hv[i] = QA_PTR_CANARY; }
    qa_free(c);
    if (!h) return 0;
    evals = 1 + fz_byte(&s) % 8;
    for (k = 0; k < evals && nu; ++k) fz_run(use[fz_byte(&s) % nu], &s, fz_byte(&s) % 9, h);
    qa_traj.destroy(h);
    return 0;
}

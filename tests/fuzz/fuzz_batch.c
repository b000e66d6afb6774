/* SPDX-License-Identifier: MIT */
/* Fuzz harness: the batch calls (every entry with an element count) with random lengths and
 * arbitrary elements. Besides fuzz_common.h's invariants, an element-wise qc_*_n call is
 * compared with its single-element counterpart on every element: the same result bit for bit
 * where that succeeds, untouched outputs where it fails, the first failure's status returned,
 * *first_bad / *n_bad right (header: the batch forms' error model). */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const qa_func *find(const char *name) {
    size_t k;
    for (k = 0; k < qa_nfuncs; ++k) if (!strcmp(qa_funcs[k].name, name)) return &qa_funcs[k];
    return NULL;
}

/* batch parameter -> counterpart parameter: same name, else same position among non-count ones */
static int map_param(const qa_func *b, int i, const qa_func *f) {
    int j, pos = 0, own = 0;
    for (j = 0; j < f->np; ++j) if (!strcmp(f->p[j].name, b->p[i].name)) return j;
    for (j = 0; j < b->np; ++j) if (b->p[j].role != QA_COUNT && b->p[j].role != QA_SIZE_OUT) ++own;
    if (own != f->np) return -1;
    for (j = 0; j < i; ++j) if (b->p[j].role != QA_COUNT && b->p[j].role != QA_SIZE_OUT) ++pos;
    return pos;
}

static void compare_with_counterpart(const qa_func *b, fz_stream *s, size_t n) {
    const qa_func *f = find(b->counterpart);
    qa_call C, E, *c = &C, *e = &E;
    tk_rng r = {2};
    qc_status st, first = QC_OK;
    size_t el, nbad = 0, firstbad = n, fb = 0, nb = 0;
    int i, map[QA_MAXP];
    if (!f || !qa_present(f)) return;
    for (i = 0; i < b->np; ++i) {
        map[i] = b->p[i].role == QA_COUNT || b->p[i].role == QA_SIZE_OUT ? -1 : map_param(b, i, f);
        if (map[i] < 0 && b->p[i].role != QA_COUNT && b->p[i].role != QA_SIZE_OUT) return;
    }
    qa_setup(c, b, n, &r);
    fz_fill(c, s, fz_byte(s));
    qa_point(c);
    st = qa_invoke(c);
    for (i = 0; i < b->np; ++i) {
        if (b->p[i].role == QA_SIZE_OUT && b->p[i].k == 1) fb = c->zv[i];
        if (b->p[i].role == QA_SIZE_OUT && b->p[i].k == 2) nb = c->zv[i];
    }
    qa_setup(e, f, 1, &r);
    for (el = 0; el < n; ++el) {
        qc_status se;
        for (i = 0; i < b->np; ++i) {
            const qa_param *p = &b->p[i];
            if (map[i] < 0) continue;
            if (p->role == QA_SCALAR) e->dv[map[i]] = c->dv[i];
            else if (p->role == QA_INT_IN) e->iv[map[i]] = c->iv[i];
            else if (p->role == QA_U64_IN) e->zv[map[i]] = c->zv[i];
            else if (p->role == QA_IN && f->p[map[i]].role == QA_SCALAR) e->dv[map[i]] = c->buf[i][p->per_n ? el : 0];
            else if (p->role == QA_IN) memcpy(e->buf[map[i]], c->buf[i] + (p->per_n ? el * (size_t)p->k : 0), sizeof(double) * (size_t)p->k);
        }
        qa_fill_canary(e);
        qa_point(e);
        se = qa_invoke(e);
        if (se != QC_OK) { ++nbad; if (first == QC_OK) { first = se; firstbad = el; } }
        for (i = 0; i < b->np; ++i) {
            const qa_param *p = &b->p[i];
            const double *got;
            if (p->role != QA_OUT || map[i] < 0) continue;
            got = c->buf[i] + el * (size_t)p->k;
            if (se == QC_OK && memcmp(got, e->buf[map[i]], sizeof(double) * (size_t)p->k) != 0) {
                fprintf(stderr, "%s element %zu: %s differs from %s's\n", b->name, el, p->name, f->name);
                abort();
            }
            if (se != QC_OK && !tk_untouched(got, p->k)) {
                fprintf(stderr, "%s element %zu: failed in %s (%d) but %s written\n", b->name, el, f->name, (int)se, p->name);
                abort();
            }
        }
    }
    if (st != first || fb != firstbad || nb != nbad) {
        fprintf(stderr, "%s: status %d first_bad %zu n_bad %zu; element-wise %d %zu %zu\n", b->name, (int)st, fb, nb,
                (int)first, firstbad, nbad);
        abort();
    }
    qa_free(e);
    qa_free(c);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    static const qa_func *list[1024];
    static size_t nl;
    fz_stream s = {data, size, 0};
    const qa_func *f;
    size_t k, n;
    if (!nl) {
        for (k = 0; k < qa_nfuncs && nl < 1024; ++k) {
            const qa_func *g = &qa_funcs[k];
            int i, batch = 0;
            for (i = 0; i < g->np; ++i) {
                if (g->p[i].role == QA_COUNT) batch = 1;
                if (g->p[i].role == QA_TRAJ_IN || g->p[i].role == QA_TRAJ_OUT) batch = 0, i = g->np;
            }
            if (batch && g->returns_status && qa_present(g)) list[nl++] = g;
        }
        if (!nl) return 0;
    }
    f = list[fz_byte(&s) % nl];
    n = fz_byte(&s) % 33;
    if (qa_is_elementwise(f) && (fz_byte(&s) & 1)) compare_with_counterpart(f, &s, n);
    else fz_run(f, &s, n, NULL);
    return 0;
}

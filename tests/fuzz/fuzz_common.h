/* SPDX-License-Identifier: MIT */
/* Shared machinery of the libFuzzer harnesses: turns fuzz bytes into arguments for any entry
 * of the generated API table, calls it, and checks the header's invariants, aborting on a
 * violation (libFuzzer then saves the input):
 *   - the status is QC_OK or one the declaration documents (or a general rule's);
 *   - success: every output finite, unit norm where a rotation is returned;
 *   - failure: every output untouched (canary), a message naming the function;
 *   - aliasing an output with a same-shape input gives the same status and result. */
#ifndef QC_FUZZ_COMMON_H
#define QC_FUZZ_COMMON_H

#include <float.h>
#include <stdio.h>
#include <stdlib.h>

#include "qa_args.h"

typedef struct {
    const uint8_t *d;
    size_t n, pos;
} fz_stream;

static inline uint8_t fz_byte(fz_stream *s) { return s->pos < s->n ? s->d[s->pos++] : 0; }

/* a double: one selector byte picks a special class or raw bytes from the stream */
static inline double fz_double(fz_stream *s) {
    static const double special[] = {NAN, -NAN, INFINITY, -INFINITY, 0.0, -0.0, DBL_MIN, 4.9406564584124654e-324,
                                     -2.2250738585072009e-308, 1e-300, 1e300, DBL_MAX, -DBL_MAX, 1.0, -1.0, 0.5,
                                     3.141592653589793, -3.141592653589793, 1e-8, 1e154, 6.283185307179586, 2.0};
    const unsigned ns = sizeof special / sizeof special[0];
    uint8_t sel = fz_byte(s);
    if (sel < ns) return special[sel];
    if (sel < 160 && s->pos + 8 <= s->n) {
        double x;
        memcpy(&x, s->d + s->pos, 8);
        s->pos += 8;
        return x;
    }
    /* a moderate value, the common case of real inputs */
    return ((double)(int8_t)fz_byte(s)) / 32.0 + ((double)fz_byte(s)) / 8192.0;
}

enum { FZ_NORMALIZE = 1, FZ_SORTED = 2, FZ_ALIAS = 4, FZ_DROP_OPTIONAL = 8 };

/* Inputs of c from the stream (storage already set up by qa_setup). */
static inline void fz_fill(qa_call *c, fz_stream *s, unsigned flags) {
    const qa_func *f = c->f;
    int i;
    size_t j;
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        switch (p->role) {
        case QA_IN:
            for (j = 0; j < c->len[i]; ++j) c->buf[i][j] = fz_double(s);
            if ((flags & FZ_NORMALIZE) && p->k == 4)
                for (j = 0; j + 4 <= c->len[i]; j += 4) {
                    double *q = c->buf[i] + j, n = tk_len(q, 4);
                    if (isfinite(n) && n > 0) { q[0] /= n; q[1] /= n; q[2] /= n; q[3] /= n; }
                }
            break;
        case QA_TIMES:
            for (j = 0; j < c->len[i]; ++j) c->buf[i][j] = fz_double(s);
            if (flags & FZ_SORTED)
                for (j = 1; j < c->len[i]; ++j) c->buf[i][j] = c->buf[i][j - 1] + fabs(c->buf[i][j]);
            break;
        case QA_SCALAR: c->dv[i] = fz_double(s); break;
        case QA_U64_IN: {
            uint64_t v = 0;
            int b;
            for (b = 0; b < 8; ++b) v = v << 8 | fz_byte(s);
            c->zv[i] = (size_t)v;
            break;
        }
        case QA_INT_IN: {
            uint8_t b = fz_byte(s);
            c->iv[i] = p->nints && b % (p->nints + 2) < (unsigned)p->nints ? p->ints[b % (p->nints + 2)]
                       : (b & 1 ? -1 : (int32_t)b);
            break;
        }
        default: break;
        }
    }
}

#define FZ_CHECK(cond, ...)                                                                    \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "invariant violated in %s: ", c->f->name);                        \
            fprintf(stderr, __VA_ARGS__);                                                      \
            fprintf(stderr, " (status %d, message: %s)\n", (int)s, qc_last_error_message());  \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

/* Calls c (arguments pointed) and checks the invariants. Element-wise batch calls leave failed
 * elements untouched and compute the others, so "success" there is per element. */
static inline qc_status fz_call_checked(qa_call *c) {
    qc_status s = qa_invoke(c);
    int ew = qa_is_elementwise(c->f), bad;
    FZ_CHECK(qa_documents(c->f, s), "undocumented status");
    if (s == QC_OK || ew) {
        bad = qa_outputs_ok(c, ew);
        FZ_CHECK(bad < 0, "output '%s' non-finite or not unit", bad >= 0 ? c->f->p[bad].name : "");
    }
    if (s != QC_OK) {
        FZ_CHECK(ew || qa_untouched(c, (size_t)-1), "outputs written on failure");
        FZ_CHECK(strstr(qc_last_error_message(), c->f->name) != NULL, "message does not name the function");
    }
    return s;
}

/* The same call with output o aliasing same-shape input i must give the same status and the
 * same outputs as the call without aliasing (refout: copies of its outputs, status sref). */
static inline void fz_check_alias(qa_call *c, double *const *refout, qc_status sref, int i, int o) {
    qc_status s;
    int k;
    qa_fill_canary(c);
    qa_point(c);
    memcpy(c->buf[o], c->buf[i], sizeof(double) * c->len[i]);
    c->a[i] = c->buf[o];
    s = qa_invoke(c);
    FZ_CHECK(s == sref, "aliasing %s with %s changed the status from %d", c->f->p[o].name, c->f->p[i].name, (int)sref);
    for (k = 0; s == QC_OK && k < c->f->np; ++k)
        if (c->f->p[k].role == QA_OUT && c->a[k])
            FZ_CHECK(memcmp(c->buf[k], refout[k], sizeof(double) * c->len[k]) == 0, "aliasing changed %s", c->f->p[k].name);
    qa_release(c);
}

/* Runs entry f on the stream: plain call with invariants, then (FZ_ALIAS) one aliased call.
 * n: element count for batch entries. Returns the status of the plain call. */
static inline qc_status fz_run(const qa_func *f, fz_stream *s, size_t n, void *traj) {
    qa_call C, *c = &C;
    tk_rng r = {1};
    unsigned flags = fz_byte(s), drop = fz_byte(s);
    int i, k, o, nalias = 0, pick;
    double *refout[QA_MAXP] = {0};
    qc_status st;
    qa_setup(c, f, n, &r);
    if (traj) {
        if (c->own_traj) qa_traj.destroy(c->own_traj);
        c->own_traj = traj;
    }
    fz_fill(c, s, flags);
    qa_point(c);
    if (flags & FZ_DROP_OPTIONAL)
        for (i = 0, k = 0; i < f->np; ++i)
            if (f->p[i].optional && qa_is_output(&f->p[i]) && ((drop >> (k++ & 7)) & 1)) c->a[i] = NULL;
    st = fz_call_checked(c);
    qa_release(c);
    if ((flags & FZ_ALIAS) && !(flags & FZ_DROP_OPTIONAL)) {
        for (i = 0; i < f->np; ++i)
            if (f->p[i].role == QA_OUT) {
                refout[i] = (double *)malloc(sizeof(double) * (c->len[i] ? c->len[i] : 1));
                memcpy(refout[i], c->buf[i], sizeof(double) * c->len[i]);
            }
        for (i = 0; i < f->np; ++i)
            for (o = 0; o < f->np; ++o)
                if (f->p[i].role == QA_IN && f->p[o].role == QA_OUT && c->len[i] == c->len[o] && c->len[i] &&
                    f->p[i].per_n == f->p[o].per_n)
                    ++nalias;
        pick = nalias ? drop % nalias : -1;
        for (i = 0; i < f->np && pick >= 0; ++i)
            for (o = 0; o < f->np && pick >= 0; ++o)
                if (f->p[i].role == QA_IN && f->p[o].role == QA_OUT && c->len[i] == c->len[o] && c->len[i] &&
                    f->p[i].per_n == f->p[o].per_n && pick-- == 0)
                    fz_check_alias(c, refout, st, i, o);
        for (i = 0; i < f->np; ++i) free(refout[i]);
    }
    if (traj) c->own_traj = NULL; /* owned by the caller */
    qa_free(c);
    return st;
}

#endif

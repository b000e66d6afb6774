/* SPDX-License-Identifier: MIT */
/* Argument sets for the generated API table (qa_table_types.h): storage, valid inputs, canary
 * outputs, invariant checks. Shared by the bad-input sweep, the fuzz harnesses and the
 * concurrency test. Header-only, C99, public header only. */
#ifndef QC_QA_ARGS_H
#define QC_QA_ARGS_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "qa_table_types.h"
#include "testkit.h"

#define QA_SIZE_CANARY ((size_t)0x5eed5eedu)
#define QA_INT_CANARY ((int32_t)-777)
#define QA_PTR_CANARY ((void *)(uintptr_t)0x5eed0)

typedef struct {
    const qa_func *f;
    size_t n;                  /* element count of per-element parameters */
    size_t len[QA_MAXP];       /* doubles held for a double parameter */
    double *buf[QA_MAXP];      /* storage of double parameters */
    double dv[QA_MAXP];        /* scalar double inputs */
    int32_t iv[QA_MAXP];       /* integer inputs and outputs */
    size_t zv[QA_MAXP];        /* count, size_t outputs and uint64_t inputs */
    void *hv[QA_MAXP];         /* trajectory handles */
    void *a[QA_MAXP];          /* the arguments as passed */
    void *own_traj;            /* handle created for QA_TRAJ_IN */
} qa_call;

static inline int qa_is_output(const qa_param *p) {
    return p->role == QA_OUT || p->role == QA_SIZE_OUT || p->role == QA_INT_OUT || p->role == QA_TRAJ_OUT;
}
static inline int qa_is_pointer(const qa_param *p) {
    return p->role != QA_SCALAR && p->role != QA_COUNT && p->role != QA_INT_IN && p->role != QA_U64_IN;
}
static inline int qa_is_batch(const qa_func *f) {
    int i;
    for (i = 0; i < f->np; ++i) if (f->p[i].role == QA_COUNT) return 1;
    return 0;
}
/* element-wise batch semantics (qc_*_n with first_bad / n_bad) */
static inline int qa_is_elementwise(const qa_func *f) {
    int i;
    for (i = 0; i < f->np; ++i) if (f->p[i].role == QA_SIZE_OUT && f->p[i].k == 1) return 1;
    return 0;
}
static inline int qa_documents(const qa_func *f, qc_status s) {
    /* NULL, non-finite and overflow are the header's general rules (error model). */
    if (s == QC_OK || s == QC_ERR_NULL_POINTER || s == QC_ERR_NOT_FINITE || s == QC_ERR_OVERFLOW) return 1;
    return s < 0 && s > -32 && ((f->errors >> (unsigned)(-s)) & 1u);
}

/* the function is in the loaded library (the table references it weakly) */
static inline int qa_present(const qa_func *f) { return f->addr != NULL; }

static inline size_t qa_count_of(const qa_param *p, size_t n) { return (size_t)p->k * (p->per_n ? n : 1); }

static inline void qa_free(qa_call *c) {
    int i;
    for (i = 0; c->f && i < c->f->np; ++i) free(c->buf[i]);
    if (c->own_traj) qa_traj.destroy(c->own_traj);
    memset(c, 0, sizeof *c);
}

/* a rotation matrix of a unit quaternion (eq. 16), computed here, not by the library */
static inline void qa_matrix_of(const double q[4], double R[9]) {
    double w = q[0], x = q[1], y = q[2], z = q[3];
    R[0] = 1 - 2 * (y * y + z * z); R[1] = 2 * (x * y - w * z);     R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z);     R[4] = 1 - 2 * (x * x + z * z); R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y);     R[7] = 2 * (y * z + w * x);     R[8] = 1 - 2 * (x * x + y * y);
}

/* A smooth sequence of m unit quaternions (steps of ~0.1 rad), valid keyframes for every
 * trajectory kind and for the differentiation functions. */
static inline void qa_smooth_quats(tk_rng *r, double *q, size_t m) {
    size_t i;
    if (m == 0) return;
    tk_unit_quat(r, q);
    for (i = 1; i < m; ++i) {
        double v[3], h, s, *a = q + 4 * (i - 1), *b = q + 4 * i, e[4];
        tk_rotvec(r, v, 0.1);
        h = 0.05; s = sin(h) / 0.1;
        e[0] = cos(h); e[1] = s * v[0]; e[2] = s * v[1]; e[3] = s * v[2];
        b[0] = a[0] * e[0] - a[1] * e[1] - a[2] * e[2] - a[3] * e[3];
        b[1] = a[0] * e[1] + a[1] * e[0] + a[2] * e[3] - a[3] * e[2];
        b[2] = a[0] * e[2] - a[1] * e[3] + a[2] * e[0] + a[3] * e[1];
        b[3] = a[0] * e[3] + a[1] * e[2] - a[2] * e[1] + a[3] * e[0];
        h = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3]);
        b[0] /= h; b[1] /= h; b[2] /= h; b[3] /= h;
    }
}

/* Valid inputs of every parameter into c (already set up by qa_setup). */
static inline void qa_fill_valid(qa_call *c, tk_rng *r) {
    const qa_func *f = c->f;
    int i;
    size_t e, j;
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        double *b = c->buf[i];
        switch (p->role) {
        case QA_IN: {
            size_t m = qa_count_of(p, c->n) / (size_t)p->k;
            if (p->has_range) {
                for (j = 0; j < c->len[i]; ++j) b[j] = tk_range(r, p->range[0], p->range[1]);
            } else if (p->k == 4 && p->per_n) {
                qa_smooth_quats(r, b, m);
            } else if (p->k == 4) {
                tk_unit_quat(r, b);
            } else if (p->k == 9) {
                for (e = 0; e < m; ++e) { double q[4]; tk_unit_quat(r, q); qa_matrix_of(q, b + 9 * e); }
            } else {
                for (j = 0; j < c->len[i]; ++j) b[j] = tk_range(r, -1.0, 1.0);
            }
            break;
        }
        case QA_TIMES:
            for (j = 0; j < c->len[i]; ++j) b[j] = 0.1 * (double)j; /* uniform: every kind accepts it */
            break;
        case QA_SCALAR:
            c->dv[i] = p->has_range ? tk_range(r, p->range[0], p->range[1]) : 0.25 + 0.5 * tk_uniform(r);
            break;
        case QA_INT_IN: c->iv[i] = p->nints ? p->ints[tk_next(r) % (uint64_t)p->nints] : 0; break;
        case QA_COUNT: c->zv[i] = c->n; break;
        case QA_U64_IN: c->zv[i] = (size_t)tk_next(r); break;
        default: break;
        }
    }
}

/* Canary values in every output (and handle slots). */
static inline void qa_fill_canary(qa_call *c) {
    const qa_func *f = c->f;
    int i;
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        if (p->role == QA_OUT) tk_fill(c->buf[i], (int)c->len[i]);
        if (p->role == QA_SIZE_OUT) c->zv[i] = QA_SIZE_CANARY;
        if (p->role == QA_INT_OUT) c->iv[i] = QA_INT_CANARY;
        if (p->role == QA_TRAJ_OUT) c->hv[i] = QA_PTR_CANARY;
    }
}

/* Points every argument at its storage (undoes NULLs and aliasing of a previous case). */
static inline void qa_point(qa_call *c) {
    const qa_func *f = c->f;
    int i;
    for (i = 0; i < f->np; ++i) {
        switch (f->p[i].role) {
        case QA_IN: case QA_OUT: case QA_TIMES: c->a[i] = c->buf[i]; break;
        case QA_SCALAR: c->a[i] = &c->dv[i]; break;
        case QA_INT_IN: case QA_INT_OUT: c->a[i] = &c->iv[i]; break;
        case QA_COUNT: case QA_SIZE_OUT: case QA_U64_IN: c->a[i] = &c->zv[i]; break;
        case QA_TRAJ_IN: c->a[i] = c->own_traj; break;
        case QA_TRAJ_OUT: c->a[i] = &c->hv[i]; break;
        }
    }
}

/* Storage for f with n elements, valid inputs, canary outputs. Returns 0 when a needed
 * trajectory handle could not be made (the library refused valid keyframes). */
static inline int qa_setup(qa_call *c, const qa_func *f, size_t n, tk_rng *r) {
    int i, ok = 1;
    memset(c, 0, sizeof *c);
    c->f = f;
    c->n = qa_is_batch(f) ? n : 1;
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        if (p->role == QA_IN || p->role == QA_OUT || p->role == QA_TIMES) {
            c->len[i] = qa_count_of(p, c->n);
            c->buf[i] = (double *)malloc(sizeof(double) * (c->len[i] ? c->len[i] : 1));
        }
        if (p->role == QA_TRAJ_IN && !c->own_traj) {
            double t[8], q[32];
            size_t j;
            void *h = NULL;
            for (j = 0; j < 8; ++j) t[j] = 0.1 * (double)j;
            qa_smooth_quats(r, q, 8);
            /* a cubic B-spline: the one kind every trajectory function accepts */
            if (!qa_traj.create || qa_traj.create(t, q, 8, 3, &h) != QC_OK) ok = 0;
            c->own_traj = h;
        }
    }
    qa_fill_valid(c, r);
    qa_fill_canary(c);
    qa_point(c);
    return ok;
}

static inline qc_status qa_invoke(qa_call *c) { return c->f->call(c->a); }

/* After a successful call: destroy handles it created. */
static inline void qa_release(qa_call *c) {
    int i;
    for (i = 0; i < c->f->np; ++i)
        if (c->f->p[i].role == QA_TRAJ_OUT && c->hv[i] != QA_PTR_CANARY && c->hv[i] != NULL) {
            qa_traj.destroy(c->hv[i]);
            c->hv[i] = QA_PTR_CANARY;
        }
}

/* Outputs of element e (e = (size_t)-1: all outputs, batch or not) still hold the canary. */
static inline int qa_untouched(const qa_call *c, size_t e) {
    const qa_func *f = c->f;
    int i;
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        if (!c->a[i] && p->role != QA_COUNT) continue;
        if (p->role == QA_OUT) {
            if (e == (size_t)-1 || !p->per_n) {
                if (e == (size_t)-1 && !tk_untouched(c->buf[i], (int)c->len[i])) return 0;
            } else if (!tk_untouched(c->buf[i] + (size_t)p->k * e, p->k)) {
                return 0;
            }
        }
        if (e != (size_t)-1) continue;
        if (p->role == QA_SIZE_OUT && p->k == 0 && c->zv[i] != QA_SIZE_CANARY) return 0;
        if (p->role == QA_INT_OUT && c->iv[i] != QA_INT_CANARY) return 0;
        if (p->role == QA_TRAJ_OUT && c->hv[i] != QA_PTR_CANARY) return 0;
    }
    return 1;
}

/* Every written double output is finite (skip canaries of untouched batch elements when
 * skip_canary), and the outputs the header tags as unit quaternions have unit norm. Returns
 * the index of the first bad parameter, or -1. */
static inline int qa_outputs_ok(const qa_call *c, int skip_canary) {
    const qa_func *f = c->f;
    int i;
    size_t j;
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        if (p->role != QA_OUT || !c->a[i]) continue;
        for (j = 0; j < c->len[i]; ++j) {
            if (skip_canary && tk_untouched(c->buf[i] + j, 1)) continue;
            if (!isfinite(c->buf[i][j])) return i;
        }
        if (p->unit && p->k == 4) {
            for (j = 0; j + 4 <= c->len[i]; j += 4) {
                const double *q = c->buf[i] + j;
                if (skip_canary && tk_untouched(q, 4)) continue;
                /* within the unit tolerance: a function may return its input's sign-fixed
                 * copy without renormalising (qc_canonicalize) */
                if (fabs(tk_len(q, 4) - 1.0) > 1.0001e-5) return i;
            }
        }
    }
    return -1;
}

#endif

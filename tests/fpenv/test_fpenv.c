/* SPDX-License-Identifier: MIT */
/* The floating-point environment contract (header: error model), over every function of the
 * generated API table (scripts/gen_api_table.py), single and batch, on every dispatch path the
 * CPU supports:
 *   - modes: in every directed rounding mode and with FTZ/DAZ on, every result and status is
 *     bitwise the round-to-nearest one and the caller's MXCSR (flags included) is unchanged
 *     after the call; the named cases (qc_expmap([0, 0, 1]) under FE_UPWARD, qc_pow,
 *     qc_jacobian_slerp, trajectories, J_r^-1 at |v| = 2 pi (1 +- 5e-13)); a rate callback runs
 *     in the caller's environment;
 *   - flags: a successful call in the default environment raises no FE_DIVBYZERO, FE_INVALID or
 *     FE_OVERFLOW, on valid draws and on hard ones (w = 0, pairs pi apart, subnormal and huge
 *     components, zero vectors);
 *   - traps: the same calls, and calls with NaN / inf arguments, in a forked child with those
 *     exceptions trapping: no SIGFPE, bad arguments still get their status;
 *   - overlap: every batch function with every (input, output) and (output, output) pair of
 *     arrays partially overlapping returns QC_ERR_INVALID_ARGUMENT naming both and writes
 *     nothing; exactly the same memory of the same shape stays allowed. */
#define _GNU_SOURCE
#include <check.h>
#include <fenv.h>
#include <setjmp.h>
#include <stdarg.h>
#include <signal.h>
#include <stdio.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>
#include <xmmintrin.h>

#include "check_main.h"
#include "qa_args.h"

#define MXCSR_FTZ_DAZ 0x8040u
#define TRAPS (FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW)
#define S2 0x1.6a09e667f3bcdp-1 /* sqrt(1/2) */

static const char *const k_paths[] = {"portable", "avx2", "avx512"};

/* ---- environments --------------------------------------------------------------------------- */

typedef struct {
    const char *name;
    int round, ftz_daz;
} env_t;
static const env_t k_envs[] = {
    {"FE_UPWARD", FE_UPWARD, 0},         {"FE_DOWNWARD", FE_DOWNWARD, 0},
    {"FE_TOWARDZERO", FE_TOWARDZERO, 0}, {"FTZ+DAZ", FE_TONEAREST, 1},
    {"FE_UPWARD+FTZ+DAZ", FE_UPWARD, 1}, {"FE_DOWNWARD+FTZ+DAZ", FE_DOWNWARD, 1},
};
#define N_ENVS (sizeof k_envs / sizeof k_envs[0])

/* The caller's environment e, with a sticky flag already set (it must survive the call). */
static void set_env(const env_t *e) {
    fesetenv(FE_DFL_ENV);
    fesetround(e->round);
    if (e->ftz_daz) _mm_setcsr(_mm_getcsr() | MXCSR_FTZ_DAZ);
    feraiseexcept(FE_DIVBYZERO);
}
static void reset_env(void) { fesetenv(FE_DFL_ENV); }

/* ---- inputs: the sweep's valid draws, and hard ones ------------------------------------------ */

enum { G_VALID, G_HARD, G_HUGE, G_BAD_NAN, G_BAD_INF };
static const char *const k_gen[] = {"valid", "hard", "huge", "NaN", "inf"};

/* unit: 180-degree rotations (w = 0; ENU <-> NED), +-1, 90 degrees, subnormal and tiny parts */
static const double k_h4[][4] = {
    {1, 0, 0, 0},          {-1, 0, 0, 0},        {0, 1, 0, 0},       {0, 0, 1, 0},
    {0, 0, 0, 1},          {0, -1, 0, 0},        {0, S2, S2, 0},     {0, S2, 0, -S2},
    {S2, S2, 0, 0},        {1, 0x1p-1060, 0, 0}, {0, 1, -0x1p-1070, 0x1p-1040},
    {0x1p-1070, 0, S2, S2}, {1, 1e-200, 0, -1e-300},
};
#define N_H4 (sizeof k_h4 / sizeof k_h4[0])
static const double k_h3[][3] = {
    {0, 0, 0},         {M_PI, 0, 0},    {0, -M_PI, 0},     {0x1p-1070, 0, 0},
    {0x1p-1060, -0x1p-1070, 0x1p-1050}, {1e-200, 0, 0},    {0, 1e-300, 1e-300},
    {3.0, -1e-310, 0}, {0, 0, 1e-8},    {-2.5, 2.5, -2.5},
};
#define N_H3 (sizeof k_h3 / sizeof k_h3[0])
/* may be invalid for some functions (not unit, singular, overflowing) */
static const double k_b4[][4] = {
    {0, 0, 0, 0}, {1e300, 1e300, 0, 0}, {DBL_MAX, 0, 0, 0}, {0x1p-1070, 0, 0, 0},
    {1e-300, 1e-300, 1e-300, 1e-300}, {1e200, 0, 0, -1e200}, {0, 1e-310, 0, 0},
};
#define N_B4 (sizeof k_b4 / sizeof k_b4[0])
static const double k_b3[][3] = {
    {1e300, 0, 0}, {1e300, -1e300, 1e300}, {2 * M_PI, 0, 0}, {0, 0, 4 * M_PI},
    {1e16, 0, 0},  {DBL_MAX, 0, 0},        {1e154, 1e154, 0},
};
#define N_B3 (sizeof k_b3 / sizeof k_b3[0])
static const double k_h1[] = {0.0, 1.0, 0.5, 0x1p-1070, 1e-300, 1e-17};
#define N_H1 (sizeof k_h1 / sizeof k_h1[0])

/* When set (the flags test), a batch call of the hard or huge table also runs once per pair of
 * rows with every element the same: whole SIMD blocks of one extreme but valid element, which
 * mixed batches never give a kernel (a block with a bad element goes to the scalar core). */
static int g_uniform_batches;

/* number of calls of a single-element function that cover the hard table (pairs of rows) */
static size_t hard_variants(int g) {
    if (g == G_HARD) return N_H4 * N_H4;
    if (g == G_HUGE) return N_B4 * N_B4;
    return 1;
}

/* Overwrites c's valid draws by generator g (variant v of a single call; a batch call covers
 * every variant in its elements). Parameter p (counting the double inputs) of element e takes
 * row ((e + v) / m^(p mod 2)) mod m of the table: every pair of rows in two arguments. */
static int fill_gen(qa_call *c, int g, size_t v) {
    const qa_func *f = c->f;
    int i, p = 0;
    size_t e;
    if (g == G_VALID) return 0;
    for (i = 0; i < f->np; ++i) {
        const qa_param *q = &f->p[i];
        if (g == G_BAD_NAN || g == G_BAD_INF) {
            double bad = g == G_BAD_NAN ? NAN : -INFINITY;
            if (q->role == QA_IN && c->len[i]) { c->buf[i][c->len[i] - 1] = bad; return 1; }
            if (q->role == QA_SCALAR) { c->dv[i] = bad; return 1; }
            continue;
        }
        if (q->role != QA_IN || q->has_range) continue;
        for (e = 0; e < c->len[i] / (size_t)q->k; ++e) {
            size_t idx = qa_is_batch(f) && v > 0 ? v - 1 : e + v, m;
            double *d = c->buf[i] + (size_t)q->k * e;
            if (q->k == 4 || q->k == 9) {
                const double(*t)[4] = g == G_HARD || q->unit || q->k == 9 ? k_h4 : k_b4;
                m = t == k_h4 ? N_H4 : N_B4;
                idx = (p % 2 ? idx / m : idx) % m;
                if (q->k == 4) memcpy(d, t[idx], sizeof(double) * 4);
                else qa_matrix_of(t[idx], d);
            } else if (q->k == 3) {
                const double(*t)[3] = g == G_HARD ? k_h3 : k_b3;
                m = g == G_HARD ? N_H3 : N_B3;
                memcpy(d, t[(p % 2 ? idx / m : idx) % m], sizeof(double) * 3);
            } else if (q->k == 1) {
                d[0] = k_h1[idx % N_H1];
            }
        }
        ++p;
    }
    return p > 0;
}

/* Sets up f with n elements (batch) from seed and generator g, variant v. Returns 0 when the
 * setup failed, 2 when g changed an input, else 1. */
static int setup(qa_call *c, const qa_func *f, uint64_t seed, int g, size_t v) {
    tk_rng r = {seed};
    size_t n = g == G_HARD ? N_H4 * N_H4 : g == G_HUGE ? N_B4 * N_B4 : 21;
    if (!qa_setup(c, f, n, &r)) return 0;
    return 1 + fill_gen(c, g, v);
}

/* Everything the call wrote, as bytes: double outputs, integer and size outputs, and a new
 * trajectory handle's values at a few times (evaluated in the default environment). */
typedef struct {
    unsigned char *b;
    size_t len, cap;
} snap_t;
static void snap_add(snap_t *s, const void *p, size_t k) {
    if (s->len + k > s->cap) {
        s->cap = 2 * (s->len + k);
        s->b = realloc(s->b, s->cap);
    }
    memcpy(s->b + s->len, p, k);
    s->len += k;
}
static void snapshot(qa_call *c, qc_status st, snap_t *s) {
    const qa_func *f = c->f;
    int i;
    s->len = 0;
    snap_add(s, &st, sizeof st);
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        if (p->role == QA_OUT) snap_add(s, c->buf[i], sizeof(double) * c->len[i]);
        if (p->role == QA_INT_OUT) snap_add(s, &c->iv[i], sizeof c->iv[i]);
        if (p->role == QA_SIZE_OUT) snap_add(s, &c->zv[i], sizeof c->zv[i]);
        if (p->role == QA_TRAJ_OUT && c->hv[i] != QA_PTR_CANARY && c->hv[i] != NULL) {
            double t, o[10];
            for (t = 0.0; t <= 0.1 * (double)(c->n - 1); t += 0.0173) {
                qc_status e = qc_trajectory_eval((const qc_trajectory *)c->hv[i], t, o, o + 4, o + 7);
                snap_add(s, &e, sizeof e);
                snap_add(s, o, sizeof o);
            }
        }
    }
    qa_release(c);
}

static int set_path(const char *path) {
    int32_t ok = 0;
    if (qc_batch_dispatch_supported(path, &ok) != QC_OK || !ok) return 0;
    return qc_batch_set_dispatch(path) == QC_OK;
}

/* (QC_TEST_ALL=1 prints every failure, not only the first 30) */
static int g_fail;
static void report(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void report(const char *fmt, ...) {
    va_list ap;
    if (++g_fail > 30 && !getenv("QC_TEST_ALL")) return;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    putchar('\n');
}

/* visit(f, fi, path, g, v, ctx) for every function of the table in the library, on every
 * dispatch path the CPU supports, for generators G_VALID .. g_last (every variant of a single
 * call). Returns the number of paths; leaves the automatic path selected. */
typedef void (*visit_fn)(const qa_func *f, size_t fi, const char *path, int g, size_t v, void *ctx);
static int each_case(int g_last, visit_fn visit, void *ctx) {
    size_t fi, pi, v;
    int g, paths = 0;
    for (pi = 0; pi < 3; ++pi) {
        if (!set_path(k_paths[pi])) continue;
        ++paths;
        for (fi = 0; fi < qa_nfuncs; ++fi) {
            const qa_func *f = &qa_funcs[fi];
            if (!qa_present(f)) continue;
            for (g = G_VALID; g <= g_last; ++g) {
                size_t nv = !qa_is_batch(f) ? hard_variants(g)
                            : g_uniform_batches && (g == G_HARD || g == G_HUGE) ? 1 + hard_variants(g)
                                                                                : 1;
                for (v = 0; v < nv; ++v) visit(f, fi, k_paths[pi], g, v, ctx);
            }
        }
    }
    qc_batch_set_dispatch("auto");
    return paths;
}

/* ---- modes ----------------------------------------------------------------------------------- */

typedef struct {
    snap_t ref, got;
    long calls;
} modes_ctx;
static void modes_case(const qa_func *f, size_t fi, const char *path, int g, size_t v, void *ctx) {
    modes_ctx *m = (modes_ctx *)ctx;
    qa_call c;
    qc_status st;
    size_t ei;
    reset_env();
    if (!setup(&c, f, 1000 + fi, g, v)) { qa_free(&c); return; }
    st = qa_invoke(&c);
    snapshot(&c, st, &m->ref);
    qa_free(&c);
    for (ei = 0; ei < N_ENVS; ++ei) {
        unsigned before, after;
        int mode;
        if (!setup(&c, f, 1000 + fi, g, v)) { qa_free(&c); continue; }
        set_env(&k_envs[ei]);
        before = _mm_getcsr();
        st = qa_invoke(&c);
        after = _mm_getcsr();
        mode = fegetround();
        reset_env();
        ++m->calls;
        snapshot(&c, st, &m->got);
        if (after != before || mode != k_envs[ei].round)
            report("%s (%s, %s input %zu) under %s: MXCSR %#x -> %#x, mode %d", f->name, path, k_gen[g], v,
                   k_envs[ei].name, before, after, mode);
        if (m->got.len != m->ref.len || memcmp(m->got.b, m->ref.b, m->ref.len) != 0)
            report("%s (%s, %s input %zu) under %s: status %d, result differs from round-to-nearest "
                   "(status %d)", f->name, path, k_gen[g], v, k_envs[ei].name, *(int *)m->got.b,
                   *(int *)m->ref.b);
        qa_free(&c);
    }
}
START_TEST(test_modes_table) {
    modes_ctx m = {{0}, {0}, 0};
    int paths;
    g_fail = 0;
    paths = each_case(G_HUGE, modes_case, &m);
    free(m.ref.b);
    free(m.got.b);
    printf("modes: %ld calls in %zu environments on %d paths, %d failures\n", m.calls, N_ENVS, paths,
           g_fail);
    ck_assert_msg(g_fail == 0, "%d calls differ from round-to-nearest or change the environment", g_fail);
}
END_TEST

/* The named cases: each mode against round-to-nearest and against an independent value. */
START_TEST(test_modes_named) {
    static const double v001[3] = {0, 0, 1}, qp[4] = {0.3, -1.1, 0.7, 0.2};
    const double q1[4] = {S2, 0, S2, 0}, q2[4] = {0.5, 0.5, -0.5, 0.5};
    double e0[4], r0[4], r[4], J0[21], J[21], t[8], kq[32];
    size_t ei, i;
    int s;
    tk_rng rng = {77};
    /* qc_expmap([0, 0, 1]) = [cos 1/2, 0, 0, sin 1/2] */
    ck_assert_int_eq(qc_expmap(v001, e0), QC_OK);
    ck_assert(fabs(e0[0] - cos(0.5)) <= 2 * TK_U && fabs(e0[3] - sin(0.5)) <= 2 * TK_U);
    for (ei = 0; ei < N_ENVS; ++ei) {
        const env_t *e = &k_envs[ei];
        set_env(e);
        s = qc_expmap(v001, r);
        reset_env();
        ck_assert_msg(s == QC_OK && memcmp(r, e0, sizeof r) == 0, "qc_expmap([0,0,1]) under %s: %.17g %.17g %.17g %.17g",
                      e->name, r[0], r[1], r[2], r[3]);
        /* qc_pow of a general quaternion */
        ck_assert_int_eq(qc_pow(qp, 0.37, r0), QC_OK);
        set_env(e);
        s = qc_pow(qp, 0.37, r);
        reset_env();
        ck_assert_msg(s == QC_OK && memcmp(r, r0, sizeof r) == 0, "qc_pow under %s", e->name);
        /* qc_jacobian_slerp */
        ck_assert_int_eq(qc_jacobian_slerp(q1, q2, 0.3, J0, J0 + 9, J0 + 18), QC_OK);
        set_env(e);
        s = qc_jacobian_slerp(q1, q2, 0.3, J, J + 9, J + 18);
        reset_env();
        ck_assert_msg(s == QC_OK && memcmp(J, J0, sizeof J) == 0, "qc_jacobian_slerp under %s", e->name);
    }
    /* trajectories of every kind, created and evaluated in each mode */
    for (i = 0; i < 8; ++i) t[i] = 0.1 * (double)i;
    qa_smooth_quats(&rng, kq, 8);
    for (s = QC_TRAJ_SLERP; s <= QC_TRAJ_BSPLINE; ++s) {
        qc_trajectory *h0 = NULL, *h = NULL;
        double a[10], b[10];
        ck_assert_int_eq(qc_trajectory_create(t, kq, 8, s, &h0), QC_OK);
        for (ei = 0; ei < N_ENVS; ++ei) {
            qc_status st;
            set_env(&k_envs[ei]);
            st = qc_trajectory_create(t, kq, 8, s, &h);
            reset_env();
            ck_assert_int_eq(st, QC_OK);
            double tb, te;
            ck_assert_int_eq(qc_trajectory_range(h0, &tb, &te), QC_OK);
            for (i = 0; i < 20; ++i) {
                double ti = tb + (te - tb) * (double)i / 19.0;
                ck_assert_int_eq(qc_trajectory_eval(h0, ti, a, a + 4, a + 7), QC_OK);
                set_env(&k_envs[ei]);
                st = qc_trajectory_eval(h, ti, b, b + 4, b + 7);
                reset_env();
                ck_assert_msg(st == QC_OK && memcmp(a, b, sizeof a) == 0, "trajectory kind %d under %s at t = %g",
                              s, k_envs[ei].name, ti);
            }
            qc_trajectory_destroy(h);
        }
        qc_trajectory_destroy(h0);
    }
    /* J_r^-1 and J_l^-1 at |v| = 2 pi (1 +- 5e-13): singular (QC_ERR_DOMAIN) in every mode */
    for (s = -1; s <= 1; s += 2) {
        const double v[3] = {0, 2 * M_PI * (1 + s * 5e-13), 0};
        for (ei = 0; ei <= N_ENVS; ++ei) {
            qc_status a, b;
            tk_fill(J, 18);
            if (ei < N_ENVS) set_env(&k_envs[ei]);
            a = qc_right_jacobian_inverse(v, J);
            b = qc_left_jacobian_inverse(v, J + 9);
            reset_env();
            ck_assert_msg(a == QC_ERR_DOMAIN && b == QC_ERR_DOMAIN && tk_untouched(J, 18),
                          "J^-1 at 2 pi (1 %c 5e-13) under %s: %d %d", s < 0 ? '-' : '+',
                          ei < N_ENVS ? k_envs[ei].name : "FE_TONEAREST", a, b);
        }
    }
}
END_TEST

/* qc_integrate_rate_fn: the callback sees the caller's environment, and may call back into the
 * library; the result is the round-to-nearest one; a longjmp out of the callback leaves the
 * caller's environment and nothing stale behind. */
typedef struct {
    unsigned csr_seen; /* MXCSR without flags, as seen by the callback */
    int nested_ok, jump;
    jmp_buf *env;
} rate_ctx;
static int32_t rate(double t, void *user, double w[3]) {
    rate_ctx *c = (rate_ctx *)user;
    double q[4];
    const double v[3] = {0, 0, 1};
    c->csr_seen = _mm_getcsr() & ~0x3Fu;
    c->nested_ok &= qc_expmap(v, q) == QC_OK && fabs(q[3] - sin(0.5)) < 1e-15 &&
                    (_mm_getcsr() & ~0x3Fu) == c->csr_seen;
    if (c->jump) longjmp(*c->env, 1);
    w[0] = t; /* no arithmetic here: the callback runs in the caller's rounding mode */
    w[1] = -0.5;
    w[2] = 0.25;
    return 0;
}
START_TEST(test_modes_callback) {
    const double q0[4] = {1, 0, 0, 0};
    double r0[4], r[4];
    size_t ei, steps;
    rate_ctx c = {0, 1, 0, NULL};
    jmp_buf jb;
    ck_assert_int_eq(qc_integrate_rate_fn(rate, &c, q0, 0.0, 1.0, 16, 0.0, r0, &steps), QC_OK);
    ck_assert_uint_eq(c.csr_seen, 0x1F80u);
    for (ei = 0; ei < N_ENVS; ++ei) {
        volatile unsigned before, after;
        qc_status st;
        c.nested_ok = 1;
        set_env(&k_envs[ei]);
        before = _mm_getcsr();
        st = qc_integrate_rate_fn(rate, &c, q0, 0.0, 1.0, 16, 0.0, r, &steps);
        after = _mm_getcsr();
        reset_env();
        ck_assert_msg(st == QC_OK && memcmp(r, r0, sizeof r) == 0, "rate_fn under %s", k_envs[ei].name);
        ck_assert_msg(c.csr_seen == (before & ~0x3Fu), "callback under %s saw MXCSR %#x, caller's %#x",
                      k_envs[ei].name, c.csr_seen, before);
        ck_assert_msg(c.nested_ok, "nested call from the callback under %s", k_envs[ei].name);
        ck_assert_uint_eq(after, before);
        /* leaving the callback by longjmp */
        c.jump = 1;
        c.env = &jb;
        set_env(&k_envs[ei]);
        before = _mm_getcsr();
        if (setjmp(jb) == 0) qc_integrate_rate_fn(rate, &c, q0, 0.0, 1.0, 16, 0.0, r, &steps);
        after = _mm_getcsr();
        reset_env();
        c.jump = 0;
        ck_assert_uint_eq(after & ~0x3Fu, before & ~0x3Fu);
        /* afterwards, in the default environment, the callback sees the default one */
        ck_assert_int_eq(qc_integrate_rate_fn(rate, &c, q0, 0.0, 1.0, 16, 0.0, r, &steps), QC_OK);
        ck_assert_uint_eq(c.csr_seen, 0x1F80u);
    }
}
END_TEST

/* ---- exceptions on valid input ---------------------------------------------------------------- */

static void flags_case(const qa_func *f, size_t fi, const char *path, int g, size_t v, void *ctx) {
    qa_call c;
    qc_status st;
    int fl;
    if (!setup(&c, f, 2000 + fi, g, v)) { qa_free(&c); return; }
    reset_env();
    st = qa_invoke(&c);
    fl = fetestexcept(TRAPS);
    if (st == QC_OK) {
        ++*(long *)ctx;
        if (fl)
            report("%s (%s, %s input %zu): QC_OK but raised%s%s%s", f->name, path, k_gen[g], v,
                   fl & FE_DIVBYZERO ? " FE_DIVBYZERO" : "", fl & FE_INVALID ? " FE_INVALID" : "",
                   fl & FE_OVERFLOW ? " FE_OVERFLOW" : "");
    }
    qa_release(&c);
    qa_free(&c);
}
START_TEST(test_flags) {
    long checked = 0;
    g_fail = 0;
    g_uniform_batches = 1;
    each_case(G_HUGE, flags_case, &checked);
    g_uniform_batches = 0;
    reset_env();
    printf("flags: %ld successful calls checked, %d raised an exception\n", checked, g_fail);
    ck_assert_msg(g_fail == 0, "%d successful calls raised FE_DIVBYZERO, FE_INVALID or FE_OVERFLOW", g_fail);
}
END_TEST

typedef struct {
    char *where; /* shared with the parent */
    int bad;
} traps_ctx;
static void traps_case(const qa_func *f, size_t fi, const char *path, int g, size_t v, void *ctx) {
    traps_ctx *t = (traps_ctx *)ctx;
    qa_call c;
    qc_status st;
    int enabled, changed = setup(&c, f, 3000 + fi, g, v);
    if (!changed) { qa_free(&c); return; }
    snprintf(t->where, 4096, "%s (%s, %s input %zu)", f->name, path, k_gen[g], v);
    reset_env();
    feenableexcept(TRAPS);
    st = qa_invoke(&c);
    enabled = fegetexcept();
    reset_env();
    if (enabled != TRAPS) {
        printf("%s: traps changed to %#x\n", t->where, (unsigned)enabled);
        ++t->bad;
    }
    if (g >= G_BAD_NAN && changed == 2 && f->returns_status && st != QC_ERR_NOT_FINITE) {
        printf("%s: status %d, not QC_ERR_NOT_FINITE\n", t->where, (int)st);
        ++t->bad;
    }
    qa_release(&c);
    qa_free(&c);
}

/* A forked child with the exceptions trapping runs every case; a shared page says which case
 * was running if it dies. */
START_TEST(test_traps) {
    char *where = mmap(NULL, 4096, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    pid_t pid;
    int wst;
    ck_assert(where != MAP_FAILED);
    where[0] = '\0';
    fflush(stdout);
    pid = fork();
    ck_assert(pid >= 0);
    if (pid == 0) {
        traps_ctx t = {where, 0};
        each_case(G_BAD_INF, traps_case, &t);
        fflush(stdout);
        _exit(t.bad ? 1 : 0);
    }
    ck_assert(waitpid(pid, &wst, 0) == pid);
    ck_assert_msg(!WIFSIGNALED(wst), "the child died of signal %d (%s) in %s", WTERMSIG(wst),
                  strsignal(WTERMSIG(wst)), where);
    ck_assert_msg(WIFEXITED(wst) && WEXITSTATUS(wst) == 0, "the child reported changed traps");
    munmap(where, 4096);
}
END_TEST

/* NaN / inf arguments with traps on: the status, not a signal (in the forked Check test). */
START_TEST(test_traps_bad_status) {
    const double nanv[3] = {NAN, 0, 0};
    double q[4];
    qc_status st;
    feenableexcept(TRAPS);
    st = qc_expmap(nanv, q);
    reset_env();
    ck_assert_int_eq(st, QC_ERR_NOT_FINITE);
}
END_TEST

/* ---- overlapping batch arrays ------------------------------------------------------------------ */

START_TEST(test_overlap) {
    size_t fi;
    int i, j, pairs = 0;
    g_fail = 0;
    for (fi = 0; fi < qa_nfuncs; ++fi) {
        const qa_func *f = &qa_funcs[fi];
        if (!qa_present(f) || !qa_is_elementwise(f)) continue;
        for (i = 0; i < f->np; ++i) {
            for (j = 0; j < f->np; ++j) {
                const qa_param *a = &f->p[i], *b = &f->p[j];
                long offs[4];
                int o, no = 0;
                if (i == j || (a->role != QA_IN && a->role != QA_OUT) || b->role != QA_OUT) continue;
                if (a->role == QA_OUT && j < i) continue; /* each output pair once */
                {
                    qa_call c;
                    tk_rng r = {4000 + fi};
                    long la, lb;
                    qa_setup(&c, f, 8, &r);
                    la = (long)c.len[i];
                    lb = (long)c.len[j];
                    /* b starts inside a, a starts inside b, same start with another shape
                       (b one double after a one-double a is no overlap) */
                    if (la > 1) offs[no++] = 1;
                    if (la > 2) offs[no++] = la - 1;
                    offs[no++] = -(lb - 1);
                    if (la != lb) offs[no++] = 0;
                    for (o = 0; o < no; ++o) {
                        long lo = offs[o] < 0 ? offs[o] : 0, hi = offs[o] + lb > la ? offs[o] + lb : la;
                        size_t span = (size_t)(hi - lo), n_bytes = sizeof(double) * span;
                        double *big = malloc(n_bytes), *copy = malloc(n_bytes);
                        char want_a[64], want_b[64];
                        qc_status st;
                        size_t k;
                        for (k = 0; k < span; ++k) big[k] = 0.5 / (double)(k + 1);
                        memcpy(big - lo, c.buf[i], sizeof(double) * (size_t)la);
                        memcpy(copy, big, n_bytes);
                        qa_fill_canary(&c);
                        qa_point(&c);
                        c.a[i] = big - lo;
                        c.a[j] = big - lo + offs[o];
                        st = qa_invoke(&c);
                        snprintf(want_a, sizeof want_a, "'%s'", a->name);
                        snprintf(want_b, sizeof want_b, "'%s'", b->name);
                        ++pairs;
                        if (st != QC_ERR_INVALID_ARGUMENT || !strstr(qc_last_error_message(), want_a) ||
                            !strstr(qc_last_error_message(), want_b))
                            report("%s: '%s' and '%s' %ld apart: status %d (%s)", f->name, a->name, b->name,
                                   offs[o], (int)st, qc_last_error_message());
                        else if (memcmp(big, copy, n_bytes) != 0 || !qa_untouched(&c, (size_t)-1))
                            report("%s: '%s' and '%s' %ld apart: memory written", f->name, a->name, b->name,
                                   offs[o]);
                        free(big);
                        free(copy);
                    }
                    /* exactly the same memory of the same shape: allowed (in place) */
                    if (la == lb && a->k == b->k && a->per_n == b->per_n && a->role == QA_IN) {
                        qc_status st;
                        qa_fill_canary(&c);
                        qa_point(&c);
                        c.a[j] = c.a[i];
                        st = qa_invoke(&c);
                        if (st == QC_ERR_INVALID_ARGUMENT && strstr(qc_last_error_message(), "overlap"))
                            report("%s: in-place '%s' = '%s' refused", f->name, b->name, a->name);
                    }
                    qa_free(&c);
                }
            }
        }
    }
    printf("overlap: %d overlapping pairs, %d failures\n", pairs, g_fail);
    ck_assert_int_gt(pairs, 50);
    ck_assert_msg(g_fail == 0, "%d overlapping calls were not refused", g_fail);
}
END_TEST

int main(void) {
    Suite *s = suite_create("fpenv");
    TCase *m = tcase_create("modes"), *x = tcase_create("exceptions"), *o = tcase_create("overlap");
    tcase_set_timeout(m, 600);
    tcase_set_timeout(x, 600);
    tcase_add_test(m, test_modes_table);
    tcase_add_test(m, test_modes_named);
    tcase_add_test(m, test_modes_callback);
    tcase_add_test(x, test_flags);
    tcase_add_test(x, test_traps);
    tcase_add_test(x, test_traps_bad_status);
    suite_add_tcase(s, m);
    suite_add_tcase(s, x);
    tcase_add_test(o, test_overlap);
    suite_add_tcase(s, o);
    return tk_run_suite(s, 0);
}

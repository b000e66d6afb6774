/* SPDX-License-Identifier: MIT */
/* Batch API: every qc_*_n is compared element by element with its single-element
 * function on random and hard inputs (near identity, near pi, exactly pi, tiny and huge
 * vectors, slightly non-unit, overflowing): bitwise equal results (the header's claim), equal
 * statuses, failing elements untouched, inputs untouched, first_bad / n_bad, in-place use;
 * on every dispatch path the CPU supports (the others are printed as skipped). The Jacobian
 * and circle-operator forms are also checked against a __float128 reference (ref128.h), and
 * the accuracy goals of docs/rotation.md are checked on the batch results of the harness regimes.
 * With --env-only the binary checks that QUATCALC_DISPATCH chose the path (CTest runs it so
 * for every path). */
#include <check.h>
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ref128.h"
#include "testkit.h"
#include "check_main.h"

#define N 1003 /* not a multiple of any block width: tails are exercised */

static const char *const k_paths[3] = {"portable", "avx2", "avx512"};

/* ---- uniform wrappers -------------------------------------------------------------------- */

typedef qc_status (*batch_fn)(size_t n, const double *a, const double *b, const double *e,
                              double *out, size_t *fb, size_t *nb);
typedef qc_status (*single_fn)(const double *a, const double *b, const double *e, double *out);

enum { K_NONE, K_QUAT, K_UNIT, K_VEC, K_MAT, K_ETA };

typedef struct {
    const char *name;
    int ka, kb, ke; /* input kinds (K_NONE: unused) */
    int nout;       /* doubles per output element */
    int bcast_a, bcast_b;
    batch_fn bf;
    single_fn sf;   /* the single-element function, same results bit for bit */
} op_t;

static int width(int kind) {
    switch (kind) {
        case K_QUAT: case K_UNIT: return 4;
        case K_VEC: return 3;
        case K_MAT: return 9;
        case K_ETA: return 1;
        default: return 0;
    }
}

#define B2(NAME, CALL) \
    static qc_status NAME(size_t n, const double *a, const double *b, const double *e, \
                          double *o, size_t *f, size_t *c) { (void)a; (void)b; (void)e; return CALL; }
#define S2(NAME, CALL) \
    static qc_status NAME(const double *a, const double *b, const double *e, double *o) { \
        (void)a; (void)b; (void)e; return CALL; }

B2(b_compose, qc_compose_n(n, a, b, o, f, c))
B2(b_compose_1n, qc_compose_1n(n, a, b, o, f, c))
B2(b_compose_n1, qc_compose_n1(n, a, b, o, f, c))
S2(s_compose, qc_compose(a, b, o))
B2(b_inverse, qc_inverse_n(n, a, o, f, c))
S2(s_inverse, qc_inverse(a, o))
B2(b_normalize, qc_normalize_n(n, a, o, f, c))
S2(s_normalize, qc_normalize(a, o))
B2(b_rotate, qc_rotate_n(n, a, b, o, f, c))
B2(b_rotate_1n, qc_rotate_1n(n, a, b, o, f, c))
S2(s_rotate, qc_rotate(a, b, o))
B2(b_rotinv, qc_rotate_inverse_n(n, a, b, o, f, c))
B2(b_rotinv_1n, qc_rotate_inverse_1n(n, a, b, o, f, c))
S2(s_rotinv, qc_rotate_inverse(a, b, o))
B2(b_expmap, qc_expmap_n(n, a, o, f, c))
S2(s_expmap, qc_expmap(a, o))
B2(b_logmap, qc_logmap_n(n, a, o, f, c))
S2(s_logmap, qc_logmap(a, o))
B2(b_to_matrix, qc_to_matrix_n(n, a, o, f, c))
S2(s_to_matrix, qc_to_matrix(a, o))
B2(b_from_matrix, qc_from_matrix_n(n, a, o, f, c))
S2(s_from_matrix, qc_from_matrix(a, o))
B2(b_boxplus, qc_boxplus_n(n, a, b, o, f, c))
B2(b_boxminus, qc_boxminus_n(n, a, b, o, f, c))
B2(b_between, qc_between_n(n, a, b, o, f, c))
B2(b_slerp, qc_slerp_n(n, a, b, e, o, f, c))
/* Jacobian forms, one output at a time (the other NULL) */
B2(b_jc1, qc_jacobian_compose_n(n, a, b, o, NULL, f, c))
B2(b_jc2, qc_jacobian_compose_n(n, a, b, NULL, o, f, c))
B2(b_jr1, qc_jacobian_rotate_n(n, a, b, o, NULL, f, c))
B2(b_jr2, qc_jacobian_rotate_n(n, a, b, NULL, o, f, c))
B2(b_jp1, qc_jacobian_boxplus_n(n, a, b, o, NULL, f, c))
B2(b_jp2, qc_jacobian_boxplus_n(n, a, b, NULL, o, f, c))
B2(b_jm1, qc_jacobian_boxminus_n(n, a, b, o, NULL, f, c))
B2(b_jm2, qc_jacobian_boxminus_n(n, a, b, NULL, o, f, c))

S2(s_boxplus, qc_boxplus(a, b, o))
S2(s_boxminus, qc_boxminus(a, b, o))
S2(s_between, qc_between(a, b, o))
S2(s_slerp, qc_slerp(a, b, *e, o))
S2(s_jc1, qc_jacobian_compose(a, b, o, NULL))
S2(s_jc2, qc_jacobian_compose(a, b, NULL, o))
S2(s_jr1, qc_jacobian_rotate(a, b, o, NULL))
S2(s_jr2, qc_jacobian_rotate(a, b, NULL, o))
S2(s_jp1, qc_jacobian_boxplus(a, b, o, NULL))
S2(s_jp2, qc_jacobian_boxplus(a, b, NULL, o))
S2(s_jm1, qc_jacobian_boxminus(a, b, o, NULL))
S2(s_jm2, qc_jacobian_boxminus(a, b, NULL, o))

/* Value-and-Jacobian forms: the value and both Jacobians packed per element into one output
 * of WO + 18 doubles (value, J1, J2); MODE bit 1 asks for J1, bit 2 for J2 (an output not
 * asked for keeps the canary in both the batch and the single-element result). */
#define MAXOUT 25 /* value, two Jacobians and a derivative (slerp_j_n) */
static void jsplit(double *o, size_t n, int wo, double *v, double *P, double *Q, int back) {
    size_t i;
    for (i = 0; i < n; ++i) {
        double *e = o + (size_t)(wo + 18) * i;
        if (back) {
            memcpy(e, v + wo * i, sizeof(double) * wo);
            memcpy(e + wo, P + 9 * i, sizeof(double) * 9);
            memcpy(e + wo + 9, Q + 9 * i, sizeof(double) * 9);
        } else {
            memcpy(v + wo * i, e, sizeof(double) * wo);
            memcpy(P + 9 * i, e + wo, sizeof(double) * 9);
            memcpy(Q + 9 * i, e + wo + 9, sizeof(double) * 9);
        }
    }
}
#define BJ(NAME, WO, MODE, CALL)                                                             \
    static qc_status NAME(size_t n, const double *a, const double *b, const double *e,       \
                          double *o, size_t *f, size_t *c) {                                 \
        double *v = malloc(sizeof(double) * n * WO), *P = malloc(sizeof(double) * n * 9),    \
               *Q = malloc(sizeof(double) * n * 9), *J1, *J2;                                \
        qc_status s;                                                                         \
        (void)a; (void)b; (void)e;                                                           \
        jsplit(o, n, WO, v, P, Q, 0);                                                        \
        J1 = (MODE & 1) ? P : NULL; J2 = (MODE & 2) ? Q : NULL;                              \
        (void)J2;                                                                            \
        s = CALL;                                                                            \
        jsplit(o, n, WO, v, P, Q, 1);                                                        \
        free(v); free(P); free(Q);                                                           \
        return s;                                                                            \
    }
#define SJ(NAME, WO, MODE, CALL)                                                              \
    static qc_status NAME(const double *a, const double *b, const double *e, double *o) {    \
        double *J1 = (MODE & 1) ? o + WO : NULL, *J2 = (MODE & 2) ? o + WO + 9 : NULL;        \
        (void)a; (void)b; (void)e; (void)J2;                                                  \
        return CALL;                                                                          \
    }
#define JOP2(OP, BATCH, SINGLE, WO, MODE)                                 \
    BJ(bj_##OP##MODE, WO, MODE, BATCH(n, a, b, v, J1, J2, f, c))          \
    SJ(sj_##OP##MODE, WO, MODE, SINGLE(a, b, o, J1, J2))
#define JOP1(OP, BATCH, SINGLE, WO, MODE)                                 \
    BJ(bj_##OP##MODE, WO, MODE, BATCH(n, a, v, J1, f, c))                 \
    SJ(sj_##OP##MODE, WO, MODE, SINGLE(a, o, J1))
JOP2(compose, qc_compose_j_n, qc_compose_j, 4, 3)
JOP2(compose, qc_compose_j_n, qc_compose_j, 4, 1)
JOP2(compose, qc_compose_j_n, qc_compose_j, 4, 2)
JOP2(compose, qc_compose_j_n, qc_compose_j, 4, 0)
JOP2(between, qc_between_j_n, qc_between_j, 4, 3)
JOP2(between, qc_between_j_n, qc_between_j, 4, 1)
JOP2(rotate, qc_rotate_j_n, qc_rotate_j, 3, 3)
JOP2(rotate, qc_rotate_j_n, qc_rotate_j, 3, 2)
JOP2(rotate_inverse, qc_rotate_inverse_j_n, qc_rotate_inverse_j, 3, 3)
JOP2(rotate_inverse, qc_rotate_inverse_j_n, qc_rotate_inverse_j, 3, 1)
JOP2(boxplus, qc_boxplus_j_n, qc_boxplus_j, 4, 3)
JOP2(boxplus, qc_boxplus_j_n, qc_boxplus_j, 4, 2)
JOP2(boxminus, qc_boxminus_j_n, qc_boxminus_j, 3, 3)
JOP2(boxminus, qc_boxminus_j_n, qc_boxminus_j, 3, 1)
JOP2(boxminus, qc_boxminus_j_n, qc_boxminus_j, 3, 0)
JOP1(inverse, qc_inverse_j_n, qc_inverse_j, 4, 1)
JOP1(inverse, qc_inverse_j_n, qc_inverse_j, 4, 0)
JOP1(expmap, qc_expmap_j_n, qc_expmap_j, 4, 1)
JOP1(expmap, qc_expmap_j_n, qc_expmap_j, 4, 0)
JOP1(logmap, qc_logmap_j_n, qc_logmap_j, 3, 1)
/* The forms with a scalar argument per element (e) and the derivative by it: value, J1, J2 and d
 * (3 doubles) packed into WO + 21 doubles; MODE bit 4 asks for d. pow_unit has no J2 (its slot
 * keeps the canary). */
static void jsplit_d(double *o, size_t n, double *v, double *P, double *Q, double *D, int back) {
    size_t i;
    for (i = 0; i < n; ++i) {
        double *e = o + 25 * i;
        if (back) {
            memcpy(e, v + 4 * i, sizeof(double) * 4);
            memcpy(e + 4, P + 9 * i, sizeof(double) * 9);
            memcpy(e + 13, Q + 9 * i, sizeof(double) * 9);
            memcpy(e + 22, D + 3 * i, sizeof(double) * 3);
        } else {
            memcpy(v + 4 * i, e, sizeof(double) * 4);
            memcpy(P + 9 * i, e + 4, sizeof(double) * 9);
            memcpy(Q + 9 * i, e + 13, sizeof(double) * 9);
            memcpy(D + 3 * i, e + 22, sizeof(double) * 3);
        }
    }
}
#define BJD(NAME, MODE, CALL)                                                                  \
    static qc_status NAME(size_t n, const double *a, const double *b, const double *e,         \
                          double *o, size_t *f, size_t *c) {                                   \
        double *v = malloc(sizeof(double) * n * 4), *P = malloc(sizeof(double) * n * 9),       \
               *Q = malloc(sizeof(double) * n * 9), *D = malloc(sizeof(double) * n * 3), *J1, \
               *J2, *d;                                                                        \
        qc_status s;                                                                           \
        (void)a; (void)b; (void)e;                                                             \
        jsplit_d(o, n, v, P, Q, D, 0);                                                         \
        J1 = (MODE & 1) ? P : NULL; J2 = (MODE & 2) ? Q : NULL; d = (MODE & 4) ? D : NULL;     \
        (void)J2;                                                                              \
        s = CALL;                                                                              \
        jsplit_d(o, n, v, P, Q, D, 1);                                                         \
        free(v); free(P); free(Q); free(D);                                                    \
        return s;                                                                              \
    }
#define SJD(NAME, MODE, CALL)                                                                  \
    static qc_status NAME(const double *a, const double *b, const double *e, double *o) {     \
        double *J1 = (MODE & 1) ? o + 4 : NULL, *J2 = (MODE & 2) ? o + 13 : NULL,             \
               *d = (MODE & 4) ? o + 22 : NULL;                                                \
        (void)a; (void)b; (void)e; (void)J2;                                                   \
        return CALL;                                                                           \
    }
#define JOPS(MODE)                                                                   \
    BJD(bj_slerp##MODE, MODE, qc_slerp_j_n(n, a, b, e, v, J1, J2, d, f, c))          \
    SJD(sj_slerp##MODE, MODE, qc_slerp_j(a, b, *e, o, J1, J2, d))
#define JOPP(MODE)                                                                   \
    BJD(bj_pow_unit##MODE, MODE, qc_pow_unit_j_n(n, a, e, v, J1, d, f, c))           \
    SJD(sj_pow_unit##MODE, MODE, qc_pow_unit_j(a, *e, o, J1, d))
JOPS(7)
JOPS(1)
JOPS(6)
JOPS(0)
JOPP(5)
JOPP(1)
JOPP(4)
JOPP(0)
#define JENTD(OP, KB, MODE) \
    {#OP "_j_n mode " #MODE, K_UNIT, KB, K_ETA, 25, 0, 0, bj_##OP##MODE, sj_##OP##MODE}

#define JENT(OP, KA, KB, WO, MODE) \
    {#OP "_j_n mode " #MODE, KA, KB, K_NONE, WO + 18, 0, 0, bj_##OP##MODE, sj_##OP##MODE}

static op_t ops[] = {
    {"compose_n", K_QUAT, K_QUAT, K_NONE, 4, 0, 0, b_compose, s_compose},
    {"compose_1n", K_QUAT, K_QUAT, K_NONE, 4, 1, 0, b_compose_1n, s_compose},
    {"compose_n1", K_QUAT, K_QUAT, K_NONE, 4, 0, 1, b_compose_n1, s_compose},
    {"inverse_n", K_QUAT, K_NONE, K_NONE, 4, 0, 0, b_inverse, s_inverse},
    {"normalize_n", K_QUAT, K_NONE, K_NONE, 4, 0, 0, b_normalize, s_normalize},
    {"rotate_n", K_UNIT, K_VEC, K_NONE, 3, 0, 0, b_rotate, s_rotate},
    {"rotate_1n", K_UNIT, K_VEC, K_NONE, 3, 1, 0, b_rotate_1n, s_rotate},
    {"rotate_inverse_n", K_UNIT, K_VEC, K_NONE, 3, 0, 0, b_rotinv, s_rotinv},
    {"rotate_inverse_1n", K_UNIT, K_VEC, K_NONE, 3, 1, 0, b_rotinv_1n, s_rotinv},
    {"expmap_n", K_VEC, K_NONE, K_NONE, 4, 0, 0, b_expmap, s_expmap},
    {"logmap_n", K_UNIT, K_NONE, K_NONE, 3, 0, 0, b_logmap, s_logmap},
    {"to_matrix_n", K_UNIT, K_NONE, K_NONE, 9, 0, 0, b_to_matrix, s_to_matrix},
    {"from_matrix_n", K_MAT, K_NONE, K_NONE, 4, 0, 0, b_from_matrix, s_from_matrix},
    {"boxplus_n", K_UNIT, K_VEC, K_NONE, 4, 0, 0, b_boxplus, s_boxplus},
    {"boxminus_n", K_UNIT, K_UNIT, K_NONE, 3, 0, 0, b_boxminus, s_boxminus},
    {"between_n", K_UNIT, K_UNIT, K_NONE, 4, 0, 0, b_between, s_between},
    {"slerp_n", K_UNIT, K_UNIT, K_ETA, 4, 0, 0, b_slerp, s_slerp},
    {"jacobian_compose_n J1", K_UNIT, K_UNIT, K_NONE, 9, 0, 0, b_jc1, s_jc1},
    {"jacobian_compose_n J2", K_UNIT, K_UNIT, K_NONE, 9, 0, 0, b_jc2, s_jc2},
    {"jacobian_rotate_n Jq", K_UNIT, K_VEC, K_NONE, 9, 0, 0, b_jr1, s_jr1},
    {"jacobian_rotate_n Jv", K_UNIT, K_VEC, K_NONE, 9, 0, 0, b_jr2, s_jr2},
    {"jacobian_boxplus_n Jq", K_UNIT, K_VEC, K_NONE, 9, 0, 0, b_jp1, s_jp1},
    {"jacobian_boxplus_n Jv", K_UNIT, K_VEC, K_NONE, 9, 0, 0, b_jp2, s_jp2},
    {"jacobian_boxminus_n Jq", K_UNIT, K_UNIT, K_NONE, 9, 0, 0, b_jm1, s_jm1},
    {"jacobian_boxminus_n Jp", K_UNIT, K_UNIT, K_NONE, 9, 0, 0, b_jm2, s_jm2},
    JENT(compose, K_UNIT, K_UNIT, 4, 3), JENT(compose, K_UNIT, K_UNIT, 4, 1),
    JENT(compose, K_UNIT, K_UNIT, 4, 2), JENT(compose, K_UNIT, K_UNIT, 4, 0),
    JENT(between, K_UNIT, K_UNIT, 4, 3), JENT(between, K_UNIT, K_UNIT, 4, 1),
    JENT(rotate, K_UNIT, K_VEC, 3, 3), JENT(rotate, K_UNIT, K_VEC, 3, 2),
    JENT(rotate_inverse, K_UNIT, K_VEC, 3, 3), JENT(rotate_inverse, K_UNIT, K_VEC, 3, 1),
    JENT(boxplus, K_UNIT, K_VEC, 4, 3), JENT(boxplus, K_UNIT, K_VEC, 4, 2),
    JENT(boxminus, K_UNIT, K_UNIT, 3, 3), JENT(boxminus, K_UNIT, K_UNIT, 3, 1),
    JENT(boxminus, K_UNIT, K_UNIT, 3, 0),
    JENT(inverse, K_UNIT, K_NONE, 4, 1), JENT(inverse, K_UNIT, K_NONE, 4, 0),
    JENT(expmap, K_VEC, K_NONE, 4, 1), JENT(expmap, K_VEC, K_NONE, 4, 0),
    JENT(logmap, K_UNIT, K_NONE, 3, 1),
    JENTD(slerp, K_UNIT, 7), JENTD(slerp, K_UNIT, 1), JENTD(slerp, K_UNIT, 6),
    JENTD(slerp, K_UNIT, 0), JENTD(pow_unit, K_NONE, 5), JENTD(pow_unit, K_NONE, 1),
    JENTD(pow_unit, K_NONE, 4), JENTD(pow_unit, K_NONE, 0),
};
#define N_OPS ((int)(sizeof ops / sizeof ops[0]))

/* ---- inputs ------------------------------------------------------------------------------ */

static const double k_angles[] = {0.0, 1e-300, 1e-20, 1e-8, 1e-3, 0.5, 2.0, 3.0,
                                  M_PI - 1e-4, M_PI - 1e-8, M_PI - 1e-12, M_PI, -1.0};
#define N_ANGLES ((int)(sizeof k_angles / sizeof k_angles[0]))

static void unit_quat(tk_rng *g, double q[4]) {
    double u[3], a = k_angles[tk_next(g) % N_ANGLES], s, c;
    int i;
    if (a < 0.0) { tk_unit_quat(g, q); return; } /* uniform */
    tk_unit_vector(g, u);
    s = sin(0.5 * a); c = cos(0.5 * a);
    if (a == M_PI) c = 0.0; /* exactly 180 degrees */
    q[0] = c; q[1] = s * u[0]; q[2] = s * u[1]; q[3] = s * u[2];
    if (tk_next(g) & 1) for (i = 0; i < 4; ++i) q[i] = -q[i];
    if ((tk_next(g) & 3) == 0) { /* slightly off the sphere, within the tolerance */
        double f = 1.0 + tk_range(g, -5e-6, 5e-6);
        for (i = 0; i < 4; ++i) q[i] *= f;
    }
}
static void gen(tk_rng *g, int kind, double *x) {
    int i;
    switch (kind) {
        case K_QUAT: {
            unsigned r = (unsigned)(tk_next(g) % 8);
            if (r < 3) { unit_quat(g, x); break; }
            tk_quat(g, x, pow(10.0, tk_range(g, -150.0, 150.0)));
            if (r == 7) x[tk_next(g) % 4] = 0.0;
            if ((tk_next(g) % 64) == 0) for (i = 0; i < 4; ++i) x[i] *= 1e160; /* may overflow */
            break;
        }
        case K_UNIT: unit_quat(g, x); break;
        case K_VEC: {
            static const double len[] = {0.0, 1e-310, 1e-300, 1e-20, 1e-8, 1e-3, 0.5, 1.0, 3.0,
                                         M_PI, 2 * M_PI, 10.0, 1e3, 1e8, 1e300};
            double l = len[tk_next(g) % (sizeof len / sizeof len[0])];
            tk_unit_vector(g, x);
            if ((tk_next(g) & 3) == 0) l = tk_range(g, 0.0, 4.0);
            for (i = 0; i < 3; ++i) x[i] *= l;
            break;
        }
        case K_MAT: {
            double q[4];
            /* rounded rotations and, moved entrywise, both sides of from_matrix's first-order
             * test (2^-30), up to and beyond the tolerance; now and then a reflection */
            static const double pert[] = {0.0, 0.0, 0.0, 1e-15, 1e-10, 1e-7, 3e-6, 2e-5};
            double d;
            do unit_quat(g, q); while (qc_to_matrix(q, x) != QC_OK);
            d = pert[tk_next(g) % 8];
            if (d > 0.0) for (i = 0; i < 9; ++i) x[i] += tk_range(g, -d, d);
            if ((tk_next(g) % 16) == 0) for (i = 6; i < 9; ++i) x[i] = -x[i];
            break;
        }
        case K_ETA: {
            unsigned r = (unsigned)(tk_next(g) % 6);
            x[0] = r == 0 ? 0.0 : r == 1 ? 1.0 : r == 2 ? 0.5 : tk_range(g, -0.5, 1.5);
            break;
        }
        default: break;
    }
}

typedef struct {
    double *a, *b, *e;
} inputs_t;

static void make_inputs(const op_t *op, tk_rng *g, inputs_t *in) {
    size_t i;
    int wa = width(op->ka), wb = width(op->kb);
    in->a = calloc((size_t)N * 9, sizeof(double));
    in->b = calloc((size_t)N * 9, sizeof(double));
    in->e = calloc((size_t)N, sizeof(double));
    for (i = 0; i < N; ++i) {
        if (wa) gen(g, op->ka, in->a + wa * i);
        if (wb) gen(g, op->kb, in->b + wb * i);
        gen(g, K_ETA, in->e + i);
    }
}
static void free_inputs(inputs_t *in) { free(in->a); free(in->b); free(in->e); }

/* Bad elements at fixed places (block starts, middles, the tail): NaN, inf, non-unit, zero. */
static const size_t k_bad[] = {0, 5, 8, 9, 17, 500, 1001, 1002};
#define N_BAD ((int)(sizeof k_bad / sizeof k_bad[0]))
static void inject_bad(const op_t *op, inputs_t *in) {
    int k;
    for (k = 0; k < N_BAD; ++k) {
        size_t i = k_bad[k];
        int wa = width(op->ka), wb = width(op->kb);
        switch (k % 4) {
            case 0: in->a[wa * i + (k % wa)] = nan(""); break;
            case 1:
                if (wb) in->b[wb * i] = -HUGE_VAL;
                else in->a[wa * i] = HUGE_VAL;
                break;
            case 2: { /* not unit / not a rotation / zero */
                int j;
                if (op->ka == K_QUAT) for (j = 0; j < 4; ++j) in->a[4 * i + j] = 0.0;
                else if (op->ka == K_VEC) in->a[3 * i + 1] = nan("");
                else for (j = 0; j < wa; ++j) in->a[wa * i + j] *= 2.0;
                break;
            }
            default:
                if (op->kb == K_UNIT) in->b[4 * i] += 0.5;
                else in->e[i] = nan("");
                break;
        }
    }
}

/* ---- the element-by-element comparison --------------------------------------------------- */

/* Runs op on the inputs (batch and single), checks everything; returns the number of
 * elements that failed. in_place: out is the same array as a (when the shapes allow). */
static size_t check_op(const op_t *op, const inputs_t *in, int in_place) {
    int wa = width(op->ka), wb = width(op->kb), no = op->nout;
    size_t i, fb = 12345, nb = 12345, ref_first = N, ref_bad = 0;
    qc_status ref_st = QC_OK, st;
    double *ref = malloc(sizeof(double) * N * MAXOUT), *out = malloc(sizeof(double) * N * MAXOUT);
    double *a0 = malloc(sizeof(double) * N * 9), *b0 = malloc(sizeof(double) * N * 9);
    double *e0 = malloc(sizeof(double) * N);
    double *aa = in->a;
    memcpy(a0, in->a, sizeof(double) * N * 9);
    memcpy(b0, in->b, sizeof(double) * N * 9);
    memcpy(e0, in->e, sizeof(double) * N);
    for (i = 0; i < N * MAXOUT; ++i) ref[i] = TK_CANARY;
    /* expected: the single-element results; failing elements keep the canary */
    for (i = 0; i < N; ++i) {
        const double *ai = op->bcast_a ? in->a : in->a + wa * i;
        const double *bi = op->bcast_b ? in->b : in->b + wb * i;
        qc_status s = op->sf(ai, bi, in->e + i, ref + no * i);
        if (s != QC_OK && ref_bad++ == 0) { ref_first = i; ref_st = s; }
    }
    if (in_place) /* in place, a failing element keeps its input */
        for (i = 0; i < N; ++i)
            if (tk_untouched(ref + no * i, no)) memcpy(ref + no * i, a0 + no * i, sizeof(double) * no);
    if (in_place) {
        aa = malloc(sizeof(double) * N * 9);
        memcpy(aa, a0, sizeof(double) * N * 9);
        st = op->bf(N, aa, in->b, in->e, aa, &fb, &nb);
        memcpy(out, aa, sizeof(double) * N * 9);
    } else {
        for (i = 0; i < N * MAXOUT; ++i) out[i] = TK_CANARY;
        st = op->bf(N, in->a, in->b, in->e, out, &fb, &nb);
    }
    /* inputs untouched */
    ck_assert_msg(memcmp(b0, in->b, sizeof(double) * N * 9) == 0, "%s modified b", op->name);
    ck_assert_msg(memcmp(e0, in->e, sizeof(double) * N) == 0, "%s modified eta", op->name);
    if (!in_place)
        ck_assert_msg(memcmp(a0, in->a, sizeof(double) * N * 9) == 0, "%s modified a", op->name);
    for (i = 0; i < (size_t)N * no; ++i)
        if (memcmp(&ref[i], &out[i], sizeof(double)) != 0)
            ck_abort_msg("%s [%s%s]: element %zu component %zu: batch %.17g, reference %.17g",
                         op->name, qc_batch_dispatch_name(), in_place ? ", in place" : "",
                         i / no, i % no, out[i], ref[i]);
    ck_assert_msg(st == ref_st, "%s: status %d, expected %d", op->name, st, ref_st);
    ck_assert_msg(fb == ref_first, "%s: first_bad %zu, expected %zu", op->name, fb, ref_first);
    ck_assert_msg(nb == ref_bad, "%s: n_bad %zu, expected %zu", op->name, nb, ref_bad);
    if (st != QC_OK) {
        char want[64];
        snprintf(want, sizeof want, "element %zu ", fb);
        ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_"));
        ck_assert_msg(strstr(qc_last_error_message(), want) != NULL, "%s: message '%s'", op->name,
                      qc_last_error_message());
    }
    if (in_place) free(aa);
    free(ref); free(out); free(a0); free(b0); free(e0);
    return ref_bad;
}

/* every op on the active path: random/hard inputs, bad elements, in place */
static void check_all_ops(unsigned seed) {
    int k;
    for (k = 0; k < N_OPS; ++k) {
        tk_rng g = {seed + 977u * (unsigned)k};
        inputs_t in;
        const op_t *op = &ops[k];
        make_inputs(op, &g, &in);
        check_op(op, &in, 0);
        if (op->nout == width(op->ka) && !op->bcast_a) check_op(op, &in, 1);
        inject_bad(op, &in);
        /* the NaN and inf injections fail in every op (half of k_bad) */
        ck_assert_msg(check_op(op, &in, 0) >= (size_t)N_BAD / 2, "%s: bad elements",
                      op->name);
        if (op->nout == width(op->ka) && !op->bcast_a) check_op(op, &in, 1);
        free_inputs(&in);
    }
}

START_TEST(test_all_paths_equal_single) {
    int p, n_run = 0;
    const char *saved = qc_batch_dispatch_name();
    char skipped[64] = "";
    for (p = 0; p < 3; ++p) {
        int32_t ok = -1;
        ck_assert_int_eq(qc_batch_dispatch_supported(k_paths[p], &ok), QC_OK);
        if (!ok) {
            ck_assert_int_eq(qc_batch_set_dispatch(k_paths[p]), QC_ERR_INVALID_ARGUMENT);
            strcat(skipped, " ");
            strcat(skipped, k_paths[p]);
            continue;
        }
        ck_assert_int_eq(qc_batch_set_dispatch(k_paths[p]), QC_OK);
        ck_assert_str_eq(qc_batch_dispatch_name(), k_paths[p]);
        check_all_ops(20261213u);
        ++n_run;
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    printf("batch dispatch paths tested: %d; skipped (CPU lacks them):%s\n", n_run,
           skipped[0] ? skipped : " none");
    ck_assert_int_ge(n_run, 1);
}
END_TEST

/* Single-element calls take the dispatch path's vector or one-element form when it has one:
 * statuses and results must be those of the portable path (the scalar core) bit for bit, for
 * every operation with a single-element function, in place too, and a failing call must leave
 * its output untouched. Inputs: each kind's generator with NaN, infinite and non-unit entries mixed in. */
START_TEST(test_single_calls_equal_on_every_path) {
    enum { M = 1500 };
    enum { OUT_MAX = 32 }; /* the widest output element: value + two 3x3 Jacobians */
    static double in[3][M][9], ref[M][OUT_MAX];
    static int st_ref[M];
    const char *saved = qc_batch_dispatch_name();
    int k, n_run = 0, n_ops = 0;
    for (k = 0; k < N_OPS; ++k) {
        const op_t *op = &ops[k];
        const int kinds[3] = {op->ka, op->kb, op->ke};
        tk_rng g = {4242u + (unsigned)k};
        int i, p, j;
        if (op->bcast_a || op->bcast_b) continue; /* the same single function as its _n form */
        ck_assert_int_le(op->nout, OUT_MAX);
        for (i = 0; i < M; ++i)
            for (j = 0; j < 3; ++j) {
                double *x = in[j][i];
                gen(&g, kinds[j], x);
                if (kinds[j] == K_NONE) continue;
                if (i % 97 == 3 * j) x[i % width(kinds[j])] = nan("");
                if (i % 89 == 5 + j) x[i % width(kinds[j])] = (i & 1) ? HUGE_VAL : -HUGE_VAL;
                if (i % 83 == 7 + j && kinds[j] == K_UNIT) x[0] *= 1.5; /* not unit */
            }
        for (p = 0; p < 3; ++p) {
            int32_t ok = 0;
            ck_assert_int_eq(qc_batch_dispatch_supported(k_paths[p], &ok), QC_OK);
            if (!ok) continue;
            ck_assert_int_eq(qc_batch_set_dispatch(k_paths[p]), QC_OK);
            for (i = 0; i < M; ++i) {
                double o[OUT_MAX];
                int st;
                for (j = 0; j < OUT_MAX; ++j) o[j] = -7.0;
                st = op->sf(in[0][i], in[1][i], in[2][i], o);
                if (st != QC_OK)
                    for (j = 0; j < op->nout; ++j)
                        ck_assert_msg(o[j] == -7.0, "%s [%s] element %d: status %d wrote output %d",
                                      op->name, k_paths[p], i, st, j);
                /* in place (out = a, or out = b), where the shapes allow: the same status, the
                 * same result, or the input untouched on failure */
                for (j = 0; j < 2; ++j) {
                    double io[OUT_MAX];
                    const int kind = j == 0 ? op->ka : op->kb;
                    int st2, c;
                    if (kind == K_NONE || width(kind) != op->nout) continue;
                    memcpy(io, in[j][i], sizeof(double) * (size_t)op->nout);
                    st2 = j == 0 ? op->sf(io, in[1][i], in[2][i], io)
                                 : op->sf(in[0][i], io, in[2][i], io);
                    ck_assert_msg(st2 == st, "%s [%s] element %d in place (%d): status %d vs %d",
                                  op->name, k_paths[p], i, j, st2, st);
                    for (c = 0; c < op->nout; ++c)
                        ck_assert_msg(memcmp(&io[c], st == QC_OK ? &o[c] : &in[j][i][c],
                                             sizeof(double)) == 0,
                                      "%s [%s] element %d in place (%d): component %d differs",
                                      op->name, k_paths[p], i, j, c);
                }
                if (p == 0) {
                    st_ref[i] = st;
                    memcpy(ref[i], o, sizeof o);
                } else {
                    ck_assert_msg(st == st_ref[i], "%s [%s] element %d: status %d vs %d",
                                  op->name, k_paths[p], i, st, st_ref[i]);
                    ck_assert_msg(memcmp(o, ref[i], sizeof o) == 0,
                                  "%s [%s] element %d differs from the portable path", op->name,
                                  k_paths[p], i);
                }
            }
            if (k == 0) ++n_run;
        }
        ++n_ops;
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    printf("single calls of %d operations: %d paths agree bitwise\n", n_ops, n_run);
}
END_TEST

/* ---- argument errors, n = 0, broadcast of a bad element, one eta --------------------------- */

START_TEST(test_null_and_empty) {
    double q[8] = {1, 0, 0, 0, 0, 1, 0, 0}, out[8];
    size_t fb = 7, nb = 7;
    ck_assert_int_eq(qc_compose_n(0, NULL, NULL, NULL, &fb, &nb), QC_OK);
    ck_assert(fb == 0 && nb == 0);
    ck_assert_int_eq(qc_expmap_n(0, NULL, NULL, NULL, NULL), QC_OK);
    tk_fill(out, 8);
    ck_assert_int_eq(qc_compose_n(2, q, NULL, out, &fb, &nb), QC_ERR_NULL_POINTER);
    ck_assert(fb == 0 && nb == 2);
    ck_assert(tk_untouched(out, 8));
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_compose_n"));
    ck_assert_int_eq(qc_rotate_1n(2, NULL, q, out, NULL, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_slerp_n(2, q, q, NULL, out, NULL, NULL), QC_ERR_NULL_POINTER);
    ck_assert(tk_untouched(out, 8));
    ck_assert_int_eq(qc_jacobian_rotate_n(2, q, q, NULL, NULL, &fb, &nb), QC_ERR_INVALID_ARGUMENT);
    ck_assert(fb == 0 && nb == 2);
    ck_assert_int_eq(qc_jacobian_boxminus_n(2, q, q, NULL, NULL, NULL, NULL), QC_ERR_INVALID_ARGUMENT);
    /* combined forms: the value is required, the Jacobians are not; a Jacobian that overlaps an
     * input partially fails before anything is written */
    {
        double J[18], big[40];
        tk_fill(out, 8);
        tk_fill(J, 18);
        ck_assert_int_eq(qc_compose_j_n(0, NULL, NULL, NULL, NULL, NULL, &fb, &nb), QC_OK);
        ck_assert(fb == 0 && nb == 0);
        ck_assert_int_eq(qc_compose_j_n(2, q, q, NULL, J, J + 9, &fb, &nb), QC_ERR_NULL_POINTER);
        ck_assert(fb == 0 && nb == 2);
        ck_assert(tk_untouched(J, 18));
        ck_assert_int_eq(qc_expmap_j_n(1, NULL, out, J, NULL, NULL), QC_ERR_NULL_POINTER);
        ck_assert_int_eq(qc_boxminus_j_n(2, q, q, out, NULL, NULL, &fb, &nb), QC_OK);
        ck_assert(fb == 2 && nb == 0);
        memcpy(big, q, sizeof q);
        tk_fill(big + 8, 32);
        ck_assert_int_eq(qc_compose_j_n(2, big, big, big + 8, big + 4, NULL, &fb, &nb),
                         QC_ERR_INVALID_ARGUMENT);
        ck_assert(fb == 0 && nb == 2);
        ck_assert(tk_untouched(big + 8, 32));
        ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "overlap"));
    }
}
END_TEST

START_TEST(test_broadcast_bad_fails_all) {
    double q[4] = {2, 0, 0, 0}, v[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9}, out[9];
    size_t fb = 7, nb = 7;
    tk_fill(out, 9);
    ck_assert_int_eq(qc_rotate_1n(3, q, v, out, &fb, &nb), QC_ERR_NOT_UNIT);
    ck_assert(fb == 0 && nb == 3);
    ck_assert(tk_untouched(out, 9));
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_rotate_1n"));
}
END_TEST

START_TEST(test_slerp_scalar_eta) {
    /* one eta for all = per-element eta all equal (both compared bitwise) */
    tk_rng g = {99};
    double q1[4 * 64], q2[4 * 64], eta[64], o1[4 * 64], o2[4 * 64];
    size_t i, fb, nb;
    for (i = 0; i < 64; ++i) { unit_quat(&g, q1 + 4 * i); unit_quat(&g, q2 + 4 * i); eta[i] = 0.3; }
    ck_assert_int_eq(qc_slerp_n(64, q1, q2, eta, o1, NULL, NULL), QC_OK);
    ck_assert_int_eq(qc_slerp_n_scalar(64, q1, q2, 0.3, o2, NULL, NULL), QC_OK);
    ck_assert(memcmp(o1, o2, sizeof o1) == 0);
    tk_fill(o2, 4 * 64);
    ck_assert_int_eq(qc_slerp_n_scalar(64, q1, q2, nan(""), o2, &fb, &nb), QC_ERR_NOT_FINITE);
    ck_assert(fb == 0 && nb == 64);
    ck_assert(tk_untouched(o2, 4 * 64));
}
END_TEST

/* ---- circle operators on hard pairs, every path ------------------------------------------ */

/* Pairs (q1, q2) of the classes the generators above rarely or never produce, with eta from
 * a list of awkward values: q2 = q1, q2 = -q1, exactly and nearly 180 degrees apart, very near
 * each other, near-unit inputs (within the tolerance, and within rounding), eta outside [0, 1]
 * (up to the plain form of |eta - 1| >= 2^18), 0.5, tiny, next to 0, 1/2 and 1. */
static const double k_hard_eta[] = {0.0, 1.0, 0.5, 0.25, 0.75, -0.3, 1.7, -3.0, 5.0, 1e3,
                                    -1e4, 3e5, 1e-200, -1e-310, 0x1p-53, 1.0 - 0x1p-53,
                                    1.0 + 0x1p-52, 0.5 + 0x1p-53, 0.5 - 0x1p-54};
#define N_HARD_ETA ((int)(sizeof k_hard_eta / sizeof k_hard_eta[0]))

static void hard_pair(tk_rng *g, unsigned cls, double *q1, double *q2) {
    static const double near[] = {M_PI - 1e-4, M_PI - 1e-8, M_PI - 1e-12, M_PI, 1e-3, 1e-8,
                                  1e-14, 1e-300};
    double v[3], c, s;
    int i, k;
    tk_unit_quat(g, q1);
    switch (cls % 8) {
        case 0: memcpy(q2, q1, 4 * sizeof(double)); break;
        case 1: for (i = 0; i < 4; ++i) q2[i] = -q1[i]; break;
        case 2: /* exactly 180 degrees: q1 . q2 = 0 with exact products */
            k = 1 + (int)(tk_next(g) % 3);
            c = cos(tk_range(g, 0.0, 3.0)); s = sqrt(1.0 - c * c);
            for (i = 0; i < 4; ++i) q1[i] = q2[i] = 0.0;
            q1[0] = c; q1[k] = s;
            q2[0] = -s; q2[k] = c;
            if (tk_next(g) & 1) { double t[4]; memcpy(t, q1, sizeof t); memcpy(q1, q2, sizeof t); memcpy(q2, t, sizeof t); }
            break;
        case 3: case 4: /* q1 (+) v with |v| near pi or small */
            tk_rotvec(g, v, near[tk_next(g) % 8]);
            if (qc_boxplus(q1, v, q2) != QC_OK) memcpy(q2, q1, 4 * sizeof(double));
            break;
        case 5: /* near identity on both sides (tiny differences survive there) */
            tk_rotvec(g, v, near[4 + tk_next(g) % 4]);
            q1[0] = 1.0; q1[1] = q1[2] = q1[3] = 0.0;
            if (qc_expmap(v, q2) != QC_OK) memcpy(q2, q1, 4 * sizeof(double));
            break;
        default: tk_unit_quat(g, q2); break;
    }
    /* off the sphere: within the tolerance (used as q/|q|), or by a few ulps (used as is) */
    switch (tk_next(g) % 6) {
        case 0: for (i = 0; i < 4; ++i) q1[i] *= 1.0 + tk_range(g, -8e-6, 8e-6); break;
        case 1: for (i = 0; i < 4; ++i) q2[i] *= 1.0 + 3.0 * 0x1p-52; break;
        case 2: for (i = 0; i < 4; ++i) q2[i] *= 1.0 - 5.0 * 0x1p-53; break;
        default: break;
    }
}

static const op_t *find_op(const char *name) {
    int k;
    for (k = 0; k < N_OPS; ++k)
        if (strcmp(ops[k].name, name) == 0) return &ops[k];
    ck_abort_msg("no op %s", name);
    return NULL;
}

START_TEST(test_circle_hard_pairs) {
    const char *saved = qc_batch_dispatch_name();
    const op_t *sl = find_op("slerp_n"), *bm = find_op("boxminus_n");
    int p, j, n_run = 0;
    for (p = 0; p < 3; ++p) {
        int32_t ok = 0;
        tk_rng g = {31337u};
        inputs_t in;
        size_t i;
        ck_assert_int_eq(qc_batch_dispatch_supported(k_paths[p], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(k_paths[p]), QC_OK);
        in.a = calloc((size_t)N * 9, sizeof(double));
        in.b = calloc((size_t)N * 9, sizeof(double));
        in.e = calloc((size_t)N, sizeof(double));
        /* classes in runs of 16 (whole blocks of one class) and mixed, eta likewise */
        for (i = 0; i < N; ++i) {
            unsigned cls = i < 512 ? (unsigned)(i / 16) : (unsigned)tk_next(&g);
            hard_pair(&g, cls, in.a + 4 * i, in.b + 4 * i);
            in.e[i] = k_hard_eta[(i < 512 ? i / 128 + 3 * (i / 16) : tk_next(&g)) % N_HARD_ETA];
        }
        check_op(sl, &in, 0);
        check_op(sl, &in, 1);
        check_op(bm, &in, 0);
        /* one eta for all: qc_slerp_n_scalar against qc_slerp, bitwise, statuses */
        for (j = 0; j < N_HARD_ETA; ++j) {
            static double o1[4 * N], o2[4 * N];
            size_t fb = 7, nb = 7, bad = 0, first = N;
            qc_status st, st1 = QC_OK;
            tk_fill(o2, 4 * N);
            st = qc_slerp_n_scalar(N, in.a, in.b, k_hard_eta[j], o2, &fb, &nb);
            for (i = 0; i < N; ++i) {
                qc_status s1;
                tk_fill(o1 + 4 * i, 4);
                s1 = qc_slerp(in.a + 4 * i, in.b + 4 * i, k_hard_eta[j], o1 + 4 * i);
                if (s1 != QC_OK && bad++ == 0) { first = i; st1 = s1; }
            }
            ck_assert_msg(memcmp(o1, o2, sizeof o1) == 0, "slerp_n_scalar [%s] eta %g differs",
                          k_paths[p], k_hard_eta[j]);
            ck_assert_int_eq(st, st1);
            ck_assert(fb == first && nb == bad);
        }
        free_inputs(&in);
        ++n_run;
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    ck_assert_int_ge(n_run, 1);
}
END_TEST

START_TEST(test_dispatch_api) {
    int32_t ok = -1;
    const char *before = qc_batch_dispatch_name();
    ck_assert(strcmp(before, "portable") == 0 || strcmp(before, "avx2") == 0 ||
              strcmp(before, "avx512") == 0);
    ck_assert_int_eq(qc_batch_set_dispatch("sse9"), QC_ERR_INVALID_ARGUMENT);
    ck_assert_str_eq(qc_batch_dispatch_name(), before);
    ck_assert_int_eq(qc_batch_set_dispatch(NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_batch_dispatch_supported("sse9", &ok), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_batch_dispatch_supported("portable", &ok), QC_OK);
    ck_assert_int_eq(ok, 1);
    ck_assert_int_eq(qc_batch_set_dispatch("auto"), QC_OK);
    ck_assert_int_eq(qc_batch_set_dispatch(before), QC_OK);
}
END_TEST

/* ---- accuracy: batch results against __float128 ------------------------------------------ */

static void rot128(tk_rng *g, r128 angle, double *q) {
    double u[3];
    r128 s = sinq(angle / 2), c = cosq(angle / 2);
    tk_unit_vector(g, u);
    q[0] = (double)c; q[1] = (double)(s * u[0]); q[2] = (double)(s * u[1]); q[3] = (double)(s * u[2]);
    if (tk_next(g) & 1) { q[0] = -q[0]; q[1] = -q[1]; q[2] = -q[2]; q[3] = -q[3]; }
}
static r128 regime(int r) {
    static const double small[11] = {1e-300, 1e-20, 1e-12, 1e-8, 1e-6, 1e-4, 1e-2, 0.5, 1, 2, 3};
    if (r < 11) return (r128)small[r];
    if (r == 11) return R128_PI - 1e-4Q;
    if (r == 12) return R128_PI - 1e-8Q;
    if (r == 13) return R128_PI - 1e-12Q;
    return R128_PI;
}
#define N_REG 15
#define M_ACC 400

/* The accuracy harness regimes of tests/rotation/test_accuracy.c, through the batch calls: 1.5 u normwise for
 * expmap, logmap, compose, to_matrix; 2 u for rotate (relative to |v|). */
START_TEST(test_accuracy_goals) {
    tk_rng g = {4242};
    int r, i, k;
    double worst[5] = {0, 0, 0, 0, 0};
    static double q[4 * M_ACC], p[4 * M_ACC], v[3 * M_ACC], w[3 * M_ACC], o[9 * M_ACC];
    for (r = 0; r < N_REG; ++r) {
        r128 th = regime(r);
        for (i = 0; i < M_ACC; ++i) {
            tk_unit_vector(&g, v + 3 * i);
            for (k = 0; k < 3; ++k) v[3 * i + k] = (double)(th * v[3 * i + k]);
            rot128(&g, th, q + 4 * i);
            rot128(&g, th, p + 4 * i);
            for (k = 0; k < 3; ++k) w[3 * i + k] = 4.0 * tk_normal(&g);
        }
        ck_assert_int_eq(qc_expmap_n(M_ACC, v, o, NULL, NULL), QC_OK);
        for (i = 0; i < M_ACC; ++i) {
            r128 vr[3], ref[4];
            r128_load(vr, v + 3 * i, 3);
            r128_expmap(vr, ref);
            worst[0] = fmax(worst[0], r128_err_rel(o + 4 * i, ref, 4));
        }
        ck_assert_int_eq(qc_logmap_n(M_ACC, q, o, NULL, NULL), QC_OK);
        for (i = 0; i < M_ACC; ++i) {
            r128 Q[4], ref[3];
            r128_load(Q, q + 4 * i, 4);
            r128_logmap(Q, ref);
            worst[1] = fmax(worst[1], r128_err_rel(o + 3 * i, ref, 3));
        }
        ck_assert_int_eq(qc_compose_n(M_ACC, q, p, o, NULL, NULL), QC_OK);
        for (i = 0; i < M_ACC; ++i) {
            r128 Q[4], P[4], ref[4];
            r128_load(Q, q + 4 * i, 4);
            r128_load(P, p + 4 * i, 4);
            r128_compose(Q, P, ref);
            worst[2] = fmax(worst[2], r128_err_rel(o + 4 * i, ref, 4));
        }
        ck_assert_int_eq(qc_to_matrix_n(M_ACC, q, o, NULL, NULL), QC_OK);
        for (i = 0; i < M_ACC; ++i) {
            r128 Q[4], ref[9];
            r128_load(Q, q + 4 * i, 4);
            r128_to_matrix(Q, ref);
            worst[3] = fmax(worst[3], r128_err_rel(o + 9 * i, ref, 9));
        }
        ck_assert_int_eq(qc_rotate_n(M_ACC, q, w, o, NULL, NULL), QC_OK);
        for (i = 0; i < M_ACC; ++i) {
            r128 Q[4], W[3], ref[3];
            r128_load(Q, q + 4 * i, 4);
            r128_load(W, w + 3 * i, 3);
            r128_rotate(Q, W, ref);
            worst[4] = fmax(worst[4], r128_err(o + 3 * i, ref, 3, r128_norm(W, 3)));
        }
    }
    printf("batch accuracy on the harness regimes (max u): expmap %.3f logmap %.3f compose %.3f "
           "to_matrix %.3f rotate %.3f [%s]\n", worst[0], worst[1], worst[2], worst[3], worst[4],
           qc_batch_dispatch_name());
    ck_assert_double_le(worst[0], 1.5);
    ck_assert_double_le(worst[1], 1.5);
    ck_assert_double_le(worst[2], 1.5);
    ck_assert_double_le(worst[3], 1.5);
    ck_assert_double_le(worst[4], 2.0);
}
END_TEST

/* Jacobians and circle operators against quad formulas (the table of docs/math.md). */
static void hat128(const r128 *v, r128 *H) {
    H[0] = 0; H[1] = -v[2]; H[2] = v[1];
    H[3] = v[2]; H[4] = 0; H[5] = -v[0];
    H[6] = -v[1]; H[7] = v[0]; H[8] = 0;
}
static void mul128(const r128 *A, const r128 *B, r128 *C) {
    int i, j, k;
    r128 T[9];
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            T[3 * i + j] = 0;
            for (k = 0; k < 3; ++k) T[3 * i + j] += A[3 * i + k] * B[3 * k + j];
        }
    memcpy(C, T, sizeof T);
}
/* J_r(v) = I - a [v]x + b [v]x^2, and J_r^-1(v) = I + [v]x/2 + c [v]x^2, by series for tiny t */
static void jr128(const r128 *v, int inverse, r128 *J) {
    r128 H[9], H2[9], t = r128_norm(v, 3), t2 = t * t, a, b, c;
    int i;
    hat128(v, H);
    mul128(H, H, H2);
    if (t < 1e-6Q) {
        a = 0.5Q - t2 / 24; b = 1.0Q / 6 - t2 / 120; c = 1.0Q / 12 + t2 / 720;
    } else {
        a = (1 - cosq(t)) / t2; b = (t - sinq(t)) / (t2 * t);
        c = 1 / t2 - (1 + cosq(t)) / (2 * t * sinq(t));
    }
    for (i = 0; i < 9; ++i)
        J[i] = (i % 4 == 0 ? 1 : 0) + (inverse ? 0.5Q * H[i] + c * H2[i] : -a * H[i] + b * H2[i]);
}
static void transpose128(r128 *A) {
    r128 t;
    t = A[1]; A[1] = A[3]; A[3] = t;
    t = A[2]; A[2] = A[6]; A[6] = t;
    t = A[5]; A[5] = A[7]; A[7] = t;
}

START_TEST(test_jacobians_and_circle_vs_quad) {
    enum { M = 300 };
    tk_rng g = {777};
    static double q[4 * M], p[4 * M], v[3 * M], J1[9 * M], J2[9 * M], o[4 * M];
    double worst[6] = {0, 0, 0, 0, 0, 0};
    int i, k;
    for (i = 0; i < M; ++i) {
        unit_quat(&g, q + 4 * i);
        /* p near q for boxminus: q (+) small, or anything */
        unit_quat(&g, p + 4 * i);
        gen(&g, K_VEC, v + 3 * i);
        if (fabs(v[3 * i]) > 1e3) for (k = 0; k < 3; ++k) v[3 * i + k] *= 1e-300; /* keep |v| sane */
    }
    ck_assert_int_eq(qc_jacobian_rotate_n(M, q, v, J1, J2, NULL, NULL), QC_OK);
    for (i = 0; i < M; ++i) {
        r128 Q[4], V[3], R[9], H[9], A[9];
        r128_load(Q, q + 4 * i, 4);
        r128_load(V, v + 3 * i, 3);
        r128_to_matrix(Q, R);
        hat128(V, H);
        mul128(R, H, A);
        for (k = 0; k < 9; ++k) A[k] = -A[k];
        /* subnormal products carry fewer digits in any implementation */
        if (r128_norm(V, 3) > 1e-290Q) worst[0] = fmax(worst[0], r128_err_rel(J1 + 9 * i, A, 9));
        worst[1] = fmax(worst[1], r128_err_rel(J2 + 9 * i, R, 9));
    }
    ck_assert_int_eq(qc_jacobian_boxplus_n(M, q, v, J1, J2, NULL, NULL), QC_OK);
    for (i = 0; i < M; ++i) {
        r128 V[3], E[4], R[9], Jr[9];
        r128_load(V, v + 3 * i, 3);
        r128_expmap(V, E);
        r128_to_matrix(E, R);
        transpose128(R);
        jr128(V, 0, Jr);
        worst[2] = fmax(worst[2], fmax(r128_err_rel(J1 + 9 * i, R, 9), r128_err_rel(J2 + 9 * i, Jr, 9)));
    }
    ck_assert_int_eq(qc_jacobian_boxminus_n(M, q, p, J1, J2, NULL, NULL), QC_OK);
    ck_assert_int_eq(qc_boxminus_n(M, q, p, o, NULL, NULL), QC_OK);
    for (i = 0; i < M; ++i) {
        r128 Q[4], P[4], Pc[4], B[4], D[3], Jq[9], Jp[9], Dm[3];
        r128_load(Q, q + 4 * i, 4);
        r128_load(P, p + 4 * i, 4);
        r128_conjugate(P, Pc);
        r128_compose(Pc, Q, B);
        r128_logmap(B, D);
        if (r128_norm(D, 3) > R128_PI - 1e-6Q) continue; /* the branch cut: sign ambiguous */
        worst[3] = fmax(worst[3], r128_err_rel(o + 3 * i, D, 3));
        jr128(D, 1, Jq);
        for (k = 0; k < 3; ++k) Dm[k] = -D[k];
        jr128(Dm, 1, Jp); /* J_l^-1(d) = J_r^-1(-d) */
        for (k = 0; k < 9; ++k) Jp[k] = -Jp[k];
        worst[4] = fmax(worst[4], fmax(r128_err_rel(J1 + 9 * i, Jq, 9), r128_err_rel(J2 + 9 * i, Jp, 9)));
    }
    ck_assert_int_eq(qc_jacobian_compose_n(M, q, p, J1, J2, NULL, NULL), QC_OK);
    for (i = 0; i < M; ++i) {
        r128 P[4], R[9];
        r128_load(P, p + 4 * i, 4);
        r128_to_matrix(P, R);
        transpose128(R);
        worst[5] = fmax(worst[5], r128_err_rel(J1 + 9 * i, R, 9));
        for (k = 0; k < 9; ++k) ck_assert(J2[9 * i + k] == (k % 4 == 0 ? 1.0 : 0.0));
    }
    printf("batch Jacobians vs quad (max u, normwise): rotate Jq %.2f Jv %.2f, boxplus %.2f, "
           "boxminus d %.2f J %.2f, compose %.2f\n", worst[0], worst[1], worst[2], worst[3],
           worst[4], worst[5]);
    /* a few roundings of O(1) terms each (products of R with [v x], the series) */
    for (k = 0; k < 6; ++k) ck_assert_double_le(worst[k], 8.0);
}
END_TEST

/* --env-only: the path chosen from QUATCALC_DISPATCH at the first batch call */
static int env_only(void) {
    const char *env = getenv("QUATCALC_DISPATCH");
    int32_t ok = 0;
    if (env == NULL || qc_batch_dispatch_supported(env, &ok) != QC_OK) {
        printf("QUATCALC_DISPATCH unset or unknown\n");
        return 1;
    }
    if (!ok) {
        printf("QUATCALC_DISPATCH=%s: skipped, the CPU lacks it (active: %s)\n", env,
               qc_batch_dispatch_name());
        return strcmp(qc_batch_dispatch_name(), env) != 0 ? 0 : 1;
    }
    if (strcmp(qc_batch_dispatch_name(), env) != 0) {
        printf("QUATCALC_DISPATCH=%s but active path %s\n", env, qc_batch_dispatch_name());
        return 1;
    }
    printf("QUATCALC_DISPATCH=%s: active path %s\n", env, qc_batch_dispatch_name());
    return 0;
}

int main(int argc, char **argv) {
    Suite *s;
    TCase *tc;
    if (argc > 1 && strcmp(argv[1], "--env-only") == 0) return env_only();
    s = suite_create("batch");
    tc = tcase_create("batch");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_all_paths_equal_single);
    tcase_add_test(tc, test_single_calls_equal_on_every_path);
    tcase_add_test(tc, test_null_and_empty);
    tcase_add_test(tc, test_broadcast_bad_fails_all);
    tcase_add_test(tc, test_slerp_scalar_eta);
    tcase_add_test(tc, test_circle_hard_pairs);
    tcase_add_test(tc, test_dispatch_api);
    tcase_add_test(tc, test_accuracy_goals);
    tcase_add_test(tc, test_jacobians_and_circle_vs_quad);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 1);
}

/* SPDX-License-Identifier: MIT */
/* Bad-input sweep: every function of include/quatcalc.h (from the table generated at build time
 * by qctools.api_table) called with every bad-input class, asserting the documented
 * status, untouched outputs and a message naming the function (header: error model):
 *   NULL in each pointer position -> QC_ERR_NULL_POINTER (optional outputs: accepted alone,
 *   all of them NULL -> QC_ERR_INVALID_ARGUMENT); NaN, +inf, -inf in each double position ->
 *   QC_ERR_NOT_FINITE; zero / non-unit quaternions where a rotation is needed -> QC_ERR_NOT_UNIT
 *   (and accepted within qc_unit_tolerance()); non-orthonormal and reflected matrices ->
 *   QC_ERR_NOT_ROTATION; integer arguments outside their set -> QC_ERR_INVALID_ARGUMENT;
 *   n = 0, and n = SIZE_MAX with NULL arrays; huge finite inputs (success => finite outputs);
 *   every output aliasing every same-shape input (same result as without aliasing).
 * Batch functions with first_bad / n_bad follow their element-wise rules: a bad element i keeps
 * its outputs, the others are computed, *first_bad = i, *n_bad = 1. CTest runs it once more on
 * each dispatch path (QUATCALC_DISPATCH). */
#include <check.h>
#include <stdio.h>

#include "qa_args.h"

static int g_failures, g_cases;
static char g_first[4096];

static void failf(const qa_func *f, const char *what, qc_status got, qc_status want) {
    char line[512];
    ++g_failures;
    snprintf(line, sizeof line, "  %s: %s: status %d, expected %d (%s)\n", f->name, what, (int)got,
             (int)want, qc_last_error_message());
    if (g_failures <= 40) fputs(line, stdout);
    if (strlen(g_first) + strlen(line) < sizeof g_first) strcat(g_first, line);
}

typedef struct {
    qa_call c;
    double *valid[QA_MAXP]; /* valid inputs, restored before each case */
    double *base[QA_MAXP];  /* outputs of the valid call */
    double dv[QA_MAXP];
    int32_t iv[QA_MAXP];
    size_t zv[QA_MAXP];
} fixture;

static void restore(fixture *x) {
    int i;
    for (i = 0; i < x->c.f->np; ++i) {
        const qa_param *p = &x->c.f->p[i];
        if ((p->role == QA_IN || p->role == QA_TIMES) && x->c.len[i])
            memcpy(x->c.buf[i], x->valid[i], sizeof(double) * x->c.len[i]);
        if (p->role == QA_SCALAR) x->c.dv[i] = x->dv[i];
        if (p->role == QA_INT_IN) x->c.iv[i] = x->iv[i];
        if (p->role == QA_COUNT) x->c.zv[i] = x->c.n;
        if (p->role == QA_U64_IN) x->c.zv[i] = x->zv[i];
    }
    qa_fill_canary(&x->c);
    qa_point(&x->c);
}

static size_t report(const qa_call *c, int k) {
    int i;
    for (i = 0; i < c->f->np; ++i)
        if (c->f->p[i].role == QA_SIZE_OUT && c->f->p[i].k == k) return c->zv[i];
    return QA_SIZE_CANARY;
}

/* A failing call: the expected status (want = 1: any documented failure), untouched outputs
 * (all of them, or only element `elem` of an element-wise batch call), the message. */
static void expect_fail(fixture *x, const char *what, qc_status want, size_t elem) {
    qa_call *c = &x->c;
    qc_status s = qa_invoke(c);
    int ew = qa_is_elementwise(c->f);
    ++g_cases;
    if (want == 1 ? (s == QC_OK || !qa_documents(c->f, s)) : s != want) {
        failf(c->f, what, s, want == 1 ? -99 : want);
        qa_release(c);
        return;
    }
    if (!qa_untouched(c, ew ? elem : (size_t)-1)) failf(c->f, "outputs written on failure", s, want);
    if (!strstr(qc_last_error_message(), c->f->name)) failf(c->f, "message does not name the function", s, want);
    if (ew && elem != (size_t)-1) {
        if (report(c, 1) != elem || report(c, 2) != 1) failf(c->f, "first_bad / n_bad", s, want);
        if (qa_outputs_ok(c, 1) >= 0) failf(c->f, "valid elements not finite", s, want);
    }
}

static void expect_ok(fixture *x, const char *what) {
    qa_call *c = &x->c;
    qc_status s = qa_invoke(c);
    ++g_cases;
    if (s != QC_OK) failf(c->f, what, s, QC_OK);
    else if (qa_outputs_ok(c, qa_is_batch(c->f)) >= 0) failf(c->f, "success with non-finite or non-unit output", s, QC_OK);
    qa_release(c);
}

/* any documented status; success only with finite outputs, failure only with untouched ones */
static void expect_documented(fixture *x, const char *what) {
    qa_call *c = &x->c;
    qc_status s = qa_invoke(c);
    ++g_cases;
    if (!qa_documents(c->f, s)) failf(c->f, what, s, -99);
    else if (s == QC_OK && qa_outputs_ok(c, 1) >= 0) failf(c->f, "success with non-finite output", s, QC_OK);
    else if (s != QC_OK && !qa_is_elementwise(c->f) && !qa_untouched(c, (size_t)-1))
        failf(c->f, "outputs written on failure", s, s);
    qa_release(c);
}

static int setup_fixture(fixture *x, const qa_func *f, tk_rng *r) {
    int i;
    memset(x, 0, sizeof *x);
    if (!qa_setup(&x->c, f, 8, r)) {
        failf(f, "could not create the trajectory handle it needs", QC_ERR_INTERNAL, QC_OK);
        qa_free(&x->c);
        return 0;
    }
    for (i = 0; i < f->np; ++i) {
        size_t bytes = sizeof(double) * (x->c.len[i] ? x->c.len[i] : 1);
        x->valid[i] = (double *)malloc(bytes);
        x->base[i] = (double *)malloc(bytes);
        if (x->c.buf[i]) memcpy(x->valid[i], x->c.buf[i], bytes);
        x->dv[i] = x->c.dv[i];
        x->iv[i] = x->c.iv[i];
        x->zv[i] = x->c.zv[i];
    }
    return 1;
}

static void free_fixture(fixture *x) {
    int i;
    for (i = 0; x->c.f && i < x->c.f->np; ++i) { free(x->valid[i]); free(x->base[i]); }
    qa_free(&x->c);
}

static void sweep(const qa_func *f, tk_rng *r) {
    fixture X, *x = &X;
    qa_call *c = &x->c;
    char what[160];
    int i, j, nopt = 0, nreq = 0, ew = qa_is_elementwise(f);
    qc_status s;
    static const double bad[3] = {NAN, INFINITY, -INFINITY};
    static const char *badname[3] = {"NaN", "+inf", "-inf"};

    if (!setup_fixture(x, f, r)) return;
    /* 1. valid inputs succeed with finite outputs */
    s = qa_invoke(c);
    ++g_cases;
    if (s != QC_OK) {
        failf(f, "valid inputs refused (are its header tags right? docs/header_tags.md)", s, QC_OK);
        qa_release(c);
        free_fixture(x);
        return;
    }
    if (qa_outputs_ok(c, 0) >= 0) failf(f, "valid call gave a non-finite or non-unit output", s, QC_OK);
    for (i = 0; i < f->np; ++i)
        if (f->p[i].role == QA_OUT) memcpy(x->base[i], c->buf[i], sizeof(double) * c->len[i]);
    qa_release(c);

    /* 2. NULL in each pointer position */
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        if (qa_is_output(p) && p->role != QA_SIZE_OUT) { if (p->optional) ++nopt; else ++nreq; }
    }
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        if (!qa_is_pointer(p) || p->optional) continue;
        restore(x);
        c->a[i] = NULL;
        snprintf(what, sizeof what, "%s = NULL", p->name);
        expect_fail(x, what, QC_ERR_NULL_POINTER, (size_t)-1);
        if (ew && (report(c, 1) != 0 || report(c, 2) != c->n)) failf(f, "first_bad / n_bad after NULL", s, 0);
    }
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        if (!(p->optional && qa_is_output(p))) continue;
        if (p->role != QA_SIZE_OUT && nopt + nreq < 2) continue; /* the only output: below */
        restore(x);
        c->a[i] = NULL;
        snprintf(what, sizeof what, "optional %s = NULL", p->name);
        expect_ok(x, what);
    }
    if (nopt >= 1 && nreq == 0) {
        restore(x);
        for (i = 0; i < f->np; ++i)
            if (qa_is_output(&f->p[i]) && f->p[i].role != QA_SIZE_OUT && f->p[i].optional) c->a[i] = NULL;
        expect_fail(x, "every optional output NULL", QC_ERR_INVALID_ARGUMENT, (size_t)-1);
    }

    /* 3. NaN / inf in each double position (of per-element arrays: NaN in each of the 8
     * elements, i.e. in every lane of a SIMD block, infinities in element 1) */
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        size_t lo = 0, hi = 1, e = (size_t)-1, pos;
        if (p->role == QA_IN || p->role == QA_TIMES) {
            hi = (size_t)p->k;
            if (p->per_n) { lo = 0; hi = c->n * (size_t)p->k; }
        } else if (p->role != QA_SCALAR) {
            continue;
        }
        for (pos = lo; pos < hi; ++pos)
            for (j = 0; j < 3; ++j) {
                if (p->per_n) {
                    e = pos / (size_t)p->k;
                    if (j > 0 && e != 1) continue;
                }
                restore(x);
                if (p->role == QA_SCALAR) c->dv[i] = bad[j]; else c->buf[i][pos] = bad[j];
                snprintf(what, sizeof what, "%s[%zu] = %s", p->name, pos, badname[j]);
                expect_fail(x, what, QC_ERR_NOT_FINITE, e);
                if (ew && e == (size_t)-1 && (report(c, 1) != 0 || report(c, 2) != c->n))
                    failf(f, "first_bad / n_bad after a bad broadcast operand", s, 0);
            }
    }

    /* 4. zero and non-unit quaternions; 5. matrices that are not rotations */
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        size_t off = p->per_n ? (size_t)p->k : 0, e = p->per_n ? 1 : (size_t)-1, m;
        double *q;
        if (p->role != QA_IN || p->has_range) continue;
        if (p->k == 4) {
            static const double scale[3] = {0.0, 1.5, 1.0 + 0.5e-5};
            static const char *sname[3] = {"zero quaternion", "norm 1.5", "norm 1 + 0.5e-5"};
            for (j = 0; j < 3; ++j) {
                restore(x);
                q = c->buf[i] + off;
                for (m = 0; m < 4; ++m) q[m] *= scale[j];
                snprintf(what, sizeof what, "%s = %s", p->name, sname[j]);
                if (j == 2 && p->unit) expect_ok(x, what);
                else if (p->unit) expect_fail(x, what, QC_ERR_NOT_UNIT, e);
                else expect_documented(x, what);
            }
        }
        if (p->k == 9 && p->rot) {
            restore(x);
            for (m = 0; m < 9; ++m) c->buf[i][off + m] *= 1.1;
            snprintf(what, sizeof what, "%s = 1.1 R", p->name);
            expect_fail(x, what, QC_ERR_NOT_ROTATION, e);
            restore(x);
            for (m = 0; m < 9; ++m) c->buf[i][off + m] = -c->buf[i][off + m];
            snprintf(what, sizeof what, "%s = -R (reflection)", p->name);
            expect_fail(x, what, QC_ERR_NOT_ROTATION, e);
        }
    }

    /* 6. integers outside their set */
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        int32_t v[2], mx = -2147483647;
        if (p->role != QA_INT_IN || !f->returns_status) continue;
        for (j = 0; j < p->nints; ++j) if (p->ints[j] > mx) mx = p->ints[j];
        v[0] = mx + 1;
        v[1] = -1;
        for (j = 0; j < 2; ++j) {
            int k, listed = 0;
            for (k = 0; k < p->nints; ++k) listed |= p->ints[k] == v[j];
            if (listed) continue;
            restore(x);
            c->iv[i] = v[j];
            snprintf(what, sizeof what, "%s = %d (not in its set)", p->name, (int)v[j]);
            expect_fail(x, what, QC_ERR_INVALID_ARGUMENT, (size_t)-1);
        }
    }

    /* 7. n = 0; n = 0 with NULL arrays; n = SIZE_MAX with NULL arrays */
    for (i = 0; i < f->np; ++i) {
        if (f->p[i].role != QA_COUNT) continue;
        restore(x);
        c->zv[i] = 0;
        if (ew && ((f->errors >> (unsigned)(-QC_ERR_TOO_FEW_SAMPLES)) & 1u)) {
            /* an array function (a mean, an estimate) needs elements: n = 0 is refused */
            expect_fail(x, "n = 0", QC_ERR_TOO_FEW_SAMPLES, (size_t)-1);
        } else if (ew) {
            expect_ok(x, "n = 0");
            if (!qa_untouched(c, (size_t)-1)) failf(f, "n = 0 wrote an output", 0, 0);
            restore(x);
            c->zv[i] = 0;
            for (j = 0; j < f->np; ++j) if (f->p[j].per_n) c->a[j] = NULL;
            expect_ok(x, "n = 0, arrays NULL");
        } else {
            expect_documented(x, "n = 0");
        }
        restore(x);
        c->zv[i] = SIZE_MAX;
        for (j = 0; j < f->np; ++j) if (f->p[j].per_n) c->a[j] = NULL;
        expect_fail(x, "n = SIZE_MAX, arrays NULL", 1, (size_t)-1);
        if (f->huge_n_checked) { /* documented: refused before the (small) arrays are read */
            restore(x);
            c->zv[i] = SIZE_MAX / 2;
            expect_fail(x, "n = SIZE_MAX / 2, arrays of 8 elements", 1, (size_t)-1);
        }
    }

    /* 8. huge finite values in every double position of one parameter */
    for (i = 0; i < f->np; ++i) {
        const qa_param *p = &f->p[i];
        size_t m;
        if (p->role != QA_IN && p->role != QA_SCALAR) continue;
        restore(x);
        if (p->role == QA_SCALAR) c->dv[i] = 1e300;
        else for (m = 0; m < c->len[i]; ++m) c->buf[i][m] = (m % 2 ? -1e300 : 1e300);
        snprintf(what, sizeof what, "%s = +-1e300", p->name);
        expect_documented(x, what);
    }

    /* 9. each output aliasing each input of the same shape gives the same result */
    for (i = 0; i < f->np; ++i) {
        int o;
        if ((f->p[i].role != QA_IN && f->p[i].role != QA_TIMES) || !c->len[i]) continue;
        for (o = 0; o < f->np; ++o) {
            int k, same = 1;
            if (f->p[o].role != QA_OUT || c->len[o] != c->len[i] || f->p[o].per_n != f->p[i].per_n) continue;
            restore(x);
            memcpy(c->buf[o], c->buf[i], sizeof(double) * c->len[i]);
            c->a[i] = c->buf[o];
            s = qa_invoke(c);
            ++g_cases;
            for (k = 0; k < f->np; ++k)
                if (f->p[k].role == QA_OUT && c->a[k] &&
                    memcmp(c->buf[k], x->base[k], sizeof(double) * c->len[k]) != 0) same = 0;
            snprintf(what, sizeof what, "%s aliasing %s", f->p[o].name, f->p[i].name);
            if (s != QC_OK || !same) failf(f, what, s, QC_OK);
            qa_release(c);
        }
    }
    free_fixture(x);
}

START_TEST(test_classification) {
    int i, n = 0;
    for (i = 0; qa_unclassified[i]; ++i, ++n) printf("  unclassified: %s\n", qa_unclassified[i]);
    fflush(stdout);
    ck_assert_msg(n == 0, "%d functions of quatcalc.h have parameters without a role: tag them "
                  "(docs/header_tags.md)", n);
}
END_TEST

START_TEST(test_sweep_all) {
    size_t k;
    int nf = 0, absent = 0;
    tk_rng r = {20261213u};
    g_failures = g_cases = 0;
    g_first[0] = '\0';
    for (k = 0; k < qa_nfuncs; ++k) {
        if (!qa_funcs[k].returns_status) continue;
        if (!qa_present(&qa_funcs[k])) { ++absent; continue; } /* reported by abi_exported_names */
        sweep(&qa_funcs[k], &r);
        ++nf;
    }
    printf("sweep: %d functions, %d bad-input cases, %d failures (%d declared functions not in the "
           "library, skipped)\n", nf, g_cases, g_failures, absent);
    fflush(stdout);
    ck_assert_msg(g_failures == 0, "%d sweep failures:\n%s", g_failures, g_first);
}
END_TEST

int main(void) {
    Suite *s = suite_create("sweep");
    TCase *tc = tcase_create("sweep");
    SRunner *sr;
    int nf;
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_sweep_all);
    tcase_add_test(tc, test_classification);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}

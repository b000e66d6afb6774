/* SPDX-License-Identifier: MIT */
/* Concurrency: QC_THREADS threads (default 4) call every function of the header (from the
 * generated API table) over and over on the SAME read-only inputs and the SAME trajectory
 * handles, each into its own outputs, and compare every result bitwise with the one computed
 * before the threads started. Each thread also makes a call fail with a value only it uses and
 * checks that qc_last_error_message() shows its own message (per-thread), starting from "" in
 * a new thread. Run under ThreadSanitizer by scripts/ci-tsan.sh; any data race is a failure. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

#include "qa_args.h"

#define ITERS 200

typedef struct {
    qa_call c;                 /* shared inputs and handle; reference outputs */
} shared_fn;

static shared_fn *g_fn;
static size_t g_nfn;
static int g_threads = 4;

typedef struct {
    int id;
    long calls, mismatches, message_errors;
} worker;

static void *run(void *arg) {
    worker *w = (worker *)arg;
    size_t k;
    int it, i;
    qa_call *mine = (qa_call *)calloc(g_nfn, sizeof(qa_call));
    char want[32];
    if (qc_last_error_message()[0] != '\0') ++w->message_errors; /* fresh thread: "" */
    for (k = 0; k < g_nfn; ++k) { /* private outputs, shared inputs */
        const qa_call *ref = &g_fn[k].c;
        mine[k] = *ref;
        for (i = 0; i < ref->f->np; ++i)
            if (ref->f->p[i].role == QA_OUT)
                mine[k].buf[i] = (double *)malloc(sizeof(double) * (ref->len[i] ? ref->len[i] : 1));
        qa_point(&mine[k]);
    }
    snprintf(want, sizeof want, "%d", 1000 + w->id);
    for (it = 0; it < ITERS; ++it) {
        for (k = 0; k < g_nfn; ++k) {
            qa_call *c = &mine[k];
            const qa_call *ref = &g_fn[k].c;
            qc_status s;
            qa_fill_canary(c);
            qa_point(c);
            s = qa_invoke(c);
            ++w->calls;
            if (s != QC_OK) { ++w->mismatches; continue; }
            for (i = 0; i < c->f->np; ++i) {
                const qa_param *p = &c->f->p[i];
                if (p->role == QA_OUT && memcmp(c->buf[i], ref->buf[i], sizeof(double) * c->len[i]) != 0) ++w->mismatches;
                if ((p->role == QA_INT_OUT && c->iv[i] != ref->iv[i]) || (p->role == QA_SIZE_OUT && c->zv[i] != ref->zv[i]))
                    ++w->mismatches;
            }
            qa_release(c);
        }
        {   /* a failure only this thread makes: its message must be this thread's */
            const double q[4] = {NAN, 1000.0 + w->id, 0.0, 0.0};
            double out[4];
            if (qc_normalize(q, out) != QC_ERR_NOT_FINITE || !strstr(qc_last_error_message(), want)) ++w->message_errors;
        }
    }
    for (k = 0; k < g_nfn; ++k)
        for (i = 0; i < mine[k].f->np; ++i)
            if (mine[k].f->p[i].role == QA_OUT) free(mine[k].buf[i]);
    free(mine);
    return NULL;
}

int main(void) {
    size_t k;
    int t, failed = 0;
    long calls = 0, mism = 0, msg = 0;
    tk_rng r = {99};
    pthread_t th[64];
    worker w[64];
    const char *env = getenv("QC_THREADS");
    if (env) g_threads = atoi(env);
    if (g_threads < 2) g_threads = 2;
    if (g_threads > 64) g_threads = 64;
    g_fn = (shared_fn *)calloc(qa_nfuncs, sizeof(shared_fn));
    for (k = 0; k < qa_nfuncs; ++k) { /* reference results, single-threaded */
        qa_call *c = &g_fn[g_nfn].c;
        if (!qa_present(&qa_funcs[k])) continue;
        if (!qa_setup(c, &qa_funcs[k], 8, &r) || qa_invoke(c) != QC_OK) {
            if (qa_funcs[k].returns_status) {
                printf("  %s: valid call failed before the threads started: %s\n", qa_funcs[k].name, qc_last_error_message());
                failed = 1;
            }
            qa_free(c);
            continue;
        }
        qa_release(c);
        ++g_nfn;
    }
    for (t = 0; t < g_threads; ++t) {
        memset(&w[t], 0, sizeof w[t]);
        w[t].id = t;
        pthread_create(&th[t], NULL, run, &w[t]);
    }
    for (t = 0; t < g_threads; ++t) {
        pthread_join(th[t], NULL);
        calls += w[t].calls;
        mism += w[t].mismatches;
        msg += w[t].message_errors;
    }
    for (k = 0; k < g_nfn; ++k) qa_free(&g_fn[k].c);
    free(g_fn);
    printf("concurrency: %d threads, %zu functions, %ld calls, %ld results differing from the "
           "single-threaded ones, %ld per-thread message errors\n", g_threads, g_nfn, calls, mism, msg);
    return failed || mism || msg || g_nfn == 0 ? 1 : 0;
}

/* SPDX-License-Identifier: MIT */
/* Fault injection: every function that documents QC_ERR_NOMEM (from the generated API table) is
 * called with valid inputs while the k-th heap allocation fails, for k = 0, 1, ... until a call
 * completes without reaching k. Each injected failure must give QC_ERR_NOMEM, leave every
 * output untouched (no half-built handle) and leak nothing: the allocations made during the
 * call are all freed when it returns.
 * The allocator hook is this executable's malloc family (it interposes the one of libc for the
 * whole process, the library's operator new included) forwarding to glibc's __libc_* functions.
 * Not built under AddressSanitizer/ThreadSanitizer, whose own allocator must stay in place. */
#include <check.h>
#include <errno.h>
#include <stdio.h>

#include "qa_args.h"

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void *__libc_memalign(size_t, size_t);
extern void __libc_free(void *);

static long g_fail_at = -1;  /* index of the allocation to fail, -1: none */
static long g_count;         /* allocations seen while tracking */
static int g_tracking, g_injected;
#define LIVE_SLOTS 65536
static void *g_live[LIVE_SLOTS]; /* open-addressing set of blocks allocated while tracking */
static long g_nlive;

static size_t slot_of(void *p) { return (size_t)(((uintptr_t)p >> 4) * 0x9e3779b97f4a7c15ull) & (LIVE_SLOTS - 1); }
static void live_add(void *p) {
    size_t i = slot_of(p);
    while (g_live[i] && g_live[i] != (void *)1) i = (i + 1) & (LIVE_SLOTS - 1);
    g_live[i] = p;
    ++g_nlive;
}
static void live_remove(void *p) {
    size_t i = slot_of(p), n;
    for (n = 0; n < LIVE_SLOTS && g_live[i]; ++n, i = (i + 1) & (LIVE_SLOTS - 1))
        if (g_live[i] == p) { g_live[i] = (void *)1; --g_nlive; return; } /* tombstone */
}
static int should_fail(void) {
    if (!g_tracking) return 0;
    if (g_count++ == g_fail_at) { g_injected = 1; return 1; }
    return 0;
}
void *malloc(size_t n) {
    void *p;
    if (should_fail()) { errno = ENOMEM; return NULL; }
    p = __libc_malloc(n);
    if (p && g_tracking) live_add(p);
    return p;
}
void *calloc(size_t a, size_t b) {
    void *p;
    if (should_fail()) { errno = ENOMEM; return NULL; }
    p = __libc_calloc(a, b);
    if (p && g_tracking) live_add(p);
    return p;
}
void *realloc(void *q, size_t n) {
    void *p;
    if (should_fail()) { errno = ENOMEM; return NULL; }
    p = __libc_realloc(q, n);
    if (g_tracking && p) { if (q) live_remove(q); live_add(p); }
    return p;
}
void *aligned_alloc(size_t al, size_t n) {
    void *p;
    if (should_fail()) { errno = ENOMEM; return NULL; }
    p = __libc_memalign(al, n);
    if (p && g_tracking) live_add(p);
    return p;
}
void *memalign(size_t al, size_t n) { return aligned_alloc(al, n); }
int posix_memalign(void **out, size_t al, size_t n) {
    void *p = aligned_alloc(al, n);
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}
void free(void *p) {
    if (p && g_tracking) live_remove(p);
    __libc_free(p);
}

static void track(long fail_at) {
    memset(g_live, 0, sizeof g_live);
    g_nlive = 0;
    g_count = 0;
    g_injected = 0;
    g_fail_at = fail_at;
    g_tracking = 1;
}

START_TEST(test_nomem_everywhere) {
    size_t k;
    int nfunc = 0, ncases = 0, nfail = 0;
    tk_rng r = {7};
    for (k = 0; k < qa_nfuncs; ++k) {
        const qa_func *f = &qa_funcs[k];
        long at;
        if (!f->returns_status || !((f->errors >> 13) & 1u) || !qa_present(f)) continue; /* documents QC_ERR_NOMEM */
        ++nfunc;
        for (at = 0; at < 10000; ++at) {
            qa_call c;
            qc_status s;
            int injected, untouched;
            long leaked;
            if (!qa_setup(&c, f, 8, &r)) { printf("  %s: no trajectory handle\n", f->name); ++nfail; break; }
            track(at);
            s = qa_invoke(&c);
            qa_release(&c); /* a handle made despite everything is destroyed before counting */
            g_tracking = 0;
            injected = g_injected;
            leaked = g_nlive;
            untouched = qa_untouched(&c, (size_t)-1);
            ++ncases;
            if (injected && (s != QC_ERR_NOMEM || !untouched || leaked)) {
                printf("  %s: allocation %ld failed: status %d, outputs %s, %ld blocks leaked\n",
                       f->name, at, (int)s, untouched ? "untouched" : "WRITTEN", leaked);
                ++nfail;
            }
            if (!injected && (s != QC_OK || leaked)) {
                printf("  %s: no failure injected: status %d, %ld blocks leaked\n", f->name, (int)s, leaked);
                ++nfail;
            }
            qa_free(&c);
            if (!injected) break;
        }
    }
    printf("fault injection: %d allocating functions, %d calls with the k-th allocation failing, %d failures\n",
           nfunc, ncases, nfail);
    fflush(stdout);
    ck_assert_int_eq(nfail, 0);
    ck_assert_int_gt(nfunc, 0);
}
END_TEST

int main(void) {
    Suite *s = suite_create("fault");
    TCase *tc = tcase_create("nomem");
    SRunner *sr;
    int nf;
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_nomem_everywhere);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_set_fork_status(sr, CK_NOFORK); /* the hook counts this process's allocations */
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}

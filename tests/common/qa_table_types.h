/* SPDX-License-Identifier: MIT */
/* Types of the generated API table (qctools.api_table): one entry per function of
 * include/quatcalc.h with the role of each parameter, read from the header's tags
 * (docs/header_tags.md). Used by the bad-input sweep, the fuzz harnesses, fault injection and
 * the concurrency test, so that they cover new functions automatically. */
#ifndef QC_QA_TABLE_TYPES_H
#define QC_QA_TABLE_TYPES_H

#include <stddef.h>
#include <stdint.h>

#include "quatcalc.h"

typedef enum {
    QA_IN,       /* const double[k] (per element when per_n)             */
    QA_OUT,      /* double[k] output (per element when per_n)            */
    QA_SCALAR,   /* double by value                                      */
    QA_COUNT,    /* size_t n: element count of a batch function          */
    QA_SIZE_OUT, /* size_t *first_bad / *n_bad (optional)                */
    QA_INT_IN,   /* integer by value from a fixed set of valid values     */
    QA_INT_OUT,  /* int32_t * output                                     */
    QA_TRAJ_IN,  /* const qc_trajectory * (a valid handle)                */
    QA_TRAJ_OUT, /* qc_trajectory ** (a new handle on success)            */
    QA_TIMES,    /* n strictly increasing sample times                   */
    QA_U64_IN    /* uint64_t by value (seeds, counters; every value valid) */
} qa_role;

#define QA_MAXP 16
#define QA_MAXINTS 24
/* Valid times of a \qc{traj_time} parameter: inside the range [0.1, 0.6] of the trajectory
 * qa_setup (qa_args.h) builds for every handle parameter (8 keyframes 0.1 apart, a B-spline). */
#define QA_TRAJ_TIME_LO 0.2
#define QA_TRAJ_TIME_HI 0.5

typedef struct {
    const char *name;
    int role, k, per_n, optional, unit, rot, nints; /* QA_SIZE_OUT: k = 1 first_bad, 2 n_bad */
    /* unit, rot: a rotation (for inputs: required, for outputs: returned) */
    int32_t ints[QA_MAXINTS];
    int has_range;
    double range[2];
} qa_param;

typedef struct {
    const char *name;
    const char *counterpart; /* single-element function of a batch one, or "" */
    const char *section;
    int returns_status, np;
    unsigned errors; /* bit (-code) set for every QC_ERR_* the declaration documents */
    qc_status (*call)(void *const *a);
    void (*addr)(void); /* NULL: declared in the header but not in the library */
    int huge_n_checked; /* the doc promises a huge n fails before the arrays are read */
    qa_param p[QA_MAXP];
} qa_func;

/* the trajectory constructor / destructor when the header has them, else NULL */
typedef struct {
    qc_status (*create)(const double *t, const double *q, size_t n, int32_t kind, void **out);
    void (*destroy)(void *traj);
} qa_traj_api;

extern const qa_traj_api qa_traj;
extern const qa_func qa_funcs[];
extern const size_t qa_nfuncs;
extern const char *const qa_unclassified[]; /* "name: reason", NULL-terminated */
extern const char *const qa_skipped[];      /* not called by the table, with the reason */

#endif

/* SPDX-License-Identifier: MIT */
/* The runner every Check suite ends its main() with. */
#ifndef QC_TESTS_CHECK_MAIN_H
#define QC_TESTS_CHECK_MAIN_H

#include <check.h>
#include <stdlib.h>

/* Runs suite s (Check's default fork mode, or in-process when nofork), frees the runner and
 * returns the process exit status: EXIT_SUCCESS when every test passed. */
static int tk_run_suite(Suite *s, int nofork) {
    SRunner *sr = srunner_create(s);
    int failed;
    if (nofork) srunner_set_fork_status(sr, CK_NOFORK);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

#endif

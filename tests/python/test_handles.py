# SPDX-License-Identifier: MIT
"""Handles shared between threads: Trajectory.close() while other threads evaluate must not
free the C object under them. Every call either completes with the right result or, once the
handle is closed, is refused with a TypeError saying so; the C object is freed when the last
call in flight returns. The stress runs in a child process so that a use-after-free (a
segfault, or an AddressSanitizer report when the library is sanitized) fails the test with
the child's output instead of killing the test runner."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import quatcalc as qc

STRESS = textwrap.dedent(r"""
    import sys, threading
    import numpy as np
    import quatcalc as qc

    rounds, evaluators = int(sys.argv[1]), int(sys.argv[2])
    # keyframe arrays of several MB: freed with munmap, so any access after the free faults
    n = 200000
    t = np.linspace(0.0, 1.0, n)
    W = np.array([0.3, -0.2, 0.5])
    Q = qc.expmap(t[:, None] * W)
    ts = np.linspace(0.0, 1.0, 50000)
    wrong = []
    for r in range(rounds):
        tr = qc.trajectory_create(t, Q, qc.QC_TRAJ_SLERP)
        ref_many = tr.eval_many(ts)[0]
        ref_one = tr.eval(0.37)[0]
        start = threading.Barrier(evaluators + 1)

        def evaluate(k):
            start.wait()
            for j in range(1000):
                try:
                    if (j + k) % 2:
                        got, want = tr.eval_many(ts)[0], ref_many
                    else:
                        got, want = tr.eval(0.37)[0], ref_one
                except TypeError as e:
                    if "closed" not in str(e):
                        wrong.append(repr(e))
                    return
                except Exception as e:            # anything else is a failure
                    wrong.append(repr(e))
                    return
                if not np.array_equal(got, want):
                    wrong.append("round %d: wrong result" % r)
                    return

        threads = [threading.Thread(target=evaluate, args=(k,)) for k in range(evaluators)]
        for th in threads:
            th.start()
        start.wait()
        for _ in range(r % 4):                    # close at varying moments
            tr.eval(0.5)
        tr.close()
        for th in threads:
            th.join()
        assert tr.closed
    print("wrong:", len(wrong), wrong[:3])
    sys.exit(1 if wrong else 0)
""")


def test_close_while_evaluating():
    env = dict(os.environ)
    p = subprocess.run([sys.executable, "-c", STRESS, "12", "6"], env=env, capture_output=True,
                       text=True, timeout=100)
    assert p.returncode == 0, (p.returncode, p.stdout[-2000:], p.stderr[-4000:])


def test_calls_after_close_are_refused():
    t = np.linspace(0.0, 1.0, 8)
    Q = qc.expmap(t[:, None] * np.array([0.0, 0.0, 1.0]))
    tr = qc.trajectory_create(t, Q, qc.QC_TRAJ_SLERP)
    tr.close()
    for call in (lambda: tr.eval(0.5), lambda: tr.eval_many(t), lambda: tr.range(),
                 lambda: tr.sample_count(), lambda: tr.info()):
        with pytest.raises(TypeError, match="closed"):
            call()
    tr.close()                               # idempotent
    qc.trajectory_destroy(tr)                # the same as close(), also idempotent
    assert tr.closed and "closed" in repr(tr)


def test_close_defers_the_free_to_the_last_call():
    # white-box: a call in flight holds the handle; close() then only marks it closed, and the
    # C object goes when the call returns (a finalizer that would free it twice is gone)
    t = np.linspace(0.0, 1.0, 8)
    Q = qc.expmap(t[:, None] * np.array([0.0, 0.0, 1.0]))
    tr = qc.trajectory_create(t, Q, qc.QC_TRAJ_SLERP)
    ptr = tr._enter("test")
    tr.close()
    assert tr.closed and tr._finalizer.alive        # not freed: a call is in flight
    with pytest.raises(TypeError, match="closed"):
        tr.eval(0.5)
    q = np.zeros(4)                                 # the C object is still usable
    assert qc.lib.qc_trajectory_eval(ptr, 0.5, q.ctypes.data, None, None) == qc.QC_OK
    assert np.allclose(q, [np.cos(0.25), 0, 0, np.sin(0.25)], atol=1e-15)
    tr._exit()
    assert not tr._finalizer.alive                  # freed by the last call's exit

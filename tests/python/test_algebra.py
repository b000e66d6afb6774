# SPDX-License-Identifier: MIT
"""Quaternion algebra and rotations through the Python binding: values derived by hand or from
identities of the notes (eq. 3-17), errors, out= and in-place use."""
import math

import numpy as np
import pytest

import quatcalc as qc
from conftest import unit

S = math.sqrt(0.5)
I, J, K, ONE = [0., 1, 0, 0], [0., 0, 1, 0], [0., 0, 0, 1], [1., 0, 0, 0]


def test_version():
    assert qc.version_number() == qc.QC_VERSION_NUMBER
    assert qc.version_string() == "%d.%d.%d" % (qc.QC_VERSION_MAJOR, qc.QC_VERSION_MINOR,
                                                qc.QC_VERSION_PATCH)
    assert qc.unit_tolerance() == 1e-5 and qc.rotation_matrix_tolerance() == 1e-5


def test_hamilton_units():
    # i j = k, j k = i, k i = j, i^2 = -1 (eq. 3)
    assert np.array_equal(qc.compose(np.array(I), np.array(J)), K)
    assert np.array_equal(qc.compose(J, K), I)
    assert np.array_equal(qc.compose(K, I), J)
    assert np.array_equal(qc.compose(I, I), [-1, 0, 0, 0])


def test_inverse_conjugate_norm_dot():
    q = np.array([1., 1, 0, 0])
    assert np.allclose(qc.inverse(q), [0.5, -0.5, 0, 0], atol=0, rtol=1e-15)
    assert np.array_equal(qc.conjugate(q), [1, -1, 0, 0])
    assert qc.norm(np.array([1., 2, 2, 4])) == 5.0
    assert np.allclose(qc.normalize(np.array([1., 2, 2, 4])), [0.2, 0.4, 0.4, 0.8], rtol=1e-15)
    assert qc.dot(np.array([1., 2, 3, 4]), np.array([4., 3, 2, 1])) == 20.0


def test_log_exp_pow():
    # log [0, pi/2 u] ... exp of a pure [0, pi/2, 0, 0] is [cos pi/2, sin pi/2, 0, 0] = i
    assert np.allclose(qc.exp(np.array([0., math.pi / 2, 0, 0])), I, atol=1e-16)
    # log of e*[1,0,0,0] is [1, 0, 0, 0]; log of i is [0, pi/2, 0, 0] (eq. 5)
    assert np.allclose(qc.log(np.array([math.e, 0, 0, 0])), [1, 0, 0, 0], rtol=1e-15)
    assert np.allclose(qc.log(np.array(I)), [0, math.pi / 2, 0, 0], rtol=1e-15)
    # documented branch for a negative real quaternion: x axis
    assert np.allclose(qc.log(np.array([-1., 0, 0, 0])), [0, math.pi, 0, 0], rtol=1e-15)
    # pow: i^2 = -1; (q^(1/2))^2 = q
    assert np.allclose(qc.pow(np.array(I), 2.0), [-1, 0, 0, 0], atol=1e-15)
    q = np.array([0.3, -1.2, 0.5, 2.0])
    r = qc.pow(q, 0.5)
    assert np.allclose(qc.compose(r, r), q, rtol=1e-14)


def test_rotations_by_hand():
    qz = qc.from_axis_angle(np.array([0., 0, 2]), math.pi / 2)   # axis need not be unit
    assert np.allclose(qz, [S, 0, 0, S], rtol=1e-15)
    assert np.allclose(qc.expmap(np.array([0, 0, math.pi / 2])), qz, rtol=1e-15)
    assert np.allclose(qc.logmap(qz), [0, 0, math.pi / 2], rtol=1e-15)
    axis, angle = qc.to_axis_angle(qz)
    assert np.allclose(axis, [0, 0, 1]) and abs(angle - math.pi / 2) < 1e-15
    R = qc.to_matrix(qz)
    assert R.shape == (3, 3)
    assert np.allclose(R, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    assert np.allclose(qc.from_matrix(R), qz, rtol=1e-15)
    assert np.allclose(qc.rotate(qz, np.array([1., 0, 0])), [0, 1, 0], atol=1e-15)
    assert np.allclose(qc.rotate_inverse(qz, np.array([0., 1, 0])), [1, 0, 0], atol=1e-15)
    assert abs(qc.angular_distance(np.array(ONE), qz) - math.pi / 2) < 1e-15
    assert qc.rotation_equal(qz, -qz, 0.0) == 1
    assert qc.rotation_equal(qz, np.array(ONE), 0.1) == 0
    assert np.array_equal(qc.canonicalize(-qz), qz)


def test_homomorphism_and_lists(rng):
    # R(q p) = R(q) R(p) (eq. 17); lists and tuples are accepted like arrays
    q, p = unit(rng), unit(rng)
    assert np.allclose(qc.to_matrix(qc.compose(q, p)), qc.to_matrix(q) @ qc.to_matrix(p),
                       atol=1e-15)
    assert np.allclose(qc.compose(list(q), tuple(p)), qc.compose(q, p), rtol=0, atol=0)


def test_out_and_in_place(rng):
    q, p = unit(rng), unit(rng)
    ref = qc.compose(q, p)
    out = np.empty(4)
    r = qc.compose(q, p, out=out)
    assert r is out and np.array_equal(out, ref)
    qc.compose(q, p, out=q)  # output may alias an input
    assert np.array_equal(q, ref)


def test_errors_and_untouched_output():
    out = np.full(3, 7.0)
    with pytest.raises(qc.NotUnitError) as e:
        qc.logmap(np.array([0.5, 0, 0, 0]), out=out)
    assert e.value.status == qc.QC_ERR_NOT_UNIT and "qc_logmap" in e.value.message
    assert e.value.function == "qc_logmap" and e.value.index is None
    assert np.array_equal(out, [7, 7, 7])
    with pytest.raises(qc.ZeroQuaternionError):
        qc.inverse(np.zeros(4))
    with pytest.raises(qc.NotFiniteError):
        qc.compose(np.array([np.nan, 0, 0, 0]), np.array(ONE))
    with pytest.raises(qc.ZeroAxisError):
        qc.from_axis_angle(np.zeros(3), 1.0)
    with pytest.raises(qc.NotRotationError):
        qc.from_matrix(np.diag([1., 1, -1]))
    with pytest.raises(qc.QuatcalcOverflowError):
        qc.exp(np.array([1000., 0, 0, 0]))
    with pytest.raises(qc.InvalidArgumentError):
        qc.rotation_equal(np.array(ONE), np.array(ONE), -1.0)
    # every error is also a ValueError and a QuatcalcError
    with pytest.raises(ValueError):
        qc.normalize(np.zeros(4))
    with pytest.raises(ValueError):  # wrong shape: refused before the call
        qc.compose(np.zeros(3), np.zeros(4))
    assert qc.status_string(qc.QC_ERR_NOT_UNIT).startswith("QC_ERR_NOT_UNIT")
    assert "qc_logmap" in qc.last_error_message() or qc.last_error_message() != ""


def test_threads(rng):
    # single-element calls keep no shared state; batch calls release the GIL: results are
    # the same from several threads at once
    import threading
    qs, ps = [unit(rng) for _ in range(64)], [unit(rng) for _ in range(64)]
    ref = [qc.compose(q, p) for q, p in zip(qs, ps)]
    Q, P = np.array(qs * 200), np.array(ps * 200)
    bref = qc.compose(Q, P)
    bad = []

    def work():
        for _ in range(50):
            for q, p, r in zip(qs, ps, ref):
                if not np.array_equal(qc.compose(q, p), r):
                    bad.append(1)
            if not np.array_equal(qc.compose(Q, P), bref):
                bad.append(2)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not bad


def test_library_lookup_and_version_check():
    import os
    import subprocess
    import sys
    from quatcalc import _runtime
    # a library of another major version, or an older minor, is refused at import
    with pytest.raises(ImportError, match="version"):
        _runtime.load({}, qc.QC_VERSION_MAJOR + 1, 0)
    with pytest.raises(ImportError, match="version"):
        _runtime.load({}, qc.QC_VERSION_MAJOR, qc.QC_VERSION_MINOR + 1)
    # QUATCALC_LIBRARY names the library; a wrong path is a clear ImportError
    env = dict(os.environ, QUATCALC_LIBRARY="/nonexistent/libquatcalc.so.1")
    r = subprocess.run([sys.executable, "-c", "import quatcalc"], env=env, capture_output=True,
                       text=True)
    assert r.returncode != 0 and "QUATCALC_LIBRARY" in r.stderr and "ImportError" in r.stderr

# SPDX-License-Identifier: MIT
"""quatcalc.Rotation, Slerp and RotationSpline against SciPy's (the oracle: results within
1e-12 where both are defined, same shapes, same single/stack flags, errors of the classes
SciPy raises), Hypothesis properties for the identities, finite differences for the
derivatives and Jacobians, and a SciPy program run with its import swapped."""
import os
import pickle
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from hypothesis.extra import numpy as hnp

import quatcalc as qc
from quatcalc import Rotation, RotationSpline, Slerp

sst = pytest.importorskip("scipy.spatial.transform")
SR, SSlerp, SSpline = sst.Rotation, sst.Slerp, sst.RotationSpline
TOL = 1e-12
N = 200


def same_quat(a, b, tol=TOL):
    """Same rotations up to each quaternion's sign (last axis 4)."""
    d = np.minimum(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))
    return np.max(d) <= tol


def pair(seed=0, n=N):
    """The same random rotations as a quatcalc and a SciPy object (same seed: same draws)."""
    return Rotation.random(n, random_state=seed), SR.random(n, random_state=seed)


# ----------------------------------------------------------------------------------------------
# SciPy as the oracle
# ----------------------------------------------------------------------------------------------

def close(a, b, tol=1e-15):
    return a.shape == b.shape and np.max(np.abs(a - b)) <= tol


def test_random_is_scipys_for_the_same_seed():
    # the same normal deviates, normalized (to the last bit or two: the two normalizations
    # round differently)
    for num in (None, 1, 7):
        a, b = Rotation.random(num, random_state=3), SR.random(num, random_state=3)
        assert a.single == b.single and close(a.as_quat(), b.as_quat())
    g1, g2 = np.random.default_rng(5), np.random.default_rng(5)
    assert close(Rotation.random(4, g1).as_quat(), SR.random(4, g2).as_quat())
    assert close(Rotation.random(4, seed=9).as_quat(), SR.random(4, random_state=9).as_quat())


def test_quat_orders_and_signs(rng):
    x = rng.normal(size=(N, 4))
    a, b = Rotation.from_quat(x), SR.from_quat(x)
    assert np.max(np.abs(a.as_quat() - b.as_quat())) <= TOL  # same sign as given
    w_first = a.as_quat(scalar_first=True)
    assert np.array_equal(w_first[:, 0], a.as_quat()[:, 3])
    c = Rotation.from_quat(w_first, scalar_first=True)
    assert close(c.as_quat(), a.as_quat())  # normalized again: to the last bit
    canon = a.as_quat(canonical=True)
    assert np.all(canon[:, 3] >= 0) and same_quat(canon, b.as_quat())
    s = Rotation.from_quat(x[0])
    assert s.single and s.as_quat().shape == (4,)
    assert np.max(np.abs(s.as_quat() - SR.from_quat(x[0]).as_quat())) <= TOL


def test_quat_reordering_inputs_and_failures(rng):
    # from_quat reorders and normalizes in one C pass: any layout or real dtype the caller
    # has, the same rotations as SciPy's; as_quat is an exact permutation of the components
    x = rng.normal(size=(N, 8))
    for q in (x[:, ::2], x[:, :4].astype(np.float32), x[:, :4].astype(np.float32)[::3],
              np.asfortranarray(x[:, :4]), x[:, :4].tolist(), x[::-1, 4:] * 1e200):
        a = Rotation.from_quat(q)
        q = np.asarray(q, dtype=float)
        b = SR.from_quat(q / np.max(np.abs(q)))  # SciPy's norm overflows at 1e200
        assert close(a.as_quat(), b.as_quat(), TOL)
        w = a.as_quat(scalar_first=True)
        assert np.array_equal(a.as_quat(), w[:, [1, 2, 3, 0]])
        assert np.array_equal(Rotation(w, normalize=False, scalar_first=True)
                              .as_quat(), a.as_quat())
    ints = Rotation.from_quat(np.array([[0, 0, 0, 2], [0, 3, 0, 0]]))
    assert np.array_equal(ints.as_quat(), [[0, 0, 0, 1], [0, 1, 0, 0]])
    kept = Rotation([0.0, 0.0, 0.6, 0.6], normalize=False)  # the norm kept
    assert np.array_equal(kept.as_quat(), [0.0, 0.0, 0.6, 0.6])
    assert kept.as_quat(scalar_first=True).tolist() == [0.6, 0.0, 0.0, 0.6]
    empty = Rotation.from_quat(np.empty((0, 4)))
    assert len(empty) == 0 and empty.as_quat().shape == (0, 4)
    # a failing element beyond the first block of the C loop: its index and the count
    y = rng.normal(size=(3000, 4))
    y[[1700, 2900]] = 0.0
    with pytest.raises(qc.ZeroQuaternionError) as e:
        Rotation.from_quat(y)
    assert e.value.index == 1700 and e.value.count == 2
    y[[1700, 2900]] = (0.0, np.inf, 0.0, 1.0)
    with pytest.raises(qc.NotFiniteError):
        Rotation.from_quat(y)


def test_conversions_match_scipy(rng):
    a, b = pair(1)
    assert np.max(np.abs(a.as_matrix() - b.as_matrix())) <= TOL
    assert np.max(np.abs(a.as_rotvec() - b.as_rotvec())) <= TOL
    assert np.max(np.abs(a.as_rotvec(degrees=True) - b.as_rotvec(degrees=True))) <= 1e-10
    m = b.as_matrix()
    assert same_quat(Rotation.from_matrix(m).as_quat(), SR.from_matrix(m).as_quat())
    v = rng.normal(size=(N, 3)) * 2  # angles beyond pi too
    assert np.max(np.abs(Rotation.from_rotvec(v).as_quat() - SR.from_rotvec(v).as_quat())) <= TOL
    d = rng.uniform(-400, 400, size=(N, 3))
    assert np.max(np.abs(Rotation.from_rotvec(d, degrees=True).as_quat()
                         - SR.from_rotvec(d, degrees=True).as_quat())) <= TOL
    for x, y in ((Rotation.from_matrix(m[0]), SR.from_matrix(m[0])),
                 (Rotation.from_rotvec(v[0]), SR.from_rotvec(v[0]))):
        assert x.single == y.single and x.as_matrix().shape == (3, 3)
        assert np.shape(x.magnitude()) == np.shape(y.magnitude()) == ()
    assert np.max(np.abs(a.magnitude() - b.magnitude())) <= TOL


def test_operations_match_scipy(rng):
    a, b = pair(2)
    a2, b2 = pair(3)
    assert np.max(np.abs((a * a2).as_quat() - (b * b2).as_quat())) <= TOL
    assert np.max(np.abs((a[0] * a2).as_quat() - (b[0] * b2).as_quat())) <= TOL
    assert np.max(np.abs((a * a2[:1]).as_quat() - (b * b2[:1]).as_quat())) <= TOL
    # the conjugate (w kept) where SciPy 1.10 negates w: the same rotations
    assert same_quat(a.inv().as_quat(), b.inv().as_quat())
    assert np.all(a.inv().as_quat()[:, 3] * a.as_quat()[:, 3] >= 0)
    v = rng.normal(size=(N, 3))
    for inverse in (False, True):
        for x, y, w in ((a, b, v), (a[0], b[0], v), (a, b, v[0]), (a[0], b[0], v[0]),
                        (a[:1], b[:1], v), (a, b, v[:1]), (a[:1], b[:1], v[0])):
            got, want = x.apply(w, inverse=inverse), y.apply(w, inverse=inverse)
            assert got.shape == want.shape
            assert np.max(np.abs(got - want)) <= TOL
    # rotations near a half turn and quaternions with w < 0 (the shortest branch of each)
    near_pi = SR.from_rotvec(rng.normal(size=(N, 3)) * 1e-7 + [np.pi, 0, 0])
    for x, y in ((a, b), (Rotation.from_quat(near_pi.as_quat()), near_pi),
                 (Rotation.from_quat(-b.as_quat()), SR.from_quat(-b.as_quat())),
                 (a[3], b[3])):
        for n in (0, 1, -1, 2, 0.5, -2.7, 1e-3, 3):
            want = SR.from_rotvec(n * y.as_rotvec())  # SciPy 1.11's definition of **
            assert np.max(np.abs((x ** n).as_rotvec() - want.as_rotvec())) <= TOL
            if n not in (1, -1):  # SciPy 1.11's sign (w = cos(n angle / 2)); 1, -1 keep ours
                assert np.max(np.abs((x ** n).as_quat() - want.as_quat())) <= TOL
    assert (a[0] ** 2).single and len(a ** 0) == N and a.pow(3).approx_equal(a * a * a).all()


def test_containers_match_scipy():
    a, b = pair(4, 10)
    for idx in (3, -1, slice(2, 7), slice(None, None, 3), [0, 5, 5], np.arange(10) % 2 == 0):
        x, y = a[idx], b[idx]
        assert x.single == y.single
        assert close(x.as_quat(), y.as_quat())
    a2, b2 = pair(5, 3)
    a[2:5] = a2
    b[2:5] = b2
    a[0] = a2[1]
    b[0] = b2[1]
    assert close(a.as_quat(), b.as_quat())
    c, d = Rotation.concatenate([a, a2[0], a2]), SR.concatenate([b, b2[0], b2])
    assert len(c) == len(d) == 14 and not c.single
    assert close(c.as_quat(), d.as_quat())
    assert len(Rotation.identity(4)) == 4 and Rotation.identity().single
    assert np.array_equal(Rotation.identity(3).as_quat(), SR.identity(3).as_quat())
    assert bool(a[0]) and bool(a)


def test_approx_equal(rng):
    a, _ = pair(6, 20)
    e = Rotation.from_rotvec(rng.normal(size=(20, 3)) * 1e-3 / np.sqrt(3))
    b = a * e
    mag = e.magnitude()
    assert np.array_equal(a.approx_equal(b, atol=np.median(mag)), mag < np.median(mag))
    assert a.approx_equal(a).all() and not a.approx_equal(b).any()
    assert a[0].approx_equal(a[0]) is True
    assert a.approx_equal(b, atol=1.0, degrees=True).all()
    with pytest.warns(UserWarning):
        a.approx_equal(b, degrees=True)


def test_angles_blockwise_match_scipy(rng):
    # magnitude and approx_equal keep only each row's norm of Log q / q (-) p, computed
    # block by block in C: several blocks, a length-1 side paired with a stack, and the
    # angle against SciPy's magnitude of other * self^-1
    n = 1300
    a, b = pair(11, n)
    c, d = pair(12, n)
    assert np.max(np.abs(a.magnitude() - b.magnitude())) <= TOL
    for x, y, sx, sy in ((a, c, b, d), (a[:1], c, b[:1], d), (a, c[5:6], b, d[5:6]),
                         (a[7], c[7], b[7], d[7])):
        want = (sy * sx.inv()).magnitude()
        atols = (0.5, 1.5, 2.5)
        assert np.min(np.abs(np.subtract.outer(want, atols))) > 1e-9  # no angle at an atol
        for atol in atols:
            got = x.approx_equal(y, atol=atol)
            assert np.array_equal(got, want < atol) and np.shape(got) == np.shape(want)
    # a failing row (not unit) named by its index beyond the first block, and the count
    ext = qc._runtime.ext
    if ext is not None:
        q = a.as_quat(scalar_first=True)
        q[[900, 1200]] *= 2.0
        from quatcalc import rotation as rot
        with pytest.raises(qc.NotUnitError) as e:
            ext.row_norms(rot._LOGMAP, (q,))
        assert e.value.index == 900 and e.value.count == 2


ERRORS = [  # (callable of a Rotation class, what SciPy raises for it)
    lambda R: R.from_quat(np.zeros(4)),
    lambda R: R.from_quat(np.ones(3)),
    lambda R: R.from_quat(np.ones((2, 2, 4))),
    lambda R: R.from_matrix(np.eye(4)),
    lambda R: R.from_rotvec(np.ones(4)),
    lambda R: R.from_rotvec(np.ones((2, 4))),
    lambda R: len(R.from_quat([0, 0, 0, 1])),
    lambda R: R.from_quat([0, 0, 0, 1])[0],
    lambda R: R.random(3, random_state=0) * R.random(2, random_state=0),
    lambda R: R.random(3, random_state=0).apply(np.ones((2, 3))),
    lambda R: R.random(3, random_state=0).apply(np.ones(4)),
    lambda R: R.random(3, random_state=0).apply(np.ones((3, 3, 3))),
    lambda R: R.concatenate([R.identity(), 1]),
    lambda R: R.random(3).__setitem__(0, 1),
]


@pytest.mark.parametrize("case", range(len(ERRORS)))
def test_errors_are_scipys_classes(case):
    with pytest.raises(Exception) as want:
        ERRORS[case](SR)
    with pytest.raises(want.type):
        ERRORS[case](Rotation)


@pytest.mark.parametrize("bad", [None, "abc", [1j, 0, 0, 0], np.array([object()] * 4)])
def test_non_real_input_is_type_error(bad):
    with pytest.raises(TypeError, match="quat"):
        Rotation.from_quat(bad)
    with pytest.raises(TypeError, match="vectors"):
        Rotation.identity().apply(bad)


def test_library_errors_are_value_errors():
    with pytest.raises(ValueError):  # NotFiniteError: SciPy would return NaN rotations
        Rotation.from_quat([np.nan, 0, 0, 1])
    with pytest.raises(qc.NotRotationError):  # SciPy approximates any matrix
        Rotation.from_matrix(2 * np.eye(3))
    with pytest.raises(NotImplementedError):
        pow(Rotation.identity(), 2, 3)


def test_outputs_are_fresh_and_objects_immutable():
    a, _ = pair(7, 5)
    q = a.as_quat()
    q[:] = 0
    assert np.all(np.linalg.norm(a.as_quat(), axis=1) > 0.5)
    b = a[1:3]
    a[1] = Rotation.identity()
    assert not np.array_equal(b.as_quat(), a[1:3].as_quat())  # the view kept its values
    # the object's array is never handed out: no output shares its memory
    for out in (a.as_quat(), a.as_quat(scalar_first=True), a[2].as_quat(scalar_first=True),
                a.as_matrix(), a.as_rotvec(), a.inv().as_quat(scalar_first=True)):
        assert not np.shares_memory(out, a._q)
    c = Rotation.from_quat(a.as_quat(scalar_first=True), scalar_first=True)
    before = c.as_quat()
    q = c.as_quat(scalar_first=True)
    q[:] = 0
    assert np.array_equal(c.as_quat(), before)


def test_pickle_and_repr():
    a, _ = pair(8, 6)
    for x in (a, a[0], Rotation.identity(0)):
        y = pickle.loads(pickle.dumps(x))
        assert y.single == x.single and np.array_equal(y.as_quat(), x.as_quat())
    assert "6 rotations" in repr(a) and "1 rotation," in repr(a[0])
    s = Slerp([0, 1, 2, 3, 4, 5], a, out_of_range="clamp")
    s2 = pickle.loads(pickle.dumps(s))
    assert np.array_equal(s2([0.5, 7]).as_quat(), s([0.5, 7]).as_quat())
    assert "6 keyframes" in repr(s)


# ----------------------------------------------------------------------------------------------
# Slerp and RotationSpline
# ----------------------------------------------------------------------------------------------

def keyframes(rng, n=12, step=0.8):
    t = np.cumsum(rng.uniform(0.2, 1.5, n))
    v = np.cumsum(rng.normal(size=(n, 3)) * step, axis=0)
    return t, v


def test_slerp_matches_scipy(rng):
    t, v = keyframes(rng)
    a, b = Rotation.from_rotvec(v), SR.from_rotvec(v)
    tt = np.concatenate([t, rng.uniform(t[0], t[-1], 300)])
    got, want = Slerp(t, a)(tt), SSlerp(t, b)(tt)
    assert same_quat(got.as_quat(), want.as_quat())
    x, y = Slerp(t, a)(t[3] + 0.1), SSlerp(t, b)(t[3] + 0.1)
    assert x.single and y.single and same_quat(x.as_quat(), y.as_quat())
    for bad in (t[0] - 1e-9, t[-1] + 1):
        with pytest.raises(ValueError):
            SSlerp(t, b)(bad)
        with pytest.raises(ValueError):
            Slerp(t, a)(bad)
    with pytest.raises(ValueError):
        Slerp(t, a)(np.ones((2, 2)))


def test_slerp_extrapolates_and_clamps(rng):
    t, v = keyframes(rng, 4)
    a = Rotation.from_rotvec(v)
    end = SR.from_quat(a[-1].as_quat())
    step = SR.from_quat((a[-2].inv() * a[-1]).as_quat()).as_rotvec()
    h = 0.7
    want = end * SR.from_rotvec(step * h / (t[-1] - t[-2]))  # constant angular velocity
    got = Slerp(t, a, out_of_range="extrapolate")(t[-1] + h)
    assert same_quat(got.as_quat(), want.as_quat())
    got = Slerp(t, a, out_of_range="clamp")([t[0] - 3, t[-1] + 3])
    assert same_quat(got.as_quat(), a[[0, -1]].as_quat())


@pytest.mark.parametrize("make", [lambda t, r: Slerp(t, r), lambda t, r: RotationSpline(t, r)])
def test_constructor_errors_are_scipys_classes(make):
    r = Rotation.random(4, random_state=0)
    s = SR.random(4, random_state=0)
    smake = SSlerp if make(np.arange(4.0), r).__class__ is Slerp else SSpline
    for t, rr, ss in ((np.arange(4.0), r[0], s[0]), (np.arange(4.0), r[:1], s[:1]),
                      (np.arange(3.0), r, s), (np.array([0, 1, 1, 2.0]), r, s),
                      (np.ones((2, 2)), r, s)):
        with pytest.raises(Exception) as want:
            smake(t, ss)
        with pytest.raises(want.type):
            make(t, rr)


def test_spline_through_keyframes_and_derivatives(rng):
    t, v = keyframes(rng, 10, 0.5)
    a = Rotation.from_rotvec(v)
    sp = RotationSpline(t, a)
    assert same_quat(sp(t).as_quat(), SSpline(t, SR.from_rotvec(v))(t).as_quat(), 1e-13)
    tt = rng.uniform(t[0] + 1e-3, t[-1] - 1e-3, 50)
    h = 1e-5
    r = [SR.from_quat(sp(tt + k * h).as_quat()) for k in (-1, 0, 1)]
    # body-frame rate, SciPy's frame for order=1: r(t)^-1 r(t + h) = Exp(omega h)
    omega_fd = (r[0].inv() * r[2]).as_rotvec() / (2 * h)
    omega = sp(tt, 1)
    assert np.max(np.abs(omega - omega_fd)) <= 1e-7 * max(1, np.max(np.abs(omega)))
    alpha_fd = (sp(tt + h, 1) - sp(tt - h, 1)) / (2 * h)
    assert np.max(np.abs(sp(tt, 2) - alpha_fd)) <= 1e-6 * max(1, np.max(np.abs(alpha_fd)))
    assert sp(tt[0], 1).shape == (3,) and sp(tt[0]).single
    with pytest.raises(ValueError):
        sp(tt, 3)


# ----------------------------------------------------------------------------------------------
# Euler angles, MRP, means, alignment
# ----------------------------------------------------------------------------------------------

SEQS = [s for s in ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz",
                    "zyz")]
SEQS += [s.upper() for s in SEQS]


@pytest.mark.parametrize("seq", SEQS)
def test_euler_matches_scipy(seq, rng):
    ang = rng.uniform(-np.pi, np.pi, size=(N, 3))
    assert same_quat(Rotation.from_euler(seq, ang).as_quat(), SR.from_euler(seq, ang).as_quat())
    deg = np.rad2deg(ang)
    assert same_quat(Rotation.from_euler(seq, deg, degrees=True).as_quat(),
                     SR.from_euler(seq, deg, degrees=True).as_quat())
    a, b = pair(13)
    got, want = a.as_euler(seq), b.as_euler(seq)
    # away from gimbal lock (random rotations: the middle angle is far from it) the angles
    # are unique, so SciPy's to its rounding (condition number 1 / cos or 1 / sin of it)
    assert np.max(np.abs(got - want)) <= 1e-10
    assert np.max(np.abs(a.as_euler(seq, degrees=True) - b.as_euler(seq, degrees=True))) <= 1e-8
    assert a[0].as_euler(seq).shape == (3,)


@pytest.mark.parametrize("seq,angles", [("x", 0.3), ("x", [0.1, 0.2]), ("Z", [[0.1], [0.2]]),
                                        ("xy", [0.1, 0.2]), ("ZX", [[0.1, 0.2], [0.3, 0.4]]),
                                        ("yz", [[0.1, 0.2]]), ("XYZ", [0.1, 0.2, 0.3])])
def test_euler_shapes_of_fewer_axes(seq, angles):
    a, b = Rotation.from_euler(seq, angles), SR.from_euler(seq, angles)
    assert a.single == b.single and same_quat(a.as_quat(), b.as_quat())


@pytest.mark.parametrize("call", [
    lambda R: R.from_euler("xyzx", [1, 2, 3, 4]), lambda R: R.from_euler("xYz", [1, 2, 3]),
    lambda R: R.from_euler("xxz", [1, 2, 3]), lambda R: R.from_euler("xyz", [1, 2]),
    lambda R: R.from_euler("x", [[1, 2]]), lambda R: R.from_euler("xy", np.ones((2, 2, 2))),
    lambda R: R.identity().as_euler("xy"), lambda R: R.identity().as_euler("xyy"),
    lambda R: R.from_mrp(np.ones(4)), lambda R: R.random(3).mean([1, 2]),
    lambda R: R.random(3).mean([1, -2, 1]), lambda R: R.random(3).mean(np.ones((3, 1))),
    lambda R: R.align_vectors(np.ones((3, 3)), np.ones((2, 3))),
    lambda R: R.align_vectors(np.ones((3, 2)), np.ones((3, 2))),
    lambda R: R.align_vectors(np.eye(3), np.eye(3), [1, 1]),
    lambda R: R.align_vectors(np.eye(3), np.eye(3), [1, -1, 1])])
def test_repr_errors_are_scipys_classes(call):
    with pytest.raises(Exception) as want:
        call(SR)
    with pytest.raises(want.type):
        call(Rotation)


def test_gimbal_lock_warns_and_reproduces():
    for seq, mid in (("xyz", np.pi / 2), ("ZXZ", 0.0), ("zyz", np.pi)):
        r = Rotation.from_euler(seq, [0.3, mid, 0.2])
        with pytest.warns(UserWarning):
            SR.from_euler(seq, [0.3, mid, 0.2]).as_euler(seq)
        with pytest.warns(UserWarning):
            ang = r.as_euler(seq)
        # only the outer angles' sum or difference is fixed: the rotation is what must agree
        assert same_quat(SR.from_euler(seq, ang).as_quat(), r.as_quat(), 1e-12)


def test_mrp_matches_scipy(rng):
    a, b = pair(14)
    assert np.max(np.abs(a.as_mrp() - b.as_mrp())) <= TOL
    m = rng.normal(size=(N, 3)) * 2
    assert same_quat(Rotation.from_mrp(m).as_quat(), SR.from_mrp(m).as_quat())
    assert Rotation.from_mrp(m[0]).single and a[0].as_mrp().shape == (3,)


def test_mean_matches_scipy(rng):
    a, b = pair(15, 30)
    small = Rotation.from_rotvec(rng.normal(size=(30, 3)) * 0.3)
    for x, y in ((a, b), (small, SR.from_quat(small.as_quat()))):
        w = rng.uniform(0, 2, 30)
        assert same_quat(x.mean().as_quat(), y.mean().as_quat(), 1e-11)
        m = x.mean(w)
        assert m.single and same_quat(m.as_quat(), y.mean(w).as_quat(), 1e-11)
    assert same_quat(a[3].mean().as_quat(), a[3].as_quat())


def test_align_vectors_matches_scipy(rng):
    truth = SR.random(random_state=16)
    b = rng.normal(size=(20, 3))
    a = truth.apply(b) + rng.normal(size=(20, 3)) * 1e-2
    w = rng.uniform(0.5, 2, 20)
    for weights in (None, w):
        r, rssd = Rotation.align_vectors(a, b, weights)
        s, srssd = SR.align_vectors(a, b, weights)
        assert r.single and same_quat(r.as_quat(), s.as_quat(), 1e-12)
        assert abs(rssd - srssd) <= 1e-12 * max(1.0, srssd)
        r, rssd, sens = Rotation.align_vectors(a, b, weights, return_sensitivity=True)
        _, _, ssens = SR.align_vectors(a, b, weights, return_sensitivity=True)
        assert np.max(np.abs(sens - ssens)) <= 1e-12 * np.max(np.abs(ssens))
    with pytest.warns(UserWarning):  # a single pair: the shortest arc
        r, _ = Rotation.align_vectors([[1.0, 0, 0]], [[0, 1.0, 0]])
    assert np.max(np.abs(r.apply([0, 1.0, 0]) - [1.0, 0, 0])) <= TOL
    with pytest.raises(qc.DomainError):  # its covariance is infinite
        Rotation.align_vectors([[1.0, 0, 0]], [[0, 1.0, 0]], return_sensitivity=True)


# ----------------------------------------------------------------------------------------------
# Beyond SciPy: boxplus / boxminus, Jacobians, angular velocity
# ----------------------------------------------------------------------------------------------

def test_boxplus_boxminus_against_scipy(rng):
    a, b = pair(9)
    d = rng.normal(size=(N, 3))
    assert same_quat(a.boxplus(d).as_quat(), (b * SR.from_rotvec(d)).as_quat())
    a2, b2 = pair(10)
    assert np.max(np.abs(a.boxminus(a2) - (b2.inv() * b).as_rotvec())) <= TOL
    assert a[0].boxminus(a2[0]).shape == (3,) and a.boxplus(d[0]).as_quat().shape == (N, 4)


def numeric_jacobian(f, x, plus, h=1e-6):
    """Central differences of f at x along the 3 right-perturbation directions."""
    cols = []
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        cols.append((f(plus(x, e)) - f(plus(x, -e))) / (2 * h))
    return np.stack(cols, axis=-1)


def rot_plus(r, e):
    return SR.from_quat(r.as_quat()) * SR.from_rotvec(e)


def test_jacobians_against_finite_differences(rng):
    a, b = Rotation.random(random_state=11), Rotation.random(random_state=12)
    sa, sb = SR.from_quat(a.as_quat()), SR.from_quat(b.as_quat())
    d, v = rng.normal(size=3) * 0.7, rng.normal(size=3)
    tol = 1e-8
    # value of each function as a rotation vector relative to its value at the base point
    base = sa * SR.from_rotvec(d)

    def rel(x, y):
        return (y.inv() * x).as_rotvec()

    Jq, Jd = a.jacobian_boxplus(d)
    assert np.max(np.abs(Jq - numeric_jacobian(lambda x: rel(x * SR.from_rotvec(d), base), sa,
                                               rot_plus))) <= tol
    assert np.max(np.abs(Jd - numeric_jacobian(lambda e: rel(sa * SR.from_rotvec(e), base), d,
                                               lambda x, e: x + e))) <= tol
    J1, J2 = a.jacobian_compose(b)
    ab = sa * sb
    assert np.max(np.abs(J1 - numeric_jacobian(lambda x: rel(x * sb, ab), sa, rot_plus))) <= tol
    assert np.max(np.abs(J2 - numeric_jacobian(lambda x: rel(sa * x, ab), sb, rot_plus))) <= tol
    Jq, Jp = a.jacobian_boxminus(b)
    assert np.max(np.abs(Jq - numeric_jacobian(lambda x: (sb.inv() * x).as_rotvec(), sa,
                                               rot_plus))) <= tol
    assert np.max(np.abs(Jp - numeric_jacobian(lambda x: (x.inv() * sa).as_rotvec(), sb,
                                               rot_plus))) <= tol
    Jq, Jv = a.jacobian_apply(v)
    assert np.max(np.abs(Jq - numeric_jacobian(lambda x: x.apply(v), sa, rot_plus))) <= tol
    assert np.max(np.abs(Jv - sa.as_matrix())) <= TOL
    stack = Rotation.random(5, random_state=1)
    assert stack.jacobian_boxplus(np.zeros(3))[0].shape == (5, 3, 3)


def test_angular_velocity_of_a_uniform_rotation(rng):
    w = rng.normal(size=3)
    t = np.cumsum(rng.uniform(0.01, 0.05, 40))
    q0 = SR.random(random_state=2)
    series = [q0 * SR.from_rotvec(np.outer(t, w))][0]  # constant body rate w
    r = Rotation.from_quat(series.as_quat())
    for method in ("forward", "backward", "central", "fourth"):
        assert np.max(np.abs(r.angular_velocity(t, method) - w)) <= 1e-9
    world = q0.apply(w)
    assert np.max(np.abs(r.angular_velocity(t, frame="world") - world)) <= 1e-9
    with pytest.raises(ValueError):
        r.angular_velocity(t, method="coning")
    with pytest.raises(ValueError):
        r.angular_velocity(t[:-1])


# ----------------------------------------------------------------------------------------------
# Hypothesis: identities
# ----------------------------------------------------------------------------------------------

quats = hnp.arrays(np.float64, st.tuples(st.integers(1, 8), st.just(4)),
                   elements=st.floats(-1, 1, allow_nan=False)).filter(
    lambda x: np.all(np.linalg.norm(x, axis=1) > 1e-3))


@settings(max_examples=60, deadline=None, database=None)
@given(quats, quats)
def test_identities(x, y):
    a = Rotation.from_quat(x)
    b = Rotation.from_quat(y[: len(x)] if len(y) >= len(x) else y[:1])
    assert np.max((a * a.inv()).magnitude()) <= 1e-12
    m = (a * b).as_matrix()
    assert np.max(np.abs(m - a.as_matrix() @ b.as_matrix())) <= 1e-12
    assert same_quat(Rotation.from_matrix(a.as_matrix()).as_quat(), a.as_quat(), 1e-12)
    assert same_quat(Rotation.from_rotvec(a.as_rotvec()).as_quat(), a.as_quat(), 1e-12)
    assert np.all(a.magnitude() <= np.pi * (1 + 2e-16))  # pi within rounding
    assert np.max(np.abs(a.boxplus(b.boxminus(a)).as_matrix() - (
        b.as_matrix() if len(b) == len(a) else np.broadcast_to(b.as_matrix(), m.shape)))) <= 1e-9
    assert (a ** 2).approx_equal(a * a, atol=1e-10).all()
    assert (a ** -1).approx_equal(a.inv()).all()
    c = pickle.loads(pickle.dumps(a))
    assert np.array_equal(c.as_quat(), a.as_quat())


def outcome(f, *args):
    """('ok', shape of the result's quaternions or the array, single) or ('error', class)."""
    try:
        r = f(*args)
    except Exception as e:  # noqa: BLE001 (compared with SciPy's below)
        return "error", type(e)
    if isinstance(r, np.ndarray):
        return "ok", r.shape, None
    return "ok", np.shape(r.as_quat()), r.single


@settings(max_examples=150, deadline=None, database=None, derandomize=True)
@given(hnp.arrays(np.float64, hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=5),
                  elements=st.floats(0.1, 1)), st.sampled_from(["quat", "rotvec", "matrix",
                                                               "apply1", "applyN"]))
def test_shapes_and_errors_follow_scipy(x, what):
    """Every input shape: SciPy and quatcalc both succeed, with the same result shape and
    single flag, or both raise, quatcalc an instance of SciPy's exception class (ValueError,
    TypeError)."""
    def run(R):
        if what == "quat":
            return outcome(R.from_quat, x)
        if what == "rotvec":
            return outcome(R.from_rotvec, x)
        if what == "matrix":  # rotation matrices of x's shape where it has one
            m = x
            if x.shape[-2:] == (3, 3):
                m = np.array(np.broadcast_to(np.eye(3), x.shape))  # SciPy needs it writeable
            return outcome(R.from_matrix, m)
        n = 1 if what == "apply1" else 3
        return outcome(R.identity(n if what == "applyN" else None).apply, x)
    want, got = run(SR), run(Rotation)
    if want[0] == "error":
        # SciPy's IndexError for a 0-d vector is an accident of its indexing: ValueError here
        wanted = want[1] if want[1] in (ValueError, TypeError) else (ValueError, TypeError)
        assert got[0] == "error" and issubclass(got[1], wanted), (want, got)
    else:
        assert got == want


# ----------------------------------------------------------------------------------------------
# A SciPy program with its import swapped
# ----------------------------------------------------------------------------------------------

PROGRAM = textwrap.dedent("""
    import numpy as np
    from scipy.spatial.transform import Rotation, Slerp
    rng = np.random.default_rng(4)
    r = Rotation.random(50, random_state=1)
    gyro = Rotation.from_rotvec(rng.normal(size=(50, 3)) * 0.01)
    att = r * gyro
    err = (att.inv() * r).magnitude()
    pts = att.apply(rng.normal(size=(50, 3)), inverse=True)
    key = Rotation.from_rotvec(np.cumsum(rng.normal(size=(5, 3)), axis=0), degrees=False)
    res = Slerp([0, 1, 2, 3, 4], key)(np.linspace(0, 4, 17))
    yaw = att[3:9].as_rotvec(degrees=True)
    m = att[0].as_matrix()
    back = Rotation.from_matrix(m)
    c = Rotation.concatenate([att[:2], back])
    half = Rotation.from_rotvec(0.5 * att.as_rotvec())
    out = [err, pts, res.as_matrix(), yaw, m, c.as_matrix(), (half * half).as_quat()]
    np.save(__import__('sys').argv[1], np.concatenate([np.ravel(x) for x in out]))
""")


def test_scipy_program_with_the_import_swapped(tmp_path):
    swapped = PROGRAM.replace("from scipy.spatial.transform import Rotation, Slerp",
                              "from quatcalc import Rotation, Slerp")
    assert swapped != PROGRAM
    results = []
    for i, text in enumerate((PROGRAM, swapped)):
        src, out = tmp_path / ("p%d.py" % i), tmp_path / ("r%d.npy" % i)
        src.write_text(text)
        subprocess.run([sys.executable, str(src), str(out)], check=True, env=os.environ.copy())
        results.append(np.load(out))
    assert results[0].shape == results[1].shape
    assert np.max(np.abs(results[0] - results[1])) <= 1e-12


def test_stub_lists_every_public_method():
    """rotation.pyi declares every public attribute of the three classes, with the same
    parameter names as the implementation (a method added without its stub fails here), and
    each has a numpydoc docstring."""
    import ast
    import inspect
    import quatcalc.rotation as mod
    tree = ast.parse(open(mod.__file__[:-3] + ".pyi", encoding="utf-8").read())
    stub = {c.name: {f.name: f for f in c.body if isinstance(f, ast.FunctionDef)}
            for c in tree.body if isinstance(c, ast.ClassDef)}
    for cls in (Rotation, Slerp, RotationSpline):
        public = [n for n in dir(cls) if not n.startswith("_") or n in (
            "__init__", "__call__", "__getitem__", "__setitem__", "__len__", "__mul__",
            "__pow__") and n in vars(cls)]
        for name in public:
            assert name in stub[cls.__name__], "%s.%s has no stub" % (cls.__name__, name)
            impl = getattr(cls, name)
            if isinstance(impl, property) or not callable(impl):
                continue
            # a numpydoc docstring: its sections, for what the method takes and gives
            doc = impl.__doc__ or ""
            sig = inspect.signature(impl)
            if [p for p in sig.parameters if p not in ("self", "cls")]:
                assert "\n        Parameters\n        ----------\n" in doc, name
            if name != "__init__":
                assert "\n        Returns\n        -------\n" in doc, name
            args = stub[cls.__name__][name].args
            declared = [a.arg for a in args.args + args.kwonlyargs]
            wanted = [p for p in inspect.signature(impl).parameters if p not in ("self", "cls")]
            assert [d for d in declared if d not in ("self", "cls")] == wanted, name


NO_EXT_PROGRAM = r"""
import sys
import numpy as np
import quatcalc as qc
from quatcalc import Rotation, Slerp, RotationSpline
if qc._runtime.ext is not None:
    sys.exit(3)  # an installed package with its extension: nothing to compare
a = Rotation.random(5, random_state=1)
b = Rotation.random(1, random_state=2)
s = b[0]
t = np.linspace(0, 1, 5)
out = {
    "mul": (a * b).as_quat(), "mul1": (s * a).as_quat(), "apply": a.apply([1, 2, 3]),
    "applyinv": s.apply(np.ones((5, 3)), inverse=True), "inv": a.inv().as_quat(),
    "matrix": Rotation.from_matrix(a.as_matrix()).as_quat(), "rotvec": a.as_rotvec(),
    "euler": Rotation.from_euler("ZYX", a.as_euler("ZYX")).as_quat(), "mrp": a.as_mrp(),
    "mean": a.mean().as_quat(), "boxminus": a.boxminus(s), "jac": np.array(a.jacobian_compose(b)),
    "angvel": Rotation.from_rotvec(np.outer(t, [0.1, 0.2, 0.3])).angular_velocity(t),
    "slerp": Slerp([0, 1, 2, 3, 4], a)([0.5, 1.5]).as_quat(),
    "spline": RotationSpline([0, 1, 2, 3, 4], a)([0.5, 3.5], 1),
}
np.savez(sys.argv[1], **out)
"""


def test_rotation_without_the_extension(tmp_path):
    """A package without quatcalc._ext (the source tree, QUATCALC_EXTENSION unset) runs every
    Rotation path through ctypes and gives the extension's results bit for bit."""
    import os
    import subprocess
    import sys
    from quatcalc import _runtime
    if _runtime.ext is None:
        pytest.skip("this process has no extension to compare with")
    env = {k: v for k, v in os.environ.items() if k != "QUATCALC_EXTENSION"}
    path = str(tmp_path / "r.npz")
    r = subprocess.run([sys.executable, "-c", NO_EXT_PROGRAM, path], env=env, timeout=120)
    if r.returncode == 3:
        pytest.skip("the package found its extension without QUATCALC_EXTENSION")
    assert r.returncode == 0
    got = np.load(path)
    a = Rotation.random(5, random_state=1)
    b = Rotation.random(1, random_state=2)
    s = b[0]
    t = np.linspace(0, 1, 5)
    want = {
        "mul": (a * b).as_quat(), "mul1": (s * a).as_quat(), "apply": a.apply([1, 2, 3]),
        "applyinv": s.apply(np.ones((5, 3)), inverse=True), "inv": a.inv().as_quat(),
        "matrix": Rotation.from_matrix(a.as_matrix()).as_quat(), "rotvec": a.as_rotvec(),
        "euler": Rotation.from_euler("ZYX", a.as_euler("ZYX")).as_quat(), "mrp": a.as_mrp(),
        "mean": a.mean().as_quat(), "boxminus": a.boxminus(s),
        "jac": np.array(a.jacobian_compose(b)),
        "angvel": Rotation.from_rotvec(np.outer(t, [0.1, 0.2, 0.3])).angular_velocity(t),
        "slerp": Slerp([0, 1, 2, 3, 4], a)([0.5, 1.5]).as_quat(),
        "spline": RotationSpline([0, 1, 2, 3, 4], a)([0.5, 3.5], 1),
    }
    assert sorted(got.files) == sorted(want)
    for k, v in want.items():
        assert np.array_equal(got[k], v), k

# SPDX-License-Identifier: MIT
"""Rotation, Slerp and RotationSpline with the API of scipy.spatial.transform (SciPy 1.10), so
that `from quatcalc import Rotation, Slerp` replaces the SciPy import in a program.

A Rotation holds an (n, 4) C-contiguous float64 array of unit quaternions in quatcalc's order
(w, x, y, z), never written after creation (copy on __setitem__) and never handed out (as_quat
returns a copy), so slices may share it, plus SciPy's `single` flag.
Every operation is one call of quatcalc._ext on that array: apply() for the element-wise
functions (it picks the C batch form, _1n / _n1 for a length-1 operand, and writes into the
array it returns), series() for the means, Wahba's problem and the trajectories (through the generated
trajectory_eval_many, which holds the handle during the call); the component reordering
of SciPy's scalar-last quaternions and the row norms of magnitude and approx_equal run in
_ext's fused loops (reorder, row_norms), numpy only for scaling and small reductions. No
ctypes call in these paths: one Rotation operation costs what a batch call of the package
does. The differences from SciPy are listed
in docs/python_rotation.md."""
import numpy as np

from . import _api
from . import _runtime as _rt

_F8 = np.float64

__all__ = ["Rotation", "Slerp", "RotationSpline"]

_new = object.__new__
_GIMBAL_TOL = _api.euler_gimbal_tolerance()  # a constant of the library: asked once
_HALF_PI = np.pi / 2
_FID = {name: i for i, name in enumerate(_api.FUNCTIONS)}


def _broadcast_py(fid, ins, outs, ints=()):
    """Without quatcalc._ext: the leading axes broadcast here (contiguous copies), then the
    generic ctypes caller makes the batch call."""
    spec = _rt.SPECS[_rt.NAMES[fid]]
    nds = [len(p[2] or ()) for p in spec.inputs if p[1] != "i"]
    arrays = [np.asarray(a, dtype=_F8) for a in ins]
    lead = np.broadcast_shapes(*(a.shape[:a.ndim - nd] for a, nd in zip(arrays, nds)))
    if lead:
        arrays = [np.ascontiguousarray(np.broadcast_to(a, lead + a.shape[a.ndim - nd:]))
                  for a, nd in zip(arrays, nds)]
    return _rt.apply_py(fid, arrays, outs, ints)


if _rt.ext is not None:
    _apply, _series = _rt.ext.apply, _rt.ext.series
else:  # a package without its extension (tests/python/test_rotation_class.py runs it)
    _apply, _series = _broadcast_py, _rt.apply_py


def _c(name, series=False):
    """call(*inputs, outs=(None,), ints=()) of the C function qc_<name> through _ext: the
    element-wise ones broadcast their leading axes (a length-1 stack pairs with any), and
    return the new arrays (a tuple for several outputs); None in outs: a new array, False: an
    optional output not wanted, an array: written in place. A failure raises the library's
    error class with the first failing element and the count."""
    fid = _FID["qc_" + name]
    fn = _series if series else _apply

    def call(*ins, outs=(None,), ints=()):
        return fn(fid, ins, outs, ints)

    call.__name__ = name
    return call


_normalize, _inverse, _compose = _c("normalize"), _c("inverse"), _c("compose")
_rotate, _rotate_inverse = _c("rotate"), _c("rotate_inverse")
_expmap, _logmap = _c("expmap"), _c("logmap")
_to_matrix, _from_matrix = _c("to_matrix"), _c("from_matrix")
_boxplus, _boxminus = _c("boxplus"), _c("boxminus")
_jac_boxplus, _jac_boxminus = _c("jacobian_boxplus"), _c("jacobian_boxminus")
_jac_compose, _jac_rotate = _c("jacobian_compose"), _c("jacobian_rotate")
_from_euler, _to_euler = _c("from_euler"), _c("to_euler")
_from_mrp, _to_mrp = _c("from_mrp"), _c("to_mrp")
_mean, _align = _c("mean_chordal", True), _c("align_vectors", True)
_angular_velocity = _c("angular_velocity", True)
_NORMALIZE = _FID["qc_normalize"]


# ----------------------------------------------------------------------------------------------
# Input checks: SciPy's shape rules, real numbers only
# ----------------------------------------------------------------------------------------------

def _real(x, name):
    """x as a C-contiguous float64 array (no copy when it already is one); complex, strings,
    objects and None raise TypeError naming the argument."""
    if isinstance(x, np.ndarray) and x.dtype == _F8 and x.flags.c_contiguous:
        return x
    a = np.asarray(x)
    if a.dtype.kind not in "fiub":
        raise TypeError("`%s` must hold real numbers, got dtype %s" % (name, a.dtype))
    return np.asarray(a, dtype=_F8, order="C")  # keeps 0-d input 0-d


def _stack(x, name, width, label, empty=False):
    """(width,) -> ((1, width), single=True); (n, width) -> ((n, width), False); else the
    ValueError SciPy raises for that argument (SciPy 1.10 also refuses n = 0 except for
    quaternions: empty=True accepts it)."""
    a = _real(x, name)
    if a.ndim == 1 and a.shape[0] == width:
        return a.reshape(1, width), True
    if a.ndim == 2 and a.shape[1] == width:
        if a.shape[0] == 0 and not empty:
            raise ValueError("Invalid shape in axis 0: 0.")
        return a, False
    raise ValueError("Expected `%s` to have shape %s, got %s" % (name, label, a.shape))


# Without _ext: column orders for ndarray.take(axis=1), one pass at the speed of a copy
# (concatenation, slice assignment, fancy indexing and np.roll are 2-7 times slower)
_TO_W_FIRST, _TO_W_LAST = np.array([3, 0, 1, 2]), np.array([1, 2, 3, 0])


def _reorder_py(q, scalar_last, fid):
    q = q.take(_TO_W_FIRST if scalar_last else _TO_W_LAST, axis=1)
    if fid >= 0:
        _apply(fid, (q,), (q,))
    return q


# reorder(q, scalar_last, fid): a new array in the other component order (scalar_last: from
# x, y, z, w to w, x, y, z), then qc_normalize in place when fid is its index; _ext does both
# in one pass over the memory, block by block
_reorder = _rt.ext.reorder if _rt.ext is not None else _reorder_py


def _row_norms_py(fid, ins):
    v = _apply(fid, ins, (None,))
    a = np.einsum("ij,ij->i", v, v)
    return np.sqrt(a, out=a)


# row_norms(fid, inputs): |f(inputs)| per element of a function with one vector output;
# _ext runs the batch form block by block into a buffer in cache (no (n, 3) array)
_row_norms = _rt.ext.row_norms if _rt.ext is not None else _row_norms_py
_LOGMAP, _BOXMINUS = _FID["qc_logmap"], _FID["qc_boxminus"]


def _w_first(q, scalar_first, normalize):
    """(n, 4) quaternions in the caller's order -> a new (n, 4) array in w, x, y, z, normalized
    when asked (one C pass either way)."""
    if not scalar_first:
        return _reorder(q, True, _NORMALIZE if normalize else -1)
    return _normalize(q) if normalize else q.copy()


def _pair_count(n1, n2):
    """SciPy's broadcasting of two stacks: equal lengths, or one of them of length 1."""
    return n1 == n2 or n1 == 1 or n2 == 1


_DIFF = {"forward": _api.QC_DIFF_FORWARD, "backward": _api.QC_DIFF_BACKWARD,
         "central": _api.QC_DIFF_CENTRAL, "fourth": _api.QC_DIFF_FOURTH}
_FRAME = {"body": _api.QC_FRAME_BODY, "world": _api.QC_FRAME_WORLD}
_RANGE = {"error": _api.QC_RANGE_ERROR, "clamp": _api.QC_RANGE_CLAMP,
          "extrapolate": _api.QC_RANGE_EXTRAPOLATE}


def _choice(value, table, name):
    if not isinstance(value, str) or value.lower() not in table:
        raise ValueError("`%s` must be one of %s, got %r" % (name, sorted(table), value))
    return table[value.lower()]


def _weights(weights, n, what):
    """(n,) non-negative weights as SciPy checks them (None: all 1); what: what they weigh."""
    if weights is None:
        return np.ones(n)
    w = _real(weights, "weights")
    if w.ndim != 1:
        raise ValueError("Expected `weights` to be 1 dimensional, got shape %s." % (w.shape,))
    if w.shape[0] != n:
        raise ValueError("Expected `weights` to have number of values equal to number of %s, "
                         "got %d values and %d %s." % (what, w.shape[0], n, what))
    if np.any(w < 0):
        raise ValueError("`weights` must be non-negative.")
    return w


def _euler_seq(seq, complete):
    """The library's sequence code of a SciPy axis string ('xyz' extrinsic, 'XYZ' intrinsic)
    and its number of axes; complete=True lets 1 or 2 axes be completed by axes not used yet
    (their angles are then 0), else exactly 3 are needed. SciPy's ValueErrors otherwise."""
    if not isinstance(seq, str) or not 1 <= len(seq) <= 3:
        raise ValueError("Expected axis specification to be a non-empty string of upto 3 "
                         "characters, got %r" % (seq,))
    intrinsic = all(c in "XYZ" for c in seq)
    if not intrinsic and not all(c in "xyz" for c in seq):
        raise ValueError("Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', "
                         "'Z'], got %s" % seq)
    if any(a == b for a, b in zip(seq, seq[1:])):
        raise ValueError("Expected consecutive axes to be different, got %s" % seq)
    if not complete and len(seq) != 3:
        raise ValueError("Expected 3 axes, got %s." % seq)
    full = seq.upper()
    while len(full) < 3:
        full += next(c for c in "XYZ" if c not in full)
    kind = "INTRINSIC" if intrinsic else "EXTRINSIC"
    return getattr(_api, "QC_EULER_%s_%s" % (kind, full)), len(seq)


class Rotation:
    """Rotations in 3 dimensions: one rotation or a stack of them, with the API of SciPy
    1.10's scipy.spatial.transform.Rotation (constructors from_*, converters as_*, apply, *,
    **, inv, magnitude, mean, align_vectors, random, identity, concatenate, indexing).

    Active rotations, Hamilton product: `(p * q).apply(v) == p.apply(q.apply(v))`. Quaternions
    are scalar-last (x, y, z, w) by default as in SciPy; `scalar_first=True` gives quatcalc's
    own order. Beyond SciPy: boxplus, boxminus, their Jacobians, jacobian_compose,
    jacobian_apply and angular_velocity of a sampled series.

    Create rotations with the from_* class methods; `Rotation(quat)` is `from_quat(quat)`."""

    __slots__ = ("_q", "_single", "__weakref__")

    def __init__(self, quat, normalize=True, copy=True, *, scalar_first=False):
        """Rotations from quaternions: the same as from_quat (SciPy's constructor).

        Parameters
        ----------
        quat : array_like of real numbers, shape (4,) or (N, 4)
            Quaternions, scalar-last (x, y, z, w) unless scalar_first=True; normalized here.
        normalize : bool, default True
            False keeps the given norm (the caller promises unit quaternions).
        copy : bool, default True
            Accepted for SciPy's signature; the object always owns a copy.
        scalar_first : bool, default False
            True: quat is in quatcalc's order (w, x, y, z).

        Raises
        ------
        ZeroQuaternionError
            A zero quaternion (a ValueError).
        ValueError
            A shape other than (4,) or (N, 4).
        TypeError
            Not real numbers (complex, strings, objects, None)."""
        q, single = _stack(quat, "quat", 4, "(4,) or (N, 4)", empty=True)
        self._q = _w_first(q, scalar_first, normalize)  # always a new array: copy is implied
        self._single = single

    @classmethod
    def _wrap(cls, q, single):
        """A Rotation over q ((n, 4) w-first unit quaternions, owned by the new object; not
        marked read-only, which costs as much as the operation at n = 1: nothing writes it and
        no method hands it out)."""
        r = _new(cls)
        r._q = q
        r._single = single
        return r

    def _out(self, q):
        return type(self)._wrap(q, self._single)

    def __reduce__(self):
        return (type(self)._wrap, (np.array(self._q), self._single))

    # ------------------------------------------------------------------------------------------
    # Containers
    # ------------------------------------------------------------------------------------------

    @property
    def single(self):
        """True when this object holds one rotation (created from a (4,), (3,) or (3, 3) input
        or by an integer index), not a stack of them."""
        return self._single

    def __len__(self):
        """The number of rotations of the stack.

        Returns
        -------
        int

        Raises
        ------
        TypeError
            A single rotation has no len."""
        if self._single:
            raise TypeError("Single rotation has no len")
        return self._q.shape[0]

    def __bool__(self):
        return True

    def __getitem__(self, indexer):
        """Rotations selected by numpy indexing of the stack.

        Parameters
        ----------
        indexer : int, slice or array_like of int or bool

        Returns
        -------
        Rotation
            Single for an integer index.

        Raises
        ------
        TypeError
            A single rotation is not subscriptable."""
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        q = self._q[indexer]
        if q.ndim == 1:
            return type(self)._wrap(q.reshape(1, 4).copy(), True)
        return type(self)._wrap(np.ascontiguousarray(q), False)

    def __setitem__(self, indexer, value):
        """Replaces the selected rotations (the object takes a modified copy of its array).

        Parameters
        ----------
        indexer : int, slice or array_like of int or bool
        value : Rotation

        Returns
        -------
        None

        Raises
        ------
        TypeError
            A single rotation, or value not a Rotation."""
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        q = self._q.copy()
        q[indexer] = value._q[0] if value._single else value._q
        self._q = q

    def __repr__(self):
        n = self._q.shape[0]
        body = np.array2string(self._q[0] if self._single else self._q, separator=", ",
                               threshold=12, edgeitems=2)
        what = "1 rotation" if self._single else "%d rotation%s" % (n, "" if n == 1 else "s")
        return "Rotation(%s, quaternions w, x, y, z:\n%s)" % (what, body)

    @classmethod
    def concatenate(cls, rotations):
        """One stack of every rotation of `rotations`, in order.

        Parameters
        ----------
        rotations : sequence of Rotation
            Single rotations and stacks.

        Returns
        -------
        Rotation
            A stack (never single) of the total length.

        Raises
        ------
        TypeError
            Anything but Rotation objects in the sequence."""
        if not all(isinstance(r, Rotation) for r in rotations):
            raise TypeError("input must contain Rotation objects only")
        return cls._wrap(np.concatenate([r._q for r in rotations]), False)

    # ------------------------------------------------------------------------------------------
    # Constructors and conversions
    # ------------------------------------------------------------------------------------------

    @classmethod
    def from_quat(cls, quat, *, scalar_first=False):
        """Rotations from quaternions, normalized here.

        Parameters
        ----------
        quat : array_like of real numbers, shape (4,) or (N, 4)
            Scalar-last (x, y, z, w) unless scalar_first=True.
        scalar_first : bool, default False
            True: quat is (w, x, y, z), quatcalc's order (the keyword of later SciPy releases).

        Returns
        -------
        Rotation
            Single for a (4,) input.

        Raises
        ------
        ZeroQuaternionError
            A zero quaternion (a ValueError).
        NotFiniteError
            A NaN or infinite component (a ValueError).
        ValueError
            A shape other than (4,) or (N, 4)."""
        return cls(quat, scalar_first=scalar_first)

    def as_quat(self, canonical=False, *, scalar_first=False):
        """The unit quaternions.

        Parameters
        ----------
        canonical : bool, default False
            True: the sign with w >= 0; else the sign the rotation was built with (SciPy's
            wherever SciPy builds the same one).
        scalar_first : bool, default False
            True: (w, x, y, z); else scalar-last (x, y, z, w) as SciPy.

        Returns
        -------
        ndarray of float64, shape (4,) or (N, 4)
            A new array."""
        q = self._q.copy() if scalar_first else _reorder(self._q, False, -1)
        if canonical:
            w = q[:, 0] if scalar_first else q[:, 3]
            q[w < 0] *= -1.0
        return q[0] if self._single else q

    @classmethod
    def from_matrix(cls, matrix):
        """Rotations from rotation matrices.

        Parameters
        ----------
        matrix : array_like of real numbers, shape (3, 3) or (N, 3, 3)
            Each a rotation within quatcalc.rotation_matrix_tolerance() (SciPy also takes any
            matrix and returns an approximation).

        Returns
        -------
        Rotation
            Single for a (3, 3) input.

        Raises
        ------
        NotRotationError
            A matrix that is not a rotation (a ValueError).
        ValueError
            Another shape, or N = 0."""
        m = _real(matrix, "matrix")
        if m.shape == (3, 3):
            m, single = m.reshape(1, 3, 3), True
        elif m.ndim == 3 and m.shape[1:] == (3, 3):
            if m.shape[0] == 0:
                raise ValueError("Invalid shape in axis 0: 0.")
            single = False
        else:
            raise ValueError("Expected `matrix` to have shape (3, 3) or (N, 3, 3), got %s"
                             % (m.shape,))
        return cls._wrap(_from_matrix(m), single)

    def as_matrix(self):
        """The rotation matrices R (R @ v rotates v).

        Returns
        -------
        ndarray of float64, shape (3, 3) or (N, 3, 3)
            Written by the C batch call into the array returned (no copy)."""
        m = _to_matrix(self._q)  # written by qc_to_matrix_n into the array returned
        return m[0] if self._single else m

    @classmethod
    def from_rotvec(cls, rotvec, degrees=False):
        """Rotations from rotation vectors (axis times angle): the exponential map.

        Parameters
        ----------
        rotvec : array_like of real numbers, shape (3,) or (N, 3)
            Radians unless degrees=True.
        degrees : bool, default False

        Returns
        -------
        Rotation
            Single for a (3,) input; w = cos(|v| / 2) as in SciPy.

        Raises
        ------
        ValueError
            Another shape, N = 0, or a non-finite component (NotFiniteError)."""
        v, single = _stack(rotvec, "rot_vec", 3, "(3,) or (N, 3)")
        if degrees:
            v = np.deg2rad(v)
        return cls._wrap(_expmap(v), single)

    def as_rotvec(self, degrees=False):
        """The shortest rotation vectors (angle in [0, pi]).

        Parameters
        ----------
        degrees : bool, default False

        Returns
        -------
        ndarray of float64, shape (3,) or (N, 3)"""
        v = _logmap(self._q)
        if degrees:
            np.rad2deg(v, out=v)
        return v[0] if self._single else v

    @classmethod
    def identity(cls, num=None):
        """The identity rotation.

        Parameters
        ----------
        num : int or None, default None
            None: one single rotation; else a stack of num.

        Returns
        -------
        Rotation"""
        q = np.zeros((1 if num is None else num, 4))
        q[:, 0] = 1.0
        return cls._wrap(q, num is None)

    @classmethod
    def random(cls, num=None, random_state=None, *, seed=None):
        """Rotations uniformly distributed over SO(3), as SciPy draws them.

        Parameters
        ----------
        num : int or None, default None
            None: one single rotation; else a stack of num.
        random_state : None, int, numpy.random.RandomState or numpy.random.Generator
            None: numpy's global RandomState; an int seeds a new RandomState. For the same state
            the rotations are SciPy's (normal deviates taken as x, y, z, w, then normalized).
        seed : the same kinds, keyword only
            An alias of random_state (later SciPy's name).

        Returns
        -------
        Rotation

        Raises
        ------
        ValueError
            A state numpy cannot seed from."""
        state = random_state if seed is None else seed
        if state is None:
            state = np.random.mtrand._rand
        elif isinstance(state, (int, np.integer)):
            state = np.random.RandomState(state)
        elif not isinstance(state, (np.random.RandomState, np.random.Generator)):
            raise ValueError("%r cannot be used to seed a numpy.random.RandomState instance"
                             % (state,))
        sample = state.normal(size=(1 if num is None else num, 4))
        return cls._wrap(_w_first(sample, False, True), num is None)

    # ------------------------------------------------------------------------------------------
    # Operations
    # ------------------------------------------------------------------------------------------

    def inv(self):
        """The inverse rotations (the conjugate quaternions; SciPy 1.10 negates w instead).

        Returns
        -------
        Rotation
            Single when this one is."""
        return self._out(_inverse(self._q))

    def __mul__(self, other):
        """self * other: other first, then self (the quaternion product self other).

        Parameters
        ----------
        other : Rotation
            Stacks of equal length pair element by element; a single rotation or a stack of
            length 1 pairs with every rotation of the other.

        Returns
        -------
        Rotation
            Single when both are.

        Raises
        ------
        ValueError
            Lengths that do not pair."""
        if not isinstance(other, Rotation):
            return NotImplemented
        n1, n2 = self._q.shape[0], other._q.shape[0]
        if not _pair_count(n1, n2):
            raise ValueError("Expected equal number of rotations in both or a single rotation "
                             "in either object, got %d rotations in first and %d rotations in "
                             "second object." % (n1, n2))
        return type(self)._wrap(_compose(self._q, other._q), self._single and other._single)

    def __pow__(self, n, modulus=None):
        """The rotation(s) raised to the real power n: n times the angle about the same axis.

        From the shortest rotation vector, n * as_rotvec() (SciPy 1.11's definition); 0, 1 and
        -1 exactly.

        Parameters
        ----------
        n : float
        modulus : None
            Not supported (NotImplementedError otherwise), as SciPy.

        Returns
        -------
        Rotation"""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if n == 0:
            return type(self).identity(None if self._single else self._q.shape[0])
        if n == -1:
            return self.inv()
        if n == 1:
            return self._out(self._q.copy())
        # Exp(n Log q) by the two SIMD batch kernels (qc_pow_unit_j_n, the library's batch
        # power, measured 2.8x slower at n = 1e6 even with its Jacobians NULL)
        v = _logmap(self._q)
        v *= n
        return self._out(_expmap(v))

    pow = __pow__

    def magnitude(self):
        """The rotation angles.

        Returns
        -------
        float or ndarray of float64, shape (N,)
            Radians in [0, pi]; a float for a single rotation."""
        a = _row_norms(_LOGMAP, (self._q,))  # |Log q|
        return float(a[0]) if self._single else a

    def apply(self, vectors, inverse=False):
        """Rotates vectors: R v, or R^T v with inverse=True.

        Parameters
        ----------
        vectors : array_like of real numbers, shape (3,) or (P, 3)
            N rotations and P vectors pair when N == P or when either is 1.
        inverse : bool, default False

        Returns
        -------
        ndarray of float64, shape (3,) or (max(N, P), 3)
            (3,) when this object and vectors are both single.

        Raises
        ------
        ValueError
            Another shape, or counts that do not pair."""
        v = _real(vectors, "vectors")
        single_v = v.ndim == 1
        if v.shape[-1:] != (3,) or v.ndim > 2:
            raise ValueError("Expected input of shape (3,) or (P, 3), got %s." % (v.shape,))
        v = v.reshape(-1, 3)
        n, p = self._q.shape[0], v.shape[0]
        if not _pair_count(n, p):
            raise ValueError("Expected equal numbers of rotations and vectors , or a single "
                             "rotation, or a single vector, got %d rotations and %d vectors."
                             % (n, p))
        out = (_rotate_inverse if inverse else _rotate)(self._q, v)  # _1n / _n / element loop
        return out[0] if self._single and single_v else out

    def approx_equal(self, other, atol=None, degrees=False):
        """Whether self and other are the same rotations within atol (SciPy 1.11's method).

        Parameters
        ----------
        other : Rotation
        atol : float or None, default None
            Radians (degrees with degrees=True); None: 1e-8 rad.
        degrees : bool, default False

        Returns
        -------
        bool or ndarray of bool, shape (N,)"""
        if atol is None:
            if degrees:
                import warnings
                warnings.warn("atol must be set to use the degrees flag, defaulting to 1e-8 "
                              "radians.")
            atol = 1e-8
        elif degrees:
            atol = np.deg2rad(atol)
        # the angle of other * self^-1 is that of self^-1 * other: |other (-) self|, one call
        b, a, single = other._rot_pair(self)
        angles = _row_norms(_BOXMINUS, (b, a))
        return bool(angles[0] < atol) if single else angles < atol

    # ------------------------------------------------------------------------------------------
    # Euler angles, MRP, means, alignment
    # ------------------------------------------------------------------------------------------

    @classmethod
    def from_euler(cls, seq, angles, degrees=False):
        """Rotations from Euler angles about the axes of seq.

        Parameters
        ----------
        seq : str
            1 to 3 characters of 'xyz' (extrinsic: fixed axes) or 'XYZ' (intrinsic: rotating
            axes), consecutive axes different; fewer than 3 axes are completed with a zero
            angle about an axis not used yet.
        angles : float or array_like of real numbers, shape (N,), (k,) or (N, k)
            As SciPy shapes them: a float or (N,) for one axis, (k,) or (N, k) for k axes.
            Radians unless degrees=True.
        degrees : bool, default False

        Returns
        -------
        Rotation
            Single for a float or a (k,) input.

        Raises
        ------
        ValueError
            A bad sequence or shape, N = 0."""
        code, k = _euler_seq(seq, complete=True)
        a = _real(angles, "angles")
        single = False
        if k == 1 and a.ndim <= 1:
            single = a.ndim == 0
            a = a.reshape(-1, 1)
        elif k == 1 and a.ndim == 2 and a.shape[1] != 1:
            raise ValueError("Expected `angles` parameter to have shape (N, 1), got %s."
                             % (a.shape,))
        elif a.ndim not in (1, 2) or a.shape[-1] != k:
            raise ValueError("Expected `angles` to be at most 2-dimensional with width equal "
                             "to number of axes specified, got %s for shape" % (a.shape,))
        elif a.ndim == 1:
            a, single = a.reshape(1, k), True
        if a.shape[0] == 0:
            raise ValueError("Invalid shape in axis 0: 0.")  # SciPy 1.10's refusal of N = 0
        full = np.zeros((a.shape[0], 3))
        full[:, :k] = np.deg2rad(a) if degrees else a
        return cls._wrap(_from_euler(full, ints=(code,)), single)

    def as_euler(self, seq, degrees=False):
        """Euler angles about the axes of seq (3 characters, as from_euler).

        Parameters
        ----------
        seq : str
        degrees : bool, default False

        Returns
        -------
        ndarray of float64, shape (3,) or (N, 3)
            First and last angle in (-pi, pi], the middle one in [-pi/2, pi/2] (three
            different axes) or [0, pi] (first axis = last).

        Warns
        -----
        UserWarning
            Gimbal lock: the middle angle within quatcalc.euler_gimbal_tolerance() of its
            singular value, where only the sum or difference of the outer angles is
            determined."""
        code, _ = _euler_seq(seq, complete=False)
        a = _to_euler(self._q, outs=(None, False), ints=(code,))  # qc_to_euler_n
        # the middle angle at its singular value: 0 or pi (first axis = last), else +-pi/2
        mid = a[:, 1]
        if seq[0].lower() == seq[2].lower():
            locked = np.abs(mid - _HALF_PI) >= _HALF_PI - _GIMBAL_TOL
        else:
            locked = np.abs(np.abs(mid) - _HALF_PI) <= _GIMBAL_TOL
        if locked.any():
            import warnings
            warnings.warn("Gimbal lock detected: only the sum or difference of the first and "
                          "third angles is determined.", stacklevel=2)
        if degrees:
            np.rad2deg(a, out=a)
        return a[0] if self._single else a

    @classmethod
    def from_mrp(cls, mrp):
        """Rotations from modified Rodrigues parameters (axis times tan(angle / 4)).

        Parameters
        ----------
        mrp : array_like of real numbers, shape (3,) or (N, 3)

        Returns
        -------
        Rotation
            Single for a (3,) input."""
        s, single = _stack(mrp, "mrp", 3, "(3,) or (N, 3)")
        return cls._wrap(_from_mrp(s), single)

    def as_mrp(self):
        """The shortest modified Rodrigues parameters (|mrp| <= 1, angle in [0, pi]), as SciPy.

        Returns
        -------
        ndarray of float64, shape (3,) or (N, 3)"""
        s = _to_mrp(self._q, ints=(_api.QC_MRP_SHORTEST,))
        return s[0] if self._single else s

    def mean(self, weights=None):
        """The weighted chordal mean: the rotation minimising sum_i w_i |R - R_i|_F^2.

        Parameters
        ----------
        weights : array_like of real numbers, shape (N,), optional
            Non-negative; default all 1.

        Returns
        -------
        Rotation
            Single.

        Raises
        ------
        DomainError
            The mean is not unique (a ValueError).
        ValueError
            Weights of the wrong shape or negative."""
        w = _weights(weights, self._q.shape[0], "rotations")
        return type(self)._wrap(_mean(self._q, w).reshape(1, 4), True)

    @classmethod
    def align_vectors(cls, a, b, weights=None, return_sensitivity=False):
        """The rotation R that best maps the vectors b onto a (Wahba's problem).

        Minimises 1/2 sum_i w_i |a_i - R b_i|^2. A set whose rotation is not unique (one pair,
        collinear vectors) gives the shortest arc with a UserWarning, as SciPy.

        Parameters
        ----------
        a, b : array_like of real numbers, shape (N, 3) or (3,)
        weights : array_like of real numbers, shape (N,), optional
            Non-negative; default all 1.
        return_sensitivity : bool, default False

        Returns
        -------
        rotation : Rotation
            Single.
        rssd : float
            The root of the weighted sum of squared residuals.
        sensitivity : ndarray of float64, shape (3, 3)
            With return_sensitivity=True only: mean(w) times the covariance of R's rotation
            vector error, in the frame of a.

        Raises
        ------
        DomainError
            The sensitivity of a set whose rotation is not unique (a ValueError).
        ValueError
            Shapes that differ or are not (N, 3)."""
        a = np.atleast_2d(_real(a, "a"))
        b = np.atleast_2d(_real(b, "b"))
        if a.ndim != 2 or a.shape[-1] != 3:
            raise ValueError("Expected input `a` to have shape (N, 3), got %s" % (a.shape,))
        if b.ndim != 2 or b.shape[-1] != 3:
            raise ValueError("Expected input `b` to have shape (N, 3), got %s." % (b.shape,))
        if a.shape != b.shape:
            raise ValueError("Expected inputs `a` and `b` to have same shapes, got %s and %s "
                             "respectively." % (a.shape, b.shape))
        w = _weights(weights, a.shape[0], "vectors")
        # quatcalc's R maps its first argument onto its second: SciPy's b onto a; cov=False:
        # NULL, no covariance wanted
        res = _align(b, a, w, outs=(None, None, None if return_sensitivity else False, None))
        q, loss, unique = res[0], res[1], res[-1]
        cov = res[2] if return_sensitivity else None
        if not unique:
            import warnings
            warnings.warn("Optimal rotation is not uniquely defined for the given sets of "
                          "vectors (one pair, or collinear sets): the shortest arc is "
                          "returned.", stacklevel=2)
        r = cls._wrap(q.reshape(1, 4), True)
        rssd = float(np.sqrt(max(2.0 * loss, 0.0)))
        if not return_sensitivity:
            return r, rssd
        m = r.as_matrix()
        return r, rssd, np.mean(w) * (m @ cov @ m.T)  # the covariance in the frame of a

    # ------------------------------------------------------------------------------------------
    # Beyond SciPy: the manifold operations and their Jacobians
    # ------------------------------------------------------------------------------------------

    def _vec_pair(self, v, name):
        """(this stack, a (n, 3) C-contiguous vector stack) paired by SciPy's rule."""
        v, single_v = _stack(v, name, 3, "(3,) or (N, 3)", empty=True)
        n, p = self._q.shape[0], v.shape[0]
        if not _pair_count(n, p):
            raise ValueError("Expected equal numbers of rotations and `%s`, or one of either, "
                             "got %d and %d" % (name, n, p))
        return self._q, v, self._single and single_v  # _ext broadcasts a length-1 side

    def _rot_pair(self, other):
        if not isinstance(other, Rotation):
            raise TypeError("`other` must be a Rotation, not %s" % type(other).__name__)
        n, p = self._q.shape[0], other._q.shape[0]
        if not _pair_count(n, p):
            raise ValueError("Expected equal numbers of rotations in both objects, or one in "
                             "either, got %d and %d" % (n, p))
        return self._q, other._q, self._single and other._single

    def boxplus(self, delta):
        """self (+) delta = self * Rotation.from_rotvec(delta): a body-frame perturbation.

        Parameters
        ----------
        delta : array_like of real numbers, shape (3,) or (N, 3)
            Rotation vectors, radians; pair with the rotations as apply's vectors do.

        Returns
        -------
        Rotation"""
        q, v, single = self._vec_pair(delta, "delta")
        return type(self)._wrap(_boxplus(q, v), single)

    def boxminus(self, other):
        """self (-) other = (other.inv() * self).as_rotvec(): the body-frame rotation vector.

        Parameters
        ----------
        other : Rotation
            Pairs with self as in `*`.

        Returns
        -------
        ndarray of float64, shape (3,) or (N, 3)
            Radians."""
        a, b, single = self._rot_pair(other)
        v = _boxminus(a, b)
        return v[0] if single else v

    @staticmethod
    def _jacobians(fn, x, y, single):
        """Both Jacobians from one C batch call on the paired stacks x and y."""
        J1, J2 = fn(x, y, outs=(None, None))
        return (J1[0], J2[0]) if single else (J1, J2)

    def jacobian_boxplus(self, delta):
        """The Jacobians (J_self, J_delta) of self (+) delta.

        Right perturbations (quatcalc's convention: d(x (+) e) (-) x / de at e = 0 for each
        argument).

        Parameters
        ----------
        delta : array_like of real numbers, shape (3,) or (N, 3)

        Returns
        -------
        J1, J2 : ndarray of float64, shape (3, 3) or (N, 3, 3)
            J_self, J_delta."""
        return self._jacobians(_jac_boxplus, *self._vec_pair(delta, "delta"))

    def jacobian_boxminus(self, other):
        """The Jacobians (J_self, J_other) of self (-) other.

        Right perturbations (quatcalc's convention: d(x (+) e) (-) x / de at e = 0 for each
        argument).

        Parameters
        ----------
        other : Rotation

        Returns
        -------
        J1, J2 : ndarray of float64, shape (3, 3) or (N, 3, 3)
            J_self, J_other."""
        return self._jacobians(_jac_boxminus, *self._rot_pair(other))

    def jacobian_compose(self, other):
        """The Jacobians (J_self, J_other) of self * other.

        Right perturbations (quatcalc's convention: d(x (+) e) (-) x / de at e = 0 for each
        argument).

        Parameters
        ----------
        other : Rotation

        Returns
        -------
        J1, J2 : ndarray of float64, shape (3, 3) or (N, 3, 3)
            J_self, J_other."""
        return self._jacobians(_jac_compose, *self._rot_pair(other))

    def jacobian_apply(self, vectors):
        """The Jacobians (J_rotation, J_vectors) of self.apply(vectors).

        Right perturbations (quatcalc's convention: d(x (+) e) (-) x / de at e = 0 for each
        argument).

        Parameters
        ----------
        vectors : array_like of real numbers, shape (3,) or (N, 3)

        Returns
        -------
        J1, J2 : ndarray of float64, shape (3, 3) or (N, 3, 3)
            J_rotation, and J_vectors = R."""
        return self._jacobians(_jac_rotate, *self._vec_pair(vectors, "vectors"))

    def angular_velocity(self, times, method="central", frame="body"):
        """The angular velocity at each rotation of this stack sampled at `times`.

        By finite differences on the manifold (quatcalc.angular_velocity).

        Parameters
        ----------
        times : array_like of real numbers, shape (N,)
            Strictly increasing.
        method : {'forward', 'backward', 'central', 'fourth'}, default 'central'
        frame : {'body', 'world'}, default 'body'

        Returns
        -------
        ndarray of float64, shape (N, 3)
            Radians per unit of times.

        Raises
        ------
        TooFewSamplesError, UnsortedError
            Too few samples for the method, times not increasing (ValueErrors).
        TypeError
            A single rotation."""
        if self._single:
            raise TypeError("angular_velocity needs a stack of rotations, not a single one")
        t = _real(times, "times")
        if t.shape != (self._q.shape[0],):
            raise ValueError("Expected `times` of shape (%d,), got %s"
                             % (self._q.shape[0], t.shape))
        return _angular_velocity(t, self._q, ints=(_choice(method, _DIFF, "method"),
                                                   _choice(frame, _FRAME, "frame")))


# ----------------------------------------------------------------------------------------------
# Interpolation over the library's trajectory handles
# ----------------------------------------------------------------------------------------------

class _Interpolant:
    """Keyframes (times, rotations) checked as SciPy checks them, in a C trajectory handle."""
    _kind = None

    def __init__(self, times, rotations, out_of_range):
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single or len(rotations) == 1:
            raise ValueError("`rotations` must be a sequence of at least 2 rotations.")
        t = _real(times, "times")
        if t.ndim != 1:
            raise ValueError("Expected times to be specified in a 1 dimensional array, got "
                             "%d dimensions." % t.ndim)
        if t.shape[0] != len(rotations):
            raise ValueError("Expected number of rotations to be equal to number of timestamps "
                             "given, got %d rotations and %d timestamps."
                             % (len(rotations), t.shape[0]))
        if not np.all(t[1:] > t[:-1]):
            raise ValueError("Times must be in strictly increasing order.")
        self.times = t.copy()
        self.rotations = rotations
        self.out_of_range = out_of_range
        self._traj = _api.trajectory_create_ex(self.times, rotations._q, self._kind,
                                               _choice(out_of_range, _RANGE, "out_of_range"))

    def __reduce__(self):
        return (_rebuild_interpolant, (type(self), self.times, self.rotations, self.out_of_range))

    def __repr__(self):
        return "%s(%d keyframes, times %r to %r, out_of_range=%r)" % (
            type(self).__name__, self.times.shape[0], float(self.times[0]),
            float(self.times[-1]), self.out_of_range)

    def _eval(self, times, order):
        """(single, the rotations (order 0), angular velocities (1) or accelerations (2)):
        only that output is computed (NULL for the others)."""
        if type(times) is float:  # one time: the common single call, without numpy's checks
            t, single = np.array((times,)), True
        else:
            t = _real(times, "times")
            if t.ndim > 1:
                raise ValueError("`times` must be at most 1-dimensional.")
            single = t.ndim == 0
            t = t.reshape(-1)
        want = [None if k == order else False for k in range(3)]
        # the generated wrapper holds the handle open during the call (_ext.series)
        r = _api.trajectory_eval_many(self._traj, t, q=want[0], omega=want[1], alpha=want[2])
        return single, r


def _rebuild_interpolant(cls, times, rotations, out_of_range):
    return cls(times, rotations, out_of_range=out_of_range)


class Slerp(_Interpolant):
    """Spherical linear interpolation between keyframe rotations at strictly increasing times,
    SciPy's Slerp: the shortest rotation between neighbouring keyframes at constant angular
    velocity. Slerp(times, rotations)(t) -> Rotation (single for a scalar t).

    out_of_range (beyond SciPy): 'error' (SciPy's behaviour: OutOfRangeError, a ValueError,
    for t outside [times[0], times[-1]]), 'clamp' (the end rotation) or 'extrapolate'
    (continue at the end interval's angular velocity)."""
    _kind = _api.QC_TRAJ_SLERP

    def __init__(self, times, rotations, *, out_of_range="error"):
        """Keyframe rotations at strictly increasing times.

        Parameters
        ----------
        times : array_like of real numbers, shape (N,)
        rotations : Rotation
            A stack of N >= 2.
        out_of_range : {'error', 'clamp', 'extrapolate'}, default 'error'
            Beyond SciPy: what a time outside [times[0], times[-1]] gives.

        Raises
        ------
        ValueError
            SciPy's errors for the times and rotations."""
        super().__init__(times, rotations, out_of_range)

    def __call__(self, times):
        """The interpolated rotations at `times`.

        Parameters
        ----------
        times : float or array_like of real numbers, shape (M,)

        Returns
        -------
        Rotation
            Single for a float.

        Raises
        ------
        OutOfRangeError
            A time outside the keyframes' with out_of_range='error' (a ValueError)."""
        single, q = self._eval(times, 0)
        return Rotation._wrap(q, single)


class RotationSpline(_Interpolant):
    """An interpolating cubic rotation spline with continuous angular velocity and
    acceleration (quatcalc's natural C2 spline, QC_TRAJ_CUBIC_C2), with SciPy's call:
    RotationSpline(times, rotations)(t, order) is a Rotation (order 0), the body-frame angular
    velocity (order 1, (3,) or (M, 3)) or its time derivative (order 2).

    It passes through the keyframes as SciPy's does, but its end conditions are natural (zero
    angular acceleration) where SciPy's are not, so between keyframes the two curves differ.
    out_of_range: 'extrapolate' (default: constant angular velocity from the end), 'clamp'
    or 'error'."""
    _kind = _api.QC_TRAJ_CUBIC_C2

    def __init__(self, times, rotations, *, out_of_range="extrapolate"):
        """Keyframe rotations at strictly increasing times.

        Parameters
        ----------
        times : array_like of real numbers, shape (N,)
        rotations : Rotation
            A stack of N >= 2.
        out_of_range : {'error', 'clamp', 'extrapolate'}, default 'extrapolate'
            Beyond SciPy: what a time outside [times[0], times[-1]] gives.

        Raises
        ------
        ValueError
            SciPy's errors for the times and rotations."""
        if isinstance(rotations, Rotation) and rotations.single:
            raise ValueError("`rotations` must be a sequence of rotations.")
        super().__init__(times, rotations, out_of_range)

    def __call__(self, times, order=0):
        """The spline's rotations, angular velocities or accelerations at `times`.

        Parameters
        ----------
        times : float or array_like of real numbers, shape (M,)
        order : {0, 1, 2}, default 0
            0: rotations; 1: body-frame angular velocity; 2: its time derivative.

        Returns
        -------
        Rotation, or ndarray of float64, shape (3,) or (M, 3)
            A single rotation / (3,) for a float time."""
        if order not in (0, 1, 2):
            raise ValueError("`order` must be 0, 1 or 2.")
        single, r = self._eval(times, order)
        if order == 0:
            return Rotation._wrap(r, single)
        return r[0] if single else r

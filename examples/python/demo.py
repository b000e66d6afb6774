# SPDX-License-Identifier: MIT
"""quatcalc demo in Python (as examples/demo.c): compose two rotations, rotate a vector, go to
the tangent space and back, batches, SciPy interop, and an error.
Run: QUATCALC_LIBRARY=build/libquatcalc.so.1 PYTHONPATH=bindings/python \
         /usr/bin/python3 examples/python/demo.py"""
import math

import numpy as np

import quatcalc as qc

print("quatcalc", qc.version_string())
qz = qc.from_axis_angle([0, 0, 1], math.pi / 2)
qx = qc.from_axis_angle([1, 0, 0], math.pi / 2)
q = qc.compose(qz, qx)                        # first 90 degrees about x, then about z
print("q = qz qx        =", q)
print("R(q) [1, 0, 0]   =", qc.rotate(q, np.array([1.0, 0, 0])))
v = qc.logmap(q)
print("Log(q)           =", v, " (angle %.6f rad)" % np.linalg.norm(v))
print("Exp(Log(q))      =", qc.expmap(v))

# (n, 4) arrays go to the batch calls without copies
rng = np.random.default_rng(0)
many = qc.normalize(rng.normal(size=(100000, 4)))
vs = qc.rotate(q, rng.normal(size=(100000, 3)))      # one rotation, many vectors (qc_rotate_1n)
print("batch: %d rotated vectors, first %s" % (len(vs), vs[0]))

try:                                          # SciPy stores x, y, z, w: reorder, nothing else
    print("as SciPy Rotation: rotvec", qc.to_scipy(q).as_rotvec())
except ImportError:
    pass

try:
    qc.logmap(np.array([0.5, 0, 0, 0]))
except qc.NotUnitError as e:
    print("qc_logmap([0.5, 0, 0, 0]) -> %s (status %d)\n  message: %s" % (e.name, e.status, e.message))

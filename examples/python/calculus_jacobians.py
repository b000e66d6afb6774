# SPDX-License-Identifier: MIT
"""Calculus with Jacobians in Python (as examples/calculus_jacobians.c): Gauss-Newton fit of
an attitude to direction measurements with the right perturbation q (+) d (eq. 32) and the
residual Jacobians of qc_rotate_j, then the chain rule (eq. 83-85)."""
import numpy as np

import quatcalc as qc

refs = np.array([[1.0, 0, 0], [0, 1, 0], [0.6, 0, 0.8]])
q_true = qc.expmap(np.array([0.3, -0.2, 0.5]))
meas = qc.rotate(q_true, refs)               # one rotation applied to the 3 directions
q = np.array([1.0, 0, 0, 0])
for it in range(5):
    H, g = np.zeros((3, 3)), np.zeros(3)
    for r, m in zip(refs, meas):
        e, Jq, _ = qc.rotate_j(q, r)         # value and both Jacobians, (3, 3) arrays
        H += Jq.T @ Jq
        g -= Jq.T @ (e - m)
    d = np.linalg.solve(H, g)
    q = qc.boxplus(q, d)
    print("iteration %d: |d| = %.3e rad, error to the truth = %.3e rad"
          % (it + 1, np.linalg.norm(d), qc.angular_distance(q, q_true)))

q2 = qc.expmap(np.array([-0.4, 0.1, 0.9]))
Jb, _ = qc.jacobian_between(q, q2)
Jc, _ = qc.jacobian_compose(qc.inverse(q), q2)
print("chain rule (eq. 83-85): max |J_between - J_compose J_inverse| = %.1e"
      % np.max(np.abs(Jb - Jc @ qc.jacobian_inverse(q))))

! SPDX-License-Identifier: MIT
! SO(3) calculus through module quatcalc: circle operators, SLERP, hat/vee, the Jacobians
! (closed forms of docs/math.md evaluated by hand at 90 degrees about z), optional Jacobian
! arguments, raw-coordinate Jacobians and rate rules, error statuses.
program test_calculus
  use quatcalc
  use checks
  implicit none
  real(c_double), parameter :: pi = 3.14159265358979323846d0, s2 = sqrt(0.5d0)
  real(c_double), parameter :: e1(4) = [1d0, 0d0, 0d0, 0d0], vz(3) = [0d0, 0d0, pi / 2]
  real(c_double) :: qz(4), r(4), v(3), M(3, 3), Jr(3, 3), Ji(3, 3), J1(3, 3), J2(3, 3)
  real(c_double) :: eye(3, 3), Rz(3, 3), out(4), o3(3), d(3), J43(4, 3), J34(3, 4), J44(4, 4)
  real(c_double) :: c
  integer(c_int32_t) :: s
  integer :: i

  eye = 0
  do i = 1, 3
    eye(i, i) = 1
  end do
  qz = [s2, 0d0, 0d0, s2]                        ! 90 degrees about z
  Rz = reshape([0d0, 1d0, 0d0, -1d0, 0d0, 0d0, 0d0, 0d0, 1d0], [3, 3])

  ! circle operators (eq. 32-33), between (eq. 57), slerp (eq. 35), pow (eq. 14)
  call qc_boxplus(e1, vz, r)
  call check_close(r, qz, 3d-16, 'boxplus 1 (+) [0,0,pi/2]')
  call qc_boxminus(qz, e1, v)
  call check_close(v, vz, 1d-15, 'boxminus qz (-) 1')
  call qc_between(qz, e1, r)
  call check_close(r, [s2, 0d0, 0d0, -s2], 3d-16, 'between qz^-1 1')
  c = cos(pi / 8)
  call qc_slerp(e1, qz, 0.5d0, r)
  call check_close(r, [c, 0d0, 0d0, sin(pi / 8)], 1d-15, 'slerp midpoint: 45 degrees')
  call qc_slerp(e1, qz, 0d0, r)
  call check(all(r == e1), 'slerp eta = 0 gives q1 exactly')
  call qc_pow_unit(qz, 0.5d0, r)
  call check_close(r, [c, 0d0, 0d0, sin(pi / 8)], 1d-15, 'pow_unit 1/2')

  ! hat / vee / adjoint in math order
  call qc_hat([1d0, 2d0, 3d0], M)
  call check_close(M, reshape([0d0, 3d0, -2d0, -3d0, 0d0, 1d0, 2d0, -1d0, 0d0], [3, 3]), &
                   0d0, 'hat: M u = v x u')
  call qc_vee(M, v)
  call check(all(v == [1d0, 2d0, 3d0]), 'vee(hat(v)) = v')
  call qc_adjoint(qz, M)
  call check_close(M, Rz, 1d-15, 'adjoint = R(q)')

  ! J_r([0,0,theta]) at theta = pi/2 (docs/math.md): I - (1 - cos)/theta^2 [v x] +
  ! (theta - sin)/theta^3 [v x]^2 = [[2/pi, 2/pi, 0], [-2/pi, 2/pi, 0], [0, 0, 1]]
  call qc_right_jacobian(vz, Jr)
  call check_close(Jr, reshape([2 / pi, -2 / pi, 0d0, 2 / pi, 2 / pi, 0d0, 0d0, 0d0, 1d0], &
                               [3, 3]), 1d-15, 'right Jacobian at pi/2 about z')
  call qc_left_jacobian(vz, J1)
  call check_close(J1, transpose(Jr), 1d-15, 'J_l = J_r^T')
  call qc_right_jacobian_inverse(vz, Ji)
  call check_close(matmul(Jr, Ji), eye, 1d-15, 'J_r J_r^-1 = I')
  call qc_left_jacobian_inverse(vz, Ji)
  call check_close(matmul(J1, Ji), eye, 1d-15, 'J_l J_l^-1 = I')
  call qc_right_jacobian([0d0, 0d0, 0d0], Jr)
  call check(all(Jr == eye), 'J_r(0) = I')

  ! Jacobians of the operations (docs/math.md's table) and their combined forms
  call qc_jacobian_compose(e1, qz, J1, J2)
  call check_close(J1, transpose(Rz), 1d-15, 'compose: J_q1 = R(q2)^T (eq. 74)')
  call check_close(J2, eye, 0d0, 'compose: J_q2 = I (eq. 75)')
  J2 = 5
  call qc_jacobian_compose(e1, qz, J_q1=J1)                  ! optional: only J_q1 wanted
  call check(all(J2 == 5), 'optional Jacobian: absent is not computed')
  call qc_jacobian_compose(e1, qz, stat=s)
  call check(s == QC_ERR_INVALID_ARGUMENT, 'no Jacobian requested: QC_ERR_INVALID_ARGUMENT')
  call qc_compose_j(e1, qz, out, J1, J2)
  call check(all(out == qz) .and. all(abs(J1 - transpose(Rz)) <= 1d-15), 'compose_j')
  call qc_jacobian_inverse(qz, J1)
  call check_close(J1, -Rz, 1d-15, 'inverse: -R(q) (eq. 80)')
  call qc_inverse_j(qz, out, J2)
  call check(all(J2 == J1) .and. all(abs(out - [s2, 0d0, 0d0, -s2]) <= 3d-16), 'inverse_j')
  call qc_jacobian_between(qz, qz, J1, J2)
  call check_close(J1, -eye, 1d-15, 'between(q, q): J_q1 = -I (eq. 82)')
  call check_close(J2, eye, 0d0, 'between: J_q2 = I')
  call qc_between_j(qz, qz, out, J1, J2)
  call check_close(out, e1, 3d-16, 'between_j value')
  call qc_jacobian_rotate(qz, [1d0, 0d0, 0d0], J1, J2)
  call check_close(J2, Rz, 1d-15, 'rotate: J_v = R')
  ! -R [e_x x] with R = Rz: [e_x x] = [[0,0,0],[0,0,-1],[0,1,0]]
  call check_close(J1, -matmul(Rz, reshape([0d0, 0d0, 0d0, 0d0, 0d0, 1d0, 0d0, -1d0, 0d0], &
                                           [3, 3])), 1d-15, 'rotate: J_q = -R [v x]')
  call qc_rotate_j(qz, [1d0, 0d0, 0d0], o3, J1, J2)
  call check_close(o3, [0d0, 1d0, 0d0], 1d-15, 'rotate_j value')
  call qc_jacobian_rotate_inverse(qz, [0d0, 1d0, 0d0], J1, J2)
  call check_close(J2, transpose(Rz), 1d-15, 'rotate_inverse: J_v = R^T')
  call check_close(J1, reshape([0d0, 0d0, 0d0, 0d0, 0d0, 1d0, 0d0, -1d0, 0d0], [3, 3]), &
                   1d-15, 'rotate_inverse: J_q = [(R^T v) x]')
  call qc_rotate_inverse_j(qz, [0d0, 1d0, 0d0], o3, J1, J2)
  call check_close(o3, [1d0, 0d0, 0d0], 1d-15, 'rotate_inverse_j value')
  call qc_right_jacobian(vz, Jr)
  call qc_jacobian_expmap(vz, J1)
  call check_close(J1, Jr, 1d-15, 'expmap: J_r(v)')
  call qc_expmap_j(vz, out, J2)
  call check(all(J2 == J1) .and. all(abs(out - qz) <= 3d-16), 'expmap_j')
  call qc_right_jacobian_inverse(vz, Ji)
  call qc_jacobian_logmap(qz, J1)
  call check_close(J1, Ji, 1d-14, 'logmap: J_r^-1(Log q)')
  call qc_logmap_j(qz, o3, J2)
  call check(all(J2 == J1) .and. all(abs(o3 - vz) <= 1d-15), 'logmap_j')
  call qc_jacobian_boxplus(e1, vz, J1, J2)
  call check_close(J1, transpose(Rz), 1d-15, 'boxplus: J_q = R(Exp v)^T')
  call check_close(J2, Jr, 1d-15, 'boxplus: J_v = J_r(v)')
  call qc_boxplus_j(e1, vz, out, J1, J2)
  call check_close(out, qz, 3d-16, 'boxplus_j value')
  call qc_jacobian_boxminus(qz, e1, J1, J2)
  call check_close(J1, Ji, 1d-14, 'boxminus: J_q = J_r^-1(d)')
  call qc_left_jacobian_inverse(vz, Ji)
  call check_close(J2, -Ji, 1d-14, 'boxminus: J_p = -J_l^-1(d)')
  call qc_boxminus_j(qz, e1, o3, J1, J2)
  call check_close(o3, vz, 1d-15, 'boxminus_j value')
  ! slerp wrt eta: d/deta = d = q2 (-) q1; pow wrt t: v = Log q
  call qc_jacobian_slerp(e1, qz, 0.5d0, J1, J2, d)
  call check_close(d, vz, 1d-15, 'slerp: d/deta = q2 (-) q1')
  call qc_slerp_j(e1, qz, 0.5d0, out, d_eta=d)
  call check_close(out, [c, 0d0, 0d0, sin(pi / 8)], 1d-15, 'slerp_j value')
  call qc_jacobian_pow_unit(qz, 0.5d0, J1, d)
  call check_close(d, vz, 1d-15, 'pow_unit: d/dt = Log q')
  call qc_right_jacobian(vz / 2, Jr)
  call qc_right_jacobian_inverse(vz, Ji)
  call check_close(J1, 0.5d0 * matmul(Jr, Ji), 1d-14, 'pow_unit: t J_r(t v) J_r^-1(v)')
  call qc_pow_unit_j(qz, 0.5d0, out, J2, d)
  call check(all(J2 == J1), 'pow_unit_j')

  ! raw-coordinate Jacobians at the identity: J+ = 1/2 [0; I], J- = 2 [0 | I], d(qp)/dp = L(q)
  call qc_plus_jacobian_raw(e1, J43)
  call check_close(J43, 0.5d0 * reshape([0d0, 1d0, 0d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, &
                                         0d0, 1d0], [4, 3]), 0d0, 'plus_jacobian_raw (4x3)')
  call qc_minus_jacobian_raw(e1, J34)
  call check_close(J34, 2d0 * reshape([0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, &
                                       0d0, 1d0], [3, 4]), 0d0, 'minus_jacobian_raw (3x4)')
  call check_close(matmul(J34, J43), eye, 0d0, 'J- J+ = I')
  call qc_jacobian_compose_raw(e1, qz, J_p=J44)
  call check_close(J44, reshape([1d0, 0d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, 0d0, 1d0, 0d0, &
                                 0d0, 0d0, 0d0, 1d0], [4, 4]), 0d0, 'd(1 p)/dp = I4')
  call qc_jacobian_exp_raw([0d0, 0d0, 0d0, 0d0], J44)
  call check_close(J44(1, :), [1d0, 0d0, 0d0, 0d0], 1d-15, 'd exp/dq at 0: first row')
  call qc_jacobian_log_raw(e1, J44)
  call check_close(J44(1, :), [1d0, 0d0, 0d0, 0d0], 1d-15, 'd log/dq at 1: d log|q| = q0 dq0')
  call qc_jacobian_pow_raw(e1, 2d0, J44, out)
  call check_close(out, [0d0, 0d0, 0d0, 0d0], 1d-15, 'd(1^t)/dt = 0')

  ! rates (eq. 39-41, 52, 56, 58)
  call qc_qdot_from_body_rate(e1, [2d0, 4d0, 6d0], out)
  call check_close(out, [0d0, 1d0, 2d0, 3d0], 0d0, 'qdot = 1/2 q [0, omega]')
  call qc_body_rate_from_qdot(e1, [0d0, 1d0, 2d0, 3d0], o3)
  call check_close(o3, [2d0, 4d0, 6d0], 1d-15, 'omega from qdot')
  call qc_world_rate_from_body(qz, [1d0, 0d0, 0d0], o3)
  call check_close(o3, [0d0, 1d0, 0d0], 1d-15, 'world rate = R(q) omega')
  call qc_body_rate_from_world(qz, [0d0, 1d0, 0d0], o3)
  call check_close(o3, [1d0, 0d0, 0d0], 1d-15, 'body rate = R(q)^T omega_world')
  call qc_rate_inverse(qz, [1d0, 0d0, 0d0], o3)
  call check_close(o3, [0d0, -1d0, 0d0], 1d-15, 'rate of q^-1 = -R(q) omega (eq. 56)')
  call qc_rate_compose(qz, [1d0, 0d0, 0d0], [0d0, 0d0, 1d0], o3)
  call check_close(o3, [0d0, -1d0, 1d0], 1d-15, 'rate of q1 q2 = R(q2)^T w1 + w2 (eq. 52)')
  call qc_rate_between(e1, qz, [1d0, 0d0, 0d0], [0d0, 0d0, 0d0], o3)
  call check_close(o3, [0d0, 1d0, 0d0], 1d-15, 'rate of q1^-1 q2 = w2 - R^T w1 (eq. 58)')
  call qc_rate_boxminus_group(qz, e1, [0d0, 0d0, 0d0], [1d0, 0d0, 0d0], o3)
  call check_close(o3, [0d0, 1d0, 0d0], 1d-15, 'rate_boxminus_group = rate_between(p, q)')
  call qc_rate_boxminus(e1, e1, [0d0, 0d0, 1d0], [0d0, 0d0, 0d0], o3)
  call check_close(o3, [0d0, 0d0, 1d0], 1d-15, 'rate_boxminus at d = 0')

  ! error statuses
  call qc_boxplus([0.5d0, 0d0, 0d0, 0d0], vz, r, stat=s)
  call check(s == QC_ERR_NOT_UNIT, 'boxplus non-unit: QC_ERR_NOT_UNIT')
  call check_summary('fortran calculus')
end program test_calculus

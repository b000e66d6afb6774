! SPDX-License-Identifier: MIT
! Euler and Tait-Bryan angles through module quatcalc: yaw-pitch-roll against the textbook
! half-angle formulas, the 3-2-1 rate matrix in math order, gimbal lock, matrices, batches.
program test_euler
  use quatcalc
  use checks
  implicit none
  real(c_double), parameter :: y = 0.3d0, p = 0.2d0, r = 0.1d0
  real(c_double) :: q(4), want(4), t(3), R3(3, 3), Rq(3, 3), J(3, 3), M(3, 3), w(3), rates(3)
  real(c_double) :: tb(3, 4), qb(4, 4), one(4)
  integer(c_int32_t) :: g, s
  integer :: k

  want = [cos(r/2)*cos(p/2)*cos(y/2) + sin(r/2)*sin(p/2)*sin(y/2), &
          sin(r/2)*cos(p/2)*cos(y/2) - cos(r/2)*sin(p/2)*sin(y/2), &
          cos(r/2)*sin(p/2)*cos(y/2) + sin(r/2)*cos(p/2)*sin(y/2), &
          cos(r/2)*cos(p/2)*sin(y/2) - sin(r/2)*sin(p/2)*cos(y/2)]
  call qc_from_euler(QC_EULER_INTRINSIC_ZYX, [y, p, r], q)
  call check_close(q, want, 4d-16, 'from_euler yaw-pitch-roll = half-angle formula')
  call qc_to_euler(QC_EULER_INTRINSIC_ZYX, q, t, g)
  call check_close(t, [y, p, r], 1d-15, 'to_euler yaw-pitch-roll')
  call check(g == 0, 'no gimbal lock')
  call qc_to_euler(QC_EULER_INTRINSIC_ZYX, [0.5d0, -0.5d0, 0.5d0, 0.5d0], t, g)
  call check(g == 1 .and. t(3) == 0d0, 'exact gimbal lock: flag, third angle 0')
  call check(qc_euler_gimbal_tolerance() == 1d-6, 'gimbal tolerance')

  call qc_matrix_from_euler(QC_EULER_INTRINSIC_ZYX, [y, p, r], R3)
  call qc_to_matrix(q, Rq)
  call check_close(R3, Rq, 1d-15, 'matrix_from_euler = to_matrix(from_euler), math order')
  call qc_matrix_to_euler(QC_EULER_INTRINSIC_ZYX, R3, t)
  call check_close(t, [y, p, r], 1d-15, 'matrix_to_euler')

  ! the aerospace 3-2-1 body-rate matrix, M(i, j) row i column j
  M = reshape([-sin(p), cos(p)*sin(r), cos(p)*cos(r), 0d0, cos(r), -sin(r), 1d0, 0d0, 0d0], [3, 3])
  call qc_jacobian_from_euler(QC_EULER_INTRINSIC_ZYX, [y, p, r], J)
  call check_close(J, M, 1d-15, '3-2-1 matrix')
  rates = [0.1d0, -0.2d0, 0.3d0]
  call qc_angular_velocity_from_euler_rates(QC_EULER_INTRINSIC_ZYX, QC_FRAME_BODY, [y, p, r], rates, w)
  call check_close(w, matmul(M, rates), 1d-16, 'body rate = M rates')
  call qc_euler_rates_from_angular_velocity(QC_EULER_INTRINSIC_ZYX, QC_FRAME_BODY, [y, p, r], w, t)
  call check_close(t, rates, 1d-15, 'rates back')
  call qc_jacobian_to_euler(QC_EULER_INTRINSIC_ZYX, q, J)
  call check_close(matmul(J, M), reshape([1d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, 1d0], [3, 3]), 1d-14, &
                   'jacobian_to_euler = inverse')

  do k = 1, 4
    tb(:, k) = [0.1d0 * k, -0.2d0, 0.3d0 * k]
  end do
  call qc_from_euler_n(4_c_size_t, QC_EULER_EXTRINSIC_ZXZ, tb, qb)
  call qc_from_euler(QC_EULER_EXTRINSIC_ZXZ, tb(:, 3), one)
  call check(all(qb(:, 3) == one), 'from_euler_n column = single call')
  call qc_to_euler_n(4_c_size_t, QC_EULER_EXTRINSIC_ZXZ, qb, tb)
  call qc_to_euler(QC_EULER_EXTRINSIC_ZXZ, qb(:, 2), t)
  call check(all(tb(:, 2) == t), 'to_euler_n column = single call')
  call qc_matrix_from_euler_n(1_c_size_t, 0, tb(:, 1:1), R3)
  call qc_matrix_to_euler_n(1_c_size_t, 0, R3, tb(:, 1:1))
  call qc_from_euler(24, [y, p, r], q, stat=s)
  call check(s == QC_ERR_INVALID_ARGUMENT, 'unknown sequence: stat')
  call check_summary('euler')
end program test_euler

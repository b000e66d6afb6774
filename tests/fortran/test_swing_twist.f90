! SPDX-License-Identifier: MIT
! Swing-twist decomposition through module quatcalc: E_x(0.3) E_z(0.7) about z.
program test_swing_twist
  use quatcalc
  use checks
  implicit none
  real(c_double) :: s1(4), t1(4), q(4), sw(4), tw(4), qb(4, 1), sb(4, 1), tb(4, 1)

  call qc_from_axis_angle([1d0, 0d0, 0d0], 0.3d0, s1)
  call qc_from_axis_angle([0d0, 0d0, 1d0], 0.7d0, t1)
  call qc_compose(s1, t1, q)
  call qc_swing_twist(q, [0d0, 0d0, 2d0], sw, tw)
  call check_close(sw, s1, 3d-16, 'swing about x')
  call check_close(tw, t1, 3d-16, 'twist about z')
  qb(:, 1) = q
  call qc_swing_twist_n(1_c_size_t, qb, reshape([0d0, 0d0, 1d0], [3, 1]), sb, tb)
  call check(all(sb(:, 1) == sw) .and. all(tb(:, 1) == tw), 'batch')
  call check_summary('swing_twist')
end program test_swing_twist

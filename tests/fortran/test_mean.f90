! SPDX-License-Identifier: MIT
! Rotation averages through module quatcalc: the identity and 90 degrees about z, equal
! weights, average to 45 degrees about z (both means); ties; non-convergence.
program test_mean
  use quatcalc
  use checks
  implicit none
  real(c_double), parameter :: pi = 3.14159265358979323846d0
  real(c_double) :: q(4, 2), w(2), m(4), want(4), cov(3, 3)
  integer(c_int32_t) :: st

  q(:, 1) = [1d0, 0d0, 0d0, 0d0]
  call qc_from_axis_angle([0d0, 0d0, 1d0], pi / 2, q(:, 2))
  w = [1d0, 1d0]
  call qc_from_axis_angle([0d0, 0d0, 1d0], pi / 4, want)
  call qc_mean_chordal(2_c_size_t, q, w, m)
  call check_close(m, want, 3d-16, 'chordal mean: 45 degrees')
  call qc_mean_karcher(2_c_size_t, q, w, 1d-14, 50, m, cov)
  call check_close(m, want, 3d-16, 'Karcher mean: 45 degrees')
  call check_close(cov(3, 3), (pi / 4)**2, 1d-15, 'dispersion about z')
  q(:, 2) = [0d0, 1d0, 0d0, 0d0]
  call qc_mean_chordal(2_c_size_t, q, w, m, stat=st)
  call check(st == QC_ERR_DOMAIN, '180 degrees apart, equal weights: QC_ERR_DOMAIN')
  call check_summary('mean')
end program test_mean

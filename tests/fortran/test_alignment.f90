! SPDX-License-Identifier: MIT
! Rotations from vectors through module quatcalc: x to y is 90 degrees about z; Wahba on three
! exactly rotated pairs gives the rotation with zero loss; a single pair is not unique.
program test_alignment
  use quatcalc
  use checks
  implicit none
  real(c_double), parameter :: s2 = sqrt(0.5d0)
  real(c_double) :: q(4), a(3, 3), b(3, 3), w(3), loss, cov(3, 3), qb(4, 2)
  integer(c_int32_t) :: unique, st
  integer(c_size_t) :: fb, nb

  call qc_rotation_between_vectors([2d0, 0d0, 0d0], [0d0, 5d0, 0d0], q)
  call check_close(q, [s2, 0d0, 0d0, s2], 2d-16, 'x to y: 90 degrees about z')
  call qc_rotation_between_vectors_n(2_c_size_t, reshape([1d0, 0d0, 0d0, 0d0, 1d0, 0d0], [3, 2]), &
                                     reshape([0d0, 1d0, 0d0, 0d0, 0d0, 1d0], [3, 2]), qb)
  call check_close(qb(:, 1), q, 2d-16, 'batch')
  a = reshape([1d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, 1d0], [3, 3])
  b = reshape([0d0, 1d0, 0d0, -1d0, 0d0, 0d0, 0d0, 0d0, 1d0], [3, 3])   ! R_z(90) a
  w = [1d0, 2d0, 3d0]
  call qc_align_vectors(3_c_size_t, a, b, w, q, loss, cov, unique, fb, nb)
  call check_close(q, [s2, 0d0, 0d0, s2], 3d-16, 'Wahba: R_z(90)')
  call check(abs(loss) < 1d-30 .and. unique == 1 .and. fb == 3 .and. nb == 0, 'loss 0, unique')
  call check(cov(1, 1) > 0d0 .and. abs(cov(1, 2) - cov(2, 1)) < 1d-16, 'covariance symmetric')
  call qc_align_vectors(1_c_size_t, a(:, 1:1), b(:, 1:1), w(1:1), q, unique=unique)
  call check(unique == 0, 'single pair: not unique')
  call qc_align_vectors(1_c_size_t, a(:, 1:1), b(:, 1:1), w(1:1), q, cov=cov, stat=st)
  call check(st == QC_ERR_DOMAIN, 'single pair with covariance: QC_ERR_DOMAIN')
  call check_summary('alignment')
end program test_alignment

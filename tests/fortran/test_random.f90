! SPDX-License-Identifier: MIT
! Random rotations through module quatcalc: batches equal the single calls (element i does not
! depend on n), unit norm, Shoemake's map of given uniforms, the concentrated variant.
program test_random
  use quatcalc
  use checks
  implicit none
  real(c_double) :: qb(4, 5), q(4), mean(4), near(4, 3)
  integer :: k
  logical :: ok

  call qc_random_rotation_n(5_c_size_t, 42_c_int64_t, 100_c_int64_t, qb)
  ok = .true.
  do k = 1, 5
    call qc_random_rotation(42_c_int64_t, int(99 + k, c_int64_t), q)
    ok = ok .and. all(q == qb(:, k)) .and. abs(norm2(q) - 1d0) < 3d-16
  end do
  call check(ok, 'random_rotation_n = random_rotation(seed, first + i)')
  call qc_uniform_rotation([0d0, 0d0, 0d0], q)
  call check_close(q, [0d0, 0d0, 1d0, 0d0], 0d0, 'Shoemake at u = 0')
  call qc_uniform_rotation_n(1_c_size_t, reshape([1d0, 0.25d0, 0d0], [3, 1]), near(:, 1:1))
  call check_close(near(:, 1), [1d0, 0d0, 0d0, 0d0], 2d-16, 'Shoemake at u = (1, 1/4, 0)')
  mean = [0.5d0, 0.5d0, 0.5d0, 0.5d0]
  call qc_random_rotation_near(1_c_int64_t, 2_c_int64_t, mean, 0d0, q)
  call check(all(q == mean), 'sigma = 0: the mean')
  call qc_random_rotation_near_n(3_c_size_t, 1_c_int64_t, 0_c_int64_t, mean, 0.1d0, near)
  call qc_random_rotation_near(1_c_int64_t, 2_c_int64_t, mean, 0.1d0, q)
  call check(all(q == near(:, 3)), 'near_n = near')
  call check_summary('random')
end program test_random

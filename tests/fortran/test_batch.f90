! SPDX-License-Identifier: MIT
! Batch wrappers of module quatcalc: columns q(4, n), v(3, n), matrices M(3, 3, n); every
! qc_*_n result equals the single-element call on that column bit for bit (the header's
! promise), the broadcast forms (_1n, _n1, slerp with one eta) included.
program test_batch
  use quatcalc
  use checks
  implicit none
  integer, parameter :: n = 7
  integer(c_size_t), parameter :: nn = n
  real(c_double) :: q(4, n), p(4, n), v(3, n), eta(n), o4(4, n), o3(3, n), M(3, 3, n)
  real(c_double) :: Ja(3, 3, n), Jb(3, 3, n), r4(4), r3(3), R(3, 3), J1(3, 3), J2(3, 3)
  logical :: ok
  integer :: k

  do k = 1, n
    call qc_expmap([0.3d0 * k, -0.1d0 * k, 0.7d0], q(:, k))
    call qc_expmap([-0.2d0, 0.4d0, 0.1d0 * k], p(:, k))
    v(:, k) = [0.5d0 * k, -1d0, 0.25d0]
    eta(k) = -0.5d0 + 0.3d0 * k
  end do

  call qc_compose_1n(nn, q(:, 1), p, o4)
  ok = .true.
  do k = 1, n
    call qc_compose(q(:, 1), p(:, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'compose_1n = compose(q, p_k)')
  call qc_compose_n1(nn, q, p(:, 1), o4)
  ok = .true.
  do k = 1, n
    call qc_compose(q(:, k), p(:, 1), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'compose_n1 = compose(q_k, p)')
  call qc_inverse_n(nn, q, o4)
  ok = .true.
  do k = 1, n
    call qc_inverse(q(:, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'inverse_n')
  call qc_normalize_n(nn, 3d0 * q, o4)
  ok = .true.
  do k = 1, n
    call qc_normalize(3d0 * q(:, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'normalize_n')
  call qc_rotate_n(nn, q, v, o3)
  ok = .true.
  do k = 1, n
    call qc_rotate(q(:, k), v(:, k), r3)
    ok = ok .and. all(o3(:, k) == r3)
  end do
  call check(ok, 'rotate_n')
  call qc_rotate_inverse_n(nn, q, v, o3)
  ok = .true.
  do k = 1, n
    call qc_rotate_inverse(q(:, k), v(:, k), r3)
    ok = ok .and. all(o3(:, k) == r3)
  end do
  call check(ok, 'rotate_inverse_n')
  call qc_rotate_inverse_1n(nn, q(:, 2), v, o3)
  ok = .true.
  do k = 1, n
    call qc_rotate_inverse(q(:, 2), v(:, k), r3)
    ok = ok .and. all(o3(:, k) == r3)
  end do
  call check(ok, 'rotate_inverse_1n')
  call qc_expmap_n(nn, v, o4)
  ok = .true.
  do k = 1, n
    call qc_expmap(v(:, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'expmap_n')
  call qc_to_matrix_n(nn, q, M)
  call qc_from_matrix_n(nn, M, o4)
  ok = .true.
  do k = 1, n
    call qc_from_matrix(M(:, :, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'from_matrix_n (M(3,3,n) in math order both ways)')
  call qc_boxplus_n(nn, q, v, o4)
  ok = .true.
  do k = 1, n
    call qc_boxplus(q(:, k), v(:, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'boxplus_n')
  call qc_boxminus_n(nn, q, p, o3)
  ok = .true.
  do k = 1, n
    call qc_boxminus(q(:, k), p(:, k), r3)
    ok = ok .and. all(o3(:, k) == r3)
  end do
  call check(ok, 'boxminus_n')
  call qc_between_n(nn, q, p, o4)
  ok = .true.
  do k = 1, n
    call qc_between(q(:, k), p(:, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'between_n')
  call qc_slerp_n(nn, q, p, eta, o4)
  ok = .true.
  do k = 1, n
    call qc_slerp(q(:, k), p(:, k), eta(k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'slerp_n (eta per element, extrapolation included)')
  call qc_slerp_n_scalar(nn, q, p, 0.3d0, o4)
  ok = .true.
  do k = 1, n
    call qc_slerp(q(:, k), p(:, k), 0.3d0, r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'slerp_n_scalar')

  ! Jacobian batches: J(3, 3, n) in math order, either output may be omitted
  call qc_jacobian_compose_n(nn, q, p, Ja, Jb)
  ok = .true.
  do k = 1, n
    call qc_jacobian_compose(q(:, k), p(:, k), J1, J2)
    ok = ok .and. all(Ja(:, :, k) == J1) .and. all(Jb(:, :, k) == J2)
  end do
  call check(ok, 'jacobian_compose_n')
  call qc_jacobian_rotate_n(nn, q, v, Ja, Jb)
  ok = .true.
  do k = 1, n
    call qc_jacobian_rotate(q(:, k), v(:, k), J1, J2)
    ok = ok .and. all(Ja(:, :, k) == J1) .and. all(Jb(:, :, k) == J2)
  end do
  call check(ok, 'jacobian_rotate_n')
  call qc_jacobian_boxplus_n(nn, q, v, Jv=Jb)
  ok = .true.
  do k = 1, n
    call qc_jacobian_boxplus(q(:, k), v(:, k), J_v=J2)
    ok = ok .and. all(Jb(:, :, k) == J2)
  end do
  call check(ok, 'jacobian_boxplus_n (J_v only)')
  call qc_jacobian_boxminus_n(nn, q, p, Ja, Jb)
  ok = .true.
  do k = 1, n
    call qc_jacobian_boxminus(q(:, k), p(:, k), J1, J2)
    ok = ok .and. all(Ja(:, :, k) == J1) .and. all(Jb(:, :, k) == J2)
  end do
  call check(ok, 'jacobian_boxminus_n')
  call qc_to_matrix(q(:, 3), R)
  call check(all(M(:, :, 3) == R), 'to_matrix_n column = to_matrix')

  call check_summary('fortran batch')
end program test_batch

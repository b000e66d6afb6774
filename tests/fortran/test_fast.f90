! SPDX-License-Identifier: MIT
! The fast tier's wrappers (qc_fast_*): within a few u of the accurate calls, the batch forms
! equal to the single calls column by column, and the accurate tier's statuses.
program test_fast
  use quatcalc
  use checks
  implicit none
  integer, parameter :: n = 9
  integer(c_size_t), parameter :: nn = n
  real(c_double), parameter :: u = 2d0**(-53)
  real(c_double) :: q(4, n), p(4, n), v(3, n), o4(4, n), o3(3, n), M(3, 3, n)
  real(c_double) :: r4(4), a4(4), r3(3), a3(3), R(3, 3), A(3, 3), B(3, 3), C(3, 3)
  real(c_double) :: JN(3, 3, n), JM(3, 3, n)
  logical :: ok
  integer :: k
  integer(c_int32_t) :: st

  do k = 1, n
    call qc_expmap([0.3d0 * k, -0.1d0 * k, 0.7d0], q(:, k))
    call qc_expmap([-0.2d0, 0.4d0, 0.1d0 * k], p(:, k))
    v(:, k) = [0.5d0 * k, -1d0, 0.25d0]
  end do

  call qc_fast_compose(q(:, 1), p(:, 1), r4)
  call qc_compose(q(:, 1), p(:, 1), a4)
  call check_close(r4, a4, 4 * u, 'fast_compose ~ compose')
  call qc_fast_rotate(q(:, 2), v(:, 2), r3)
  call qc_rotate(q(:, 2), v(:, 2), a3)
  call check_close(r3, a3, 6 * u * norm2(v(:, 2)), 'fast_rotate ~ rotate')
  call qc_fast_to_matrix(q(:, 3), R)
  call qc_to_matrix(q(:, 3), A)
  call check_close(R, A, 4 * u, 'fast_to_matrix ~ to_matrix')

  call qc_fast_expmap(v(:, 5), r4)
  call qc_expmap(v(:, 5), a4)
  call check_close(r4, a4, 6 * u, 'fast_expmap ~ expmap')
  call qc_fast_logmap(q(:, 5), r3)
  call qc_logmap(q(:, 5), a3)
  call check_close(r3, a3, 6 * u * max(1d0, norm2(a3)), 'fast_logmap ~ logmap')
  call qc_fast_boxplus(q(:, 6), v(:, 6), r4)
  call qc_boxplus(q(:, 6), v(:, 6), a4)
  call check_close(r4, a4, 6 * u, 'fast_boxplus ~ boxplus')
  call qc_fast_boxminus(q(:, 7), p(:, 7), r3)
  call qc_boxminus(q(:, 7), p(:, 7), a3)
  call check_close(r3, a3, 7 * u * max(1d0, norm2(a3)), 'fast_boxminus ~ boxminus')
  call qc_fast_expmap_n(nn, v, o4)
  ok = .true.
  do k = 1, n
    call qc_fast_expmap(v(:, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'fast_expmap_n = fast_expmap')
  call qc_fast_boxminus_n(nn, q, p, o3)
  ok = .true.
  do k = 1, n
    call qc_fast_boxminus(q(:, k), p(:, k), r3)
    ok = ok .and. all(o3(:, k) == r3)
  end do
  call check(ok, 'fast_boxminus_n = fast_boxminus')
  call qc_fast_logmap([2d0, 0d0, 0d0, 0d0], r3, stat=st)
  call check(st == QC_ERR_NOT_UNIT, 'fast_logmap: QC_ERR_NOT_UNIT')

  call qc_fast_compose_n(nn, q, p, o4)
  ok = .true.
  do k = 1, n
    call qc_fast_compose(q(:, k), p(:, k), r4)
    ok = ok .and. all(o4(:, k) == r4)
  end do
  call check(ok, 'fast_compose_n = fast_compose')
  call qc_fast_rotate_1n(nn, q(:, 1), v, o3)
  ok = .true.
  do k = 1, n
    call qc_fast_rotate(q(:, 1), v(:, k), r3)
    ok = ok .and. all(o3(:, k) == r3)
  end do
  call check(ok, 'fast_rotate_1n = fast_rotate(q, v_k)')
  call qc_fast_to_matrix_n(nn, q, M)
  call qc_fast_to_matrix(q(:, 4), R)
  call check(all(M(:, :, 4) == R), 'fast_to_matrix_n column = fast_to_matrix')

  ! the value-and-Jacobian forms: within a few u of the accurate ones, batch = single
  call qc_fast_compose_j(q(:, 5), p(:, 5), r4, R, B)
  call qc_compose_j(q(:, 5), p(:, 5), a4, A, C)
  call check_close(r4, a4, 4 * u, 'fast_compose_j value ~ compose_j')
  call check_close(R, A, 4 * u, 'fast_compose_j J_q1 ~ compose_j')
  call check(all(B == C), 'fast_compose_j J_q2 = I')
  call qc_fast_rotate_j(q(:, 6), v(:, 6), r3, R, B)
  call qc_rotate_j(q(:, 6), v(:, 6), a3, A, C)
  call check_close(r3, a3, 6 * u * norm2(v(:, 6)), 'fast_rotate_j value ~ rotate_j')
  call check_close(R, A, 6 * u * norm2(v(:, 6)), 'fast_rotate_j J_q ~ rotate_j')
  call check_close(B, C, 4 * u, 'fast_rotate_j J_v ~ rotate_j')
  call qc_fast_rotate_j_n(nn, q, v, o3, J_q=JN, J_v=JM)
  call qc_fast_rotate_j(q(:, 7), v(:, 7), r3, R, B)
  call check(all(o3(:, 7) == r3) .and. all(JN(:, :, 7) == R) .and. all(JM(:, :, 7) == B), &
             'fast_rotate_j_n column = fast_rotate_j')
  call qc_fast_compose_j_n(nn, q, p, o4, J_q1=JN)
  call qc_fast_compose_j(q(:, 8), p(:, 8), r4, J_q1=R)
  call check(all(o4(:, 8) == r4) .and. all(JN(:, :, 8) == R), &
             'fast_compose_j_n column = fast_compose_j')
  call qc_fast_compose_j(q(:, 1), [2d0, 0d0, 0d0, 0d0], r4, stat=st)
  call check(st == QC_ERR_NOT_UNIT, 'fast_compose_j: QC_ERR_NOT_UNIT')
  call qc_fast_boxplus_j(q(:, 2), v(:, 2), r4, R, B)
  call qc_boxplus_j(q(:, 2), v(:, 2), a4, A, C)
  call check_close(r4, a4, 6 * u, 'fast_boxplus_j value ~ boxplus_j')
  call check_close(R, A, 8 * u, 'fast_boxplus_j J_q ~ boxplus_j')
  call check_close(B, C, 8 * u, 'fast_boxplus_j J_v ~ boxplus_j')
  call qc_fast_boxplus(q(:, 2), v(:, 2), a4)
  call check(all(r4 == a4), 'fast_boxplus_j value = fast_boxplus')
  call qc_fast_boxminus_j(q(:, 3), p(:, 3), r3, R, B)
  call qc_boxminus_j(q(:, 3), p(:, 3), a3, A, C)
  call check_close(r3, a3, 7 * u * max(1d0, norm2(a3)), 'fast_boxminus_j value ~ boxminus_j')
  call check_close(R, A, 8 * u, 'fast_boxminus_j J_q ~ boxminus_j')
  call check_close(B, C, 8 * u, 'fast_boxminus_j J_p ~ boxminus_j')
  call qc_fast_boxminus_j_n(nn, q, p, o3, J_p=JN)
  call qc_fast_boxminus_j(q(:, 4), p(:, 4), r3, J_p=R)
  call check(all(o3(:, 4) == r3) .and. all(JN(:, :, 4) == R), &
             'fast_boxminus_j_n column = fast_boxminus_j')
  call qc_fast_boxplus_j_n(nn, q, v, o4, J_q=JN, J_v=JM)
  call qc_fast_boxplus_j(q(:, 5), v(:, 5), r4, R, B)
  call check(all(o4(:, 5) == r4) .and. all(JN(:, :, 5) == R) .and. all(JM(:, :, 5) == B), &
             'fast_boxplus_j_n column = fast_boxplus_j')
  call qc_fast_boxminus_j(q(:, 1), [2d0, 0d0, 0d0, 0d0], r3, stat=st)
  call check(st == QC_ERR_NOT_UNIT, 'fast_boxminus_j: QC_ERR_NOT_UNIT')

  call qc_fast_rotate([2d0, 0d0, 0d0, 0d0], v(:, 1), r3, stat=st)
  call check(st == QC_ERR_NOT_UNIT, 'fast_rotate: QC_ERR_NOT_UNIT')

  call check_summary('fortran fast')
end program test_fast

! SPDX-License-Identifier: MIT
! Quaternion algebra, rotations and batches through module quatcalc: values derived by hand
! (eq. 3-17), matrices in math order M(i, j), error statuses and messages, stat=/errmsg=.
program test_algebra
  use quatcalc
  use checks
  implicit none
  real(c_double), parameter :: pi = 3.14159265358979323846d0, s2 = sqrt(0.5d0)
  real(c_double), parameter :: e1(4) = [1d0, 0d0, 0d0, 0d0], qi(4) = [0d0, 1d0, 0d0, 0d0]
  real(c_double), parameter :: qj(4) = [0d0, 0d0, 1d0, 0d0], qk(4) = [0d0, 0d0, 0d0, 1d0]
  real(c_double) :: q(4), r(4), v(3), w(3), x, R3(3, 3), qz(4), axis(3)
  real(c_double) :: qb(4, 5), pb(4, 5), ob(4, 5), Rb(3, 3, 5), vb(3, 5)
  integer(c_int32_t) :: s, flag
  integer(c_size_t) :: first_bad, n_bad
  character(len=:), allocatable :: msg, name
  character(len=16) :: vs
  integer :: k

  ! version, names, tolerances
  call check(qc_version_number() == QC_HEADER_VERSION_NUMBER, 'qc_version_number = header')
  write (vs, '(i0, ".", i0, ".", i0)') QC_VERSION_MAJOR, QC_VERSION_MINOR, QC_VERSION_PATCH
  call check(qc_version_string() == trim(vs), 'qc_version_string')
  name = qc_status_string(QC_ERR_NOT_UNIT)
  call check(name(1:15) == 'QC_ERR_NOT_UNIT', 'qc_status_string')
  call check(qc_status_string(12345_c_int32_t) == 'unknown status code', 'unknown status code')
  call check(qc_unit_tolerance() == 1d-5, 'qc_unit_tolerance')
  call check(qc_rotation_matrix_tolerance() == 1d-5, 'qc_rotation_matrix_tolerance')

  ! Hamilton product (eq. 3): i j = k, j k = i, k i = j, i i = -1
  call qc_compose(qi, qj, r)
  call check(all(r == qk), 'i j = k')
  call qc_compose(qj, qk, r)
  call check(all(r == qi), 'j k = i')
  call qc_compose(qk, qi, r)
  call check(all(r == qj), 'k i = j')
  call qc_compose(qi, qi, r)
  call check(all(r == [-1d0, 0d0, 0d0, 0d0]), 'i i = -1')

  call qc_inverse([1d0, 1d0, 0d0, 0d0], r)
  call check_close(r, [0.5d0, -0.5d0, 0d0, 0d0], 3d-16, 'inverse [1,1,0,0] (eq. 4)')
  call qc_conjugate([1d0, 2d0, 3d0, 4d0], r)
  call check(all(r == [1d0, -2d0, -3d0, -4d0]), 'conjugate')
  call qc_norm([1d0, 2d0, 2d0, 4d0], x)
  call check(x == 5d0, 'norm [1,2,2,4] = 5')
  call qc_normalize([1d0, 2d0, 2d0, 4d0], r)
  call check_close(r, [0.2d0, 0.4d0, 0.4d0, 0.8d0], 3d-16, 'normalize')
  call qc_dot([1d0, 2d0, 3d0, 4d0], [4d0, 3d0, 2d0, 1d0], x)
  call check(x == 20d0, 'dot')

  ! log / exp / pow on general quaternions (eq. 5-7)
  call qc_log(qi, r)
  call check_close(r, [0d0, pi / 2, 0d0, 0d0], 1d-15, 'log i = [0, pi/2, 0, 0]')
  call qc_log([-1d0, 0d0, 0d0, 0d0], r)
  call check_close(r, [0d0, pi, 0d0, 0d0], 1d-15, 'log -1: documented x-axis branch')
  call qc_exp([1d0, 0d0, 0d0, 0d0], r)
  call check_close(r, [exp(1d0), 0d0, 0d0, 0d0], 1d-15, 'exp [1,0,0,0] = e')
  call qc_exp([0d0, pi / 2, 0d0, 0d0], r)
  call check_close(r, qi, 3d-16, 'exp [0, pi/2, 0, 0] = i')
  call qc_pow(qi, 2d0, r)
  call check_close(r, [-1d0, 0d0, 0d0, 0d0], 1d-15, 'i^2 = -1')

  ! rotations: 90 degrees about z
  call qc_from_axis_angle([0d0, 0d0, 2d0], pi / 2, qz)
  call check_close(qz, [s2, 0d0, 0d0, s2], 3d-16, 'from_axis_angle (eq. 15)')
  call qc_expmap([0d0, 0d0, pi / 2], q)
  call check_close(q, qz, 3d-16, 'expmap = exp(v/2)')
  call qc_logmap(qz, v)
  call check_close(v, [0d0, 0d0, pi / 2], 1d-15, 'logmap')
  call qc_to_axis_angle(qz, axis, x)
  call check_close(axis, [0d0, 0d0, 1d0], 3d-16, 'to_axis_angle axis')
  call check_close(x, pi / 2, 1d-15, 'to_axis_angle angle')
  call qc_to_matrix(qz, R3)
  ! math order: R3(i, j) is row i, column j; R e_x = e_y
  call check_close(R3, reshape([0d0, 1d0, 0d0, -1d0, 0d0, 0d0, 0d0, 0d0, 1d0], [3, 3]), &
                   1d-15, 'to_matrix in math order (eq. 16)')
  call qc_from_matrix(R3, q)
  call check_close(q, qz, 3d-16, 'from_matrix')
  call qc_rotate(qz, [1d0, 0d0, 0d0], w)
  call check_close(w, [0d0, 1d0, 0d0], 1d-15, 'rotate x -> y (eq. 17)')
  call qc_rotate_inverse(qz, [0d0, 1d0, 0d0], w)
  call check_close(w, [1d0, 0d0, 0d0], 1d-15, 'rotate_inverse y -> x')
  call qc_angular_distance(e1, qz, x)
  call check_close(x, pi / 2, 1d-15, 'angular_distance')
  call qc_rotation_equal(qz, -qz, 0d0, flag)
  call check(flag == 1, 'rotation_equal q, -q')
  call qc_canonicalize(-qz, r)
  call check(all(r == qz), 'canonicalize')

  ! errors: status, message, outputs untouched; the wrapper returns them through stat=/errmsg=
  v = 7d0
  call qc_logmap([0.5d0, 0d0, 0d0, 0d0], v, stat=s, errmsg=msg)
  call check(s == QC_ERR_NOT_UNIT, 'logmap non-unit: QC_ERR_NOT_UNIT')
  call check(index(msg, 'qc_logmap') > 0, 'errmsg names the function')
  call check(index(qc_last_error_message(), 'qc_logmap') > 0, 'qc_last_error_message')
  call check(all(v == 7d0), 'output untouched on failure')
  call qc_inverse([0d0, 0d0, 0d0, 0d0], r, stat=s)
  call check(s == QC_ERR_ZERO_QUATERNION, 'inverse 0: QC_ERR_ZERO_QUATERNION')
  call qc_from_axis_angle([0d0, 0d0, 0d0], 1d0, r, stat=s)
  call check(s == QC_ERR_ZERO_AXIS, 'zero axis: QC_ERR_ZERO_AXIS')
  R3 = 0
  R3(1, 1) = 1; R3(2, 2) = 1; R3(3, 3) = -1
  call qc_from_matrix(R3, r, stat=s)
  call check(s == QC_ERR_NOT_ROTATION, 'reflection: QC_ERR_NOT_ROTATION')
  call qc_exp([1000d0, 0d0, 0d0, 0d0], r, stat=s)
  call check(s == QC_ERR_OVERFLOW, 'exp overflow: QC_ERR_OVERFLOW')
  call qc_rotation_equal(e1, e1, -1d0, flag, stat=s)
  call check(s == QC_ERR_INVALID_ARGUMENT, 'negative tolerance: QC_ERR_INVALID_ARGUMENT')
  call qc_compose(e1, e1, r, stat=s, errmsg=msg)
  call check(s == QC_OK .and. msg == '', 'success: QC_OK and empty errmsg')

  ! batches q(4, n), no copy: equal to the single calls; bad elements reported by index
  do k = 1, 5
    call qc_expmap([0.1d0 * k, -0.2d0, 0.3d0 * k], qb(:, k))
    call qc_expmap([0.3d0, 0.05d0 * k, -0.1d0], pb(:, k))
  end do
  call qc_compose_n(5_c_size_t, qb, pb, ob, first_bad, n_bad)
  call check(first_bad == 5 .and. n_bad == 0, 'compose_n: first_bad = n when none failed')
  do k = 1, 5
    call qc_compose(qb(:, k), pb(:, k), r)
    call check(all(ob(:, k) == r), 'compose_n column = compose')
  end do
  call qc_to_matrix_n(5_c_size_t, qb, Rb)
  call qc_to_matrix(qb(:, 3), R3)
  call check(all(Rb(:, :, 3) == R3), 'to_matrix_n: R(3,3,n) in math order')
  call qc_rotate_1n(5_c_size_t, qz, reshape([(1d0, 0d0, 0d0, k = 1, 5)], [3, 5]), vb)
  call check_close(vb(:, 4), [0d0, 1d0, 0d0], 1d-15, 'rotate_1n: one rotation, many vectors')
  qb(:, 2) = [0.5d0, 0d0, 0d0, 0d0]
  ob = 9d0
  call qc_compose_n(5_c_size_t, qb, pb, ob, first_bad, n_bad, stat=s)
  call check(s == QC_OK, 'compose_n accepts general quaternions')
  call qc_logmap_n(5_c_size_t, qb, vb, first_bad, n_bad, stat=s, errmsg=msg)
  call check(s == QC_ERR_NOT_UNIT .and. first_bad == 1 .and. n_bad == 1, &
             'logmap_n: status and 0-based index of the bad element')
  call check(index(msg, 'qc_logmap_n') > 0, 'logmap_n message')

  ! dispatch of the batch kernels
  name = qc_batch_dispatch_name()
  call qc_batch_dispatch_supported('portable', flag)
  call check(flag == 1, 'portable path supported')
  call qc_batch_set_dispatch('portable')
  call check(qc_batch_dispatch_name() == 'portable', 'set_dispatch portable')
  call qc_batch_set_dispatch('no-such-path', stat=s)
  call check(s == QC_ERR_INVALID_ARGUMENT, 'unknown path: QC_ERR_INVALID_ARGUMENT')
  call qc_batch_set_dispatch(name)
  call check(qc_batch_dispatch_name() == name, 'dispatch restored')

  ! main-program allocatables are not freed at exit: free them, or LeakSanitizer reports them
  if (allocated(msg)) deallocate(msg)
  if (allocated(name)) deallocate(name)
  call check_summary('fortran algebra')
end program test_algebra

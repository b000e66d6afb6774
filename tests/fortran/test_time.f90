! SPDX-License-Identifier: MIT
! Calculus over time through module quatcalc: trajectories (the handle in a derived type),
! integration of sampled and callback rates (a bind(c) procedure), differentiation of
! samples; values of constant-rate motions (closed form q(t) = Exp(omega t)), error statuses.
module time_rates
  use quatcalc
  implicit none
contains
  ! omega(t) = [0.3, 0, 0]: a constant body rate (closed form q(t) = q0 Exp(omega t))
  function constant_rate(t, user, omega) result(r) bind(c)
    real(c_double), value :: t
    type(c_ptr), value :: user
    real(c_double), intent(inout) :: omega(3)
    integer(c_int32_t) :: r
    omega = [0.3d0, 0d0, 0d0]
    r = QC_OK
    if (t < -1d0) r = 1_c_int32_t
  end function constant_rate

  ! omega(t) scaled by the real number user points to
  function scaled_rate(t, user, omega) result(r) bind(c)
    real(c_double), value :: t
    type(c_ptr), value :: user
    real(c_double), intent(inout) :: omega(3)
    integer(c_int32_t) :: r
    real(c_double), pointer :: k
    call c_f_pointer(user, k)
    omega = [0d0, 0d0, k]
    r = QC_OK
  end function scaled_rate

  function failing_rate(t, user, omega) result(r) bind(c)
    real(c_double), value :: t
    type(c_ptr), value :: user
    real(c_double), intent(inout) :: omega(3)
    integer(c_int32_t) :: r
    omega = 0
    r = 7_c_int32_t
  end function failing_rate
end module time_rates

program test_time
  use quatcalc
  use time_rates
  use checks
  implicit none
  real(c_double), parameter :: pi = 3.14159265358979323846d0
  real(c_double), parameter :: e1(4) = [1d0, 0d0, 0d0, 0d0]
  type(qc_trajectory) :: traj, bad
  real(c_double), target :: scale
  real(c_double) :: t(11), qs(4, 11), w(3, 11), q(4), om(3), al(3), ta, tb, ref(4), r(4)
  real(c_double) :: tm(3), qm(4, 3), wm(3, 3), J(3, 3, 4), Jq(3, 3)
  integer(c_int32_t) :: s, kind, policy
  integer(c_size_t) :: n, steps, first
  integer :: i

  ! keyframes of a constant rate omega = [0, 0, 1] rad/s: q_i = Exp(omega t_i)
  do i = 1, 11
    t(i) = 0.1d0 * (i - 1)
    call qc_expmap([0d0, 0d0, t(i)], qs(:, i))
  end do

  call qc_trajectory_create(t, qs, 11_c_size_t, QC_TRAJ_SLERP, traj)
  call check(c_associated(traj%ptr), 'trajectory_create gives a handle')
  call qc_trajectory_eval(traj, 0.55d0, q, om, al)
  call qc_expmap([0d0, 0d0, 0.55d0], ref)
  call check_close(q, ref, 1d-15, 'SLERP through Exp(omega t) is Exp(omega t)')
  call check_close(om, [0d0, 0d0, 1d0], 1d-13, 'SLERP: omega between keyframes')
  call check_close(al, [0d0, 0d0, 0d0], 1d-12, 'SLERP: alpha = 0')
  call qc_trajectory_eval(traj, 0.3d0, q=q)                ! the other outputs not wanted
  call check_close(q, qs(:, 4), 1d-15, 'eval at a keyframe')
  call qc_trajectory_range(traj, ta, tb)
  call check(ta == 0d0 .and. tb == t(11), 'trajectory_range')
  call qc_trajectory_sample_count(traj, n)
  call check(n == 11, 'trajectory_sample_count')
  call qc_trajectory_info(traj, kind, policy)
  call check(kind == QC_TRAJ_SLERP .and. policy == QC_RANGE_ERROR, 'trajectory_info')
  tm = [0.05d0, 0.5d0, 0.95d0]
  call qc_trajectory_eval_many(traj, tm, 3_c_size_t, qm, wm)
  do i = 1, 3
    call qc_expmap([0d0, 0d0, tm(i)], ref)
    call check_close(qm(:, i), ref, 1d-15, 'eval_many q(4, m)')
  end do
  call qc_trajectory_eval(traj, 2d0, q, stat=s)
  call check(s == QC_ERR_OUT_OF_RANGE, 'outside the range: QC_ERR_OUT_OF_RANGE')
  call qc_trajectory_control_jacobians(traj, 0.5d0, first, J, stat=s)
  call check(s == QC_ERR_INVALID_ARGUMENT, 'control_jacobians of a SLERP: invalid')
  call qc_trajectory_destroy(traj)
  call check(.not. c_associated(traj%ptr), 'trajectory_destroy nulls the handle')
  call qc_trajectory_destroy(traj)                           ! NULL: a no-op

  ! B-spline of equal controls: q(t) is that control, and moving every control by the same d
  ! moves q(t) by d, so the four control Jacobians sum to I (chain rule, eq. 83-85)
  qm = reshape([(e1, i = 1, 3)], [4, 3])
  call qc_trajectory_create_ex(t, reshape([(e1, i = 1, 11)], [4, 11]), 11_c_size_t, &
                               QC_TRAJ_BSPLINE, QC_RANGE_CLAMP, traj)
  call qc_trajectory_control_jacobians(traj, 0.55d0, first, J)
  call check(first >= 0 .and. first <= 7, 'control_jacobians: first control index')
  Jq = J(:, :, 1) + J(:, :, 2) + J(:, :, 3) + J(:, :, 4)
  call check_close(Jq, reshape([1d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, 1d0], [3, 3]), 1d-14, &
                   'control_jacobians sum to I for equal controls')
  call qc_trajectory_info(traj, policy=policy)
  call check(policy == QC_RANGE_CLAMP, 'create_ex policy')
  call qc_trajectory_destroy(traj)

  bad%ptr = c_null_ptr
  call qc_trajectory_create(t([2, 1, 3]), qs, 3_c_size_t, QC_TRAJ_SLERP, bad, stat=s)
  call check(s == QC_ERR_UNSORTED .and. .not. c_associated(bad%ptr), &
             'unsorted times: QC_ERR_UNSORTED, no handle')
  call qc_trajectory_create(t, qs, 11_c_size_t, 99_c_int32_t, bad, stat=s)
  call check(s == QC_ERR_INVALID_ARGUMENT, 'unknown kind: QC_ERR_INVALID_ARGUMENT')

  ! integration of sampled rates: constant omega gives Exp(omega t) for every method
  w = 0
  w(3, :) = 1d0
  call qc_integrate_samples(t, w, 11_c_size_t, e1, QC_INTEGRATE_CONING, qs)
  call qc_expmap([0d0, 0d0, 1d0], ref)
  call check_close(qs(:, 11), ref, 1d-14, 'integrate_samples: constant rate')
  call qc_integrate_step(e1, [0d0, 0d0, 1d0], [0d0, 0d0, 1d0], 0.5d0, QC_INTEGRATE_ZOH, q, &
                         J_q0=Jq)
  call qc_expmap([0d0, 0d0, 0.5d0], ref)
  call check_close(q, ref, 1d-15, 'integrate_step ZOH')
  call qc_integrate_step(e1, [0d0, 0d0, 1d0], [0d0, 0d0, 1d0], 0.5d0, &
                         QC_INTEGRATE_MAGNUS4, q, stat=s)
  call check(s == QC_ERR_INVALID_ARGUMENT, 'integrate_step MAGNUS4: invalid')

  ! integration of a callback (bind(c) procedure), fixed steps and adaptive
  call qc_integrate_rate_fn(constant_rate, c_null_ptr, e1, 0d0, 2d0, 10_c_size_t, 0d0, q, steps)
  call qc_expmap([0.6d0, 0d0, 0d0], ref)
  call check_close(q, ref, 1d-14, 'integrate_rate_fn: Exp(omega T)')
  call check(steps == 10, 'integrate_rate_fn: steps taken')
  scale = 0.25d0
  call qc_integrate_rate_fn(scaled_rate, c_loc(scale), e1, 0d0, 4d0, 0_c_size_t, 1d-10, q, &
                            steps)
  call qc_expmap([0d0, 0d0, 1d0], ref)
  call check_close(q, ref, 1d-9, 'integrate_rate_fn: user data, adaptive')
  r = 3d0
  call qc_integrate_rate_fn(failing_rate, c_null_ptr, e1, 0d0, 1d0, 4_c_size_t, 0d0, r, stat=s)
  call check(s == QC_ERR_CALLBACK .and. all(r == 3d0), &
             'callback returning non-zero: QC_ERR_CALLBACK, q1 untouched')

  ! differentiation of samples: constant rate [0, 0, 1] back from the keyframes
  do i = 1, 11
    call qc_expmap([0d0, 0d0, t(i)], qs(:, i))
  end do
  call qc_angular_velocity(t, qs, 11_c_size_t, QC_DIFF_CENTRAL, QC_FRAME_BODY, w)
  call check_close(w(:, 6), [0d0, 0d0, 1d0], 1d-12, 'angular_velocity (central)')
  call qc_angular_velocity(t, qs, 11_c_size_t, QC_DIFF_FORWARD, QC_FRAME_WORLD, w)
  call check_close(w(:, 1), [0d0, 0d0, 1d0], 1d-12, 'angular_velocity (forward, world)')
  call qc_angular_acceleration(t, qs, 11_c_size_t, QC_DIFF_CENTRAL, QC_FRAME_BODY, w)
  call check_close(w(:, 6), [0d0, 0d0, 0d0], 1d-10, 'angular_acceleration of a constant rate')
  call qc_angular_velocity(t, qs, 1_c_size_t, QC_DIFF_CENTRAL, QC_FRAME_BODY, w, stat=s)
  call check(s == QC_ERR_TOO_FEW_SAMPLES, 'one sample: QC_ERR_TOO_FEW_SAMPLES')

  call check_summary('fortran time')
end program test_time

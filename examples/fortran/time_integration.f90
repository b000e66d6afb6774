! SPDX-License-Identifier: MIT
! Calculus over time in Fortran (as examples/time_integration.c): integrate the body rates of
! a coning motion (half-angle 10 degrees, 1 Hz, 10 s, 100 Hz) with every method, differentiate
! the attitude back, and print the final attitude error per method; then integrate the same
! rate given as a bind(c) callback, and interpolate the result with a trajectory handle.
module coning
  use quatcalc
  implicit none
  real(c_double), parameter :: pi = 3.14159265358979323846d0
  real(c_double), parameter :: beta = 10 * pi / 180, om = 2 * pi
contains
  ! body rate of q(t) = Exp(beta [cos Wt, sin Wt, 0]) (worked out by hand, as the C example)
  function coning_rate(t, user, omega) result(r) bind(c)
    real(c_double), value :: t
    type(c_ptr), value :: user
    real(c_double), intent(inout) :: omega(3)
    integer(c_int32_t) :: r
    omega = [-om * sin(beta) * sin(om * t), om * sin(beta) * cos(om * t), -om * (1 - cos(beta))]
    r = QC_OK
  end function coning_rate
end module coning

program time_integration
  use quatcalc
  use coning
  implicit none
  integer, parameter :: n = 1001
  real(c_double) :: t(n), w(3, n), truth(4, n), q(4, n), wd(3, n), err, q1(4), qi(4), wi(3)
  integer(c_int32_t) :: m, dummy
  integer(c_size_t) :: steps
  type(qc_trajectory) :: traj
  character(len=12), parameter :: names(0:3) = [character(len=12) :: 'ZOH', 'trapezoid', &
                                                'coning', 'Magnus-4']
  integer :: i

  do i = 1, n
    t(i) = (i - 1) / 100d0
    truth(:, i) = [cos(beta / 2), sin(beta / 2) * cos(om * t(i)), sin(beta / 2) * sin(om * t(i)), 0d0]
    dummy = coning_rate(t(i), c_null_ptr, w(:, i))
  end do
  do m = 0, 3
    call qc_integrate_samples(t, w, int(n, c_size_t), truth(:, 1), m, q)
    call qc_angular_distance(q(:, n), truth(:, n), err)
    print '(a12, a, es10.3, a)', names(m), ': attitude error after 10 s = ', err, ' rad'
  end do
  call qc_angular_velocity(t, q, int(n, c_size_t), QC_DIFF_FOURTH, QC_FRAME_BODY, wd)
  print '(a, es10.3)', 'rate differentiated back, max error: ', maxval(abs(wd(:, 3:n-2) - w(:, 3:n-2)))
  call qc_integrate_rate_fn(coning_rate, c_null_ptr, truth(:, 1), 0d0, 10d0, 0_c_size_t, &
                            1d-10, q1, steps)
  call qc_angular_distance(q1, truth(:, n), err)
  print '(a, i0, a, es10.3, a)', 'callback, adaptive: ', steps, ' steps, error ', err, ' rad'
  call qc_trajectory_create(t, q, int(n, c_size_t), QC_TRAJ_CUBIC_C2, traj)
  call qc_trajectory_eval(traj, 2.505d0, qi, wi)
  print '(a, 4f10.6)', 'C2 spline at t = 2.505: q =', qi
  call qc_trajectory_destroy(traj)
end program time_integration

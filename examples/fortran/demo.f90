! SPDX-License-Identifier: MIT
! quatcalc demo in Fortran (as examples/demo.c): compose two rotations, rotate a vector, go to
! the tangent space and back, and show an error with stat=/errmsg=.
! Build: part of the CMake build (build/examples/fortran/demo), or against an installed library:
!   gfortran demo.f90 $(pkg-config --cflags --libs quatcalc-fortran)
program demo
  use quatcalc
  implicit none
  real(c_double), parameter :: pi = 3.14159265358979323846d0
  real(c_double) :: qz(4), qx(4), q(4), v(3), r(3), back(4), R3(3, 3)
  integer(c_int32_t) :: s
  character(len=:), allocatable :: msg

  print '(a, a)', 'quatcalc ', qc_version_string()
  call qc_from_axis_angle([0d0, 0d0, 1d0], pi / 2, qz)
  call qc_from_axis_angle([1d0, 0d0, 0d0], pi / 2, qx)
  call qc_compose(qz, qx, q)                 ! first 90 degrees about x, then about z
  print '(a, 4f10.6)', 'q = qz qx        =', q
  call qc_rotate(q, [1d0, 0d0, 0d0], r)
  print '(a, 3f10.6)', 'R(q) [1, 0, 0]   =', r
  call qc_to_matrix(q, R3)                   ! R3(i, j): row i, column j
  print '(a, 3f10.6)', 'R(q) row 1       =', R3(1, :)
  call qc_logmap(q, v)
  print '(a, 3f10.6, a, f10.6, a)', 'Log(q)           =', v, '  (angle', norm2(v), ' rad)'
  call qc_expmap(v, back)
  print '(a, 4f10.6)', 'Exp(Log(q))      =', back
  call qc_logmap([0.5d0, 0d0, 0d0, 0d0], v, stat=s, errmsg=msg)
  print '(a, i0)', 'qc_logmap([0.5, 0, 0, 0]) -> status ', s
  print '(a, a)', '  message: ', msg
  if (allocated(msg)) deallocate(msg)   ! main-program allocatables are not freed at exit
end program demo

! SPDX-License-Identifier: MIT
! Consumers (4) and (5): a Fortran program using module quatcalc of an installed quatcalc, built
! by CMake (CMakeLists.txt: find_package(quatcalc COMPONENTS fortran)) and by make with
! pkg-config (Makefile: quatcalc-fortran.pc).
program consumer
  use quatcalc
  implicit none
  real(c_double), parameter :: half_pi = 1.5707963267948966d0
  real(c_double) :: q(4), r(3), v(3)
  integer(c_int32_t) :: s
  character(len=:), allocatable :: msg

  if (qc_version_number() /= QC_HEADER_VERSION_NUMBER) error stop 'module and library versions differ'
  call qc_expmap([0d0, 0d0, half_pi], q)    ! 90 degrees about z
  call qc_rotate(q, [1d0, 0d0, 0d0], r)     ! R_z(90 deg) x = y
  if (any(abs(r - [0d0, 1d0, 0d0]) > 1d-15)) error stop 'wrong rotation'
  call qc_logmap([0.5d0, 0d0, 0d0, 0d0], v, stat=s, errmsg=msg)
  if (s /= QC_ERR_NOT_UNIT .or. len(msg) == 0) error stop 'no error for a non-unit quaternion'
  deallocate(msg)
  print '(a, a, a)', 'fortran consumer: quatcalc ', qc_version_string(), ' OK'
end program consumer

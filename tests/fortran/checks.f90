! SPDX-License-Identifier: MIT
! Minimal assertion helpers of the Fortran tests: each check counts, a failure prints its label,
! check_summary prints "<name>: N passed, N failed" and stops with status 1 on any failure.
module checks
  use, intrinsic :: iso_c_binding, only: c_double
  implicit none
  private
  public :: check, check_close, check_summary
  integer :: n_pass = 0, n_fail = 0
  interface check_close
    module procedure check_close_0, check_close_1, check_close_2
  end interface
contains
  subroutine check(ok, label)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: label
    if (ok) then
      n_pass = n_pass + 1
    else
      n_fail = n_fail + 1
      print '(a)', 'FAILED: ' // label
    end if
  end subroutine check

  ! |a - b| <= tol, elementwise
  subroutine check_close_0(a, b, tol, label)
    real(c_double), intent(in) :: a, b, tol
    character(len=*), intent(in) :: label
    call check(abs(a - b) <= tol, label)
    if (abs(a - b) > tol) print '(a, 2es25.16)', '  got, expected:', a, b
  end subroutine check_close_0

  subroutine check_close_1(a, b, tol, label)
    real(c_double), intent(in) :: a(:), b(:), tol
    character(len=*), intent(in) :: label
    call check(size(a) == size(b) .and. all(abs(a - b) <= tol), label)
    if (.not. all(abs(a - b) <= tol)) print '(a, *(es12.4))', '  got:', a
  end subroutine check_close_1

  subroutine check_close_2(a, b, tol, label)
    real(c_double), intent(in) :: a(:,:), b(:,:), tol
    character(len=*), intent(in) :: label
    call check(all(shape(a) == shape(b)) .and. all(abs(a - b) <= tol), label)
    if (.not. all(abs(a - b) <= tol)) print '(a, *(es12.4))', '  got:', a
  end subroutine check_close_2

  subroutine check_summary(name)
    character(len=*), intent(in) :: name
    print '(a, ": ", i0, " passed, ", i0, " failed")', name, n_pass, n_fail
    if (n_fail > 0) error stop 1
  end subroutine check_summary
end module checks

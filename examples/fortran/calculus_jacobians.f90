! SPDX-License-Identifier: MIT
! Calculus with Jacobians in Fortran (as examples/calculus_jacobians.c): Gauss-Newton fit of an
! attitude to direction measurements with the right perturbation q (+) d (eq. 32), the
! residual Jacobians from qc_rotate_j (matrices in math order), and the chain rule (eq. 83-85).
program calculus_jacobians
  use quatcalc
  implicit none
  real(c_double) :: refs(3, 3), meas(3, 3), q_true(4), q(4), e(3), Jq(3, 3), H(3, 3), g(3)
  real(c_double) :: d(3), angle, q2(4), a(4), Jb(3, 3), Ji(3, 3), Jc(3, 3)
  integer :: it, k

  refs = reshape([1d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0.6d0, 0d0, 0.8d0], [3, 3])   ! columns r_k
  call qc_expmap([0.3d0, -0.2d0, 0.5d0], q_true)
  do k = 1, 3
    call qc_rotate(q_true, refs(:, k), meas(:, k))
  end do
  q = [1d0, 0d0, 0d0, 0d0]
  do it = 1, 5
    H = 0
    g = 0
    do k = 1, 3
      call qc_rotate_j(q, refs(:, k), e, J_q=Jq)        ! value and Jacobian, J_v not wanted
      e = e - meas(:, k)
      H = H + matmul(transpose(Jq), Jq)
      g = g - matmul(transpose(Jq), e)
    end do
    d = solve3(H, g)
    call qc_boxplus(q, d, q)
    call qc_angular_distance(q, q_true, angle)
    print '(a, i0, a, es10.3, a, es10.3, a)', 'iteration ', it, ': |d| = ', norm2(d), &
        ' rad, error to the truth = ', angle, ' rad'
  end do
  ! chain rule: J(q1^-1 q2 wrt q1) = J(a q2 wrt a) J(q1^-1 wrt q1), a = q1^-1
  call qc_expmap([-0.4d0, 0.1d0, 0.9d0], q2)
  call qc_inverse(q, a)
  call qc_jacobian_between(q, q2, J_q1=Jb)
  call qc_jacobian_inverse(q, Ji)
  call qc_jacobian_compose(a, q2, J_q1=Jc)
  print '(a, es8.1)', 'chain rule (eq. 83-85): max |J_between - J_compose J_inverse| = ', &
      maxval(abs(Jb - matmul(Jc, Ji)))
contains
  function solve3(A, b) result(x)     ! Cramer's rule for the 3x3 normal equations
    real(c_double), intent(in) :: A(3, 3), b(3)
    real(c_double) :: x(3), M(3, 3)
    integer :: i
    do i = 1, 3
      M = A
      M(:, i) = b
      x(i) = det3(M) / det3(A)
    end do
  end function solve3
  function det3(M) result(r)
    real(c_double), intent(in) :: M(3, 3)
    real(c_double) :: r
    r = M(1, 1) * (M(2, 2) * M(3, 3) - M(2, 3) * M(3, 2)) - M(1, 2) * (M(2, 1) * M(3, 3) - &
        M(2, 3) * M(3, 1)) + M(1, 3) * (M(2, 1) * M(3, 2) - M(2, 2) * M(3, 1))
  end function det3
end program calculus_jacobians

! SPDX-License-Identifier: MIT
! Rodrigues parameters through module quatcalc: 90 degrees about z has MRP tan(pi/8) e_z and
! Gibbs vector e_z; shadow set; Jacobians inverse of each other; kinematics; 180 degrees.
program test_rodrigues
  use quatcalc
  use checks
  implicit none
  real(c_double), parameter :: pi = 3.14159265358979323846d0
  real(c_double) :: q(4), s(3), sh(3), g(3), back(4), J(3, 3), Jf(3, 3), sd(3), w(3)
  real(c_double) :: qb(4, 2), sb(3, 2)
  integer(c_int32_t) :: st

  call qc_from_axis_angle([0d0, 0d0, 1d0], pi / 2, q)
  call qc_to_mrp(q, QC_MRP_SHORTEST, s)
  call check_close(s, [0d0, 0d0, tan(pi / 8)], 2d-16, 'MRP of 90 deg about z')
  call qc_mrp_shadow(s, sh)
  call check_close(sh, [0d0, 0d0, -1d0 / tan(pi / 8)], 1d-15, 'shadow')
  call qc_to_mrp(-q, QC_MRP_AS_GIVEN, g)
  call check_close(g, sh, 1d-15, 'as given, q0 < 0: the shadow')
  call qc_from_mrp(s, back)
  call check_close(back, q, 2d-16, 'from_mrp')
  call qc_to_gibbs(q, g)
  call check_close(g, [0d0, 0d0, 1d0], 2d-16, 'Gibbs of 90 deg: tan(pi/4) e_z')
  call qc_from_gibbs(g, back)
  call check_close(back, q, 2d-16, 'from_gibbs')
  call qc_to_gibbs([0d0, 1d0, 0d0, 0d0], g, stat=st)
  call check(st == QC_ERR_DOMAIN, '180 degrees: QC_ERR_DOMAIN')
  call qc_jacobian_to_mrp(q, QC_MRP_SHORTEST, J)
  call qc_jacobian_from_mrp(s, Jf)
  call check_close(matmul(J, Jf), reshape([1d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, 1d0], [3, 3]), &
                   1d-15, 'Jacobians inverse of each other')
  call qc_mrp_rate_from_body_rate(s, [0.1d0, 0.2d0, 0.3d0], sd)
  call check_close(sd, matmul(J, [0.1d0, 0.2d0, 0.3d0]), 1d-16, 'MRP rate = J omega')
  call qc_body_rate_from_mrp_rate(s, sd, w)
  call check_close(w, [0.1d0, 0.2d0, 0.3d0], 1d-15, 'body rate back')
  qb(:, 1) = q
  qb(:, 2) = [1d0, 0d0, 0d0, 0d0]
  call qc_to_mrp_n(2_c_size_t, qb, QC_MRP_SHORTEST, sb)
  call check(all(sb(:, 1) == s), 'to_mrp_n')
  call qc_from_mrp_n(2_c_size_t, sb, qb)
  call qc_mrp_shadow_n(1_c_size_t, sb(:, 1:1), sb(:, 2:2))
  call qc_to_gibbs_n(2_c_size_t, qb, sb)
  call qc_from_gibbs_n(2_c_size_t, sb, qb)
  call check_close(qb(:, 2), [1d0, 0d0, 0d0, 0d0], 0d0, 'batches: identity')
  call check_summary('rodrigues')
end program test_rodrigues

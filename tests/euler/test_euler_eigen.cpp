// SPDX-License-Identifier: MIT
// docs/conventions.md's Eigen row: Eigen's R.eulerAngles(a0, a1, a2) is quatcalc's intrinsic
// sequence of those axes (R = AngleAxis(e0, a0) AngleAxis(e1, a1) AngleAxis(e2, a2)), with
// Eigen's ranges ([0, pi] for the first angle, so the angles themselves may differ from
// qc_to_euler's while the rotation is the same). Checked for all 12 axis sequences.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
// (Check's macros after the C++ standard headers, which they would break)
#include <check.h>

#include "check_main.h"
#include "quatcalc.h"

static const int kAxes[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                 {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};

START_TEST(test_eigen_euler_angles) {
    std::srand(7);
    for (int code = 0; code < 12; ++code)
        for (int k = 0; k < 200; ++k) {
            Eigen::Quaterniond e = Eigen::Quaterniond::UnitRandom();
            const Eigen::Matrix3d R = e.toRotationMatrix();
            const Eigen::Vector3d ea =
                R.eulerAngles(kAxes[code][0], kAxes[code][1], kAxes[code][2]);
            const double t[3] = {ea[0], ea[1], ea[2]};
            double q[4], u[3], p[4];
            ck_assert_int_eq(qc_from_euler(code, t, q), QC_OK);
            // Eigen's coeffs() are x, y, z, w
            const double d1 = std::fabs(q[0] - e.w()) + std::fabs(q[1] - e.x()) +
                              std::fabs(q[2] - e.y()) + std::fabs(q[3] - e.z());
            const double d2 = std::fabs(q[0] + e.w()) + std::fabs(q[1] + e.x()) +
                              std::fabs(q[2] + e.y()) + std::fabs(q[3] + e.z());
            ck_assert_msg(std::fmin(d1, d2) < 1e-12,
                          "code %d: Eigen's eulerAngles is not this sequence", code);
            // and qc_to_euler's angles give Eigen's rotation back through AngleAxis products
            ck_assert_int_eq(qc_to_euler(code, q, u, nullptr), QC_OK);
            const Eigen::Quaterniond f =
                Eigen::AngleAxisd(u[0], Eigen::Vector3d::Unit(kAxes[code][0])) *
                Eigen::AngleAxisd(u[1], Eigen::Vector3d::Unit(kAxes[code][1])) *
                Eigen::AngleAxisd(u[2], Eigen::Vector3d::Unit(kAxes[code][2]));
            p[0] = f.w(), p[1] = f.x(), p[2] = f.y(), p[3] = f.z();
            const double d3 = std::fmin(std::fabs(p[0] - q[0]) + std::fabs(p[1] - q[1]) +
                                            std::fabs(p[2] - q[2]) + std::fabs(p[3] - q[3]),
                                        std::fabs(p[0] + q[0]) + std::fabs(p[1] + q[1]) +
                                            std::fabs(p[2] + q[2]) + std::fabs(p[3] + q[3]));
            ck_assert(d3 < 1e-14);
        }
}
END_TEST

int main() {
    Suite* s = suite_create("euler_eigen");
    TCase* tc = tcase_create("eigen");
    tcase_add_test(tc, test_eigen_euler_angles);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}

/* SPDX-License-Identifier: MIT */
/*
 * quatcalc.h -- quaternion and SO(3) calculus behind a stable C ABI.
 *
 * The mathematics is that of S. M. Persson, "Quaternion Calculus Notes" (2013); equation
 * numbers below ("eq. N") are that document's. docs/conventions.md repeats the conventions
 * with conversion tables to other libraries.
 *
 * ------------------------------------------------------------------------------------------
 * Conventions (part of the ABI; they never change)
 * ------------------------------------------------------------------------------------------
 *   quaternion   double[4] in the order w, x, y, z (scalar first, eq. 1), no padding.
 *   vector       double[3]; a rotation vector is v = theta u (angle in radians times unit axis).
 *   matrix       3x3 as double[9], row-major: R[3*i + j] is row i, column j.
 *   product      Hamilton (eq. 3).
 *   rotation     active, right-handed: R(q) v = q v q^-1 (eq. 16-17).
 *   Exp / Log    Exp(v) = exp(v/2) = [cos(theta/2), sin(theta/2) u]; Log is its inverse on the
 *                shortest branch (theta in [0, pi]).
 *   (+) and (-)  q (+) v = q Exp(v) (body / right perturbation, eq. 32);
 *                q (-) p = Log(p^-1 q) (eq. 33).
 *   Jacobians    eq. 67: f(q (+) d) (-) f(q) = J d + O(|d|^2); plain differences for
 *                vector-valued f. 3x3 Jacobians are row-major double[9].
 *
 * Unit quaternions are the double cover of SO(3): q and -q are the same rotation, and every
 * function whose result is a rotation or a rotation difference gives the same answer for both
 * (up to the sign of a quaternion result).
 *
 * ------------------------------------------------------------------------------------------
 * Error model
 * ------------------------------------------------------------------------------------------
 * Every computing function returns a qc_status: QC_OK (0) on success, a negative QC_ERR_* code
 * otherwise. On failure no output is written (outputs keep their previous contents), the
 * calling thread's qc_last_error_message() names the argument and the value at fault, and
 * nothing is printed. No C++ exception crosses this interface and nothing aborts.
 * A successful call leaves qc_last_error_message() as it was.
 *
 * Checks every function makes, in this order:
 *   - a NULL pointer argument                         -> QC_ERR_NULL_POINTER
 *   - a NaN or infinite input component               -> QC_ERR_NOT_FINITE
 *   - then the function's own domain checks (zero quaternion, non-unit, ...), listed at it.
 * A result that is not representable (overflow) gives QC_ERR_OVERFLOW: a success status
 * always comes with finite outputs.
 *
 * Unit quaternions: functions that need a rotation accept q with | |q| - 1 | <=
 * qc_unit_tolerance() and return exactly what they return for q/|q| (up to rounding);
 * anything further from the unit sphere is QC_ERR_NOT_UNIT.
 *
 * Aliasing: for every function an output array may be the same memory as an input array
 * (in-place use), e.g. qc_compose(q, p, q).
 *
 * Thread safety: every function is reentrant and thread-safe; error messages are per thread.
 */
#ifndef QUATCALC_H
#define QUATCALC_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Symbol visibility: the library is built with hidden visibility; only what is marked here is
 * exported. QC_API is an object-like macro (no function-like macros in this header). */
#if defined(_WIN32)
#  if defined(QC_BUILDING_LIBRARY)
#    define QC_API __declspec(dllexport)
#  else
#    define QC_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define QC_API __attribute__((visibility("default")))
#else
#  define QC_API
#endif

/* ==========================================================================================
 * Version
 * ========================================================================================== */

#define QC_VERSION_MAJOR 1
#define QC_VERSION_MINOR 0
#define QC_VERSION_PATCH 0
/* MAJOR * 10000 + MINOR * 100 + PATCH. The ABI major version is also the SONAME's number. */
#define QC_VERSION_NUMBER 10000
#define QC_VERSION_STRING "1.0.0"

/* The version of the library loaded at run time, in QC_VERSION_NUMBER's encoding. Compare it
 * with QC_VERSION_NUMBER to detect a header/library mismatch. Never fails. */
QC_API uint32_t qc_version_number(void);

/* The version of the library loaded at run time as "MAJOR.MINOR.PATCH" (static storage). */
QC_API const char *qc_version_string(void);

/* ==========================================================================================
 * Status codes
 * ========================================================================================== */

typedef int32_t qc_status;

#define QC_OK                   0   /* success                                               */
#define QC_ERR_NULL_POINTER    (-1) /* a required pointer argument is NULL                   */
#define QC_ERR_NOT_FINITE      (-2) /* an input component is NaN or infinite                 */
#define QC_ERR_ZERO_QUATERNION (-3) /* the zero quaternion where it has no inverse/log/norm  */
#define QC_ERR_NOT_UNIT        (-4) /* | |q| - 1 | > qc_unit_tolerance() where a rotation is needed */
#define QC_ERR_ZERO_AXIS       (-5) /* an axis of zero length                                */
#define QC_ERR_NOT_ROTATION    (-6) /* a matrix that is not a rotation (see qc_from_matrix)  */
#define QC_ERR_OVERFLOW        (-7) /* the result is not representable as finite doubles     */
#define QC_ERR_INVALID_ARGUMENT (-8) /* an argument outside its documented set (an unknown
                                        kind or method, no output requested, ...)           */
#define QC_ERR_DOMAIN          (-9) /* the input is outside the function's mathematical domain
                                        (a singular point of a Jacobian, ...)               */
#define QC_ERR_TOO_FEW_SAMPLES (-10) /* an empty series, or fewer samples than needed        */
#define QC_ERR_UNSORTED        (-11) /* sample times not strictly increasing                 */
#define QC_ERR_OUT_OF_RANGE    (-12) /* an evaluation time outside the series, when the chosen
                                        policy is to refuse it                               */
#define QC_ERR_NOMEM           (-13) /* memory allocation failed                             */
#define QC_ERR_NOT_CONVERGED   (-14) /* an iterative method did not reach its tolerance      */
#define QC_ERR_INTERNAL        (-15) /* an unexpected internal failure (a bug: please report) */
#define QC_ERR_CALLBACK        (-16) /* a user callback reported failure (returned non-zero,
                                        or threw a C++ exception)                           */

/* A constant English name of a status code, e.g. "QC_ERR_NOT_UNIT: quaternion is not unit";
 * an unknown code gives "unknown status code". Never NULL, never fails. */
QC_API const char *qc_status_string(qc_status code);

/* A sentence about the last failure on the calling thread (which function, which argument,
 * which value), or "" if no call on this thread has failed yet. The pointer stays valid until
 * the next quatcalc call on the same thread. Never NULL, never fails. */
QC_API const char *qc_last_error_message(void);

/* ==========================================================================================
 * Tolerances
 * ========================================================================================== */

/* Accepted distance of a rotation quaternion's norm from 1: a q with | |q| - 1 | <= this value
 * is treated as q/|q|; one further away is QC_ERR_NOT_UNIT. The value is 1e-5, loose enough
 * for data normalised in single precision, tight enough to catch a general quaternion passed
 * by mistake. Never fails. */
QC_API double qc_unit_tolerance(void);

/* Accepted departure of a matrix from a rotation in qc_from_matrix: every entry of R^T R - I
 * within this value (1e-5) and det R > 0. Never fails. */
QC_API double qc_rotation_matrix_tolerance(void);

/* ==========================================================================================
 * Quaternion algebra (eq. 3-7): general quaternions, not only unit ones
 * ========================================================================================== */

/* out = q p, the Hamilton product (eq. 3):
 *   [q0 p0 - qv.pv, q0 pv + p0 qv + qv x pv].
 * As rotations, q p applies p first, then q (R(q p) = R(q) R(p), eq. 17).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_OVERFLOW. */
QC_API qc_status qc_compose(const double q[4], const double p[4], double out[4]);

/* out = q^-1 = [q0, -qv] / |q|^2 (eq. 4). For a unit q this is the conjugate (eq. 11).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_ZERO_QUATERNION, QC_ERR_OVERFLOW
 * (|q| so small that 1/|q| overflows). */
QC_API qc_status qc_inverse(const double q[4], double out[4]);

/* out = q* = [q0, -qv]. Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE. */
QC_API qc_status qc_conjugate(const double q[4], double out[4]);

/* *out = |q| = sqrt(q0^2 + q1^2 + q2^2 + q3^2), without overflow or underflow in the squares
 * (|q| is exact to about 1 ulp for any finite q whose norm is representable).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_OVERFLOW (|q| > DBL_MAX). */
QC_API qc_status qc_norm(const double q[4], double *out);

/* out = q / |q|, a unit quaternion (same sign as q).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_ZERO_QUATERNION. */
QC_API qc_status qc_normalize(const double q[4], double out[4]);

/* out = log q (eq. 5) for a general quaternion:
 *   [log |q|, qv/|qv| * theta],   theta = atan2(|qv|, q0) in [0, pi]
 * (eq. 5's acos(q0/|q|), computed through atan2 for accuracy). Limits at qv = 0 (eq. 5
 * divides by |qv|): for q0 > 0 the result is [log q0, 0, 0, 0]; for q0 < 0 the logarithm is
 * not unique (any axis works) and the library returns [log |q0|, pi, 0, 0], the x axis.
 * Unit q gives a pure quaternion [0, phi u] (eq. 12) with phi = theta/2 of the rotation.
 * No sign flip: log(-q) differs from log(q) (use qc_logmap for rotations).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_ZERO_QUATERNION. */
QC_API qc_status qc_log(const double q[4], double out[4]);

/* out = exp q (eq. 6) for a general quaternion:
 *   exp(q0) [cos |qv|, sin |qv| qv/|qv|]   (limit [exp q0, 0, 0, 0] at qv = 0).
 * exp(log q) = q for every non-zero q; log(exp q) = q while |qv| < pi.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_OVERFLOW (q0 too large). */
QC_API qc_status qc_exp(const double q[4], double out[4]);

/* out = q^t = exp(t log q) (eq. 7) for a general quaternion and any real t, with the branch of
 * qc_log (for negative real q, the x axis).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_ZERO_QUATERNION (q = 0: log 0 does not
 * exist), QC_ERR_OVERFLOW. */
QC_API qc_status qc_pow(const double q[4], double t, double out[4]);

/* *out = q . p = q0 p0 + q1 p1 + q2 p2 + q3 p3, the 4-vector dot product (for unit quaternions,
 * cos of half the angle between the rotations, up to sign).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_OVERFLOW. */
QC_API qc_status qc_dot(const double q[4], const double p[4], double *out);

/* ==========================================================================================
 * Rotations (eq. 15-17): unit quaternions, rotation vectors, axis-angle, matrices
 * ========================================================================================== */

/* Accuracy, measured against a 113-bit reference from the exact double inputs over rotation
 * angles from 1e-300 to pi (tests/algebra/test_accuracy.c, docs/accuracy.md), in u = 2^-53:
 * qc_expmap, qc_logmap, qc_compose, qc_to_matrix and qc_from_matrix are within 1.5 u
 * normwise in every regime, qc_rotate and qc_rotate_inverse within 2 u |v|, and the vector
 * part of small-angle results keeps its relative accuracy (2 u) down to 1e-300. */

/* q = Exp(v) = exp(v/2) = [cos(theta/2), sin(theta/2) v/theta], theta = |v| (eq. 13, 15), the
 * unit quaternion of the rotation by |v| radians about v/|v|. Any finite v is accepted (no
 * overflow for |v| up to DBL_MAX; v = 0 gives the identity [1, 0, 0, 0]); the vector part keeps
 * full relative accuracy for tiny |v| (Exp(v) ~ [1, v/2]).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE. */
QC_API qc_status qc_expmap(const double v[3], double q[4]);

/* v = Log(q), the rotation vector of the unit quaternion q on the shortest branch: theta = |v| =
 * 2 atan2(|qv|, |q0|) in [0, pi]. q and -q give the same v. At exactly theta = pi (q0 = 0) both
 * v and -v are valid; the library returns the one whose first non-zero component is positive,
 * so the result does not depend on the sign of q.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_logmap(const double q[4], double v[3]);

/* q = [cos(angle/2), sin(angle/2) axis/|axis|] (eq. 15): rotation by `angle` radians
 * (right-handed) about `axis`, which need not have unit length.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_ZERO_AXIS. */
QC_API qc_status qc_from_axis_angle(const double axis[3], double angle, double q[4]);

/* The axis (unit vector) and angle (radians, in [0, pi]) of the rotation q, shortest branch, as
 * in qc_logmap. For the identity (angle 0) the axis is [1, 0, 0]; at angle pi the axis follows
 * qc_logmap's sign rule.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_to_axis_angle(const double q[4], double axis[3], double *angle);

/* R = R(q), the rotation matrix of eq. 16 (row-major), R(q) v = q v q^-1. R(q) = R(-q).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_to_matrix(const double q[4], double R[9]);

/* q with R(q) = R, for a rotation matrix R (row-major): Shepperd's method (accurate and finite
 * for every rotation, 180 degrees included) refined by one power-iteration step of the 4x4
 * symmetric matrix whose dominant eigenvector is the quaternion of the rotation nearest to R
 * in the Frobenius norm (Bar-Itzhack). The result is unit and canonical: q0 >= 0
 * (qc_canonicalize's rule). R must be orthonormal within qc_rotation_matrix_tolerance() and
 * have det R > 0; the result is then the quaternion of the rotation nearest to R (within
 * ~1 u, docs/accuracy.md).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_ROTATION (not orthonormal, or a
 * reflection). */
QC_API qc_status qc_from_matrix(const double R[9], double q[4]);

/* out = R(q) v = q v q^-1 (eq. 17), v rotated by q.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_rotate(const double q[4], const double v[3], double out[3]);

/* out = R(q)^T v = q^-1 v q, v rotated by the inverse of q.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_rotate_inverse(const double q[4], const double v[3], double out[3]);

/* *out = the angle in radians, in [0, pi], of the rotation that takes q to p:
 * |Log(q^-1 p)|, computed as 2 atan2(|(q^-1 p)_v|, |(q^-1 p)_0|). Same for q and -q, p and -p.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_angular_distance(const double q[4], const double p[4], double *out);

/* *out = 1 if q and p are the same rotation within `tolerance` radians (the angular distance is
 * <= tolerance), whatever their signs, else 0. tolerance must be finite and >= 0.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT
 * (negative tolerance). */
QC_API qc_status qc_rotation_equal(const double q[4], const double p[4], double tolerance,
                                   int32_t *out);

/* out = the representative of the rotation q with q0 > 0; when q0 = 0, the one whose first
 * non-zero vector component is positive. The same rotation, sign fixed, not renormalised.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_canonicalize(const double q[4], double out[4]);

/* @@SECTION:SO3_CALCULUS@@ (issue: circle operators, SLERP, Jacobians, derivative rules) */

/* ------------------------------------------------------------------------------------------
 * Circle operators (section 3 of the notes). Unit quaternions in (see "Unit quaternions"
 * above: inputs within qc_unit_tolerance() are used as q/|q|), shortest branch throughout.
 * Accuracy (tests/calculus, against a 113-bit reference, every angle from 1e-300 to pi; max
 * normwise relative error in units of 2^-53): qc_right_jacobian(_inverse) <= 1.4,
 * qc_boxplus <= 1.7, qc_boxminus and qc_slerp <= 2.3; docs/so3_calculus.md has the table.
 * ------------------------------------------------------------------------------------------ */

/* out = q (+) v = q Exp(v) (eq. 32): q perturbed by the rotation vector v (radians) in its
 * body (local, right) frame. Any finite v (|v| > pi wraps around).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_boxplus(const double q[4], const double v[3], double out[4]);

/* out = q (-) p = Log(p^-1 q) (eq. 33): the rotation vector, in p's body frame, that takes p
 * to q on the shortest path (|out| in [0, pi]); p (+) (q (-) p) = +-q. Same result for either
 * sign of q and p. At exactly pi apart (q . p = 0) both out and -out are valid; the one of
 * qc_logmap's sign rule is returned (first non-zero component of the vector part of p^-1 q,
 * sign-fixed, positive), deterministically.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_boxminus(const double q[4], const double p[4], double out[3]);

/* out = q1^-1 q2 (eq. 57), the rotation from q1 to q2 in q1's body frame (q1^-1 is the
 * conjugate for unit q1). Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_between(const double q1[4], const double q2[4], double out[4]);

/* out = q1 (+) eta (q2 (-) q1) = q1 (q1^-1 q2)^eta (SLERP, eq. 35-37) on the SHORTEST geodesic
 * (eq. 37 alone does not take it; see MATH.md errata). Any finite eta: outside [0, 1] the
 * same geodesic is extrapolated (constant body rate q2 (-) q1). eta = 0 returns q1 and
 * eta = 1 returns the geodesic's end, which is q2 or -q2 (the one nearer q1), bit for bit.
 * At exactly 180 degrees apart (q1 . q2 = 0) two geodesics exist: the one of qc_boxminus's
 * sign rule is taken, deterministically (and eta = 1 then returns the matching sign of q2).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_slerp(const double q1[4], const double q2[4], double eta, double out[4]);

/* out = q^t = Exp(t Log(q)) (eq. 14) on the shortest branch: the rotation about q's axis by
 * t times its angle in [0, pi]. Same result for q and -q. Any finite t. (qc_pow is the
 * general-quaternion power, eq. 7, without the sign rule.)
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_pow_unit(const double q[4], double t, double out[4]);

/* ------------------------------------------------------------------------------------------
 * Maps of the Lie algebra: hat, vee, adjoint.
 * ------------------------------------------------------------------------------------------ */

/* M = [v x], the skew (cross-product) matrix, row-major: M u = v x u.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE. */
QC_API qc_status qc_hat(const double v[3], double M[9]);

/* v = vee(M) = (M21, M02, M10) of the SKEW PART (M - M^T)/2 of M, i.e.
 * v = ((M21 - M12)/2, (M02 - M20)/2, (M10 - M01)/2): the exact inverse of qc_hat on skew
 * matrices and, for any other M, the vector of the nearest skew matrix (no error for a
 * non-skew M, by design). Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE. */
QC_API qc_status qc_vee(const double M[9], double v[3]);

/* Ad = Ad(q) = R(q), the adjoint of SO(3): q Exp(v) q^-1 = Exp(Ad v), i.e. it takes body-frame
 * vectors to the world frame (R(q) of eq. 16, as qc_to_matrix).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_adjoint(const double q[4], double Ad[9]);

/* ------------------------------------------------------------------------------------------
 * Right and left Jacobians of Exp (theta = |v|, [v x] = qc_hat(v)):
 *   J_r(v)    = I - (1 - cos theta)/theta^2 [v x] + (theta - sin theta)/theta^3 [v x]^2
 *   J_r^-1(v) = I + 1/2 [v x] + (1/theta^2 - (1 + cos theta)/(2 theta sin theta)) [v x]^2
 *   J_l(v) = J_r(-v) = J_r(v)^T = R(Exp v) J_r(v),  J_l^-1(v) = J_r^-1(-v).
 * Exp(v + d) = Exp(v) Exp(J_r(v) d) + O(|d|^2) = Exp(J_l(v) d) Exp(v) + O(|d|^2).
 * Series near 0 and a cancellation-free form near pi keep them within ~2 units of 2^-53
 * normwise for every |v| in [0, pi] (tests/calculus). 3x3 row-major.
 * ------------------------------------------------------------------------------------------ */

/* J = J_r(v). Any finite v (entries stay bounded by ~1 for any |v|). Errors:
 * QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_OVERFLOW (|v| itself overflows, > DBL_MAX). */
QC_API qc_status qc_right_jacobian(const double v[3], double J[9]);

/* J = J_r(v)^-1. Singular where |v| = 2 pi k, k >= 1 (J_r has a zero eigenvalue pair there):
 * |v| within a relative 1e-12 of such a point gives QC_ERR_DOMAIN (the inverse would exceed
 * ~1e12 and carry no meaningful digits). So does every |v| > ~3e12, where the multiples of
 * 2 pi lie closer together than that.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_DOMAIN, QC_ERR_OVERFLOW (|v| itself
 * overflows, > DBL_MAX). */
QC_API qc_status qc_right_jacobian_inverse(const double v[3], double J[9]);

/* J = J_l(v) = J_r(-v). Errors as qc_right_jacobian. */
QC_API qc_status qc_left_jacobian(const double v[3], double J[9]);

/* J = J_l(v)^-1 = J_r^-1(-v). Errors as qc_right_jacobian_inverse. */
QC_API qc_status qc_left_jacobian_inverse(const double v[3], double J[9]);

/* ------------------------------------------------------------------------------------------
 * Jacobians of the operations, eq. 67: f(q (+) d) (-) f(q) = J d + O(|d|^2) for a rotation
 * result, f(q (+) d) - f(q) = J d + O(|d|^2) for a vector result; a vector argument v is
 * perturbed as v + d. One 3x3 row-major matrix per differentiable argument, named J_<arg>;
 * a scalar argument s gets a 3-vector d_<s> (f(s + e) (-) f(s) = d_s e + O(e^2)). A NULL
 * Jacobian pointer means "not wanted", but at least one must be given, else
 * QC_ERR_INVALID_ARGUMENT. The chain rule is the plain matrix product (eq. 83-85).
 * Quaternion arguments must be unit (QC_ERR_NOT_UNIT otherwise).
 * Every function also has a combined form qc_<operation>_j that returns the value (output
 * required, the same as the plain operation's) and any of the Jacobians (all may be NULL),
 * computing shared intermediate results once.
 * Errors of all of them: QC_ERR_NULL_POINTER (a required pointer), QC_ERR_NOT_FINITE,
 * QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT (qc_jacobian_*: every Jacobian pointer NULL),
 * QC_ERR_OVERFLOW (a non-finite result, for huge vector arguments).
 * At a cut of the shortest branch (an angle of exactly pi in Log, (-), SLERP, pow) the
 * result is discontinuous; the Jacobians are those of the branch the value takes.
 * ------------------------------------------------------------------------------------------ */

/* f = q1 q2 (rotations; value as qc_compose): J_q1 = R(q2)^T (eq. 74), J_q2 = I (eq. 75). */
QC_API qc_status qc_jacobian_compose(const double q1[4], const double q2[4], double J_q1[9],
                                     double J_q2[9]);
QC_API qc_status qc_compose_j(const double q1[4], const double q2[4], double out[4],
                              double J_q1[9], double J_q2[9]);

/* f = q^-1 (a unit q: the conjugate): J_q = -R(q) (eq. 80). */
QC_API qc_status qc_jacobian_inverse(const double q[4], double J_q[9]);
QC_API qc_status qc_inverse_j(const double q[4], double out[4], double J_q[9]);

/* f = q1^-1 q2 (qc_between): J_q1 = -R(q1^-1 q2)^T (eq. 82, 85), J_q2 = I. */
QC_API qc_status qc_jacobian_between(const double q1[4], const double q2[4], double J_q1[9],
                                     double J_q2[9]);
QC_API qc_status qc_between_j(const double q1[4], const double q2[4], double out[4],
                              double J_q1[9], double J_q2[9]);

/* f = R(q) v (qc_rotate): J_q = -R(q) [v x], J_v = R(q). */
QC_API qc_status qc_jacobian_rotate(const double q[4], const double v[3], double J_q[9],
                                    double J_v[9]);
QC_API qc_status qc_rotate_j(const double q[4], const double v[3], double out[3],
                             double J_q[9], double J_v[9]);

/* f = R(q)^T v (qc_rotate_inverse): J_q = [(R(q)^T v) x], J_v = R(q)^T. */
QC_API qc_status qc_jacobian_rotate_inverse(const double q[4], const double v[3],
                                            double J_q[9], double J_v[9]);
QC_API qc_status qc_rotate_inverse_j(const double q[4], const double v[3], double out[3],
                                     double J_q[9], double J_v[9]);

/* f = Exp(v) (qc_expmap): J_v = J_r(v). */
QC_API qc_status qc_jacobian_expmap(const double v[3], double J_v[9]);
QC_API qc_status qc_expmap_j(const double v[3], double q[4], double J_v[9]);

/* f = Log(q) (qc_logmap): J_q = J_r^-1(Log q) (|Log q| <= pi: never singular). */
QC_API qc_status qc_jacobian_logmap(const double q[4], double J_q[9]);
QC_API qc_status qc_logmap_j(const double q[4], double v[3], double J_q[9]);

/* f = q (+) v (qc_boxplus): J_q = R(Exp v)^T, J_v = J_r(v). */
QC_API qc_status qc_jacobian_boxplus(const double q[4], const double v[3], double J_q[9],
                                     double J_v[9]);
QC_API qc_status qc_boxplus_j(const double q[4], const double v[3], double out[4],
                              double J_q[9], double J_v[9]);

/* f = d = q (-) p (qc_boxminus): J_q = J_r^-1(d), J_p = -J_l^-1(d). */
QC_API qc_status qc_jacobian_boxminus(const double q[4], const double p[4], double J_q[9],
                                      double J_p[9]);
QC_API qc_status qc_boxminus_j(const double q[4], const double p[4], double out[3],
                               double J_q[9], double J_p[9]);

/* f = slerp(q1, q2, eta) = q1 Exp(eta d), d = q2 (-) q1 (qc_slerp):
 *   J_q1 = R(Exp(eta d))^T - eta J_r(eta d) J_l^-1(d),  J_q2 = eta J_r(eta d) J_r^-1(d),
 *   d_eta = d (the geodesic's constant body rate). */
QC_API qc_status qc_jacobian_slerp(const double q1[4], const double q2[4], double eta,
                                   double J_q1[9], double J_q2[9], double d_eta[3]);
QC_API qc_status qc_slerp_j(const double q1[4], const double q2[4], double eta, double out[4],
                            double J_q1[9], double J_q2[9], double d_eta[3]);

/* f = q^t = Exp(t v), v = Log q (qc_pow_unit): J_q = t J_r(t v) J_r^-1(v), d_t = v. */
QC_API qc_status qc_jacobian_pow_unit(const double q[4], double t, double J_q[9],
                                      double d_t[3]);
QC_API qc_status qc_pow_unit_j(const double q[4], double t, double out[4], double J_q[9],
                               double d_t[3]);

/* @@SECTION:SO3_RAW_AND_RATES@@ (issue 3: bridges to raw coordinates, derivative rules) */

/* ------------------------------------------------------------------------------------------
 * Bridges to raw coordinates. For optimisers and autodiff tools that work on the four
 * components of a quaternion (Ceres-style manifolds). Ordinary derivatives with respect to the
 * raw components w, x, y, z (not eq. 67's tangent-space convention). Row-major: a 4x3 matrix
 * is double[12] with J[3*i + j] = row i, column j; a 3x4 matrix is double[12] with
 * J[4*i + j]; a 4x4 matrix is double[16] with J[4*i + j]. Row i of a 4x4 (or 4x3) Jacobian is
 * output component i in the order w, x, y, z; column j of a 4x4 (or 3x4) Jacobian is input
 * component j. Derivations and limits: docs/raw_jacobians_and_rates.md.
 * ------------------------------------------------------------------------------------------ */

/* J (4x3) = d/dd (q (+) d) at d = 0 (eq. 32), the derivative of the four components of
 * q Exp(d) with respect to the rotation vector d (radians), for a unit q:
 *   q (+) d = q + 1/2 q [0, d] + O(|d|^2),   J = 1/2 [[-qv^T], [q0 I + [qv x]]]
 * This is what a Ceres-style Manifold::PlusJacobian must return for quatcalc's (+) (note that
 * Ceres' own QuaternionManifold perturbs on the left, Exp(d) q, and without the 1/2 in the
 * angle, so its matrix differs). q is taken as q/|q|.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_plus_jacobian_raw(const double q[4], double J[12]);

/* J (3x4) = d/dx (x (-) q) = d/dx Log(q^-1 x) at x = q (eq. 33), the derivative of the
 * rotation vector with respect to the four raw components of x, for a unit q:
 *   J = 2 [-qv | q0 I - [qv x]]
 * (a Manifold::MinusJacobian for quatcalc's (-)). Log is scale invariant, so J q = 0 (the
 * radial direction is ignored), and J is a left inverse of qc_plus_jacobian_raw:
 * J_minus J_plus = I (3x3).
 * q is taken as q/|q|. Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT. */
QC_API qc_status qc_minus_jacobian_raw(const double q[4], double J[12]);

/* J_q, J_p (4x4) = d(q p)/dq and d(q p)/dp for general quaternions (eq. 3): the product is
 * bilinear, q p = L(q) p = Rm(p) q, so
 *   J_q = Rm(p) = [[p0, -pv^T], [pv, p0 I - [pv x]]],
 *   J_p = L(q)  = [[q0, -qv^T], [qv, q0 I + [qv x]]].
 * Either Jacobian pointer may be NULL (not wanted), not both.
 * Errors: QC_ERR_NULL_POINTER (q or p), QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (J_q and
 * J_p both NULL). (The entries are the inputs' components: no overflow.) */
QC_API qc_status qc_jacobian_compose_raw(const double q[4], const double p[4], double J_q[16],
                                         double J_p[16]);

/* J (4x4) = d(log q)/dq for a general non-zero quaternion, the branch of qc_log (eq. 5).
 * With n = |q|, s = |qv|, u = qv/s, theta = atan2(s, q0) and g = theta/s:
 *   row 0      = q^T / n^2                                 (d log|q| / dq)
 *   rows 1..3  = [ -qv / n^2 | g I + (q0/n^2 - g) u u^T ]
 * (the vector part grows by q0/n^2 along qv and by g across it). At qv = 0 with q0 > 0 the
 * limit is J = I / q0 (g and q0/n^2 both tend to 1/q0). On the negative real axis (qv = 0,
 * q0 < 0) log is discontinuous (eq. 5's branch cut: qc_log's x-axis choice) and has no
 * derivative: QC_ERR_DOMAIN. Near that axis g ~ pi/s grows without bound; a result too large
 * to represent is QC_ERR_OVERFLOW.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_ZERO_QUATERNION, QC_ERR_DOMAIN,
 * QC_ERR_OVERFLOW. */
QC_API qc_status qc_jacobian_log_raw(const double q[4], double J[16]);

/* J (4x4) = d(exp q)/dq for a general quaternion (eq. 6). With s = |qv|, u = qv/s and
 * sinc(s) = sin(s)/s:
 *   column 0 = exp q;   row 0, columns 1..3 = -e^q0 sinc(s) qv^T;
 *   rows 1..3, columns 1..3 = e^q0 (sinc(s) I + (cos s - sinc s) u u^T).
 * exp is entire: at qv = 0 the limit is J = e^q0 I (small s by series, full accuracy).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_OVERFLOW (q0 > ~709). */
QC_API qc_status qc_jacobian_exp_raw(const double q[4], double J[16]);

/* J_q (4x4) = d(q^t)/dq and d_t (4-vector) = d(q^t)/dt for a general non-zero quaternion and
 * real t, q^t = exp(t log q) (eq. 7) on qc_pow's branch. By the chain rule, with l = log q:
 *   J_q = t J_exp(t l) J_log(q),   d_t = J_exp(t l) l
 * (J_exp, J_log: qc_jacobian_exp_raw, qc_jacobian_log_raw). Either output may be NULL, not
 * both. Same domain as qc_jacobian_log_raw (the negative real axis is QC_ERR_DOMAIN, even for
 * integer t).
 * Errors: QC_ERR_NULL_POINTER (q), QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (J_q and d_t
 * both NULL), QC_ERR_ZERO_QUATERNION, QC_ERR_DOMAIN, QC_ERR_OVERFLOW. */
QC_API qc_status qc_jacobian_pow_raw(const double q[4], double t, double J_q[16], double d_t[4]);

/* ------------------------------------------------------------------------------------------
 * Derivative rules over time (section 4.1, eq. 39-65). omega denotes a body-frame angular
 * velocity in rad/s (any consistent time unit), omega = d/dt q of eq. 41:
 * q(t + dt) = q(t) (+) omega dt + O(dt^2). All quaternions are unit (rotations): each must be
 * within qc_unit_tolerance() of the unit sphere and is taken as q/|q|.
 * ------------------------------------------------------------------------------------------ */

/* out = the body rate of q1(t) q2(t), given q2 and the body rates omega1 of q1 and omega2 of
 * q2 (eq. 52):  d/dt (q1 q2) = q2^-1 omega1 q2 + omega2 = R(q2)^T omega1 + omega2.
 * (q1 does not enter the rule and is not an argument.)
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT (q2), QC_ERR_OVERFLOW. */
QC_API qc_status qc_rate_compose(const double q2[4], const double omega1[3],
                                 const double omega2[3], double out[3]);

/* out = the body rate of q(t)^-1, given q and its body rate omega (eq. 56):
 *   d/dt (q^-1) = -q omega q^-1 = -R(q) omega.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_rate_inverse(const double q[4], const double omega[3], double out[3]);

/* out = the body rate of q1(t)^-1 q2(t) (qc_between's quaternion), given q1, q2 and their body
 * rates omega1, omega2 (eq. 58):  omega2 - R(q1^-1 q2)^T omega1.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_rate_between(const double q1[4], const double q2[4], const double omega1[3],
                                 const double omega2[3], double out[3]);

/* out = d/dt (q (-) p), the plain time derivative (a 3-vector in rad/s) of the rotation vector
 * d(t) = q(t) (-) p(t) = Log(p^-1 q) (eq. 59), given q, p and their body rates omega_q,
 * omega_p. Argument order as in qc_boxminus(q, p). Since the body rate of Exp(d(t)) is
 * J_r(d) d/dt d (eq. 67) and Exp(d) = +-p^-1 q,
 *   d/dt d = J_r^-1(d) omega_rel,   omega_rel = omega_q - R(p^-1 q)^T omega_p
 * (omega_rel: eq. 58 with q1 = p, q2 = q). This is NOT the quantity of eq. 65, omega_rel
 * itself (qc_rate_boxminus_group): the two differ by 1/2 d x omega_rel + O(|d|^2) and agree
 * only at d = 0. J_r^-1 is finite on the whole branch |d| <= pi; at exactly |d| = pi (two
 * shortest branches) d itself jumps, and the result is the derivative of the branch
 * qc_boxminus returns.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_rate_boxminus(const double q[4], const double p[4], const double omega_q[3],
                                  const double omega_p[3], double out[3]);

/* out = the body rate of 1 (+) (q (-) p) = Exp(Log(p^-1 q)), the quaternion the notes
 * differentiate in eq. 60-65, given q, p and their body rates omega_q, omega_p. It is
 * +-p^-1 q, so the rate equals eq. 58's / eq. 64's (qc_rate_between(p, q, omega_p, omega_q)):
 *   omega_q - R(p^-1 q)^T omega_p.
 * Use qc_rate_boxminus for the derivative of the tangent vector itself.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_rate_boxminus_group(const double q[4], const double p[4],
                                        const double omega_q[3], const double omega_p[3],
                                        double out[3]);

/* qdot = 1/2 q [0, omega], the derivative of the four raw components of q(t) (per unit time)
 * for the body rate omega (eq. 39-41, with q (+) v = q Exp(v) = q [1, v/2] + O(|v|^2)).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_qdot_from_body_rate(const double q[4], const double omega[3], double qdot[4]);

/* omega = 2 vec(q^-1 qdot), the body rate of a trajectory through q with raw derivative qdot.
 * The dropped scalar part of q^-1 qdot is q . qdot, the norm-changing part of qdot (zero for
 * an exact unit trajectory): qdot is projected on the tangent space of the unit sphere at q,
 * so qc_body_rate_from_qdot(q, qc_qdot_from_body_rate(q, omega)) = omega, and adding any
 * multiple of q to qdot does not change the result. qdot may be any finite 4-vector.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_body_rate_from_qdot(const double q[4], const double qdot[4], double omega[3]);

/* omega_world = R(q) omega, the world-frame (spatial) angular velocity of q(t) with body rate
 * omega: q(t + dt) = Exp(omega_world dt) q(t) + O(dt^2), qdot = 1/2 [0, omega_world] q.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_world_rate_from_body(const double q[4], const double omega[3],
                                         double omega_world[3]);

/* omega = R(q)^T omega_world, the body rate from the world-frame rate (inverse of
 * qc_world_rate_from_body).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_OVERFLOW. */
QC_API qc_status qc_body_rate_from_world(const double q[4], const double omega_world[3],
                                         double omega[3]);

/* @@SECTION:TIME@@ (issue: differentiation, integration, trajectories) */

/* ------------------------------------------------------------------------------------------
 * Differentiation of sampled rotations (eq. 39-41)
 * ------------------------------------------------------------------------------------------
 * From samples (t_i, q_i), i < n, with strictly increasing times (any spacing), the angular
 * velocity omega = d/dt q (eq. 41) and acceleration alpha = d/dt omega at every sample, by
 * finite differences on the manifold: the neighbours are mapped to the tangent space of q_i,
 * x_j = q_j (-) q_i (eq. 33), and x'(t_i), x''(t_i) are taken with exact weights for the actual
 * (non-uniform) spacing (Fornberg). omega_i = x'(t_i) and alpha_i = x''(t_i) exactly, as
 * q = q_i (+) x(t) with x(t_i) = 0 (eq. 40). The sign of each q_i does not matter (q_i and -q_i
 * give the same result). Sampling limit: consecutive samples less than pi radians apart. The
 * x_j of a stencil (up to 5 steps wide) are unwrapped, each the logarithm of q_i^-1 q_j nearest
 * the extrapolation of the previous two, so every method is exact for a constant rate of up to
 * pi per sample (to rounding) and sees no wrap-around below it. A step within 2^-40 rad of pi
 * has no determined direction: QC_ERR_DOMAIN. A step beyond pi cannot be detected (the samples
 * are those of 2 pi minus it the other way) and is taken as that. Orders in the spacing h:
 *   method            omega (samples used)                       alpha
 *   QC_DIFF_FORWARD   1 (i, i+1; backward at the last sample)    1 (i..i+2)
 *   QC_DIFF_BACKWARD  1 (i-1, i; forward at the first sample)    1 (i-2..i)
 *   QC_DIFF_CENTRAL   2 (i-1..i+1; one-sided 3 at the ends)      2 (i-1..i+1; 4 at the ends)
 *   QC_DIFF_FOURTH    4 (i-2..i+2; shifted at the ends)          4 (i-2..i+2; 6 at the ends)
 * (alpha's interior orders 2 and 4 hold for uniform or smoothly varying spacing; an abrupt
 * change of spacing costs one order there.) Minimum n: omega 2, 2, 3, 5; alpha 3, 3, 4, 6.
 * Clustered stamps (e.g. duplicates nudged apart by 1 ns): a FOURTH or CENTRAL stencil whose
 * weights w_k amplify rounding more than 1024 times, i.e. sum |w_k| > 1024 / l_1 (omega) or
 * 1024 / (l_1 l_2) (alpha), l_1 <= l_2 the distances from t_i to its nearest stencil samples,
 * gives way to CENTRAL's stencil and then to the lowest-order one (omega: t_i and its nearer
 * neighbour; alpha: i-1, i, i+1, shifted inside at the ends), which is used as it is. The
 * rounding error of a result is then at most about 8 u (1 + X) 1024 / l_1 (omega) or
 * 8 u (1 + X) max(1024 / (l_1 l_2), S) (alpha), u = 2^-53, X the largest |x_j| of the stencil,
 * S the sum |w_k| of a one-sided 3-sample second difference at the ends (4/(a b) + ...);
 * truncation adds that of the formula used (order 1 at least). A second difference over
 * samples delta apart carries u / delta^2 of rounding whatever the formula: merge duplicate
 * stamps rather than nudging them for accelerations. */
#define QC_DIFF_FORWARD  0
#define QC_DIFF_BACKWARD 1
#define QC_DIFF_CENTRAL  2
#define QC_DIFF_FOURTH   3

/* Frames of angular velocity and acceleration: the body frame (eq. 41, the frame of q (+) v) or
 * the world frame (R(q_i) times the body vector, for alpha too). */
#define QC_FRAME_BODY  0
#define QC_FRAME_WORLD 1

/* omega[3*i + k] = component k of the angular velocity (rad per unit of t) at sample i, for
 * t[n] and q[4*n] (quaternion i at q + 4*i), in the frame `frame`, by `method` (table above).
 * The output may overlap the inputs.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE (t or q), QC_ERR_INVALID_ARGUMENT (unknown
 * method or frame), QC_ERR_TOO_FEW_SAMPLES (n below the method's minimum), QC_ERR_UNSORTED
 * (t not strictly increasing), QC_ERR_NOT_UNIT, QC_ERR_DOMAIN (consecutive samples pi apart),
 * QC_ERR_NOMEM, QC_ERR_OVERFLOW. */
QC_API qc_status qc_angular_velocity(const double *t, const double *q, size_t n, int32_t method,
                                     int32_t frame, double *omega);

/* alpha[3*i + k] = component k of the angular acceleration (rad per unit of t squared) at
 * sample i: as qc_angular_velocity, second derivative. Same arguments and errors. */
QC_API qc_status qc_angular_acceleration(const double *t, const double *q, size_t n,
                                         int32_t method, int32_t frame, double *alpha);

/* ------------------------------------------------------------------------------------------
 * Integration of body angular velocity (eq. 42-45)
 * ------------------------------------------------------------------------------------------
 * q(t + dt) = q(t) (+) Phi, Phi the rotation vector of the step (eq. 42-43, MATH.md erratum).
 * Each step composes with Exp(Phi), so |q| stays 1 to rounding by construction; nothing is
 * renormalised (drift is not hidden). w0, w1 are the body rates at the step's ends:
 *   QC_INTEGRATE_ZOH        Phi = dt w0 (zeroth-order hold, eq. 45)                  order 1
 *   QC_INTEGRATE_TRAPEZOID  Phi = dt (w0 + w1)/2                                     order 2
 *   QC_INTEGRATE_CONING     Phi = dt (w0 + w1)/2 + dt^2/12 (w0 x w1)  (Magnus with the
 *                           commutator of a linearly varying rate, MATH.md)          order 2
 *   QC_INTEGRATE_MAGNUS4    Phi = h/2 (wa + wb) + sqrt(3)/12 h^2 (wa x wb), wa, wb the rates at
 *                           the Gauss points t + (1/2 -+ sqrt(3)/6) h; from samples, the rates
 *                           there come from the cubic through the 4 samples around the
 *                           step (window shifted at the ends)                        order 4 */
#define QC_INTEGRATE_ZOH       0
#define QC_INTEGRATE_TRAPEZOID 1
#define QC_INTEGRATE_CONING    2
#define QC_INTEGRATE_MAGNUS4   3

/* q[4*i ..] = the attitude at t[i], i < n, from body rates omega[3*i ..] at t[i] (rad per unit
 * of t; e.g. gyroscope samples) and the start q[0 ..] = q0/|q0|, by `method` (table above).
 * t strictly increasing, any spacing. n >= 1 (2 for ZOH, TRAPEZOID, CONING to do anything;
 * MAGNUS4 needs n >= 4). The output may overlap the inputs.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (unknown method),
 * QC_ERR_TOO_FEW_SAMPLES (n = 0, or n < 4 for MAGNUS4), QC_ERR_UNSORTED, QC_ERR_NOT_UNIT
 * (q0), QC_ERR_NOMEM, QC_ERR_OVERFLOW (a step's rotation vector is not finite). */
QC_API qc_status qc_integrate_samples(const double *t, const double *omega, size_t n,
                                      const double q0[4], int32_t method, double *q);

/* One step q1 = q0 (+) Phi(w0, w1, dt) of QC_INTEGRATE_ZOH, _TRAPEZOID or _CONING, and the
 * Jacobians an error-state Kalman filter propagates (eq. 67 convention: q1(q0 (+) d) (-) q1 =
 * J_q0 d; plain derivatives for the rates):
 *   J_q0 = R(Exp Phi)^T,   J_w0 = J_r(Phi) dPhi/dw0,   J_w1 = J_r(Phi) dPhi/dw1,
 * with dPhi/dw0 = dt I (ZOH), dt/2 I (TRAPEZOID), dt/2 I - dt^2/12 [w1 x] (CONING) and
 * dPhi/dw1 = 0, dt/2 I, dt/2 I + dt^2/12 [w0 x]. J_r: MATH.md. Any of q1, J_q0, J_w0, J_w1 may
 * be NULL (not computed), not all. dt may be negative (backward step).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT
 * (unknown method, QC_INTEGRATE_MAGNUS4, or no output), QC_ERR_OVERFLOW (Phi not finite). */
QC_API qc_status qc_integrate_step(const double q0[4], const double w0[3], const double w1[3],
                                   double dt, int32_t method, double q1[4], double J_q0[9],
                                   double J_w0[9], double J_w1[9]);

/* A body angular velocity given as a function of time: writes omega(t) (rad per unit of t) to
 * omega[0..2] and returns 0. Failure: return any non-zero int32_t; the integration stops at once
 * (fn is not called again) and the caller gets QC_ERR_CALLBACK, q1 untouched, and a message
 * with the returned value and t. A C++ exception thrown by fn is caught at the call and is
 * QC_ERR_CALLBACK too (the message has what() of a std::exception). omega is filled with NaN
 * before each call, so a component fn leaves unwritten (or any non-finite one) is
 * QC_ERR_NOT_FINITE. fn must return normally (no longjmp out of the library). `user` is passed through unchanged. Usable from ctypes (CFUNCTYPE(c_int32, c_double,
 * c_void_p, POINTER(c_double))) and Fortran (a bind(c) function with value arguments t and
 * user, returning integer(c_int32_t)). */
typedef int32_t (*qc_rate_fn)(double t, void *user, double omega[3]);

/* q1 = q(t1) from q(t0) = q0/|q0| and the body rate omega(t) = fn(t, user), by Magnus-4 with
 * Gauss points (table above; fn is called twice per step, never at t0 or t1 themselves):
 *   steps > 0, tolerance = 0: `steps` equal steps (order 4);
 *   steps = 0, tolerance > 0: adaptive steps, h <= |t1 - t0|/16 (at least 16 steps). A step
 *     is accepted when its error estimate, the larger of |(two half steps) (-) (one step)|/15
 *     and |(two half steps) (-) (Magnus-4 on the step's ends and middle, Simpson's nodes)|, is
 *     at most tolerance |h|/|t1 - t0|, so the attitude error at t1 is of the order of
 *     `tolerance` radians; the two half steps are kept (no extrapolation, no
 *     renormalisation); h changes by 0.9 (allowed/error)^(1/5), within a factor 1/5 to 4. At
 *     most 10^7 accepted steps. A discontinuity of omega (seen at a step's end) cannot meet a
 *     per-length tolerance: QC_ERR_NOT_CONVERGED; integrate piecewise between discontinuities.
 *     Features of omega narrower than ~h/10 that fall between all nodes are not seen.
 * Times are offsets from t0 kept in halves: any finite t0, t1 work (fn always gets a finite t
 * inside [t0, t1]; where |t1 - t0| is far below ulp(t0) it gets t rounded to a double).
 * t1 < t0 integrates backward; t1 = t0 gives q1 = q0/|q0|. *steps_taken (may be NULL) receives
 * the number of accepted steps, also on failure. fn must be reentrant if this is called from
 * several threads.
 * Errors: QC_ERR_NULL_POINTER (fn, q0, q1), QC_ERR_NOT_FINITE (q0, t0, t1, tolerance, or an
 * omega returned by fn), QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT (both or neither of steps and
 * tolerance given, negative tolerance), QC_ERR_CALLBACK (fn returned non-zero or threw),
 * QC_ERR_NOT_CONVERGED (more than
 * 10^7 steps, the step underflows, or the error estimate is not finite), QC_ERR_OVERFLOW (a
 * step's rotation vector is not finite: rates times step overflow). On failure q1 is
 * untouched. */
QC_API qc_status qc_integrate_rate_fn(qc_rate_fn fn, void *user, const double q0[4], double t0,
                                      double t1, size_t steps, double tolerance, double q1[4],
                                      size_t *steps_taken);

/* ------------------------------------------------------------------------------------------
 * Trajectories: opaque, immutable handles
 * ------------------------------------------------------------------------------------------
 * A trajectory is built once from keyframes (t_i, q_i), i < n (t strictly increasing, any
 * spacing unless stated, q unit, either sign); the arrays are copied, so the caller may free
 * them after creation. The handle is immutable: every function below only reads it, so
 * concurrent qc_trajectory_eval / _eval_many / ... calls on one handle from several threads are
 * safe (no locks, no hidden state). Destroying a handle while another thread uses it is not.
 * Keyframe signs are aligned on creation (q_i . q_i+1 >= 0), so q(t) is continuous in R^4, for
 * every kind, while neighbouring keyframes are less than pi apart.
 * omega and alpha are body-frame angular velocity and acceleration (eq. 41), per unit of t.
 * Kinds (eta = (t - t_i)/(t_i+1 - t_i) on [t_i, t_i+1]):
 *   QC_TRAJ_SLERP     q_i (+) eta (q_i+1 (-) q_i) (eq. 35, section 3.1); omega constant on each
 *                     interval, alpha = 0 inside (C0). n >= 2. Range [t_0, t_n-1].
 *   QC_TRAJ_SQUAD     Shoemake's SQUAD: slerp(slerp(q_i, q_i+1, eta), slerp(s_i, s_i+1, eta),
 *                     2 eta (1 - eta)), inner points s_i = q_i (+) -((q_i+1 (-) q_i) +
 *                     (q_i-1 (-) q_i))/4 with s_i . q_i >= 0, s_0 = q_0, s_n-1 = q_n-1. The
 *                     outer slerp and the inner one follow the quaternions (a (a^-1 b)^e, the
 *                     quaternion power, not the shortest rotation, which would switch branch
 *                     inside an interval once keyframes are ~1.8 rad apart); omega, alpha
 *                     analytic (chain rule). C1 on uniform spacing. n >= 2.
 *   QC_TRAJ_CUBIC_C2  interpolating cubic rotation spline: on [t_i, t_i+1], q_i (+) r_i(t),
 *                     r_i cubic with r_i(t_i) = 0, r_i(t_i+1) = q_i+1 (-) q_i; the angular
 *                     velocities at the keyframes are solved for so that omega and alpha are
 *                     continuous at every keyframe (C2), alpha = 0 at both ends (natural).
 *                     omega, alpha analytic. n >= 2. Range [t_0, t_n-1].
 *   QC_TRAJ_BSPLINE   cumulative cubic B-spline (smoothing: the q_i are control rotations, not
 *                     passed through): on [t_i, t_i+1], q = q_i-1 Exp(l1 d1) Exp(l2 d2)
 *                     Exp(l3 d3), d_j = q_i-1+j (-) q_i-2+j, l1 = (5 + 3u - 3u^2 + u^3)/6,
 *                     l2 = (1 + 3u + 3u^2 - 2u^3)/6, l3 = u^3/6, u = eta. C2; omega, alpha
 *                     analytic; Jacobians w.r.t. the controls (qc_trajectory_control_jacobians).
 *                     Uniform spacing required (each t_i within 1e-9 spacings of the uniform
 *                     grid). n >= 4. Range [t_1, t_n-2]. */
typedef struct qc_trajectory qc_trajectory;

#define QC_TRAJ_SLERP    0
#define QC_TRAJ_SQUAD    1
#define QC_TRAJ_CUBIC_C2 2
#define QC_TRAJ_BSPLINE  3

/* What evaluation outside the range [t_begin, t_end] does, fixed at creation:
 *   QC_RANGE_ERROR        QC_ERR_OUT_OF_RANGE (the default of qc_trajectory_create);
 *   QC_RANGE_CLAMP        the end's attitude, omega = alpha = 0 (at rest);
 *   QC_RANGE_EXTRAPOLATE  constant angular velocity from the end: q_e (+) (t - t_e) omega_e,
 *                         omega = omega_e, alpha = 0. */
#define QC_RANGE_ERROR       0
#define QC_RANGE_CLAMP       1
#define QC_RANGE_EXTRAPOLATE 2

/* *out = a new trajectory of kind `kind` through (t[i], q[4*i ..]), i < n, with the policy
 * QC_RANGE_ERROR. Free it with qc_trajectory_destroy. On failure *out is untouched, nothing is
 * allocated.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_INVALID_ARGUMENT (unknown kind; BSPLINE times not
 * uniform), QC_ERR_TOO_FEW_SAMPLES (n below the kind's minimum, n = 0), QC_ERR_NOT_FINITE,
 * QC_ERR_UNSORTED, QC_ERR_NOT_UNIT, QC_ERR_NOMEM (allocation failed, e.g. a huge n: checked
 * before the arrays are read), QC_ERR_NOT_CONVERGED (CUBIC_C2: Newton's method on the
 * continuity conditions found no solution; the natural spline need not exist when rotations of
 * radians lie between keyframes close in time: none of 2100 random sets on even spacing with
 * steps up to pi, 3 of 2100 on random spacing, 5-22 % where keyframes nanoseconds apart differ
 * by radians), QC_ERR_OVERFLOW (derivatives not representable, e.g. intervals of 1e-310). */
QC_API qc_status qc_trajectory_create(const double *t, const double *q, size_t n, int32_t kind,
                                      qc_trajectory **out);

/* As qc_trajectory_create with an out-of-range policy QC_RANGE_*. Also QC_ERR_INVALID_ARGUMENT
 * for an unknown policy. */
QC_API qc_status qc_trajectory_create_ex(const double *t, const double *q, size_t n,
                                         int32_t kind, int32_t policy, qc_trajectory **out);

/* Frees a trajectory. NULL is a no-op. */
QC_API void qc_trajectory_destroy(qc_trajectory *traj);

/* The attitude q(t), body angular velocity omega(t) and acceleration alpha(t); any of q, omega,
 * alpha may be NULL (not computed), not all three. On a keyframe t_i the interval starting at
 * t_i is used (the last one at t_end).
 * Errors: QC_ERR_NULL_POINTER (traj), QC_ERR_NOT_FINITE (t), QC_ERR_INVALID_ARGUMENT (no
 * output), QC_ERR_OUT_OF_RANGE (t outside the range under QC_RANGE_ERROR), QC_ERR_OVERFLOW
 * (e.g. extrapolating so far that (t - t_e) omega_e overflows). */
QC_API qc_status qc_trajectory_eval(const qc_trajectory *traj, double t, double q[4],
                                    double omega[3], double alpha[3]);

/* qc_trajectory_eval at t[j], j < m, into q[4*j ..], omega[3*j ..], alpha[3*j ..] (each may
 * be NULL, not all). All times are checked first: on failure nothing is written. m = 0 is a
 * no-op. Errors: as qc_trajectory_eval, and QC_ERR_NULL_POINTER for t, QC_ERR_NOMEM. */
QC_API qc_status qc_trajectory_eval_many(const qc_trajectory *traj, const double *t, size_t m,
                                         double *q, double *omega, double *alpha);

/* *t_begin, *t_end = the range of the trajectory: [t_0, t_n-1], or [t_1, t_n-2] for
 * QC_TRAJ_BSPLINE. Errors: QC_ERR_NULL_POINTER. */
QC_API qc_status qc_trajectory_range(const qc_trajectory *traj, double *t_begin, double *t_end);

/* *n = the number of keyframes (control rotations for QC_TRAJ_BSPLINE) it was created with.
 * Errors: QC_ERR_NULL_POINTER. */
QC_API qc_status qc_trajectory_sample_count(const qc_trajectory *traj, size_t *n);

/* *kind = its QC_TRAJ_* kind, *policy = its QC_RANGE_* policy (either pointer may be NULL, not
 * both). Errors: QC_ERR_NULL_POINTER, QC_ERR_INVALID_ARGUMENT (both NULL). */
QC_API qc_status qc_trajectory_info(const qc_trajectory *traj, int32_t *kind, int32_t *policy);

/* For QC_TRAJ_BSPLINE: q(t) depends on the 4 control rotations first .. first + 3 (*first =
 * i - 1 on [t_i, t_i+1]); J[9*k ..] (row-major) is the Jacobian of q(t) w.r.t. control
 * first + k in the eq. 67 convention: q(.., p_k (+) d, ..) (-) q = J_k d + O(|d|^2). With
 * p_j = q_first+j, A_j = Exp(l_j d_j), P_j = A_j+1 ... A_3 (P_3 = 1):
 *   J_k = [k = 0] R(P_0)^T + [k >= 1] R(P_k)^T J_r(l_k d_k) l_k J_r^-1(d_k)
 *         - [k <= 2] R(P_k+1)^T J_r(l_k+1 d_k+1) l_k+1 J_l^-1(d_k+1)
 * (MATH.md's rules for (+), (-) and the chain rule, eq. 83-85). Outside the range: the end's
 * Jacobians under QC_RANGE_CLAMP, QC_ERR_OUT_OF_RANGE otherwise.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (not a B-spline),
 * QC_ERR_OUT_OF_RANGE, QC_ERR_OVERFLOW. */
QC_API qc_status qc_trajectory_control_jacobians(const qc_trajectory *traj, double t,
                                                 size_t *first, double J[36]);

/* @@SECTION:BATCH@@ (issue: batch API) */

/* ------------------------------------------------------------------------------------------
 * Batch forms: one call for n elements (docs/batch.md)
 * ------------------------------------------------------------------------------------------
 * qc_<op>_n applies qc_<op> to n elements stored contiguously, element after element: n x 4
 * doubles for quaternions, n x 3 for vectors, n x 9 for matrices (a C-ordered numpy (n, 4)
 * array or a Fortran (4, n) array passes as is). Element i of every array is used only for
 * element i of the outputs. The _1n / _n1 forms broadcast one operand (a single element,
 * double[4]) against n elements of the other.
 *
 * Per element, the result, the checks and their order are exactly those of the single-element
 * function named in each description (same accuracy limits, same statuses). Precision: every
 * result is bitwise equal to the single-element function's, on every dispatch path (stronger
 * than the 1 u per component the batch API promises at least):
 *   - the portable path, and every function without a SIMD kernel on any path, runs the
 *     single-element function's own code per element (bitwise by construction);
 *   - the AVX2 / AVX-512 kernels (compose, between, rotate, rotate_inverse and their broadcast
 *     forms, to_matrix, inverse, normalize, expmap, logmap, boxplus, boxminus, slerp) run the
 *     core's own arithmetic, written once over scalar or vector lanes: the same compensated
 *     (double-double) sums in the same order, the library's own sin/cos and atan polynomials
 *     (no libm), with the exact products a b = p + e taken by one FMA instead of Dekker's
 *     split (the same exact e).
 *     Blocks with an operand where the two could differ (a non-zero component outside
 *     [2^-400, 2^400], a vector or norm outside the core's unscaled range, an expmap angle
 *     beyond 2^24 where the core uses libm) or with a bad element go to the scalar core.
 *     tests/batch checks the equality on every path this CPU has.
 * The single-element qc_compose, qc_rotate and qc_rotate_inverse likewise take a 4-lane vector
 * form on the AVX2 / AVX-512 paths, bitwise equal to the portable path's result.
 *
 * Common arguments and error model of every qc_*_n function:
 *   n          number of elements. n = 0 does nothing and returns QC_OK (arrays may then be
 *              NULL).
 *   first_bad  optional (may be NULL): receives the index of the first element that failed,
 *              or n when none failed.
 *   n_bad      optional (may be NULL): receives the number of elements that failed (0 on
 *              QC_OK).
 * A NULL data array with n > 0 returns QC_ERR_NULL_POINTER before any element is computed
 * (*first_bad = 0, *n_bad = n, no output written). Otherwise every element is computed on its
 * own: valid elements get their results; an element that fails (for the reasons its
 * single-element function lists) keeps its outputs untouched; the return value is the status of
 * the first failing element (QC_OK if none), and qc_last_error_message() names the function,
 * that element's index, the failure count and the argument at fault.
 * Inputs are never modified, except through an output that is the same array (in-place use: an
 * output may be exactly the same memory as an input of the same shape, e.g.
 * qc_compose_n(n, q, p, q, NULL, NULL); partially overlapping arrays are not allowed).
 * Thread-safe and reentrant, like every function of this header.
 */

/* out_i = q_i p_i (qc_compose, eq. 3), q, p, out: n x 4. */
QC_API qc_status qc_compose_n(size_t n, const double *q, const double *p, double *out,
                              size_t *first_bad, size_t *n_bad);

/* out_i = q p_i (qc_compose, eq. 3) for one q (double[4]): one rotation applied after many
 * (with unit quaternions, R(out_i) = R(q) R(p_i)). p, out: n x 4. */
QC_API qc_status qc_compose_1n(size_t n, const double q[4], const double *p, double *out,
                               size_t *first_bad, size_t *n_bad);

/* out_i = q_i p (qc_compose, eq. 3) for one p (double[4]): many rotations composed with one
 * applied first. q, out: n x 4. */
QC_API qc_status qc_compose_n1(size_t n, const double *q, const double p[4], double *out,
                               size_t *first_bad, size_t *n_bad);

/* out_i = q_i^-1 (qc_inverse, eq. 4), q, out: n x 4. */
QC_API qc_status qc_inverse_n(size_t n, const double *q, double *out, size_t *first_bad,
                              size_t *n_bad);

/* out_i = q_i / |q_i| (qc_normalize), q, out: n x 4. */
QC_API qc_status qc_normalize_n(size_t n, const double *q, double *out, size_t *first_bad,
                                size_t *n_bad);

/* out_i = R(q_i) v_i (qc_rotate, eq. 17). q: n x 4 (unit), v, out: n x 3. */
QC_API qc_status qc_rotate_n(size_t n, const double *q, const double *v, double *out,
                             size_t *first_bad, size_t *n_bad);

/* out_i = R(q) v_i (qc_rotate, eq. 17): one rotation q (double[4], unit) applied to n vectors.
 * v, out: n x 3. */
QC_API qc_status qc_rotate_1n(size_t n, const double q[4], const double *v, double *out,
                              size_t *first_bad, size_t *n_bad);

/* out_i = R(q_i)^T v_i (qc_rotate_inverse). q: n x 4 (unit), v, out: n x 3. */
QC_API qc_status qc_rotate_inverse_n(size_t n, const double *q, const double *v, double *out,
                                     size_t *first_bad, size_t *n_bad);

/* out_i = R(q)^T v_i (qc_rotate_inverse) for one q (double[4], unit). v, out: n x 3. */
QC_API qc_status qc_rotate_inverse_1n(size_t n, const double q[4], const double *v,
                                      double *out, size_t *first_bad, size_t *n_bad);

/* q_i = Exp(v_i) (qc_expmap, eq. 13, 15). v: n x 3 (radians), q: n x 4. */
QC_API qc_status qc_expmap_n(size_t n, const double *v, double *q, size_t *first_bad,
                             size_t *n_bad);

/* v_i = Log(q_i) (qc_logmap), shortest branch. q: n x 4 (unit), v: n x 3 (radians). */
QC_API qc_status qc_logmap_n(size_t n, const double *q, double *v, size_t *first_bad,
                             size_t *n_bad);

/* R_i = R(q_i) (qc_to_matrix, eq. 16), row-major. q: n x 4 (unit), R: n x 9. */
QC_API qc_status qc_to_matrix_n(size_t n, const double *q, double *R, size_t *first_bad,
                                size_t *n_bad);

/* q_i with R(q_i) = R_i (qc_from_matrix: Shepperd's method, canonical q0 >= 0, same
 * orthonormality test). R: n x 9 (row-major), q: n x 4. */
QC_API qc_status qc_from_matrix_n(size_t n, const double *R, double *q, size_t *first_bad,
                                  size_t *n_bad);

/* out_i = q_i (+) v_i = q_i Exp(v_i) (qc_boxplus, eq. 32). q: n x 4 (unit), v: n x 3
 * (radians), out: n x 4. Per element: qc_boxplus's checks and errors. */
QC_API qc_status qc_boxplus_n(size_t n, const double *q, const double *v, double *out,
                              size_t *first_bad, size_t *n_bad);

/* out_i = q_i (-) p_i = Log(p_i^-1 q_i) (qc_boxminus, eq. 33), shortest branch.
 * q, p: n x 4 (unit), out: n x 3 (radians). Per element: qc_boxminus's checks and errors. */
QC_API qc_status qc_boxminus_n(size_t n, const double *q, const double *p, double *out,
                               size_t *first_bad, size_t *n_bad);

/* out_i = q1_i^-1 q2_i (qc_between, eq. 57). q1, q2: n x 4 (unit), out: n x 4.
 * Per element: qc_between's checks and errors. */
QC_API qc_status qc_between_n(size_t n, const double *q1, const double *q2, double *out,
                              size_t *first_bad, size_t *n_bad);

/* out_i = slerp(q1_i, q2_i, eta_i) = q1_i (+) eta_i (q2_i (-) q1_i) (qc_slerp, eq. 35,
 * shortest path; any finite eta_i). q1, q2, out: n x 4 (q1, q2 unit), eta: n doubles (NULL
 * with n > 0: QC_ERR_NULL_POINTER). Per element: qc_slerp's checks and errors. */
QC_API qc_status qc_slerp_n(size_t n, const double *q1, const double *q2, const double *eta,
                            double *out, size_t *first_bad, size_t *n_bad);

/* As qc_slerp_n with the same eta for every element. A non-finite eta fails every element
 * (QC_ERR_NOT_FINITE, *n_bad = n). */
QC_API qc_status qc_slerp_n_scalar(size_t n, const double *q1, const double *q2, double eta,
                                   double *out, size_t *first_bad, size_t *n_bad);

/* Jacobians of q1_i q2_i, element by element qc_jacobian_compose(q1_i, q2_i, J1_i, J2_i)
 * (eq. 74-75, convention eq. 67): J1_i = R(q2_i)^T, J2_i = I, row-major 3 x 3.
 * q1, q2: n x 4 (unit); J1, J2: n x 9, either may be NULL (not computed) but not both
 * (QC_ERR_INVALID_ARGUMENT before any element, *first_bad = 0, *n_bad = n).
 * Per element: qc_jacobian_compose's checks and errors. */
QC_API qc_status qc_jacobian_compose_n(size_t n, const double *q1, const double *q2,
                                       double *J1, double *J2, size_t *first_bad,
                                       size_t *n_bad);

/* Jacobians of R(q_i) v_i, element by element qc_jacobian_rotate(q_i, v_i, Jq_i, Jv_i):
 * Jq_i = -R(q_i) [v_i x], Jv_i = R(q_i), row-major 3 x 3. q: n x 4 (unit), v: n x 3;
 * Jq, Jv: n x 9, either may be NULL but not both (QC_ERR_INVALID_ARGUMENT, as above).
 * Per element: qc_jacobian_rotate's checks and errors. */
QC_API qc_status qc_jacobian_rotate_n(size_t n, const double *q, const double *v, double *Jq,
                                      double *Jv, size_t *first_bad, size_t *n_bad);

/* Jacobians of q_i (+) v_i, element by element qc_jacobian_boxplus(q_i, v_i, Jq_i, Jv_i):
 * Jq_i = R(Exp(v_i))^T, Jv_i = J_r(v_i), row-major 3 x 3. q: n x 4 (unit), v: n x 3;
 * Jq, Jv: n x 9, either may be NULL but not both (QC_ERR_INVALID_ARGUMENT, as above).
 * Per element: qc_jacobian_boxplus's checks and errors. */
QC_API qc_status qc_jacobian_boxplus_n(size_t n, const double *q, const double *v, double *Jq,
                                       double *Jv, size_t *first_bad, size_t *n_bad);

/* Jacobians of d_i = q_i (-) p_i, element by element qc_jacobian_boxminus(q_i, p_i, Jq_i,
 * Jp_i): Jq_i = J_r^-1(d_i), Jp_i = -J_l^-1(d_i), row-major 3 x 3. q, p: n x 4 (unit);
 * Jq, Jp: n x 9, either may be NULL but not both (QC_ERR_INVALID_ARGUMENT, as above).
 * Per element: qc_jacobian_boxminus's checks and errors. */
QC_API qc_status qc_jacobian_boxminus_n(size_t n, const double *q, const double *p, double *Jq,
                                        double *Jp, size_t *first_bad, size_t *n_bad);

/* ------------------------------------------------------------------------------------------
 * Dispatch of the batch kernels
 * ------------------------------------------------------------------------------------------
 * The batch functions run one of three code paths: "portable" (baseline x86-64 or any other
 * architecture), "avx2" (AVX2 + FMA CPUs) and "avx512" (AVX-512 F/DQ/VL CPUs). By default the
 * best path the CPU supports is chosen once, at the first batch call (thread-safe). The
 * environment variable QUATCALC_DISPATCH = portable | avx2 | avx512 | auto, read at that first
 * call, forces a path; a value that is unknown or names a path the CPU lacks is ignored (the
 * automatic choice is used; qc_batch_dispatch_name() tells what runs). */

/* Forces the path `name` ("portable", "avx2", "avx512") for all threads from now on, or
 * "auto" to return to the automatic choice (CPU detection; the environment variable is not
 * re-read). Calls running concurrently finish on the path they started with.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_INVALID_ARGUMENT (unknown name, or a path that this CPU
 * or this build does not support: the active path is then unchanged). */
QC_API qc_status qc_batch_set_dispatch(const char *name);

/* The name of the active path: "portable", "avx2" or "avx512" (static storage). Never fails. */
QC_API const char *qc_batch_dispatch_name(void);

/* *out = 1 if the path `name` ("portable", "avx2", "avx512") can run on this CPU and build,
 * else 0.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_INVALID_ARGUMENT (unknown name). */
QC_API qc_status qc_batch_dispatch_supported(const char *name, int32_t *out);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* QUATCALC_H */

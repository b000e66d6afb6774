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
 * give the same result). Neighbouring samples must be less than pi radians apart (sampling fast
 * enough for the motion); larger steps alias. Orders of accuracy in the sample spacing h:
 *   method            omega (samples used)                       alpha
 *   QC_DIFF_FORWARD   1 (i, i+1; backward at the last sample)    1 (i..i+2)
 *   QC_DIFF_BACKWARD  1 (i-1, i; forward at the first sample)    1 (i-2..i)
 *   QC_DIFF_CENTRAL   2 (i-1..i+1; one-sided 3 at the ends)      2 (i-1..i+1; 4 at the ends)
 *   QC_DIFF_FOURTH    4 (i-2..i+2; shifted at the ends)          4 (i-2..i+2; 6 at the ends)
 * (alpha's interior orders 2 and 4 hold for uniform or smoothly varying spacing; an abrupt
 * change of spacing costs one order there.) Minimum n: omega 2, 2, 3, 5; alpha 3, 3, 4, 6. */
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
 * (t not strictly increasing), QC_ERR_NOT_UNIT, QC_ERR_NOMEM, QC_ERR_OVERFLOW. */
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
 * omega and returns 0, or returns non-zero to stop the integration (the caller then gets
 * QC_ERR_INVALID_ARGUMENT and a message with the returned value and t). `user` is passed
 * through unchanged. Usable from ctypes (CFUNCTYPE(c_int32, c_double, c_void_p,
 * POINTER(c_double))) and Fortran (a bind(c) function with value arguments t and user). */
typedef int32_t (*qc_rate_fn)(double t, void *user, double omega[3]);

/* q1 = q(t1) from q(t0) = q0/|q0| and the body rate omega(t) = fn(t, user), by Magnus-4 with
 * Gauss points (table above; fn is called twice per step, never at t0 or t1 themselves):
 *   steps > 0, tolerance = 0: `steps` equal steps (order 4);
 *   steps = 0, tolerance > 0: adaptive steps by step doubling. A step of length h is accepted
 *     when |(two half steps) (-) (one step)|/15 <= tolerance |h|/|t1 - t0|, so the attitude
 *     error at t1 is of the order of `tolerance` radians; the two half steps are kept (no
 *     extrapolation, no renormalisation); h changes by 0.9 (allowed/error)^(1/5), within a
 *     factor 1/5 to 4. At most 10^7 accepted steps.
 * t1 < t0 integrates backward; t1 = t0 gives q1 = q0/|q0|. *steps_taken (may be NULL) receives
 * the number of accepted steps, also on failure. fn must be reentrant if this is called from
 * several threads.
 * Errors: QC_ERR_NULL_POINTER (fn, q0, q1), QC_ERR_NOT_FINITE (q0, t0, t1, tolerance, or an
 * omega returned by fn), QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT (both or neither of steps and
 * tolerance given, negative tolerance, fn returned non-zero), QC_ERR_NOT_CONVERGED (more than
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
 * Keyframe signs are aligned on creation (q_i . q_i+1 >= 0), so q(t) is continuous in R^4.
 * omega and alpha are body-frame angular velocity and acceleration (eq. 41), per unit of t.
 * Kinds (eta = (t - t_i)/(t_i+1 - t_i) on [t_i, t_i+1]):
 *   QC_TRAJ_SLERP     q_i (+) eta (q_i+1 (-) q_i) (eq. 35, section 3.1); omega constant on each
 *                     interval, alpha = 0 inside (C0). n >= 2. Range [t_0, t_n-1].
 *   QC_TRAJ_SQUAD     Shoemake's SQUAD: slerp(slerp(q_i, q_i+1, eta), slerp(s_i, s_i+1, eta),
 *                     2 eta (1 - eta)), inner points s_i = q_i (+) -((q_i+1 (-) q_i) +
 *                     (q_i-1 (-) q_i))/4, s_0 = q_0, s_n-1 = q_n-1 (every slerp on the shortest
 *                     path); omega, alpha analytic (chain rule). C1 on uniform spacing. n >= 2.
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
 * before the arrays are read), QC_ERR_NOT_CONVERGED (CUBIC_C2: its fixed-point solve did not
 * converge; a safeguard, not seen in tests with up to 3 rad between keyframes),
 * QC_ERR_OVERFLOW (derivatives not representable, e.g. intervals of 1e-310). */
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

/* @@SECTION:EULER@@ (rotation representations: Euler and Tait-Bryan angles) */

/* ------------------------------------------------------------------------------------------
 * Euler and Tait-Bryan angles (docs/euler.md)
 * ------------------------------------------------------------------------------------------
 * A sequence constant QC_EULER_INTRINSIC_<ABC> or QC_EULER_EXTRINSIC_<ABC> names three axes A,
 * B, C (X, Y or Z) and the angles angles[0], angles[1], angles[2] (radians) about them, in
 * that order, with E_X(t) = [cos(t/2), sin(t/2) e_X] (eq. 15, active, right-handed):
 *   intrinsic  q = E_A(angles[0]) E_B(angles[1]) E_C(angles[2]): rotate about A, then about
 *              the rotated B, then about the twice-rotated C (R(q) = R_A R_B R_C);
 *   extrinsic  q = E_C(angles[2]) E_B(angles[1]) E_A(angles[0]): rotate about the fixed A
 *              first, then the fixed B, then the fixed C.
 * An extrinsic ABC sequence is the intrinsic CBA one with the angles in reverse order.
 * Tait-Bryan sequences have three different axes (XYZ, ...), proper Euler sequences A = C
 * (ZXZ, ...). Codes 0 ... 23 (every other value is QC_ERR_INVALID_ARGUMENT).
 * Yaw, pitch and roll (aerospace 3-2-1, ROS RPY): QC_EULER_INTRINSIC_ZYX, angles
 * [yaw, pitch, roll], q = E_Z(yaw) E_Y(pitch) E_X(roll); body x forward, z down or up as your
 * frames define (the angles do not depend on it). docs/conventions.md maps SciPy, Eigen, ROS.
 * Ranges returned: angles[0] and angles[2] in (-pi, pi]; angles[1] in [-pi/2, pi/2]
 * (Tait-Bryan) or [0, pi] (proper Euler). Inputs may be any finite angles.
 * Gimbal lock: angles[1] within qc_euler_gimbal_tolerance() (1e-6 rad) of its singular value
 * (+-pi/2, or 0 and pi). There angles[0] and angles[2] are individually ill-conditioned (only
 * their sum or difference is determined well), the angle Jacobian and the Euler rates of an
 * angular velocity give QC_ERR_DOMAIN, and the conversions to angles report it in *gimbal.
 * The angles returned always reproduce the rotation: qc_from_euler(seq, angles) = +-q to
 * rounding at every distance from the singularity. Exactly at it (and within 2^-60 rad of it,
 * where the split between the two angles changes the rotation by less than 0.01 u)
 * angles[2] = 0 and angles[0] carries the whole turn: a deterministic convention.
 * Accuracy (tests/euler against 113-bit and MPFR references, u = 2^-53): qc_from_euler within
 * 1.5 u normwise; qc_to_euler's angles within 2 u normwise relative to max(|angles|, 1) when
 * angles[1] is at least 1e-6 rad from the singularity, and the round trip within 2 u at every
 * distance down to 0 (docs/euler.md has the tables).
 * ------------------------------------------------------------------------------------------ */
#define QC_EULER_INTRINSIC_XYZ 0
#define QC_EULER_INTRINSIC_XZY 1
#define QC_EULER_INTRINSIC_YXZ 2
#define QC_EULER_INTRINSIC_YZX 3
#define QC_EULER_INTRINSIC_ZXY 4
#define QC_EULER_INTRINSIC_ZYX 5
#define QC_EULER_INTRINSIC_XYX 6
#define QC_EULER_INTRINSIC_XZX 7
#define QC_EULER_INTRINSIC_YXY 8
#define QC_EULER_INTRINSIC_YZY 9
#define QC_EULER_INTRINSIC_ZXZ 10
#define QC_EULER_INTRINSIC_ZYZ 11
#define QC_EULER_EXTRINSIC_XYZ 12
#define QC_EULER_EXTRINSIC_XZY 13
#define QC_EULER_EXTRINSIC_YXZ 14
#define QC_EULER_EXTRINSIC_YZX 15
#define QC_EULER_EXTRINSIC_ZXY 16
#define QC_EULER_EXTRINSIC_ZYX 17
#define QC_EULER_EXTRINSIC_XYX 18
#define QC_EULER_EXTRINSIC_XZX 19
#define QC_EULER_EXTRINSIC_YXY 20
#define QC_EULER_EXTRINSIC_YZY 21
#define QC_EULER_EXTRINSIC_ZXZ 22
#define QC_EULER_EXTRINSIC_ZYZ 23

/* The gimbal-lock tolerance of the Euler functions: 1e-6 rad (above). Never fails. */
QC_API double qc_euler_gimbal_tolerance(void);

/* q = the rotation of the angles `angles` (radians) in sequence `seq` (a QC_EULER_* code):
 * the three axis quaternions multiplied in double-double, each component rounded once. Any
 * finite angles; the sign of q is that of the product (q0 may be negative).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (unknown seq). */
QC_API qc_status qc_from_euler(int32_t seq, const double angles[3], double q[4]);

/* angles = the angles of the rotation q in sequence seq, in the ranges above, by the direct
 * quaternion method of Bernardes and Viollet (2022, the general algorithm SciPy uses) with the
 * steps that decide the first and third angles in double-double. q and -q give the same
 * angles. *gimbal = 1 at gimbal lock (above: angles[2] may then be 0 by convention), else 0;
 * gimbal may be NULL.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT
 * (unknown seq). */
QC_API qc_status qc_to_euler(int32_t seq, const double q[4], double angles[3], int32_t *gimbal);

/* R = the rotation matrix (row-major, R(q) of eq. 16) of the angles in sequence seq: the three
 * axis matrices multiplied in double-double, each entry rounded once.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (unknown seq). */
QC_API qc_status qc_matrix_from_euler(int32_t seq, const double angles[3], double R[9]);

/* angles = the angles of the rotation matrix R (row-major) in sequence seq: qc_from_matrix's
 * quaternion (the rotation nearest to R), then qc_to_euler. gimbal may be NULL.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (unknown seq),
 * QC_ERR_NOT_ROTATION (as qc_from_matrix). */
QC_API qc_status qc_matrix_to_euler(int32_t seq, const double R[9], double angles[3],
                                    int32_t *gimbal);

/* J = the Jacobian of qc_from_euler in eq. 67's convention, q(angles + d) (-) q(angles) =
 * J d + O(|d|^2) (row-major 3 x 3): column n is the axis of angle n in the body frame, for an
 * intrinsic ABC sequence R_C(angles[2])^T R_B(angles[1])^T e_A, R_C(angles[2])^T e_B, e_C. It
 * is the body-frame matrix M of qc_angular_velocity_from_euler_rates. Defined everywhere; its
 * rank is 2 at exact gimbal lock.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (unknown seq). */
QC_API qc_status qc_jacobian_from_euler(int32_t seq, const double angles[3], double J[9]);

/* J = the Jacobian of qc_to_euler: angles(q (+) d) - angles(q) = J d + O(|d|^2) (plain
 * difference of the angles, away from the +-pi wrap), the inverse of qc_jacobian_from_euler at
 * angles(q). Its entries grow like 1/distance near gimbal lock.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT
 * (unknown seq), QC_ERR_DOMAIN (q at gimbal lock). */
QC_API qc_status qc_jacobian_to_euler(int32_t seq, const double q[4], double J[9]);

/* omega = M rates: the angular velocity of q(t) = qc_from_euler(seq, angles(t)) when the
 * angles change at rates = d angles / dt (rad per unit of time), in the body frame
 * (frame = QC_FRAME_BODY, eq. 41's omega) or the world frame (QC_FRAME_WORLD: R(q) times it).
 * M's columns are the angles' axes in that frame; body frame as qc_jacobian_from_euler, world
 * frame e_A, R_A(angles[0]) e_B, R_A(angles[0]) R_B(angles[1]) e_C for an intrinsic ABC
 * sequence. For yaw-pitch-roll (QC_EULER_INTRINSIC_ZYX, p = pitch, r = roll) the body frame's
 * M is the aerospace 3-2-1 matrix [[-sin p, 0, 1], [cos p sin r, cos r, 0],
 * [cos p cos r, -sin r, 0]].
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (unknown seq or
 * frame), QC_ERR_OVERFLOW. */
QC_API qc_status qc_angular_velocity_from_euler_rates(int32_t seq, int32_t frame,
                                                      const double angles[3],
                                                      const double rates[3], double omega[3]);

/* rates = M^-1 omega, the Euler angle rates that give the angular velocity omega (in frame
 * `frame`, as above) at the angles `angles`. Singular at gimbal lock: |sin angles[1]| (proper)
 * or |cos angles[1]| (Tait-Bryan) <= qc_euler_gimbal_tolerance() gives QC_ERR_DOMAIN.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (unknown seq or
 * frame), QC_ERR_DOMAIN (gimbal lock), QC_ERR_OVERFLOW. */
QC_API qc_status qc_euler_rates_from_angular_velocity(int32_t seq, int32_t frame,
                                                      const double angles[3],
                                                      const double omega[3], double rates[3]);

/* q_i = qc_from_euler(seq, angles_i). angles: n x 3, q: n x 4; batch conventions of the BATCH
 * section (first_bad, n_bad, per-element failures). */
QC_API qc_status qc_from_euler_n(size_t n, int32_t seq, const double *angles, double *q,
                                 size_t *first_bad, size_t *n_bad);

/* angles_i = qc_to_euler(seq, q_i) without the gimbal flags (element i is at gimbal lock when
 * its angles[1] is within qc_euler_gimbal_tolerance() of the singular value). q: n x 4 (unit),
 * angles: n x 3. Batch conventions of the BATCH section. */
QC_API qc_status qc_to_euler_n(size_t n, int32_t seq, const double *q, double *angles,
                               size_t *first_bad, size_t *n_bad);

/* R_i = qc_matrix_from_euler(seq, angles_i). angles: n x 3, R: n x 9 (row-major). Batch
 * conventions of the BATCH section. */
QC_API qc_status qc_matrix_from_euler_n(size_t n, int32_t seq, const double *angles, double *R,
                                        size_t *first_bad, size_t *n_bad);

/* angles_i = qc_matrix_to_euler(seq, R_i) without the gimbal flags. R: n x 9 (row-major
 * rotations), angles: n x 3. Batch conventions of the BATCH section. */
QC_API qc_status qc_matrix_to_euler_n(size_t n, int32_t seq, const double *R, double *angles,
                                      size_t *first_bad, size_t *n_bad);

/* @@SECTION:RODRIGUES@@ (rotation representations: modified Rodrigues parameters, Gibbs vectors) */

/* ------------------------------------------------------------------------------------------
 * Rodrigues parameters (docs/rodrigues.md). For the rotation by theta about the unit axis u,
 * q = [cos(theta/2), sin(theta/2) u]:
 *   modified Rodrigues parameters (MRP)  sigma = qv/(1 + q0) = u tan(theta/4)
 *   Gibbs vector (classical Rodrigues)   g = qv/q0 = u tan(theta/2)
 * The MRP of -q is the "shadow" -sigma/|sigma|^2 of the MRP of q (the same rotation);
 * |sigma| <= 1 exactly when q0 >= 0. A Gibbs vector is the same for q and -q and infinite at
 * theta = pi. Quaternion arguments are rotations (taken as q/|q|, unit tolerance as above).
 * ------------------------------------------------------------------------------------------ */

/* qc_to_mrp's choice between the two MRP sets: QC_MRP_SHORTEST, |sigma| <= 1, the MRP of the
 * representative with q0 >= 0 (the same for q and -q; at theta = pi, |sigma| = 1 and
 * qc_canonicalize's sign rule picks the set); QC_MRP_AS_GIVEN, the MRP of q with its own sign
 * (the shadow set when q0 < 0, for filters that switch sets themselves). */
#define QC_MRP_SHORTEST 0
#define QC_MRP_AS_GIVEN 1

/* sigma = the MRP of the rotation q in the set `mode` (QC_MRP_SHORTEST or QC_MRP_AS_GIVEN):
 * qv/(|q| + q0), and for q0 < 0 (QC_MRP_AS_GIVEN) qv (|q| - q0)/|qv|^2 (the same value without
 * the cancellation of |q| + q0).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT
 * (unknown mode), QC_ERR_DOMAIN (QC_MRP_AS_GIVEN with qv = 0 and q0 < 0: no MRP),
 * QC_ERR_OVERFLOW (QC_MRP_AS_GIVEN, |sigma| beyond DBL_MAX). */
QC_API qc_status qc_to_mrp(const double q[4], int32_t mode, double sigma[3]);

/* q = [1 - |sigma|^2, 2 sigma] / (1 + |sigma|^2), the unit quaternion of the MRP sigma (any
 * finite sigma; |sigma| > 1 gives q0 < 0; computed from -shadow(sigma) there, so nothing
 * overflows). Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE. */
QC_API qc_status qc_from_mrp(const double sigma[3], double q[4]);

/* out = the shadow MRP -sigma/|sigma|^2 (the same rotation, the other set).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_DOMAIN (sigma = 0: the shadow of the
 * identity is at infinity), QC_ERR_OVERFLOW. */
QC_API qc_status qc_mrp_shadow(const double sigma[3], double out[3]);

/* J = the Jacobian of qc_to_mrp(q, mode): sigma(q (+) d) - sigma(q) = J d + O(|d|^2),
 * J = B(sigma)/4 with B(sigma) = (1 - |sigma|^2) I + 2 [sigma x] + 2 sigma sigma^T (row-major).
 * QC_MRP_SHORTEST switches sets at theta = pi, where sigma jumps: J is that of the set returned.
 * Errors: as qc_to_mrp. */
QC_API qc_status qc_jacobian_to_mrp(const double q[4], int32_t mode, double J[9]);

/* J = the Jacobian of qc_from_mrp in eq. 67's convention, q(sigma + d) (-) q(sigma) = J d +
 * O(|d|^2): J = 4 B(sigma)^T / (1 + |sigma|^2)^2 = 4 B(sigma)^-1, evaluated as
 * 2 ((1 + q0)(q0 I - [qv x]) + qv qv^T) with q = qc_from_mrp(sigma) (bounded for any sigma).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE. */
QC_API qc_status qc_jacobian_from_mrp(const double sigma[3], double J[9]);

/* sigma_dot = B(sigma) omega / 4: the rate of the MRP of q(t) whose body rate is omega (eq. 41;
 * rad per unit of time). Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_OVERFLOW. */
QC_API qc_status qc_mrp_rate_from_body_rate(const double sigma[3], const double omega[3],
                                            double sigma_dot[3]);

/* omega = 4 B(sigma)^T sigma_dot / (1 + |sigma|^2)^2 (qc_jacobian_from_mrp times sigma_dot):
 * the body rate of q(t) = qc_from_mrp(sigma(t)) from the MRP rate sigma_dot.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_OVERFLOW. */
QC_API qc_status qc_body_rate_from_mrp_rate(const double sigma[3], const double sigma_dot[3],
                                            double omega[3]);

/* g = qv/q0, the Gibbs vector of the rotation q (the same for q and -q).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_DOMAIN (q0 = 0: a
 * rotation by 180 degrees has no Gibbs vector), QC_ERR_OVERFLOW (|g| beyond DBL_MAX, within
 * ~1e-308 of 180 degrees). */
QC_API qc_status qc_to_gibbs(const double q[4], double g[3]);

/* q = [1, g]/sqrt(1 + |g|^2), the rotation of the Gibbs vector g (q0 > 0; any finite g).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE. */
QC_API qc_status qc_from_gibbs(const double g[3], double q[4]);

/* sigma_i = qc_to_mrp(q_i, mode). q: n x 4, sigma: n x 3; batch conventions of the BATCH
 * section (first_bad, n_bad, per-element failures). */
QC_API qc_status qc_to_mrp_n(size_t n, const double *q, int32_t mode, double *sigma,
                             size_t *first_bad, size_t *n_bad);

/* q_i = qc_from_mrp(sigma_i). sigma: n x 3, q: n x 4; batch conventions of the BATCH section. */
QC_API qc_status qc_from_mrp_n(size_t n, const double *sigma, double *q, size_t *first_bad,
                               size_t *n_bad);

/* out_i = qc_mrp_shadow(sigma_i). sigma, out: n x 3; batch conventions of the BATCH section. */
QC_API qc_status qc_mrp_shadow_n(size_t n, const double *sigma, double *out, size_t *first_bad,
                                 size_t *n_bad);

/* g_i = qc_to_gibbs(q_i). q: n x 4, g: n x 3; batch conventions of the BATCH section. */
QC_API qc_status qc_to_gibbs_n(size_t n, const double *q, double *g, size_t *first_bad,
                               size_t *n_bad);

/* q_i = qc_from_gibbs(g_i). g: n x 3, q: n x 4; batch conventions of the BATCH section. */
QC_API qc_status qc_from_gibbs_n(size_t n, const double *g, double *q, size_t *first_bad,
                                 size_t *n_bad);

/* @@SECTION:ALIGNMENT@@ (rotation estimation: shortest arc, Wahba's problem) */

/* ------------------------------------------------------------------------------------------
 * Rotations from vectors (docs/alignment.md)
 * ------------------------------------------------------------------------------------------ */

/* q = the shortest-arc rotation taking the direction of a to the direction of b (any non-zero
 * lengths): R(q) a/|a| = b/|b|, by the smallest angle, about a x b; q0 >= 0. The cross and dot
 * products are exact products summed in double-double (within 2 u normwise for nearly parallel
 * vectors, 2.5 u for any pair; no cancellation for nearly opposite ones). Exactly parallel:
 * the identity. Exactly opposite: the half turn about a x e_m / |a x e_m|, e_m the coordinate
 * axis of a's smallest component in magnitude (the first of equal ones), a deterministic
 * perpendicular axis.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_ZERO_AXIS (a or b zero). */
QC_API qc_status qc_rotation_between_vectors(const double a[3], const double b[3], double q[4]);

/* q_i = qc_rotation_between_vectors(a_i, b_i). a, b: n x 3, q: n x 4; batch conventions of the
 * BATCH section (first_bad, n_bad, per-element failures). */
QC_API qc_status qc_rotation_between_vectors_n(size_t n, const double *a, const double *b,
                                               double *q, size_t *first_bad, size_t *n_bad);

/* Wahba's problem (weighted Kabsch): q = the rotation minimising
 *   L(q) = 1/2 sum_i w_i |b_i - R(q) a_i|^2
 * over n pairs (a_i, b_i) (a, b: n x 3, any lengths) with weights w (n, w_i >= 0): R(q) maps
 * the a_i onto the b_i (SciPy's Rotation.align_vectors(a, b) maps its b onto its a: the same
 * problem is Rotation.align_vectors(b, a)). q0 >= 0.
 * Method: B = sum w_i b_i a_i^T in double-double, its SVD by two-sided Jacobi rotations
 * (backward stable; the small singular values that fix the rotation about the dominant
 * direction of a nearly collinear set are accurate to u sigma1 absolute, where QUEST's
 * characteristic polynomial loses up to half the digits), R = U diag(1, 1, det U V^T) V^T,
 * then two Newton steps on the optimality condition (M = R^T B symmetric) evaluated in
 * double-double, which remove the SVD's own rounding (of order u sigma1/gap for nearly
 * degenerate sets).
 * Optional outputs: loss, cov and unique may be NULL (not computed). *loss = L(q) (summed
 * directly); cov = the 3 x 3 covariance (row-major) of d in q_true = q (+) d (eq. 32's
 * tangent, in the frame of the a_i):
 * cov = (tr(M) I - sym(M))^-1, M = R(q)^T B, the inverse Hessian of L (Markley and Crassidis
 * 2014, transformed to the right perturbation); for b_i = R a_i + e_i with e_i ~ N(0, s_i^2 I)
 * and w_i = 1/s_i^2 it is the estimate's covariance to first order; *unique = 1 when the
 * minimiser is unique, else 0.
 * Degenerate sets (*unique = 0): a single pair with w > 0 and non-zero vectors gives
 * qc_rotation_between_vectors(a_i, b_i) (as SciPy does); collinear sets (all a_i on one line,
 * all b_i on one line; detected as sigma2 + d sigma3 <= 2^-45 sigma1) give the minimal
 * solution, the shortest arc between the dominant directions; the rotation about that line
 * is then free, so cov requested gives QC_ERR_DOMAIN.
 * Pairs with w_i = 0 or a zero vector take no part. Bad elements (non-finite, negative weight)
 * are reported as in the batch API: *first_bad (may be NULL) = the first one's index, or n;
 * *n_bad (may be NULL) = their number; the call then fails and writes nothing else.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_INVALID_ARGUMENT (a negative weight),
 * QC_ERR_TOO_FEW_SAMPLES (no pair with w > 0 and non-zero vectors, n = 0), QC_ERR_DOMAIN (cov
 * requested for a degenerate set), QC_ERR_OVERFLOW (loss or cov not representable). */
QC_API qc_status qc_align_vectors(size_t n, const double *a, const double *b, const double *w,
                                  double q[4], double *loss, double cov[9], int32_t *unique,
                                  size_t *first_bad, size_t *n_bad);

/* @@SECTION:MEAN@@ (rotation estimation: chordal and geodesic means) */

/* ------------------------------------------------------------------------------------------
 * Averages of n rotations q (n x 4, each taken as q_i/|q_i|, either sign) with weights w (n,
 * w_i >= 0, at least one positive; a common scale of the weights does not matter)
 * (docs/mean.md). Bad elements (non-finite, not unit, negative weight) are reported as in the
 * batch API, *first_bad and *n_bad (optional) receiving the first one's index (or n) and their
 * number; then the call fails and writes nothing else. The result is canonical (q0 >= 0).
 * ------------------------------------------------------------------------------------------ */

/* out = the weighted chordal mean: the rotation minimising sum_i w_i ||R(out) - R(q_i)||_F^2,
 * the unit eigenvector of the largest eigenvalue of M = sum w_i q_i q_i^T (Markley, Cheng,
 * Crassidis and Oshman 2007); q_i and -q_i count alike (sign invariant). first_bad and n_bad
 * may be NULL.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_INVALID_ARGUMENT
 * (a negative weight), QC_ERR_TOO_FEW_SAMPLES (n = 0 or no positive weight), QC_ERR_DOMAIN
 * (the two largest eigenvalues of M agree within 2^-40 relative: no unique mean). */
QC_API qc_status qc_mean_chordal(size_t n, const double *q, const double *w, double out[4],
                                 size_t *first_bad, size_t *n_bad);

/* out = the weighted geodesic (Karcher) mean, the rotation m minimising
 * sum_i w_i |q_i (-) m|^2, by Gauss-Newton from the chordal mean: with r_i = q_i (-) m and
 * J_i = J_l^-1(r_i) (the Jacobian of (-) in its second argument, negated),
 * d = (sum w J^T J)^-1 sum w J^T r, m <- m (+) d, until |d| <= tolerance (radians, > 0) or
 * max_iterations steps (1 ... 1000000) have been made. cov = the dispersion
 * sum w_i r_i r_i^T / sum w_i at the mean (3 x 3 row-major, rad^2, in m's body frame:
 * q_i = m (+) r_i). cov, first_bad and n_bad may be NULL. The minimiser is unique when the
 * rotations lie within a ball of radius pi/2; for wider sets this finds a local one.
 * Errors: as qc_mean_chordal, and QC_ERR_INVALID_ARGUMENT (tolerance <= 0, max_iterations out
 * of range), QC_ERR_NOT_CONVERGED (|d| > tolerance after max_iterations steps; out untouched). */
QC_API qc_status qc_mean_karcher(size_t n, const double *q, const double *w, double tolerance,
                                 int32_t max_iterations, double out[4], double cov[9],
                                 size_t *first_bad, size_t *n_bad);

/* @@SECTION:RANDOM@@ (random rotations: Shoemake, counter-based generator) */

/* ------------------------------------------------------------------------------------------
 * Random rotations (docs/random.md). Uniform means the Haar measure of SO(3): the angle
 * theta in [0, pi] has density (1 - cos theta)/pi ((theta - sin theta)/pi is uniform on
 * [0, 1]) and the axis is uniform on the sphere.
 * The generator is counter-based: element `index` of stream `seed` is a pure function of
 * (seed, index), computed with Philox4x32-10 (Salmon et al. 2011; key = seed, counter =
 * (index, block, 0)), integer arithmetic, IEEE +, -, *, /, sqrt and the library's own sine,
 * cosine and logarithm: the same bits on every platform, thread and dispatch path, and batches
 * may be split and filled in any order or in parallel. docs/random.md defines the bit stream.
 * ------------------------------------------------------------------------------------------ */

/* q = Shoemake's uniform rotation of three numbers u (each in [0, 1]; uniform and independent
 * ones give a uniform rotation): r1 = sqrt(1 - u[0]), r2 = sqrt(u[0]), a1 = 2 pi u[1],
 * a2 = 2 pi u[2], q = [r2 cos a2, r1 sin a1, r1 cos a1, r2 sin a2] (Graphics Gems III, 1992).
 * For users with their own generator.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_DOMAIN (a u[k] outside [0, 1]). */
QC_API qc_status qc_uniform_rotation(const double u[3], double q[4]);

/* q_i = qc_uniform_rotation(u_i). u: n x 3, q: n x 4; batch conventions of the BATCH section
 * (first_bad, n_bad, per-element failures). */
QC_API qc_status qc_uniform_rotation_n(size_t n, const double *u, double *q, size_t *first_bad,
                                       size_t *n_bad);

/* q = element `index` of the uniform stream `seed`: qc_uniform_rotation(u) with u[0], u[1]
 * from Philox block 0 and u[2] from block 1 (docs/random.md), each the top 53 bits of a 64-bit
 * word times 2^-53. Errors: QC_ERR_NULL_POINTER. */
QC_API qc_status qc_random_rotation(uint64_t seed, uint64_t index, double q[4]);

/* q_i = qc_random_rotation(seed, first + i) (index modulo 2^64) for i < n: element i does not
 * depend on n, so a stream is the same however it is split into calls. q: n x 4. n = 0 does
 * nothing. Errors: QC_ERR_NULL_POINTER (q NULL with n > 0). */
QC_API qc_status qc_random_rotation_n(size_t n, uint64_t seed, uint64_t first, double *q);

/* q = element `index` of the concentrated stream `seed` around the rotation `mean`:
 * q = mean (+) sigma n = mean Exp(sigma n), n ~ N(0, I3) by the Box-Muller transform on Philox
 * blocks 2 and 3 (docs/random.md): the body-frame error q (-) mean is distributed as
 * N(0, sigma^2 I) while sigma |n| < pi, the test distribution of filters. sigma in radians,
 * >= 0 (0 gives mean/|mean|).
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT (mean),
 * QC_ERR_INVALID_ARGUMENT (sigma < 0). */
QC_API qc_status qc_random_rotation_near(uint64_t seed, uint64_t index, const double mean[4],
                                         double sigma, double q[4]);

/* q_i = qc_random_rotation_near(seed, first + i, mean, sigma) for i < n (independent of n).
 * q: n x 4. n = 0 does nothing. Errors: as qc_random_rotation_near. */
QC_API qc_status qc_random_rotation_near_n(size_t n, uint64_t seed, uint64_t first,
                                           const double mean[4], double sigma, double *q);

/* @@SECTION:SWING_TWIST@@ (rotation decomposition: swing and twist) */

/* ------------------------------------------------------------------------------------------
 * Swing-twist decomposition (docs/swing_twist.md)
 * ------------------------------------------------------------------------------------------ */

/* q = swing twist: twist is the rotation about `axis` (any non-zero length) nearest to q,
 * twist = [q0, (qv . u) u] / |[q0, (qv . u) u]|, u = axis/|axis|, with twist0 >= 0 (canonical),
 * and swing = q twist^-1 is a rotation about an axis perpendicular to u (R(swing) u = R(q) u:
 * the twist turns about u first, in the body frame, then the swing tilts u). q = swing twist
 * to rounding (a few u). Singular case: q0 = 0 and qv . u = 0 exactly (q a half turn about an
 * axis perpendicular to u): every twist about u fits and the convention is
 * twist = [1, 0, 0, 0], swing = q; near it the twist angle is ill-conditioned, as the
 * decomposition itself.
 * Errors: QC_ERR_NULL_POINTER, QC_ERR_NOT_FINITE, QC_ERR_NOT_UNIT, QC_ERR_ZERO_AXIS. */
QC_API qc_status qc_swing_twist(const double q[4], const double axis[3], double swing[4],
                                double twist[4]);

/* (swing_i, twist_i) = qc_swing_twist(q_i, axis_i). q: n x 4, axis: n x 3, swing, twist: n x 4;
 * batch conventions of the BATCH section (first_bad, n_bad, per-element failures). */
QC_API qc_status qc_swing_twist_n(size_t n, const double *q, const double *axis, double *swing,
                                  double *twist, size_t *first_bad, size_t *n_bad);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* QUATCALC_H */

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

/* q with R(q) = R, for a rotation matrix R (row-major), by Shepperd's method (accurate and
 * finite for every rotation, 180 degrees included). The result is unit and canonical: q0 >= 0
 * (qc_canonicalize's rule). R must be orthonormal within qc_rotation_matrix_tolerance() and
 * have det R > 0; the result is then the quaternion nearest to R's.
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

/* @@SECTION:TIME@@ (issue: differentiation, integration, trajectories) */

/* @@SECTION:BATCH@@ (issue: batch API) */

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* QUATCALC_H */

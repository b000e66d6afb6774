/* SPDX-License-Identifier: MIT */
/**
 * \file quatcalc.h
 * \brief Quaternion and SO(3) calculus behind a stable C ABI: every function of the library.
 *
 * The mathematics is that of S. M. Persson, *Quaternion Calculus Notes* (2013); "eq. N" in
 * this header is that publication's equation N. The conventions, the formulas the notes leave
 * out and the notes' errata are written out in \ref math "The mathematics of quatcalc"; the
 * conversions to other libraries' conventions in \ref conventions "Conventions".
 *
 * The functions are grouped by area (each group is also a section-3 manual page, e.g.
 * `man quatcalc_circle`, and `man qc_boxplus` opens the page of its group):
 *   - \ref quatcalc_basics
 *   - \ref quatcalc_algebra
 *   - \ref quatcalc_rotation
 *   - \ref quatcalc_circle
 *   - \ref quatcalc_jacobians
 *   - \ref quatcalc_raw
 *   - \ref quatcalc_rates
 *   - \ref quatcalc_time
 *   - \ref quatcalc_batch
 *   - \ref quatcalc_euler
 *   - \ref quatcalc_rodrigues
 *   - \ref quatcalc_alignment
 *   - \ref quatcalc_mean
 *   - \ref quatcalc_random
 *   - \ref quatcalc_swing_twist
 *   - \ref quatcalc_fast
 *
 * \section qc_conventions Conventions
 * Part of the ABI: they never change.
 * \verbatim
   quaternion   double[4] in the order w, x, y, z (scalar first, eq. 1), no padding
   vector       double[3]; a rotation vector is v = theta u (angle in radians times unit axis)
   matrix       3x3 as double[9], row-major: R[3*i + j] is row i, column j
   product      Hamilton (eq. 3)
   rotation     active, right-handed: R(q) v = q v q^-1 (eq. 16-17)
   Exp / Log    Exp(v) = exp(v/2) = [cos(theta/2), sin(theta/2) u]; Log is its inverse on the
                shortest branch (theta in [0, pi])
   (+) and (-)  q (+) v = q Exp(v) (body / right perturbation, eq. 32)
                q (-) p = Log(p^-1 q) (eq. 33)
   Jacobians    f(q (+) d) (-) f(q) = J d + O(|d|^2) (eq. 67); plain differences for
                vector-valued f; 3x3 Jacobians are row-major double[9]
   \endverbatim
 * Unit quaternions are the double cover of SO(3): q and -q are the same rotation, and every
 * function whose result is a rotation or a rotation difference gives the same answer for both
 * (up to the sign of a quaternion result).
 *
 * \section qc_error_model Error model
 * Every computing function returns a ::qc_status: ::QC_OK (0) on success, a negative
 * `QC_ERR_*` code otherwise (\ref quatcalc_status). On failure no output is written (outputs
 * keep their previous contents), the calling thread's qc_last_error_message() names the
 * argument and the value at fault, and nothing is printed. No C++ exception crosses this
 * interface and nothing aborts. A successful call leaves qc_last_error_message() as it was.
 *
 * Every function checks, in this order:
 *   1. a NULL pointer argument: ::QC_ERR_NULL_POINTER;
 *   2. a NaN or infinite input component: ::QC_ERR_NOT_FINITE;
 *   3. its own domain (zero quaternion, non-unit, ...), listed at the function.
 *
 * A result that is not representable (overflow) gives ::QC_ERR_OVERFLOW: a success status
 * always comes with finite outputs. Each function lists the statuses it returns.
 *
 * \section qc_unit_quaternions Unit quaternions
 * Functions that need a rotation accept q with | |q| - 1 | <= qc_unit_tolerance() and return
 * exactly what they return for q/|q| (up to rounding); anything further from the unit sphere
 * is ::QC_ERR_NOT_UNIT.
 *
 * \section qc_aliasing Aliasing and threads
 * An output array may be the same memory as an input array of the same shape (in-place use),
 * e.g. `qc_compose(q, p, q)`. Every function is reentrant and thread-safe; error messages are
 * per thread.
 *
 * \section qc_parameter_notes Parameter notes
 * Each parameter's description starts with a note in brackets: its shape (`4`: double[4],
 * `3x3 row-major`: double[9], `n x 4`: n elements of 4 doubles, one after the other) and its
 * role (a unit quaternion, a rotation matrix, strictly increasing times, an element count,
 * one of a set of constants, optional). The notes come from the header's machine-readable
 * tags, which the bindings and the tests read too (\ref header_tags "Header tags").
 *
 * \section qc_fp_environment Floating-point environment
 * Every function computes in the default environment (round to nearest, no flush-to-zero or
 * denormals-are-zero, every exception masked) whatever the caller set, so results are bitwise
 * the same in every rounding mode and with FTZ/DAZ on. A caller in another environment gets it
 * back exactly on return, sticky flags as they were at entry; in the default environment a call
 * costs one read of the control register more. A rate callback (::qc_rate_fn) is called in the
 * caller's own environment.
 *
 * Exceptions: a successful call raises no FE_DIVBYZERO, FE_INVALID or FE_OVERFLOW (FE_INEXACT
 * and FE_UNDERFLOW may be raised). A failing call may raise any flag; e.g. rejecting a NaN
 * argument may raise FE_INVALID. A caller with exceptions trapping (feenableexcept, gfortran
 * -ffpe-trap) gets no SIGFPE from the library: the traps are masked while a function runs (see
 * above), so a NaN argument still returns ::QC_ERR_NOT_FINITE.
 */
#ifndef QUATCALC_H
#define QUATCALC_H

#include <stddef.h>
#include <stdint.h>

#include "quatcalc_version.h"

#ifdef __cplusplus
extern "C" {
#endif

/** \cond INTERNAL */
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
/** \endcond */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_basics Version, status codes and tolerances
 * \brief What the library is, what its statuses mean, and how close to unit is unit.
 * @{
 */

/**
 * \defgroup quatcalc_version Version
 * \brief The version of the header and of the library loaded at run time.
 *
 * The compile-time macros `QC_VERSION_*` are in `quatcalc_version.h`, which quatcalc.h
 * includes; the build writes it from the project's version. The ABI major version is also
 * the number of the SONAME, `libquatcalc.so.1`.
 * @{
 */

/**
 * \brief The version of the library loaded at run time, in #QC_VERSION_NUMBER's encoding.
 *
 * Compare it with #QC_VERSION_NUMBER to detect a header/library mismatch: the library is
 * compatible when the majors agree and its minor is not smaller. Never fails.
 * \return MAJOR * 10000 + MINOR * 100 + PATCH
 */
QC_API uint32_t qc_version_number(void);

/**
 * \brief The version of the library loaded at run time as `"MAJOR.MINOR.PATCH"`.
 * \return a string in static storage; never NULL. Never fails.
 */
QC_API const char *qc_version_string(void);

/** @} */

/**
 * \defgroup quatcalc_status Status codes and error messages
 * \brief The return values of every computing function and the per-thread error message.
 *
 * A failure never writes an output; see \ref qc_error_model "the error model".
 * @{
 */

/** \brief The return type of every computing function: ::QC_OK or a negative `QC_ERR_*`. */
typedef int32_t qc_status;

#define QC_OK 0 /**< Success. */
#define QC_ERR_NULL_POINTER (-1) /**< A required pointer argument is NULL. */
#define QC_ERR_NOT_FINITE (-2) /**< An input component is NaN or infinite. */
/** The zero quaternion where it has no inverse, logarithm or direction. */
#define QC_ERR_ZERO_QUATERNION (-3)
/** | |q| - 1 | > qc_unit_tolerance() where a rotation is needed. */
#define QC_ERR_NOT_UNIT (-4)
#define QC_ERR_ZERO_AXIS (-5) /**< An axis of zero length. */
/** A matrix that is not a rotation within qc_rotation_matrix_tolerance() (qc_from_matrix()). */
#define QC_ERR_NOT_ROTATION (-6)
#define QC_ERR_OVERFLOW (-7) /**< The result is not representable as finite doubles. */
/** An argument outside its documented set: an unknown kind, method or name, no output
 *  requested. */
#define QC_ERR_INVALID_ARGUMENT (-8)
/** The input is outside the function's mathematical domain (a singular point of a Jacobian,
 *  a branch cut). */
#define QC_ERR_DOMAIN (-9)
#define QC_ERR_TOO_FEW_SAMPLES (-10) /**< An empty series, or fewer samples than needed. */
#define QC_ERR_UNSORTED (-11) /**< Sample times not strictly increasing. */
/** An evaluation time outside a trajectory's range under #QC_RANGE_ERROR. */
#define QC_ERR_OUT_OF_RANGE (-12)
#define QC_ERR_NOMEM (-13) /**< Memory allocation failed. */
#define QC_ERR_NOT_CONVERGED (-14) /**< An iterative method did not reach its tolerance. */
#define QC_ERR_INTERNAL (-15) /**< An unexpected internal failure (a bug: please report it). */
/** A user callback reported failure: it returned non-zero or threw a C++ exception. */
#define QC_ERR_CALLBACK (-16)

/**
 * \brief A constant English name of a status code.
 *
 * For example `"QC_ERR_NOT_UNIT: quaternion is not unit"`; an unknown code gives
 * `"unknown status code"`. Never fails.
 * \param[in] code \qc{enum:QC_OK|QC_ERR_*,open} the status
 * \return a string in static storage; never NULL
 */
QC_API const char *qc_status_string(qc_status code);

/**
 * \brief A sentence about the last failure on the calling thread.
 *
 * It names the function, the argument and the value at fault, e.g.
 * `qc_logmap: argument 'q' = [0.5, 0, 0, 0] has norm 0.5, not within 1e-05 of 1`, or is
 * `""` when no call on this thread has failed yet. Never fails.
 * \return a string that stays valid until the next quatcalc call on the same thread; never
 *         NULL
 */
QC_API const char *qc_last_error_message(void);

/** @} */

/**
 * \defgroup quatcalc_tolerances Tolerances
 * \brief How far from a rotation an input may be and still be taken as one.
 * @{
 */

/**
 * \brief The accepted distance of a rotation quaternion's norm from 1: 1e-5.
 *
 * A q with | |q| - 1 | <= this value is treated as q/|q|; one further away is
 * ::QC_ERR_NOT_UNIT. Loose enough for data normalised in single precision, tight enough to
 * catch a general quaternion passed by mistake. Never fails.
 * \return 1e-5
 */
QC_API double qc_unit_tolerance(void);

/**
 * \brief The accepted departure of a matrix from a rotation in qc_from_matrix(): 1e-5.
 *
 * Every entry of R^T R - I must be within this value and det R > 0. Never fails.
 * \return 1e-5
 */
QC_API double qc_rotation_matrix_tolerance(void);

/** @} */
/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_algebra Quaternion algebra
 * \brief The algebra of general quaternions, not only unit ones (eq. 3-7).
 *
 * qc_compose() is within 1.5 u normwise (u = 2^-53) of a 113-bit reference (measured with
 * the rotation maps: \ref rotation "Rotations").
 * @{
 */

/**
 * \brief The Hamilton product out = q p (eq. 3).
 *
 * \verbatim
   q p = [q0 p0 - qv.pv, q0 pv + p0 qv + qv x pv]
   \endverbatim
 * As rotations, q p applies p first, then q: R(q p) = R(q) R(p) (eq. 17).
 * \param[in]  q   \qc{4} left factor
 * \param[in]  p   \qc{4} right factor
 * \param[out] out \qc{4} the product
 * \retval ::QC_OK                success
 * \retval ::QC_ERR_NULL_POINTER  a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE    a component of q or p is not finite
 * \retval ::QC_ERR_OVERFLOW      a component of the product overflows
 */
QC_API qc_status qc_compose(const double q[4], const double p[4], double out[4]);

/**
 * \brief The inverse out = q^-1 = [q0, -qv] / |q|^2 (eq. 4).
 *
 * For a unit q this is the conjugate (eq. 11).
 * \param[in]  q   \qc{4} a non-zero quaternion
 * \param[out] out \qc{4} its inverse
 * \retval ::QC_OK                  success
 * \retval ::QC_ERR_NULL_POINTER    a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE      a component of q is not finite
 * \retval ::QC_ERR_ZERO_QUATERNION q = 0
 * \retval ::QC_ERR_OVERFLOW        |q| so small that 1/|q| overflows
 */
QC_API qc_status qc_inverse(const double q[4], double out[4]);

/**
 * \brief The conjugate out = [q0, -qv].
 * \param[in]  q   \qc{4} any quaternion
 * \param[out] out \qc{4} its conjugate
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 */
QC_API qc_status qc_conjugate(const double q[4], double out[4]);

/**
 * \brief The norm *out = |q| = sqrt(q0^2 + q1^2 + q2^2 + q3^2).
 *
 * Without overflow or underflow in the squares: |q| is exact to about 1 ulp for any finite q
 * whose norm is representable.
 * \param[in]  q   \qc{4} any quaternion
 * \param[out] out \qc{1} its norm
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_OVERFLOW     |q| > DBL_MAX
 */
QC_API qc_status qc_norm(const double q[4], double *out);

/**
 * \brief The unit quaternion out = q / |q|, of the same sign as q.
 * \param[in]  q   \qc{4} a non-zero quaternion
 * \param[out] out \qc{4,unit} q scaled to unit norm
 * \retval ::QC_OK                  success
 * \retval ::QC_ERR_NULL_POINTER    a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE      a component of q is not finite
 * \retval ::QC_ERR_ZERO_QUATERNION q = 0
 */
QC_API qc_status qc_normalize(const double q[4], double out[4]);

/**
 * \brief The logarithm out = log q of a general quaternion (eq. 5).
 *
 * \verbatim
   log q = [log |q|, qv/|qv| theta],   theta = atan2(|qv|, q0) in [0, pi]
   \endverbatim
 * eq. 5's acos(q0/|q|), computed through atan2 for accuracy. Eq. 5 divides by |qv|; at
 * qv = 0 the library takes the limit: for q0 > 0 the result is [log q0, 0, 0, 0]; for q0 < 0
 * the logarithm is not unique (any axis works) and the library returns [log |q0|, pi, 0, 0],
 * the x axis. A unit q gives a pure quaternion [0, phi u] (eq. 12) with phi = theta/2 of the
 * rotation. No sign flip: log(-q) differs from log(q) (use qc_logmap() for rotations).
 * \param[in]  q   \qc{4} a non-zero quaternion
 * \param[out] out \qc{4} its logarithm
 * \retval ::QC_OK                  success
 * \retval ::QC_ERR_NULL_POINTER    a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE      a component of q is not finite
 * \retval ::QC_ERR_ZERO_QUATERNION q = 0 (log 0 does not exist)
 */
QC_API qc_status qc_log(const double q[4], double out[4]);

/**
 * \brief The exponential out = exp q of a general quaternion (eq. 6).
 *
 * \verbatim
   exp q = exp(q0) [cos |qv|, sin |qv| qv/|qv|]      (limit [exp q0, 0, 0, 0] at qv = 0)
   \endverbatim
 * exp(log q) = q for every non-zero q; log(exp q) = q while |qv| < pi.
 * \param[in]  q   \qc{4} any quaternion
 * \param[out] out \qc{4} its exponential
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_OVERFLOW     q0 too large (exp(q0) overflows)
 */
QC_API qc_status qc_exp(const double q[4], double out[4]);

/**
 * \brief The power out = q^t = exp(t log q) of a general quaternion, any real t (eq. 7).
 *
 * On the branch of qc_log() (for a negative real q, the x axis). qc_pow_unit() is the
 * rotation power on the shortest branch.
 * \param[in]  q   \qc{4} a non-zero quaternion
 * \param[in]  t   the exponent
 * \param[out] out \qc{4} q^t
 * \retval ::QC_OK                  success
 * \retval ::QC_ERR_NULL_POINTER    a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE      q or t is not finite
 * \retval ::QC_ERR_ZERO_QUATERNION q = 0 (log 0 does not exist)
 * \retval ::QC_ERR_OVERFLOW        a component of the result overflows
 */
QC_API qc_status qc_pow(const double q[4], double t, double out[4]);

/**
 * \brief The 4-vector dot product *out = q . p = q0 p0 + q1 p1 + q2 p2 + q3 p3.
 *
 * For unit quaternions, the cosine of half the angle between the rotations, up to sign.
 * \param[in]  q   \qc{4} first quaternion
 * \param[in]  p   \qc{4} second quaternion
 * \param[out] out \qc{1} q . p
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or p is not finite
 * \retval ::QC_ERR_OVERFLOW     the sum overflows
 */
QC_API qc_status qc_dot(const double q[4], const double p[4], double *out);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_rotation Rotations
 * \brief Unit quaternions, rotation vectors, axis-angle and matrices (eq. 13-17).
 *
 * Quaternion inputs are rotations: each must be within qc_unit_tolerance() of the unit
 * sphere and is used as q/|q| (\ref qc_unit_quaternions).
 *
 * Accuracy, measured against a 113-bit reference from the exact double inputs over rotation
 * angles from 1e-300 to pi, in u = 2^-53 (\ref rotation "Rotations"): qc_expmap(),
 * qc_logmap(), qc_to_matrix() and qc_from_matrix() are within 1.5 u normwise in every regime,
 * qc_rotate() and qc_rotate_inverse() within 2 u |v|, and the vector part of small-angle
 * results keeps its relative accuracy (2 u) down to 1e-300.
 * @{
 */

/**
 * \brief The unit quaternion of a rotation vector, q = Exp(v) (eq. 13, 15).
 *
 * \verbatim
   Exp(v) = exp(v/2) = [cos(theta/2), sin(theta/2) v/theta],   theta = |v|
   \endverbatim
 * The rotation by |v| radians about v/|v|. Any finite v is accepted (no overflow for |v| up
 * to DBL_MAX; v = 0 gives the identity [1, 0, 0, 0]); the vector part keeps full relative
 * accuracy for tiny |v| (Exp(v) ~ [1, v/2]).
 * \param[in]  v \qc{3} rotation vector, radians
 * \param[out] q \qc{4,unit} the rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of v is not finite
 */
QC_API qc_status qc_expmap(const double v[3], double q[4]);

/**
 * \brief The rotation vector of a rotation, v = Log(q), on the shortest branch.
 *
 * theta = |v| = 2 atan2(|qv|, |q0|) in [0, pi]; q and -q give the same v. At exactly
 * theta = pi (q0 = 0) both v and -v are valid; the library returns the one whose first
 * non-zero component is positive, so the result does not depend on the sign of q.
 * \param[in]  q \qc{4,unit} the rotation
 * \param[out] v \qc{3} its rotation vector, radians, |v| in [0, pi]
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_logmap(const double q[4], double v[3]);

/**
 * \brief The rotation by `angle` radians (right-handed) about `axis` (eq. 15).
 *
 * q = [cos(angle/2), sin(angle/2) axis/|axis|]; the axis need not have unit length.
 * \param[in]  axis  \qc{3} rotation axis, any non-zero length
 * \param[in]  angle rotation angle, radians
 * \param[out] q     \qc{4,unit} the rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   axis or angle is not finite
 * \retval ::QC_ERR_ZERO_AXIS    |axis| = 0
 */
QC_API qc_status qc_from_axis_angle(const double axis[3], double angle, double q[4]);

/**
 * \brief The axis and angle of a rotation, on the shortest branch as in qc_logmap().
 *
 * For the identity (angle 0) the axis is [1, 0, 0]; at angle pi the axis follows
 * qc_logmap()'s sign rule.
 * \param[in]  q     \qc{4,unit} the rotation
 * \param[out] axis  \qc{3} unit rotation axis
 * \param[out] angle \qc{1} rotation angle, radians, in [0, pi]
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_to_axis_angle(const double q[4], double axis[3], double *angle);

/**
 * \brief The rotation matrix R = R(q) of eq. 16, row-major: R(q) v = q v q^-1.
 *
 * R(q) = R(-q).
 * \param[in]  q \qc{4,unit} the rotation
 * \param[out] R \qc{3x3,rot} its matrix
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_to_matrix(const double q[4], double R[9]);

/**
 * \brief The quaternion q with R(q) = R of a rotation matrix.
 *
 * R must be orthonormal within qc_rotation_matrix_tolerance() (every entry of R^T R - I,
 * computed with exact products) and have det R > 0; the result is then the quaternion of the
 * rotation nearest to R in the Frobenius norm, within 1.5 u (measured 0.85 u, \ref rotation
 * "Rotations"), for every rotation, 180 degrees included. Method: Shepperd's estimate (the
 * column of largest diagonal of the 4x4 symmetric matrix whose dominant eigenvector is that
 * quaternion, Bar-Itzhack) corrected to first order for the defect E = R^T R - I. Where
 * max |E| <= 2^-30 (every matrix rounded from an exact rotation, and any within ~1e-9 of
 * orthonormal) that is the result; matrices further from orthonormal are refined by power
 * iteration (up to three steps), which costs several times more.
 * \param[in]  R \qc{3x3,rot} the rotation matrix
 * \param[out] q \qc{4,unit} its quaternion, canonical: q0 >= 0 (qc_canonicalize()'s rule)
 * \retval ::QC_OK                success
 * \retval ::QC_ERR_NULL_POINTER  a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE    an entry of R is not finite
 * \retval ::QC_ERR_NOT_ROTATION  R is not orthonormal within the tolerance, or a reflection
 */
QC_API qc_status qc_from_matrix(const double R[9], double q[4]);

/**
 * \brief The vector v rotated by q: out = R(q) v = q v q^-1 (eq. 17).
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] out \qc{3} the rotated vector
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_rotate(const double q[4], const double v[3], double out[3]);

/**
 * \brief The vector v rotated by the inverse of q: out = R(q)^T v = q^-1 v q.
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] out \qc{3} the rotated vector
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_rotate_inverse(const double q[4], const double v[3], double out[3]);

/**
 * \brief The angle of the rotation that takes q to p: |Log(q^-1 p)|.
 *
 * Computed as 2 atan2(|(q^-1 p)_v|, |(q^-1 p)_0|); the same for q and -q, p and -p.
 * \param[in]  q   \qc{4,unit} first rotation
 * \param[in]  p   \qc{4,unit} second rotation
 * \param[out] out \qc{1} the angle, radians, in [0, pi]
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or p is not finite
 * \retval ::QC_ERR_NOT_UNIT     q or p is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_angular_distance(const double q[4], const double p[4], double *out);

/**
 * \brief Whether q and p are the same rotation within `tolerance` radians.
 *
 * *out = 1 when qc_angular_distance(q, p) <= tolerance, whatever the signs of q and p, else 0.
 * \param[in]  q         \qc{4,unit} first rotation
 * \param[in]  p         \qc{4,unit} second rotation
 * \param[in]  tolerance \qc{range:0:inf} radians
 * \param[out] out       \qc{1,bool} 1 or 0
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       q, p or tolerance is not finite
 * \retval ::QC_ERR_NOT_UNIT         q or p is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT tolerance < 0
 */
QC_API qc_status qc_rotation_equal(const double q[4], const double p[4], double tolerance,
                                   int32_t *out);

/**
 * \brief The canonical representative of the rotation q: the sign with q0 > 0.
 *
 * When q0 = 0, the one whose first non-zero vector component is positive. The same
 * rotation, sign fixed, not renormalised.
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[out] out \qc{4,unit} +q or -q
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_canonicalize(const double q[4], double out[4]);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_circle Circle operators, SLERP and powers
 * \brief (+), (-), the rotation between two attitudes, SLERP and the rotation power
 *        (section 3 of the notes).
 *
 * Unit quaternions in (inputs within qc_unit_tolerance() are used as q/|q|), shortest branch
 * throughout. Accuracy against a 113-bit reference, every angle from 1e-300 to pi, maximum
 * normwise relative error in units of 2^-53 (\ref circle "Circle operators" has the table):
 * qc_boxplus() <= 1.7, qc_boxminus() and qc_slerp() <= 2.3.
 * @{
 */

/**
 * \brief q perturbed in its body frame: out = q (+) v = q Exp(v) (eq. 32).
 *
 * Any finite v (|v| > pi wraps around).
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the perturbation, a rotation vector in q's body (local, right) frame,
 *                 radians
 * \param[out] out \qc{4,unit} q Exp(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_boxplus(const double q[4], const double v[3], double out[4]);

/**
 * \brief The rotation vector from p to q: out = q (-) p = Log(p^-1 q) (eq. 33).
 *
 * The rotation vector, in p's body frame, that takes p to q on the shortest path
 * (|out| in [0, pi]); p (+) (q (-) p) = +-q. Same result for either sign of q and p. At
 * exactly pi apart (q . p = 0) both out and -out are valid; the one of qc_logmap()'s sign
 * rule is returned (the first non-zero component of the vector part of the sign-fixed
 * p^-1 q positive), deterministically.
 * \param[in]  q   \qc{4,unit} the end rotation
 * \param[in]  p   \qc{4,unit} the start rotation
 * \param[out] out \qc{3} q (-) p, radians, |out| in [0, pi]
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or p is not finite
 * \retval ::QC_ERR_NOT_UNIT     q or p is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_boxminus(const double q[4], const double p[4], double out[3]);

/**
 * \brief The rotation from q1 to q2 in q1's body frame: out = q1^-1 q2 (eq. 57).
 *
 * q1^-1 is the conjugate for a unit q1.
 * \param[in]  q1  \qc{4,unit} the start rotation
 * \param[in]  q2  \qc{4,unit} the end rotation
 * \param[out] out \qc{4,unit} q1^-1 q2
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q1 or q2 is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_between(const double q1[4], const double q2[4], double out[4]);

/**
 * \brief SLERP on the shortest geodesic (eq. 35-37).
 *
 * \verbatim
   out = q1 (+) eta (q2 (-) q1) = q1 (q1^-1 q2)^eta
   \endverbatim
 * Eq. 37 alone does not take the shortest geodesic (\ref math_errata "erratum"); this
 * function does. Any finite eta: outside [0, 1] the same geodesic is extrapolated (constant
 * body rate q2 (-) q1). eta = 0 returns q1 and eta = 1 returns the geodesic's end, which is q2
 * or -q2 (the one nearer q1), bit for bit. At exactly 180 degrees apart (q1 . q2 = 0) two
 * geodesics exist: the one of qc_boxminus()'s sign rule is taken, deterministically (and
 * eta = 1 then returns the matching sign of q2).
 * \param[in]  q1  \qc{4,unit} the rotation at eta = 0
 * \param[in]  q2  \qc{4,unit} the rotation at eta = 1
 * \param[in]  eta the interpolation parameter, any finite value
 * \param[out] out \qc{4,unit} the interpolated rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   q1, q2 or eta is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_slerp(const double q1[4], const double q2[4], double eta, double out[4]);

/**
 * \brief The rotation power out = q^t = Exp(t Log(q)) on the shortest branch (eq. 14).
 *
 * The rotation about q's axis by t times its angle in [0, pi]. Same result for q and -q. Any
 * finite t. (qc_pow() is the general-quaternion power, eq. 7, without the sign rule.)
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  t   the exponent
 * \param[out] out \qc{4,unit} q^t
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   q or t is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_pow_unit(const double q[4], double t, double out[4]);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_jacobians Jacobians
 * \brief The maps of the Lie algebra, the Jacobians of Exp and the Jacobian of every
 *        operation (section 4.2 of the notes).
 *
 * Unit quaternions in (inputs within qc_unit_tolerance() are used as q/|q|), shortest branch
 * throughout. Accuracy against a 113-bit reference, every angle from 1e-300 to pi, maximum
 * normwise relative error in units of 2^-53 (measured with the circle operators, \ref circle
 * "Circle operators"): qc_right_jacobian() and qc_right_jacobian_inverse() <= 1.4.
 * @{
 */

/**
 * \defgroup quatcalc_lie Hat, vee and adjoint
 * \brief The maps between rotation vectors and skew matrices, and the adjoint of SO(3).
 * @{
 */

/**
 * \brief The skew (cross-product) matrix M = [v x], row-major: M u = v x u.
 * \param[in]  v \qc{3} the vector
 * \param[out] M \qc{3x3} [v x]
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of v is not finite
 */
QC_API qc_status qc_hat(const double v[3], double M[9]);

/**
 * \brief The vector v = vee(M) of the skew part (M - M^T)/2 of M.
 *
 * \verbatim
   v = ((M21 - M12)/2, (M02 - M20)/2, (M10 - M01)/2)
   \endverbatim
 * The exact inverse of qc_hat() on skew matrices and, for any other M, the vector of the
 * nearest skew matrix (no error for a non-skew M, by design).
 * \param[in]  M \qc{3x3} any matrix
 * \param[out] v \qc{3} vee of its skew part
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an entry of M is not finite
 */
QC_API qc_status qc_vee(const double M[9], double v[3]);

/**
 * \brief The adjoint of SO(3), Ad(q) = R(q): q Exp(v) q^-1 = Exp(Ad v).
 *
 * It takes body-frame vectors to the world frame (R(q) of eq. 16, as qc_to_matrix()).
 * \param[in]  q  \qc{4,unit} the rotation
 * \param[out] Ad \qc{3x3,rot} Ad(q)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_adjoint(const double q[4], double Ad[9]);

/** @} */

/**
 * \defgroup quatcalc_exp_jacobians Right and left Jacobians of Exp
 * \brief J_r, J_l and their inverses (theta = |v|, [v x] = qc_hat(v)).
 *
 * \verbatim
   J_r(v)    = I - (1 - cos theta)/theta^2 [v x] + (theta - sin theta)/theta^3 [v x]^2
   J_r^-1(v) = I + 1/2 [v x] + (1/theta^2 - (1 + cos theta)/(2 theta sin theta)) [v x]^2
   J_l(v) = J_r(-v) = J_r(v)^T = R(Exp v) J_r(v),   J_l^-1(v) = J_r^-1(-v)
   Exp(v + d) = Exp(v) Exp(J_r(v) d) + O(|d|^2) = Exp(J_l(v) d) Exp(v) + O(|d|^2)
   \endverbatim
 * Series near 0 and a cancellation-free form near pi keep them within ~2 units of 2^-53
 * normwise for every |v| in [0, pi] (\ref math_numerics "numerics"). 3x3 row-major.
 * @{
 */

/**
 * \brief The right Jacobian of Exp, J = J_r(v).
 *
 * Any finite v (the entries stay bounded by ~1 for any |v|).
 * \param[in]  v \qc{3} rotation vector, radians
 * \param[out] J \qc{3x3} J_r(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of v is not finite
 * \retval ::QC_ERR_OVERFLOW     |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_right_jacobian(const double v[3], double J[9]);

/**
 * \brief The inverse of the right Jacobian, J = J_r(v)^-1.
 *
 * Singular where |v| = 2 pi k, k >= 1 (J_r has a zero eigenvalue pair there): |v| within a
 * relative 1e-12 of such a point gives ::QC_ERR_DOMAIN (the inverse would exceed ~1e12 and
 * carry no meaningful digits). So does every |v| > ~3e12, where the multiples of 2 pi lie
 * closer together than that.
 * \param[in]  v \qc{3} rotation vector, radians
 * \param[out] J \qc{3x3} J_r^-1(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of v is not finite
 * \retval ::QC_ERR_DOMAIN       |v| at (or too near) a singular point
 * \retval ::QC_ERR_OVERFLOW     |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_right_jacobian_inverse(const double v[3], double J[9]);

/**
 * \brief The left Jacobian of Exp, J = J_l(v) = J_r(-v).
 * \param[in]  v \qc{3} rotation vector, radians
 * \param[out] J \qc{3x3} J_l(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of v is not finite
 * \retval ::QC_ERR_OVERFLOW     |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_left_jacobian(const double v[3], double J[9]);

/**
 * \brief The inverse of the left Jacobian, J = J_l(v)^-1 = J_r^-1(-v).
 *
 * Singular at the points of qc_right_jacobian_inverse().
 * \param[in]  v \qc{3} rotation vector, radians
 * \param[out] J \qc{3x3} J_l^-1(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of v is not finite
 * \retval ::QC_ERR_DOMAIN       |v| at (or too near) a singular point
 * \retval ::QC_ERR_OVERFLOW     |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_left_jacobian_inverse(const double v[3], double J[9]);

/** @} */

/**
 * \defgroup quatcalc_op_jacobians Jacobians of the operations
 * \brief The Jacobian of every operation in the convention of eq. 67, alone (`qc_jacobian_*`)
 *        or with the value (`qc_*_j`).
 *
 * \verbatim
   f(q (+) d) (-) f(q) = J d + O(|d|^2)      for a rotation result
   f(q (+) d)  -  f(q) = J d + O(|d|^2)      for a vector result
   \endverbatim
 * A vector argument v is perturbed as v + d. One 3x3 row-major matrix per differentiable
 * argument, named `J_<arg>`; a scalar argument s gets a 3-vector `d_<s>`:
 * f(s + e) (-) f(s) = d_s e + O(e^2). The chain rule is the plain matrix product
 * (eq. 83-85). Quaternion arguments are rotations (::QC_ERR_NOT_UNIT otherwise).
 *
 * Each `qc_jacobian_<op>` computes the Jacobians it is asked for (a NULL pointer means "not
 * wanted", but at least one must be given, else ::QC_ERR_INVALID_ARGUMENT); each combined
 * form `qc_<op>_j` returns the value (required: the same as the plain operation's) and any of
 * the Jacobians (all may be NULL), computing shared intermediate results once.
 *
 * At a cut of the shortest branch (an angle of exactly pi in Log, (-), SLERP, pow) the result
 * is discontinuous; the Jacobians are those of the branch the value takes.
 * @{
 */

/**
 * \brief Jacobians of f = q1 q2 (rotations): J_q1 = R(q2)^T (eq. 74), J_q2 = I (eq. 75).
 * \param[in]  q1   \qc{4,unit} left factor
 * \param[in]  q2   \qc{4,unit} right factor
 * \param[out] J_q1 \qc{3x3,opt} df/dq1
 * \param[out] J_q2 \qc{3x3,opt} df/dq2
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q1 or q2 is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q1 or q2 is not finite
 * \retval ::QC_ERR_NOT_UNIT         q1 or q2 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q1 and J_q2 are both NULL
 */
QC_API qc_status qc_jacobian_compose(const double q1[4], const double q2[4], double J_q1[9],
                                     double J_q2[9]);

/**
 * \brief out = q1 q2 (qc_compose()) and the Jacobians of qc_jacobian_compose().
 * \param[in]  q1   \qc{4,unit} left factor
 * \param[in]  q2   \qc{4,unit} right factor
 * \param[out] out  \qc{4,unit} q1 q2
 * \param[out] J_q1 \qc{3x3,opt} R(q2)^T
 * \param[out] J_q2 \qc{3x3,opt} I
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q1, q2 or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q1 or q2 is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_compose_j(const double q1[4], const double q2[4], double out[4],
                              double J_q1[9], double J_q2[9]);

/**
 * \brief Jacobian of f = q^-1 (a unit q: the conjugate): J_q = -R(q) (eq. 80).
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[out] J_q \qc{3x3,opt} -R(q)
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q is NULL
 */
QC_API qc_status qc_jacobian_inverse(const double q[4], double J_q[9]);

/**
 * \brief out = q^-1 (qc_inverse()) and the Jacobian of qc_jacobian_inverse().
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[out] out \qc{4,unit} q^-1
 * \param[out] J_q \qc{3x3,opt} -R(q)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_inverse_j(const double q[4], double out[4], double J_q[9]);

/**
 * \brief Jacobians of f = q1^-1 q2 (qc_between()): J_q1 = -R(q1^-1 q2)^T (eq. 82, 85),
 *        J_q2 = I.
 * \param[in]  q1   \qc{4,unit} the start rotation
 * \param[in]  q2   \qc{4,unit} the end rotation
 * \param[out] J_q1 \qc{3x3,opt} df/dq1
 * \param[out] J_q2 \qc{3x3,opt} df/dq2
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q1 or q2 is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q1 or q2 is not finite
 * \retval ::QC_ERR_NOT_UNIT         q1 or q2 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q1 and J_q2 are both NULL
 */
QC_API qc_status qc_jacobian_between(const double q1[4], const double q2[4], double J_q1[9],
                                     double J_q2[9]);

/**
 * \brief out = q1^-1 q2 (qc_between()) and the Jacobians of qc_jacobian_between().
 * \param[in]  q1   \qc{4,unit} the start rotation
 * \param[in]  q2   \qc{4,unit} the end rotation
 * \param[out] out  \qc{4,unit} q1^-1 q2
 * \param[out] J_q1 \qc{3x3,opt} -R(q1^-1 q2)^T
 * \param[out] J_q2 \qc{3x3,opt} I
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q1, q2 or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q1 or q2 is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_between_j(const double q1[4], const double q2[4], double out[4],
                              double J_q1[9], double J_q2[9]);

/**
 * \brief Jacobians of f = R(q) v (qc_rotate()): J_q = -R(q) [v x], J_v = R(q).
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] J_q \qc{3x3,opt} df/dq
 * \param[out] J_v \qc{3x3,opt} df/dv
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q or v is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q and J_v are both NULL
 * \retval ::QC_ERR_OVERFLOW         an entry of the result overflows (huge v)
 */
QC_API qc_status qc_jacobian_rotate(const double q[4], const double v[3], double J_q[9],
                                    double J_v[9]);

/**
 * \brief out = R(q) v (qc_rotate()) and the Jacobians of qc_jacobian_rotate().
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] out \qc{3} R(q) v
 * \param[out] J_q \qc{3x3,opt} -R(q) [v x]
 * \param[out] J_v \qc{3x3,opt} R(q)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q, v or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     an entry of the result overflows (huge v)
 */
QC_API qc_status qc_rotate_j(const double q[4], const double v[3], double out[3],
                             double J_q[9], double J_v[9]);

/**
 * \brief Jacobians of f = R(q)^T v (qc_rotate_inverse()): J_q = [(R(q)^T v) x],
 *        J_v = R(q)^T.
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] J_q \qc{3x3,opt} df/dq
 * \param[out] J_v \qc{3x3,opt} df/dv
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q or v is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q and J_v are both NULL
 * \retval ::QC_ERR_OVERFLOW         an entry of the result overflows (huge v)
 */
QC_API qc_status qc_jacobian_rotate_inverse(const double q[4], const double v[3],
                                            double J_q[9], double J_v[9]);

/**
 * \brief out = R(q)^T v (qc_rotate_inverse()) and the Jacobians of
 *        qc_jacobian_rotate_inverse().
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] out \qc{3} R(q)^T v
 * \param[out] J_q \qc{3x3,opt} [(R(q)^T v) x]
 * \param[out] J_v \qc{3x3,opt} R(q)^T
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q, v or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     an entry of the result overflows (huge v)
 */
QC_API qc_status qc_rotate_inverse_j(const double q[4], const double v[3], double out[3],
                                     double J_q[9], double J_v[9]);

/**
 * \brief Jacobian of f = Exp(v) (qc_expmap()): J_v = J_r(v).
 * \param[in]  v   \qc{3} rotation vector, radians
 * \param[out] J_v \qc{3x3,opt} J_r(v)
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     v is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of v is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT J_v is NULL
 * \retval ::QC_ERR_OVERFLOW         |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_jacobian_expmap(const double v[3], double J_v[9]);

/**
 * \brief q = Exp(v) (qc_expmap()) and the Jacobian of qc_jacobian_expmap().
 * \param[in]  v   \qc{3} rotation vector, radians
 * \param[out] q   \qc{4,unit} Exp(v)
 * \param[out] J_v \qc{3x3,opt} J_r(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER v or q is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of v is not finite
 * \retval ::QC_ERR_OVERFLOW     |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_expmap_j(const double v[3], double q[4], double J_v[9]);

/**
 * \brief Jacobian of f = Log(q) (qc_logmap()): J_q = J_r^-1(Log q).
 *
 * |Log q| <= pi: never singular.
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[out] J_q \qc{3x3,opt} J_r^-1(Log q)
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q is NULL
 */
QC_API qc_status qc_jacobian_logmap(const double q[4], double J_q[9]);

/**
 * \brief v = Log(q) (qc_logmap()) and the Jacobian of qc_jacobian_logmap().
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[out] v   \qc{3} Log(q), radians
 * \param[out] J_q \qc{3x3,opt} J_r^-1(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q or v is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_logmap_j(const double q[4], double v[3], double J_q[9]);

/**
 * \brief Jacobians of f = q (+) v (qc_boxplus()): J_q = R(Exp v)^T, J_v = J_r(v).
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the perturbation, radians
 * \param[out] J_q \qc{3x3,opt} df/dq
 * \param[out] J_v \qc{3x3,opt} df/dv
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q or v is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q and J_v are both NULL
 * \retval ::QC_ERR_OVERFLOW         |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_jacobian_boxplus(const double q[4], const double v[3], double J_q[9],
                                     double J_v[9]);

/**
 * \brief out = q (+) v (qc_boxplus()) and the Jacobians of qc_jacobian_boxplus().
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the perturbation, radians
 * \param[out] out \qc{4,unit} q Exp(v)
 * \param[out] J_q \qc{3x3,opt} R(Exp v)^T
 * \param[out] J_v \qc{3x3,opt} J_r(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q, v or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_boxplus_j(const double q[4], const double v[3], double out[4],
                              double J_q[9], double J_v[9]);

/**
 * \brief Jacobians of f = d = q (-) p (qc_boxminus()): J_q = J_r^-1(d), J_p = -J_l^-1(d).
 * \param[in]  q   \qc{4,unit} the end rotation
 * \param[in]  p   \qc{4,unit} the start rotation
 * \param[out] J_q \qc{3x3,opt} df/dq
 * \param[out] J_p \qc{3x3,opt} df/dp
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q or p is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q or p is not finite
 * \retval ::QC_ERR_NOT_UNIT         q or p is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q and J_p are both NULL
 */
QC_API qc_status qc_jacobian_boxminus(const double q[4], const double p[4], double J_q[9],
                                      double J_p[9]);

/**
 * \brief out = q (-) p (qc_boxminus()) and the Jacobians of qc_jacobian_boxminus().
 * \param[in]  q   \qc{4,unit} the end rotation
 * \param[in]  p   \qc{4,unit} the start rotation
 * \param[out] out \qc{3} d = q (-) p, radians
 * \param[out] J_q \qc{3x3,opt} J_r^-1(d)
 * \param[out] J_p \qc{3x3,opt} -J_l^-1(d)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q, p or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or p is not finite
 * \retval ::QC_ERR_NOT_UNIT     q or p is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_boxminus_j(const double q[4], const double p[4], double out[3],
                               double J_q[9], double J_p[9]);

/**
 * \brief Jacobians of SLERP, f = slerp(q1, q2, eta) = q1 Exp(eta d), d = q2 (-) q1
 *        (qc_slerp()).
 *
 * \verbatim
   J_q1  = R(Exp(eta d))^T - eta J_r(eta d) J_l^-1(d)
   J_q2  = eta J_r(eta d) J_r^-1(d)
   d_eta = d                          (the geodesic's constant body rate)
   \endverbatim
 * \param[in]  q1    \qc{4,unit} the rotation at eta = 0
 * \param[in]  q2    \qc{4,unit} the rotation at eta = 1
 * \param[in]  eta   the interpolation parameter
 * \param[out] J_q1  \qc{3x3,opt} df/dq1
 * \param[out] J_q2  \qc{3x3,opt} df/dq2
 * \param[out] d_eta \qc{3,opt} df/deta
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q1 or q2 is NULL
 * \retval ::QC_ERR_NOT_FINITE       q1, q2 or eta is not finite
 * \retval ::QC_ERR_NOT_UNIT         q1 or q2 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q1, J_q2 and d_eta are all NULL
 * \retval ::QC_ERR_OVERFLOW         an entry overflows (huge eta)
 */
QC_API qc_status qc_jacobian_slerp(const double q1[4], const double q2[4], double eta,
                                   double J_q1[9], double J_q2[9], double d_eta[3]);

/**
 * \brief out = slerp(q1, q2, eta) (qc_slerp()) and the Jacobians of qc_jacobian_slerp().
 * \param[in]  q1    \qc{4,unit} the rotation at eta = 0
 * \param[in]  q2    \qc{4,unit} the rotation at eta = 1
 * \param[in]  eta   the interpolation parameter
 * \param[out] out   \qc{4,unit} the interpolated rotation
 * \param[out] J_q1  \qc{3x3,opt} df/dq1
 * \param[out] J_q2  \qc{3x3,opt} df/dq2
 * \param[out] d_eta \qc{3,opt} df/deta = q2 (-) q1
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q1, q2 or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   q1, q2 or eta is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     an entry overflows (huge eta)
 */
QC_API qc_status qc_slerp_j(const double q1[4], const double q2[4], double eta, double out[4],
                            double J_q1[9], double J_q2[9], double d_eta[3]);

/**
 * \brief Jacobians of the rotation power f = q^t = Exp(t v), v = Log q (qc_pow_unit()):
 *        J_q = t J_r(t v) J_r^-1(v), d_t = v.
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  t   the exponent
 * \param[out] J_q \qc{3x3,opt} df/dq
 * \param[out] d_t \qc{3,opt} df/dt = Log q
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q is NULL
 * \retval ::QC_ERR_NOT_FINITE       q or t is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q and d_t are both NULL
 * \retval ::QC_ERR_OVERFLOW         an entry overflows (huge t)
 */
QC_API qc_status qc_jacobian_pow_unit(const double q[4], double t, double J_q[9],
                                      double d_t[3]);

/**
 * \brief out = q^t (qc_pow_unit()) and the Jacobians of qc_jacobian_pow_unit().
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  t   the exponent
 * \param[out] out \qc{4,unit} q^t
 * \param[out] J_q \qc{3x3,opt} t J_r(t v) J_r^-1(v)
 * \param[out] d_t \qc{3,opt} Log q
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   q or t is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     an entry overflows (huge t)
 */
QC_API qc_status qc_pow_unit_j(const double q[4], double t, double out[4], double J_q[9],
                               double d_t[3]);

/** @} */
/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_raw Raw-coordinate Jacobians
 * \brief Ordinary derivatives with respect to the raw components w, x, y, z, for optimisers
 *        and autodiff tools that work on the four numbers (Ceres-style manifolds): bridges from
 *        the tangent-space calculus to the four components of a quaternion.
 *
 * These are not eq. 67's tangent-space Jacobians (derivations and limits: \ref raw
 * "Raw-coordinate Jacobians"). Row-major: a 4x3 matrix is double[12] with
 * J[3*i + j] = row i, column j; a 3x4 matrix is double[12] with J[4*i + j]; a 4x4 matrix is
 * double[16] with J[4*i + j]. Row i of a 4x4 (or 4x3) Jacobian is output component i in the
 * order w, x, y, z; column j of a 4x4 (or 3x4) Jacobian is input component j.
 * @{
 */

/**
 * \brief J = d/dd (q (+) d) at d = 0 (eq. 32): the derivative of the four components of
 *        q Exp(d) with respect to the rotation vector d, for a unit q.
 *
 * \verbatim
   q (+) d = q + 1/2 q [0, d] + O(|d|^2),   J = 1/2 [[-qv^T], [q0 I + [qv x]]]
   \endverbatim
 * This is what a Ceres-style Manifold::PlusJacobian must return for quatcalc's (+) (Ceres'
 * own QuaternionManifold perturbs on the left, Exp(d) q, and without the 1/2 in the angle,
 * so its matrix differs).
 * \param[in]  q \qc{4,unit} the rotation
 * \param[out] J \qc{4x3} dq/dd, per radian
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_plus_jacobian_raw(const double q[4], double J[12]);

/**
 * \brief J = d/dx (x (-) q) = d/dx Log(q^-1 x) at x = q (eq. 33): the derivative of the
 *        rotation vector with respect to the four raw components of x, for a unit q.
 *
 * \verbatim
   J = 2 [-qv | q0 I - [qv x]]
   \endverbatim
 * A Manifold::MinusJacobian for quatcalc's (-). Log is scale invariant, so J q = 0 (the
 * radial direction is ignored), and J is a left inverse of qc_plus_jacobian_raw():
 * J_minus J_plus = I (3x3).
 * \param[in]  q \qc{4,unit} the rotation
 * \param[out] J \qc{3x4} d(x (-) q)/dx at x = q
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_minus_jacobian_raw(const double q[4], double J[12]);

/**
 * \brief J_q = d(q p)/dq and J_p = d(q p)/dp for general quaternions (eq. 3).
 *
 * The product is bilinear, q p = L(q) p = Rm(p) q, so
 * \verbatim
   J_q = Rm(p) = [[p0, -pv^T], [pv, p0 I - [pv x]]]
   J_p = L(q)  = [[q0, -qv^T], [qv, q0 I + [qv x]]]
   \endverbatim
 * The entries are the inputs' components: no overflow.
 * \param[in]  q   \qc{4} left factor
 * \param[in]  p   \qc{4} right factor
 * \param[out] J_q \qc{4x4,opt} d(q p)/dq
 * \param[out] J_p \qc{4x4,opt} d(q p)/dp
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q or p is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q or p is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q and J_p are both NULL
 */
QC_API qc_status qc_jacobian_compose_raw(const double q[4], const double p[4], double J_q[16],
                                         double J_p[16]);

/**
 * \brief J = d(log q)/dq for a general non-zero quaternion, on the branch of qc_log()
 *        (eq. 5).
 *
 * With n = |q|, s = |qv|, u = qv/s, theta = atan2(s, q0) and g = theta/s:
 * \verbatim
   row 0      = q^T / n^2                                 (d log|q| / dq)
   rows 1..3  = [ -qv / n^2 | g I + (q0/n^2 - g) u u^T ]
   \endverbatim
 * (the vector part grows by q0/n^2 along qv and by g across it). At qv = 0 with q0 > 0 the
 * limit is J = I / q0 (g and q0/n^2 both tend to 1/q0). On the negative real axis (qv = 0,
 * q0 < 0) log is discontinuous (eq. 5's branch cut: qc_log()'s x-axis choice) and has no
 * derivative: ::QC_ERR_DOMAIN. Near that axis g ~ pi/s grows without bound; a result too
 * large to represent is ::QC_ERR_OVERFLOW.
 * \param[in]  q \qc{4} a non-zero quaternion off the negative real axis
 * \param[out] J \qc{4x4} d(log q)/dq
 * \retval ::QC_OK                  success
 * \retval ::QC_ERR_NULL_POINTER    a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE      a component of q is not finite
 * \retval ::QC_ERR_ZERO_QUATERNION q = 0
 * \retval ::QC_ERR_DOMAIN          q on the negative real axis
 * \retval ::QC_ERR_OVERFLOW        an entry overflows (q near the negative real axis)
 */
QC_API qc_status qc_jacobian_log_raw(const double q[4], double J[16]);

/**
 * \brief J = d(exp q)/dq for a general quaternion (eq. 6).
 *
 * With s = |qv|, u = qv/s and sinc(s) = sin(s)/s:
 * \verbatim
   column 0                  = exp q
   row 0, columns 1..3       = -e^q0 sinc(s) qv^T
   rows 1..3, columns 1..3   = e^q0 (sinc(s) I + (cos s - sinc s) u u^T)
   \endverbatim
 * exp is entire: at qv = 0 the limit is J = e^q0 I (small s by series, full accuracy).
 * \param[in]  q \qc{4} any quaternion
 * \param[out] J \qc{4x4} d(exp q)/dq
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_OVERFLOW     q0 > ~709 (e^q0 overflows)
 */
QC_API qc_status qc_jacobian_exp_raw(const double q[4], double J[16]);

/**
 * \brief J_q = d(q^t)/dq and d_t = d(q^t)/dt for a general non-zero quaternion and real t,
 *        q^t = exp(t log q) (eq. 7), on qc_pow()'s branch.
 *
 * By the chain rule, with l = log q:
 * \verbatim
   J_q = t J_exp(t l) J_log(q),   d_t = J_exp(t l) l
   \endverbatim
 * (J_exp, J_log: qc_jacobian_exp_raw(), qc_jacobian_log_raw()). Same domain as
 * qc_jacobian_log_raw(): the negative real axis is ::QC_ERR_DOMAIN, even for integer t.
 * \param[in]  q   \qc{4} a non-zero quaternion off the negative real axis
 * \param[in]  t   the exponent
 * \param[out] J_q \qc{4x4,opt} d(q^t)/dq
 * \param[out] d_t \qc{4,opt} d(q^t)/dt
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q is NULL
 * \retval ::QC_ERR_NOT_FINITE       q or t is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT J_q and d_t are both NULL
 * \retval ::QC_ERR_ZERO_QUATERNION  q = 0
 * \retval ::QC_ERR_DOMAIN           q on the negative real axis
 * \retval ::QC_ERR_OVERFLOW         an entry overflows
 */
QC_API qc_status qc_jacobian_pow_raw(const double q[4], double t, double J_q[16], double d_t[4]);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_rates Derivative rules over time
 * \brief Body rates of products, inverses and differences, and the conversions between body
 *        rates, world rates and raw derivatives (section 4.1, eq. 39-65).
 *
 * Derivations and limits: \ref rates "Derivative rules over time".
 *
 * omega denotes a body-frame angular velocity in rad/s (any consistent time unit),
 * omega = d/dt q of eq. 41: q(t + dt) = q(t) (+) omega dt + O(dt^2). All quaternions are
 * rotations: each must be within qc_unit_tolerance() of the unit sphere and is taken as
 * q/|q|.
 * @{
 */

/**
 * \brief The body rate of q1(t) q2(t), given q2 and the body rates omega1 of q1 and omega2 of
 *        q2 (eq. 52).
 *
 * \verbatim
   d/dt (q1 q2) = q2^-1 omega1 q2 + omega2 = R(q2)^T omega1 + omega2
   \endverbatim
 * q1 does not enter the rule and is not an argument.
 * \param[in]  q2     \qc{4,unit} the right factor
 * \param[in]  omega1 \qc{3} body rate of q1
 * \param[in]  omega2 \qc{3} body rate of q2
 * \param[out] out    \qc{3} body rate of q1 q2
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q2 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_rate_compose(const double q2[4], const double omega1[3],
                                 const double omega2[3], double out[3]);

/**
 * \brief The body rate of q(t)^-1, given q and its body rate omega (eq. 56).
 *
 * \verbatim
   d/dt (q^-1) = -q omega q^-1 = -R(q) omega
   \endverbatim
 * \param[in]  q     \qc{4,unit} the rotation
 * \param[in]  omega \qc{3} body rate of q
 * \param[out] out   \qc{3} body rate of q^-1
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_rate_inverse(const double q[4], const double omega[3], double out[3]);

/**
 * \brief The body rate of q1(t)^-1 q2(t) (qc_between()'s quaternion), given q1, q2 and
 *        their body rates (eq. 58).
 *
 * \verbatim
   d/dt (q1^-1 q2) = omega2 - R(q1^-1 q2)^T omega1
   \endverbatim
 * \param[in]  q1     \qc{4,unit} the start rotation
 * \param[in]  q2     \qc{4,unit} the end rotation
 * \param[in]  omega1 \qc{3} body rate of q1
 * \param[in]  omega2 \qc{3} body rate of q2
 * \param[out] out    \qc{3} body rate of q1^-1 q2
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_rate_between(const double q1[4], const double q2[4], const double omega1[3],
                                 const double omega2[3], double out[3]);

/**
 * \brief The plain time derivative of the rotation vector d(t) = q(t) (-) p(t) = Log(p^-1 q)
 *        (eq. 59), given q, p and their body rates.
 *
 * Argument order as in qc_boxminus(q, p). Since the body rate of Exp(d(t)) is
 * J_r(d) d/dt d (eq. 67) and Exp(d) = +-p^-1 q,
 * \verbatim
   d/dt d = J_r^-1(d) omega_rel,   omega_rel = omega_q - R(p^-1 q)^T omega_p
   \endverbatim
 * (omega_rel: eq. 58 with q1 = p, q2 = q). This is not the quantity of eq. 65, omega_rel
 * itself (qc_rate_boxminus_group()): the two differ by 1/2 d x omega_rel + O(|d|^2) and
 * agree only at d = 0. J_r^-1 is finite on the whole branch |d| <= pi; at exactly |d| = pi
 * (two shortest branches) d itself jumps, and the result is the derivative of the branch
 * qc_boxminus() returns.
 * \param[in]  q       \qc{4,unit} the end rotation
 * \param[in]  p       \qc{4,unit} the start rotation
 * \param[in]  omega_q \qc{3} body rate of q
 * \param[in]  omega_p \qc{3} body rate of p
 * \param[out] out     \qc{3} d/dt (q (-) p), rad/s
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q or p is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_rate_boxminus(const double q[4], const double p[4], const double omega_q[3],
                                  const double omega_p[3], double out[3]);

/**
 * \brief The body rate of 1 (+) (q (-) p) = Exp(Log(p^-1 q)), the quaternion the notes
 *        differentiate in eq. 60-65, given q, p and their body rates.
 *
 * It is +-p^-1 q, so the rate equals eq. 58's / eq. 64's
 * (qc_rate_between(p, q, omega_p, omega_q)):
 * \verbatim
   omega_q - R(p^-1 q)^T omega_p
   \endverbatim
 * Use qc_rate_boxminus() for the derivative of the tangent vector itself.
 * \param[in]  q       \qc{4,unit} the end rotation
 * \param[in]  p       \qc{4,unit} the start rotation
 * \param[in]  omega_q \qc{3} body rate of q
 * \param[in]  omega_p \qc{3} body rate of p
 * \param[out] out     \qc{3} body rate of Exp(q (-) p)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q or p is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_rate_boxminus_group(const double q[4], const double p[4],
                                        const double omega_q[3], const double omega_p[3],
                                        double out[3]);

/**
 * \brief The raw derivative qdot = 1/2 q [0, omega] of the four components of q(t), per unit
 *        time, for the body rate omega (eq. 39-41).
 *
 * From q (+) v = q Exp(v) = q [1, v/2] + O(|v|^2).
 * \param[in]  q     \qc{4,unit} the rotation
 * \param[in]  omega \qc{3} body rate
 * \param[out] qdot  \qc{4} dq/dt
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_qdot_from_body_rate(const double q[4], const double omega[3], double qdot[4]);

/**
 * \brief The body rate omega = 2 vec(q^-1 qdot) of a trajectory through q with raw
 *        derivative qdot.
 *
 * The dropped scalar part of q^-1 qdot is q . qdot, the norm-changing part of qdot (zero for
 * an exact unit trajectory): qdot is projected on the tangent space of the unit sphere at q,
 * so qc_body_rate_from_qdot(q, qc_qdot_from_body_rate(q, omega)) = omega, and adding any
 * multiple of q to qdot does not change the result.
 * \param[in]  q     \qc{4,unit} the rotation
 * \param[in]  qdot  \qc{4} dq/dt, any finite 4-vector
 * \param[out] omega \qc{3} body rate
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_body_rate_from_qdot(const double q[4], const double qdot[4], double omega[3]);

/**
 * \brief The world-frame (spatial) angular velocity omega_world = R(q) omega of q(t) with
 *        body rate omega.
 *
 * q(t + dt) = Exp(omega_world dt) q(t) + O(dt^2), qdot = 1/2 [0, omega_world] q.
 * \param[in]  q           \qc{4,unit} the rotation
 * \param[in]  omega       \qc{3} body rate
 * \param[out] omega_world \qc{3} world rate
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_world_rate_from_body(const double q[4], const double omega[3],
                                         double omega_world[3]);

/**
 * \brief The body rate omega = R(q)^T omega_world from the world-frame rate (the inverse of
 *        qc_world_rate_from_body()).
 * \param[in]  q           \qc{4,unit} the rotation
 * \param[in]  omega_world \qc{3} world rate
 * \param[out] omega       \qc{3} body rate
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_body_rate_from_world(const double q[4], const double omega_world[3],
                                         double omega[3]);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_time Calculus over time
 * \brief Angular velocity and acceleration from samples, integration of body rates, and
 *        trajectory handles (eq. 39-45).
 *
 * omega is the body-frame angular velocity d/dt q of eq. 41, alpha = d/dt omega, both per unit
 * of the caller's time t. \ref time "Calculus over time" has the measured orders and the
 * accuracy of each method.
 * @{
 */

/**
 * \defgroup quatcalc_differentiation Differentiation of sampled rotations
 * \brief omega and alpha at every sample of a series (t_i, q_i) (eq. 39-41).
 *
 * From samples (t_i, q_i), i < n, with strictly increasing times (any spacing), the angular
 * velocity omega = d/dt q (eq. 41) and acceleration alpha = d/dt omega at every sample, by
 * finite differences on the manifold: the neighbours are mapped to the tangent space of q_i,
 * x_j = q_j (-) q_i (eq. 33), and x'(t_i), x''(t_i) are taken with exact weights for the
 * actual (non-uniform) spacing (Fornberg). omega_i = x'(t_i) and alpha_i = x''(t_i) exactly,
 * as q = q_i (+) x(t) with x(t_i) = 0 (eq. 40). The sign of each q_i does not matter (q_i and
 * -q_i give the same result).
 *
 * Sampling limit: consecutive samples less than pi radians apart. The x_j of a stencil (up to
 * 5 steps wide) are unwrapped, each the logarithm of q_i^-1 q_j nearest the extrapolation of
 * the previous two, so every method is exact for a constant rate of up to pi per sample (to
 * rounding) and sees no wrap-around below it. A step within 2^-40 rad of pi has no determined
 * direction: ::QC_ERR_DOMAIN. A step beyond pi cannot be detected (the samples are those of
 * 2 pi minus it the other way) and is taken as that. Orders of accuracy in the spacing h:
 * \verbatim
   method            omega (samples used)                       alpha
   QC_DIFF_FORWARD   1 (i, i+1; backward at the last sample)    1 (i..i+2)
   QC_DIFF_BACKWARD  1 (i-1, i; forward at the first sample)    1 (i-2..i)
   QC_DIFF_CENTRAL   2 (i-1..i+1; one-sided 3 at the ends)      2 (i-1..i+1; 4 at the ends)
   QC_DIFF_FOURTH    4 (i-2..i+2; shifted at the ends)          4 (i-2..i+2; 6 at the ends)
   \endverbatim
 * alpha's interior orders 2 and 4 hold for uniform or smoothly varying spacing; an abrupt
 * change of spacing costs one order there. Minimum n: omega 2, 2, 3, 5; alpha 3, 3, 4, 6.
 *
 * Clustered stamps (e.g. duplicates nudged apart by 1 ns): a FOURTH or CENTRAL stencil whose
 * weights w_k amplify rounding more than 1024 times, i.e. sum |w_k| > 1024 / l_1 (omega) or
 * 1024 / (l_1 l_2) (alpha), l_1 <= l_2 the distances from t_i to its nearest stencil samples,
 * gives way to CENTRAL's stencil and then to the lowest-order one (omega: t_i and its nearer
 * neighbour; alpha: i-1, i, i+1, shifted inside at the ends), which is used as it is. The
 * rounding error of a result is then at most about 8 u (1 + X) 1024 / l_1 (omega) or
 * 8 u (1 + X) max(1024 / (l_1 l_2), S) (alpha), u = 2^-53, X the largest |x_j| of the stencil,
 * S the sum |w_k| of a one-sided 3-sample second difference at the ends; truncation adds that
 * of the formula used (order 1 at least). A second difference over samples delta apart
 * carries u / delta^2 of rounding whatever the formula: merge duplicate stamps rather than
 * nudging them for accelerations.
 * @{
 */

#define QC_DIFF_FORWARD 0  /**< Forward differences (order 1). */
#define QC_DIFF_BACKWARD 1 /**< Backward differences (order 1). */
#define QC_DIFF_CENTRAL 2  /**< Central differences (order 2). */
#define QC_DIFF_FOURTH 3   /**< Five-point central differences (order 4). */

/** The body frame: omega of eq. 41, the frame of q (+) v. */
#define QC_FRAME_BODY 0
/** The world frame: R(q_i) times the body vector (for alpha too). */
#define QC_FRAME_WORLD 1

/**
 * \brief The angular velocity at every sample of (t_i, q_i).
 *
 * omega[3*i + k] = component k of the angular velocity (rad per unit of t) at sample i, in the
 * frame `frame`, by `method` (the table of \ref quatcalc_differentiation). The output
 * may overlap the inputs.
 * \param[in]  t      \qc{n*1,times} sample times
 * \param[in]  q      \qc{n*4,unit} sample rotations, quaternion i at q + 4*i
 * \param[in]  n      \qc{count} number of samples
 * \param[in]  method \qc{enum:QC_DIFF_*,default:QC_DIFF_CENTRAL} the difference scheme
 * \param[in]  frame  \qc{enum:QC_FRAME_*,default:QC_FRAME_BODY} the frame of the result
 * \param[out] omega  \qc{n*3} angular velocity at each sample
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of t or q is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown method or frame
 * \retval ::QC_ERR_TOO_FEW_SAMPLES  n below the method's minimum
 * \retval ::QC_ERR_UNSORTED         t not strictly increasing
 * \retval ::QC_ERR_NOT_UNIT         a q_i is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_DOMAIN           consecutive samples pi apart (within 2^-40 rad)
 * \retval ::QC_ERR_NOMEM            allocation failed
 * \retval ::QC_ERR_OVERFLOW         a component of the result overflows
 */
QC_API qc_status qc_angular_velocity(const double *t, const double *q, size_t n, int32_t method,
                                     int32_t frame, double *omega);

/**
 * \brief The angular acceleration at every sample of (t_i, q_i): as qc_angular_velocity(),
 *        second derivative.
 *
 * alpha[3*i + k] = component k of the angular acceleration (rad per unit of t squared) at
 * sample i.
 * \param[in]  t      \qc{n*1,times} sample times
 * \param[in]  q      \qc{n*4,unit} sample rotations, quaternion i at q + 4*i
 * \param[in]  n      \qc{count} number of samples
 * \param[in]  method \qc{enum:QC_DIFF_*,default:QC_DIFF_CENTRAL} the difference scheme
 * \param[in]  frame  \qc{enum:QC_FRAME_*,default:QC_FRAME_BODY} the frame of the result
 * \param[out] alpha  \qc{n*3} angular acceleration at each sample
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of t or q is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown method or frame
 * \retval ::QC_ERR_TOO_FEW_SAMPLES  n below the method's minimum
 * \retval ::QC_ERR_UNSORTED         t not strictly increasing
 * \retval ::QC_ERR_NOT_UNIT         a q_i is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_DOMAIN           consecutive samples pi apart (within 2^-40 rad)
 * \retval ::QC_ERR_NOMEM            allocation failed
 * \retval ::QC_ERR_OVERFLOW         a component of the result overflows
 */
QC_API qc_status qc_angular_acceleration(const double *t, const double *q, size_t n,
                                         int32_t method, int32_t frame, double *alpha);

/** @} */

/**
 * \defgroup quatcalc_integration Integration of body angular velocity
 * \brief Attitudes from body rates, one step with its filter Jacobians, and an integrator
 *        of a rate callback (eq. 42-45).
 *
 * q(t + dt) = q(t) (+) Phi, Phi the rotation vector of the step (eq. 42-43; eq. 43 lacks its
 * left side, \ref math_errata "erratum"). Each step composes with Exp(Phi), so |q| stays 1 to
 * rounding by construction; nothing is renormalised (drift is not hidden). w0, w1 are the
 * body rates at the step's ends:
 * \verbatim
   QC_INTEGRATE_ZOH        Phi = dt w0 (zeroth-order hold, eq. 45)                  order 1
   QC_INTEGRATE_TRAPEZOID  Phi = dt (w0 + w1)/2                                     order 2
   QC_INTEGRATE_CONING     Phi = dt (w0 + w1)/2 + dt^2/12 (w0 x w1)                 order 2
   QC_INTEGRATE_MAGNUS4    Phi = h/2 (wa + wb) + sqrt(3)/12 h^2 (wa x wb)           order 4
   \endverbatim
 * CONING is the Magnus expansion with the commutator of a linearly varying rate; MAGNUS4
 * takes wa, wb, the rates at the Gauss points t + (1/2 -+ sqrt(3)/6) h; from samples, the
 * rates there come from the cubic through the 4 samples around the step (window shifted at
 * the ends). \ref math_integration "Integration" derives them.
 * @{
 */

#define QC_INTEGRATE_ZOH 0       /**< Zeroth-order hold (order 1). */
#define QC_INTEGRATE_TRAPEZOID 1 /**< Trapezoid rule (order 2). */
#define QC_INTEGRATE_CONING 2    /**< Trapezoid with the coning (commutator) term (order 2). */
#define QC_INTEGRATE_MAGNUS4 3   /**< Fourth-order Magnus with Gauss points (order 4). */

/**
 * \brief The attitudes at t[i] from body rates sampled at t[i] and a start attitude.
 *
 * q[4*i ..] = the attitude at t[i], i < n, from body rates omega[3*i ..] at t[i] (rad per unit
 * of t; e.g. gyroscope samples) and the start q[0 ..] = q0/|q0|, by `method` (the table of
 * \ref quatcalc_integration).
 * t strictly increasing, any spacing. n >= 1 (2 for ZOH, TRAPEZOID, CONING to do anything;
 * MAGNUS4 needs n >= 4). The output may overlap the inputs.
 * \param[in]  t      \qc{n*1,times} sample times
 * \param[in]  omega  \qc{n*3} body rates at the samples
 * \param[in]  n      \qc{count} number of samples
 * \param[in]  q0     \qc{4,unit} attitude at t[0]
 * \param[in]  method \qc{enum:QC_INTEGRATE_*,default:QC_INTEGRATE_CONING} the integration rule
 * \param[out] q      \qc{n*4,unit} attitudes at the samples
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       an input component is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown method
 * \retval ::QC_ERR_TOO_FEW_SAMPLES  n = 0, or n < 4 for MAGNUS4
 * \retval ::QC_ERR_UNSORTED         t not strictly increasing
 * \retval ::QC_ERR_NOT_UNIT         q0 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_NOMEM            allocation failed
 * \retval ::QC_ERR_OVERFLOW         a step's rotation vector is not finite
 */
QC_API qc_status qc_integrate_samples(const double *t, const double *omega, size_t n,
                                      const double q0[4], int32_t method, double *q);

/**
 * \brief One step q1 = q0 (+) Phi(w0, w1, dt) of ZOH, TRAPEZOID or CONING, and the Jacobians
 *        an error-state Kalman filter propagates.
 *
 * In the eq. 67 convention, q1(q0 (+) d) (-) q1 = J_q0 d; plain derivatives for the rates:
 * \verbatim
   J_q0 = R(Exp Phi)^T,   J_w0 = J_r(Phi) dPhi/dw0,   J_w1 = J_r(Phi) dPhi/dw1
   dPhi/dw0 = dt I (ZOH),  dt/2 I (TRAPEZOID),  dt/2 I - dt^2/12 [w1 x] (CONING)
   dPhi/dw1 = 0,           dt/2 I,              dt/2 I + dt^2/12 [w0 x]
   \endverbatim
 * J_r is qc_right_jacobian(). Any of q1, J_q0, J_w0, J_w1 may be NULL (not computed), not
 * all. dt may be negative (a backward step).
 * \param[in]  q0     \qc{4,unit} attitude at the start of the step
 * \param[in]  w0     \qc{3} body rate at the start
 * \param[in]  w1     \qc{3} body rate at the end
 * \param[in]  dt     the step, in units of t
 * \param[in]  method \qc{enum:QC_INTEGRATE_ZOH|QC_INTEGRATE_TRAPEZOID|QC_INTEGRATE_CONING,default:QC_INTEGRATE_CONING}
 *                    the integration rule
 * \param[out] q1     \qc{4,unit,opt} attitude at the end
 * \param[out] J_q0   \qc{3x3,opt} dq1/dq0
 * \param[out] J_w0   \qc{3x3,opt} dq1/dw0
 * \param[out] J_w1   \qc{3x3,opt} dq1/dw1
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q0, w0 or w1 is NULL
 * \retval ::QC_ERR_NOT_FINITE       an input is not finite
 * \retval ::QC_ERR_NOT_UNIT         q0 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown method, #QC_INTEGRATE_MAGNUS4, or no output
 * \retval ::QC_ERR_OVERFLOW         Phi is not finite
 */
QC_API qc_status qc_integrate_step(const double q0[4], const double w0[3], const double w1[3],
                                   double dt, int32_t method, double q1[4], double J_q0[9],
                                   double J_w0[9], double J_w1[9]);

/**
 * \brief A body angular velocity given as a function of time.
 *
 * Writes omega(t) (rad per unit of t) to omega[0..2] and returns 0. Failure: return any
 * non-zero int32_t; the integration stops at once (fn is not called again) and the caller gets
 * ::QC_ERR_CALLBACK, q1 untouched, and a message with the returned value and t. A C++
 * exception thrown by fn is caught at the call and is ::QC_ERR_CALLBACK too (the message has
 * what() of a std::exception). omega is filled with NaN before each call, so a component fn
 * leaves unwritten (or any non-finite one) is ::QC_ERR_NOT_FINITE. fn must return normally
 * (no longjmp out of the library). `user` is passed through unchanged. Usable from ctypes
 * (`CFUNCTYPE(c_int32, c_double, c_void_p, POINTER(c_double))`) and Fortran (a bind(c)
 * function with value arguments t and user, returning integer(c_int32_t)). It runs in the
 * caller's floating-point environment (rounding mode, FTZ/DAZ, traps), not in the one the
 * library computes in.
 */
typedef int32_t (*qc_rate_fn)(double t, void *user, double omega[3]);

/**
 * \brief q1 = q(t1) from q(t0) = q0/|q0| and the body rate omega(t) = fn(t, user), by
 *        Magnus-4 with Gauss points.
 *
 * fn is called twice per step, never at t0 or t1 themselves:
 *   - steps > 0, tolerance = 0: `steps` equal steps (order 4);
 *   - steps = 0, tolerance > 0: adaptive steps, h <= |t1 - t0|/16 (at least 16 steps). A
 *     step is accepted when its error estimate, the larger of |(two half steps) (-) (one
 *     step)|/15 and |(two half steps) (-) (Magnus-4 on the step's ends and middle, Simpson's
 *     nodes)|, is at most tolerance |h|/|t1 - t0|, so the attitude error at t1 is of the order
 *     of `tolerance` radians; the two half steps are kept (no extrapolation, no
 *     renormalisation); h changes by 0.9 (allowed/error)^(1/5), within a factor 1/5 to 4. At
 *     most 10^7 accepted steps. A discontinuity of omega (seen at a step's end) cannot meet a
 *     per-length tolerance: ::QC_ERR_NOT_CONVERGED; integrate piecewise between
 *     discontinuities. Features of omega narrower than about h/10 that fall between all nodes
 *     are not seen.
 *
 * Times are offsets from t0 kept in halves: any finite t0, t1 work (fn always gets a finite t
 * inside [t0, t1]; where |t1 - t0| is far below ulp(t0) it gets t rounded to a double).
 *
 * t1 < t0 integrates backward; t1 = t0 gives q1 = q0/|q0|. fn must be reentrant if this is
 * called from several threads. On failure q1 is untouched.
 * \param[in]  fn          \qc{callback} the body rate
 * \param[in]  user        \qc{user} passed to fn
 * \param[in]  q0          \qc{4,unit} attitude at t0
 * \param[in]  t0          start time
 * \param[in]  t1          end time
 * \param[in]  steps       number of equal steps, or 0 for adaptive steps
 * \param[in]  tolerance   \qc{range:0:inf} attitude error at t1 in radians (adaptive), or 0
 * \param[out] q1          \qc{4,unit} attitude at t1
 * \param[out] steps_taken \qc{1,opt} the number of accepted steps, also on failure
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     fn, q0 or q1 is NULL
 * \retval ::QC_ERR_NOT_FINITE       q0, t0, t1, tolerance, or an omega returned by fn is not
 *                                   finite
 * \retval ::QC_ERR_NOT_UNIT         q0 is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT both or neither of steps and tolerance given, negative
 *                                   tolerance
 * \retval ::QC_ERR_CALLBACK         fn returned non-zero or threw a C++ exception
 * \retval ::QC_ERR_NOT_CONVERGED    more than 10^7 steps, the step underflows, or the error
 *                                   estimate is not finite
 * \retval ::QC_ERR_OVERFLOW         a step's rotation vector is not finite (rates times step
 *                                   overflow)
 */
QC_API qc_status qc_integrate_rate_fn(qc_rate_fn fn, void *user, const double q0[4], double t0,
                                      double t1, size_t steps, double tolerance, double q1[4],
                                      size_t *steps_taken);

/** @} */

/**
 * \defgroup quatcalc_trajectory Trajectories
 * \brief Immutable handles interpolating keyframes (t_i, q_i): SLERP, SQUAD, a C2 cubic spline
 *        and a cumulative B-spline, with omega, alpha and control Jacobians.
 *
 * A trajectory is built once from keyframes (t_i, q_i), i < n (t strictly increasing, any
 * spacing unless stated, q unit, either sign); the arrays are copied, so the caller may free
 * them after creation. The handle is immutable: every function below only reads it, so
 * concurrent qc_trajectory_eval() / qc_trajectory_eval_many() / ... calls on one handle from
 * several threads are safe (no locks, no hidden state). Destroying a handle while another
 * thread uses it is not. Keyframe signs are aligned on creation (q_i . q_i+1 >= 0), so q(t) is
 * continuous in R^4. for every kind, while neighbouring keyframes are less than pi
 * apart. omega and alpha are body-frame angular velocity and acceleration
 * (eq. 41), per unit of t. On [t_i, t_i+1], eta = (t - t_i)/(t_i+1 - t_i).
 * @{
 */

/** \brief An immutable trajectory: create with qc_trajectory_create(), free with
 *         qc_trajectory_destroy(). */
typedef struct qc_trajectory qc_trajectory;

/**
 * SLERP between neighbouring keyframes: q_i (+) eta (q_i+1 (-) q_i) (eq. 35). omega is
 * constant on each interval and alpha = 0 inside (C0). n >= 2; range [t_0, t_n-1].
 */
#define QC_TRAJ_SLERP 0
/**
 * Shoemake's SQUAD: slerp(slerp(q_i, q_i+1, eta), slerp(s_i, s_i+1, eta), 2 eta (1 - eta)),
 * inner points s_i = q_i (+) -((q_i+1 (-) q_i) + (q_i-1 (-) q_i))/4 with s_i . q_i >= 0,
 * s_0 = q_0, s_n-1 = q_n-1. The outer slerp and the inner one follow the quaternions
 * (a (a^-1 b)^e, the quaternion power, not the shortest rotation, which would switch branch
 * inside an interval once keyframes are about 1.8 rad apart); omega, alpha analytic (chain
 * rule). C1 on uniform spacing. n >= 2; range [t_0, t_n-1].
 */
#define QC_TRAJ_SQUAD 1
/**
 * Interpolating cubic rotation spline: on [t_i, t_i+1], q_i (+) r_i(t), r_i cubic with
 * r_i(t_i) = 0, r_i(t_i+1) = q_i+1 (-) q_i; the angular velocities at the keyframes are solved
 * for so that omega and alpha are continuous at every keyframe (C2), alpha = 0 at both ends
 * (natural). omega, alpha analytic. n >= 2; range [t_0, t_n-1].
 */
#define QC_TRAJ_CUBIC_C2 2
/**
 * Cumulative cubic B-spline, smoothing: the q_i are control rotations, not passed through. On
 * [t_i, t_i+1], q = q_i-1 Exp(l1 d1) Exp(l2 d2) Exp(l3 d3), d_j = q_i-1+j (-) q_i-2+j,
 * l1 = (5 + 3u - 3u^2 + u^3)/6, l2 = (1 + 3u + 3u^2 - 2u^3)/6, l3 = u^3/6, u = eta. C2; omega,
 * alpha analytic; Jacobians with respect to the controls (qc_trajectory_control_jacobians()).
 * Uniform spacing required (each t_i within 1e-9 spacings of the uniform grid). n >= 4;
 * range [t_1, t_n-2].
 */
#define QC_TRAJ_BSPLINE 3

/** Evaluation outside [t_begin, t_end] is ::QC_ERR_OUT_OF_RANGE (qc_trajectory_create()'s
 *  policy). */
#define QC_RANGE_ERROR 0
/** Outside the range: the end's attitude, omega = alpha = 0 (at rest). */
#define QC_RANGE_CLAMP 1
/** Outside the range: constant angular velocity from the end, q_e (+) (t - t_e) omega_e,
 *  omega = omega_e, alpha = 0. */
#define QC_RANGE_EXTRAPOLATE 2

/**
 * \brief A new trajectory of kind `kind` through (t[i], q[4*i ..]), i < n, with the policy
 *        #QC_RANGE_ERROR.
 *
 * Free it with qc_trajectory_destroy(). On failure *out is untouched and nothing is allocated.
 * \qcfn{huge_n}
 * \param[in]  t    \qc{n*1,times} keyframe times
 * \param[in]  q    \qc{n*4,unit} keyframe rotations
 * \param[in]  n    \qc{count} number of keyframes
 * \param[in]  kind \qc{enum:QC_TRAJ_*,default:QC_TRAJ_CUBIC_C2} the interpolation
 * \param[out] out  \qc{handle} receives the new trajectory
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown kind; BSPLINE times not uniform
 * \retval ::QC_ERR_TOO_FEW_SAMPLES  n below the kind's minimum, n = 0
 * \retval ::QC_ERR_NOT_FINITE       a component of t or q is not finite
 * \retval ::QC_ERR_UNSORTED         t not strictly increasing
 * \retval ::QC_ERR_NOT_UNIT         a q_i is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_NOMEM            allocation failed (e.g. a huge n: checked before the
 *                                   arrays are read)
 * \retval ::QC_ERR_NOT_CONVERGED    CUBIC_C2: Newton's method on the continuity conditions
 *                                   found no solution (the natural spline need not exist
 *                                   when rotations of radians lie between keyframes close in
 *                                   time; docs/time.md gives the measured rates)
 * \retval ::QC_ERR_OVERFLOW         derivatives not representable (e.g. intervals of 1e-310)
 */
QC_API qc_status qc_trajectory_create(const double *t, const double *q, size_t n, int32_t kind,
                                      qc_trajectory **out);

/**
 * \brief As qc_trajectory_create(), with an out-of-range policy.
 * \qcfn{huge_n}
 * \param[in]  t      \qc{n*1,times} keyframe times
 * \param[in]  q      \qc{n*4,unit} keyframe rotations
 * \param[in]  n      \qc{count} number of keyframes
 * \param[in]  kind   \qc{enum:QC_TRAJ_*,default:QC_TRAJ_CUBIC_C2} the interpolation
 * \param[in]  policy \qc{enum:QC_RANGE_*,default:QC_RANGE_ERROR} what evaluation outside the range does
 * \param[out] out    \qc{handle} receives the new trajectory
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown kind or policy; BSPLINE times not uniform
 * \retval ::QC_ERR_TOO_FEW_SAMPLES  n below the kind's minimum, n = 0
 * \retval ::QC_ERR_NOT_FINITE       a component of t or q is not finite
 * \retval ::QC_ERR_UNSORTED         t not strictly increasing
 * \retval ::QC_ERR_NOT_UNIT         a q_i is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_NOMEM            allocation failed
 * \retval ::QC_ERR_NOT_CONVERGED    CUBIC_C2: its fixed-point solve did not converge
 * \retval ::QC_ERR_OVERFLOW         derivatives not representable
 */
QC_API qc_status qc_trajectory_create_ex(const double *t, const double *q, size_t n,
                                         int32_t kind, int32_t policy, qc_trajectory **out);

/**
 * \brief Frees a trajectory. NULL is a no-op.
 * \param[in] traj \qc{handle} the trajectory, or NULL
 */
QC_API void qc_trajectory_destroy(qc_trajectory *traj);

/**
 * \brief The attitude q(t), body angular velocity omega(t) and acceleration alpha(t).
 *
 * Any of q, omega, alpha may be NULL (not computed), not all three. On a keyframe t_i the
 * interval starting at t_i is used (the last one at t_end).
 * \param[in]  traj  \qc{handle} the trajectory
 * \param[in]  t     \qc{traj_time} the time
 * \param[out] q     \qc{4,unit,opt} q(t)
 * \param[out] omega \qc{3,opt} omega(t)
 * \param[out] alpha \qc{3,opt} alpha(t)
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     traj is NULL
 * \retval ::QC_ERR_NOT_FINITE       t is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT q, omega and alpha are all NULL
 * \retval ::QC_ERR_OUT_OF_RANGE     t outside the range under #QC_RANGE_ERROR
 * \retval ::QC_ERR_OVERFLOW         e.g. extrapolating so far that (t - t_e) omega_e overflows
 */
QC_API qc_status qc_trajectory_eval(const qc_trajectory *traj, double t, double q[4],
                                    double omega[3], double alpha[3]);

/**
 * \brief qc_trajectory_eval() at t[j], j < m.
 *
 * Into q[4*j ..], omega[3*j ..], alpha[3*j ..] (each may be NULL, not all). All times are
 * checked first: on failure nothing is written. m = 0 is a no-op.
 * \param[in]  traj  \qc{handle} the trajectory
 * \param[in]  t     \qc{m*1,traj_time} the times
 * \param[in]  m     \qc{count} number of times
 * \param[out] q     \qc{m*4,unit,opt} q(t_j)
 * \param[out] omega \qc{m*3,opt} omega(t_j)
 * \param[out] alpha \qc{m*3,opt} alpha(t_j)
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     traj or t is NULL
 * \retval ::QC_ERR_NOT_FINITE       a t_j is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT q, omega and alpha are all NULL
 * \retval ::QC_ERR_OUT_OF_RANGE     a t_j outside the range under #QC_RANGE_ERROR
 * \retval ::QC_ERR_NOMEM            allocation failed
 * \retval ::QC_ERR_OVERFLOW         a result overflows
 */
QC_API qc_status qc_trajectory_eval_many(const qc_trajectory *traj, const double *t, size_t m,
                                         double *q, double *omega, double *alpha);

/**
 * \brief The range [t_begin, t_end] of the trajectory: [t_0, t_n-1], or [t_1, t_n-2] for
 *        #QC_TRAJ_BSPLINE.
 * \param[in]  traj    \qc{handle} the trajectory
 * \param[out] t_begin \qc{1} start of the range
 * \param[out] t_end   \qc{1} end of the range
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 */
QC_API qc_status qc_trajectory_range(const qc_trajectory *traj, double *t_begin, double *t_end);

/**
 * \brief The number of keyframes (control rotations for #QC_TRAJ_BSPLINE) the trajectory was
 *        created with.
 * \param[in]  traj \qc{handle} the trajectory
 * \param[out] n    \qc{1} number of keyframes
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 */
QC_API qc_status qc_trajectory_sample_count(const qc_trajectory *traj, size_t *n);

/**
 * \brief The kind and the out-of-range policy of a trajectory.
 *
 * Either pointer may be NULL, not both.
 * \param[in]  traj   \qc{handle} the trajectory
 * \param[out] kind   \qc{1,opt} its `QC_TRAJ_*` kind
 * \param[out] policy \qc{1,opt} its `QC_RANGE_*` policy
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     traj is NULL
 * \retval ::QC_ERR_INVALID_ARGUMENT kind and policy are both NULL
 */
QC_API qc_status qc_trajectory_info(const qc_trajectory *traj, int32_t *kind, int32_t *policy);

/**
 * \brief For #QC_TRAJ_BSPLINE: the Jacobians of q(t) with respect to the 4 control rotations
 *        it depends on.
 *
 * q(t) depends on the controls first .. first + 3 (*first = i - 1 on [t_i, t_i+1]);
 * J[9*k ..] (row-major) is the Jacobian of q(t) with respect to control first + k in the
 * eq. 67 convention: q(.., p_k (+) d, ..) (-) q = J_k d + O(|d|^2). With p_j = q_first+j,
 * A_j = Exp(l_j d_j), P_j = A_j+1 ... A_3 (P_3 = 1):
 * \verbatim
   J_k = [k = 0] R(P_0)^T + [k >= 1] R(P_k)^T J_r(l_k d_k) l_k J_r^-1(d_k)
         - [k <= 2] R(P_k+1)^T J_r(l_k+1 d_k+1) l_k+1 J_l^-1(d_k+1)
   \endverbatim
 * by the rules for (+) and (-) and the chain rule (eq. 83-85, \ref math "The mathematics").
 * Outside the range: the end's Jacobians under #QC_RANGE_CLAMP, ::QC_ERR_OUT_OF_RANGE
 * otherwise.
 * \param[in]  traj  \qc{handle} a #QC_TRAJ_BSPLINE trajectory
 * \param[in]  t     \qc{traj_time} the time
 * \param[out] first \qc{1} index of the first control q(t) depends on
 * \param[out] J     \qc{4x3x3} J_0 .. J_3, each 3x3 row-major
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       t is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT not a B-spline
 * \retval ::QC_ERR_OUT_OF_RANGE     t outside the range, except under #QC_RANGE_CLAMP
 * \retval ::QC_ERR_OVERFLOW         a result overflows
 */
QC_API qc_status qc_trajectory_control_jacobians(const qc_trajectory *traj, double t,
                                                 size_t *first, double J[36]);

/** @} */
/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_batch Batch API
 * \brief One call for n elements: the element-wise forms `qc_<op>_n` and the choice of their
 *        SIMD kernels.
 *
 * \ref batch "Batch API and performance" has the measured throughput.
 * @{
 */

/**
 * \defgroup quatcalc_batch_forms Batch forms
 * \brief `qc_<op>_n` applies `qc_<op>` to n elements stored contiguously.
 *
 * Element after element: n x 4 doubles for quaternions, n x 3 for vectors, n x 9 for
 * matrices (a C-ordered numpy (n, 4) array or a Fortran (4, n) array passes as is). Element i
 * of every array is used only for element i of the outputs. The `_1n` / `_n1` forms broadcast
 * one operand (a single element, double[4]) against n elements of the other.
 *
 * Per element, the result, the checks and their order are exactly those of the
 * single-element function named in each description (same accuracy limits, same statuses).
 * Precision: every result is bitwise equal to the single-element function's, on every
 * dispatch path (stronger than the 1 u per component the batch API promises at least):
 *   - the portable path, and every function without a SIMD kernel on any path, runs the
 *     single-element function's own code per element (bitwise by construction);
 *   - the AVX2 / AVX-512 kernels (compose, between, rotate, rotate_inverse and their
 *     broadcast forms, to_matrix, inverse, normalize, expmap, logmap, boxplus, boxminus,
 *     slerp, and the value + Jacobian forms `qc_<op>_j_n`) run the core's own arithmetic,
 *     written once over scalar or vector lanes: the same compensated (double-double) sums
 *     in the same order, the library's own sin/cos and atan polynomials (no libm), with
 *     the exact products a b = p + e taken by one FMA instead of Dekker's split (the same
 *     exact e). Blocks with an operand where the two could differ (a
 *     non-zero component outside [2^-400, 2^400], a vector or norm outside the core's
 *     unscaled range, an expmap angle beyond 2^24 where the core uses libm) or with a bad
 *     element go to the scalar core. The batch tests check the equality on every path the
 *     CPU has.
 *
 * The single-element qc_compose(), qc_rotate() and qc_rotate_inverse() likewise take a 4-lane
 * vector form on the AVX2 / AVX-512 paths, bitwise equal to the portable path's result.
 *
 * Common arguments of every `qc_*_n` function:
 *   - `n`: the number of elements. n = 0 does nothing and returns ::QC_OK (the arrays may
 *     then be NULL).
 *   - `first_bad`: optional (may be NULL): receives the index of the first element that
 *     failed, or n when none failed.
 *   - `n_bad`: optional (may be NULL): receives the number of elements that failed (0 on
 *     ::QC_OK).
 *
 * Error model of every `qc_*_n` function: a NULL data array with n > 0 returns
 * ::QC_ERR_NULL_POINTER before any element is computed (*first_bad = 0, *n_bad = n, no output
 * written). Otherwise every element is computed on its own: valid elements get their
 * results; an element that fails (for the reasons its single-element function lists) keeps
 * its outputs untouched; the return value is the status of the first failing element
 * (::QC_OK if none), and qc_last_error_message() names the function, that element's index,
 * the failure count and the argument at fault. Inputs are never modified, except through an
 * output that is the same array (in-place use: an output may be exactly the same memory as an
 * input of the same shape, e.g. `qc_compose_n(n, q, p, q, NULL, NULL)`). Any other overlap of
 * an output's bytes with another array (e.g. out = q + 4, or v (n x 3) at the start of q
 * (n x 4)) returns ::QC_ERR_INVALID_ARGUMENT before any element is computed (*first_bad = 0,
 * *n_bad = n, no output written), the message naming the two arguments. Thread-safe and
 * reentrant, like every function of this header.
 * @{
 */

/**
 * \brief out_i = q_i p_i (qc_compose(), eq. 3).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4} left factors
 * \param[in]  p         \qc{n*4} right factors
 * \param[out] out       \qc{n*4} products
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_compose())
 */
QC_API qc_status qc_compose_n(size_t n, const double *q, const double *p, double *out,
                              size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q p_i (qc_compose(), eq. 3) for one q: one rotation applied after many.
 *
 * With unit quaternions, R(out_i) = R(q) R(p_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{4} the left factor of every product
 * \param[in]  p         \qc{n*4} right factors
 * \param[out] out       \qc{n*4} products
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_compose())
 */
QC_API qc_status qc_compose_1n(size_t n, const double q[4], const double *p, double *out,
                               size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i p (qc_compose(), eq. 3) for one p: many rotations composed with one
 *        applied first.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4} left factors
 * \param[in]  p         \qc{4} the right factor of every product
 * \param[out] out       \qc{n*4} products
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_compose())
 */
QC_API qc_status qc_compose_n1(size_t n, const double *q, const double p[4], double *out,
                               size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i^-1 (qc_inverse(), eq. 4).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4} quaternions
 * \param[out] out       \qc{n*4} inverses
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_inverse())
 */
QC_API qc_status qc_inverse_n(size_t n, const double *q, double *out, size_t *first_bad,
                              size_t *n_bad);

/**
 * \brief out_i = q_i / |q_i| (qc_normalize()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4} quaternions
 * \param[out] out       \qc{n*4,unit} unit quaternions
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_normalize())
 */
QC_API qc_status qc_normalize_n(size_t n, const double *q, double *out, size_t *first_bad,
                                size_t *n_bad);

/**
 * \brief out_i = R(q_i) v_i (qc_rotate(), eq. 17).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_rotate())
 */
QC_API qc_status qc_rotate_n(size_t n, const double *q, const double *v, double *out,
                             size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q) v_i (qc_rotate(), eq. 17): one rotation applied to n vectors.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{4,unit} the rotation
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_rotate())
 */
QC_API qc_status qc_rotate_1n(size_t n, const double q[4], const double *v, double *out,
                              size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q_i)^T v_i (qc_rotate_inverse()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_rotate_inverse())
 */
QC_API qc_status qc_rotate_inverse_n(size_t n, const double *q, const double *v, double *out,
                                     size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q)^T v_i (qc_rotate_inverse()) for one q.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{4,unit} the rotation
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_rotate_inverse())
 */
QC_API qc_status qc_rotate_inverse_1n(size_t n, const double q[4], const double *v,
                                      double *out, size_t *first_bad, size_t *n_bad);

/**
 * \brief q_i = Exp(v_i) (qc_expmap(), eq. 13, 15).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  v         \qc{n*3} rotation vectors, radians
 * \param[out] q         \qc{n*4,unit} rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_expmap())
 */
QC_API qc_status qc_expmap_n(size_t n, const double *v, double *q, size_t *first_bad,
                             size_t *n_bad);

/**
 * \brief v_i = Log(q_i) (qc_logmap()), shortest branch.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[out] v         \qc{n*3} rotation vectors, radians
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_logmap())
 */
QC_API qc_status qc_logmap_n(size_t n, const double *q, double *v, size_t *first_bad,
                             size_t *n_bad);

/**
 * \brief R_i = R(q_i) (qc_to_matrix(), eq. 16), row-major.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[out] R         \qc{n*3x3,rot} their matrices
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_to_matrix())
 */
QC_API qc_status qc_to_matrix_n(size_t n, const double *q, double *R, size_t *first_bad,
                                size_t *n_bad);

/**
 * \brief q_i with R(q_i) = R_i (qc_from_matrix(): the quaternion of the nearest rotation,
 *        canonical q0 >= 0, the same orthonormality test).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  R         \qc{n*3x3,rot} rotation matrices
 * \param[out] q         \qc{n*4,unit} their quaternions
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_from_matrix())
 */
QC_API qc_status qc_from_matrix_n(size_t n, const double *R, double *q, size_t *first_bad,
                                  size_t *n_bad);

/**
 * \brief out_i = q_i (+) v_i = q_i Exp(v_i) (qc_boxplus(), eq. 32).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} perturbations, radians
 * \param[out] out       \qc{n*4,unit} perturbed rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_boxplus())
 */
QC_API qc_status qc_boxplus_n(size_t n, const double *q, const double *v, double *out,
                              size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i (-) p_i = Log(p_i^-1 q_i) (qc_boxminus(), eq. 33), shortest branch.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} end rotations
 * \param[in]  p         \qc{n*4,unit} start rotations
 * \param[out] out       \qc{n*3} differences, radians
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_boxminus())
 */
QC_API qc_status qc_boxminus_n(size_t n, const double *q, const double *p, double *out,
                               size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q1_i^-1 q2_i (qc_between(), eq. 57).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} start rotations
 * \param[in]  q2        \qc{n*4,unit} end rotations
 * \param[out] out       \qc{n*4,unit} q1_i^-1 q2_i
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_between())
 */
QC_API qc_status qc_between_n(size_t n, const double *q1, const double *q2, double *out,
                              size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = slerp(q1_i, q2_i, eta_i) = q1_i (+) eta_i (q2_i (-) q1_i) (qc_slerp(),
 *        eq. 35), shortest path, any finite eta_i.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} rotations at eta = 0
 * \param[in]  q2        \qc{n*4,unit} rotations at eta = 1
 * \param[in]  eta       \qc{n*1} interpolation parameters
 * \param[out] out       \qc{n*4,unit} interpolated rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_slerp())
 */
QC_API qc_status qc_slerp_n(size_t n, const double *q1, const double *q2, const double *eta,
                            double *out, size_t *first_bad, size_t *n_bad);

/**
 * \brief As qc_slerp_n() with the same eta for every element.
 *
 * A non-finite eta fails every element (::QC_ERR_NOT_FINITE, *n_bad = n).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} rotations at eta = 0
 * \param[in]  q2        \qc{n*4,unit} rotations at eta = 1
 * \param[in]  eta       the interpolation parameter of every element
 * \param[out] out       \qc{n*4,unit} interpolated rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_slerp())
 */
QC_API qc_status qc_slerp_n_scalar(size_t n, const double *q1, const double *q2, double eta,
                                   double *out, size_t *first_bad, size_t *n_bad);

/**
 * \brief Jacobians of q1_i q2_i, element by element qc_jacobian_compose() (eq. 74-75):
 *        J1_i = R(q2_i)^T, J2_i = I.
 *
 * Either Jacobian may be NULL (not computed) but not both (::QC_ERR_INVALID_ARGUMENT before
 * any element, *first_bad = 0, *n_bad = n).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} left factors
 * \param[in]  q2        \qc{n*4,unit} right factors
 * \param[out] J1        \qc{n*3x3,opt} d(q1 q2)/dq1
 * \param[out] J2        \qc{n*3x3,opt} d(q1 q2)/dq2
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK                   every element succeeded
 * \retval ::QC_ERR_NULL_POINTER     an input array is NULL with n > 0
 * \retval ::QC_ERR_INVALID_ARGUMENT J1 and J2 are both NULL
 * \retval other                     the status of the first failing element
 *                                   (qc_jacobian_compose())
 */
QC_API qc_status qc_jacobian_compose_n(size_t n, const double *q1, const double *q2,
                                       double *J1, double *J2, size_t *first_bad,
                                       size_t *n_bad);

/**
 * \brief Jacobians of R(q_i) v_i, element by element qc_jacobian_rotate():
 *        Jq_i = -R(q_i) [v_i x], Jv_i = R(q_i).
 *
 * Either Jacobian may be NULL but not both (::QC_ERR_INVALID_ARGUMENT, as
 * qc_jacobian_compose_n()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] Jq        \qc{n*3x3,opt} d(R(q) v)/dq
 * \param[out] Jv        \qc{n*3x3,opt} d(R(q) v)/dv
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK                   every element succeeded
 * \retval ::QC_ERR_NULL_POINTER     an input array is NULL with n > 0
 * \retval ::QC_ERR_INVALID_ARGUMENT Jq and Jv are both NULL
 * \retval other                     the status of the first failing element
 *                                   (qc_jacobian_rotate())
 */
QC_API qc_status qc_jacobian_rotate_n(size_t n, const double *q, const double *v, double *Jq,
                                      double *Jv, size_t *first_bad, size_t *n_bad);

/**
 * \brief Jacobians of q_i (+) v_i, element by element qc_jacobian_boxplus():
 *        Jq_i = R(Exp(v_i))^T, Jv_i = J_r(v_i).
 *
 * Either Jacobian may be NULL but not both (::QC_ERR_INVALID_ARGUMENT, as
 * qc_jacobian_compose_n()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} perturbations, radians
 * \param[out] Jq        \qc{n*3x3,opt} d(q (+) v)/dq
 * \param[out] Jv        \qc{n*3x3,opt} d(q (+) v)/dv
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK                   every element succeeded
 * \retval ::QC_ERR_NULL_POINTER     an input array is NULL with n > 0
 * \retval ::QC_ERR_INVALID_ARGUMENT Jq and Jv are both NULL
 * \retval other                     the status of the first failing element
 *                                   (qc_jacobian_boxplus())
 */
QC_API qc_status qc_jacobian_boxplus_n(size_t n, const double *q, const double *v, double *Jq,
                                       double *Jv, size_t *first_bad, size_t *n_bad);

/**
 * \brief Jacobians of d_i = q_i (-) p_i, element by element qc_jacobian_boxminus():
 *        Jq_i = J_r^-1(d_i), Jp_i = -J_l^-1(d_i).
 *
 * Either Jacobian may be NULL but not both (::QC_ERR_INVALID_ARGUMENT, as
 * qc_jacobian_compose_n()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} end rotations
 * \param[in]  p         \qc{n*4,unit} start rotations
 * \param[out] Jq        \qc{n*3x3,opt} d(q (-) p)/dq
 * \param[out] Jp        \qc{n*3x3,opt} d(q (-) p)/dp
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK                   every element succeeded
 * \retval ::QC_ERR_NULL_POINTER     an input array is NULL with n > 0
 * \retval ::QC_ERR_INVALID_ARGUMENT Jq and Jp are both NULL
 * \retval other                     the status of the first failing element
 *                                   (qc_jacobian_boxminus())
 */
QC_API qc_status qc_jacobian_boxminus_n(size_t n, const double *q, const double *p, double *Jq,
                                        double *Jp, size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q1_i q2_i with J_q1_i = R(q2_i)^T, J_q2_i = I (qc_compose_j(), eq. 74-75).
 *
 * The value is required; either Jacobian may be NULL (not computed), both too. Shared
 * intermediate results are computed once per element (SIMD kernels on the AVX2 / AVX-512
 * paths); every output is bitwise that of qc_compose_j() on every dispatch path.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} left factors
 * \param[in]  q2        \qc{n*4,unit} right factors
 * \param[out] out       \qc{n*4,unit} products
 * \param[out] J_q1      \qc{n*3x3,opt} d(q1 q2)/dq1
 * \param[out] J_q2      \qc{n*3x3,opt} d(q1 q2)/dq2
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_compose_j())
 */
QC_API qc_status qc_compose_j_n(size_t n, const double *q1, const double *q2, double *out,
                        double *J_q1, double *J_q2, size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q1_i^-1 q2_i with J_q1_i = -R(out_i)^T, J_q2_i = I (qc_between_j(), eq. 82, 85).
 *
 * The value is required; either Jacobian may be NULL (not computed), both too. Shared
 * intermediate results are computed once per element (SIMD kernels on the AVX2 / AVX-512
 * paths); every output is bitwise that of qc_between_j() on every dispatch path.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} reference rotations
 * \param[in]  q2        \qc{n*4,unit} rotations
 * \param[out] out       \qc{n*4,unit} q1^-1 q2
 * \param[out] J_q1      \qc{n*3x3,opt} d(q1^-1 q2)/dq1
 * \param[out] J_q2      \qc{n*3x3,opt} d(q1^-1 q2)/dq2
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_between_j())
 */
QC_API qc_status qc_between_j_n(size_t n, const double *q1, const double *q2, double *out,
                        double *J_q1, double *J_q2, size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q_i) v_i with J_q_i = -R(q_i) [v_i x], J_v_i = R(q_i) (qc_rotate_j()).
 *
 * The value is required; either Jacobian may be NULL (not computed), both too. Shared
 * intermediate results are computed once per element (SIMD kernels on the AVX2 / AVX-512
 * paths); every output is bitwise that of qc_rotate_j() on every dispatch path.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] J_q       \qc{n*3x3,opt} d(R(q) v)/dq
 * \param[out] J_v       \qc{n*3x3,opt} d(R(q) v)/dv
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_rotate_j())
 */
QC_API qc_status qc_rotate_j_n(size_t n, const double *q, const double *v, double *out,
                        double *J_q, double *J_v, size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q_i)^T v_i with J_q_i = [out_i x], J_v_i = R(q_i)^T (qc_rotate_inverse_j()).
 *
 * The value is required; either Jacobian may be NULL (not computed), both too. Shared
 * intermediate results are computed once per element (SIMD kernels on the AVX2 / AVX-512
 * paths); every output is bitwise that of qc_rotate_inverse_j() on every dispatch path.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} vectors rotated by q^-1
 * \param[out] J_q       \qc{n*3x3,opt} d(R(q)^T v)/dq
 * \param[out] J_v       \qc{n*3x3,opt} d(R(q)^T v)/dv
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_rotate_inverse_j())
 */
QC_API qc_status qc_rotate_inverse_j_n(size_t n, const double *q, const double *v, double *out,
                        double *J_q, double *J_v, size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i (+) v_i with J_q_i = R(Exp(v_i))^T, J_v_i = J_r(v_i) (qc_boxplus_j(), eq. 32).
 *
 * The value is required; either Jacobian may be NULL (not computed), both too. Shared
 * intermediate results are computed once per element (SIMD kernels on the AVX2 / AVX-512
 * paths); every output is bitwise that of qc_boxplus_j() on every dispatch path.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} perturbations, radians
 * \param[out] out       \qc{n*4,unit} perturbed rotations
 * \param[out] J_q       \qc{n*3x3,opt} d(q (+) v)/dq
 * \param[out] J_v       \qc{n*3x3,opt} d(q (+) v)/dv
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_boxplus_j())
 */
QC_API qc_status qc_boxplus_j_n(size_t n, const double *q, const double *v, double *out,
                        double *J_q, double *J_v, size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i (-) p_i with J_q_i = J_r^-1(out_i), J_p_i = -J_l^-1(out_i) (qc_boxminus_j(), eq. 33).
 *
 * The value is required; either Jacobian may be NULL (not computed), both too. Shared
 * intermediate results are computed once per element (SIMD kernels on the AVX2 / AVX-512
 * paths); every output is bitwise that of qc_boxminus_j() on every dispatch path.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} end rotations
 * \param[in]  p         \qc{n*4,unit} start rotations
 * \param[out] out       \qc{n*3} rotation vectors, radians
 * \param[out] J_q       \qc{n*3x3,opt} d(q (-) p)/dq
 * \param[out] J_p       \qc{n*3x3,opt} d(q (-) p)/dp
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_boxminus_j())
 */
QC_API qc_status qc_boxminus_j_n(size_t n, const double *q, const double *p, double *out,
                        double *J_q, double *J_p, size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i^-1 with J_q_i = -R(q_i) (qc_inverse_j(), eq. 80).
 *
 * The value is required; the Jacobian may be NULL (not computed). Every output is bitwise
 * that of qc_inverse_j() on every dispatch path (SIMD kernels on the AVX2 / AVX-512 paths).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[out] out       \qc{n*4,unit} inverse rotations
 * \param[out] J_q       \qc{n*3x3,opt} d(q^-1)/dq
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_inverse_j())
 */
QC_API qc_status qc_inverse_j_n(size_t n, const double *q, double *out, double *J_q,
                        size_t *first_bad, size_t *n_bad);

/**
 * \brief q_i = Exp(v_i) with J_v_i = J_r(v_i) (qc_expmap_j(), eq. 13).
 *
 * The value is required; the Jacobian may be NULL (not computed). Every output is bitwise
 * that of qc_expmap_j() on every dispatch path (SIMD kernels on the AVX2 / AVX-512 paths).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  v         \qc{n*3} rotation vectors, radians
 * \param[out] q         \qc{n*4,unit} rotations
 * \param[out] J_v       \qc{n*3x3,opt} dExp(v)/dv
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or q is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_expmap_j())
 */
QC_API qc_status qc_expmap_j_n(size_t n, const double *v, double *q, double *J_v,
                        size_t *first_bad, size_t *n_bad);

/**
 * \brief v_i = Log(q_i) with J_q_i = J_r^-1(v_i) (qc_logmap_j(), shortest branch).
 *
 * The value is required; the Jacobian may be NULL (not computed). Every output is bitwise
 * that of qc_logmap_j() on every dispatch path (SIMD kernels on the AVX2 / AVX-512 paths).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[out] v         \qc{n*3} rotation vectors, radians
 * \param[out] J_q       \qc{n*3x3,opt} dLog(q)/dq
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or v is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_logmap_j())
 */
QC_API qc_status qc_logmap_j_n(size_t n, const double *q, double *v, double *J_q,
                        size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = slerp(q1_i, q2_i, eta_i) with the Jacobians and d_eta_i = q2_i (-) q1_i of
 *        qc_slerp_j() (eq. 35).
 *
 * The value is required; the Jacobians and d_eta may each be NULL (not stored). Shared
 * intermediate results are computed once per element (SIMD kernels on the AVX2 / AVX-512
 * paths); every output is bitwise that of qc_slerp_j() on every dispatch path.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} rotations at eta = 0
 * \param[in]  q2        \qc{n*4,unit} rotations at eta = 1
 * \param[in]  eta       \qc{n*1} interpolation parameters
 * \param[out] out       \qc{n*4,unit} interpolated rotations
 * \param[out] J_q1      \qc{n*3x3,opt} df/dq1
 * \param[out] J_q2      \qc{n*3x3,opt} df/dq2
 * \param[out] d_eta     \qc{n*3,opt} df/deta = q2 (-) q1
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_slerp_j())
 */
QC_API qc_status qc_slerp_j_n(size_t n, const double *q1, const double *q2, const double *eta,
                        double *out, double *J_q1, double *J_q2, double *d_eta,
                        size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i^t_i with J_q_i = t_i J_r(t_i v_i) J_r^-1(v_i) and d_t_i = v_i = Log q_i
 *        (qc_pow_unit_j(), eq. 14).
 *
 * The value is required; J_q and d_t may each be NULL (not stored). Shared intermediate
 * results are computed once per element (SIMD kernels on the AVX2 / AVX-512 paths); every
 * output is bitwise that of qc_pow_unit_j() on every dispatch path.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  t         \qc{n*1} exponents
 * \param[out] out       \qc{n*4,unit} q^t
 * \param[out] J_q       \qc{n*3x3,opt} d(q^t)/dq
 * \param[out] d_t       \qc{n*3,opt} d(q^t)/dt = Log q
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_pow_unit_j())
 */
QC_API qc_status qc_pow_unit_j_n(size_t n, const double *q, const double *t, double *out,
                        double *J_q, double *d_t, size_t *first_bad, size_t *n_bad);

/** @} */

/**
 * \defgroup quatcalc_dispatch Dispatch of the batch kernels
 * \brief Which of the three code paths the batch functions run.
 *
 * The batch functions run one of three code paths: "portable" (baseline x86-64 or any other
 * architecture), "avx2" (AVX2 + FMA CPUs) and "avx512" (AVX-512 F/DQ/VL CPUs). By default the
 * best path the CPU supports is chosen once, at the first batch call (thread-safe). The
 * environment variable `QUATCALC_DISPATCH` = portable | avx2 | avx512 | auto, read at that
 * first call, forces a path; a value that is unknown or names a path the CPU lacks is ignored
 * (the automatic choice is used; qc_batch_dispatch_name() tells what runs).
 * @{
 */

/**
 * \brief Forces a code path for all threads from now on, or returns to the automatic choice.
 *
 * "auto" returns to CPU detection (the environment variable is not re-read). Calls running
 * concurrently finish on the path they started with.
 * \qcfn{state}
 * \param[in] name \qc{string} "portable", "avx2", "avx512" or "auto"
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     name is NULL
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown name, or a path that this CPU or this build does
 *                                   not support: the active path is then unchanged
 */
QC_API qc_status qc_batch_set_dispatch(const char *name);

/**
 * \brief The name of the active path: "portable", "avx2" or "avx512".
 * \qcfn{state}
 * \return a string in static storage; never NULL. Never fails.
 */
QC_API const char *qc_batch_dispatch_name(void);

/**
 * \brief Whether a code path can run on this CPU and build.
 * \param[in]  name \qc{string} "portable", "avx2" or "avx512"
 * \param[out] out  \qc{1,bool} 1 if it can, else 0
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown name
 */
QC_API qc_status qc_batch_dispatch_supported(const char *name, int32_t *out);

/** @} */
/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_euler Euler and Tait-Bryan angles
 * \brief Rotations from and to three angles about coordinate axes, their Jacobians and rates.
 *
 * A sequence constant QC_EULER_INTRINSIC_<ABC> or QC_EULER_EXTRINSIC_<ABC> names three axes
 * A, B, C (X, Y or Z) and the angles angles[0], angles[1], angles[2] (radians) about them, in
 * that order, with E_X(t) = [cos(t/2), sin(t/2) e_X] (eq. 15, active, right-handed):
 * \verbatim
   intrinsic  q = E_A(angles[0]) E_B(angles[1]) E_C(angles[2]): rotate about A, then about
              the rotated B, then about the twice-rotated C (R(q) = R_A R_B R_C);
   extrinsic  q = E_C(angles[2]) E_B(angles[1]) E_A(angles[0]): rotate about the fixed A
              first, then the fixed B, then the fixed C.
   \endverbatim
 * An extrinsic ABC sequence is the intrinsic CBA one with the angles in reverse order.
 * Tait-Bryan sequences have three different axes (XYZ, ...), proper Euler sequences A = C
 * (ZXZ, ...). Codes 0 ... 23 (every other value is ::QC_ERR_INVALID_ARGUMENT).
 *
 * Yaw, pitch and roll (aerospace 3-2-1, ROS RPY): ::QC_EULER_INTRINSIC_ZYX, angles
 * [yaw, pitch, roll], q = E_Z(yaw) E_Y(pitch) E_X(roll); body x forward, z down or up as your
 * frames define (the angles do not depend on it). docs/conventions.md maps SciPy, Eigen, ROS.
 *
 * Ranges returned: angles[0] and angles[2] in (-pi, pi]; angles[1] in [-pi/2, pi/2]
 * (Tait-Bryan) or [0, pi] (proper Euler). Inputs may be any finite angles.
 *
 * Gimbal lock: angles[1] within qc_euler_gimbal_tolerance() (1e-6 rad) of its singular value
 * (+-pi/2, or 0 and pi). There angles[0] and angles[2] are individually ill-conditioned (only
 * their sum or difference is determined well), the angle Jacobian and the Euler rates of an
 * angular velocity give ::QC_ERR_DOMAIN, and the conversions to angles report it in *gimbal.
 * The angles returned always reproduce the rotation: qc_from_euler(seq, angles) = +-q to
 * rounding at every distance from the singularity. Exactly at it (and within 2^-60 rad of it,
 * where the split between the two angles changes the rotation by less than 0.01 u)
 * angles[2] = 0 and angles[0] carries the whole turn: a deterministic convention.
 *
 * Accuracy (tests/euler against 113-bit and MPFR references, u = 2^-53): qc_from_euler() within
 * 1.5 u normwise; qc_to_euler()'s angles within 2 u normwise relative to max(|angles|, 1) when
 * angles[1] is at least 1e-6 rad from the singularity, and the round trip within 2 u at every
 * distance down to 0 (docs/euler.md has the tables).
 * @{
 */

#define QC_EULER_INTRINSIC_XYZ 0  /**< Intrinsic x-y'-z''. */
#define QC_EULER_INTRINSIC_XZY 1  /**< Intrinsic x-z'-y''. */
#define QC_EULER_INTRINSIC_YXZ 2  /**< Intrinsic y-x'-z''. */
#define QC_EULER_INTRINSIC_YZX 3  /**< Intrinsic y-z'-x''. */
#define QC_EULER_INTRINSIC_ZXY 4  /**< Intrinsic z-x'-y''. */
#define QC_EULER_INTRINSIC_ZYX 5  /**< Intrinsic z-y'-x'' (yaw, pitch, roll). */
#define QC_EULER_INTRINSIC_XYX 6  /**< Intrinsic x-y'-x'' (proper Euler). */
#define QC_EULER_INTRINSIC_XZX 7  /**< Intrinsic x-z'-x'' (proper Euler). */
#define QC_EULER_INTRINSIC_YXY 8  /**< Intrinsic y-x'-y'' (proper Euler). */
#define QC_EULER_INTRINSIC_YZY 9  /**< Intrinsic y-z'-y'' (proper Euler). */
#define QC_EULER_INTRINSIC_ZXZ 10 /**< Intrinsic z-x'-z'' (proper Euler). */
#define QC_EULER_INTRINSIC_ZYZ 11 /**< Intrinsic z-y'-z'' (proper Euler). */
#define QC_EULER_EXTRINSIC_XYZ 12 /**< Extrinsic x-y-z (fixed axes). */
#define QC_EULER_EXTRINSIC_XZY 13 /**< Extrinsic x-z-y (fixed axes). */
#define QC_EULER_EXTRINSIC_YXZ 14 /**< Extrinsic y-x-z (fixed axes). */
#define QC_EULER_EXTRINSIC_YZX 15 /**< Extrinsic y-z-x (fixed axes). */
#define QC_EULER_EXTRINSIC_ZXY 16 /**< Extrinsic z-x-y (fixed axes). */
#define QC_EULER_EXTRINSIC_ZYX 17 /**< Extrinsic z-y-x (fixed axes). */
#define QC_EULER_EXTRINSIC_XYX 18 /**< Extrinsic x-y-x (fixed axes, proper Euler). */
#define QC_EULER_EXTRINSIC_XZX 19 /**< Extrinsic x-z-x (fixed axes, proper Euler). */
#define QC_EULER_EXTRINSIC_YXY 20 /**< Extrinsic y-x-y (fixed axes, proper Euler). */
#define QC_EULER_EXTRINSIC_YZY 21 /**< Extrinsic y-z-y (fixed axes, proper Euler). */
#define QC_EULER_EXTRINSIC_ZXZ 22 /**< Extrinsic z-x-z (fixed axes, proper Euler). */
#define QC_EULER_EXTRINSIC_ZYZ 23 /**< Extrinsic z-y-z (fixed axes, proper Euler). */

/**
 * \brief The gimbal-lock tolerance of the Euler functions: 1e-6 rad. Never fails.
 * \return 1e-6
 */
QC_API double qc_euler_gimbal_tolerance(void);

/**
 * \brief q = the rotation of the angles `angles` in sequence `seq`.
 *
 * The three axis quaternions multiplied in double-double, each component rounded once. Any
 * finite angles; the sign of q is that of the product (q0 may be negative).
 * \param[in]  seq    \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  angles \qc{3} the angles, radians, in the order of the sequence
 * \param[out] q      \qc{4,unit} the rotation
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       an angle is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown seq
 */
QC_API qc_status qc_from_euler(int32_t seq, const double angles[3], double q[4]);

/**
 * \brief angles = the angles of the rotation q in sequence seq, in the ranges of the group.
 *
 * By the direct quaternion method of Bernardes and Viollet (2022, the general algorithm SciPy
 * uses) with the steps that decide the first and third angles in double-double. q and -q give
 * the same angles.
 * \param[in]  seq    \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  q      \qc{4,unit} the rotation
 * \param[out] angles \qc{3} its angles, radians
 * \param[out] gimbal \qc{1,opt} 1 at gimbal lock (angles[2] may then be 0 by convention), else 0
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     q or angles is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown seq
 */
QC_API qc_status qc_to_euler(int32_t seq, const double q[4], double angles[3], int32_t *gimbal);

/**
 * \brief R = the rotation matrix (R(q) of eq. 16) of the angles in sequence seq.
 *
 * The three axis matrices multiplied in double-double, each entry rounded once.
 * \param[in]  seq    \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  angles \qc{3} the angles, radians
 * \param[out] R      \qc{3x3,rot} the rotation matrix
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       an angle is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown seq
 */
QC_API qc_status qc_matrix_from_euler(int32_t seq, const double angles[3], double R[9]);

/**
 * \brief angles = the angles of the rotation matrix R in sequence seq.
 *
 * qc_from_matrix()'s quaternion (the rotation nearest to R), then qc_to_euler().
 * \param[in]  seq    \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  R      \qc{3x3,rot} the rotation matrix
 * \param[out] angles \qc{3} its angles, radians
 * \param[out] gimbal \qc{1,opt} 1 at gimbal lock, else 0
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     R or angles is NULL
 * \retval ::QC_ERR_NOT_FINITE       an entry of R is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown seq
 * \retval ::QC_ERR_NOT_ROTATION     R is not a rotation within the tolerance (as qc_from_matrix())
 */
QC_API qc_status qc_matrix_to_euler(int32_t seq, const double R[9], double angles[3],
                                    int32_t *gimbal);

/**
 * \brief J = the Jacobian of qc_from_euler() in eq. 67's convention.
 *
 * q(angles + d) (-) q(angles) = J d + O(|d|^2): column n is the axis of angle n in the body
 * frame, for an intrinsic ABC sequence R_C(angles[2])^T R_B(angles[1])^T e_A,
 * R_C(angles[2])^T e_B, e_C. It is the body-frame matrix M of
 * qc_angular_velocity_from_euler_rates(). Defined everywhere; its rank is 2 at exact gimbal
 * lock.
 * \param[in]  seq    \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  angles \qc{3} the angles, radians
 * \param[out] J      \qc{3x3} the Jacobian
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       an angle is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown seq
 */
QC_API qc_status qc_jacobian_from_euler(int32_t seq, const double angles[3], double J[9]);

/**
 * \brief J = the Jacobian of qc_to_euler(): angles(q (+) d) - angles(q) = J d + O(|d|^2).
 *
 * The plain difference of the angles, away from the +-pi wrap; the inverse of
 * qc_jacobian_from_euler() at angles(q). Its entries grow like 1/distance near gimbal lock.
 * \param[in]  seq \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[out] J   \qc{3x3} the Jacobian
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown seq
 * \retval ::QC_ERR_DOMAIN           q at gimbal lock
 */
QC_API qc_status qc_jacobian_to_euler(int32_t seq, const double q[4], double J[9]);

/**
 * \brief omega = M rates: the angular velocity of Euler angles changing at `rates`.
 *
 * The angular velocity of q(t) = qc_from_euler(seq, angles(t)) when the angles change at
 * rates = d angles / dt (rad per unit of time), in the body frame (::QC_FRAME_BODY, eq. 41's
 * omega) or the world frame (::QC_FRAME_WORLD: R(q) times it). M's columns are the angles'
 * axes in that frame; body frame as qc_jacobian_from_euler(), world frame e_A,
 * R_A(angles[0]) e_B, R_A(angles[0]) R_B(angles[1]) e_C for an intrinsic ABC sequence. For
 * yaw-pitch-roll (::QC_EULER_INTRINSIC_ZYX, p = pitch, r = roll) the body frame's M is the
 * aerospace 3-2-1 matrix [[-sin p, 0, 1], [cos p sin r, cos r, 0], [cos p cos r, -sin r, 0]].
 * \param[in]  seq    \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  frame  \qc{enum:QC_FRAME_*} the frame of omega
 * \param[in]  angles \qc{3} the angles, radians
 * \param[in]  rates  \qc{3} their rates, rad per unit of time
 * \param[out] omega  \qc{3} the angular velocity
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       an input component is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown seq or frame
 * \retval ::QC_ERR_OVERFLOW         a component of the result overflows
 */
QC_API qc_status qc_angular_velocity_from_euler_rates(int32_t seq, int32_t frame,
                                                      const double angles[3],
                                                      const double rates[3], double omega[3]);

/**
 * \brief rates = M^-1 omega, the Euler angle rates that give the angular velocity omega.
 *
 * omega in frame `frame`, M as in qc_angular_velocity_from_euler_rates(), at the angles
 * `angles`. Singular at gimbal lock: |sin angles[1]| (proper) or |cos angles[1]| (Tait-Bryan)
 * <= qc_euler_gimbal_tolerance() gives ::QC_ERR_DOMAIN.
 * \param[in]  seq    \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  frame  \qc{enum:QC_FRAME_*} the frame of omega
 * \param[in]  angles \qc{3} the angles, radians
 * \param[in]  omega  \qc{3} the angular velocity
 * \param[out] rates  \qc{3} the angle rates, rad per unit of time
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       an input component is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown seq or frame
 * \retval ::QC_ERR_DOMAIN           gimbal lock
 * \retval ::QC_ERR_OVERFLOW         a component of the result overflows
 */
QC_API qc_status qc_euler_rates_from_angular_velocity(int32_t seq, int32_t frame,
                                                      const double angles[3],
                                                      const double omega[3], double rates[3]);

/**
 * \brief q_i = qc_from_euler(seq, angles_i) (batch conventions of \ref quatcalc_batch_forms).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  seq       \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  angles    \qc{n*3} angles, radians
 * \param[out] q         \qc{n*4,unit} rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_from_euler())
 */
QC_API qc_status qc_from_euler_n(size_t n, int32_t seq, const double *angles, double *q,
                                 size_t *first_bad, size_t *n_bad);

/**
 * \brief angles_i = qc_to_euler(seq, q_i) without the gimbal flags.
 *
 * Element i is at gimbal lock when its angles[1] is within qc_euler_gimbal_tolerance() of the
 * singular value.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  seq       \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[out] angles    \qc{n*3} their angles, radians
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_to_euler())
 */
QC_API qc_status qc_to_euler_n(size_t n, int32_t seq, const double *q, double *angles,
                               size_t *first_bad, size_t *n_bad);

/**
 * \brief R_i = qc_matrix_from_euler(seq, angles_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  seq       \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  angles    \qc{n*3} angles, radians
 * \param[out] R         \qc{n*3x3,rot} rotation matrices
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_matrix_from_euler())
 */
QC_API qc_status qc_matrix_from_euler_n(size_t n, int32_t seq, const double *angles, double *R,
                                        size_t *first_bad, size_t *n_bad);

/**
 * \brief angles_i = qc_matrix_to_euler(seq, R_i) without the gimbal flags.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  seq       \qc{enum:QC_EULER_*} the axis sequence
 * \param[in]  R         \qc{n*3x3,rot} rotation matrices
 * \param[out] angles    \qc{n*3} their angles, radians
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_matrix_to_euler())
 */
QC_API qc_status qc_matrix_to_euler_n(size_t n, int32_t seq, const double *R, double *angles,
                                      size_t *first_bad, size_t *n_bad);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_rodrigues Rodrigues parameters
 * \brief Modified Rodrigues parameters (MRP) and Gibbs vectors, their Jacobians and rates.
 *
 * For the rotation by theta about the unit axis u, q = [cos(theta/2), sin(theta/2) u]:
 * \verbatim
   modified Rodrigues parameters (MRP)  sigma = qv/(1 + q0) = u tan(theta/4)
   Gibbs vector (classical Rodrigues)   g = qv/q0 = u tan(theta/2)
   \endverbatim
 * The MRP of -q is the "shadow" -sigma/|sigma|^2 of the MRP of q (the same rotation);
 * |sigma| <= 1 exactly when q0 >= 0. A Gibbs vector is the same for q and -q and infinite at
 * theta = pi. Quaternion arguments are rotations (taken as q/|q|, within qc_unit_tolerance()).
 * docs/rodrigues.md has the derivations and the measured accuracy.
 * @{
 */

/** qc_to_mrp()'s set: the MRP of the representative with q0 >= 0, |sigma| <= 1 (the same for
 *  q and -q; at theta = pi, |sigma| = 1 and qc_canonicalize()'s sign rule picks the set). */
#define QC_MRP_SHORTEST 0
/** qc_to_mrp()'s set: the MRP of q with its own sign (the shadow set when q0 < 0, for filters
 *  that switch sets themselves). */
#define QC_MRP_AS_GIVEN 1

/**
 * \brief sigma = the MRP of the rotation q in the set `mode`.
 *
 * qv/(|q| + q0), and for q0 < 0 (::QC_MRP_AS_GIVEN) qv (|q| - q0)/|qv|^2 (the same value
 * without the cancellation of |q| + q0).
 * \param[in]  q     \qc{4,unit} the rotation
 * \param[in]  mode  \qc{enum:QC_MRP_*} the set
 * \param[out] sigma \qc{3} its MRP
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown mode
 * \retval ::QC_ERR_DOMAIN           ::QC_MRP_AS_GIVEN with qv = 0 and q0 < 0: no MRP
 * \retval ::QC_ERR_OVERFLOW         ::QC_MRP_AS_GIVEN, |sigma| beyond DBL_MAX
 */
QC_API qc_status qc_to_mrp(const double q[4], int32_t mode, double sigma[3]);

/**
 * \brief q = [1 - |sigma|^2, 2 sigma] / (1 + |sigma|^2), the unit quaternion of the MRP sigma.
 *
 * Any finite sigma; |sigma| > 1 gives q0 < 0, computed from -shadow(sigma) there, so nothing
 * overflows.
 * \param[in]  sigma \qc{3} the MRP
 * \param[out] q     \qc{4,unit} its rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of sigma is not finite
 */
QC_API qc_status qc_from_mrp(const double sigma[3], double q[4]);

/**
 * \brief out = the shadow MRP -sigma/|sigma|^2 (the same rotation, the other set).
 * \param[in]  sigma \qc{3} the MRP
 * \param[out] out   \qc{3} its shadow
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of sigma is not finite
 * \retval ::QC_ERR_DOMAIN       sigma = 0: the shadow of the identity is at infinity
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_mrp_shadow(const double sigma[3], double out[3]);

/**
 * \brief J = the Jacobian of qc_to_mrp(q, mode): sigma(q (+) d) - sigma(q) = J d + O(|d|^2).
 *
 * J = B(sigma)/4 with B(sigma) = (1 - |sigma|^2) I + 2 [sigma x] + 2 sigma sigma^T.
 * ::QC_MRP_SHORTEST switches sets at theta = pi, where sigma jumps: J is that of the set
 * returned.
 * \param[in]  q    \qc{4,unit} the rotation
 * \param[in]  mode \qc{enum:QC_MRP_*} the set
 * \param[out] J    \qc{3x3} the Jacobian
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT         q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT unknown mode
 * \retval ::QC_ERR_DOMAIN           ::QC_MRP_AS_GIVEN with qv = 0 and q0 < 0: no MRP
 * \retval ::QC_ERR_OVERFLOW         ::QC_MRP_AS_GIVEN, |sigma| beyond DBL_MAX
 */
QC_API qc_status qc_jacobian_to_mrp(const double q[4], int32_t mode, double J[9]);

/**
 * \brief J = the Jacobian of qc_from_mrp() in eq. 67's convention.
 *
 * q(sigma + d) (-) q(sigma) = J d + O(|d|^2): J = 4 B(sigma)^T / (1 + |sigma|^2)^2
 * = 4 B(sigma)^-1, evaluated as 2 ((1 + q0)(q0 I - [qv x]) + qv qv^T) with
 * q = qc_from_mrp(sigma) (bounded for any sigma).
 * \param[in]  sigma \qc{3} the MRP
 * \param[out] J     \qc{3x3} the Jacobian
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of sigma is not finite
 */
QC_API qc_status qc_jacobian_from_mrp(const double sigma[3], double J[9]);

/**
 * \brief sigma_dot = B(sigma) omega / 4: the rate of the MRP of q(t) whose body rate is omega.
 *
 * omega as in eq. 41, rad per unit of time.
 * \param[in]  sigma     \qc{3} the MRP
 * \param[in]  omega     \qc{3} the body angular velocity
 * \param[out] sigma_dot \qc{3} the MRP rate
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_mrp_rate_from_body_rate(const double sigma[3], const double omega[3],
                                            double sigma_dot[3]);

/**
 * \brief omega = 4 B(sigma)^T sigma_dot / (1 + |sigma|^2)^2, the body rate from an MRP rate.
 *
 * qc_jacobian_from_mrp() times sigma_dot: the body rate of q(t) = qc_from_mrp(sigma(t)).
 * \param[in]  sigma     \qc{3} the MRP
 * \param[in]  sigma_dot \qc{3} its rate
 * \param[out] omega     \qc{3} the body angular velocity
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   an input component is not finite
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_body_rate_from_mrp_rate(const double sigma[3], const double sigma_dot[3],
                                            double omega[3]);

/**
 * \brief g = qv/q0, the Gibbs vector of the rotation q (the same for q and -q).
 * \param[in]  q \qc{4,unit} the rotation
 * \param[out] g \qc{3} its Gibbs vector
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_DOMAIN       q0 = 0: a rotation by 180 degrees has no Gibbs vector
 * \retval ::QC_ERR_OVERFLOW     |g| beyond DBL_MAX (within ~1e-308 of 180 degrees)
 */
QC_API qc_status qc_to_gibbs(const double q[4], double g[3]);

/**
 * \brief q = [1, g]/sqrt(1 + |g|^2), the rotation of the Gibbs vector g (q0 > 0; any finite g).
 * \param[in]  g \qc{3} the Gibbs vector
 * \param[out] q \qc{4,unit} its rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of g is not finite
 */
QC_API qc_status qc_from_gibbs(const double g[3], double q[4]);

/**
 * \brief sigma_i = qc_to_mrp(q_i, mode).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  mode      \qc{enum:QC_MRP_*} the set
 * \param[out] sigma     \qc{n*3} their MRP
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_to_mrp())
 */
QC_API qc_status qc_to_mrp_n(size_t n, const double *q, int32_t mode, double *sigma,
                             size_t *first_bad, size_t *n_bad);

/**
 * \brief q_i = qc_from_mrp(sigma_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  sigma     \qc{n*3} MRP
 * \param[out] q         \qc{n*4,unit} their rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_from_mrp())
 */
QC_API qc_status qc_from_mrp_n(size_t n, const double *sigma, double *q, size_t *first_bad,
                               size_t *n_bad);

/**
 * \brief out_i = qc_mrp_shadow(sigma_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  sigma     \qc{n*3} MRP
 * \param[out] out       \qc{n*3} their shadows
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_mrp_shadow())
 */
QC_API qc_status qc_mrp_shadow_n(size_t n, const double *sigma, double *out, size_t *first_bad,
                                 size_t *n_bad);

/**
 * \brief g_i = qc_to_gibbs(q_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[out] g         \qc{n*3} their Gibbs vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_to_gibbs())
 */
QC_API qc_status qc_to_gibbs_n(size_t n, const double *q, double *g, size_t *first_bad,
                               size_t *n_bad);

/**
 * \brief q_i = qc_from_gibbs(g_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  g         \qc{n*3} Gibbs vectors
 * \param[out] q         \qc{n*4,unit} their rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_from_gibbs())
 */
QC_API qc_status qc_from_gibbs_n(size_t n, const double *g, double *q, size_t *first_bad,
                                 size_t *n_bad);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_alignment Rotations from vectors
 * \brief The shortest arc between two directions, and Wahba's problem (weighted Kabsch).
 *
 * docs/alignment.md has the methods and the measured accuracy.
 * @{
 */

/**
 * \brief q = the shortest-arc rotation taking the direction of a to the direction of b.
 *
 * Any non-zero lengths: R(q) a/|a| = b/|b|, by the smallest angle, about a x b; q0 >= 0. The
 * cross and dot products are exact products summed in double-double (within 2 u normwise for
 * nearly parallel vectors, 2.5 u for any pair; no cancellation for nearly opposite ones).
 * Exactly parallel: the identity. Exactly opposite: the half turn about a x e_m / |a x e_m|,
 * e_m the coordinate axis of a's smallest component in magnitude (the first of equal ones), a
 * deterministic perpendicular axis.
 * \param[in]  a \qc{3} the first direction
 * \param[in]  b \qc{3} the second direction
 * \param[out] q \qc{4,unit} the rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of a or b is not finite
 * \retval ::QC_ERR_ZERO_AXIS    a or b is zero
 */
QC_API qc_status qc_rotation_between_vectors(const double a[3], const double b[3], double q[4]);

/**
 * \brief q_i = qc_rotation_between_vectors(a_i, b_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  a         \qc{n*3} first directions
 * \param[in]  b         \qc{n*3} second directions
 * \param[out] q         \qc{n*4,unit} the rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element
 *                               (qc_rotation_between_vectors())
 */
QC_API qc_status qc_rotation_between_vectors_n(size_t n, const double *a, const double *b,
                                               double *q, size_t *first_bad, size_t *n_bad);

/**
 * \brief Wahba's problem: q = the rotation minimising L(q) = 1/2 sum_i w_i |b_i - R(q) a_i|^2.
 *
 * Over n pairs (a_i, b_i) (any lengths) with weights w_i >= 0: R(q) maps the a_i onto the b_i
 * (SciPy's Rotation.align_vectors(a, b) maps its b onto its a: the same problem is
 * Rotation.align_vectors(b, a)). q0 >= 0.
 *
 * Method: B = sum w_i b_i a_i^T in double-double, its SVD by two-sided Jacobi rotations
 * (backward stable; the small singular values that fix the rotation about the dominant
 * direction of a nearly collinear set are accurate to u sigma1 absolute, where QUEST's
 * characteristic polynomial loses up to half the digits), R = U diag(1, 1, det U V^T) V^T,
 * then two Newton steps on the optimality condition (M = R^T B symmetric) evaluated in
 * double-double, which remove the SVD's own rounding (of order u sigma1/gap for nearly
 * degenerate sets).
 *
 * cov is the covariance of d in q_true = q (+) d (eq. 32's tangent, in the frame of the a_i):
 * cov = (tr(M) I - sym(M))^-1, M = R(q)^T B, the inverse Hessian of L (Markley and Crassidis
 * 2014, transformed to the right perturbation); for b_i = R a_i + e_i with e_i ~ N(0, s_i^2 I)
 * and w_i = 1/s_i^2 it is the estimate's covariance to first order.
 *
 * Degenerate sets (*unique = 0): a single pair with w > 0 and non-zero vectors gives
 * qc_rotation_between_vectors(a_i, b_i) (as SciPy does); collinear sets (all a_i on one line,
 * all b_i on one line; detected as sigma2 + d sigma3 <= 2^-45 sigma1) give the minimal
 * solution, the shortest arc between the dominant directions; the rotation about that line
 * is then free, so cov requested gives ::QC_ERR_DOMAIN.
 *
 * Pairs with w_i = 0 or a zero vector take no part. Bad elements (non-finite, negative weight)
 * are reported as in the batch API (*first_bad, *n_bad); the call then fails and writes
 * nothing else.
 * \param[in]  n         \qc{count} number of pairs
 * \param[in]  a         \qc{n*3} the vectors a_i
 * \param[in]  b         \qc{n*3} the vectors b_i
 * \param[in]  w         \qc{n*1,range:0.5:2} the weights, w_i >= 0
 * \param[out] q         \qc{4,unit} the rotation
 * \param[out] loss      \qc{1,opt} L(q), summed directly
 * \param[out] cov       \qc{3x3,opt} the covariance of the estimate, rad^2
 * \param[out] unique    \qc{1,opt} 1 when the minimiser is unique, else 0
 * \param[out] first_bad \qc{1,first_bad,opt} first bad pair
 * \param[out] n_bad     \qc{1,n_bad,opt} number of bad pairs
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a required pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of a pair or a weight is not finite
 * \retval ::QC_ERR_INVALID_ARGUMENT a negative weight
 * \retval ::QC_ERR_TOO_FEW_SAMPLES  no pair with w > 0 and non-zero vectors (n = 0 included)
 * \retval ::QC_ERR_DOMAIN           cov requested for a degenerate set
 * \retval ::QC_ERR_OVERFLOW         loss or cov not representable
 */
QC_API qc_status qc_align_vectors(size_t n, const double *a, const double *b, const double *w,
                                  double q[4], double *loss, double cov[9], int32_t *unique,
                                  size_t *first_bad, size_t *n_bad);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_mean Means of rotations
 * \brief Chordal and geodesic (Karcher) weighted means of n rotations.
 *
 * The rotations q (n x 4) are each taken as q_i/|q_i|, either sign, with weights w (n,
 * w_i >= 0, at least one positive; a common scale of the weights does not matter)
 * (docs/mean.md). Bad elements (non-finite, not unit, negative weight) are reported as in the
 * batch API, *first_bad and *n_bad (optional) receiving the first one's index (or n) and their
 * number; then the call fails and writes nothing else. The result is canonical (q0 >= 0).
 * @{
 */

/**
 * \brief out = the weighted chordal mean, minimising sum_i w_i ||R(out) - R(q_i)||_F^2.
 *
 * The unit eigenvector of the largest eigenvalue of M = sum w_i q_i q_i^T (Markley, Cheng,
 * Crassidis and Oshman 2007); q_i and -q_i count alike (sign invariant).
 * \param[in]  n         \qc{count} number of rotations
 * \param[in]  q         \qc{n*4,unit} the rotations
 * \param[in]  w         \qc{n*1,range:0.5:2} the weights, w_i >= 0
 * \param[out] out       \qc{4,unit} the mean
 * \param[out] first_bad \qc{1,first_bad,opt} first bad element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of bad elements
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a required pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component or a weight is not finite
 * \retval ::QC_ERR_NOT_UNIT         a q_i is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT a negative weight
 * \retval ::QC_ERR_TOO_FEW_SAMPLES  n = 0 or no positive weight
 * \retval ::QC_ERR_DOMAIN           the two largest eigenvalues of M agree within 2^-40
 *                                   relative: no unique mean
 */
QC_API qc_status qc_mean_chordal(size_t n, const double *q, const double *w, double out[4],
                                 size_t *first_bad, size_t *n_bad);

/**
 * \brief out = the weighted geodesic (Karcher) mean, minimising sum_i w_i |q_i (-) m|^2.
 *
 * By Gauss-Newton from the chordal mean: with r_i = q_i (-) m and J_i = J_l^-1(r_i) (the
 * Jacobian of (-) in its second argument, negated), d = (sum w J^T J)^-1 sum w J^T r,
 * m <- m (+) d, until |d| <= tolerance or max_iterations steps have been made, or rounding
 * has stopped the descent (a step that leaves m unchanged, or 64 steps in a row without a
 * smaller |d| than the smallest so far: then QC_ERR_NOT_CONVERGED at once). The minimiser
 * is unique when the rotations lie within a ball of radius pi/2; for wider sets this finds a
 * local one.
 * \param[in]  n              \qc{count} number of rotations
 * \param[in]  q              \qc{n*4,unit} the rotations
 * \param[in]  w              \qc{n*1,range:0.5:2} the weights, w_i >= 0
 * \param[in]  tolerance      \qc{range:0:inf} the step length that stops, radians, > 0
 * \param[in]  max_iterations \qc{range:1:1000000} the most steps made
 * \param[out] out            \qc{4,unit} the mean
 * \param[out] cov            \qc{3x3,opt} the dispersion sum w_i r_i r_i^T / sum w_i at the
 *                            mean, rad^2, in m's body frame (q_i = m (+) r_i)
 * \param[out] first_bad      \qc{1,first_bad,opt} first bad element
 * \param[out] n_bad          \qc{1,n_bad,opt} number of bad elements
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a required pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component, a weight or the tolerance is not finite
 * \retval ::QC_ERR_NOT_UNIT         a q_i is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT a negative weight, tolerance <= 0, max_iterations out of
 *                                   range
 * \retval ::QC_ERR_TOO_FEW_SAMPLES  n = 0 or no positive weight
 * \retval ::QC_ERR_DOMAIN           as qc_mean_chordal(): no unique chordal mean to start from
 * \retval ::QC_ERR_NOT_CONVERGED    |d| > tolerance after max_iterations steps or when rounding
 *                                   stops the descent (out untouched)
 */
QC_API qc_status qc_mean_karcher(size_t n, const double *q, const double *w, double tolerance,
                                 int32_t max_iterations, double out[4], double cov[9],
                                 size_t *first_bad, size_t *n_bad);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_random Random rotations
 * \brief Uniform rotations (Shoemake) and rotations concentrated around a mean, from a
 *        counter-based generator.
 *
 * Uniform means the Haar measure of SO(3): the angle theta in [0, pi] has density
 * (1 - cos theta)/pi ((theta - sin theta)/pi is uniform on [0, 1]) and the axis is uniform on
 * the sphere.
 *
 * The generator is counter-based: element `index` of stream `seed` is a pure function of
 * (seed, index), computed with Philox4x32-10 (Salmon et al. 2011; key = seed, counter =
 * (index, block, 0)), integer arithmetic, IEEE +, -, *, /, sqrt and the library's own sine,
 * cosine and logarithm: the same bits on every platform, thread and dispatch path, and batches
 * may be split and filled in any order or in parallel. docs/random.md defines the bit stream.
 * @{
 */

/**
 * \brief q = Shoemake's uniform rotation of three numbers u in [0, 1].
 *
 * Uniform and independent u give a uniform rotation: r1 = sqrt(1 - u[0]), r2 = sqrt(u[0]),
 * a1 = 2 pi u[1], a2 = 2 pi u[2], q = [r2 cos a2, r1 sin a1, r1 cos a1, r2 sin a2] (Graphics
 * Gems III, 1992). For users with their own generator.
 * \param[in]  u \qc{3,range:0:1} the three numbers
 * \param[out] q \qc{4,unit} the rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a u[k] is not finite
 * \retval ::QC_ERR_DOMAIN       a u[k] outside [0, 1]
 */
QC_API qc_status qc_uniform_rotation(const double u[3], double q[4]);

/**
 * \brief q_i = qc_uniform_rotation(u_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  u         \qc{n*3,range:0:1} the numbers
 * \param[out] q         \qc{n*4,unit} the rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_uniform_rotation())
 */
QC_API qc_status qc_uniform_rotation_n(size_t n, const double *u, double *q, size_t *first_bad,
                                       size_t *n_bad);

/**
 * \brief q = element `index` of the uniform stream `seed`.
 *
 * qc_uniform_rotation(u) with u[0], u[1] from Philox block 0 and u[2] from block 1
 * (docs/random.md), each the top 53 bits of a 64-bit word times 2^-53.
 * \param[in]  seed  \qc{any} the stream
 * \param[in]  index \qc{any} the element
 * \param[out] q     \qc{4,unit} the rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q is NULL
 */
QC_API qc_status qc_random_rotation(uint64_t seed, uint64_t index, double q[4]);

/**
 * \brief q_i = qc_random_rotation(seed, first + i) (index modulo 2^64) for i < n.
 *
 * Element i does not depend on n, so a stream is the same however it is split into calls.
 * n = 0 does nothing.
 * \param[in]  n     \qc{count} number of elements
 * \param[in]  seed  \qc{any} the stream
 * \param[in]  first \qc{any} the index of element 0
 * \param[out] q     \qc{n*4,unit} the rotations
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q is NULL with n > 0
 */
QC_API qc_status qc_random_rotation_n(size_t n, uint64_t seed, uint64_t first, double *q);

/**
 * \brief q = element `index` of the concentrated stream `seed` around the rotation `mean`.
 *
 * q = mean (+) sigma n = mean Exp(sigma n), n ~ N(0, I3) by the Box-Muller transform on
 * Philox blocks 2 and 3 (docs/random.md): the body-frame error q (-) mean is distributed as
 * N(0, sigma^2 I) while sigma |n| < pi, the test distribution of filters.
 * \param[in]  seed  \qc{any} the stream
 * \param[in]  index \qc{any} the element
 * \param[in]  mean  \qc{4,unit} the mean rotation
 * \param[in]  sigma \qc{range:0:inf} the standard deviation, radians (0 gives mean/|mean|)
 * \param[out] q     \qc{4,unit} the rotation
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE       a component of mean or sigma is not finite
 * \retval ::QC_ERR_NOT_UNIT         mean is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT sigma < 0
 */
QC_API qc_status qc_random_rotation_near(uint64_t seed, uint64_t index, const double mean[4],
                                         double sigma, double q[4]);

/**
 * \brief q_i = qc_random_rotation_near(seed, first + i, mean, sigma) for i < n.
 *
 * Element i does not depend on n. n = 0 does nothing.
 * \param[in]  n     \qc{count} number of elements
 * \param[in]  seed  \qc{any} the stream
 * \param[in]  first \qc{any} the index of element 0
 * \param[in]  mean  \qc{4,unit} the mean rotation
 * \param[in]  sigma \qc{range:0:inf} the standard deviation, radians
 * \param[out] q     \qc{n*4,unit} the rotations
 * \retval ::QC_OK                   success
 * \retval ::QC_ERR_NULL_POINTER     a pointer argument is NULL (q with n > 0)
 * \retval ::QC_ERR_NOT_FINITE       a component of mean or sigma is not finite
 * \retval ::QC_ERR_NOT_UNIT         mean is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_INVALID_ARGUMENT sigma < 0
 */
QC_API qc_status qc_random_rotation_near_n(size_t n, uint64_t seed, uint64_t first,
                                           const double mean[4], double sigma, double *q);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_swing_twist Swing-twist decomposition
 * \brief q = swing twist, the twist a rotation about a given axis (docs/swing_twist.md).
 * @{
 */

/**
 * \brief q = swing twist: twist is the rotation about `axis` nearest to q.
 *
 * twist = [q0, (qv . u) u] / |[q0, (qv . u) u]|, u = axis/|axis| (any non-zero length), with
 * twist0 >= 0 (canonical), and swing = q twist^-1 is a rotation about an axis perpendicular
 * to u (R(swing) u = R(q) u: the twist turns about u first, in the body frame, then the swing
 * tilts u). q = swing twist to rounding (a few u). Singular case: q0 = 0 and qv . u = 0
 * exactly (q a half turn about an axis perpendicular to u): every twist about u fits and the
 * convention is twist = [1, 0, 0, 0], swing = q; near it the twist angle is ill-conditioned,
 * as the decomposition itself.
 * \param[in]  q     \qc{4,unit} the rotation
 * \param[in]  axis  \qc{3} the twist axis
 * \param[out] swing \qc{4,unit} the swing
 * \param[out] twist \qc{4,unit} the twist
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or axis is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_ZERO_AXIS    axis is zero
 */
QC_API qc_status qc_swing_twist(const double q[4], const double axis[3], double swing[4],
                                double twist[4]);

/**
 * \brief (swing_i, twist_i) = qc_swing_twist(q_i, axis_i).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  axis      \qc{n*3} twist axes
 * \param[out] swing     \qc{n*4,unit} the swings
 * \param[out] twist     \qc{n*4,unit} the twists
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_swing_twist())
 */
QC_API qc_status qc_swing_twist_n(size_t n, const double *q, const double *axis, double *swing,
                                  double *twist, size_t *first_bad, size_t *n_bad);

/** @} */

/* ========================================================================================== */
/**
 * \defgroup quatcalc_fast Fast tier
 * \brief `qc_fast_<op>`: the hot operations in plain double arithmetic, a few u instead of
 *        about 1 u, for point clouds, particle filters and animation.
 *
 * Every `qc_fast_<op>` has the conventions, argument checks, statuses, aliasing rules and
 * batch contract of `qc_<op>` (a bad argument gets the same status and leaves the outputs
 * untouched; the batch forms report failing elements as \ref quatcalc_batch_forms do; an
 * accepted rotation that is not unit to rounding is used as q/|q|). What differs is the
 * arithmetic: plain IEEE double operations in a fixed order instead of compensated
 * (double-double) sums, so each result carries a few roundings instead of one. The measured
 * error (113-bit reference, every angle regime of \ref rotation "Rotations") is tabulated in
 * \ref fast "The fast tier"; the bound each function's test asserts, in units u = 2^-53,
 * normwise (rotations: |r - ref| / |v|; matrices: Frobenius norm), with the worst measured:
 * \verbatim
   function                                        bound   measured
   compose (and _n, _1n, _n1)                      2.5 u   2.3 u
   between                                         3.5 u   3.0 u
   to_matrix                                       3 u     2.5 u
   rotate, rotate_inverse (and _n, _1n)            4 u     3.9 u
   normalize                                       3.5 u   2.9 u
   \endverbatim
 * Unit-norm defect of the outputs: | |out| - 1 | <= 3.5 u for between and normalize, 4.5 u for
 * compose of two rotations (their own defects included); matrices have entries of R^T R - I
 * up to 7.5 u. (The accurate functions: about 1 u.)
 *
 * What the fast tier does not promise: the relative accuracy of small results under
 * cancellation. The vector part of the compose of q and nearly q^-1 (relative poses of nearby
 * frames, small-angle differences) gets an absolute error of about 1 u, which relative to a
 * vector part of size theta/2 is about 2 u / theta: 1.8e6 u (2e-10 relative) measured at
 * theta = 1e-6, 2e12 u (2e-4) at theta = 1e-12, where the accurate qc_compose() stays within
 * 2 u. Long products accumulate the per-product error, and their drift from unit norm,
 * linearly. Use the accurate functions there.
 *
 * Results are bitwise the same on every dispatch path (portable, AVX2, AVX-512) and between
 * a batch form and its single-element function: the operations are IEEE additions,
 * multiplications, divisions and square roots, never contracted into FMAs. They are not the
 * same bits as the accurate tier's. qc_fast_rotate() and the other rotations go through the
 * matrix of eq. 16 (built once per call by the broadcast forms), whose scale 2/|q|^2 is
 * corrected for q's rounding off the unit sphere. Components beyond about 1e307 may overflow
 * an intermediate sum where the accurate tier scales: ::QC_ERR_OVERFLOW, nothing written.
 * @{
 */

/**
 * \brief The Hamilton product out = q p (eq. 3) in plain arithmetic (qc_compose()'s contract).
 * \param[in]  q   \qc{4} left factor
 * \param[in]  p   \qc{4} right factor
 * \param[out] out \qc{4} the product
 * \retval ::QC_OK                success
 * \retval ::QC_ERR_NULL_POINTER  a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE    a component of q or p is not finite
 * \retval ::QC_ERR_OVERFLOW      a component of the product overflows
 */
QC_API qc_status qc_fast_compose(const double q[4], const double p[4], double out[4]);

/**
 * \brief The rotation from q1 to q2 in q1's body frame, out = q1^-1 q2 (qc_between()'s
 *        contract, eq. 57), in plain arithmetic.
 * \param[in]  q1  \qc{4,unit} the start rotation
 * \param[in]  q2  \qc{4,unit} the end rotation
 * \param[out] out \qc{4,unit} q1^-1 q2
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q1 or q2 is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_fast_between(const double q1[4], const double q2[4], double out[4]);

/**
 * \brief The vector v rotated by q, out = R(q) v (qc_rotate()'s contract), through the matrix
 *        of qc_fast_to_matrix().
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] out \qc{3} the rotated vector
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_fast_rotate(const double q[4], const double v[3], double out[3]);

/**
 * \brief The vector v rotated by the inverse of q, out = R(q)^T v (qc_rotate_inverse()'s
 *        contract), through the matrix of qc_fast_to_matrix().
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] out \qc{3} the rotated vector
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     a component of the result overflows
 */
QC_API qc_status qc_fast_rotate_inverse(const double q[4], const double v[3], double out[3]);

/**
 * \brief The rotation matrix R(q) of eq. 16, row-major (qc_to_matrix()'s contract), in plain
 *        arithmetic.
 *
 * The scale 2/|q|^2 of eq. 16 is taken as 2 - 2 (|q|^2 - 1), exact to O(u^2) for the q (or
 * q/|q|) a rotation is computed from: R is the matrix of q/|q|, not of q taken as unit.
 * \param[in]  q \qc{4,unit} the rotation
 * \param[out] R \qc{3x3,rot} its matrix
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_fast_to_matrix(const double q[4], double R[9]);

/**
 * \brief The unit quaternion out = q / |q| (qc_normalize()'s contract) as q times 1/|q|.
 *
 * For a q whose largest component is outside (2^-450, 2^450) the result is qc_normalize()'s
 * (its squares would overflow or underflow).
 * \param[in]  q   \qc{4} a non-zero quaternion
 * \param[out] out \qc{4,unit} q scaled to unit norm
 * \retval ::QC_OK                  success
 * \retval ::QC_ERR_NULL_POINTER    a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE      a component of q is not finite
 * \retval ::QC_ERR_ZERO_QUATERNION q = 0
 */
QC_API qc_status qc_fast_normalize(const double q[4], double out[4]);

/**
 * \brief out_i = q_i p_i (qc_fast_compose()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4} left factors
 * \param[in]  p         \qc{n*4} right factors
 * \param[out] out       \qc{n*4} products
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_compose())
 */
QC_API qc_status qc_fast_compose_n(size_t n, const double *q, const double *p, double *out,
                                   size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q p_i (qc_fast_compose()) for one q.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{4} the left factor of every product
 * \param[in]  p         \qc{n*4} right factors
 * \param[out] out       \qc{n*4} products
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_compose())
 */
QC_API qc_status qc_fast_compose_1n(size_t n, const double q[4], const double *p, double *out,
                                    size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i p (qc_fast_compose()) for one p.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4} left factors
 * \param[in]  p         \qc{4} the right factor of every product
 * \param[out] out       \qc{n*4} products
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_compose())
 */
QC_API qc_status qc_fast_compose_n1(size_t n, const double *q, const double p[4], double *out,
                                    size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q1_i^-1 q2_i (qc_fast_between()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} start rotations
 * \param[in]  q2        \qc{n*4,unit} end rotations
 * \param[out] out       \qc{n*4,unit} relative rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_between())
 */
QC_API qc_status qc_fast_between_n(size_t n, const double *q1, const double *q2, double *out,
                                   size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q_i) v_i (qc_fast_rotate()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_rotate())
 */
QC_API qc_status qc_fast_rotate_n(size_t n, const double *q, const double *v, double *out,
                                  size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q) v_i (qc_fast_rotate()): one rotation, many vectors.
 *
 * R(q) is built once (qc_fast_to_matrix()) and applied to every v_i: the point-cloud case.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{4,unit} the rotation
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_rotate())
 */
QC_API qc_status qc_fast_rotate_1n(size_t n, const double q[4], const double *v, double *out,
                                   size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q_i)^T v_i (qc_fast_rotate_inverse()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_rotate_inverse())
 */
QC_API qc_status qc_fast_rotate_inverse_n(size_t n, const double *q, const double *v,
                                          double *out, size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = R(q)^T v_i (qc_fast_rotate_inverse()): one rotation, many vectors.
 *
 * R(q) is built once (qc_fast_to_matrix()) and its transpose applied to every v_i.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{4,unit} the rotation
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_rotate_inverse())
 */
QC_API qc_status qc_fast_rotate_inverse_1n(size_t n, const double q[4], const double *v,
                                           double *out, size_t *first_bad, size_t *n_bad);

/**
 * \brief R_i = R(q_i) (qc_fast_to_matrix()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[out] R         \qc{n*3x3,rot} their matrices
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_to_matrix())
 */
QC_API qc_status qc_fast_to_matrix_n(size_t n, const double *q, double *R, size_t *first_bad,
                                     size_t *n_bad);

/**
 * \brief out_i = q_i / |q_i| (qc_fast_normalize()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4} quaternions
 * \param[out] out       \qc{n*4,unit} unit quaternions
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_normalize())
 */
QC_API qc_status qc_fast_normalize_n(size_t n, const double *q, double *out, size_t *first_bad,
                                     size_t *n_bad);

/**
 * \defgroup quatcalc_fast_jacobians Fast tier: values with Jacobians
 * \brief `qc_fast_<op>_j`: the value of `qc_fast_<op>` and the Jacobians of the accurate
 *        `qc_<op>_j` (convention of eq. 67), in plain double arithmetic.
 *
 * The Jacobians are the accurate tier's (\ref quatcalc_op_jacobians): compose J_q1 = R(q2)^T
 * (eq. 74), J_q2 = I (eq. 75); rotate J_q = -R(q) [v x], J_v = R(q), with R(q) the matrix of
 * qc_fast_to_matrix() (J_v is its bits); boxplus J_q = R(Exp v)^T, J_v = J_r(v); boxminus
 * J_q = J_r^-1(d), J_p = -J_l^-1(d) (eq. 32-33), J_r and J_r^-1 from the sin and cos (Exp) or
 * the arctangent (Log) the value computes. The value is required, either Jacobian may be NULL
 * (not written). Inputs are rotations (::QC_ERR_NOT_UNIT otherwise), used as q/|q| unless unit
 * to rounding, as in qc_compose_j(). The bound each test asserts (113-bit reference, every
 * angle regime, for boxplus also |v| from 4 to 2^24; normwise relative, matrices in the
 * Frobenius norm, the rotated vector relative to |v|, d relative to max(|d|, 1 rad)), and the
 * worst measured:
 * \verbatim
   function             value           J_q1 / J_q           J_q2 / J_v / J_p
   compose_j (and _n)   2.5 u (2.4 u)   R^T: 3 u (2.7 u)     I: exact
   rotate_j (and _n)    4 u (3.8 u)     4 u (3.6 u)          R: 3 u (2.6 u)
   boxplus_j (and _n)   4 u (3.9 u)     4 u (3.5 u)          J_r: 4 u (3.7 u)
   boxminus_j (and _n)  4 u (3.9 u)     4 u (3.9 u)          4 u (3.9 u)
   \endverbatim
 * The Jacobians of boxminus are evaluated at the rounded d, whose error (above) they carry.
 * Results are bitwise the same on every dispatch path and between a batch form and its
 * single-element function.
 * @{
 */

/**
 * \brief out = q1 q2 (qc_fast_compose() of the rotations) with J_q1 = R(q2)^T, J_q2 = I
 *        (qc_compose_j()'s contract, eq. 74-75), in plain arithmetic.
 * \param[in]  q1   \qc{4,unit} left factor
 * \param[in]  q2   \qc{4,unit} right factor
 * \param[out] out  \qc{4,unit} q1 q2
 * \param[out] J_q1 \qc{3x3,opt} R(q2)^T
 * \param[out] J_q2 \qc{3x3,opt} I
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q1, q2 or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q1 or q2 is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_fast_compose_j(const double q1[4], const double q2[4], double out[4],
                                   double J_q1[9], double J_q2[9]);

/**
 * \brief out = R(q) v (qc_fast_rotate()) with J_q = -R(q) [v x], J_v = R(q)
 *        (qc_rotate_j()'s contract), in plain arithmetic.
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the vector
 * \param[out] out \qc{3} R(q) v
 * \param[out] J_q \qc{3x3,opt} -R(q) [v x]
 * \param[out] J_v \qc{3x3,opt} R(q)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q, v or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     an entry of the result or of J_q overflows (huge v)
 */
QC_API qc_status qc_fast_rotate_j(const double q[4], const double v[3], double out[3],
                                  double J_q[9], double J_v[9]);

/**
 * \brief out_i = q1_i q2_i with J_q1_i = R(q2_i)^T, J_q2_i = I (qc_fast_compose_j()).
 *
 * Either Jacobian may be NULL (not computed), both too.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} left factors
 * \param[in]  q2        \qc{n*4,unit} right factors
 * \param[out] out       \qc{n*4,unit} products
 * \param[out] J_q1      \qc{n*3x3,opt} d(q1 q2)/dq1
 * \param[out] J_q2      \qc{n*3x3,opt} d(q1 q2)/dq2
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_compose_j())
 */
QC_API qc_status qc_fast_compose_j_n(size_t n, const double *q1, const double *q2, double *out,
                                     double *J_q1, double *J_q2, size_t *first_bad,
                                     size_t *n_bad);

/**
 * \brief out_i = R(q_i) v_i with J_q_i = -R(q_i) [v_i x], J_v_i = R(q_i) (qc_fast_rotate_j()).
 *
 * Either Jacobian may be NULL (not computed), both too.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} vectors
 * \param[out] out       \qc{n*3} rotated vectors
 * \param[out] J_q       \qc{n*3x3,opt} d(R(q) v)/dq
 * \param[out] J_v       \qc{n*3x3,opt} d(R(q) v)/dv
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_rotate_j())
 */
QC_API qc_status qc_fast_rotate_j_n(size_t n, const double *q, const double *v, double *out,
                                    double *J_q, double *J_v, size_t *first_bad, size_t *n_bad);

/**
 * \brief out = q (+) v (qc_fast_boxplus()) with J_q = R(Exp v)^T, J_v = J_r(v)
 *        (qc_boxplus_j()'s contract, eq. 32), in plain arithmetic.
 *
 * J_r(v) = I - a [v x] + b [v x]^2 with a = (1 - cos t)/t^2, b = (t - sin t)/t^3, t = |v|
 * (convention of eq. 67), from the polynomial sin and cos of t/2 that the value uses. Beyond
 * the range of the fast formulas (a component of v of magnitude 2^24 or more) the value is
 * qc_fast_boxplus()'s there and the Jacobians are qc_boxplus_j()'s.
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the perturbation in q's body frame, radians
 * \param[out] out \qc{4,unit} q Exp(v), bitwise qc_fast_boxplus()
 * \param[out] J_q \qc{3x3,opt} R(Exp v)^T
 * \param[out] J_v \qc{3x3,opt} J_r(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q, v or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 * \retval ::QC_ERR_OVERFLOW     |v| itself overflows (> DBL_MAX)
 */
QC_API qc_status qc_fast_boxplus_j(const double q[4], const double v[3], double out[4],
                                   double J_q[9], double J_v[9]);

/**
 * \brief out = d = q (-) p (qc_fast_boxminus()) with J_q = J_r^-1(d), J_p = -J_l^-1(d) =
 *        -J_r^-1(d)^T (qc_boxminus_j()'s contract, eq. 33), in plain arithmetic.
 *
 * J_r^-1(d) = I + 1/2 [d x] + c [d x]^2, c = 1/t^2 - (1 + cos t)/(2 t sin t), t = |d| <= pi,
 * with c from its series and the diagonal 1 - c t^2 = (t/2) cot(t/2) from the Log's own
 * quotient near pi. As qc_fast_boxminus(), a small d of p close to q keeps only an absolute
 * accuracy of about 1 u; its Jacobians, near I there, keep theirs.
 * \param[in]  q   \qc{4,unit} the end rotation
 * \param[in]  p   \qc{4,unit} the start rotation
 * \param[out] out \qc{3} d = q (-) p, radians, bitwise qc_fast_boxminus()
 * \param[out] J_q \qc{3x3,opt} J_r^-1(d)
 * \param[out] J_p \qc{3x3,opt} -J_l^-1(d)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER q, p or out is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or p is not finite
 * \retval ::QC_ERR_NOT_UNIT     q or p is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_fast_boxminus_j(const double q[4], const double p[4], double out[3],
                                    double J_q[9], double J_p[9]);

/**
 * \brief out_i = q_i (+) v_i with J_q_i = R(Exp v_i)^T, J_v_i = J_r(v_i)
 *        (qc_fast_boxplus_j()).
 *
 * Either Jacobian may be NULL (not computed), both too.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} perturbations, radians
 * \param[out] out       \qc{n*4,unit} perturbed rotations
 * \param[out] J_q       \qc{n*3x3,opt} d(q (+) v)/dq
 * \param[out] J_v       \qc{n*3x3,opt} d(q (+) v)/dv
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_boxplus_j())
 */
QC_API qc_status qc_fast_boxplus_j_n(size_t n, const double *q, const double *v, double *out,
                                     double *J_q, double *J_v, size_t *first_bad,
                                     size_t *n_bad);

/**
 * \brief out_i = q_i (-) p_i with J_q_i = J_r^-1(out_i), J_p_i = -J_l^-1(out_i)
 *        (qc_fast_boxminus_j()).
 *
 * Either Jacobian may be NULL (not computed), both too.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} end rotations
 * \param[in]  p         \qc{n*4,unit} start rotations
 * \param[out] out       \qc{n*3} rotation vectors, radians
 * \param[out] J_q       \qc{n*3x3,opt} d(q (-) p)/dq
 * \param[out] J_p       \qc{n*3x3,opt} d(q (-) p)/dp
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an input array or out is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_boxminus_j())
 */
QC_API qc_status qc_fast_boxminus_j_n(size_t n, const double *q, const double *p, double *out,
                                      double *J_q, double *J_p, size_t *first_bad,
                                      size_t *n_bad);

/** @} */

/**
 * \defgroup quatcalc_fast_circle Fast Exp, Log, circle operators and SLERP
 * \brief qc_fast_expmap(), qc_fast_logmap(), qc_fast_boxplus(), qc_fast_boxminus(),
 *        qc_fast_slerp() and their batch forms, with polynomial sin, cos and atan2.
 *
 * The contracts of qc_expmap(), qc_logmap(), qc_boxplus(), qc_boxminus() and qc_slerp()
 * (conventions, shortest branch and its sign rule at exactly pi, statuses, untouched outputs
 * on failure, batch contract). sin, cos, sin(x)/x and atan2 are polynomials in plain double
 * arithmetic (Cody-Waite reduction by pi/2, a table reduction of the arctangent), the same
 * operations on every dispatch path: results are bitwise the same on the portable, AVX2 and
 * AVX-512 paths and between a batch form and its single-element function. Beyond the range of
 * those formulas (a component of v of magnitude 2^24 or more in Exp and (+), |eta| of 2^20 or
 * more in SLERP) the result is the accurate function's.
 *
 * Error bounds asserted by the tests (113-bit reference, every angle regime of \ref rotation
 * "Rotations", normwise relative, units u = 2^-53), with the worst measured:
 * \verbatim
   function                        bound   measured
   expmap                          3 u     2.2 u (2.1 u for |v| up to 2^24)
   logmap                          3 u     2.6 u
   boxplus                         4 u     3.6 u
   boxminus                        4 u     3.5 u (relative to max(|out|, 1 rad))
   slerp                           3 u     2.4 u (eta in [-0.25, 1.25])
   \endverbatim
 * Unit-norm defect | |out| - 1 | of the quaternion results (bound, measured): expmap 2.5 u,
 * 2.0 u; boxplus 4 u, 3.5 u (q's own rounding included); slerp 2.5 u, 1.6 u.
 * Not promised, as for the rest of the fast tier: the relative accuracy of a small q (-) p
 * with p close to q (p^-1 q carries an absolute error of about 1 u, so a difference of size
 * theta keeps only about 2 u / theta relative, as compose above); the accurate qc_boxminus()
 * keeps 2.3 u there.
 * @{
 */

/**
 * \brief q = Exp(v) (qc_expmap()'s contract, eq. 13, 15) with polynomial sin and cos.
 * \param[in]  v \qc{3} rotation vector, radians
 * \param[out] q \qc{4,unit} the rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of v is not finite
 */
QC_API qc_status qc_fast_expmap(const double v[3], double q[4]);

/**
 * \brief v = Log(q) (qc_logmap()'s contract, shortest branch) with a polynomial atan2.
 * \param[in]  q \qc{4,unit} the rotation
 * \param[out] v \qc{3} its rotation vector, radians, |v| in [0, pi]
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_fast_logmap(const double q[4], double v[3]);

/**
 * \brief out = q (+) v = q Exp(v) (qc_boxplus()'s contract, eq. 32) in plain arithmetic.
 * \param[in]  q   \qc{4,unit} the rotation
 * \param[in]  v   \qc{3} the perturbation in q's body frame, radians
 * \param[out] out \qc{4,unit} q Exp(v)
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or v is not finite
 * \retval ::QC_ERR_NOT_UNIT     q is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_fast_boxplus(const double q[4], const double v[3], double out[4]);

/**
 * \brief out = q (-) p = Log(p^-1 q) (qc_boxminus()'s contract, eq. 33, shortest branch) in
 *        plain arithmetic.
 * \param[in]  q   \qc{4,unit} the end rotation
 * \param[in]  p   \qc{4,unit} the start rotation
 * \param[out] out \qc{3} q (-) p, radians, |out| in [0, pi]
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   a component of q or p is not finite
 * \retval ::QC_ERR_NOT_UNIT     q or p is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_fast_boxminus(const double q[4], const double p[4], double out[3]);

/**
 * \brief SLERP on the shortest geodesic (qc_slerp()'s contract, eq. 35-37) in plain arithmetic.
 *
 * Computed as a q1 + b q2 (the sign of q2 nearer q1) with the angle Omega between them from
 * 2 atan2(|q1 - q2|, |q1 + q2|) and a, b from sin(x)/x, the same curve as q1 (+) eta (q2 (-) q1).
 * Any finite eta (extrapolated outside [0, 1]); eta = 0 returns q1 and eta = 1 the geodesic's
 * end (q2 or -q2), bit for bit; at exactly 180 degrees apart (q1 . q2 = 0) the geodesic of
 * qc_boxminus()'s sign rule.
 * \param[in]  q1  \qc{4,unit} the rotation at eta = 0
 * \param[in]  q2  \qc{4,unit} the rotation at eta = 1
 * \param[in]  eta the interpolation parameter, any finite value
 * \param[out] out \qc{4,unit} the interpolated rotation
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE   q1, q2 or eta is not finite
 * \retval ::QC_ERR_NOT_UNIT     q1 or q2 is not within qc_unit_tolerance() of unit norm
 */
QC_API qc_status qc_fast_slerp(const double q1[4], const double q2[4], double eta, double out[4]);

/**
 * \brief q_i = Exp(v_i) (qc_fast_expmap()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  v         \qc{n*3} rotation vectors, radians
 * \param[out] q         \qc{n*4,unit} rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_expmap())
 */
QC_API qc_status qc_fast_expmap_n(size_t n, const double *v, double *q, size_t *first_bad,
                                  size_t *n_bad);

/**
 * \brief v_i = Log(q_i) (qc_fast_logmap()), shortest branch.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[out] v         \qc{n*3} rotation vectors, radians
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_logmap())
 */
QC_API qc_status qc_fast_logmap_n(size_t n, const double *q, double *v, size_t *first_bad,
                                  size_t *n_bad);

/**
 * \brief out_i = q_i (+) v_i (qc_fast_boxplus()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} rotations
 * \param[in]  v         \qc{n*3} perturbations, radians
 * \param[out] out       \qc{n*4,unit} perturbed rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_boxplus())
 */
QC_API qc_status qc_fast_boxplus_n(size_t n, const double *q, const double *v, double *out,
                                   size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = q_i (-) p_i (qc_fast_boxminus()), shortest branch.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q         \qc{n*4,unit} end rotations
 * \param[in]  p         \qc{n*4,unit} start rotations
 * \param[out] out       \qc{n*3} differences, radians
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_boxminus())
 */
QC_API qc_status qc_fast_boxminus_n(size_t n, const double *q, const double *p, double *out,
                                    size_t *first_bad, size_t *n_bad);

/**
 * \brief out_i = slerp(q1_i, q2_i, eta_i) (qc_fast_slerp()), shortest path, any finite eta_i.
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} rotations at eta = 0
 * \param[in]  q2        \qc{n*4,unit} rotations at eta = 1
 * \param[in]  eta       \qc{n*1} interpolation parameters
 * \param[out] out       \qc{n*4,unit} interpolated rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_slerp())
 */
QC_API qc_status qc_fast_slerp_n(size_t n, const double *q1, const double *q2, const double *eta,
                                 double *out, size_t *first_bad, size_t *n_bad);

/**
 * \brief As qc_fast_slerp_n() with the same eta for every element.
 *
 * A non-finite eta fails every element (::QC_ERR_NOT_FINITE, *n_bad = n).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  q1        \qc{n*4,unit} rotations at eta = 0
 * \param[in]  q2        \qc{n*4,unit} rotations at eta = 1
 * \param[in]  eta       the interpolation parameter of every element
 * \param[out] out       \qc{n*4,unit} interpolated rotations
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_slerp())
 */
QC_API qc_status qc_fast_slerp_n_scalar(size_t n, const double *q1, const double *q2, double eta,
                                        double *out, size_t *first_bad, size_t *n_bad);

/** @} */

/**
 * \defgroup quatcalc_fast_rotation Rotations from matrices (fast tier)
 * \brief qc_fast_from_matrix() and its batch form: qc_from_matrix()'s method in plain double.
 * @{
 */

/**
 * \brief The quaternion q with R(q) = R in plain arithmetic (qc_from_matrix()'s contract).
 *
 * qc_from_matrix()'s method in plain double operations: Shepperd's estimate corrected to first
 * order for the defect E = R^T R - I, and two power-iteration steps where max |E| > 2^-30.
 * Within 4 u (measured 2.9 u) of the quaternion of the rotation nearest to R, for every
 * rotation and every accepted defect; | |q| - 1 | within 3.5 u (measured 2.8 u). The check is qc_from_matrix()'s
 * (every entry of R^T R - I within qc_rotation_matrix_tolerance(), det R > 0) with R^T R - I
 * computed plainly first, so a matrix within rounding (about 2e-16) of the tolerance may be
 * accepted here and rejected by qc_from_matrix().
 * \param[in]  R \qc{3x3,rot} the rotation matrix
 * \param[out] q \qc{4,unit} its quaternion, canonical: q0 >= 0 (qc_canonicalize()'s rule)
 * \retval ::QC_OK                success
 * \retval ::QC_ERR_NULL_POINTER  a pointer argument is NULL
 * \retval ::QC_ERR_NOT_FINITE    an entry of R is not finite
 * \retval ::QC_ERR_NOT_ROTATION  R is not orthonormal within the tolerance, or a reflection
 */
QC_API qc_status qc_fast_from_matrix(const double R[9], double q[4]);

/**
 * \brief q_i with R(q_i) = R_i (qc_fast_from_matrix()).
 * \param[in]  n         \qc{count} number of elements
 * \param[in]  R         \qc{n*3x3,rot} rotation matrices
 * \param[out] q         \qc{n*4,unit} their quaternions
 * \param[out] first_bad \qc{1,first_bad,opt} first failing element
 * \param[out] n_bad     \qc{1,n_bad,opt} number of failing elements
 * \retval ::QC_OK               every element succeeded
 * \retval ::QC_ERR_NULL_POINTER an array is NULL with n > 0
 * \retval other                 the status of the first failing element (qc_fast_from_matrix())
 */
QC_API qc_status qc_fast_from_matrix_n(size_t n, const double *R, double *q, size_t *first_bad,
                                       size_t *n_bad);

/** @} */

/** @} */


#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* QUATCALC_H */

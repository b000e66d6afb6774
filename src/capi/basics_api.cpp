// SPDX-License-Identifier: MIT
// extern "C" entry points of the version, the status codes and the tolerances.
#include "../lanes/tolerances.hpp"
#include "entry.hpp"

using namespace quatcalc::capi;

extern "C" {

QC_API uint32_t qc_version_number(void) { return QC_VERSION_NUMBER; }
QC_API const char* qc_version_string(void) { return QC_VERSION_STRING; }

QC_API const char* qc_status_string(qc_status code) {
    switch (code) {
        case QC_OK: return "QC_OK: success";
        case QC_ERR_NULL_POINTER: return "QC_ERR_NULL_POINTER: a required pointer is NULL";
        case QC_ERR_NOT_FINITE: return "QC_ERR_NOT_FINITE: an input is NaN or infinite";
        case QC_ERR_ZERO_QUATERNION: return "QC_ERR_ZERO_QUATERNION: the zero quaternion";
        case QC_ERR_NOT_UNIT: return "QC_ERR_NOT_UNIT: quaternion is not unit";
        case QC_ERR_ZERO_AXIS: return "QC_ERR_ZERO_AXIS: axis of zero length";
        case QC_ERR_NOT_ROTATION: return "QC_ERR_NOT_ROTATION: matrix is not a rotation";
        case QC_ERR_OVERFLOW: return "QC_ERR_OVERFLOW: result not representable";
        case QC_ERR_INVALID_ARGUMENT: return "QC_ERR_INVALID_ARGUMENT: argument outside its set";
        case QC_ERR_DOMAIN: return "QC_ERR_DOMAIN: input outside the function's domain";
        case QC_ERR_TOO_FEW_SAMPLES: return "QC_ERR_TOO_FEW_SAMPLES: empty or too short series";
        case QC_ERR_UNSORTED: return "QC_ERR_UNSORTED: times not strictly increasing";
        case QC_ERR_OUT_OF_RANGE: return "QC_ERR_OUT_OF_RANGE: time outside the series";
        case QC_ERR_NOMEM: return "QC_ERR_NOMEM: out of memory";
        case QC_ERR_NOT_CONVERGED: return "QC_ERR_NOT_CONVERGED: tolerance not reached";
        case QC_ERR_INTERNAL: return "QC_ERR_INTERNAL: internal error";
        case QC_ERR_CALLBACK: return "QC_ERR_CALLBACK: a user callback reported failure";
        default: return "unknown status code";
    }
}

QC_API const char* qc_last_error_message(void) { return last_message(); }

QC_API double qc_unit_tolerance(void) { return quatcalc::lanes::kUnitTolerance; }
QC_API double qc_rotation_matrix_tolerance(void) {
    return quatcalc::lanes::kRotationMatrixTolerance;
}

}  // extern "C"

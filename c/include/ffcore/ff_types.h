/**
 * @file ff_types.h
 * @brief ffcore scalar type, status codes, their messages and names.
 *
 * Every public ffcore function returns an ::FfStatus. Results are written
 * through pointer arguments; on any status other than ::FF_OK each output is
 * left in the state documented on the function (zeroed unless said otherwise).
 */
#ifndef FFCORE_FF_TYPES_H
#define FFCORE_FF_TYPES_H

#include "ffcore/ff_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Real scalar of the whole library: double unless built with FF_REAL=float. */
#if FF_REAL_IS_FLOAT
typedef float ff_real;
#else
typedef double ff_real;
#endif

/**
 * @brief Status returned by every public function.
 *
 * Values are contiguous from ::FF_OK = 0 to ::FF_STATUS_COUNT - 1; new codes
 * are only ever appended before ::FF_STATUS_COUNT.
 */
typedef enum {
    FF_OK = 0,                  /**< success */
    FF_ERR_NULL_POINTER,        /**< a required pointer argument is NULL */
    FF_ERR_NOT_FINITE,          /**< a real argument or array element is NaN or +-Inf */
    FF_ERR_SMA_RANGE,           /**< semi-major axis a <= 0 */
    FF_ERR_ECC_RANGE,           /**< eccentricity e < 0 or e >= 1 */
    FF_ERR_MU_RANGE,            /**< gravitational parameter mu <= 0 */
    FF_ERR_ANGLE_ORDER,         /**< final true anomaly not greater than initial one */
    FF_ERR_SPAN_RANGE,          /**< manoeuvre span beyond FF_MAX_SPAN_REV revolutions */
    FF_ERR_NODES_RANGE,         /**< quadrature node count out of range */
    FF_ERR_DIM_RANGE,           /**< matrix dimension out of range */
    FF_ERR_SINGULAR,            /**< matrix singular (pivot below threshold) */
    FF_ERR_ILL_CONDITIONED,     /**< condition estimate above FF_COND_MAX */
    FF_ERR_NO_CONVERGENCE,      /**< bounded iteration did not converge */
    FF_ERR_THRUST_LIMITS,       /**< thrust limits negative or u_min > u_max */
    FF_ERR_NOT_INITIALISED,     /**< object used before successful initialisation */
    FF_ERR_OUT_OF_RANGE,        /**< evaluation point outside the valid interval */
    FF_ERR_BAD_MODE,            /**< enumerated argument not one of its values */
    FF_ERR_SPACECRAFT_RANGE,    /**< spacecraft count outside [1, FF_MAX_SPACECRAFT] */
    FF_ERR_STEPS_RANGE,         /**< step count outside [FF_PMP_MIN_STEPS, FF_MAX_STEPS] */
    FF_ERR_MASS_RANGE,          /**< spacecraft mass below FF_PMP_MIN_MASS_KG (1e-6 kg) */
    FF_ERR_BUFFER_SIZE,         /**< caller buffer smaller than the output it must hold */
    FF_ERR_RHO_MIN_RANGE,       /**< collision-avoidance distance rho_min not > 0 */
    FF_ERR_WEIGHT_RANGE,        /**< avoidance weight delta0 < 0 (or not > 0 where a start weight is needed) */
    FF_ERR_RELAXATION_RANGE,    /**< relaxation factor of the damped update outside (0, 1] */
    FF_ERR_ITERATIONS_RANGE,    /**< iteration bound outside [1, FF_PMP_AVOID_MAX_ITER] */
    FF_ERR_TOLERANCE_RANGE,     /**< convergence tolerance not > 0 */
    FF_ERR_CONTINUATION_RANGE,  /**< automatic-weight continuation: growth <= 1 or fraction outside (0, 1] */
    FF_ERR_SCHEDULE_RANGE,      /**< guidance replan schedule or window invalid */
    FF_STATUS_COUNT             /**< number of status codes (not a status) */
} FfStatus;

/**
 * @brief Human-readable message for a status.
 * @param[in]  status  any value, valid or not
 * @param[out] message set to a static NUL-terminated string; for a value
 *                     outside the enum, to "unknown status"
 * @return ::FF_OK, ::FF_ERR_NULL_POINTER if @p message is NULL, or
 *         ::FF_ERR_BAD_MODE if @p status is not a valid status (message set).
 */
FfStatus ff_status_message(FfStatus status, const char **message);

/**
 * @brief Identifier of a status as written in this enum (e.g. "FF_ERR_NOT_FINITE"),
 *        for logs and bindings that name statuses without copying the enum.
 * @param[in]  status  any value, valid or not
 * @param[out] name    set to a static NUL-terminated string; for a value
 *                     outside the enum, to "unknown status"
 * @return ::FF_OK, ::FF_ERR_NULL_POINTER if @p name is NULL, or
 *         ::FF_ERR_BAD_MODE if @p status is not a valid status (name set).
 */
FfStatus ff_status_name(FfStatus status, const char **name);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_TYPES_H */

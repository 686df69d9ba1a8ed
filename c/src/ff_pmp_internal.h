/**
 * @file ff_pmp_internal.h
 * @brief Private interface between the planner (ff_pmp_avoid.c) and ff_guidance.c: the validation of the
 *        avoidance settings, written once for ff_pmp_plan_avoid() and ff_guidance_init().
 */
#ifndef FFCORE_FF_PMP_INTERNAL_H
#define FFCORE_FF_PMP_INTERNAL_H

#include "ffcore/ff_pontryagin.h"

/**
 * The value checks of FfPmpAvoidance after its mode (the mode and the reference workspace are
 * the caller's), in the order of ff_pmp_plan_avoid()'s @return list: ::FF_ERR_NOT_FINITE,
 * ::FF_ERR_RHO_MIN_RANGE, ::FF_ERR_WEIGHT_RANGE, ::FF_ERR_RELAXATION_RANGE,
 * ::FF_ERR_ITERATIONS_RANGE, ::FF_ERR_TOLERANCE_RANGE, ::FF_ERR_CONTINUATION_RANGE (auto mode
 * only), ::FF_ERR_BAD_MODE (warm_start not 0 or 1); else ::FF_OK. av must not be NULL.
 */
FfStatus ff_pmp_check_avoid_values(const FfPmpAvoidance *av);

#endif /* FFCORE_FF_PMP_INTERNAL_H */

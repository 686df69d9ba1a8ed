/**
 * @file ff_eo_eval.h
 * @brief Private: what the plan (ff_eo.c) uses of the evaluations (ff_eo_eval.c): the planned
 *        state of a checked plan, from a chosen end, for ff_eo_plan()'s self-check.
 */
#ifndef FFCORE_FF_EO_EVAL_H
#define FFCORE_FF_EO_EVAL_H

#include "ffcore/ff_eo.h"

/** ff_eo_state_eval(): which half of eq. (32) to use. */
#define FF_EO_HALF_AUTO (0)
#define FF_EO_HALF_FIRST (1)
#define FF_EO_HALF_SECOND (2)

/**
 * @brief Planned state at a checked theta_rad in [theta0, thetaf] (the body of ff_eo_state()):
 *        half FF_EO_HALF_AUTO integrates from the nearer end (E split at (E0 + Ef)/2), FIRST
 *        from theta0 and SECOND from thetaf whatever theta.
 */
void ff_eo_state_eval(const FfEoPlan *plan, ff_real theta_rad, int half,
                      ff_real state_rsw[FF_STATE_DIM]);

#endif /* FFCORE_FF_EO_EVAL_H */

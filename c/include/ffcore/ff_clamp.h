/**
 * @file ff_clamp.h
 * @brief Thrust clamping: per-axis dead band and saturation, or norm limit.
 */
#ifndef FFCORE_FF_CLAMP_H
#define FFCORE_FF_CLAMP_H

#include "ffcore/ff_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/** How ff_clamp_thrust() limits a 3-vector command. */
typedef enum {
    /** per axis: |u_i| < u_min -> 0, |u_i| > u_max -> sign(u_i) u_max (Dumitriu et al. eq. 9) */
    FF_CLAMP_PER_AXIS = 0,
    /** on the norm: |u| < u_min -> 0, |u| > u_max -> u u_max/|u| (direction kept; formed as
        (u/s) u_max/|u/s| with s = max|u_i|, then shrunk by an ulp while needed, so that the
        result's norm as computed in ff_real (scaled, as here) never exceeds u_max, also for
        components near DBL_MAX or a tiny normal u_max; the exact norm is within
        [u_max (1 - 8 eps), u_max (1 + 2 eps)] (the norm's own rounding)) */
    FF_CLAMP_NORM = 1
} FfClampMode;

/**
 * @brief Clamp a thrust command (any consistent unit: N or m/s^2; any frame).
 * @param[in]  mode    ::FF_CLAMP_PER_AXIS or ::FF_CLAMP_NORM
 * @param[in]  u_in    command, 3 components
 * @param[in]  u_min   dead band, >= 0
 * @param[in]  u_max   saturation, >= u_min; 0 or a normal number (a subnormal u_max is
 *                     refused with ::FF_ERR_THRUST_LIMITS: no relative bound holds on the
 *                     subnormal grid)
 * @param[out] u_out   clamped command (may alias u_in); zeroed on error
 * @param[out] clamped 1 if any component changed, else 0 (may be NULL); 0 on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_FINITE; ::FF_ERR_THRUST_LIMITS;
 *         ::FF_ERR_BAD_MODE.
 */
FfStatus ff_clamp_thrust(FfClampMode mode, const ff_real u_in[3], ff_real u_min, ff_real u_max,
                         ff_real u_out[3], int *clamped);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_CLAMP_H */

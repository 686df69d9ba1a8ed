/**
 * @file ff_orbit.h
 * @brief Reference-orbit geometry: elements, anomalies, Kepler's equation.
 *
 * Angles are in radians and *unwrapped*: a true anomaly of 2*pi + 0.3 is on
 * the second revolution after the perigee passage at theta = 0, and the
 * eccentric and mean anomalies returned for it are on the same revolution
 * (E, M in [2*pi*k - pi, 2*pi*k + pi) when theta is). Time is measured from
 * the perigee passage at theta = 0, in seconds, and may be negative.
 */
#ifndef FFCORE_FF_ORBIT_H
#define FFCORE_FF_ORBIT_H

#include "ffcore/ff_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Earth's gravitational parameter [m^3/s^2] (EGM96/WGS-84 value, Cho et al. 2008). */
#define FF_MU_EARTH_M3S2 (3.986004418e14)

/** Largest absolute unwrapped angle accepted [rad]: 2*pi*(FF_MAX_SPAN_REV + 1e6) bounds the revolution count. */
#define FF_MAX_ABS_ANGLE_RAD (6.283185307179586e6)

/** Tolerance of the Kepler solver on the eccentric anomaly [rad] (double build). */
#define FF_KEPLER_TOL_RAD (1.0e-13)

/** Maximum Newton iterations of the Kepler solver. */
#define FF_KEPLER_MAX_ITER (50)

/**
 * @brief Keplerian reference (chief) orbit and its derived constants.
 *
 * Filled only by ff_orbit_init(); @c valid_marker lets every consumer reject
 * an orbit that was never initialised.
 */
typedef struct {
    ff_real sma_m;          /**< semi-major axis a [m] */
    ff_real ecc;            /**< eccentricity e [-], 0 <= e < 1 */
    ff_real mu_m3s2;        /**< gravitational parameter mu [m^3/s^2] */
    ff_real n_rad_s;        /**< mean motion n = sqrt(mu/a^3) [rad/s] */
    ff_real p_m;            /**< semi-latus rectum p = a(1-e^2) [m] */
    ff_real h_m2_s;         /**< specific angular momentum h = sqrt(mu p) [m^2/s] */
    ff_real gamma_s05;      /**< Gamma = h^(3/2)/mu [s^(1/2)] (Cho et al. eq. 1) */
    ff_real eta;            /**< sqrt(1 - e^2) [-] */
    unsigned int valid_marker; /**< FF_ORBIT_VALID_MARKER once initialised */
} FfOrbit;

/** Value of FfOrbit::valid_marker for an initialised orbit. */
#define FF_ORBIT_VALID_MARKER (0x0FF0B17Au)

/**
 * @brief Initialise an orbit from a, e, mu and derive n, p, h, Gamma.
 * @param[out] orbit     orbit to fill; zeroed on error
 * @param[in]  sma_m     semi-major axis [m], > 0
 * @param[in]  ecc       eccentricity [-], 0 <= e < 1
 * @param[in]  mu_m3s2   gravitational parameter [m^3/s^2], > 0
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_SMA_RANGE (also when a derived constant leaves the normal range, see
 *         below); ::FF_ERR_ECC_RANGE; ::FF_ERR_MU_RANGE.
 *
 * Physical range accepted (FF_ERR_SMA_RANGE outside it): with R = the smallest normal
 * ff_real (DBL_MIN = 2.2e-308, or FLT_MIN), each of p, h, n, Gamma, Gamma^8 = p^6/mu^2,
 * theta_dot at perigee h (1+e)^2/p^2 and theta_dot^2 at apogee must lie in [R, 1/R].
 * Gamma^8 bounds every power the planners form (Gamma^3 and Gamma^6 in ff_eo_plan,
 * Gamma^4 = (1-e^2)^3/n^2 and Gamma^8 in ff_pmp_plan), and the apogee rate bounds
 * 1/theta_dot^2 (ff_lvlh_input_scale); no subnormal constant is accepted. For
 * mu = FF_MU_EARTH_M3S2 and e = 0 (double) this is 3.9e-47 m <= a <= 1.38e56 m (both ends
 * set by Gamma^8; e > 0 narrows it through the perigee and apogee rates): e.g.
 * a = 1.3e219 m (subnormal n) and a = 1.66e171 m (Gamma^3 overflows) are refused.
 */
FfStatus ff_orbit_init(FfOrbit *orbit, ff_real sma_m, ff_real ecc, ff_real mu_m3s2);

/**
 * @brief Check that an orbit was initialised by ff_orbit_init().
 * @return ::FF_OK, ::FF_ERR_NULL_POINTER or ::FF_ERR_NOT_INITIALISED (marker
 *         missing, or marker present but e, Gamma, n or eta out of range).
 */
FfStatus ff_orbit_check(const FfOrbit *orbit);

/**
 * @brief True anomaly to eccentric anomaly, unwrapped (same revolution).
 * @param[in]  ecc        eccentricity, 0 <= e < 1
 * @param[in]  theta_rad  unwrapped true anomaly [rad], |theta| <= FF_MAX_ABS_ANGLE_RAD
 * @param[out] ecc_anom_rad unwrapped eccentric anomaly E [rad]; 0 on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_FINITE; ::FF_ERR_ECC_RANGE;
 *         ::FF_ERR_OUT_OF_RANGE if |theta| > FF_MAX_ABS_ANGLE_RAD.
 */
FfStatus ff_true_to_eccentric(ff_real ecc, ff_real theta_rad, ff_real *ecc_anom_rad);

/** @brief Eccentric to true anomaly, unwrapped. Errors as ff_true_to_eccentric(). */
FfStatus ff_eccentric_to_true(ff_real ecc, ff_real ecc_anom_rad, ff_real *theta_rad);

/** @brief Eccentric to mean anomaly, M = E - e sin E (unwrapped). Errors as ff_true_to_eccentric(). */
FfStatus ff_eccentric_to_mean(ff_real ecc, ff_real ecc_anom_rad, ff_real *mean_anom_rad);

/**
 * @brief Mean to eccentric anomaly: solve Kepler's equation M = E - e sin E.
 *
 * Bounded Newton iteration (at most ::FF_KEPLER_MAX_ITER steps) on the
 * reduced mean anomaly, safeguarded by bisection on a bracket, converged when
 * the step is <= ::FF_KEPLER_TOL_RAD (4 float epsilons * pi in a float build).
 * Starter M + e sin M (e < 0.8) or M +- 0.85 e (Danby); at most 7 steps were
 * observed for 0 <= e <= 0.95 (tests/c/test_orbit.c).
 * @param[out] ecc_anom_rad unwrapped E [rad]; 0 on error
 * @param[out] iterations   Newton steps taken (may be NULL); 0 on argument error
 * @return as ff_true_to_eccentric(), plus ::FF_ERR_NO_CONVERGENCE (E then holds the
 *         last iterate).
 */
FfStatus ff_mean_to_eccentric(ff_real ecc, ff_real mean_anom_rad, ff_real *ecc_anom_rad,
                              int *iterations);

/** @brief True to mean anomaly (unwrapped). Errors as ff_true_to_eccentric(). */
FfStatus ff_true_to_mean(ff_real ecc, ff_real theta_rad, ff_real *mean_anom_rad);

/** @brief Mean to true anomaly (unwrapped, through Kepler's equation). Errors as ff_mean_to_eccentric(). */
FfStatus ff_mean_to_true(ff_real ecc, ff_real mean_anom_rad, ff_real *theta_rad);

/**
 * @brief Time since the perigee passage at theta = 0 to unwrapped true anomaly.
 * @param[in]  orbit   initialised orbit
 * @param[in]  t_s     time since perigee [s] (any sign)
 * @param[out] theta_rad unwrapped true anomaly [rad]; 0 on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_OUT_OF_RANGE; ::FF_ERR_NO_CONVERGENCE.
 */
FfStatus ff_time_to_true(const FfOrbit *orbit, ff_real t_s, ff_real *theta_rad);

/**
 * @brief Unwrapped true anomaly to time since perigee [s]. Errors as ff_time_to_true();
 *        ::FF_ERR_NOT_FINITE also when M / n overflows (t then 0).
 */
FfStatus ff_true_to_time(const FfOrbit *orbit, ff_real theta_rad, ff_real *t_s);

/**
 * @brief True-anomaly rate theta_dot = h (1 + e cos theta)^2 / p^2 [rad/s].
 * @return as ff_time_to_true() without ::FF_ERR_NO_CONVERGENCE; ::FF_ERR_NOT_FINITE also
 *         when the rate overflows (rate then 0).
 */
FfStatus ff_true_anomaly_rate(const FfOrbit *orbit, ff_real theta_rad, ff_real *theta_dot_rad_s);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_ORBIT_H */

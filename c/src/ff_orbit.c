/**
 * @file ff_orbit.c
 * @brief Reference-orbit geometry (ff_orbit.h): elements, unwrapped anomalies,
 *        Kepler's equation by bounded, bracketed Newton iteration.
 *
 * Unwrapping: an angle is split into a revolution index k and a principal part
 * in [-pi, pi) (ff_int_reduce), the principal part is converted, and 2 pi k is
 * added back, so every conversion is continuous and monotone across
 * revolutions and the revolution is preserved.
 */
#include <float.h>
#include <stddef.h>

#include "ffcore/ff_orbit.h"
#include "ff_anomaly.h"
#include "ff_check.h"
#include "ff_math.h"

/** Tolerance of the Kepler iteration in this build [rad]. */
#if FF_REAL_IS_FLOAT
#define FF_KEPLER_TOL_BUILD_RAD (FF_R(4.0) * FF_EPS * FF_PI)
#else
#define FF_KEPLER_TOL_BUILD_RAD FF_R(FF_KEPLER_TOL_RAD)
#endif

/** Eccentricity from which the Kepler starter is Danby's instead of M + e sin M. */
#define FF_KEPLER_HIGH_ECC FF_R(0.8)

/** Smallest normal ff_real: the lower end of the documented range of ff_orbit_init(). */
#define FF_ORBIT_REAL_MIN FF_REAL_MIN_NORMAL

/** 1 if x is finite and in [FF_ORBIT_REAL_MIN, 1 / FF_ORBIT_REAL_MIN], else 0. */
static int ff_orbit_in_range(ff_real x)
{
    return ((ff_is_finite(x) != 0) && (x >= FF_ORBIT_REAL_MIN) &&
            (x <= (FF_R(1.0) / FF_ORBIT_REAL_MIN))) ? 1 : 0;
}

/**
 * 1 if the derived constants the planners use stay normal and finite (ff_orbit.h):
 * n, p, h, Gamma and Gamma^8 (Gamma^3, Gamma^4 = eta^6 / n^2, Gamma^6 lie between 1 and
 * Gamma^8 or 1/Gamma^8), theta_dot at perigee and the square of theta_dot at apogee
 * (1/theta_dot^2 is ff_lvlh_input_scale()), each in [REAL_MIN, 1/REAL_MIN].
 */
static int ff_orbit_derived_ok(ff_real ecc, ff_real p_m, ff_real h, ff_real n, ff_real gam)
{
    const ff_real g2 = gam * gam;
    const ff_real g8 = (g2 * g2) * (g2 * g2);
    const ff_real rho_p = FF_R(1.0) + ecc;
    const ff_real rho_a = FF_R(1.0) - ecc;
    const ff_real td_p = ((h / p_m) * (rho_p / p_m)) * rho_p;
    const ff_real td_a = ((h / p_m) * (rho_a / p_m)) * rho_a;
    return ((ff_orbit_in_range(p_m) != 0) && (ff_orbit_in_range(h) != 0) &&
            (ff_orbit_in_range(n) != 0) && (ff_orbit_in_range(gam) != 0) &&
            (ff_orbit_in_range(g8) != 0) && (ff_orbit_in_range(td_p) != 0) &&
            (ff_orbit_in_range(td_a * td_a) != 0)) ? 1 : 0;
}

/** Common check of (ecc, angle) arguments: non-finite first, then ranges. */
static FfStatus ff_orbit_check_ecc_angle(ff_real ecc, ff_real angle_rad)
{
    FfStatus status = FF_OK;
    if ((ff_is_finite(ecc) == 0) || (ff_is_finite(angle_rad) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else {
        status = ff_int_check_ecc(ecc);
        if (status == FF_OK) {
            status = ff_int_check_angle(angle_rad);
        } else {
            /* eccentricity error reported */
        }
    }
    return status;
}

/** Start of a conversion of one angle: out NULL, else *out zeroed and (ecc, angle) checked. */
static FfStatus ff_orbit_start(ff_real ecc, ff_real angle_rad, ff_real *out)
{
    FfStatus status = FF_OK;
    if (out == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        *out = FF_R(0.0);
        status = ff_orbit_check_ecc_angle(ecc, angle_rad);
    }
    return status;
}

FfStatus ff_orbit_init(FfOrbit *orbit, ff_real sma_m, ff_real ecc, ff_real mu_m3s2)
{
    FfStatus status = FF_OK;
    ff_real p_m;
    ff_real h;
    ff_real n;
    ff_real gam;

    if (orbit == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        ff_int_zero_orbit(orbit);
        if ((ff_is_finite(sma_m) == 0) || (ff_is_finite(ecc) == 0) ||
            (ff_is_finite(mu_m3s2) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else if (sma_m <= FF_R(0.0)) {
            status = FF_ERR_SMA_RANGE;
        } else if ((ecc < FF_R(0.0)) || (ecc >= FF_R(1.0))) {
            status = FF_ERR_ECC_RANGE;
        } else if (mu_m3s2 <= FF_R(0.0)) {
            status = FF_ERR_MU_RANGE;
        } else {
            status = FF_OK;
        }
    }

    if (status == FF_OK) {
        p_m = sma_m * ((FF_R(1.0) - ecc) * (FF_R(1.0) + ecc));
        h = FF_SQRT(mu_m3s2 * p_m);
        n = FF_SQRT(mu_m3s2 / sma_m) / sma_m;
        gam = (h * FF_SQRT(h)) / mu_m3s2;
        /* a or mu so extreme that a derived constant, or a power of it that the
           planners form, leaves the normal range (ff_orbit.h) */
        if (ff_orbit_derived_ok(ecc, p_m, h, n, gam) == 0) {
            status = FF_ERR_SMA_RANGE;
        } else {
            orbit->sma_m = sma_m;
            orbit->ecc = ecc;
            orbit->mu_m3s2 = mu_m3s2;
            orbit->n_rad_s = n;
            orbit->p_m = p_m;
            orbit->h_m2_s = h;
            orbit->gamma_s05 = gam;
            orbit->eta = FF_SQRT((FF_R(1.0) - ecc) * (FF_R(1.0) + ecc));
            orbit->valid_marker = FF_ORBIT_VALID_MARKER;
        }
    } else {
        /* argument error: orbit (if any) left zeroed */
    }
    return status;
}

FfStatus ff_orbit_check(const FfOrbit *orbit)
{
    FfStatus status = FF_OK;
    if (orbit == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else if (orbit->valid_marker != FF_ORBIT_VALID_MARKER) {
        status = FF_ERR_NOT_INITIALISED;
    } else if ((ff_is_finite(orbit->ecc) == 0) || (orbit->ecc < FF_R(0.0)) ||
               (orbit->ecc >= FF_R(1.0)) || (ff_is_finite(orbit->gamma_s05) == 0) ||
               (orbit->gamma_s05 <= FF_R(0.0)) || (ff_is_finite(orbit->n_rad_s) == 0) ||
               (orbit->n_rad_s <= FF_R(0.0)) || (ff_is_finite(orbit->eta) == 0) ||
               (orbit->eta <= FF_R(0.0))) {
        /* marker set but contents corrupted: treat as never initialised */
        status = FF_ERR_NOT_INITIALISED;
    } else {
        status = FF_OK;
    }
    return status;
}

FfStatus ff_true_to_eccentric(ff_real ecc, ff_real theta_rad, ff_real *ecc_anom_rad)
{
    FfStatus status = ff_orbit_start(ecc, theta_rad, ecc_anom_rad);

    if (status == FF_OK) {
        *ecc_anom_rad =
            ff_int_ecc_from_true(ecc, FF_SQRT((FF_R(1.0) - ecc) * (FF_R(1.0) + ecc)), theta_rad);
    } else {
        /* output zeroed above (when not NULL) */
    }
    return status;
}

FfStatus ff_eccentric_to_true(ff_real ecc, ff_real ecc_anom_rad, ff_real *theta_rad)
{
    FfStatus status = FF_OK;
    ff_real e_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_real eta;

    status = ff_orbit_start(ecc, ecc_anom_rad, theta_rad);
    if (status == FF_OK) {
        eta = FF_SQRT((FF_R(1.0) - ecc) * (FF_R(1.0) + ecc));
        ff_int_reduce(ecc_anom_rad, &e_p, &k);
        /* sin th = eta sin E / (1 - e cos E), cos th = (cos E - e) / (1 - e cos E) */
        *theta_rad = FF_ATAN2(eta * FF_SIN(e_p), FF_COS(e_p) - ecc) + (k * FF_TWO_PI);
    } else {
        /* output zeroed above (when not NULL) */
    }
    return status;
}

FfStatus ff_eccentric_to_mean(ff_real ecc, ff_real ecc_anom_rad, ff_real *mean_anom_rad)
{
    FfStatus status = FF_OK;
    ff_real e_p = FF_R(0.0);
    ff_real k = FF_R(0.0);

    status = ff_orbit_start(ecc, ecc_anom_rad, mean_anom_rad);
    if (status == FF_OK) {
        ff_int_reduce(ecc_anom_rad, &e_p, &k);
        *mean_anom_rad = (e_p - (ecc * FF_SIN(e_p))) + (k * FF_TWO_PI);
    } else {
        /* output zeroed above (when not NULL) */
    }
    return status;
}

/**
 * @brief Solve E - e sin E = M for a principal M in [-pi, pi) (checked inputs).
 *
 * Newton's method safeguarded by a bracket: f(E) = E - e sin E - M is
 * increasing and the root lies strictly inside [M - 1, M + 1] (|E - M| =
 * e |sin E| <= e < 1; a bracket of exactly M +- e would put the root on its
 * edge where sin E = -+1 and reject good Newton steps), so a Newton step
 * leaving the bracket is replaced by bisection.
 * Starter M + e sin M (e < 0.8) or Danby's M + 0.85 e sign(M) (e >= 0.8).
 */
static FfStatus ff_kepler_principal(ff_real ecc, ff_real mean_p, ff_real *ecc_p, int *iters)
{
    FfStatus status = FF_ERR_NO_CONVERGENCE;
    ff_real lo = mean_p - FF_R(1.0);
    ff_real hi = mean_p + FF_R(1.0);
    ff_real e_cur;
    ff_real e_new;
    ff_real f;
    ff_real fp;
    int it;
    int taken = 0;

    if (ecc < FF_KEPLER_HIGH_ECC) {
        e_cur = mean_p + (ecc * FF_SIN(mean_p));
    } else if (mean_p > FF_R(0.0)) {
        /* Danby's starter M + 0.85 e sign(sin M) */
        e_cur = mean_p + (FF_R(0.85) * ecc);
    } else if (mean_p < FF_R(0.0)) {
        e_cur = mean_p - (FF_R(0.85) * ecc);
    } else {
        e_cur = FF_R(0.0);
    }
    if ((e_cur < lo) || (e_cur > hi)) {
        e_cur = FF_R(0.5) * (lo + hi);
    } else {
        /* starter inside the bracket */
    }

    /* one exit from the loop (MISRA C:2012 15.4): status leaves FF_ERR_NO_CONVERGENCE
     * when f is exactly 0 or the step is below tolerance */
    for (it = 0; (it < FF_KEPLER_MAX_ITER) && (status != FF_OK); ++it) {
        f = (e_cur - (ecc * FF_SIN(e_cur))) - mean_p;
        fp = FF_R(1.0) - (ecc * FF_COS(e_cur));
        taken = it + 1;
        if (f == FF_R(0.0)) {
            status = FF_OK; /* e_cur is the root */
        } else {
            if (f < FF_R(0.0)) {
                lo = e_cur;
            } else {
                hi = e_cur;
            }
            e_new = e_cur - (f / fp);
            if ((e_new < lo) || (e_new > hi)) {
                e_new = FF_R(0.5) * (lo + hi);
            } else {
                /* Newton step accepted */
            }
            if (FF_FABS(e_new - e_cur) <= FF_KEPLER_TOL_BUILD_RAD) {
                status = FF_OK;
            } else {
                /* not converged yet */
            }
            e_cur = e_new;
        }
    }
    *ecc_p = e_cur;
    *iters = taken;
    return status;
}

FfStatus ff_mean_to_eccentric(ff_real ecc, ff_real mean_anom_rad, ff_real *ecc_anom_rad,
                              int *iterations)
{
    FfStatus status = FF_OK;
    ff_real m_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_real e_p = FF_R(0.0);
    int it = 0;

    if (iterations != NULL) {
        *iterations = 0;
    } else {
        /* iteration count not wanted */
    }
    status = ff_orbit_start(ecc, mean_anom_rad, ecc_anom_rad);
    if (status == FF_OK) {
        ff_int_reduce(mean_anom_rad, &m_p, &k);
        status = ff_kepler_principal(ecc, m_p, &e_p, &it);
        /* also on FF_ERR_NO_CONVERGENCE: the last iterate, as documented */
        *ecc_anom_rad = e_p + (k * FF_TWO_PI);
        if (iterations != NULL) {
            *iterations = it;
        } else {
            /* iteration count not wanted */
        }
    } else {
        /* output zeroed above (when not NULL) */
    }
    return status;
}

FfStatus ff_true_to_mean(ff_real ecc, ff_real theta_rad, ff_real *mean_anom_rad)
{
    FfStatus status = FF_OK;
    ff_real m_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_real s = FF_R(0.0);
    ff_real c = FF_R(0.0);

    status = ff_orbit_start(ecc, theta_rad, mean_anom_rad);
    if (status == FF_OK) {
        ff_int_mean_from_true(ecc, FF_SQRT((FF_R(1.0) - ecc) * (FF_R(1.0) + ecc)), theta_rad,
                              &m_p, &k, &s, &c);
        *mean_anom_rad = m_p + (k * FF_TWO_PI);
    } else {
        /* output zeroed above (when not NULL) */
    }
    return status;
}

FfStatus ff_mean_to_true(ff_real ecc, ff_real mean_anom_rad, ff_real *theta_rad)
{
    FfStatus status = FF_OK;
    ff_real e_anom = FF_R(0.0);

    if (theta_rad == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        *theta_rad = FF_R(0.0);
        status = ff_mean_to_eccentric(ecc, mean_anom_rad, &e_anom, NULL);
    }
    if (status == FF_OK) {
        status = ff_eccentric_to_true(ecc, e_anom, theta_rad);
    } else {
        /* argument error or no convergence: theta stays 0 */
    }
    return status;
}

FfStatus ff_time_to_true(const FfOrbit *orbit, ff_real t_s, ff_real *theta_rad)
{
    FfStatus status = FF_OK;
    ff_real mean_rad = FF_R(0.0);

    if (theta_rad == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        *theta_rad = FF_R(0.0);
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        if (ff_is_finite(t_s) == 0) {
            status = FF_ERR_NOT_FINITE;
        } else {
            mean_rad = orbit->n_rad_s * t_s;
            status = ff_int_check_angle(mean_rad);
        }
    } else {
        /* pointer or orbit error reported */
    }
    if (status == FF_OK) {
        status = ff_mean_to_true(orbit->ecc, mean_rad, theta_rad);
    } else {
        /* theta stays 0 */
    }
    return status;
}

FfStatus ff_true_to_time(const FfOrbit *orbit, ff_real theta_rad, ff_real *t_s)
{
    FfStatus status = FF_OK;
    ff_real mean_rad = FF_R(0.0);

    if (t_s == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        *t_s = FF_R(0.0);
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_true_to_mean(orbit->ecc, theta_rad, &mean_rad);
    } else {
        /* pointer or orbit error reported */
    }
    if (status == FF_OK) {
        *t_s = mean_rad / orbit->n_rad_s;
        if (ff_is_finite(*t_s) == 0) {
            /* M / n overflows (a large angle on a very slow orbit) */
            *t_s = FF_R(0.0);
            status = FF_ERR_NOT_FINITE;
        } else {
            /* finite time */
        }
    } else {
        /* t stays 0 */
    }
    return status;
}

FfStatus ff_true_anomaly_rate(const FfOrbit *orbit, ff_real theta_rad, ff_real *theta_dot_rad_s)
{
    FfStatus status = FF_OK;
    ff_real rho;

    status = ff_int_check_orbit_angle(orbit, theta_rad, theta_dot_rad_s);
    if (status == FF_OK) {
        rho = FF_R(1.0) + (orbit->ecc * FF_COS(theta_rad));
        /* theta_dot = h rho^2 / p^2, ordered so that p^2 cannot overflow */
        *theta_dot_rad_s = ((orbit->h_m2_s / orbit->p_m) * (rho / orbit->p_m)) * rho;
        if (ff_is_finite(*theta_dot_rad_s) == 0) {
            /* the rate overflows (a tiny orbit near e = 1) */
            *theta_dot_rad_s = FF_R(0.0);
            status = FF_ERR_NOT_FINITE;
        } else {
            /* finite rate */
        }
    } else {
        /* rate stays 0 */
    }
    return status;
}

/**
 * @file ff_eo.c
 * @brief Closed-form energy-optimal reconfiguration (ff_eo.h), Cho, Park &
 *        Choi (2008) eqs. 25-32.
 *
 * Plan: K~ = Phi~f^-1 xi~f - Phi~0^-1 xi~0 (eq. 30, Phi~^-1 = C~^-1 Psi~^T),
 * S~f by Gauss-Legendre quadrature in E (eq. 29), g = S~f^-1 C~ K~ by an
 * equilibrated LU solve, Lambda~0 = -g / Gamma^6 (eq. 28),
 * J = (C~ K~)^T g / (2 Gamma^6) (eq. 31). Omega is measured from theta0.
 */
#include <stddef.h>

#include "ffcore/ff_eo.h"
#include "ff_internal.h"
#include "ff_lu.h"
#include "ff_math.h"

/** Zero every field of a plan (valid_marker 0). */
static void ff_eo_zero_plan(FfEoPlan *plan)
{
    int i;
    plan->orbit.sma_m = FF_R(0.0);
    plan->orbit.ecc = FF_R(0.0);
    plan->orbit.mu_m3s2 = FF_R(0.0);
    plan->orbit.n_rad_s = FF_R(0.0);
    plan->orbit.p_m = FF_R(0.0);
    plan->orbit.h_m2_s = FF_R(0.0);
    plan->orbit.gamma_s05 = FF_R(0.0);
    plan->orbit.eta = FF_R(0.0);
    plan->orbit.valid_marker = 0u;
    plan->theta0_rad = FF_R(0.0);
    plan->thetaf_rad = FF_R(0.0);
    plan->nodes = 0;
    for (i = 0; i < FF_STATE_DIM; ++i) {
        plan->xi0_rsw[i] = FF_R(0.0);
        plan->xif_rsw[i] = FF_R(0.0);
        plan->k[i] = FF_R(0.0);
        plan->lambda0[i] = FF_R(0.0);
        plan->a0[i] = FF_R(0.0);
        plan->sf_inv_ck[i] = FF_R(0.0);
        plan->thrust_coef[i] = FF_R(0.0);
    }
    ff_int_zero(plan->s_f, FF_MAT6_LEN);
    plan->cost_j = FF_R(0.0);
    plan->cond_estimate = FF_R(0.0);
    plan->ecc_anom0_rad = FF_R(0.0);
    plan->ecc_anomf_rad = FF_R(0.0);
    plan->mean0_principal_rad = FF_R(0.0);
    plan->mean0_rev = FF_R(0.0);
    plan->valid_marker = 0u;
}

/** Check the arguments of ff_eo_plan() (order: NULL, orbit, finite, ranges). */
static FfStatus ff_eo_check_plan_args(const FfOrbit *orbit, ff_real theta0_rad,
                                      ff_real thetaf_rad, const ff_real *xi0_rsw,
                                      const ff_real *xif_rsw, int nodes,
                                      const FfEoPlan *plan, const FfEoWork *work)
{
    FfStatus status = FF_OK;
    if ((orbit == NULL) || (xi0_rsw == NULL) || (xif_rsw == NULL) || (plan == NULL) ||
        (work == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        if ((ff_is_finite(theta0_rad) == 0) || (ff_is_finite(thetaf_rad) == 0) ||
            (ff_int_all_finite(xi0_rsw, FF_STATE_DIM) == 0) ||
            (ff_int_all_finite(xif_rsw, FF_STATE_DIM) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else if ((ff_int_check_angle(theta0_rad) != FF_OK) ||
                   (ff_int_check_angle(thetaf_rad) != FF_OK)) {
            status = FF_ERR_OUT_OF_RANGE;
        } else if (thetaf_rad <= theta0_rad) {
            status = FF_ERR_ANGLE_ORDER;
        } else if ((thetaf_rad - theta0_rad) > (FF_TWO_PI * (ff_real)FF_MAX_SPAN_REV)) {
            status = FF_ERR_SPAN_RANGE;
        } else {
            status = ff_int_check_nodes(nodes);
        }
    } else {
        /* pointer or orbit error reported */
    }
    return status;
}

/** Unwrapped eccentric anomaly of a checked unwrapped true anomaly. */
static ff_real ff_eo_ecc_anom(ff_real ecc, ff_real eta, ff_real theta_rad)
{
    ff_real th_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_int_reduce(theta_rad, &th_p, &k);
    return ff_int_ecc_from_true_principal(ecc, eta, FF_SIN(th_p), FF_COS(th_p)) +
           (k * FF_TWO_PI);
}

/** Phi~^-1(theta; theta0) xi~ = C~^-1 (Psi~^T xi~) for checked arguments. */
static void ff_eo_phi_inv_apply(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                                const ff_real xi_pseudo[FF_STATE_DIM], ff_real out[FF_STATE_DIM])
{
    ff_real psi[FF_MAT6_LEN];
    ff_real c_inv[FF_MAT6_LEN];
    ff_real tmp[FF_STATE_DIM];
    ff_real acc;
    int i;
    int k;
    ff_th_psi_kernel(ecc, sin_th, cos_th, omega, psi);
    ff_th_c_inv_kernel(ecc, c_inv);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        acc = FF_R(0.0);
        for (k = 0; k < FF_STATE_DIM; ++k) {
            acc += psi[(k * FF_STATE_DIM) + i] * xi_pseudo[k];
        }
        tmp[i] = acc;
    }
    ff_int_mat6_vec(c_inv, tmp, out);
}

/** Checked physical RSW -> pseudo state (eq. 6 inverted). */
static void ff_eo_to_pseudo(const FfOrbit *orbit, ff_real sin_th, ff_real cos_th,
                            const ff_real state_rsw[FF_STATE_DIM], ff_real pseudo[FF_STATE_DIM])
{
    ff_real rho = FF_R(1.0) + (orbit->ecc * cos_th);
    ff_real gam = orbit->gamma_s05;
    ff_real esin = orbit->ecc * sin_th;
    int i;
    for (i = 0; i < 3; ++i) {
        pseudo[i] = (rho / gam) * state_rsw[i];
        pseudo[i + 3] = ((gam / rho) * state_rsw[i + 3]) - ((esin / gam) * state_rsw[i]);
    }
}

FfStatus ff_eo_plan(const FfOrbit *orbit, ff_real theta0_rad, ff_real thetaf_rad,
                    const ff_real xi0_rsw[FF_STATE_DIM], const ff_real xif_rsw[FF_STATE_DIM],
                    int nodes, FfEoPlan *plan, FfEoWork *work)
{
    FfStatus status = FF_OK;
    ff_real s0 = FF_R(0.0);
    ff_real c0 = FF_R(0.0);
    ff_real sf = FF_R(0.0);
    ff_real cf = FF_R(0.0);
    ff_real m0_p = FF_R(0.0);
    ff_real k0 = FF_R(0.0);
    ff_real omega_f;
    ff_real pseudo[FF_STATE_DIM];
    ff_real af[FF_STATE_DIM];
    ff_real ck[FF_STATE_DIM];
    ff_real c_mat[FF_MAT6_LEN];
    ff_real d_scale[FF_STATE_DIM];
    ff_real s_eq[FF_MAT6_LEN];
    ff_real b_eq[FF_STATE_DIM];
    ff_real y[FF_STATE_DIM];
    ff_real cond = FF_R(0.0);
    ff_real gam6;
    ff_real gam3;
    ff_real acc;
    int i;
    int j;

    status = ff_eo_check_plan_args(orbit, theta0_rad, thetaf_rad, xi0_rsw, xif_rsw, nodes,
                                   plan, work);
    if (plan != NULL) {
        ff_eo_zero_plan(plan);
    } else {
        /* nothing to zero */
    }

    if (status == FF_OK) {
        plan->orbit = *orbit;
        plan->theta0_rad = theta0_rad;
        plan->thetaf_rad = thetaf_rad;
        plan->nodes = nodes;
        for (i = 0; i < FF_STATE_DIM; ++i) {
            plan->xi0_rsw[i] = xi0_rsw[i];
            plan->xif_rsw[i] = xif_rsw[i];
        }
        /* M(theta0) split, sin/cos of theta0 */
        ff_int_mean_from_true(orbit->ecc, orbit->eta, theta0_rad, &m0_p, &k0, &s0, &c0);
        plan->mean0_principal_rad = m0_p;
        plan->mean0_rev = k0;
        omega_f = ff_th_omega_kernel(orbit->ecc, orbit->eta, thetaf_rad, theta0_rad, &sf, &cf);
        plan->ecc_anom0_rad = ff_eo_ecc_anom(orbit->ecc, orbit->eta, theta0_rad);
        plan->ecc_anomf_rad = ff_eo_ecc_anom(orbit->ecc, orbit->eta, thetaf_rad);

        /* a0 = Phi~0^-1 xi~0 (Omega(theta0) = 0), af = Phi~f^-1 xi~f, K~ = af - a0 (eq. 30) */
        ff_eo_to_pseudo(orbit, s0, c0, xi0_rsw, pseudo);
        ff_eo_phi_inv_apply(orbit->ecc, s0, c0, FF_R(0.0), pseudo, plan->a0);
        ff_eo_to_pseudo(orbit, sf, cf, xif_rsw, pseudo);
        ff_eo_phi_inv_apply(orbit->ecc, sf, cf, omega_f, pseudo, af);
        for (i = 0; i < FF_STATE_DIM; ++i) {
            plan->k[i] = af[i] - plan->a0[i];
        }

        /* S~f (eq. 29) */
        ff_th_s_kernel(orbit->ecc, orbit->eta, plan->ecc_anom0_rad, plan->ecc_anomf_rad, nodes,
                       plan->s_f);

        /* C~ K~ */
        status = ff_th_c(orbit->ecc, c_mat);
    } else {
        /* argument error: plan zeroed */
    }

    if (status == FF_OK) {
        ff_int_mat6_vec(c_mat, plan->k, ck);
        /* symmetric diagonal equilibration D^-1/2 S~f D^-1/2, D = diag(S~f) */
        for (i = 0; i < FF_STATE_DIM; ++i) {
            acc = plan->s_f[(i * FF_STATE_DIM) + i];
            if ((ff_is_finite(acc) == 0) || (acc <= FF_R(0.0))) {
                status = FF_ERR_SINGULAR;
                d_scale[i] = FF_R(0.0);
            } else {
                d_scale[i] = FF_R(1.0) / FF_SQRT(acc);
            }
        }
    } else {
        /* earlier error reported */
    }

    if (status == FF_OK) {
        for (i = 0; i < FF_STATE_DIM; ++i) {
            for (j = 0; j < FF_STATE_DIM; ++j) {
                s_eq[(i * FF_STATE_DIM) + j] =
                    d_scale[i] * plan->s_f[(i * FF_STATE_DIM) + j] * d_scale[j];
            }
            b_eq[i] = d_scale[i] * ck[i];
        }
        status = ff_lu_solve(FF_STATE_DIM, s_eq, b_eq, y, &cond, work->lu, work->perm,
                             work->tmp, work->tmp2);
    } else {
        /* earlier error reported */
    }

    if (status == FF_OK) {
        gam3 = orbit->gamma_s05 * orbit->gamma_s05 * orbit->gamma_s05;
        gam6 = gam3 * gam3;
        acc = FF_R(0.0);
        for (i = 0; i < FF_STATE_DIM; ++i) {
            plan->sf_inv_ck[i] = d_scale[i] * y[i];
            plan->lambda0[i] = -plan->sf_inv_ck[i] / gam6;
            plan->thrust_coef[i] = -gam3 * plan->lambda0[i];
            acc += ck[i] * plan->sf_inv_ck[i];
        }
        /* J = (C~K~)^T S~f^-1 (C~K~) / (2 Gamma^6) (eq. 31) */
        plan->cost_j = acc / (FF_R(2.0) * gam6);
        plan->cond_estimate = cond;
        plan->valid_marker = FF_EO_PLAN_VALID_MARKER;
    } else if (plan != NULL) {
        ff_eo_zero_plan(plan);
        if (status == FF_ERR_ILL_CONDITIONED) {
            /* documented: the estimate that caused the refusal is kept */
            plan->cond_estimate = cond;
        } else {
            /* every field zero */
        }
    } else {
        /* no plan to zero */
    }
    return status;
}

/** Check a plan and an evaluation angle in [theta0, thetaf]. */
static FfStatus ff_eo_check_eval(const FfEoPlan *plan, ff_real theta_rad)
{
    FfStatus status = FF_OK;
    if (plan->valid_marker != FF_EO_PLAN_VALID_MARKER) {
        status = FF_ERR_NOT_INITIALISED;
    } else {
        status = ff_orbit_check(&plan->orbit);
    }
    if (status == FF_OK) {
        if (ff_is_finite(theta_rad) == 0) {
            status = FF_ERR_NOT_FINITE;
        } else if ((theta_rad < plan->theta0_rad) || (theta_rad > plan->thetaf_rad)) {
            status = FF_ERR_OUT_OF_RANGE;
        } else {
            status = FF_OK;
        }
    } else {
        /* plan error reported */
    }
    return status;
}

/** T = Phi~_A (-Gamma^3 Lambda~0) / rho^3 from sin/cos theta and Omega (eq. 25). */
static void ff_eo_thrust_kernel(const FfEoPlan *plan, ff_real sth, ff_real cth, ff_real om,
                                ff_real thrust_rsw[3])
{
    const ff_real ecc = plan->orbit.ecc;
    const ff_real *g = plan->thrust_coef;
    ff_real rho = FF_R(1.0) + (ecc * cth);
    ff_real s = rho * sth;
    ff_real c = rho * cth;
    ff_real inv_rho = FF_R(1.0) / rho;
    ff_real inv_rho3 = inv_rho * inv_rho * inv_rho;
    /* rows 1-3 of eq. (16) */
    ff_real tx = (-c * g[1]) - (s * g[3]) + (((FF_R(3.0) * ecc * s * om) - FF_R(2.0)) * g[4]);
    ff_real ty = g[0] + ((s * (FF_R(1.0) + inv_rho)) * g[1]) -
                 ((c * (FF_R(1.0) + inv_rho)) * g[3]) + ((FF_R(3.0) * rho * rho * om) * g[4]);
    ff_real tz = (cth * g[2]) + (sth * g[5]);
    thrust_rsw[0] = tx * inv_rho3;
    thrust_rsw[1] = ty * inv_rho3;
    thrust_rsw[2] = tz * inv_rho3;
}

FfStatus ff_eo_thrust(const FfEoPlan *plan, ff_real theta_rad, ff_real thrust_rsw[3])
{
    FfStatus status = FF_OK;
    ff_real m_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_real sth = FF_R(0.0);
    ff_real cth = FF_R(0.0);
    ff_real eta;
    ff_real om;

    if ((plan == NULL) || (thrust_rsw == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_eo_check_eval(plan, theta_rad);
    }
    if (status == FF_OK) {
        eta = plan->orbit.eta;
        ff_int_mean_from_true(plan->orbit.ecc, eta, theta_rad, &m_p, &k, &sth, &cth);
        om = ((m_p - plan->mean0_principal_rad) + ((k - plan->mean0_rev) * FF_TWO_PI)) /
             (eta * eta * eta);
        ff_eo_thrust_kernel(plan, sth, cth, om, thrust_rsw);
    } else if (thrust_rsw != NULL) {
        thrust_rsw[0] = FF_R(0.0);
        thrust_rsw[1] = FF_R(0.0);
        thrust_rsw[2] = FF_R(0.0);
    } else {
        /* no output to zero */
    }
    return status;
}

FfStatus ff_eo_state(const FfEoPlan *plan, ff_real theta_rad, ff_real state_rsw[FF_STATE_DIM])
{
    FfStatus status = FF_OK;
    ff_real s_th[FF_MAT6_LEN];
    ff_real c_inv[FF_MAT6_LEN];
    ff_real phi[FF_MAT6_LEN];
    ff_real tmp[FF_STATE_DIM];
    ff_real coef[FF_STATE_DIM];
    ff_real pseudo[FF_STATE_DIM];
    ff_real sth = FF_R(0.0);
    ff_real cth = FF_R(0.0);
    ff_real e_anom;
    ff_real om;
    ff_real rho;
    ff_real gam;
    ff_real esin;
    int i;

    if ((plan == NULL) || (state_rsw == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_eo_check_eval(plan, theta_rad);
    }
    if (status == FF_OK) {
        /* S~(theta) with the plan's nodes; at thetaf this is bit-identical to S~f */
        if (theta_rad == plan->thetaf_rad) {
            e_anom = plan->ecc_anomf_rad;
        } else {
            e_anom = ff_eo_ecc_anom(plan->orbit.ecc, plan->orbit.eta, theta_rad);
        }
        ff_th_s_kernel(plan->orbit.ecc, plan->orbit.eta, plan->ecc_anom0_rad, e_anom,
                       plan->nodes, s_th);
        /* xi~ = Phi~ (a0 + C~^-1 S~(theta) S~f^-1 C~ K~) (eq. 32) */
        ff_int_mat6_vec(s_th, plan->sf_inv_ck, tmp);
        ff_th_c_inv_kernel(plan->orbit.ecc, c_inv);
        ff_int_mat6_vec(c_inv, tmp, coef);
        for (i = 0; i < FF_STATE_DIM; ++i) {
            coef[i] += plan->a0[i];
        }
        om = ff_th_omega_kernel(plan->orbit.ecc, plan->orbit.eta, theta_rad, plan->theta0_rad,
                                &sth, &cth);
        ff_th_phi_kernel(plan->orbit.ecc, sth, cth, om, phi);
        ff_int_mat6_vec(phi, coef, pseudo);
        /* eq. (6) / errata of eq. (32): v = (e sin th/Gamma) r~ + (rho/Gamma) r~' */
        rho = FF_R(1.0) + (plan->orbit.ecc * cth);
        gam = plan->orbit.gamma_s05;
        esin = plan->orbit.ecc * sth;
        for (i = 0; i < 3; ++i) {
            state_rsw[i] = (gam / rho) * pseudo[i];
            state_rsw[i + 3] = ((esin / gam) * pseudo[i]) + ((rho / gam) * pseudo[i + 3]);
        }
    } else {
        ff_int_zero(state_rsw, FF_STATE_DIM);
    }
    return status;
}

FfStatus ff_eo_delta_v(const FfEoPlan *plan, int nodes, ff_real *delta_v_m_s)
{
    FfStatus status = FF_OK;
    ff_real ecc;
    ff_real eta;
    ff_real e0;
    ff_real h;
    ff_real half_h;
    ff_real sin_e0;
    ff_real one_m_e2;
    ff_real gam2;
    ff_real total = FF_R(0.0);
    ff_real part;
    ff_real d_e;
    ff_real se;
    ff_real ce;
    ff_real q;
    ff_real rho;
    ff_real sth;
    ff_real cth;
    ff_real om;
    ff_real t[3];
    ff_real xg;
    ff_real wg;
    int panels;
    int p;
    int i;

    if (delta_v_m_s != NULL) {
        *delta_v_m_s = FF_R(0.0);
    } else {
        /* reported below */
    }
    if ((plan == NULL) || (delta_v_m_s == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_eo_check_eval(plan, plan->theta0_rad);
    }
    if (status == FF_OK) {
        status = ff_int_check_nodes(nodes);
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        ecc = plan->orbit.ecc;
        eta = plan->orbit.eta;
        one_m_e2 = (FF_R(1.0) - ecc) * (FF_R(1.0) + ecc);
        gam2 = plan->orbit.gamma_s05 * plan->orbit.gamma_s05;
        e0 = plan->ecc_anom0_rad;
        sin_e0 = FF_SIN(e0);
        panels = ff_int_panels(nodes, plan->ecc_anomf_rad - e0);
        h = (plan->ecc_anomf_rad - e0) / (ff_real)panels;
        half_h = FF_R(0.5) * h;
        for (p = 0; (p < FF_MAX_QUAD_PANELS) && (p < panels); ++p) {
            part = FF_R(0.0);
            for (i = 0; i < FF_GL_ORDER; ++i) {
                ff_th_gl_node(i, &xg, &wg);
                d_e = (h * ((ff_real)p + FF_R(0.5))) + (half_h * xg);
                se = FF_SIN(e0 + d_e);
                ce = FF_COS(e0 + d_e);
                q = FF_R(1.0) - (ecc * ce);
                rho = one_m_e2 / q;
                cth = (ce - ecc) / q;
                sth = (eta * se) / q;
                om = (d_e - (ecc * (se - sin_e0))) / (eta * eta * eta);
                ff_eo_thrust_kernel(plan, sth, cth, om, t);
                /* |T| dt = |T| Gamma^2/rho^2 dtheta, dtheta = eta/q dE */
                part += wg * FF_SQRT((t[0] * t[0]) + (t[1] * t[1]) + (t[2] * t[2])) *
                        ((gam2 / (rho * rho)) * (eta / q));
            }
            total += part;
        }
        *delta_v_m_s = half_h * total;
    } else {
        /* delta-v stays 0 */
    }
    return status;
}

/**
 * @file ff_eo_eval.c
 * @brief The evaluations of an energy-optimal plan (ff_eo.h; the plan is made in ff_eo.c):
 *        the thrust T(theta) (eq. 25), the planned state xi(theta) (eq. 32) and the
 *        delta-v of the arc.
 *
 * Planned state (ff_eo_state): eq. (32) integrated from the NEARER boundary, split at the
 * midpoint of E, each half in the element basis of its own end (Omega from theta0 or thetaf):
 *   E <= (E0 + Ef)/2: xi~ = Phi~(theta; theta0) [a0    + Gamma^3 N0 C~^-1 v(theta0 -> theta)],
 *   otherwise:        xi~ = Phi~(theta; thetaf) [af_end - Gamma^3 Nf C~^-1 v(theta -> thetaf)],
 * v = integral of Phi~_A^T (Phi~_A thrust_coef) / rho^6 with Omega from theta_m (the very
 * thrust that ff_eo_thrust() returns, integrated as a vector), N0/Nf the shift of the Omega
 * origin from theta_m to theta0/thetaf. Anchoring each half at its own end keeps the plan's
 * cond*eps rounding of the thrust coefficients from being carried through the free motion
 * of the whole arc (docs/quadrature.md, "Accuracy of the planned state").
 *
 * The state's costate integral and the delta-v run the one composite Gauss-Legendre rule in
 * E of ff_quad.h.
 */
#include <stddef.h>

#include "ffcore/ff_eo.h"
#include "ff_anomaly.h"
#include "ff_check.h"
#include "ff_eo_eval.h"
#include "ff_mat6.h"
#include "ff_math.h"
#include "ff_quad.h"
#include "ff_th_kernel.h"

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

/** T = Phi~_A(theta; theta_m) thrust_coef / rho^3 from sin/cos theta and Omega from theta_m (eq. 25). */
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
        om = ((m_p - plan->meanm_principal_rad) + ((k - plan->meanm_rev) * FF_TWO_PI)) /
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

/**
 * v = integral from E_lo to E_hi of Phi~_A^T (Phi~_A lam) / rho^6 dtheta, Omega measured
 * from E_ref, by the rule of ff_quad.h. This is S~ lam integrated as a vector: Phi~_A lam
 * (the costate, ~ the thrust) is formed at each node first, so the entries of S~ (up to
 * 1/rho^6 ~ 1e6 at e = 0.9) never multiply lam and cancel. E_hi <= E_lo gives exactly 0
 * without evaluating a node.
 */
static void ff_eo_costate_integral(ff_real ecc, ff_real eta, ff_real e_lo, ff_real e_hi,
                                   ff_real e_ref, int nodes, const ff_real lam[FF_STATE_DIM],
                                   ff_real v[FF_STATE_DIM])
{
    FfQuad qd;
    FfQuadNode nd;
    FfQuadSum sum;
    FfThPhiA a;
    ff_real acc[FF_QUAD_SUM_LEN(FF_STATE_DIM)];
    ff_real ux;
    ff_real uy;
    ff_real uz;
    int p;
    int i;

    if (e_hi > e_lo) {
        ff_quad_begin(&qd, ecc, eta, e_lo, e_hi, e_ref, nodes);
        ff_quad_sum_init(&sum, FF_STATE_DIM, acc);
        for (p = 0; (p < FF_MAX_QUAD_PANELS) && (p < qd.panels); ++p) {
            for (i = 0; i < FF_GL_ORDER; ++i) {
                ff_quad_node(&qd, p, i, &nd);
                ff_th_phi_a_rows(ecc, &nd, &a);
                /* u = Phi~_A lam (weighted), then Phi~_A^T u */
                ux = nd.w_rho6 * ((a.a12 * lam[1]) + (a.a14 * lam[3]) + (a.a15 * lam[4]));
                uy = nd.w_rho6 * (lam[0] + (a.a22 * lam[1]) + (a.a24 * lam[3]) + (a.a25 * lam[4]));
                uz = nd.w_rho6 * ((nd.cos_th * lam[2]) + (nd.sin_th * lam[5]));
                ff_quad_add(&sum, 0, uy);
                ff_quad_add(&sum, 1, (a.a12 * ux) + (a.a22 * uy));
                ff_quad_add(&sum, 2, nd.cos_th * uz);
                ff_quad_add(&sum, 3, (a.a14 * ux) + (a.a24 * uy));
                ff_quad_add(&sum, 4, (a.a15 * ux) + (a.a25 * uy));
                ff_quad_add(&sum, 5, nd.sin_th * uz);
            }
            ff_quad_fold(&sum);
        }
        ff_quad_end_rho6(&qd, &sum, v);
    } else {
        /* an empty span (the state at its own anchor) needs no quadrature */
        ff_int_zero(v, FF_STATE_DIM);
    }
}

/** The anomalies of an evaluation angle theta of the planned state. */
typedef struct {
    ff_real sin_th; /* sin(theta) */
    ff_real cos_th; /* cos(theta) */
    ff_real rho;    /* 1 + e cos(theta) */
    ff_real e_rad;  /* unwrapped E (the plan's own at theta0 and thetaf) */
    ff_real m_p;    /* principal part of M(theta) */
    ff_real rev;    /* revolution index of M(theta) */
} FfEoAt;

/** sin/cos theta, unwrapped E and M(theta) from one reduction of a checked theta. */
static void ff_eo_state_at(const FfEoPlan *plan, ff_real theta_rad, FfEoAt *at)
{
    const ff_real ecc = plan->orbit.ecc;
    const ff_real eta = plan->orbit.eta;
    ff_real th_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_real e_anom;
    ff_int_reduce(theta_rad, &th_p, &k);
    at->sin_th = FF_SIN(th_p);
    at->cos_th = FF_COS(th_p);
    at->rho = FF_R(1.0) + (ecc * at->cos_th);
    e_anom = ff_int_ecc_from_true_principal(ecc, eta, at->sin_th, at->cos_th);
    at->m_p = e_anom - (ecc * ((eta * at->sin_th) / at->rho));
    at->rev = k;
    e_anom += k * FF_TWO_PI;
    if (theta_rad == plan->theta0_rad) {
        e_anom = plan->ecc_anom0_rad;
    } else if (theta_rad == plan->thetaf_rad) {
        e_anom = plan->ecc_anomf_rad;
    } else {
        /* E from the reduction above */
    }
    at->e_rad = e_anom;
}

/**
 * Planned state at a checked theta in [theta0, thetaf] (the body of ff_eo_state()):
 * half FF_EO_HALF_AUTO integrates from the nearer end (E split at (E0 + Ef)/2), FIRST
 * from theta0 and SECOND from thetaf whatever theta (used by the self-check of ff_eo_plan()).
 */
void ff_eo_state_eval(const FfEoPlan *plan, ff_real theta_rad, int half,
                      ff_real state_rsw[FF_STATE_DIM])
{
    const ff_real ecc = plan->orbit.ecc;
    const ff_real eta = plan->orbit.eta;
    const ff_real gam = plan->orbit.gamma_s05;
    const ff_real gam3 = gam * gam * gam;
    const ff_real inv_eta3 = FF_R(1.0) / (eta * eta * eta);
    /* split at the midpoint of E: each half is anchored at its own boundary state */
    const ff_real e_split =
        plan->ecc_anom0_rad + (FF_R(0.5) * (plan->ecc_anomf_rad - plan->ecc_anom0_rad));
    FfEoAt at;
    ff_real c_inv[FF_MAT6_LEN];
    ff_real phi[FF_MAT6_LEN];
    ff_real v[FF_STATE_DIM];
    ff_real tmp[FF_STATE_DIM];
    ff_real loc[FF_STATE_DIM];
    ff_real pseudo[FF_STATE_DIM];
    ff_real om;
    ff_real d_om;
    ff_real sgn;
    ff_real esin;
    const ff_real *anchor;
    int use_first;
    int i;

    ff_eo_state_at(plan, theta_rad, &at);
    ff_th_c_inv_kernel(ecc, c_inv);
    if (half == FF_EO_HALF_FIRST) {
        use_first = 1;
    } else if (half == FF_EO_HALF_SECOND) {
        use_first = 0;
    } else if (at.e_rad <= e_split) {
        use_first = 1; /* FF_EO_HALF_AUTO: the half of the nearer anchor */
    } else {
        use_first = 0;
    }
    if (use_first != 0) {
        /* first half, eq. (32) from theta0: xi~ = Phi~(theta; theta0) [a0 + Gamma^3 N0 C~^-1 v],
           v = int_theta0^theta Phi~_A^T (Phi~_A thrust_coef) / rho^6 (Omega from theta_m),
           N0 = N(Omega(theta0; theta_m)) carries the element change to Omega from theta0 */
        ff_eo_costate_integral(ecc, eta, plan->ecc_anom0_rad, at.e_rad, plan->ecc_anomm_rad,
                               plan->nodes, plan->thrust_coef, v);
        d_om = ((plan->mean0_principal_rad - plan->meanm_principal_rad) +
                ((plan->mean0_rev - plan->meanm_rev) * FF_TWO_PI)) * inv_eta3;
        anchor = plan->a0;
        sgn = FF_R(1.0);
        om = ((at.m_p - plan->mean0_principal_rad) + ((at.rev - plan->mean0_rev) * FF_TWO_PI)) *
             inv_eta3;
    } else {
        /* second half, eq. (32) run back from thetaf:
           xi~ = Phi~(theta; thetaf) [af_end - Gamma^3 Nf C~^-1 int_theta^thetaf (...)] */
        ff_eo_costate_integral(ecc, eta, at.e_rad, plan->ecc_anomf_rad, plan->ecc_anomm_rad,
                               plan->nodes, plan->thrust_coef, v);
        d_om = ((plan->meanf_principal_rad - plan->meanm_principal_rad) +
                ((plan->meanf_rev - plan->meanm_rev) * FF_TWO_PI)) * inv_eta3;
        anchor = plan->af_end;
        sgn = FF_R(-1.0);
        om = ((at.m_p - plan->meanf_principal_rad) + ((at.rev - plan->meanf_rev) * FF_TWO_PI)) *
             inv_eta3;
    }
    /* element change in the Omega-from-theta_m basis: Gamma^6 C~^-1 S nu = -Gamma^3 C~^-1 v */
    ff_int_mat6_vec(c_inv, v, tmp);
    /* N = I + d_om (3 e1 - 3e e4) e5^T: Phi~(.; theta_m) = Phi~(.; theta_ref) N */
    tmp[0] += FF_R(3.0) * d_om * tmp[4];
    tmp[3] -= FF_R(3.0) * ecc * d_om * tmp[4];
    for (i = 0; i < FF_STATE_DIM; ++i) {
        loc[i] = anchor[i] + (sgn * gam3 * tmp[i]);
    }
    ff_th_phi_kernel(ecc, at.sin_th, at.cos_th, om, phi);
    ff_int_mat6_vec(phi, loc, pseudo);
    /* eq. (6) / errata of eq. (32): v = (e sin th/Gamma) r~ + (rho/Gamma) r~' */
    esin = ecc * at.sin_th;
    for (i = 0; i < 3; ++i) {
        state_rsw[i] = (gam / at.rho) * pseudo[i];
        state_rsw[i + 3] = ((esin / gam) * pseudo[i]) + ((at.rho / gam) * pseudo[i + 3]);
    }
}

FfStatus ff_eo_state(const FfEoPlan *plan, ff_real theta_rad, ff_real state_rsw[FF_STATE_DIM])
{
    FfStatus status = FF_OK;
    if ((plan == NULL) || (state_rsw == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_eo_check_eval(plan, theta_rad);
    }
    if (status == FF_OK) {
        ff_eo_state_eval(plan, theta_rad, FF_EO_HALF_AUTO, state_rsw);
        /* a valid plan's trajectory may overflow between its (finite) ends */
        status = ff_int_check_result(state_rsw, FF_STATE_DIM);
    } else if (state_rsw != NULL) {
        ff_int_zero(state_rsw, FF_STATE_DIM);
    } else {
        /* no output to zero */
    }
    return status;
}

/**
 * Delta-v of a checked plan: integral of |T| dt = |T| Gamma^2 / rho^2 dtheta, dtheta = eta / q dE,
 * by the rule of ff_quad.h in dE from E0 to Ef (Omega from E_m, as the plan's thrust_coef).
 */
static ff_real ff_eo_delta_v_integral(const FfEoPlan *plan, int nodes)
{
    const ff_real eta = plan->orbit.eta;
    const ff_real gam2 = plan->orbit.gamma_s05 * plan->orbit.gamma_s05;
    FfQuad qd;
    FfQuadNode nd;
    FfQuadSum sum;
    ff_real acc[FF_QUAD_SUM_LEN(1)];
    ff_real t[3];
    ff_real dv[1] = {FF_R(0.0)};
    int p;
    int i;

    ff_quad_begin(&qd, plan->orbit.ecc, eta, plan->ecc_anom0_rad, plan->ecc_anomf_rad,
                  plan->ecc_anomm_rad, nodes);
    ff_quad_sum_init(&sum, 1, acc);
    for (p = 0; (p < FF_MAX_QUAD_PANELS) && (p < qd.panels); ++p) {
        for (i = 0; i < FF_GL_ORDER; ++i) {
            ff_quad_node(&qd, p, i, &nd);
            ff_eo_thrust_kernel(plan, nd.sin_th, nd.cos_th, nd.omega, t);
            ff_quad_add(&sum, 0, nd.w_gl * FF_SQRT((t[0] * t[0]) + (t[1] * t[1]) + (t[2] * t[2])) *
                                     ((gam2 / (nd.rho * nd.rho)) * (eta / nd.q)));
        }
        ff_quad_fold(&sum);
    }
    ff_quad_end_de(&qd, &sum, dv);
    return dv[0];
}

FfStatus ff_eo_delta_v(const FfEoPlan *plan, int nodes, ff_real *delta_v_m_s)
{
    FfStatus status = FF_OK;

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
        *delta_v_m_s = ff_eo_delta_v_integral(plan, nodes);
        if (ff_is_finite(*delta_v_m_s) == 0) {
            /* finite plan, overflowing integral of |T| */
            status = FF_ERR_NOT_FINITE;
            *delta_v_m_s = FF_R(0.0);
        } else {
            /* finite delta-v */
        }
    } else {
        /* delta-v stays 0 */
    }
    return status;
}

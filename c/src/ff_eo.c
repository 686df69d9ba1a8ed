/**
 * @file ff_eo.c
 * @brief Closed-form energy-optimal reconfiguration (ff_eo.h), Cho, Park &
 *        Choi (2008) eqs. 25-32, solved in the local basis of the arc midpoint.
 *
 * Paper basis (Omega from theta0): K~ = Phi~f^-1 xi~f - Phi~0^-1 xi~0 (eq. 30,
 * Phi~^-1 = C~^-1 Psi~^T), S~f (eq. 29), Lambda~0 = -S~f^-1 C~ K~ / Gamma^6 (eq. 28),
 * J = (C~ K~)^T S~f^-1 (C~ K~) / (2 Gamma^6) (eq. 31).
 *
 * Local basis: with theta_m = (theta0 + thetaf)/2 and M = Phi~^-1(theta_m; theta0),
 * Phi~_A(theta; theta0) M = Phi~_A(theta; theta_m) Mm where Mm = Phi~^-1(theta_m; theta_m)
 * (Omega from theta_m: Phi~(.; theta0) = Phi~(.; theta_m) N, N = I + dOm (3 e1 - 3e e4) e5^T,
 * dOm = Omega(theta_m; theta0), so M = N^-1 Mm). Then S~f = M^-T S' M^-1 with
 * S' = integral of (Phi~_A Mm)^T (Phi~_A Mm) / rho^6, and with Lambda~0 = M mu:
 *   S' mu = -M^T C~ K~ / Gamma^6 = -G^-1 K' / Gamma^6,
 *   K' = M^-1 K~ = STM(theta_m <- thetaf) xi~f - STM(theta_m <- theta0) xi~0,
 *   G = M^-1 C~^-1 M^-T = Phi~ C~^-1 Phi~^T = [[0, -I], [I, L]], L = [[0,-2,0],[2,0,0],[0,0,0]]
 * (G is the same constant integer matrix for every theta and e: C~ is the
 * invariant of the Hamiltonian flow, checked in tests/c/test_eo.c), and
 *   J = (G^-1 K')^T S'^-1 (G^-1 K') / (2 Gamma^6).
 *
 * Phi~, Psi~, C~^-1 and Mm are block diagonal in in-plane {x,y,x',y'} = {0,1,3,4}
 * and out-of-plane {z,z'} = {2,5}; the quadrature uses that structure.
 *
 * S' runs the one composite Gauss-Legendre rule in E of ff_quad.h. ff_eo_plan() is a
 * sequence of stages: argument checks, boundary data (K~), solve (S' and the basis choice),
 * coefficients (J, Lambda~0, thrust), finish (self-check and refusals). The evaluations of a
 * plan (thrust, planned state, delta-v) are in ff_eo_eval.c.
 */
#include <stddef.h>

#include "ffcore/ff_eo.h"
#include "ff_anomaly.h"
#include "ff_check.h"
#include "ff_eo_eval.h"
#include "ff_lu.h"
#include "ff_mat6.h"
#include "ff_math.h"
#include "ff_quad.h"
#include "ff_th_kernel.h"

/** Larger of two reals (a if b is NaN). */
static ff_real ff_max(ff_real a, ff_real b)
{
    return (b > a) ? b : a;
}

/** Zero every field of a plan (valid_marker 0). */
static void ff_eo_zero_plan(FfEoPlan *plan)
{
    int i;
    ff_int_zero_orbit(&plan->orbit);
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
        plan->a0_mid[i] = FF_R(0.0);
        plan->mu_local[i] = FF_R(0.0);
        plan->af_end[i] = FF_R(0.0);
    }
    ff_int_zero(plan->s_f, FF_MAT6_LEN);
    ff_int_zero(plan->basis_m, FF_MAT6_LEN);
    ff_int_zero(plan->s_local, FF_MAT6_LEN);
    ff_int_zero(plan->state_map, FF_MAT6_LEN);
    plan->basis_kind = 0;
    plan->theta_m_rad = FF_R(0.0);
    plan->ecc_anomm_rad = FF_R(0.0);
    plan->meanm_principal_rad = FF_R(0.0);
    plan->meanm_rev = FF_R(0.0);
    plan->meanf_principal_rad = FF_R(0.0);
    plan->meanf_rev = FF_R(0.0);
    plan->cost_j = FF_R(0.0);
    plan->cond_estimate = FF_R(0.0);
    plan->miss_rel = FF_R(0.0);
    plan->ecc_anom0_rad = FF_R(0.0);
    plan->ecc_anomf_rad = FF_R(0.0);
    plan->mean0_principal_rad = FF_R(0.0);
    plan->mean0_rev = FF_R(0.0);
    plan->valid_marker = 0u;
}

/** 1 if every computed real of a plan is finite (J, coefficients, matrices), else 0. */
static int ff_eo_plan_finite(const FfEoPlan *plan)
{
    int ok = ((ff_is_finite(plan->cost_j) != 0) && (ff_is_finite(plan->cond_estimate) != 0)) ? 1 : 0;
    const ff_real *const vecs[8] = {plan->k,           plan->lambda0,   plan->a0,
                                    plan->sf_inv_ck,   plan->thrust_coef, plan->a0_mid,
                                    plan->mu_local,    plan->af_end};
    const ff_real *const mats[4] = {plan->s_f, plan->basis_m, plan->s_local, plan->state_map};
    int i;
    for (i = 0; i < 8; ++i) {
        if (ff_all_finite(vecs[i], FF_STATE_DIM) == 0) {
            ok = 0;
        } else {
            /* vector finite */
        }
    }
    for (i = 0; i < 4; ++i) {
        if (ff_all_finite(mats[i], FF_MAT6_LEN) == 0) {
            ok = 0;
        } else {
            /* matrix finite */
        }
    }
    return ok;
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
    if ((status == FF_OK) && (orbit->ecc > FF_R(FF_EO_MAX_ECC))) {
        /* e -> 1: the element basis loses ~eps / (1 - e)^2 (ff_eo.h, FF_EO_MAX_ECC) */
        status = FF_ERR_ECC_RANGE;
    } else {
        /* eccentricity inside the planner's envelope, or earlier error */
    }
    if (status == FF_OK) {
        if ((ff_is_finite(theta0_rad) == 0) || (ff_is_finite(thetaf_rad) == 0) ||
            (ff_all_finite(xi0_rsw, FF_STATE_DIM) == 0) ||
            (ff_all_finite(xif_rsw, FF_STATE_DIM) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else if ((ff_int_check_angle(theta0_rad) != FF_OK) ||
                   (ff_int_check_angle(thetaf_rad) != FF_OK)) {
            status = FF_ERR_OUT_OF_RANGE;
        } else if (thetaf_rad <= theta0_rad) {
            status = FF_ERR_ANGLE_ORDER;
        } else if (((thetaf_rad - theta0_rad) > (FF_TWO_PI * (ff_real)FF_MAX_SPAN_REV)) ||
                   ((thetaf_rad - theta0_rad) < FF_R(FF_EO_MIN_SPAN_RAD))) {
            status = FF_ERR_SPAN_RANGE;
        } else {
            status = ff_int_check_nodes(nodes);
        }
    } else {
        /* pointer or orbit error reported */
    }
    return status;
}

/** Phi~^-1(theta; theta0) xi~ = C~^-1 (Psi~^T xi~) for checked arguments. */
static void ff_eo_phi_inv_apply(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                                const ff_real xi_pseudo[FF_STATE_DIM], ff_real out[FF_STATE_DIM])
{
    ff_real psi[FF_MAT6_LEN];
    ff_real c_inv[FF_MAT6_LEN];
    ff_real tmp[FF_STATE_DIM];
    ff_th_psi_kernel(ecc, sin_th, cos_th, omega, psi);
    ff_th_c_inv_kernel(ecc, c_inv);
    ff_int_mat6_tvec(psi, xi_pseudo, tmp);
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

/**
 * S' = integral from E0 to E1 of (Phi~_A(theta; theta_m) Mm)^T (Phi~_A Mm) / rho^6 dtheta
 * by the rule of ff_quad.h (the rule of ff_th_s_kernel(), Omega measured from E_m).
 * At each node the local basis rows U = Phi~_A Mm use the block structure:
 * 24 multiplies in-plane (2x4 by 4x4, Phi~_A row 1 has a zero), 4 out-of-plane.
 */
static void ff_eo_s_local_kernel(ff_real ecc, ff_real eta, ff_real e0_rad, ff_real e1_rad,
                                 ff_real em_rad, int nodes, const ff_real mb[FF_MAT6_LEN],
                                 ff_real s[FF_MAT6_LEN])
{
    static const int ip[4] = {0, 1, 3, 4};
    FfQuad qd;
    FfQuadNode nd;
    FfQuadSum sum;
    FfThPhiA a;
    ff_real m0[4];
    ff_real m1[4];
    ff_real m3[4];
    ff_real m4[4];
    ff_real m22 = mb[14];
    ff_real m25 = mb[17];
    ff_real m52 = mb[32];
    ff_real m55 = mb[35];
    ff_real acc[FF_QUAD_SUM_LEN(FF_QUAD_MAX_VALUES)];
    ff_real ux[4];
    ff_real uy[4];
    ff_real uz2;
    ff_real uz5;
    ff_real w;
    int j;
    int p;
    int i;

    for (j = 0; j < 4; ++j) {
        m0[j] = mb[ip[j]];
        m1[j] = mb[FF_STATE_DIM + ip[j]];
        m3[j] = mb[(3 * FF_STATE_DIM) + ip[j]];
        m4[j] = mb[(4 * FF_STATE_DIM) + ip[j]];
    }
    ff_quad_begin(&qd, ecc, eta, e0_rad, e1_rad, em_rad, nodes);
    ff_quad_sum_init(&sum, FF_QUAD_MAX_VALUES, acc);
    for (p = 0; (p < FF_MAX_QUAD_PANELS) && (p < qd.panels); ++p) {
        for (i = 0; i < FF_GL_ORDER; ++i) {
            ff_quad_node(&qd, p, i, &nd);
            ff_th_phi_a_rows(ecc, &nd, &a);
            for (j = 0; j < 4; ++j) {
                ux[j] = (a.a12 * m1[j]) + (a.a14 * m3[j]) + (a.a15 * m4[j]);
                uy[j] = m0[j] + (a.a22 * m1[j]) + (a.a24 * m3[j]) + (a.a25 * m4[j]);
            }
            uz2 = (nd.cos_th * m22) + (nd.sin_th * m52);
            uz5 = (nd.cos_th * m25) + (nd.sin_th * m55);
            w = nd.w_rho6;
            ff_quad_add(&sum, 0, w * ((ux[0] * ux[0]) + (uy[0] * uy[0])));  /* S'11 */
            ff_quad_add(&sum, 1, w * ((ux[0] * ux[1]) + (uy[0] * uy[1])));  /* S'12 */
            ff_quad_add(&sum, 2, w * ((ux[0] * ux[2]) + (uy[0] * uy[2])));  /* S'14 */
            ff_quad_add(&sum, 3, w * ((ux[0] * ux[3]) + (uy[0] * uy[3])));  /* S'15 */
            ff_quad_add(&sum, 4, w * ((ux[1] * ux[1]) + (uy[1] * uy[1])));  /* S'22 */
            ff_quad_add(&sum, 5, w * ((ux[1] * ux[2]) + (uy[1] * uy[2])));  /* S'24 */
            ff_quad_add(&sum, 6, w * ((ux[1] * ux[3]) + (uy[1] * uy[3])));  /* S'25 */
            ff_quad_add(&sum, 7, w * (uz2 * uz2));                          /* S'33 */
            ff_quad_add(&sum, 8, w * (uz2 * uz5));                          /* S'36 */
            ff_quad_add(&sum, 9, w * ((ux[2] * ux[2]) + (uy[2] * uy[2])));  /* S'44 */
            ff_quad_add(&sum, 10, w * ((ux[2] * ux[3]) + (uy[2] * uy[3]))); /* S'45 */
            ff_quad_add(&sum, 11, w * ((ux[3] * ux[3]) + (uy[3] * uy[3]))); /* S'55 */
            ff_quad_add(&sum, 12, w * (uz5 * uz5));                         /* S'66 */
        }
        ff_quad_fold(&sum);
    }
    ff_quad_end_gramian(&qd, &sum, s);
}

/**
 * S~f = M^-T S' M^-1 with M^-1 = Phi~(theta_m; theta0) (block diagonal): the
 * upper triangle is formed and mirrored, the in-plane/out-of-plane cross blocks
 * are exact zeros (eq. 33).
 */
static void ff_eo_paper_gramian(const ff_real phi_m0[FF_MAT6_LEN],
                                const ff_real s_loc[FF_MAT6_LEN], ff_real s_f[FF_MAT6_LEN])
{
    ff_real tmp[FF_MAT6_LEN];
    ff_real acc;
    int i;
    int j;
    int k;
    int in_i;
    int in_j;
    ff_int_mat6_mul(s_loc, phi_m0, tmp);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        for (j = i; j < FF_STATE_DIM; ++j) {
            in_i = ((i == 2) || (i == 5)) ? 0 : 1;
            in_j = ((j == 2) || (j == 5)) ? 0 : 1;
            acc = FF_R(0.0);
            if (in_i == in_j) {
                for (k = 0; k < FF_STATE_DIM; ++k) {
                    acc += phi_m0[(k * FF_STATE_DIM) + i] * tmp[(k * FF_STATE_DIM) + j];
                }
            } else {
                /* cross block: zero by structure */
            }
            s_f[(i * FF_STATE_DIM) + j] = acc;
            s_f[(j * FF_STATE_DIM) + i] = acc;
        }
    }
}

/** One candidate basis B of the solve: Phi~_A(theta; theta_m) B are the columns. */
typedef struct {
    ff_real b[FF_MAT6_LEN];      /* B */
    ff_real b_inv[FF_MAT6_LEN];  /* B^-1 (closed form) */
    ff_real s[FF_MAT6_LEN];      /* S' in this basis */
    ff_real rhs[FF_STATE_DIM];   /* B^T C~ K_c = M^T C~ K~ */
    ff_real g[FF_STATE_DIM];     /* S'^-1 rhs = -Gamma^6 mu */
    ff_real cond;                /* condition estimate of the equilibrated S' */
    FfStatus status;             /* status of the solve */
} FfEoCandidate;

/**
 * Integrate S' in the basis cand->b, then solve S' g = B^T C~ K_c by the
 * equilibrated LU (D^-1/2 S' D^-1/2, D = diag S'), K_c in the centred
 * element basis (Omega from theta_m).
 */
static void ff_eo_solve_in_basis(const FfEoPlan *plan, const ff_real ck_c[FF_STATE_DIM],
                                 FfEoCandidate *cand, FfEoWork *work)
{
    ff_real d_scale[FF_STATE_DIM];
    ff_real s_eq[FF_MAT6_LEN];
    ff_real b_eq[FF_STATE_DIM];
    ff_real y[FF_STATE_DIM];
    ff_real acc;
    int i;
    int j;

    cand->status = FF_OK;
    cand->cond = FF_R(0.0);
    ff_eo_s_local_kernel(plan->orbit.ecc, plan->orbit.eta, plan->ecc_anom0_rad,
                         plan->ecc_anomf_rad, plan->ecc_anomm_rad, plan->nodes, cand->b,
                         cand->s);
    ff_int_mat6_tvec(cand->b, ck_c, cand->rhs);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        cand->g[i] = FF_R(0.0);
        acc = cand->s[(i * FF_STATE_DIM) + i];
        if ((ff_is_finite(acc) == 0) || (acc <= FF_R(0.0))) {
            cand->status = FF_ERR_SINGULAR;
            d_scale[i] = FF_R(0.0);
        } else {
            d_scale[i] = FF_R(1.0) / FF_SQRT(acc);
        }
    }
    if (cand->status == FF_OK) {
        for (i = 0; i < FF_STATE_DIM; ++i) {
            for (j = 0; j < FF_STATE_DIM; ++j) {
                s_eq[(i * FF_STATE_DIM) + j] =
                    d_scale[i] * cand->s[(i * FF_STATE_DIM) + j] * d_scale[j];
            }
            b_eq[i] = d_scale[i] * cand->rhs[i];
        }
        cand->status = ff_lu_solve(FF_STATE_DIM, s_eq, b_eq, y, &cand->cond, work->lu,
                                   work->perm, work->tmp, work->tmp2);
    } else {
        /* non-positive or non-finite diagonal: SINGULAR */
    }
    if (cand->status == FF_OK) {
        for (i = 0; i < FF_STATE_DIM; ++i) {
            cand->g[i] = d_scale[i] * y[i];
        }
    } else {
        /* g stays zero */
    }
}

/**
 * Self-check of a computed plan (ff_eo.h, FF_EO_MISS_REL): the planned thrust flown over
 * the WHOLE arc in closed form, from xi0 to thetaf (the half of eq. (32) anchored at xi0,
 * evaluated at thetaf) against xif, and back from xif to theta0 against xi0; and ff_eo_state()
 * at both ends. Returns the largest difference, positions relative to S_r = max |r_i| and
 * velocities relative to S_v = max |v_i| over xi0, xif and the state at the split theta_s
 * (E = (E0 + Ef)/2), with the floors S_r >= S_v / rate_max and S_v >= S_r rate_min
 * (rate_min/max the true-anomaly rates at apogee/perigee [rad/s]); 0 when every state is 0.
 * A non-finite difference gives a non-finite result (refused by the caller).
 */
static ff_real ff_eo_self_check(const FfEoPlan *plan)
{
    const ff_real ecc = plan->orbit.ecc;
    const ff_real eta3 = plan->orbit.eta * plan->orbit.eta * plan->orbit.eta;
    const ff_real rate_min = (plan->orbit.n_rad_s * ((FF_R(1.0) - ecc) * (FF_R(1.0) - ecc))) / eta3;
    const ff_real rate_max = (plan->orbit.n_rad_s * ((FF_R(1.0) + ecc) * (FF_R(1.0) + ecc))) / eta3;
    const ff_real e_split =
        plan->ecc_anom0_rad + (FF_R(0.5) * (plan->ecc_anomf_rad - plan->ecc_anom0_rad));
    ff_real xs[FF_STATE_DIM];
    ff_real xa[FF_STATE_DIM];
    ff_real xb[FF_STATE_DIM];
    ff_real x0[FF_STATE_DIM];
    ff_real xf[FF_STATE_DIM];
    const ff_real *const states[3] = {plan->xi0_rsw, plan->xif_rsw, xs};
    ff_real e_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_real theta_s;
    ff_real scale = FF_R(0.0);
    ff_real scale_v = FF_R(0.0);
    ff_real d_pos = FF_R(0.0);
    ff_real d_vel = FF_R(0.0);
    ff_real d;
    ff_real miss = FF_R(0.0);
    int i;
    int j;

    /* theta at the split of E: tan(theta/2) = sqrt((1+e)/(1-e)) tan(E/2), same revolution */
    ff_int_reduce(e_split, &e_p, &k);
    theta_s = (FF_R(2.0) * FF_ATAN2(FF_SQRT(FF_R(1.0) + ecc) * FF_SIN(FF_R(0.5) * e_p),
                                    FF_SQRT(FF_R(1.0) - ecc) * FF_COS(FF_R(0.5) * e_p))) +
              (k * FF_TWO_PI);
    if (theta_s < plan->theta0_rad) {
        theta_s = plan->theta0_rad;
    } else if (theta_s > plan->thetaf_rad) {
        theta_s = plan->thetaf_rad;
    } else {
        /* inside the arc */
    }
    ff_eo_state_eval(plan, theta_s, FF_EO_HALF_AUTO, xs);
    /* forward flight xi0 -> thetaf, backward flight xif -> theta0 (whole arc each) */
    ff_eo_state_eval(plan, plan->thetaf_rad, FF_EO_HALF_FIRST, xa);
    ff_eo_state_eval(plan, plan->theta0_rad, FF_EO_HALF_SECOND, xb);
    ff_eo_state_eval(plan, plan->theta0_rad, FF_EO_HALF_AUTO, x0);
    ff_eo_state_eval(plan, plan->thetaf_rad, FF_EO_HALF_AUTO, xf);
    for (j = 0; j < 3; ++j) {
        for (i = 0; i < 3; ++i) {
            scale = ff_max(scale, FF_FABS(states[j][i]));
            scale_v = ff_max(scale_v, FF_FABS(states[j][i + 3]));
        }
    }
    /* cross floors: neither scale is 0 unless every state is (a pure-position or
       pure-velocity problem is measured on the other group's scale) */
    scale = ff_max(scale, scale_v / rate_max);
    scale_v = ff_max(scale_v, scale * rate_min);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        d = ff_max(ff_max(FF_FABS(xa[i] - plan->xif_rsw[i]), FF_FABS(xb[i] - plan->xi0_rsw[i])),
                   ff_max(FF_FABS(x0[i] - plan->xi0_rsw[i]), FF_FABS(xf[i] - plan->xif_rsw[i])));
        if (ff_is_finite(d) == 0) {
            miss = d;
        } else if (i < 3) {
            d_pos = ff_max(d_pos, d);
        } else {
            d_vel = ff_max(d_vel, d);
        }
    }
    if (ff_is_finite(miss) == 0) {
        /* non-finite difference reported as is */
    } else if (scale > FF_R(0.0)) {
        miss = ff_max(d_pos / scale, d_vel / scale_v);
    } else {
        miss = FF_R(0.0);
    }
    return miss;
}

/** 1 if candidate a is usable and better conditioned than b (or b is unusable). */
static int ff_eo_better(const FfEoCandidate *a, const FfEoCandidate *b)
{
    int better = 0;
    if (a->status != FF_OK) {
        better = 0;
    } else if (b->status != FF_OK) {
        better = 1;
    } else {
        better = (a->cond < b->cond) ? 1 : 0;
    }
    return better;
}

/** What the stages of ff_eo_plan() hand on to each other (the plan holds the rest). */
typedef struct {
    FfEoCandidate cand[2]; /* the STM basis (0) and the element basis (1) */
    int use;               /* index of the candidate used */
    ff_real ck_c[FF_STATE_DIM]; /* C~ K_c, K_c = N K~ (Omega from theta_m) */
    ff_real sin_m;         /* sin(theta_m) */
    ff_real cos_m;         /* cos(theta_m) */
    ff_real d_om;          /* Omega(theta_m; theta0) */
    ff_real miss;          /* self-check miss (0 until it runs) */
    int neg_cost;          /* 1 if J < 0 beyond the rounding of its terms */
} FfEoPlanRun;

/**
 * Stage 1 of ff_eo_plan(), the boundary data: the arguments copied into the plan, the
 * anomalies of theta0, theta_m, thetaf, a0 = Phi~0^-1 xi~0, K~ (eq. 30) in the paper basis,
 * the anchors a0_mid and af_end, and C~ K_c for the solve.
 */
static FfStatus ff_eo_plan_boundaries(const FfOrbit *orbit, ff_real theta0_rad,
                                      ff_real thetaf_rad, const ff_real xi0_rsw[FF_STATE_DIM],
                                      const ff_real xif_rsw[FF_STATE_DIM], int nodes,
                                      FfEoPlan *plan, FfEoPlanRun *run)
{
    const ff_real eta3 = orbit->eta * orbit->eta * orbit->eta;
    FfStatus status = FF_OK;
    ff_real s0 = FF_R(0.0);
    ff_real c0 = FF_R(0.0);
    ff_real sf = FF_R(0.0);
    ff_real cf = FF_R(0.0);
    ff_real m0_p = FF_R(0.0);
    ff_real k0 = FF_R(0.0);
    ff_real mm_p = FF_R(0.0);
    ff_real km = FF_R(0.0);
    ff_real mf_p = FF_R(0.0);
    ff_real kf = FF_R(0.0);
    ff_real omega_f;
    ff_real om_0m;
    ff_real om_fm;
    ff_real pseudo[FF_STATE_DIM];
    ff_real af[FF_STATE_DIM];
    ff_real af_c[FF_STATE_DIM];
    ff_real k_c[FF_STATE_DIM];
    ff_real c_mat[FF_MAT6_LEN];
    int i;

    plan->orbit = *orbit;
    plan->theta0_rad = theta0_rad;
    plan->thetaf_rad = thetaf_rad;
    plan->nodes = nodes;
    for (i = 0; i < FF_STATE_DIM; ++i) {
        plan->xi0_rsw[i] = xi0_rsw[i];
        plan->xif_rsw[i] = xif_rsw[i];
    }
    /* M(theta0), M(theta_m) split; sin/cos of theta0, theta_m, thetaf */
    ff_int_mean_from_true(orbit->ecc, orbit->eta, theta0_rad, &m0_p, &k0, &s0, &c0);
    plan->mean0_principal_rad = m0_p;
    plan->mean0_rev = k0;
    plan->theta_m_rad = theta0_rad + (FF_R(0.5) * (thetaf_rad - theta0_rad));
    ff_int_mean_from_true(orbit->ecc, orbit->eta, plan->theta_m_rad, &mm_p, &km, &run->sin_m,
                          &run->cos_m);
    plan->meanm_principal_rad = mm_p;
    plan->meanm_rev = km;
    ff_int_mean_from_true(orbit->ecc, orbit->eta, thetaf_rad, &mf_p, &kf, &sf, &cf);
    plan->meanf_principal_rad = mf_p;
    plan->meanf_rev = kf;
    /* Omega(thetaf; theta0), Omega(thetaf; theta_m) (as ff_th_omega_kernel()) */
    omega_f = ((mf_p - m0_p) + ((kf - k0) * FF_TWO_PI)) / eta3;
    om_fm = ((mf_p - mm_p) + ((kf - km) * FF_TWO_PI)) / eta3;
    /* Omega(theta0; theta_m) = -Omega(theta_m; theta0) */
    om_0m = ((m0_p - mm_p) + ((k0 - km) * FF_TWO_PI)) / eta3;
    run->d_om = -om_0m;
    plan->ecc_anom0_rad = ff_int_ecc_from_true(orbit->ecc, orbit->eta, theta0_rad);
    plan->ecc_anomf_rad = ff_int_ecc_from_true(orbit->ecc, orbit->eta, thetaf_rad);
    plan->ecc_anomm_rad = ff_int_ecc_from_true(orbit->ecc, orbit->eta, plan->theta_m_rad);

    /* paper basis: a0 = Phi~0^-1 xi~0 (Omega(theta0) = 0), af = Phi~f^-1 xi~f, K~ (eq. 30) */
    ff_eo_to_pseudo(orbit, s0, c0, xi0_rsw, pseudo);
    ff_eo_phi_inv_apply(orbit->ecc, s0, c0, FF_R(0.0), pseudo, plan->a0);
    ff_eo_phi_inv_apply(orbit->ecc, s0, c0, om_0m, pseudo, plan->a0_mid);
    ff_eo_to_pseudo(orbit, sf, cf, xif_rsw, pseudo);
    ff_eo_phi_inv_apply(orbit->ecc, sf, cf, omega_f, pseudo, af);
    ff_eo_phi_inv_apply(orbit->ecc, sf, cf, om_fm, pseudo, af_c);
    /* anchor of the state on the second half: Omega from thetaf */
    ff_eo_phi_inv_apply(orbit->ecc, sf, cf, FF_R(0.0), pseudo, plan->af_end);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        plan->k[i] = af[i] - plan->a0[i];
        /* K_c = N K~: the same difference with Omega from theta_m */
        k_c[i] = af_c[i] - plan->a0_mid[i];
    }
    status = ff_th_c(orbit->ecc, c_mat);
    if (status == FF_OK) {
        ff_int_mat6_vec(c_mat, k_c, run->ck_c);
    } else {
        /* reported */
    }
    return status;
}

/**
 * Stage 2 of ff_eo_plan(), the solve: the STM basis of the midpoint first, kept when its
 * cond_estimate <= FF_EO_STM_BASIS_COND_OK; else the element basis too, and the better
 * conditioned kept (or, both refused, the better-conditioned refusal reported).
 */
static FfStatus ff_eo_plan_solve(const FfEoPlan *plan, FfEoPlanRun *run, FfEoWork *work)
{
    FfEoCandidate *cand = run->cand;
    FfStatus status = FF_OK;
    int i;

    /* candidate 0: STM basis of the midpoint, B = Phi~^-1(theta_m; theta_m) = Mm:
       C~^-1 Psi~^T(theta_m) with Omega = 0 (eq. 24) */
    ff_th_phi_inv_kernel(plan->orbit.ecc, run->sin_m, run->cos_m, FF_R(0.0), cand[0].b);
    ff_th_phi_kernel(plan->orbit.ecc, run->sin_m, run->cos_m, FF_R(0.0), cand[0].b_inv);
    ff_eo_solve_in_basis(plan, run->ck_c, &cand[0], work);
    if ((cand[0].status == FF_OK) && (cand[0].cond <= FF_R(FF_EO_STM_BASIS_COND_OK))) {
        run->use = 0;
    } else {
        /* candidate 1: element basis with Omega from theta_m, B = I; keep the better */
        for (i = 0; i < FF_MAT6_LEN; ++i) {
            cand[1].b[i] = ((i % (FF_STATE_DIM + 1)) == 0) ? FF_R(1.0) : FF_R(0.0);
            cand[1].b_inv[i] = cand[1].b[i];
        }
        ff_eo_solve_in_basis(plan, run->ck_c, &cand[1], work);
        if (ff_eo_better(&cand[1], &cand[0]) != 0) {
            run->use = 1;
        } else if (cand[0].status == FF_OK) {
            run->use = 0;
        } else if ((cand[1].status == FF_ERR_ILL_CONDITIONED) &&
                   ((cand[0].status != FF_ERR_ILL_CONDITIONED) || (cand[1].cond < cand[0].cond))) {
            /* both refused: report the better-conditioned refusal */
            run->use = 1;
        } else {
            run->use = 0;
        }
    }
    status = cand[run->use].status;
    if ((status == FF_OK) && (cand[run->use].cond > FF_R(FF_EO_COND_MAX))) {
        /* solvable but beyond the envelope the plan is vouched for (docs/envelope.md) */
        status = FF_ERR_ILL_CONDITIONED;
    } else {
        /* accepted, or refused by the solve */
    }
    return status;
}

/**
 * Stage 3 of ff_eo_plan(), the coefficients of the solved basis: mu, J (eq. 31), the thrust
 * coefficients, Lambda~0 (eq. 28) and S~f^-1 C~ K~ in the paper basis, the state map, and
 * S~f = M^-T S' M^-1 for users.
 */
static void ff_eo_plan_coefficients(FfEoPlan *plan, FfEoPlanRun *run)
{
    const FfEoCandidate *use = &run->cand[run->use];
    const ff_real ecc = plan->orbit.ecc;
    const ff_real gam3 = plan->orbit.gamma_s05 * plan->orbit.gamma_s05 * plan->orbit.gamma_s05;
    const ff_real gam6 = gam3 * gam3;
    ff_real nu[FF_STATE_DIM];
    ff_real c_inv[FF_MAT6_LEN];
    ff_real phi_m0[FF_MAT6_LEN];
    ff_real acc = FF_R(0.0);
    ff_real acc_abs = FF_R(0.0);
    int i;

    plan->basis_kind = (run->use == 0) ? FF_EO_BASIS_MIDPOINT_STM : FF_EO_BASIS_MIDPOINT_ELEMENTS;
    for (i = 0; i < FF_STATE_DIM; ++i) {
        plan->mu_local[i] = -use->g[i] / gam6;
        acc += use->rhs[i] * use->g[i];
        acc_abs += FF_FABS(use->rhs[i] * use->g[i]);
    }
    for (i = 0; i < FF_MAT6_LEN; ++i) {
        plan->basis_m[i] = use->b[i];
        plan->s_local[i] = use->s[i];
    }
    /* J = (M^T C~ K~)^T S'^-1 (M^T C~ K~) / (2 Gamma^6) (eq. 31) */
    plan->cost_j = acc / (FF_R(2.0) * gam6);
    /* J is a positive semi-definite form (eq. 31): a negative sum within the rounding of its
       terms (fuzz_eo-d4196c28c1: -3e-300 with subnormal states) is a vanishing J, 0; beyond
       that rounding the plan cannot be vouched for */
    if ((acc < FF_R(0.0)) && (-acc <= (FF_R(64.0) * FF_EPS * acc_abs))) {
        plan->cost_j = FF_R(0.0);
    } else if (acc < FF_R(0.0)) {
        run->neg_cost = 1; /* refused by the finish */
    } else {
        /* J >= 0 */
    }
    /* nu = B mu (costate coefficients, Omega from theta_m): T = -Gamma^3 Phi~_A nu / rho^3 */
    ff_int_mat6_vec(use->b, plan->mu_local, nu);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        plan->thrust_coef[i] = -gam3 * nu[i];
        plan->lambda0[i] = nu[i];
    }
    /* Lambda~0 = M mu = N^-1 nu: Omega origin moved from theta_m back to theta0 */
    plan->lambda0[0] = nu[0] - (FF_R(3.0) * run->d_om * nu[4]);
    plan->lambda0[3] = nu[3] + (FF_R(3.0) * ecc * run->d_om * nu[4]);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        plan->sf_inv_ck[i] = -gam6 * plan->lambda0[i];
    }
    /* state map W = C~^-1 B^-T: xi~ = Phi~(theta; theta_m) [a0_mid + W S'(theta) g] */
    ff_th_c_inv_kernel(ecc, c_inv);
    ff_int_mat6_mul_bt(c_inv, use->b_inv, plan->state_map);
    /* S~f in the paper basis for users: M^-T S' M^-1, M^-1 = B^-1 Phi~(theta_m; theta0)...
       = B^-1 N; formed as (B^-1 N)^T S' (B^-1 N) */
    ff_th_phi_kernel(ecc, run->sin_m, run->cos_m, run->d_om, phi_m0);
    if (run->use == 0) {
        /* B^-1 N = Phi~(theta_m; theta_m) N = Phi~(theta_m; theta0) */
        ff_eo_paper_gramian(phi_m0, plan->s_local, plan->s_f);
    } else {
        /* B = I: M^-1 = N = Phi~^-1(theta_m; theta_m) Phi~(theta_m; theta0) */
        ff_int_mat6_mul(run->cand[0].b, phi_m0, c_inv);
        ff_eo_paper_gramian(c_inv, plan->s_local, plan->s_f);
    }
    plan->cond_estimate = use->cond;
}

/**
 * Stage 4 of ff_eo_plan(), the finish: a computed plan is refused if J < 0 beyond rounding
 * (FF_ERR_ILL_CONDITIONED), if a field overflowed (FF_ERR_NOT_FINITE) or if its self-check
 * misses (FF_ERR_ILL_CONDITIONED, ff_eo.h FF_EO_MISS_REL), else marked valid. Any refused
 * plan is zeroed; an FF_ERR_ILL_CONDITIONED one keeps its condition estimate and miss.
 */
static FfStatus ff_eo_plan_finish(FfEoPlan *plan, FfStatus solved, FfEoPlanRun *run)
{
    const ff_real cond = run->cand[run->use].cond;
    FfStatus status = solved;
    if (status != FF_OK) {
        /* refused by an earlier stage */
    } else if (run->neg_cost != 0) {
        /* J < 0 beyond the rounding of its terms: not a plan to vouch for */
        status = FF_ERR_ILL_CONDITIONED;
    } else if (ff_eo_plan_finite(plan) != 0) {
        plan->valid_marker = FF_EO_PLAN_VALID_MARKER;
        /* self-check: the planned thrust carries xi0 to xif (ff_eo.h, FF_EO_MISS_REL) */
        run->miss = ff_eo_self_check(plan);
        plan->miss_rel = run->miss;
        if (!(run->miss <= (FF_R(FF_EO_MISS_REL) + (FF_R(FF_EO_MISS_COND_FACTOR) * cond * FF_EPS)))) {
            status = FF_ERR_ILL_CONDITIONED;
        } else {
            /* plan vouched for */
        }
    } else {
        /* finite inputs whose plan overflowed (extreme states or Gamma^6): refused */
        status = FF_ERR_NOT_FINITE;
    }
    if (status != FF_OK) {
        ff_eo_zero_plan(plan);
    } else {
        /* plan kept */
    }
    if (status == FF_ERR_ILL_CONDITIONED) {
        /* documented: the estimate (and the self-check's miss, if it ran) are kept */
        plan->cond_estimate = cond;
        plan->miss_rel = run->miss;
    } else {
        /* nothing kept */
    }
    return status;
}

FfStatus ff_eo_plan(const FfOrbit *orbit, ff_real theta0_rad, ff_real thetaf_rad,
                    const ff_real xi0_rsw[FF_STATE_DIM], const ff_real xif_rsw[FF_STATE_DIM],
                    int nodes, FfEoPlan *plan, FfEoWork *work)
{
    FfEoPlanRun run;
    FfStatus status = ff_eo_check_plan_args(orbit, theta0_rad, thetaf_rad, xi0_rsw, xif_rsw,
                                            nodes, plan, work);
    run.cand[0].cond = FF_R(0.0);
    run.cand[1].cond = FF_R(0.0);
    run.use = 0;
    run.d_om = FF_R(0.0);
    run.miss = FF_R(0.0);
    run.neg_cost = 0;
    if (plan != NULL) {
        ff_eo_zero_plan(plan);
    } else {
        /* nothing to zero */
    }
    if (status == FF_OK) {
        status = ff_eo_plan_boundaries(orbit, theta0_rad, thetaf_rad, xi0_rsw, xif_rsw, nodes,
                                       plan, &run);
    } else {
        /* argument error: plan zeroed */
    }
    if (status == FF_OK) {
        status = ff_eo_plan_solve(plan, &run, work);
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        ff_eo_plan_coefficients(plan, &run);
    } else {
        /* earlier error reported */
    }
    if (plan != NULL) {
        status = ff_eo_plan_finish(plan, status, &run);
    } else {
        /* NULL plan reported by the checks */
    }
    return status;
}

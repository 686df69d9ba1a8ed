/**
 * @file ff_pmp_steps.c
 * @brief Step generation of the Pontryagin planner (ff_pmp_steps.h): Euler steps (sec. 3.5),
 *        the exact steps' input integrals (Gauss-Legendre, FF_PMP_GL_NODES nodes, Omega by
 *        increments) and the block frames of ::FF_PMP_EXACT that both passes use.
 *        docs/pontryagin.md derives the exact discretization.
 */
#include "ff_pmp_steps.h"
#include "ff_pmp_block.h"


/* Gauss-Legendre nodes on [-1, 1] and weights, numpy.polynomial.legendre.leggauss(m) printed with %.17e. */
#if FF_PMP_GL_NODES == 4
static const ff_real ff_pmp_gl_x[FF_PMP_GL_NODES] = {
    FF_R(-8.61136311594052573e-01), FF_R(-3.39981043584856257e-01),
    FF_R(3.39981043584856257e-01), FF_R(8.61136311594052573e-01)};
static const ff_real ff_pmp_gl_w[FF_PMP_GL_NODES] = {
    FF_R(3.47854845137453572e-01), FF_R(6.52145154862546428e-01),
    FF_R(6.52145154862546428e-01), FF_R(3.47854845137453572e-01)};
#else
#error "FF_PMP_GL_NODES must be 4 (table above)"
#endif

void ff_pmp_stepper_init(FfPmpStepper *st, const FfOrbit *orbit, FfPmpDiscretization mode,
                         ff_real theta1, ff_real theta2, int steps)
{
    int j;
    st->mode = mode;
    st->ecc = orbit->ecc;
    st->eta = orbit->eta;
    st->theta1 = theta1;
    st->theta2 = theta2;
    st->steps = steps;
    st->dtheta = (theta2 - theta1) / (ff_real)steps;
    st->inv_eta3 = FF_R(1.0) / (st->eta * st->eta * st->eta);
    st->inv_1me2 = FF_R(1.0) / ((FF_R(1.0) - st->ecc) * (FF_R(1.0) + st->ecc));
    ff_lvlh_kern_anomaly(st->ecc, st->eta, theta1, &st->ref);
    st->sin_k = st->ref.sin_th;
    st->cos_k = st->ref.cos_th;
    st->om_k = FF_R(0.0);
    st->cos_step = FF_COS(st->dtheta);
    st->sin_step = FF_SIN(st->dtheta);
    for (j = 0; j < FF_PMP_GL_NODES; ++j) {
        st->gl_off[j] = FF_R(0.5) * st->dtheta * (FF_R(1.0) + ff_pmp_gl_x[j]);
        st->gl_cos[j] = FF_COS(st->gl_off[j]);
        st->gl_sin[j] = FF_SIN(st->gl_off[j]);
        st->gl_wt[j] = FF_R(0.5) * st->dtheta * ff_pmp_gl_w[j];
    }
    /* exact: F and F^-1 at theta_0 = theta1, where Omega = 0 */
    ff_lvlh_kern_fund(st->ecc, st->ref.sin_th, st->ref.cos_th, FF_R(0.0), st->f_xz, st->f_y);
    ff_lvlh_kern_fund_inv(st->ecc, st->ref.sin_th, st->ref.cos_th, FF_R(0.0), st->fi_xz,
                          st->fi_y);
    /* euler: A(theta_0) */
    ff_lvlh_kern_a(st->ecc, st->ref.sin_th, st->ref.cos_th, st->a_xz, st->a_y);
}

/** Values of theta_k shared by the nodes of a step (locals: no reload through st). */
typedef struct {
    ff_real ecc;
    ff_real eta;
    ff_real inv_eta3;
    ff_real om_k;   /* Omega(theta_k) */
    ff_real se_k;   /* sin E(theta_k) */
    ff_real ce_k;   /* cos E(theta_k) */
} FfPmpNodeConst;

/**
 * Omega(phi; theta1) for phi within a step or a few of theta_k, from sin, cos of phi:
 * Omega(theta_k) + (M(phi) - M(theta_k)) / eta^3, the mean-anomaly increment
 * dE - e (sin E(phi) - sin E(theta_k)) from the eccentric anomalies' sines and cosines
 * (sin E = eta sin / rho, cos E = (e + cos) / rho), no atan2 of the full angle:
 * dE = asin(sin dE) by its odd series through the 11th power when cos dE > 0 and
 * |sin dE| <= 2^-5 (truncation below 2^-60 |dE|), libm's atan2 otherwise (few steps
 * over a long span).
 */
static inline ff_real ff_pmp_omega_near(const FfPmpNodeConst *nc, ff_real sp, ff_real cp,
                                        ff_real inv_rho)
{
    const ff_real se_p = nc->eta * sp * inv_rho;
    const ff_real ce_p = (nc->ecc + cp) * inv_rho;
    const ff_real sd = (se_p * nc->ce_k) - (ce_p * nc->se_k); /* sin(E(phi) - E(theta_k)) */
    const ff_real cd = (ce_p * nc->ce_k) + (se_p * nc->se_k); /* cos(E(phi) - E(theta_k)) */
    ff_real de;
    if ((cd > FF_R(0.0)) && (FF_FABS(sd) <= FF_R(0.03125))) {
        const ff_real x2 = sd * sd;
        /* asin x = x (1 + x^2/6 + 3 x^4/40 + 5 x^6/112 + 35 x^8/1152 + 63 x^10/2816) */
        de = sd * (FF_R(1.0) +
                   (x2 * ((FF_R(1.0) / FF_R(6.0)) +
                          (x2 * ((FF_R(3.0) / FF_R(40.0)) +
                                 (x2 * ((FF_R(5.0) / FF_R(112.0)) +
                                        (x2 * ((FF_R(35.0) / FF_R(1152.0)) +
                                               (x2 * (FF_R(63.0) / FF_R(2816.0))))))))))));
    } else {
        de = FF_ATAN2(sd, cd);
    }
    return nc->om_k + ((de - (nc->ecc * (se_p - nc->se_k))) * nc->inv_eta3);
}

/**
 * Exact mode, step k: the input integral H(k) = integral over [theta_k, theta_k+1] of
 * F(phi)^-1 E rho(phi)^-4 dphi (Gauss-Legendre; sin and cos of the nodes by angle
 * addition from those of theta_k, Omega by increments), and the stepper moved to
 * theta_k+1 (sin, cos, Omega): by rotation and increment, or by a direct evaluation
 * at the anchors ((k + 1) a multiple of FF_PMP_TRIG_ANCHOR, and k + 1 = n), so the
 * rounding drift stays below ~FF_PMP_TRIG_ANCHOR ulps.
 */
void ff_pmp_exact_input(FfPmpStepper *st, int k, ff_real h_xz[8], ff_real h_y[2])
{
    const ff_real sin_k = st->sin_k;
    const ff_real cos_k = st->cos_k;
    const ff_real inv_rho_k = FF_R(1.0) / (FF_R(1.0) + (st->ecc * cos_k));
    const ff_real d = st->inv_1me2;
    FfPmpNodeConst nc;
    FfLvlhAnomaly an1;
    ff_real acc_xz[8];
    ff_real acc_y[2];
    ff_real gv_xz[8];
    ff_real gv_y[2];
    ff_real om1;
    int i;
    int j;

    nc.ecc = st->ecc;
    nc.eta = st->eta;
    nc.inv_eta3 = st->inv_eta3;
    nc.om_k = st->om_k;
    nc.se_k = st->eta * sin_k * inv_rho_k;
    nc.ce_k = (st->ecc + cos_k) * inv_rho_k;
    if (ff_pmp_is_anchor(st, k) != 0) {
        ff_lvlh_kern_anomaly(st->ecc, st->eta, ff_pmp_theta(st, k + 1), &an1);
        om1 = ff_lvlh_kern_omega(st->inv_eta3, &an1, &st->ref);
    } else {
        an1.sin_th = (sin_k * st->cos_step) + (cos_k * st->sin_step);
        an1.cos_th = (cos_k * st->cos_step) - (sin_k * st->sin_step);
        om1 = ff_pmp_omega_near(&nc, an1.sin_th, an1.cos_th,
                                FF_R(1.0) / (FF_R(1.0) + (nc.ecc * an1.cos_th)));
    }
    for (i = 0; i < 8; ++i) {
        acc_xz[i] = FF_R(0.0);
    }
    acc_y[0] = FF_R(0.0);
    acc_y[1] = FF_R(0.0);
    for (j = 0; j < FF_PMP_GL_NODES; ++j) {
        const ff_real sp = (sin_k * st->gl_cos[j]) + (cos_k * st->gl_sin[j]);
        const ff_real cp = (cos_k * st->gl_cos[j]) - (sin_k * st->gl_sin[j]);
        const ff_real w = st->gl_wt[j];
        const ff_real inv_rho = FF_R(1.0) / (FF_R(1.0) + (nc.ecc * cp));
        const ff_real om = ff_pmp_omega_near(&nc, sp, cp, inv_rho);
        ff_lvlh_kern_fund_inv_vel(nc.ecc, d, sp, cp, om, inv_rho, gv_xz, gv_y);
        for (i = 0; i < 8; ++i) {
            acc_xz[i] += w * gv_xz[i];
        }
        acc_y[0] += w * gv_y[0];
        acc_y[1] += w * gv_y[1];
    }
    for (i = 0; i < 8; ++i) {
        h_xz[i] = acc_xz[i];
    }
    h_y[0] = acc_y[0];
    h_y[1] = acc_y[1];
    st->sin_k = an1.sin_th;
    st->cos_k = an1.cos_th;
    st->om_k = om1;
}

/** Euler step (sec. 3.5): Abar = I + dth A(k), G = dth rho_k^-4 E, Cbar(k-1) = I - dth A(k-1)^T. */
void ff_pmp_step_euler(FfPmpStepper *st, int k, FfPmpStep *out)
{
    const ff_real th0 = ff_pmp_theta(st, k);
    const ff_real dth = st->dtheta;
    const ff_real sth = FF_SIN(th0);
    const ff_real cth = FF_COS(th0);
    const ff_real rho = FF_R(1.0) + (st->ecc * cth);
    const ff_real r2 = FF_R(1.0) / (rho * rho);
    ff_real a_xz[FF_MAT4_LEN];
    ff_real a_y[FF_MAT2_LEN];
    int i;
    int j;

    ff_lvlh_kern_a(st->ecc, sth, cth, a_xz, a_y);
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            ff_real id = (i == j) ? FF_R(1.0) : FF_R(0.0);
            out->abar_xz[(i * 4) + j] = id + (dth * a_xz[(i * 4) + j]);
            /* previous A (theta_k-1), transposed */
            out->cbar_xz[(i * 4) + j] = id - (dth * st->a_xz[(j * 4) + i]);
        }
    }
    for (i = 0; i < 2; ++i) {
        for (j = 0; j < 2; ++j) {
            ff_real id = (i == j) ? FF_R(1.0) : FF_R(0.0);
            out->abar_y[(i * 2) + j] = id + (dth * a_y[(i * 2) + j]);
            out->cbar_y[(i * 2) + j] = id - (dth * st->a_y[(j * 2) + i]);
        }
    }
    for (i = 0; i < 8; ++i) {
        out->g_xz[i] = FF_R(0.0);
    }
    out->g_xz[(1 * 2) + 0] = dth * r2 * r2; /* v_x drives x' */
    out->g_xz[(3 * 2) + 1] = dth * r2 * r2; /* v_z drives z' */
    out->g_y[0] = FF_R(0.0);
    out->g_y[1] = dth * r2 * r2; /* v_y drives y' */
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        st->a_xz[i] = a_xz[i];
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        st->a_y[i] = a_y[i];
    }
}

/** F(s) H(k): the input integral of a step in the frame of its block's start (st->f_*). */
void ff_pmp_block_input(const FfPmpStepper *st, const ff_real h_xz[8], const ff_real h_y[2],
                        ff_real hb_xz[8], ff_real hb_y[2])
{
    int i;
    int j;
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 2; ++j) {
            hb_xz[(i * 2) + j] =
                (st->f_xz[i * 4] * h_xz[j]) + (st->f_xz[(i * 4) + 1] * h_xz[2 + j]) +
                (st->f_xz[(i * 4) + 2] * h_xz[4 + j]) + (st->f_xz[(i * 4) + 3] * h_xz[6 + j]);
        }
    }
    hb_y[0] = (st->f_y[0] * h_y[0]) + (st->f_y[1] * h_y[1]);
    hb_y[1] = (st->f_y[2] * h_y[0]) + (st->f_y[3] * h_y[1]);
}

/**
 * T = F(theta) F(s)^-1, theta the stepper's current node, s its block's start; F(theta) in
 * f1 (the one computation of T, so that both passes and every block end get the same bits).
 */
void ff_pmp_transition(const FfPmpStepper *st, ff_real f1_xz[FF_MAT4_LEN],
                       ff_real f1_y[FF_MAT2_LEN], ff_real t_xz[FF_MAT4_LEN],
                       ff_real t_y[FF_MAT2_LEN])
{
    ff_lvlh_kern_fund(st->ecc, st->sin_k, st->cos_k, st->om_k, f1_xz, f1_y);
    ff_lvlh_mul4(f1_xz, st->fi_xz, t_xz);
    ff_lvlh_mul2(f1_y, st->fi_y, t_y);
}

/**
 * End of a block at the stepper's current node e (an anchor): A_b = F(e) F(s)^-1 (by
 * ff_pmp_transition), A_b^-T = (F(s) F(e)^-1)^T, and the block start moved to e.
 */
void ff_pmp_block_end(FfPmpStepper *st, ff_real ab_xz[FF_MAT4_LEN], ff_real ab_y[FF_MAT2_LEN],
                      ff_real ait_xz[FF_MAT4_LEN], ff_real ait_y[FF_MAT2_LEN])
{
    ff_real f1_xz[FF_MAT4_LEN];
    ff_real f1_y[FF_MAT2_LEN];
    ff_real fi1_xz[FF_MAT4_LEN];
    ff_real fi1_y[FF_MAT2_LEN];
    ff_real ai_xz[FF_MAT4_LEN];
    ff_real ai_y[FF_MAT2_LEN];
    int i;
    ff_pmp_transition(st, f1_xz, f1_y, ab_xz, ab_y);
    ff_lvlh_kern_fund_inv(st->ecc, st->sin_k, st->cos_k, st->om_k, fi1_xz, fi1_y);
    ff_lvlh_mul4(st->f_xz, fi1_xz, ai_xz);
    ff_lvlh_mul2(st->f_y, fi1_y, ai_y);
    ff_pmp_transpose_blocks(ai_xz, ai_y, ait_xz, ait_y);
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        st->f_xz[i] = f1_xz[i];
        st->fi_xz[i] = fi1_xz[i];
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        st->f_y[i] = f1_y[i];
        st->fi_y[i] = fi1_y[i];
    }
}

/** Start of the second pass: T(1, 0) of the first step will follow T(0, 0) = I. */
void ff_pmp_frame_init(FfPmpFrame *fr, int need_x)
{
    int i;
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        fr->step.abar_xz[i] = ((i % 5) == 0) ? FF_R(1.0) : FF_R(0.0);
        fr->step.cbar_xz[i] = fr->step.abar_xz[i];
        fr->t0_xz[i] = fr->step.abar_xz[i];
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        fr->step.abar_y[i] = ((i % 3) == 0) ? FF_R(1.0) : FF_R(0.0);
        fr->step.cbar_y[i] = fr->step.abar_y[i];
        fr->t0_y[i] = fr->step.abar_y[i];
    }
    for (i = 0; i < 8; ++i) {
        fr->step.g_xz[i] = FF_R(0.0);
    }
    fr->step.g_y[0] = FF_R(0.0);
    fr->step.g_y[1] = FF_R(0.0);
    fr->block_end = 1;
    fr->need_x = need_x;
}

/** Operators of step k (stepper at theta_k; moved to theta_k+1). */
void ff_pmp_frame_step(FfPmpStepper *st, int k, FfPmpFrame *fr)
{
    ff_real h_xz[8];
    ff_real h_y[2];
    ff_real f1_xz[FF_MAT4_LEN]; /* F(theta_k+1), not kept */
    ff_real f1_y[FF_MAT2_LEN];
    int i;

    if (st->mode == FF_PMP_EULER) {
        ff_pmp_step_euler(st, k, &fr->step);
    } else {
        /* T(k, s): identity at a block start, else the previous step's T(k, s) */
        if (fr->block_end != 0) {
            ff_pmp_identity(fr->t0_xz, fr->t0_y);
        } else {
            for (i = 0; i < FF_MAT4_LEN; ++i) {
                fr->t0_xz[i] = fr->step.abar_xz[i];
            }
            for (i = 0; i < FF_MAT2_LEN; ++i) {
                fr->t0_y[i] = fr->step.abar_y[i];
            }
        }
        ff_pmp_exact_input(st, k, h_xz, h_y);
        ff_pmp_block_input(st, h_xz, h_y, fr->step.g_xz, fr->step.g_y);
        fr->block_end = ff_pmp_is_anchor(st, k);
        if (fr->block_end != 0) {
            ff_pmp_block_end(st, fr->step.abar_xz, fr->step.abar_y, fr->step.cbar_xz,
                             fr->step.cbar_y);
        } else if ((fr->need_x != 0) || (k == 0)) {
            /* T(k+1, s); at k = 0 also for nu(0) = Abar(0)^T Lambda(0) */
            ff_pmp_transition(st, f1_xz, f1_y, fr->step.abar_xz, fr->step.abar_y);
        } else {
            /* X(k+1) not wanted between block ends */
        }
    }
}

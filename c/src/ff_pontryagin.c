/**
 * @file ff_pontryagin.c
 * @brief Pontryagin planner of Dumitriu, Lima & Udrea (2005) for N spacecraft
 *        (ff_pontryagin.h): block recurrences (15)-(18), eq. (19) solve, eq. (13)
 *        controls, eq. (17) trajectory, eq. (9) clamp. docs/pontryagin.md
 *        derives the ::FF_PMP_EXACT discretization.
 *
 * Internal scaling: the planner works with v = Gamma^4 U [m/rad^2] (Gamma^4 =
 * (1-e^2)^3/n^2, so that the input matrix is rho^-4 E with no dimensional
 * constant) and the matching costate lambda_int = Gamma^8 lambda. Every
 * number then has the scale of the states (metres), whatever the orbit; the
 * public plan reports U [m/s^2] and lambda in the paper's units.
 *
 * One step k (theta_k -> theta_k+1) is described by Abar(k), the input matrix
 * G(k) (X(k+1) = Abar X(k) + G v(k)) and Cbar(k-1) (Lambda(k-1) -> Lambda(k)).
 * The eq. (13) control is v(k) = -G(k)^T Lambda(k) / (2 dtheta) and
 * Bbar(k) = -G(k) G(k)^T / (2 dtheta); for ::FF_PMP_EULER, G = dtheta rho_k^-4 E
 * turns these into the paper's Bbar = dtheta B^Lambda and U = -1/2 theta_dot^-2 I* Lambda.
 * ::FF_PMP_EXACT runs the same sums in blocks of FF_PMP_TRIG_ANCHOR steps, in the frame of
 * each block's start, in both passes (ff_pmp_pass_pq_exact, FfPmpFrame): no transition
 * matrix per step, and both passes use the same operators to the last bit.
 */
#include <stddef.h>

#include "ffcore/ff_pontryagin.h"
#include "ffcore/ff_clamp.h"
#include "ff_lu.h"
#include "ff_lvlh_kernel.h"
#include "ff_math.h"
#include "ff_pmp_internal.h"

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

/** Steps between direct evaluations of sin/cos(theta_k) in the exact step (rotation in between). */
#define FF_PMP_TRIG_ANCHOR (16)

/** Step generator: everything needed to produce (Abar(k), G(k), Cbar(k-1)) in order. */
typedef struct {
    FfPmpDiscretization mode;
    ff_real ecc;
    ff_real eta;
    ff_real theta1;
    ff_real theta2;
    ff_real dtheta;
    ff_real inv_eta3;           /* 1 / (1 - e^2)^(3/2) */
    ff_real inv_1me2;           /* 1 / ((1 - e)(1 + e)) */
    int steps;
    FfLvlhAnomaly ref;          /* anomalies at theta1: origin of Omega (exact) */
    ff_real sin_k;              /* exact: sin(theta_k) */
    ff_real cos_k;              /* exact: cos(theta_k) */
    ff_real om_k;               /* exact: Omega(theta_k; theta1) */
    ff_real gl_off[FF_PMP_GL_NODES];  /* node offsets from theta_k [rad] */
    ff_real gl_cos[FF_PMP_GL_NODES];  /* their cosines (angle addition: one sin/cos per step) */
    ff_real gl_sin[FF_PMP_GL_NODES];  /* their sines */
    ff_real gl_wt[FF_PMP_GL_NODES];   /* weights times dtheta / 2 [rad] */
    ff_real cos_step;           /* cos(dtheta) */
    ff_real sin_step;           /* sin(dtheta) */
    ff_real f_xz[FF_MAT4_LEN];  /* exact: F(theta_k) */
    ff_real f_y[FF_MAT2_LEN];
    ff_real fi_xz[FF_MAT4_LEN]; /* exact: F(theta_k)^-1 */
    ff_real fi_y[FF_MAT2_LEN];
    ff_real a_xz[FF_MAT4_LEN];  /* euler: A(theta_k-1) */
    ff_real a_y[FF_MAT2_LEN];
} FfPmpStepper;

/** One step's matrices (internal scaling). */
typedef struct {
    ff_real abar_xz[FF_MAT4_LEN]; /* Abar(k), in-plane */
    ff_real abar_y[FF_MAT2_LEN];  /* Abar(k), out-of-plane */
    ff_real g_xz[8];              /* G(k) in-plane, 4x2 (columns v_x, v_z) */
    ff_real g_y[2];               /* G(k) out-of-plane, 2x1 (column v_y) */
    ff_real cbar_xz[FF_MAT4_LEN]; /* Cbar(k-1), valid for k >= 1 */
    ff_real cbar_y[FF_MAT2_LEN];
} FfPmpStep;

/** theta_k = theta1 + k dtheta, exactly theta2 at k = n (no accumulated drift). */
static ff_real ff_pmp_theta(const FfPmpStepper *st, int k)
{
    ff_real th;
    if (k >= st->steps) {
        th = st->theta2;
    } else {
        th = st->theta1 + ((st->theta2 - st->theta1) * ((ff_real)k / (ff_real)st->steps));
    }
    return th;
}

/** Exact mode: theta_k+1 is an anchor (direct evaluation) and ends a block of the passes. */
static int ff_pmp_is_anchor(const FfPmpStepper *st, int k)
{
    int anchor = 0;
    if ((((k + 1) % FF_PMP_TRIG_ANCHOR) == 0) || ((k + 1) >= st->steps)) {
        anchor = 1;
    } else {
        /* between anchors */
    }
    return anchor;
}

static void ff_pmp_stepper_init(FfPmpStepper *st, const FfOrbit *orbit, FfPmpDiscretization mode,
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

/** out = transpose of a 4x4. */
static void ff_pmp_transpose4(const ff_real a[FF_MAT4_LEN], ff_real out[FF_MAT4_LEN])
{
    int i;
    int j;
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            out[(j * 4) + i] = a[(i * 4) + j];
        }
    }
}

/** out = transpose of the in-plane (4x4) and out-of-plane (2x2) blocks. */
static void ff_pmp_transpose_blocks(const ff_real a_xz[FF_MAT4_LEN], const ff_real a_y[FF_MAT2_LEN],
                                    ff_real out_xz[FF_MAT4_LEN], ff_real out_y[FF_MAT2_LEN])
{
    ff_pmp_transpose4(a_xz, out_xz);
    out_y[0] = a_y[0];
    out_y[1] = a_y[2];
    out_y[2] = a_y[1];
    out_y[3] = a_y[3];
}

/** m = identity (4x4 and 2x2). */
static void ff_pmp_identity(ff_real m_xz[FF_MAT4_LEN], ff_real m_y[FF_MAT2_LEN])
{
    int i;
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        m_xz[i] = ((i % 5) == 0) ? FF_R(1.0) : FF_R(0.0);
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        m_y[i] = ((i % 3) == 0) ? FF_R(1.0) : FF_R(0.0);
    }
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
static void ff_pmp_exact_input(FfPmpStepper *st, int k, ff_real h_xz[8], ff_real h_y[2])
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
static void ff_pmp_step_euler(FfPmpStepper *st, int k, FfPmpStep *out)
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

/** Bbar(k) M = -G (G^T M) / (2 dtheta) for a 4x4 M, added to acc. */
static void ff_pmp_add_bbar_m4(const ff_real g[8], const ff_real m[FF_MAT4_LEN], ff_real scale,
                               ff_real acc[FF_MAT4_LEN])
{
    ff_real gtm[8];
    int i;
    int j;
    for (i = 0; i < 2; ++i) {
        for (j = 0; j < 4; ++j) {
            gtm[(i * 4) + j] = (g[i] * m[j]) + (g[2 + i] * m[4 + j]) + (g[4 + i] * m[8 + j]) +
                               (g[6 + i] * m[12 + j]);
        }
    }
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            acc[(i * 4) + j] +=
                scale * ((g[i * 2] * gtm[j]) + (g[(i * 2) + 1] * gtm[4 + j]));
        }
    }
}

/** Same for the 2x2 block (G is 2x1). */
static void ff_pmp_add_bbar_m2(const ff_real g[2], const ff_real m[FF_MAT2_LEN], ff_real scale,
                               ff_real acc[FF_MAT2_LEN])
{
    ff_real gtm0 = (g[0] * m[0]) + (g[1] * m[2]);
    ff_real gtm1 = (g[0] * m[1]) + (g[1] * m[3]);
    acc[0] += scale * g[0] * gtm0;
    acc[1] += scale * g[0] * gtm1;
    acc[2] += scale * g[1] * gtm0;
    acc[3] += scale * g[1] * gtm1;
}

/**
 * Solve q x = rhs (dim 4 or 2) after row then column equilibration by the
 * largest magnitudes, with ff_lu_solve (pivot test, condition estimate, one
 * refinement step on the equilibrated system).
 */
static FfStatus ff_pmp_solve(int dim, const ff_real *q, const ff_real *rhs, ff_real *x,
                             ff_real *cond, FfPmpWork *w)
{
    FfStatus status = FF_OK;
    ff_real rs[FF_LVLH_XZ_DIM];
    ff_real cs[FF_LVLH_XZ_DIM] = {FF_R(0.0), FF_R(0.0), FF_R(0.0), FF_R(0.0)};
    int i;
    int j;

    for (i = 0; (i < FF_LVLH_XZ_DIM) && (i < dim); ++i) {
        ff_real m = FF_R(0.0);
        for (j = 0; (j < FF_LVLH_XZ_DIM) && (j < dim); ++j) {
            if (FF_FABS(q[(i * dim) + j]) > m) {
                m = FF_FABS(q[(i * dim) + j]);
            } else {
                /* not larger */
            }
        }
        if ((m > FF_R(0.0)) && (ff_is_finite(m) != 0)) {
            rs[i] = FF_R(1.0) / m;
        } else if (m > FF_R(0.0)) {
            status = FF_ERR_NOT_FINITE;
            rs[i] = FF_R(0.0);
        } else {
            status = FF_ERR_SINGULAR; /* a zero row */
            rs[i] = FF_R(0.0);
        }
    }
    if (status == FF_OK) {
        for (j = 0; (j < FF_LVLH_XZ_DIM) && (j < dim); ++j) {
            ff_real m = FF_R(0.0);
            for (i = 0; (i < FF_LVLH_XZ_DIM) && (i < dim); ++i) {
                if (FF_FABS(rs[i] * q[(i * dim) + j]) > m) {
                    m = FF_FABS(rs[i] * q[(i * dim) + j]);
                } else {
                    /* not larger */
                }
            }
            if (m > FF_R(0.0)) {
                cs[j] = FF_R(1.0) / m;
            } else {
                status = FF_ERR_SINGULAR; /* a zero column */
                cs[j] = FF_R(0.0);
            }
        }
    } else {
        /* zero or non-finite row reported */
    }
    if (status == FF_OK) {
        for (i = 0; (i < FF_LVLH_XZ_DIM) && (i < dim); ++i) {
            for (j = 0; (j < FF_LVLH_XZ_DIM) && (j < dim); ++j) {
                w->q_eq[(i * dim) + j] = rs[i] * q[(i * dim) + j] * cs[j];
            }
            w->rhs[i] = rs[i] * rhs[i];
        }
        status = ff_lu_solve(dim, w->q_eq, w->rhs, w->y, cond, w->lu, w->perm, w->tmp, w->tmp2);
    } else {
        /* earlier error reported */
    }
    for (j = 0; (j < FF_LVLH_XZ_DIM) && (j < dim); ++j) {
        x[j] = (status == FF_OK) ? (cs[j] * w->y[j]) : FF_R(0.0);
    }
    return status;
}

/** Argument checks of ff_pmp_plan() after the pointer and orbit checks. */
static FfStatus ff_pmp_check_problem(const FfPmpProblem *pb)
{
    FfStatus status = FF_OK;
    const int n_sc = pb->num_spacecraft;
    int i;

    if ((n_sc < 1) || (n_sc > FF_MAX_SPACECRAFT)) {
        status = FF_ERR_SPACECRAFT_RANGE;
    } else if ((pb->steps < FF_PMP_MIN_STEPS) || (pb->steps > FF_MAX_STEPS)) {
        status = FF_ERR_STEPS_RANGE;
    } else if ((pb->discretization != FF_PMP_EXACT) && (pb->discretization != FF_PMP_EULER)) {
        status = FF_ERR_BAD_MODE;
    } else if ((ff_is_finite(pb->theta1_rad) == 0) || (ff_is_finite(pb->theta2_rad) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((FF_FABS(pb->theta1_rad) > FF_R(FF_MAX_ABS_ANGLE_RAD)) ||
               (FF_FABS(pb->theta2_rad) > FF_R(FF_MAX_ABS_ANGLE_RAD))) {
        status = FF_ERR_OUT_OF_RANGE;
    } else if (pb->theta2_rad <= pb->theta1_rad) {
        status = FF_ERR_ANGLE_ORDER;
    } else if ((pb->theta2_rad - pb->theta1_rad) > (FF_TWO_PI * FF_R(FF_MAX_SPAN_REV))) {
        status = FF_ERR_SPAN_RANGE;
    } else if ((ff_all_finite(pb->initial_lvlhd_dth, n_sc * FF_STATE_DIM) == 0) ||
               (ff_all_finite(pb->target_lvlhd_dth, n_sc * FF_STATE_DIM) == 0) ||
               (ff_all_finite(pb->mass_kg, n_sc) == 0) ||
               (ff_is_finite(pb->u_min_n) == 0) || (ff_is_finite(pb->u_max_n) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((pb->u_min_n < FF_R(0.0)) || (pb->u_max_n < pb->u_min_n)) {
        status = FF_ERR_THRUST_LIMITS;
    } else {
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
            if (pb->mass_kg[i] < FF_R(FF_PMP_MIN_MASS_KG)) {
                status = FF_ERR_MASS_RANGE; /* zero, negative or tiny (subnormal) */
            } else {
                /* mass in range */
            }
        }
    }
    return status;
}

/** max |a_i|, |b_i| over every component of the initial and target states [m, m/rad]. */
static ff_real ff_pmp_state_scale(const FfPmpProblem *pb)
{
    ff_real s = FF_R(0.0);
    int i;
    for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < (pb->num_spacecraft * FF_STATE_DIM));
         ++i) {
        s = (FF_FABS(pb->initial_lvlhd_dth[i]) > s) ? FF_FABS(pb->initial_lvlhd_dth[i]) : s;
        s = (FF_FABS(pb->target_lvlhd_dth[i]) > s) ? FF_FABS(pb->target_lvlhd_dth[i]) : s;
    }
    return s;
}

/** Check one optional buffer: NULL, or capacity >= need. */
static FfStatus ff_pmp_check_buffer(const ff_real *buf, int capacity, int need)
{
    FfStatus status = FF_OK;
    if ((buf != NULL) && (capacity < need)) {
        status = FF_ERR_BUFFER_SIZE;
    } else {
        status = FF_OK;
    }
    return status;
}

/** Zero the first min(capacity, max_len) reals of a buffer (nothing if NULL or capacity <= 0). */
static void ff_pmp_zero_buffer(ff_real *buf, int capacity, int max_len)
{
    int i;
    if (buf != NULL) {
        for (i = 0; (i < max_len) && (i < capacity); ++i) {
            buf[i] = FF_R(0.0);
        }
    } else {
        /* not requested */
    }
}

static void ff_pmp_zero_plan(FfPmpPlan *plan)
{
    int i;
    plan->num_spacecraft = 0;
    plan->steps = 0;
    plan->discretization = FF_PMP_EXACT;
    plan->theta1_rad = FF_R(0.0);
    plan->theta2_rad = FF_R(0.0);
    plan->dtheta_rad = FF_R(0.0);
    for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
        plan->lambda0[i] = FF_R(0.0);
    }
    plan->cost_energy = FF_R(0.0);
    plan->miss_pos_m = FF_R(0.0);
    plan->miss_vel_m_rad = FF_R(0.0);
    plan->cond_xz = FF_R(0.0);
    plan->cond_y = FF_R(0.0);
    plan->max_accel_mps2 = FF_R(0.0);
    plan->clamped_fraction = FF_R(0.0);
    plan->clamped_count = 0;
    plan->valid_marker = 0u;
}

FfStatus ff_pmp_problem_init(FfPmpProblem *problem)
{
    FfStatus status = FF_OK;
    int i;
    if (problem == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        problem->num_spacecraft = 1;
        problem->steps = FF_PMP_DEFAULT_STEPS;
        problem->discretization = FF_PMP_EXACT;
        problem->theta1_rad = FF_R(0.0);
        problem->theta2_rad = FF_R(0.0);
        for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
            problem->initial_lvlhd_dth[i] = FF_R(0.0);
            problem->target_lvlhd_dth[i] = FF_R(0.0);
        }
        for (i = 0; i < FF_MAX_SPACECRAFT; ++i) {
            problem->mass_kg[i] = FF_R(1.0);
        }
        problem->u_min_n = FF_R(0.0);
        problem->u_max_n = FF_R(1.0e30);
    }
    return status;
}

/** m <- a m for the in-plane (4x4) and out-of-plane (2x2) blocks. */
static void ff_pmp_left_mul(const ff_real a_xz[FF_MAT4_LEN], const ff_real a_y[FF_MAT2_LEN],
                            ff_real m_xz[FF_MAT4_LEN], ff_real m_y[FF_MAT2_LEN])
{
    ff_real t_xz[FF_MAT4_LEN];
    ff_real t_y[FF_MAT2_LEN];
    int i;
    ff_lvlh_mul4(a_xz, m_xz, t_xz);
    ff_lvlh_mul2(a_y, m_y, t_y);
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        m_xz[i] = t_xz[i];
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        m_y[i] = t_y[i];
    }
}

/** F(s) H(k): the input integral of a step in the frame of its block's start (st->f_*). */
static void ff_pmp_block_input(const FfPmpStepper *st, const ff_real h_xz[8], const ff_real h_y[2],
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
static void ff_pmp_transition(const FfPmpStepper *st, ff_real f1_xz[FF_MAT4_LEN],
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
static void ff_pmp_block_end(FfPmpStepper *st, ff_real ab_xz[FF_MAT4_LEN], ff_real ab_y[FF_MAT2_LEN],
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

/**
 * First pass, exact mode: P(n-1), Q(n-1) in blocks of steps ending at the stepper's
 * anchors (FF_PMP_TRIG_ANCHOR steps, the last one shorter). With F(k) = F(theta_k),
 * Abar(k) = F(k+1) F(k)^-1 and G(k) = F(k+1) H(k), the per-step recurrences of
 * ff_pmp_pass_pq collapse over a block [s, e) to
 *   Q(e-1) = A_b (Q(s-1) + bscale W_b M(s)),  P(e-1) = A_b P(s-1),
 *   M(e) = A_b^-T M(s),  A_b = F(e) F(s)^-1,  M(s) = F(s)^-T F(1)^T,
 *   W_b = sum over the block of (F(s) H(k)) (F(s) H(k))^T,
 * the same sums in exact arithmetic, with the input terms summed in the block's own
 * frame. No transition matrix per step: per step, H(k) and two small products; per
 * block, two closed-form F evaluations and six 4x4 products. The second pass
 * (FfPmpFrame) walks the same stepper sequence and uses the same A_b, F(s) H(k) and
 * M(0): a first pass whose operators differ from the second's by rounding gave a
 * planned miss of 7e-9 m instead of 2e-11 (benchmarks/experiments/).
 */
static void ff_pmp_pass_pq_exact(FfPmpStepper *st, ff_real p_xz[FF_MAT4_LEN],
                                 ff_real p_y[FF_MAT2_LEN], ff_real q_xz[FF_MAT4_LEN],
                                 ff_real q_y[FF_MAT2_LEN])
{
    const ff_real bscale = FF_R(-0.5) / st->dtheta;
    ff_real w_xz[FF_MAT4_LEN];  /* W_b, in-plane */
    ff_real w_y[FF_MAT2_LEN];   /* W_b, out-of-plane */
    ff_real n_xz[FF_MAT4_LEN];  /* M(s) = F(s)^-T F(1)^T (= N(s-2) of ff_pmp_pass_pq) */
    ff_real n_y[FF_MAT2_LEN];
    ff_real ab_xz[FF_MAT4_LEN]; /* A_b, then A_b^-T */
    ff_real ab_y[FF_MAT2_LEN];
    ff_real ai_xz[FF_MAT4_LEN];
    ff_real ai_y[FF_MAT2_LEN];
    ff_real t_xz[FF_MAT4_LEN];
    ff_real t_y[FF_MAT2_LEN];
    ff_real h_xz[8];
    ff_real h_y[2];
    ff_real hb_xz[8];           /* F(s) H(k) */
    ff_real hb_y[2];
    int i;
    int j;
    int k;

    ff_pmp_identity(p_xz, p_y);
    ff_pmp_identity(n_xz, n_y); /* replaced by M(0) at k = 0 */
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        q_xz[i] = FF_R(0.0);
        w_xz[i] = FF_R(0.0);
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        q_y[i] = FF_R(0.0);
        w_y[i] = FF_R(0.0);
    }
    for (k = 0; (k < FF_MAX_STEPS) && (k < st->steps); ++k) {
        ff_pmp_exact_input(st, k, h_xz, h_y);
        if (k == 0) {
            /* M(0) = F(0)^-T F(1)^T = Abar(0)^T (ab as scratch for F(1)) */
            ff_pmp_transition(st, ab_xz, ab_y, t_xz, t_y);
            ff_pmp_transpose_blocks(t_xz, t_y, n_xz, n_y);
        } else {
            /* M(s) carried from the previous block */
        }
        ff_pmp_block_input(st, h_xz, h_y, hb_xz, hb_y);
        for (i = 0; i < 4; ++i) {
            for (j = 0; j < 4; ++j) {
                w_xz[(i * 4) + j] += (hb_xz[i * 2] * hb_xz[j * 2]) +
                                     (hb_xz[(i * 2) + 1] * hb_xz[(j * 2) + 1]);
            }
        }
        for (i = 0; i < 2; ++i) {
            for (j = 0; j < 2; ++j) {
                w_y[(i * 2) + j] += hb_y[i] * hb_y[j];
            }
        }
        if (ff_pmp_is_anchor(st, k) != 0) {
            /* block end e = k + 1 (an anchor: sin, cos, Omega evaluated directly) */
            ff_pmp_block_end(st, ab_xz, ab_y, ai_xz, ai_y);
            /* Q = A_b (Q + bscale W_b M) */
            ff_lvlh_mul4(w_xz, n_xz, t_xz);
            ff_lvlh_mul2(w_y, n_y, t_y);
            for (i = 0; i < FF_MAT4_LEN; ++i) {
                t_xz[i] = q_xz[i] + (bscale * t_xz[i]);
            }
            for (i = 0; i < FF_MAT2_LEN; ++i) {
                t_y[i] = q_y[i] + (bscale * t_y[i]);
            }
            ff_lvlh_mul4(ab_xz, t_xz, q_xz);
            ff_lvlh_mul2(ab_y, t_y, q_y);
            /* P = A_b P ; M = A_b^-T M */
            ff_pmp_left_mul(ab_xz, ab_y, p_xz, p_y);
            ff_pmp_left_mul(ai_xz, ai_y, n_xz, n_y);
            for (i = 0; i < FF_MAT4_LEN; ++i) {
                w_xz[i] = FF_R(0.0);
            }
            for (i = 0; i < FF_MAT2_LEN; ++i) {
                w_y[i] = FF_R(0.0);
            }
        } else {
            /* inside a block */
        }
    }
}

/** First pass: P(n-1), Q(n-1) of the in-plane and out-of-plane blocks (eqs. 15-18). */
static void ff_pmp_pass_pq(FfPmpStepper *st, ff_real p_xz[FF_MAT4_LEN], ff_real p_y[FF_MAT2_LEN],
                           ff_real q_xz[FF_MAT4_LEN], ff_real q_y[FF_MAT2_LEN])
{
    FfPmpStep step;
    ff_real n_xz[FF_MAT4_LEN];
    ff_real n_y[FF_MAT2_LEN];
    ff_real t_xz[FF_MAT4_LEN];
    ff_real t_y[FF_MAT2_LEN];
    const ff_real bscale = FF_R(-0.5) / st->dtheta;
    int i;
    int k;

    if (st->mode != FF_PMP_EULER) {
        ff_pmp_pass_pq_exact(st, p_xz, p_y, q_xz, q_y);
    } else {
        /* euler, per step. k = 0: P(0) = Abar(0), Q(0) = Bbar(0), N(-1) = I */
        ff_pmp_step_euler(st, 0, &step);
        ff_pmp_identity(n_xz, n_y);
        for (i = 0; i < FF_MAT4_LEN; ++i) {
            p_xz[i] = step.abar_xz[i];
            q_xz[i] = FF_R(0.0);
        }
        for (i = 0; i < FF_MAT2_LEN; ++i) {
            p_y[i] = step.abar_y[i];
            q_y[i] = FF_R(0.0);
        }
        ff_pmp_add_bbar_m4(step.g_xz, n_xz, bscale, q_xz);
        ff_pmp_add_bbar_m2(step.g_y, n_y, bscale, q_y);

        for (k = 1; (k < FF_MAX_STEPS) && (k < st->steps); ++k) {
            ff_pmp_step_euler(st, k, &step);
            /* N(k-1) = Cbar(k-1) N(k-2) */
            ff_pmp_left_mul(step.cbar_xz, step.cbar_y, n_xz, n_y);
            /* P(k) = Abar(k) P(k-1) */
            ff_pmp_left_mul(step.abar_xz, step.abar_y, p_xz, p_y);
            /* Q(k) = Abar(k) Q(k-1) + Bbar(k) N(k-1) */
            ff_lvlh_mul4(step.abar_xz, q_xz, t_xz);
            ff_lvlh_mul2(step.abar_y, q_y, t_y);
            ff_pmp_add_bbar_m4(step.g_xz, n_xz, bscale, t_xz);
            ff_pmp_add_bbar_m2(step.g_y, n_y, bscale, t_y);
            for (i = 0; i < FF_MAT4_LEN; ++i) {
                q_xz[i] = t_xz[i];
            }
            for (i = 0; i < FF_MAT2_LEN; ++i) {
                q_y[i] = t_y[i];
            }
        }
    }
}

/** Per-spacecraft propagation state of the second pass (internal scaling). */
typedef struct {
    ff_real x[FF_MAX_SPACECRAFT * FF_STATE_DIM];   /* X(k) */
    ff_real lam[FF_MAX_SPACECRAFT * FF_STATE_DIM]; /* Lambda(k) */
} FfPmpSweep;

/** x <- m x for the in-plane (offset 0, dim 4) or out-of-plane (offset 4, dim 2) part of a state. */
static void ff_pmp_apply(const ff_real *m_xz, const ff_real *m_y, ff_real s[FF_STATE_DIM])
{
    ff_real t[FF_STATE_DIM];
    int i;
    for (i = 0; i < 4; ++i) {
        t[i] = (m_xz[i * 4] * s[0]) + (m_xz[(i * 4) + 1] * s[1]) + (m_xz[(i * 4) + 2] * s[2]) +
               (m_xz[(i * 4) + 3] * s[3]);
    }
    t[4] = (m_y[0] * s[4]) + (m_y[1] * s[5]);
    t[5] = (m_y[2] * s[4]) + (m_y[3] * s[5]);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        s[i] = t[i];
    }
}

/** Avoidance part of a sweep (NULL for the energy-only plan of ff_pmp_plan()). */
typedef struct {
    int forcing;        /* the plan's costate gets D from ref (eq. 16 with Dbar) */
    int update;         /* 1: relax ref in place towards the plan, ref += omega (X - ref); 2: ref = X */
    int next_sv;        /* accumulate S(n-1) of the (updated) ref: zero start, D forcing only */
    int stats_ref;      /* closest-approach statistics of ref instead of the plan */
    int n_sc;
    FfPmpDiscretization mode;
    ff_real omega;      /* relaxation of the update */
    ff_real delta_int;  /* Gamma^8 delta0: the weight in the internal scaling */
    ff_real rho_min;    /* [m] */
    ff_real *ref;       /* (n+1) N positions (x, y, z) LVLH_D [m], 3 (k N + i) */
    /* results */
    ff_real residual;   /* max |X(k) - ref(k)| before the update [m] */
    ff_real closest2;   /* squared closest approach [m^2] */
    int ci;
    int cj;
    int ck;
    ff_real pen_sum;    /* sum over interior nodes of sum_pairs (rho - rho_min)^2 [m^2] (plan or ref) */
    int next_active;    /* a pair of the updated ref is closer than rho_min at an interior node */
    int stats_active;   /* a pair of the swept positions (plan or ref) is inside rho_min at an interior node */
    ff_real s[FF_MAX_SPACECRAFT * FF_STATE_DIM];  /* S recurrence state X part (internal) */
    ff_real w[FF_MAX_SPACECRAFT * FF_STATE_DIM];  /* V recurrence state Lambda part (internal) */
    ff_real dp_prev[FF_MAX_SPACECRAFT * FF_STATE_DIM]; /* euler: D(ref(k-1)) of the plan */
    ff_real dn_prev[FF_MAX_SPACECRAFT * FF_STATE_DIM]; /* euler: D(ref(k-1)) of the next S/V */
} FfPmpAvoidCtx;

/** Position (x, y, z) LVLH_D of a state [x, x', z, z', y, y']. */
static void ff_pmp_pos(const ff_real s[FF_STATE_DIM], ff_real p[3])
{
    p[0] = s[FF_LVLHD_X];
    p[1] = s[FF_LVLHD_Y];
    p[2] = s[FF_LVLHD_Z];
}

/**
 * D = -dL/dX of the avoidance penalty at one node (internal scaling), on the position
 * slots of each state: for each pair i < j with rho_ij < rho_min,
 * D_i += 2 delta (rho_min - rho_ij) e_ij, D_j -= the same, e_ij = (r_i - r_j)/rho_ij, or
 * +x_D when rho_ij < FF_PMP_COINCIDENT_REL rho_min (no division by a vanishing distance).
 * Returns 1 if any pair is active.
 */
static int ff_pmp_avoid_d(const ff_real *pos, int n_sc, ff_real rho_min, ff_real delta,
                          ff_real d[FF_MAX_SPACECRAFT * FF_STATE_DIM])
{
    const ff_real rho_min2 = rho_min * rho_min;
    const ff_real eps = FF_R(FF_PMP_COINCIDENT_REL) * rho_min;
    int active = 0;
    int i;
    int j;
    for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
        d[i] = FF_R(0.0);
    }
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
        for (j = i + 1; (j < FF_MAX_SPACECRAFT) && (j < n_sc); ++j) {
            ff_real dx = pos[(i * 3) + 0] - pos[(j * 3) + 0];
            ff_real dy = pos[(i * 3) + 1] - pos[(j * 3) + 1];
            ff_real dz = pos[(i * 3) + 2] - pos[(j * 3) + 2];
            ff_real r2 = (dx * dx) + (dy * dy) + (dz * dz);
            if (r2 < rho_min2) {
                ff_real r = FF_SQRT(r2);
                ff_real gx;
                ff_real gy;
                ff_real gz;
                ff_real mag = FF_R(2.0) * delta * (rho_min - r);
                if (r > eps) {
                    gx = mag * (dx / r);
                    gy = mag * (dy / r);
                    gz = mag * (dz / r);
                } else {
                    gx = mag; /* coincident: +x_D for i, -x_D for j */
                    gy = FF_R(0.0);
                    gz = FF_R(0.0);
                }
                d[(i * FF_STATE_DIM) + FF_LVLHD_X] += gx;
                d[(i * FF_STATE_DIM) + FF_LVLHD_Y] += gy;
                d[(i * FF_STATE_DIM) + FF_LVLHD_Z] += gz;
                d[(j * FF_STATE_DIM) + FF_LVLHD_X] -= gx;
                d[(j * FF_STATE_DIM) + FF_LVLHD_Y] -= gy;
                d[(j * FF_STATE_DIM) + FF_LVLHD_Z] -= gz;
                active = 1;
            } else {
                /* pair inactive */
            }
        }
    }
    return active;
}

/** Closest pair and penalty sum (interior nodes only) of N positions at node k. */
static void ff_pmp_avoid_stats(const ff_real *pos, int k, int steps, FfPmpAvoidCtx *av)
{
    const ff_real rho_min2 = av->rho_min * av->rho_min;
    int i;
    int j;
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < av->n_sc); ++i) {
        for (j = i + 1; (j < FF_MAX_SPACECRAFT) && (j < av->n_sc); ++j) {
            ff_real dx = pos[(i * 3) + 0] - pos[(j * 3) + 0];
            ff_real dy = pos[(i * 3) + 1] - pos[(j * 3) + 1];
            ff_real dz = pos[(i * 3) + 2] - pos[(j * 3) + 2];
            ff_real r2 = (dx * dx) + (dy * dy) + (dz * dz);
            if ((av->ci < 0) || (r2 < av->closest2)) {
                av->closest2 = r2;
                av->ci = i;
                av->cj = j;
                av->ck = k;
            } else {
                /* not closer */
            }
            if ((r2 < rho_min2) && (k > 0) && (k < steps)) {
                ff_real e = av->rho_min - FF_SQRT(r2);
                av->pen_sum += e * e;
                av->stats_active = 1;
            } else {
                /* outside the penalty */
            }
        }
    }
}

/**
 * Node k of a sweep, before step k: statistics, residual and relaxation of ref(k),
 * and the D(k) of the plan (from ref(k) before its update) and of the next S/V
 * (from ref(k) after it). x holds the plan's X(k) (NULL when no plan is swept).
 */
static void ff_pmp_avoid_node(FfPmpAvoidCtx *av, const ff_real *x, int k, int steps,
                              ff_real dp[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                              ff_real dn[FF_MAX_SPACECRAFT * FF_STATE_DIM])
{
    ff_real *ref = (av->ref != NULL) ? &av->ref[k * av->n_sc * 3] : NULL;
    ff_real pos[FF_MAX_SPACECRAFT * 3];
    int i;
    int c;
    for (i = 0; i < (FF_MAX_SPACECRAFT * 3); ++i) {
        pos[i] = FF_R(0.0);
    }
    if (ref == NULL) {
        /* ::FF_PMP_AVOID_OFF: statistics of the plan only (forcing, update, next_sv all 0) */
        ref = pos;
    } else {
        /* reference given */
    }
    if (av->forcing != 0) {
        (void)ff_pmp_avoid_d(ref, av->n_sc, av->rho_min, av->delta_int, dp);
    } else {
        /* plan without penalty */
    }
    if (x != NULL) {
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < av->n_sc); ++i) {
            ff_pmp_pos(&x[i * FF_STATE_DIM], &pos[i * 3]);
        }
    } else {
        /* no plan */
    }
    if ((av->stats_ref != 0) || (x == NULL)) {
        ff_pmp_avoid_stats(ref, k, steps, av);
    } else {
        ff_pmp_avoid_stats(pos, k, steps, av);
    }
    if ((av->update != 0) && (x != NULL)) {
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < av->n_sc); ++i) {
            ff_real e2 = FF_R(0.0);
            ff_real e;
            for (c = 0; c < 3; ++c) {
                ff_real dd = pos[(i * 3) + c] - ref[(i * 3) + c];
                if (av->update == 2) {
                    ref[(i * 3) + c] = pos[(i * 3) + c]; /* first reference: a copy of the plan */
                    dd = FF_R(0.0);
                } else {
                    ref[(i * 3) + c] += av->omega * dd;
                }
                e2 += dd * dd;
            }
            e = FF_SQRT(e2);
            av->residual = (e > av->residual) ? e : av->residual;
        }
    } else {
        /* reference kept */
    }
    if (av->next_sv != 0) {
        int act = ff_pmp_avoid_d(ref, av->n_sc, av->rho_min, av->delta_int, dn);
        if ((act != 0) && (k > 0) && (k < steps)) {
            av->next_active = 1;
        } else {
            /* inactive, or an end node */
        }
    } else {
        /* no next S/V */
    }
}

/**
 * One step's operators for the second pass. euler: the step's matrices Abar(k), G(k),
 * Cbar(k-1). exact: the block frame of ff_pmp_pass_pq_exact, so that both passes use the
 * same operators to the last bit: in a block [s, e), the state is carried as
 * Y(k) = F(s) c(k) with X(k) = T(k, s) Y(k), T(k, s) = F(k) F(s)^-1, and
 * Y(k+1) = Y(k) + F(s) H(k) v(k) (exact transition of a control held over the step);
 * the costate as nu(k) = F(s)^-T F(k+1)^T Lambda(k), so that v(k) = bscale (F(s) H(k))^T nu(k)
 * (= bscale G(k)^T Lambda(k)), constant without avoidance and moved by
 * nu += dtheta T(k, s)^T D(k) with it (Lambda(k) = Cbar(k-1) (Lambda(k-1) + dtheta D(k)));
 * at a block end Y = X(e) and nu = A_b^-T nu, nu(0) = Abar(0)^T Lambda(0).
 */
typedef struct {
    FfPmpStep step;              /* euler: Abar(k), G(k), Cbar(k-1); exact: abar = T(k+1, s)
                                  * (= A_b at a block end), g = F(s) H(k), cbar (block end
                                  * only) = A_b^-T = (F(s) F(e)^-1)^T */
    ff_real t0_xz[FF_MAT4_LEN];  /* exact: T(k, s) (identity at k = s) */
    ff_real t0_y[FF_MAT2_LEN];
    int block_end;               /* exact: theta_k+1 ends a block (an anchor, or theta2) */
    int need_x;                  /* exact: X(k+1) wanted at every step (outputs, avoidance);
                                  * else only at block ends (T(k+1, s) skipped in between) */
} FfPmpFrame;

/** Start of the second pass: T(1, 0) of the first step will follow T(0, 0) = I. */
static void ff_pmp_frame_init(FfPmpFrame *fr, int need_x)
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
static void ff_pmp_frame_step(FfPmpStepper *st, int k, FfPmpFrame *fr)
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

/** out = m^T s for the in-plane and out-of-plane parts of a state. */
static void ff_pmp_apply_t(const ff_real *m_xz, const ff_real *m_y, const ff_real s[FF_STATE_DIM],
                           ff_real out[FF_STATE_DIM])
{
    int i;
    for (i = 0; i < 4; ++i) {
        out[i] = (m_xz[i] * s[0]) + (m_xz[4 + i] * s[1]) + (m_xz[8 + i] * s[2]) +
                 (m_xz[12 + i] * s[3]);
    }
    out[4] = (m_y[0] * s[4]) + (m_y[2] * s[5]);
    out[5] = (m_y[1] * s[4]) + (m_y[3] * s[5]);
}

/**
 * Costate of step k (eq. 16, Dbar = dtheta D; d_k, d_km1 NULL without the avoidance term).
 * euler, k >= 1: Lambda = Cbar Lambda + dth D(k-1). exact: k = 0, nu(0) = Abar(0)^T Lambda(0);
 * k >= 1, nu += dth T(k, s)^T D(k).
 */
static void ff_pmp_costate(FfPmpDiscretization mode, const FfPmpFrame *fr, int k, ff_real dth,
                           const ff_real *d_k, const ff_real *d_km1, ff_real lam[FF_STATE_DIM])
{
    ff_real t[FF_STATE_DIM];
    int j;
    if (mode == FF_PMP_EULER) {
        if (k > 0) {
            ff_pmp_apply(fr->step.cbar_xz, fr->step.cbar_y, lam);
        } else {
            /* Lambda(0) from eq. (19) */
        }
        if ((k > 0) && (d_km1 != NULL)) {
            for (j = 0; j < FF_STATE_DIM; ++j) {
                lam[j] += dth * d_km1[j];
            }
        } else {
            /* no avoidance term */
        }
    } else if (k == 0) {
        ff_pmp_apply_t(fr->step.abar_xz, fr->step.abar_y, lam, t);
        for (j = 0; j < FF_STATE_DIM; ++j) {
            lam[j] = t[j];
        }
    } else if (d_k != NULL) {
        ff_pmp_apply_t(fr->t0_xz, fr->t0_y, d_k, t);
        for (j = 0; j < FF_STATE_DIM; ++j) {
            lam[j] += dth * t[j];
        }
    } else {
        /* exact without the avoidance term: nu constant within a block */
    }
}

/**
 * Control and state of step k for one spacecraft: v = bscale G^T Lambda (eq. 13, internal
 * scaling) and X(k+1). euler: X = Abar X + G v. exact: Y += F(s) H v, X = T(k+1, s) Y, and
 * at a block end Y = X, nu = A_b^-T nu (y unused in euler).
 */
static void ff_pmp_advance(FfPmpDiscretization mode, const FfPmpFrame *fr, ff_real bscale,
                           ff_real lam[FF_STATE_DIM], ff_real x[FF_STATE_DIM],
                           ff_real y[FF_STATE_DIM], ff_real v[3])
{
    const ff_real *g_xz = fr->step.g_xz;
    const ff_real *g_y = fr->step.g_y;
    ff_real *acc = (mode == FF_PMP_EULER) ? x : y;
    int j;
    /* (v_x, v_z) in-plane, v_y out-of-plane */
    v[0] = bscale * ((g_xz[0] * lam[0]) + (g_xz[2] * lam[1]) + (g_xz[4] * lam[2]) +
                     (g_xz[6] * lam[3]));
    v[1] = bscale * ((g_xz[1] * lam[0]) + (g_xz[3] * lam[1]) + (g_xz[5] * lam[2]) +
                     (g_xz[7] * lam[3]));
    v[2] = bscale * ((g_y[0] * lam[4]) + (g_y[1] * lam[5]));
    if (mode == FF_PMP_EULER) {
        ff_pmp_apply(fr->step.abar_xz, fr->step.abar_y, x);
    } else {
        /* Y accumulates the inputs */
    }
    for (j = 0; j < 4; ++j) {
        acc[j] += (g_xz[j * 2] * v[0]) + (g_xz[(j * 2) + 1] * v[1]);
    }
    acc[4] += g_y[0] * v[2];
    acc[5] += g_y[1] * v[2];
    if ((mode != FF_PMP_EULER) && ((fr->need_x != 0) || (fr->block_end != 0))) {
        for (j = 0; j < FF_STATE_DIM; ++j) {
            x[j] = y[j];
        }
        ff_pmp_apply(fr->step.abar_xz, fr->step.abar_y, x);
        if (fr->block_end != 0) {
            for (j = 0; j < FF_STATE_DIM; ++j) {
                y[j] = x[j];
            }
            ff_pmp_apply(fr->step.cbar_xz, fr->step.cbar_y, lam);
        } else {
            /* inside a block */
        }
    } else {
        /* euler: X advanced in place; exact: X(k+1) not wanted between block ends */
    }
}

/**
 * Second pass (one sweep of the steps): Lambda(k), U(k) (eq. 13), X(k) (eq. 15 = eq. 17),
 * clamp (eq. 9), outputs, cost and planned miss; with av, also the avoidance term of the
 * plan, the relaxation of the reference and the S(n-1) of the next reference (av->s).
 * With do_plan = 0 only the avoidance part runs (S/V of a given reference).
 */
static FfStatus ff_pmp_pass_controls(FfPmpStepper *st, const FfPmpProblem *pb, ff_real gamma4,
                                     FfPmpSweep *sw, FfPmpPlan *plan, FfPmpOutputs *outputs,
                                     FfPmpAvoidCtx *av, int do_plan)
{
    FfStatus status = FF_OK;
    FfPmpFrame fr;
    const int n_sc = pb->num_spacecraft;
    const int n = pb->steps;
    const ff_real bscale = FF_R(-0.5) / st->dtheta;
    ff_real *traj = ((outputs != NULL) && (do_plan != 0)) ? outputs->traj_lvlhd_dth : NULL;
    ff_real *u_out = ((outputs != NULL) && (do_plan != 0)) ? outputs->u_lvlhd_mps2 : NULL;
    ff_real *uc_out = ((outputs != NULL) && (do_plan != 0)) ? outputs->u_clamped_lvlhd_mps2 : NULL;
    ff_real dp[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real dn[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real yv[FF_MAX_SPACECRAFT * FF_STATE_DIM]; /* exact: Y(k) of the plan, block frame */
    int need_x;
    ff_real cost = FF_R(0.0);
    ff_real umax = FF_R(0.0);
    int clamped = 0;
    int i;
    int j;
    int k;

    if (traj != NULL) {
        for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < (n_sc * FF_STATE_DIM)); ++i) {
            traj[i] = sw->x[i];
        }
    } else {
        /* trajectory not requested */
    }
    if (av != NULL) {
        av->residual = FF_R(0.0);
        av->closest2 = FF_R(0.0);
        av->ci = -1;
        av->cj = -1;
        av->ck = -1;
        av->pen_sum = FF_R(0.0);
        av->next_active = 0;
        av->stats_active = 0;
        for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
            av->s[i] = FF_R(0.0);
            av->w[i] = FF_R(0.0);
            av->dp_prev[i] = FF_R(0.0);
            av->dn_prev[i] = FF_R(0.0);
            dp[i] = FF_R(0.0);
            dn[i] = FF_R(0.0);
        }
    } else {
        /* energy-only plan */
    }
    for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
        yv[i] = sw->x[i]; /* Y(0) = X(0) */
    }
    /* X(k) at every node for the trajectory output and the avoidance term, else at block ends */
    if ((traj != NULL) || (av != NULL)) {
        need_x = 1;
    } else {
        need_x = 0;
    }
    ff_pmp_frame_init(&fr, need_x);
    for (k = 0; (k < FF_MAX_STEPS) && (k < n); ++k) {
        ff_pmp_frame_step(st, k, &fr);
        if (av != NULL) {
            ff_pmp_avoid_node(av, (do_plan != 0) ? sw->x : NULL, k, n, dp, dn);
        } else {
            /* no avoidance */
        }
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc) && (do_plan != 0); ++i) {
            ff_real *x = &sw->x[i * FF_STATE_DIM];
            ff_real *lam = &sw->lam[i * FF_STATE_DIM];
            ff_real v[3];
            ff_real u[3];
            ff_real f[3];
            ff_real fc[3];
            ff_real inv_m = FF_R(1.0) / pb->mass_kg[i];
            const ff_real *d_k = NULL;
            const ff_real *d_km1 = NULL;
            FfStatus cs;
            if ((av != NULL) && (av->forcing != 0)) {
                d_k = &dp[i * FF_STATE_DIM];
                d_km1 = &av->dp_prev[i * FF_STATE_DIM];
            } else {
                /* no avoidance term in the plan's costate */
            }
            ff_pmp_costate(st->mode, &fr, k, st->dtheta, d_k, d_km1, lam);
            ff_pmp_advance(st->mode, &fr, bscale, lam, x, &yv[i * FF_STATE_DIM], v);
            /* physical U in LVLH_D (x, y, z) [m/s^2] */
            u[0] = v[0] / gamma4;
            u[1] = v[2] / gamma4;
            u[2] = v[1] / gamma4;
            for (j = 0; j < 3; ++j) {
                cost += st->dtheta * u[j] * u[j];
                if (FF_FABS(u[j]) > umax) {
                    umax = FF_FABS(u[j]);
                } else {
                    /* not larger */
                }
                f[j] = u[j] * pb->mass_kg[i];
            }
            /* eq. (9): per-axis dead band and saturation on the force [N] */
            cs = ff_clamp_thrust(FF_CLAMP_PER_AXIS, f, pb->u_min_n, pb->u_max_n, fc, NULL);
            if (cs != FF_OK) {
                status = cs; /* only a non-finite command can fail here */
            } else {
                /* clamped */
            }
            for (j = 0; j < 3; ++j) {
                if (fc[j] != f[j]) {
                    clamped++;
                } else {
                    /* unchanged */
                }
                if (ff_is_finite(fc[j] * inv_m) == 0) {
                    /* finite inputs, overflowing command (1/mass or the force) */
                    status = FF_ERR_NOT_FINITE;
                } else {
                    /* finite clamped command */
                }
                if (u_out != NULL) {
                    u_out[(((k * n_sc) + i) * 3) + j] = u[j];
                } else {
                    /* not requested */
                }
                if (uc_out != NULL) {
                    uc_out[(((k * n_sc) + i) * 3) + j] = fc[j] * inv_m;
                } else {
                    /* not requested */
                }
            }
            if (ff_all_finite(x, FF_STATE_DIM) == 0) {
                /* the planned trajectory overflowed */
                status = FF_ERR_NOT_FINITE;
            } else {
                /* finite state */
            }
            if (traj != NULL) {
                for (j = 0; j < FF_STATE_DIM; ++j) {
                    traj[((((k + 1) * n_sc) + i) * FF_STATE_DIM) + j] = x[j];
                }
            } else {
                /* not requested */
            }
        }
        if ((av != NULL) && (av->next_sv != 0)) {
            /* S(k) = Abar S(k-1) + Bbar V(k-1), V(k-1) = Cbar V(k-2) + Dbar: zero start */
            for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
                ff_real v[3];
                ff_real xs[FF_STATE_DIM]; /* exact: X of S(k); av->s holds Y, X at block ends */
                ff_real *xp = (st->mode == FF_PMP_EULER) ? &av->s[i * FF_STATE_DIM] : xs;
                /* V(-1) = 0: the k = 0 step leaves it zero */
                ff_pmp_costate(st->mode, &fr, k, st->dtheta, &dn[i * FF_STATE_DIM],
                               &av->dn_prev[i * FF_STATE_DIM], &av->w[i * FF_STATE_DIM]);
                ff_pmp_advance(st->mode, &fr, bscale, &av->w[i * FF_STATE_DIM], xp,
                               &av->s[i * FF_STATE_DIM], v);
            }
        } else {
            /* no next S/V */
        }
        if (av != NULL) {
            for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
                av->dp_prev[i] = dp[i];
                av->dn_prev[i] = dn[i];
            }
        } else {
            /* no avoidance */
        }
    }
    if (av != NULL) {
        /* node n (theta2): statistics, residual and update only (D not used) */
        ff_pmp_avoid_node(av, (do_plan != 0) ? sw->x : NULL, n, n, dp, dn);
    } else {
        /* no avoidance */
    }
    if (do_plan != 0) {
        /* planned miss X(n) - b */
        plan->miss_pos_m = FF_R(0.0);
        plan->miss_vel_m_rad = FF_R(0.0);
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
            ff_real dpos = FF_R(0.0);
            ff_real dvel = FF_R(0.0);
            for (j = 0; j < FF_STATE_DIM; j += 2) {
                ff_real ep = sw->x[(i * FF_STATE_DIM) + j] -
                             pb->target_lvlhd_dth[(i * FF_STATE_DIM) + j];
                ff_real ev = sw->x[(i * FF_STATE_DIM) + j + 1] -
                             pb->target_lvlhd_dth[(i * FF_STATE_DIM) + j + 1];
                dpos += ep * ep;
                dvel += ev * ev;
            }
            dpos = FF_SQRT(dpos);
            dvel = FF_SQRT(dvel);
            plan->miss_pos_m = (dpos > plan->miss_pos_m) ? dpos : plan->miss_pos_m;
            plan->miss_vel_m_rad = (dvel > plan->miss_vel_m_rad) ? dvel : plan->miss_vel_m_rad;
        }
        plan->cost_energy = cost;
        plan->max_accel_mps2 = umax;
        plan->clamped_count = clamped;
        plan->clamped_fraction = (ff_real)clamped / ((ff_real)3 * (ff_real)n_sc * (ff_real)n);
        if ((status == FF_OK) &&
            ((ff_is_finite(cost) == 0) || (ff_is_finite(plan->miss_pos_m) == 0) ||
             (ff_is_finite(plan->miss_vel_m_rad) == 0))) {
            status = FF_ERR_NOT_FINITE;
        } else if (status == FF_OK) {
            /* a plan that misses its own target by more than FF_PMP_MISS_REL of the state
               scale (cancellation in b - P a - S that cond_xz does not see) is refused */
            const ff_real bound = (FF_R(FF_PMP_MISS_REL) * ff_pmp_state_scale(pb)) +
                                  FF_R(FF_PMP_MISS_ABS_M);
            if ((plan->miss_pos_m > bound) || (plan->miss_vel_m_rad > bound)) {
                status = FF_ERR_ILL_CONDITIONED;
            } else {
                /* target met */
            }
        } else {
            /* an earlier error */
        }
    } else {
        /* S/V only */
    }
    return status;
}

FfStatus ff_pmp_plan(const FfOrbit *orbit, const FfPmpProblem *problem, FfPmpWork *work,
                     FfPmpPlan *plan, FfPmpOutputs *outputs)
{
    FfStatus status = FF_OK;
    FfPmpStepper st;
    FfPmpSweep sw;
    ff_real p_xz[FF_MAT4_LEN];
    ff_real p_y[FF_MAT2_LEN];
    ff_real q_xz[FF_MAT4_LEN];
    ff_real q_y[FF_MAT2_LEN];
    ff_real gamma4 = FF_R(1.0);
    ff_real gamma8 = FF_R(1.0);
    ff_real cond_xz = FF_R(0.0);
    ff_real cond_y = FF_R(0.0);
    int n_sc = 0;
    int i;
    int j;

    if (plan != NULL) {
        ff_pmp_zero_plan(plan);
    } else {
        /* reported below */
    }
    if ((orbit == NULL) || (problem == NULL) || (work == NULL) || (plan == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_pmp_check_problem(problem);
    } else {
        /* earlier error reported */
    }
    if ((status == FF_OK) && (outputs != NULL)) {
        const int n_sc_chk = problem->num_spacecraft;
        const int n_chk = problem->steps;
        status = ff_pmp_check_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                                     (n_chk + 1) * n_sc_chk * FF_STATE_DIM);
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity,
                                         n_chk * n_sc_chk * 3);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_clamped_lvlhd_mps2,
                                         outputs->u_clamped_capacity, n_chk * n_sc_chk * 3);
        } else {
            /* reported */
        }
    } else {
        /* earlier error, or no outputs */
    }

    if (status == FF_OK) {
        n_sc = problem->num_spacecraft;
        gamma4 = (orbit->eta * orbit->eta * orbit->eta) / orbit->n_rad_s;
        gamma4 = gamma4 * gamma4; /* Gamma^4 = (1-e^2)^3 / n^2 [s^2] */
        gamma8 = gamma4 * gamma4;
        ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                            problem->theta2_rad, problem->steps);
        ff_pmp_pass_pq(&st, p_xz, p_y, q_xz, q_y);
        /* eq. (19) per spacecraft and block: Q(n-1) Lambda(0) = b - P(n-1) a (S = 0) */
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc) && (status == FF_OK); ++i) {
            const ff_real *a = &problem->initial_lvlhd_dth[i * FF_STATE_DIM];
            const ff_real *b = &problem->target_lvlhd_dth[i * FF_STATE_DIM];
            ff_real rhs[FF_STATE_DIM];
            ff_real c1 = FF_R(0.0);
            ff_real c2 = FF_R(0.0);
            for (j = 0; j < FF_STATE_DIM; ++j) {
                rhs[j] = a[j];
            }
            ff_pmp_apply(p_xz, p_y, rhs);
            for (j = 0; j < FF_STATE_DIM; ++j) {
                rhs[j] = b[j] - rhs[j];
                sw.x[(i * FF_STATE_DIM) + j] = a[j];
            }
            status = ff_pmp_solve(FF_LVLH_XZ_DIM, q_xz, rhs, &sw.lam[i * FF_STATE_DIM], &c1, work);
            if (status == FF_OK) {
                status = ff_pmp_solve(FF_LVLH_Y_DIM, q_y, &rhs[4], &sw.lam[(i * FF_STATE_DIM) + 4],
                                      &c2, work);
            } else {
                /* reported */
            }
            cond_xz = (c1 > cond_xz) ? c1 : cond_xz;
            cond_y = (c2 > cond_y) ? c2 : cond_y;
        }
    } else {
        /* argument error reported */
    }
    if (status == FF_OK) {
        for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < (n_sc * FF_STATE_DIM)); ++i) {
            plan->lambda0[i] = sw.lam[i] / gamma8;
        }
        ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                            problem->theta2_rad, problem->steps);
        status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs, NULL, 1);
    } else {
        /* earlier error reported */
    }

    if (status == FF_OK) {
        plan->num_spacecraft = n_sc;
        plan->steps = problem->steps;
        plan->discretization = problem->discretization;
        plan->theta1_rad = problem->theta1_rad;
        plan->theta2_rad = problem->theta2_rad;
        plan->dtheta_rad = st.dtheta;
        plan->cond_xz = cond_xz;
        plan->cond_y = cond_y;
        plan->valid_marker = FF_PMP_PLAN_VALID_MARKER;
    } else {
        if (plan != NULL) {
            ff_pmp_zero_plan(plan);
        } else {
            /* nothing to zero */
        }
        if (outputs != NULL) {
            ff_pmp_zero_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                               FF_PMP_TRAJ_MAX_LEN);
            ff_pmp_zero_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity,
                               FF_PMP_CONTROL_MAX_LEN);
            ff_pmp_zero_buffer(outputs->u_clamped_lvlhd_mps2, outputs->u_clamped_capacity,
                               FF_PMP_CONTROL_MAX_LEN);
        } else {
            /* no outputs */
        }
    }
    return status;
}

FfStatus ff_pmp_avoidance_init(FfPmpAvoidance *avoid)
{
    FfStatus status = FF_OK;
    if (avoid == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        avoid->mode = FF_PMP_AVOID_OFF;
        avoid->rho_min_m = FF_R(50.0);
        avoid->delta0 = FF_R(0.0);
        avoid->relaxation = FF_R(0.5);
        avoid->adapt_relaxation = 1;
        avoid->warm_start = 0;
        avoid->max_iterations = FF_PMP_AVOID_MAX_ITER;
        avoid->tol_rel = FF_R(1.0e-3);
        avoid->auto_growth = FF_R(4.0);
        avoid->auto_fraction = FF_R(0.9);
    }
    return status;
}

/** Gamma^4 = (1-e^2)^3 / n^2 [s^2] of an initialised orbit. */
static ff_real ff_pmp_gamma4(const FfOrbit *orbit)
{
    ff_real g = (orbit->eta * orbit->eta * orbit->eta) / orbit->n_rad_s;
    return g * g;
}

FfStatus ff_pmp_avoidance_unit_weight(const FfOrbit *orbit, ff_real *delta0)
{
    FfStatus status = FF_OK;
    if (delta0 != NULL) {
        *delta0 = FF_R(0.0);
    } else {
        /* reported below */
    }
    if ((orbit == NULL) || (delta0 == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        ff_real g4 = ff_pmp_gamma4(orbit);
        *delta0 = FF_R(1.0) / (g4 * g4);
    } else {
        /* error reported */
    }
    return status;
}

/**
 * Argument checks of the avoidance settings (after the problem checks). The settings are
 * validated in every mode, ::FF_PMP_AVOID_OFF included (it uses none of them, but a NaN or
 * out-of-range setting is a bad input all the same); only the auto-specific ones (delta0 > 0,
 * continuation) and the reference are checked in their modes alone.
 */
FfStatus ff_pmp_check_avoid_values(const FfPmpAvoidance *av)
{
    FfStatus status = FF_OK;
    const FfPmpAvoidMode m = av->mode;
    if ((ff_is_finite(av->rho_min_m) == 0) || (ff_is_finite(av->delta0) == 0) ||
        (ff_is_finite(av->relaxation) == 0) || (ff_is_finite(av->tol_rel) == 0) ||
        (ff_is_finite(av->auto_growth) == 0) || (ff_is_finite(av->auto_fraction) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if (av->rho_min_m <= FF_R(0.0)) {
        status = FF_ERR_RHO_MIN_RANGE;
    } else if ((av->delta0 < FF_R(0.0)) ||
               ((m == FF_PMP_AVOID_AUTO) && (av->delta0 <= FF_R(0.0)))) {
        status = FF_ERR_WEIGHT_RANGE;
    } else if ((av->relaxation <= FF_R(0.0)) || (av->relaxation > FF_R(1.0))) {
        status = FF_ERR_RELAXATION_RANGE;
    } else if ((av->max_iterations < 1) || (av->max_iterations > FF_PMP_AVOID_MAX_ITER)) {
        status = FF_ERR_ITERATIONS_RANGE;
    } else if (av->tol_rel <= FF_R(0.0)) {
        status = FF_ERR_TOLERANCE_RANGE;
    } else if ((m == FF_PMP_AVOID_AUTO) &&
               ((av->auto_growth <= FF_R(1.0)) || (av->auto_fraction <= FF_R(0.0)) ||
                (av->auto_fraction > FF_R(1.0)))) {
        status = FF_ERR_CONTINUATION_RANGE;
    } else if ((av->warm_start != 0) && (av->warm_start != 1)) {
        status = FF_ERR_BAD_MODE;
    } else {
        status = FF_OK;
    }
    return status;
}

/** Mode, reference workspace, values, then the reference itself when it is read. */
static FfStatus ff_pmp_check_avoid(const FfPmpAvoidance *av, const FfPmpAvoidWork *aw,
                                   const FfPmpProblem *pb)
{
    FfStatus status = FF_OK;
    const FfPmpAvoidMode m = av->mode;
    if ((m != FF_PMP_AVOID_OFF) && (m != FF_PMP_AVOID_FIXED) && (m != FF_PMP_AVOID_AUTO) &&
        (m != FF_PMP_AVOID_REFERENCE)) {
        status = FF_ERR_BAD_MODE;
    } else if ((m != FF_PMP_AVOID_OFF) && (aw == NULL)) {
        status = FF_ERR_NULL_POINTER; /* only OFF runs without a reference workspace */
    } else {
        status = ff_pmp_check_avoid_values(av);
    }
    if ((status == FF_OK) &&
        ((m == FF_PMP_AVOID_REFERENCE) ||
         ((av->warm_start == 1) && ((m == FF_PMP_AVOID_FIXED) || (m == FF_PMP_AVOID_AUTO)))) &&
        (ff_all_finite(aw->ref_pos_lvlhd_m, (pb->steps + 1) * pb->num_spacecraft * 3) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else {
        /* checked, or no reference read */
    }
    return status;
}

/** Eq. (19) for every spacecraft and block: Q(n-1) Lambda(0) = rhs0 - s (s may be NULL). */
static FfStatus ff_pmp_solve_all(int n_sc, const ff_real q_xz[FF_MAT4_LEN],
                                 const ff_real q_y[FF_MAT2_LEN], const ff_real *rhs0,
                                 const ff_real *s, ff_real *lam, ff_real *lam0_copy,
                                 ff_real *cond_xz, ff_real *cond_y, FfPmpWork *work)
{
    FfStatus status = FF_OK;
    int i;
    int j;
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc) && (status == FF_OK); ++i) {
        ff_real rhs[FF_STATE_DIM];
        ff_real c1 = FF_R(0.0);
        ff_real c2 = FF_R(0.0);
        for (j = 0; j < FF_STATE_DIM; ++j) {
            rhs[j] = rhs0[(i * FF_STATE_DIM) + j];
            if (s != NULL) {
                rhs[j] -= s[(i * FF_STATE_DIM) + j];
            } else {
                /* S = 0 */
            }
        }
        status = ff_pmp_solve(FF_LVLH_XZ_DIM, q_xz, rhs, &lam[i * FF_STATE_DIM], &c1, work);
        if (status == FF_OK) {
            status = ff_pmp_solve(FF_LVLH_Y_DIM, q_y, &rhs[4], &lam[(i * FF_STATE_DIM) + 4], &c2,
                                  work);
        } else {
            /* reported */
        }
        *cond_xz = (c1 > *cond_xz) ? c1 : *cond_xz;
        *cond_y = (c2 > *cond_y) ? c2 : *cond_y;
        for (j = 0; j < FF_STATE_DIM; ++j) {
            lam0_copy[(i * FF_STATE_DIM) + j] = lam[(i * FF_STATE_DIM) + j]; /* Lambda(0), kept */
        }
    }
    return status;
}

static void ff_pmp_zero_report(FfPmpAvoidReport *r)
{
    r->mode = FF_PMP_AVOID_OFF;
    r->converged = 0;
    r->iterations = 0;
    r->auto_steps = 0;
    r->auto_reached = 0;
    r->endpoint_violation = 0;
    r->residual_m = FF_R(0.0);
    r->relaxation_final = FF_R(0.0);
    r->delta0_used = FF_R(0.0);
    r->cost_avoidance = FF_R(0.0);
    r->closest_m = FF_R(0.0);
    r->closest_i = 0;
    r->closest_j = 0;
    r->closest_step = 0;
    r->closest_theta_rad = FF_R(0.0);
    r->unprotected_closest_m = FF_R(0.0);
}

/** 1 if a pair of the states (6 per spacecraft) is closer than rho_min. */
static int ff_pmp_states_violate(const ff_real *states, int n_sc, ff_real rho_min)
{
    ff_real pos[FF_MAX_SPACECRAFT * 3];
    ff_real d[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    int i;
    for (i = 0; i < (FF_MAX_SPACECRAFT * 3); ++i) {
        pos[i] = FF_R(0.0);
    }
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
        ff_pmp_pos(&states[i * FF_STATE_DIM], &pos[i * 3]);
    }
    return ff_pmp_avoid_d(pos, n_sc, rho_min, FF_R(1.0), d);
}

/** Reset the plan's sweep state to X(0) = a (Lambda(0) comes from the solve). */
static void ff_pmp_reset_x(const FfPmpProblem *pb, FfPmpSweep *sw)
{
    int i;
    for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < (pb->num_spacecraft * FF_STATE_DIM));
         ++i) {
        sw->x[i] = pb->initial_lvlhd_dth[i];
    }
}

/** The damped iteration (modes FIXED and AUTO), after the avoidance-free plan's sweep. */
static FfStatus ff_pmp_avoid_iterate(FfPmpStepper *st, const FfOrbit *orbit, const FfPmpProblem *pb,
                                     const FfPmpAvoidance *avoid, const ff_real *q_xz,
                                     const ff_real *q_y, const ff_real *rhs0, ff_real gamma4,
                                     FfPmpWork *work, FfPmpSweep *sw, FfPmpAvoidCtx *av,
                                     FfPmpPlan *plan, FfPmpAvoidReport *report,
                                     FfPmpOutputs *outputs, ff_real *lam0, ff_real *cond_xz,
                                     ff_real *cond_y, ff_real *delta0)
{
    FfStatus status = FF_OK;
    const ff_real tol = avoid->tol_rel * avoid->rho_min_m;
    const ff_real omega_min = avoid->relaxation / FF_R(1024.0);
    const ff_real target2 = (avoid->auto_fraction * avoid->rho_min_m) *
                            (avoid->auto_fraction * avoid->rho_min_m);
    ff_real res_prev = FF_R(-1.0);
    int done = 0;
    int it;
    int i;

    av->omega = avoid->relaxation;
    report->converged = 0;
    report->auto_steps = 1;
    for (it = 0; (it < FF_PMP_AVOID_MAX_ITER) && (it < avoid->max_iterations) && (done == 0) &&
                 (status == FF_OK);
         ++it) {
        status = ff_pmp_solve_all(pb->num_spacecraft, q_xz, q_y, rhs0, av->s, sw->lam, lam0,
                                  cond_xz, cond_y, work);
        if (status == FF_OK) {
            ff_pmp_stepper_init(st, orbit, pb->discretization, pb->theta1_rad, pb->theta2_rad,
                                pb->steps);
            ff_pmp_reset_x(pb, sw);
            av->forcing = 1;
            av->update = 1;
            av->next_sv = 1;
            report->relaxation_final = av->omega;
            status = ff_pmp_pass_controls(st, pb, gamma4, sw, plan, outputs, av, 1);
        } else {
            /* solve failed */
        }
        if (status == FF_OK) {
            report->iterations = it + 1;
            report->residual_m = av->residual;
            report->converged = (av->residual <= tol) ? 1 : 0;
            if ((avoid->adapt_relaxation != 0) && (res_prev >= FF_R(0.0)) &&
                (av->residual >= res_prev)) {
                av->omega = ((FF_R(0.5) * av->omega) > omega_min) ? (FF_R(0.5) * av->omega)
                                                                : omega_min;
            } else if ((avoid->adapt_relaxation != 0) && (res_prev >= FF_R(0.0)) &&
                       (av->residual < (FF_R(0.5) * res_prev))) {
                /* fast decrease: grow back towards the caller's omega (keeps omega near the
                 * largest stable relaxation, which the slowest error modes need) */
                av->omega = ((FF_R(1.25) * av->omega) < avoid->relaxation) ? (FF_R(1.25) * av->omega)
                                                                        : avoid->relaxation;
            } else {
                /* omega kept */
            }
            res_prev = av->residual;
            if ((avoid->mode == FF_PMP_AVOID_AUTO) && (av->closest2 >= target2) &&
                (av->residual <= (FF_R(FF_PMP_AUTO_TOL_FACTOR) * tol))) {
                done = 1; /* a settled plan keeps the distance: the goal of the auto mode */
                report->auto_reached = 1;
            } else if ((avoid->mode == FF_PMP_AVOID_AUTO) && (report->endpoint_violation == 0) &&
                       (av->residual <= (FF_R(FF_PMP_AUTO_TOL_FACTOR) * tol)) &&
                       (report->auto_steps < FF_PMP_AUTO_MAX_STEPS)) {
                /* continuation: raise delta0; D is linear in delta0, so the S(n-1) of the
                 * relaxed reference just scales */
                *delta0 *= avoid->auto_growth;
                av->delta_int *= avoid->auto_growth;
                for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
                    av->s[i] *= avoid->auto_growth;
                }
                report->auto_steps++;
                report->converged = 0;
                res_prev = FF_R(-1.0);
            } else if (report->converged != 0) {
                done = 1;
            } else {
                /* iterate on */
            }
        } else {
            /* error reported */
        }
    }
    if (avoid->mode == FF_PMP_AVOID_AUTO) {
        /* auto_reached set when the goal was met */
    } else {
        report->auto_steps = 0;
    }
    return status;
}

FfStatus ff_pmp_plan_avoid(const FfOrbit *orbit, const FfPmpProblem *problem,
                           const FfPmpAvoidance *avoid, FfPmpWork *work,
                           FfPmpAvoidWork *avoid_work, FfPmpPlan *plan, FfPmpAvoidReport *report,
                           FfPmpOutputs *outputs)
{
    FfStatus status = FF_OK;
    FfPmpStepper st;
    FfPmpSweep sw;
    FfPmpAvoidCtx av;
    ff_real p_xz[FF_MAT4_LEN];
    ff_real p_y[FF_MAT2_LEN];
    ff_real q_xz[FF_MAT4_LEN];
    ff_real q_y[FF_MAT2_LEN];
    ff_real rhs0[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real lam0[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real gamma4 = FF_R(1.0);
    ff_real gamma8 = FF_R(1.0);
    ff_real cond_xz = FF_R(0.0);
    ff_real cond_y = FF_R(0.0);
    ff_real delta0 = FF_R(0.0);
    int n_sc = 0;
    int warm = 0;
    int iterate = 0;
    int i;
    int j;

    if (plan != NULL) {
        ff_pmp_zero_plan(plan);
    } else {
        /* reported below */
    }
    if (report != NULL) {
        ff_pmp_zero_report(report);
    } else {
        /* reported below */
    }
    if ((orbit == NULL) || (problem == NULL) || (avoid == NULL) || (work == NULL) ||
        (plan == NULL) || (report == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_pmp_check_problem(problem);
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        status = ff_pmp_check_avoid(avoid, avoid_work, problem);
    } else {
        /* earlier error reported */
    }
    if ((status == FF_OK) && (outputs != NULL)) {
        const int n_sc_chk = problem->num_spacecraft;
        const int n_chk = problem->steps;
        status = ff_pmp_check_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                                     (n_chk + 1) * n_sc_chk * FF_STATE_DIM);
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity,
                                         n_chk * n_sc_chk * 3);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_clamped_lvlhd_mps2,
                                         outputs->u_clamped_capacity, n_chk * n_sc_chk * 3);
        } else {
            /* reported */
        }
    } else {
        /* earlier error, or no outputs */
    }

    if (status == FF_OK) {
        n_sc = problem->num_spacecraft;
        gamma4 = ff_pmp_gamma4(orbit);
        gamma8 = gamma4 * gamma4;
        delta0 = (avoid->mode == FF_PMP_AVOID_OFF) ? FF_R(0.0) : avoid->delta0;
        av.n_sc = n_sc;
        av.mode = problem->discretization;
        av.omega = FF_R(1.0);
        av.delta_int = gamma8 * delta0;
        av.rho_min = avoid->rho_min_m;
        av.ref = (avoid->mode == FF_PMP_AVOID_OFF) ? NULL : avoid_work->ref_pos_lvlhd_m;
        av.forcing = 0;
        av.update = 0;
        av.next_sv = 0;
        av.stats_ref = 0;
        if (((avoid->mode == FF_PMP_AVOID_FIXED) || (avoid->mode == FF_PMP_AVOID_AUTO)) &&
            (avoid->warm_start == 1)) {
            warm = 1; /* r_1 = the caller's reference */
        } else {
            /* r_1 = the free plan (or no iteration) */
        }
        report->mode = avoid->mode;
        if (avoid->mode != FF_PMP_AVOID_OFF) {
            report->endpoint_violation =
                ((ff_pmp_states_violate(problem->initial_lvlhd_dth, n_sc, avoid->rho_min_m) != 0) ||
                 (ff_pmp_states_violate(problem->target_lvlhd_dth, n_sc, avoid->rho_min_m) != 0))
                    ? 1
                    : 0;
        } else {
            report->endpoint_violation = 0;
        }
        ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                            problem->theta2_rad, problem->steps);
        ff_pmp_pass_pq(&st, p_xz, p_y, q_xz, q_y);
        /* rhs0 = b - P(n-1) a per spacecraft (eq. 19 without S) */
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
            ff_real t[FF_STATE_DIM];
            for (j = 0; j < FF_STATE_DIM; ++j) {
                t[j] = problem->initial_lvlhd_dth[(i * FF_STATE_DIM) + j];
            }
            ff_pmp_apply(p_xz, p_y, t);
            for (j = 0; j < FF_STATE_DIM; ++j) {
                rhs0[(i * FF_STATE_DIM) + j] = problem->target_lvlhd_dth[(i * FF_STATE_DIM) + j] - t[j];
            }
        }
        ff_pmp_reset_x(problem, &sw);
        if (avoid->mode == FF_PMP_AVOID_REFERENCE) {
            /* S(n-1) of the given reference, then one plan with its D */
            av.next_sv = 1;
            av.stats_ref = 1;
            ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                                problem->theta2_rad, problem->steps);
            status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs, &av, 0);
            report->unprotected_closest_m = FF_SQRT(av.closest2);
            av.next_sv = 0;
            av.stats_ref = 0;
            av.forcing = 1;
        } else {
            /* the avoidance-free plan first (OFF: the only one); it becomes r_1 unless the
             * caller's reference is the warm start */
            av.update = ((avoid->mode == FF_PMP_AVOID_OFF) || (warm != 0)) ? 0 : 2;
            av.next_sv = ((avoid->mode == FF_PMP_AVOID_OFF) || (warm != 0)) ? 0 : 1;
        }
        if (status == FF_OK) {
            status = ff_pmp_solve_all(n_sc, q_xz, q_y, rhs0,
                                      (avoid->mode == FF_PMP_AVOID_REFERENCE) ? av.s : NULL,
                                      sw.lam, lam0, &cond_xz, &cond_y, work);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                                problem->theta2_rad, problem->steps);
            status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs, &av, 1);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            if (avoid->mode != FF_PMP_AVOID_REFERENCE) {
                report->unprotected_closest_m = FF_SQRT(av.closest2);
            } else {
                /* closest of the given reference kept */
            }
            const int free_active = (warm != 0) ? av.stats_active : av.next_active;
            report->converged = 1;
            if (((avoid->mode == FF_PMP_AVOID_FIXED) || (avoid->mode == FF_PMP_AVOID_AUTO)) &&
                (free_active != 0) && (delta0 > FF_R(0.0))) {
                iterate = 1;
                if (warm != 0) {
                    /* S(n-1) of the caller's reference r_1 (no plan swept) */
                    av.update = 0;
                    av.next_sv = 1;
                    av.stats_ref = 1;
                    ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                                        problem->theta2_rad, problem->steps);
                    status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs, &av, 0);
                    av.stats_ref = 0;
                } else {
                    /* r_1 = the free plan, its S(n-1) accumulated by the free sweep */
                }
            } else {
                /* nothing to iterate */
            }
            if ((status == FF_OK) && (iterate != 0)) {
                status = ff_pmp_avoid_iterate(&st, orbit, problem, avoid, q_xz, q_y, rhs0, gamma4,
                                              work, &sw, &av, plan, report, outputs, lam0,
                                              &cond_xz, &cond_y, &delta0);
            } else if (avoid->mode == FF_PMP_AVOID_AUTO) {
                /* no pair inside rho_min at an interior node: the free plan is the answer */
                report->auto_steps = 1;
                report->auto_reached =
                    (av.closest2 >= ((avoid->auto_fraction * avoid->rho_min_m) *
                                     (avoid->auto_fraction * avoid->rho_min_m)))
                        ? 1
                        : 0;
            } else {
                /* OFF, REFERENCE, or nothing to avoid */
            }
        } else {
            /* reported */
        }
    } else {
        /* argument error reported */
    }

    if (status == FF_OK) {
        for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < (n_sc * FF_STATE_DIM)); ++i) {
            plan->lambda0[i] = lam0[i] / gamma8;
        }
        plan->num_spacecraft = n_sc;
        plan->steps = problem->steps;
        plan->discretization = problem->discretization;
        plan->theta1_rad = problem->theta1_rad;
        plan->theta2_rad = problem->theta2_rad;
        plan->dtheta_rad = st.dtheta;
        plan->cond_xz = cond_xz;
        plan->cond_y = cond_y;
        plan->valid_marker = FF_PMP_PLAN_VALID_MARKER;
        report->delta0_used = delta0;
        report->cost_avoidance = (avoid->mode == FF_PMP_AVOID_OFF)
                                     ? FF_R(0.0)
                                     : (st.dtheta * delta0 * av.pen_sum);
        if (n_sc > 1) {
            report->closest_m = FF_SQRT(av.closest2);
            report->closest_i = av.ci;
            report->closest_j = av.cj;
            report->closest_step = av.ck;
            report->closest_theta_rad = ff_pmp_theta(&st, av.ck);
        } else {
            report->closest_m = FF_R(0.0);
            report->unprotected_closest_m = FF_R(0.0);
            report->closest_i = -1;
            report->closest_j = -1;
            report->closest_step = -1;
            report->closest_theta_rad = FF_R(0.0);
        }
        if ((ff_is_finite(report->closest_m) == 0) || (ff_is_finite(report->cost_avoidance) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else {
            /* finite */
        }
    } else {
        /* reported */
    }
    if (status != FF_OK) {
        if (plan != NULL) {
            ff_pmp_zero_plan(plan);
        } else {
            /* nothing to zero */
        }
        if (report != NULL) {
            ff_pmp_zero_report(report);
        } else {
            /* nothing to zero */
        }
        if (outputs != NULL) {
            ff_pmp_zero_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                               FF_PMP_TRAJ_MAX_LEN);
            ff_pmp_zero_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity,
                               FF_PMP_CONTROL_MAX_LEN);
            ff_pmp_zero_buffer(outputs->u_clamped_lvlhd_mps2, outputs->u_clamped_capacity,
                               FF_PMP_CONTROL_MAX_LEN);
        } else {
            /* no outputs */
        }
    } else {
        /* success */
    }
    return status;
}

FfStatus ff_pmp_resample_reference(FfPmpAvoidWork *work, int num_spacecraft, ff_real theta_old_rad,
                                   int steps_old, ff_real theta_new_rad, int steps_new,
                                   ff_real theta2_rad)
{
    FfStatus status = FF_OK;
    if (work == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else if ((ff_is_finite(theta_old_rad) == 0) || (ff_is_finite(theta_new_rad) == 0) ||
               (ff_is_finite(theta2_rad) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((num_spacecraft < 1) || (num_spacecraft > FF_MAX_SPACECRAFT)) {
        status = FF_ERR_SPACECRAFT_RANGE;
    } else if ((steps_old < FF_PMP_MIN_STEPS) || (steps_old > FF_MAX_STEPS) ||
               (steps_new < FF_PMP_MIN_STEPS) || (steps_new > steps_old)) {
        status = FF_ERR_STEPS_RANGE;
    } else if ((theta_new_rad < theta_old_rad) || (theta2_rad <= theta_new_rad)) {
        status = FF_ERR_ANGLE_ORDER;
    } else if (ff_all_finite(work->ref_pos_lvlhd_m, (steps_old + 1) * num_spacecraft * 3) == 0) {
        status = FF_ERR_NOT_FINITE;
    } else {
        ff_real *ref = work->ref_pos_lvlhd_m;
        const int len = num_spacecraft * 3;
        const ff_real span_old = theta2_rad - theta_old_rad;
        const ff_real span_new = theta2_rad - theta_new_rad;
        const ff_real last_step = (ff_real)steps_old - FF_R(1.0); /* index of the last old step */
        int k;
        int i;
        for (k = 0; (k <= FF_MAX_STEPS) && (k <= steps_new); ++k) {
            /* old-grid coordinate of new node k (ff_pmp_theta's node formula on both grids) */
            const ff_real th = theta_new_rad + (span_new * ((ff_real)k / (ff_real)steps_new));
            const ff_real s = ((th - theta_old_rad) / span_old) * (ff_real)steps_old;
            const ff_real jr = FF_FLOOR(s);
            ff_real w;
            int j;
            if (k == steps_new) {
                j = steps_old - 1; /* theta2: old node steps_old itself (w = 1) */
                w = FF_R(1.0);
            } else {
                if (jr >= last_step) {
                    j = steps_old - 1; /* last old step (rounding near theta2) */
                } else if (jr < (ff_real)k) {
                    j = k; /* rounding below node k; s >= k exactly (see the header) */
                } else {
                    j = (int)jr;
                }
                w = s - (ff_real)j;
                w = (w < FF_R(0.0)) ? FF_R(0.0) : ((w > FF_R(1.0)) ? FF_R(1.0) : w);
            }
            for (i = 0; (i < (FF_MAX_SPACECRAFT * 3)) && (i < len); ++i) {
                const ff_real a = ref[(j * len) + i];
                const ff_real b = ref[((j + 1) * len) + i];
                const ff_real lo = (a < b) ? a : b;
                const ff_real hi = (a < b) ? b : a;
                /* convex combination, clamped to [lo, hi]: no overflow near the largest reals
                   (b - a could overflow), and the result never leaves its two nodes' hull */
                ff_real v = ((FF_R(1.0) - w) * a) + (w * b);
                v = (v < lo) ? lo : ((v > hi) ? hi : v);
                ref[(k * len) + i] = (w >= FF_R(1.0)) ? b : v;
            }
        }
    }
    return status;
}

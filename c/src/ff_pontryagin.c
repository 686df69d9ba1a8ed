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
 */
#include <stddef.h>

#include "ffcore/ff_pontryagin.h"
#include "ffcore/ff_clamp.h"
#include "ff_lu.h"
#include "ff_lvlh_kernel.h"
#include "ff_math.h"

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
    int steps;
    FfLvlhAnomaly ref;          /* anomalies at theta1: origin of Omega (exact) */
    ff_real sin_k;              /* exact: sin(theta_k) */
    ff_real cos_k;              /* exact: cos(theta_k) */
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
    ff_lvlh_kern_anomaly(st->ecc, st->eta, theta1, &st->ref);
    st->sin_k = st->ref.sin_th;
    st->cos_k = st->ref.cos_th;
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

/** Exact step: closed-form transition, input integral by Gauss-Legendre, Cbar(k-1) = Abar(k)^-T. */
static void ff_pmp_step_exact(FfPmpStepper *st, int k, FfPmpStep *out)
{
    const ff_real th0 = ff_pmp_theta(st, k);
    const ff_real th1 = ff_pmp_theta(st, k + 1);
    FfLvlhAnomaly an;
    FfLvlhAnomaly an1;
    ff_real f1_xz[FF_MAT4_LEN];
    ff_real f1_y[FF_MAT2_LEN];
    ff_real fi1_xz[FF_MAT4_LEN];
    ff_real fi1_y[FF_MAT2_LEN];
    ff_real ainv_xz[FF_MAT4_LEN];
    ff_real ainv_y[FF_MAT2_LEN];
    ff_real h_xz[8];
    ff_real h_y[2];
    ff_real gv_xz[8];
    ff_real gv_y[2];
    ff_real om;
    int i;
    int j;

    if ((((k + 1) % FF_PMP_TRIG_ANCHOR) == 0) || ((k + 1) >= st->steps)) {
        ff_lvlh_kern_anomaly(st->ecc, st->eta, th1, &an1);
    } else {
        /* sin, cos of theta_k+1 by rotation from theta_k; re-anchored on a direct
         * evaluation every FF_PMP_TRIG_ANCHOR steps, so the rounding drift stays
         * below ~FF_PMP_TRIG_ANCHOR ulps */
        ff_lvlh_kern_anomaly_sc(st->ecc, st->eta, th1,
                                (st->sin_k * st->cos_step) + (st->cos_k * st->sin_step),
                                (st->cos_k * st->cos_step) - (st->sin_k * st->sin_step), &an1);
    }
    om = ff_lvlh_kern_omega(st->inv_eta3, &an1, &st->ref);
    ff_lvlh_kern_fund(st->ecc, an1.sin_th, an1.cos_th, om, f1_xz, f1_y);
    ff_lvlh_kern_fund_inv(st->ecc, an1.sin_th, an1.cos_th, om, fi1_xz, fi1_y);

    /* H = integral over the step of F(phi)^-1 E rho(phi)^-4 dphi; sin and cos of the
     * nodes phi = theta_k + offset by angle addition from those of theta_k */
    for (i = 0; i < 8; ++i) {
        h_xz[i] = FF_R(0.0);
    }
    h_y[0] = FF_R(0.0);
    h_y[1] = FF_R(0.0);
    for (j = 0; j < FF_PMP_GL_NODES; ++j) {
        ff_real phi = th0 + st->gl_off[j];
        ff_real sp = (st->sin_k * st->gl_cos[j]) + (st->cos_k * st->gl_sin[j]);
        ff_real cp = (st->cos_k * st->gl_cos[j]) - (st->sin_k * st->gl_sin[j]);
        ff_real w = st->gl_wt[j];
        ff_lvlh_kern_anomaly_sc(st->ecc, st->eta, phi, sp, cp, &an);
        om = ff_lvlh_kern_omega(st->inv_eta3, &an, &st->ref);
        ff_lvlh_kern_fund_inv_vel(st->ecc, sp, cp, om, gv_xz, gv_y);
        for (i = 0; i < 8; ++i) {
            h_xz[i] += w * gv_xz[i];
        }
        h_y[0] += w * gv_y[0];
        h_y[1] += w * gv_y[1];
    }
    st->sin_k = an1.sin_th;
    st->cos_k = an1.cos_th;

    /* Abar = F(k+1) F(k)^-1 ; Abar^-1 = F(k) F(k+1)^-1 ; G = F(k+1) H */
    ff_lvlh_mul4(f1_xz, st->fi_xz, out->abar_xz);
    ff_lvlh_mul2(f1_y, st->fi_y, out->abar_y);
    ff_lvlh_mul4(st->f_xz, fi1_xz, ainv_xz);
    ff_lvlh_mul2(st->f_y, fi1_y, ainv_y);
    ff_pmp_transpose4(ainv_xz, out->cbar_xz);
    out->cbar_y[0] = ainv_y[0];
    out->cbar_y[1] = ainv_y[2];
    out->cbar_y[2] = ainv_y[1];
    out->cbar_y[3] = ainv_y[3];
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 2; ++j) {
            out->g_xz[(i * 2) + j] = (f1_xz[i * 4] * h_xz[j]) + (f1_xz[(i * 4) + 1] * h_xz[2 + j]) +
                                     (f1_xz[(i * 4) + 2] * h_xz[4 + j]) +
                                     (f1_xz[(i * 4) + 3] * h_xz[6 + j]);
        }
    }
    out->g_y[0] = (f1_y[0] * h_y[0]) + (f1_y[1] * h_y[1]);
    out->g_y[1] = (f1_y[2] * h_y[0]) + (f1_y[3] * h_y[1]);

    for (i = 0; i < FF_MAT4_LEN; ++i) {
        st->f_xz[i] = f1_xz[i];
        st->fi_xz[i] = fi1_xz[i];
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        st->f_y[i] = f1_y[i];
        st->fi_y[i] = fi1_y[i];
    }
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

/** The step of the selected discretization (one code path for both). */
static void ff_pmp_step(FfPmpStepper *st, int k, FfPmpStep *out)
{
    if (st->mode == FF_PMP_EULER) {
        ff_pmp_step_euler(st, k, out);
    } else {
        ff_pmp_step_exact(st, k, out);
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
    ff_real cs[FF_LVLH_XZ_DIM];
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

/** 1 if the n reals of v are finite (n bounded by the problem arrays). */
static int ff_pmp_all_finite(const ff_real *v, int n)
{
    int ok = 1;
    int i;
    for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < n); ++i) {
        if (ff_is_finite(v[i]) == 0) {
            ok = 0;
        } else {
            /* finite */
        }
    }
    return ok;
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
    } else if ((ff_pmp_all_finite(pb->initial_lvlhd_dth, n_sc * FF_STATE_DIM) == 0) ||
               (ff_pmp_all_finite(pb->target_lvlhd_dth, n_sc * FF_STATE_DIM) == 0) ||
               (ff_pmp_all_finite(pb->mass_kg, n_sc) == 0) ||
               (ff_is_finite(pb->u_min_n) == 0) || (ff_is_finite(pb->u_max_n) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((pb->u_min_n < FF_R(0.0)) || (pb->u_max_n < pb->u_min_n)) {
        status = FF_ERR_THRUST_LIMITS;
    } else {
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
            if (pb->mass_kg[i] <= FF_R(0.0)) {
                status = FF_ERR_MASS_RANGE;
            } else {
                /* positive mass */
            }
        }
    }
    return status;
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

    /* k = 0: P(0) = Abar(0), Q(0) = Bbar(0), N(-1) = I */
    ff_pmp_step(st, 0, &step);
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        p_xz[i] = step.abar_xz[i];
        q_xz[i] = FF_R(0.0);
        n_xz[i] = ((i % 5) == 0) ? FF_R(1.0) : FF_R(0.0);
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        p_y[i] = step.abar_y[i];
        q_y[i] = FF_R(0.0);
        n_y[i] = ((i % 3) == 0) ? FF_R(1.0) : FF_R(0.0);
    }
    ff_pmp_add_bbar_m4(step.g_xz, n_xz, bscale, q_xz);
    ff_pmp_add_bbar_m2(step.g_y, n_y, bscale, q_y);

    for (k = 1; (k < FF_MAX_STEPS) && (k < st->steps); ++k) {
        ff_pmp_step(st, k, &step);
        /* N(k-1) = Cbar(k-1) N(k-2) */
        ff_lvlh_mul4(step.cbar_xz, n_xz, t_xz);
        ff_lvlh_mul2(step.cbar_y, n_y, t_y);
        for (i = 0; i < FF_MAT4_LEN; ++i) {
            n_xz[i] = t_xz[i];
        }
        for (i = 0; i < FF_MAT2_LEN; ++i) {
            n_y[i] = t_y[i];
        }
        /* P(k) = Abar(k) P(k-1) */
        ff_lvlh_mul4(step.abar_xz, p_xz, t_xz);
        ff_lvlh_mul2(step.abar_y, p_y, t_y);
        for (i = 0; i < FF_MAT4_LEN; ++i) {
            p_xz[i] = t_xz[i];
        }
        for (i = 0; i < FF_MAT2_LEN; ++i) {
            p_y[i] = t_y[i];
        }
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

/**
 * Second pass: Lambda(k), U(k) (eq. 13), X(k) (eq. 15 = eq. 17), clamp (eq. 9),
 * outputs, cost and planned miss.
 */
static FfStatus ff_pmp_pass_controls(FfPmpStepper *st, const FfPmpProblem *pb, ff_real gamma4,
                                     FfPmpSweep *sw, FfPmpPlan *plan, FfPmpOutputs *outputs)
{
    FfStatus status = FF_OK;
    FfPmpStep step;
    const int n_sc = pb->num_spacecraft;
    const int n = pb->steps;
    const ff_real bscale = FF_R(-0.5) / st->dtheta;
    ff_real *traj = (outputs != NULL) ? outputs->traj_lvlhd_dth : NULL;
    ff_real *u_out = (outputs != NULL) ? outputs->u_lvlhd_mps2 : NULL;
    ff_real *uc_out = (outputs != NULL) ? outputs->u_clamped_lvlhd_mps2 : NULL;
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
    for (k = 0; (k < FF_MAX_STEPS) && (k < n); ++k) {
        ff_pmp_step(st, k, &step);
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
            ff_real *x = &sw->x[i * FF_STATE_DIM];
            ff_real *lam = &sw->lam[i * FF_STATE_DIM];
            ff_real v[3];
            ff_real u[3];
            ff_real f[3];
            ff_real fc[3];
            ff_real inv_m = FF_R(1.0) / pb->mass_kg[i];
            FfStatus cs;
            if (k > 0) {
                ff_pmp_apply(step.cbar_xz, step.cbar_y, lam); /* Lambda(k) = Cbar(k-1) Lambda(k-1) */
            } else {
                /* Lambda(0) from eq. (19) */
            }
            /* v = -G^T Lambda / (2 dtheta): (v_x, v_z) in-plane, v_y out-of-plane */
            v[0] = bscale * ((step.g_xz[0] * lam[0]) + (step.g_xz[2] * lam[1]) +
                             (step.g_xz[4] * lam[2]) + (step.g_xz[6] * lam[3]));
            v[1] = bscale * ((step.g_xz[1] * lam[0]) + (step.g_xz[3] * lam[1]) +
                             (step.g_xz[5] * lam[2]) + (step.g_xz[7] * lam[3]));
            v[2] = bscale * ((step.g_y[0] * lam[4]) + (step.g_y[1] * lam[5]));
            /* X(k+1) = Abar X(k) + G v */
            ff_pmp_apply(step.abar_xz, step.abar_y, x);
            for (j = 0; j < 4; ++j) {
                x[j] += (step.g_xz[j * 2] * v[0]) + (step.g_xz[(j * 2) + 1] * v[1]);
            }
            x[4] += step.g_y[0] * v[2];
            x[5] += step.g_y[1] * v[2];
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
            if (traj != NULL) {
                for (j = 0; j < FF_STATE_DIM; ++j) {
                    traj[((((k + 1) * n_sc) + i) * FF_STATE_DIM) + j] = x[j];
                }
            } else {
                /* not requested */
            }
        }
    }
    /* planned miss X(n) - b */
    plan->miss_pos_m = FF_R(0.0);
    plan->miss_vel_m_rad = FF_R(0.0);
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
        ff_real dp = FF_R(0.0);
        ff_real dv = FF_R(0.0);
        for (j = 0; j < FF_STATE_DIM; j += 2) {
            ff_real ep = sw->x[(i * FF_STATE_DIM) + j] - pb->target_lvlhd_dth[(i * FF_STATE_DIM) + j];
            ff_real ev = sw->x[(i * FF_STATE_DIM) + j + 1] -
                         pb->target_lvlhd_dth[(i * FF_STATE_DIM) + j + 1];
            dp += ep * ep;
            dv += ev * ev;
        }
        dp = FF_SQRT(dp);
        dv = FF_SQRT(dv);
        plan->miss_pos_m = (dp > plan->miss_pos_m) ? dp : plan->miss_pos_m;
        plan->miss_vel_m_rad = (dv > plan->miss_vel_m_rad) ? dv : plan->miss_vel_m_rad;
    }
    plan->cost_energy = cost;
    plan->max_accel_mps2 = umax;
    plan->clamped_count = clamped;
    plan->clamped_fraction = (ff_real)clamped / ((ff_real)3 * (ff_real)n_sc * (ff_real)n);
    if ((status == FF_OK) &&
        ((ff_is_finite(cost) == 0) || (ff_is_finite(plan->miss_pos_m) == 0) ||
         (ff_is_finite(plan->miss_vel_m_rad) == 0))) {
        status = FF_ERR_NOT_FINITE;
    } else {
        /* finite, or an earlier error */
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
        status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs);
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

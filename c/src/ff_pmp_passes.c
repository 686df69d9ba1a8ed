/**
 * @file ff_pmp_passes.c
 * @brief The passes of the Pontryagin planner (ff_pmp_run.h): the first pass P(n-1), Q(n-1)
 *        (eqs. 15-18), the eq. (19) solves, and the second pass: Lambda(k), the eq. (13)
 *        controls, X(k) (eq. 17), the eq. (9) clamp and, with avoidance, D(k) and S(n-1).
 */
#include <stddef.h>

#include "ffcore/ff_clamp.h"
#include "ff_lu.h"
#include "ff_pmp_block.h"
#include "ff_pmp_run.h"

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

void ff_pmp_run_start(FfPmpRun *run)
{
    const FfPmpProblem *pb = run->pb;
    run->gamma4 = ff_pmp_gamma4(run->orbit);
    run->gamma8 = run->gamma4 * run->gamma4;
    run->bscale = FF_R(0.0);
    run->cond_xz = FF_R(0.0);
    run->cond_y = FF_R(0.0);
    ff_pmp_stepper_init(&run->st, run->orbit, pb->discretization, pb->theta1_rad, pb->theta2_rad,
                        pb->steps);
    ff_pmp_pass_pq(&run->st, run->p_xz, run->p_y, run->q_xz, run->q_y);
}

FfStatus ff_pmp_solve_all(FfPmpRun *run, const ff_real *s)
{
    FfStatus status = FF_OK;
    const FfPmpProblem *pb = run->pb;
    ff_real *lam = run->sw.lam;
    int i;
    int j;
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < pb->num_spacecraft) && (status == FF_OK); ++i) {
        ff_real rhs[FF_STATE_DIM];
        ff_real c1 = FF_R(0.0);
        ff_real c2 = FF_R(0.0);
        /* rhs = b - P(n-1) a - S(n-1) */
        for (j = 0; j < FF_STATE_DIM; ++j) {
            rhs[j] = pb->initial_lvlhd_dth[(i * FF_STATE_DIM) + j];
        }
        ff_pmp_apply(run->p_xz, run->p_y, rhs);
        for (j = 0; j < FF_STATE_DIM; ++j) {
            rhs[j] = pb->target_lvlhd_dth[(i * FF_STATE_DIM) + j] - rhs[j];
            if (s != NULL) {
                rhs[j] -= s[(i * FF_STATE_DIM) + j];
            } else {
                /* S = 0 */
            }
        }
        status = ff_pmp_solve(FF_LVLH_XZ_DIM, run->q_xz, rhs, &lam[i * FF_STATE_DIM], &c1,
                              run->work);
        if (status == FF_OK) {
            status = ff_pmp_solve(FF_LVLH_Y_DIM, run->q_y, &rhs[4], &lam[(i * FF_STATE_DIM) + 4],
                                  &c2, run->work);
        } else {
            /* reported */
        }
        run->cond_xz = (c1 > run->cond_xz) ? c1 : run->cond_xz;
        run->cond_y = (c2 > run->cond_y) ? c2 : run->cond_y;
        for (j = 0; j < FF_STATE_DIM; ++j) {
            /* Lambda(0), kept: the sweep moves sw.lam on */
            run->plan->lambda0[(i * FF_STATE_DIM) + j] = lam[(i * FF_STATE_DIM) + j];
        }
    }
    return status;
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

/** The one table of the sweep roles: which parts of a sweep run. */
static FfPmpSweepParts ff_pmp_sweep_parts(FfPmpSweepRole role)
{
    FfPmpSweepParts p;
    p.plan = 1;
    p.forcing = 0;
    p.update = FF_PMP_REF_KEEP;
    p.next_s = 0;
    p.stats_ref = 0;
    switch (role) {
    case FF_PMP_SWEEP_FREE_TO_REF:
        p.update = FF_PMP_REF_COPY;
        p.next_s = 1;
        break;
    case FF_PMP_SWEEP_REF_S:
        p.plan = 0;
        p.next_s = 1;
        p.stats_ref = 1;
        break;
    case FF_PMP_SWEEP_FORCED:
        p.forcing = 1;
        break;
    case FF_PMP_SWEEP_ITERATE:
        p.forcing = 1;
        p.update = FF_PMP_REF_RELAX;
        p.next_s = 1;
        break;
    case FF_PMP_SWEEP_PLAN:
    case FF_PMP_SWEEP_PLAN_STATS:
    default:
        /* the plan alone (with or without the statistics of the avoidance context) */
        break;
    }
    return p;
}

/** What a sweep accumulates over the plan, and where it writes it. */
typedef struct {
    ff_real *traj;      /* trajectory output or NULL */
    ff_real *u_out;     /* unclamped control output or NULL */
    ff_real *uc_out;    /* clamped control output or NULL */
    ff_real cost;       /* sum_k dtheta sum_j U_j^2 [m^2/s^4 rad] */
    ff_real umax;       /* largest |U_j| [m/s^2] */
    int clamped;        /* axis commands changed by eq. (9) */
    FfStatus status;    /* FF_OK, or the last overflow seen */
} FfPmpSweepAcc;

/**
 * Node 0 of a sweep: X(0) = a and its output (plan roles), the avoidance results and
 * recurrences zeroed, Y(0) = X(0). Returns need_x: X(k) wanted at every node (trajectory
 * output, avoidance), else only at the exact mode's block ends.
 */
static int ff_pmp_sweep_begin(FfPmpRun *run, FfPmpAvoidCtx *av, FfPmpSweepAcc *acc,
                              ff_real dp[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                              ff_real dn[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                              ff_real yv[FF_MAX_SPACECRAFT * FF_STATE_DIM])
{
    const FfPmpProblem *pb = run->pb;
    const int len = pb->num_spacecraft * FF_STATE_DIM;
    int i;
    if ((av == NULL) || (av->parts.plan != 0)) {
        for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < len); ++i) {
            run->sw.x[i] = pb->initial_lvlhd_dth[i]; /* X(0) = a; Lambda(0) from the solve */
        }
    } else {
        /* no plan swept */
    }
    if (acc->traj != NULL) {
        for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < len); ++i) {
            acc->traj[i] = run->sw.x[i];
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
        yv[i] = run->sw.x[i]; /* Y(0) = X(0) */
    }
    return ((acc->traj != NULL) || (av != NULL)) ? 1 : 0;
}

/**
 * Eq. (9) and the outputs of spacecraft i at step k: the physical U [m/s^2] from the internal
 * v, its cost and peak, the per-axis clamp of the force [N], the control outputs.
 */
static void ff_pmp_sweep_command(const FfPmpRun *run, int k, int i, const ff_real v[3],
                                 FfPmpSweepAcc *acc)
{
    const FfPmpProblem *pb = run->pb;
    const int n_sc = pb->num_spacecraft;
    const ff_real gamma4 = run->gamma4;
    const ff_real dth = run->st.dtheta;
    const ff_real inv_m = FF_R(1.0) / pb->mass_kg[i];
    ff_real *u_out = acc->u_out;
    ff_real *uc_out = acc->uc_out;
    /* the sums in locals (the output stores cannot then alias them) */
    ff_real cost = acc->cost;
    ff_real umax = acc->umax;
    int clamped = acc->clamped;
    FfStatus status = acc->status;
    ff_real u[3];
    ff_real f[3];
    ff_real fc[3];
    FfStatus cs;
    int j;
    /* physical U in LVLH_D (x, y, z) [m/s^2] */
    u[0] = v[0] / gamma4;
    u[1] = v[2] / gamma4;
    u[2] = v[1] / gamma4;
    for (j = 0; j < 3; ++j) {
        cost += dth * u[j] * u[j];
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
    acc->cost = cost;
    acc->umax = umax;
    acc->clamped = clamped;
    acc->status = status;
}

/** Step k of the plan for every spacecraft: costate, control, state, clamp and outputs. */
static void ff_pmp_sweep_plan_step(FfPmpRun *run, const FfPmpFrame *fr, int k,
                                   const FfPmpAvoidCtx *av,
                                   const ff_real dp[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                                   ff_real yv[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                                   FfPmpSweepAcc *acc)
{
    const int n_sc = run->pb->num_spacecraft;
    const FfPmpDiscretization mode = run->st.mode;
    const ff_real dth = run->st.dtheta;
    const ff_real bscale = run->bscale;
    ff_real *traj = acc->traj;
    int i;
    int j;
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
        ff_real *x = &run->sw.x[i * FF_STATE_DIM];
        ff_real *lam = &run->sw.lam[i * FF_STATE_DIM];
        ff_real v[3];
        const ff_real *d_k = NULL;
        const ff_real *d_km1 = NULL;
        if ((av != NULL) && (av->parts.forcing != 0)) {
            d_k = &dp[i * FF_STATE_DIM];
            d_km1 = &av->dp_prev[i * FF_STATE_DIM];
        } else {
            /* no avoidance term in the plan's costate */
        }
        ff_pmp_costate(mode, fr, k, dth, d_k, d_km1, lam);
        ff_pmp_advance(mode, fr, bscale, lam, x, &yv[i * FF_STATE_DIM], v);
        ff_pmp_sweep_command(run, k, i, v, acc);
        if (ff_all_finite(x, FF_STATE_DIM) == 0) {
            /* the planned trajectory overflowed */
            acc->status = FF_ERR_NOT_FINITE;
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
}

/**
 * Step k of the S/V recurrences of the (updated) reference, zero start:
 * S(k) = Abar S(k-1) + Bbar V(k-1), V(k-1) = Cbar V(k-2) + Dbar.
 */
static void ff_pmp_sweep_next_s(const FfPmpRun *run, const FfPmpFrame *fr, int k,
                                FfPmpAvoidCtx *av,
                                const ff_real dn[FF_MAX_SPACECRAFT * FF_STATE_DIM])
{
    int i;
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < run->pb->num_spacecraft); ++i) {
        ff_real v[3];
        ff_real xs[FF_STATE_DIM]; /* exact: X of S(k); av->s holds Y, X at block ends */
        ff_real *xp = (run->st.mode == FF_PMP_EULER) ? &av->s[i * FF_STATE_DIM] : xs;
        /* V(-1) = 0: the k = 0 step leaves it zero */
        ff_pmp_costate(run->st.mode, fr, k, run->st.dtheta, &dn[i * FF_STATE_DIM],
                       &av->dn_prev[i * FF_STATE_DIM], &av->w[i * FF_STATE_DIM]);
        ff_pmp_advance(run->st.mode, fr, run->bscale, &av->w[i * FF_STATE_DIM], xp,
                       &av->s[i * FF_STATE_DIM], v);
    }
}

/**
 * End of a plan sweep: the planned miss X(n) - b, cost, peak and clamp count into the plan;
 * ::FF_ERR_NOT_FINITE on overflow, ::FF_ERR_ILL_CONDITIONED when the miss exceeds
 * FF_PMP_MISS_REL S + FF_PMP_MISS_ABS_M (cancellation in b - P a - S that cond_xz does not see).
 */
static FfStatus ff_pmp_sweep_finish(const FfPmpRun *run, const FfPmpSweepAcc *acc)
{
    FfStatus status = acc->status;
    const FfPmpProblem *pb = run->pb;
    const int n_sc = pb->num_spacecraft;
    FfPmpPlan *plan = run->plan;
    int i;
    int j;
    plan->miss_pos_m = FF_R(0.0);
    plan->miss_vel_m_rad = FF_R(0.0);
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
        ff_real dpos = FF_R(0.0);
        ff_real dvel = FF_R(0.0);
        for (j = 0; j < FF_STATE_DIM; j += 2) {
            ff_real ep = run->sw.x[(i * FF_STATE_DIM) + j] -
                         pb->target_lvlhd_dth[(i * FF_STATE_DIM) + j];
            ff_real ev = run->sw.x[(i * FF_STATE_DIM) + j + 1] -
                         pb->target_lvlhd_dth[(i * FF_STATE_DIM) + j + 1];
            dpos += ep * ep;
            dvel += ev * ev;
        }
        dpos = FF_SQRT(dpos);
        dvel = FF_SQRT(dvel);
        plan->miss_pos_m = (dpos > plan->miss_pos_m) ? dpos : plan->miss_pos_m;
        plan->miss_vel_m_rad = (dvel > plan->miss_vel_m_rad) ? dvel : plan->miss_vel_m_rad;
    }
    plan->cost_energy = acc->cost;
    plan->max_accel_mps2 = acc->umax;
    plan->clamped_count = acc->clamped;
    plan->clamped_fraction =
        (ff_real)acc->clamped / ((ff_real)3 * (ff_real)n_sc * (ff_real)pb->steps);
    if ((status == FF_OK) &&
        ((ff_is_finite(acc->cost) == 0) || (ff_is_finite(plan->miss_pos_m) == 0) ||
         (ff_is_finite(plan->miss_vel_m_rad) == 0))) {
        status = FF_ERR_NOT_FINITE;
    } else if (status == FF_OK) {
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
    return status;
}

FfStatus ff_pmp_sweep(FfPmpRun *run, FfPmpAvoidCtx *av, FfPmpSweepRole role)
{
    FfStatus status = FF_OK;
    const FfPmpProblem *pb = run->pb;
    const int n = pb->steps;
    FfPmpOutputs *outputs = run->outputs;
    FfPmpFrame fr;
    FfPmpSweepAcc acc;
    ff_real dp[FF_MAX_SPACECRAFT * FF_STATE_DIM]; /* D(k) of the plan */
    ff_real dn[FF_MAX_SPACECRAFT * FF_STATE_DIM]; /* D(k) of the next S/V */
    ff_real yv[FF_MAX_SPACECRAFT * FF_STATE_DIM]; /* exact: Y(k) of the plan, block frame */
    int plan;
    int k;
    int i;

    if (av != NULL) {
        av->parts = ff_pmp_sweep_parts(role);
        plan = av->parts.plan;
    } else {
        plan = 1; /* FF_PMP_SWEEP_PLAN */
    }
    acc.traj = ((outputs != NULL) && (plan != 0)) ? outputs->traj_lvlhd_dth : NULL;
    acc.u_out = ((outputs != NULL) && (plan != 0)) ? outputs->u_lvlhd_mps2 : NULL;
    acc.uc_out = ((outputs != NULL) && (plan != 0)) ? outputs->u_clamped_lvlhd_mps2 : NULL;
    acc.cost = FF_R(0.0);
    acc.umax = FF_R(0.0);
    acc.clamped = 0;
    acc.status = FF_OK;
    ff_pmp_stepper_init(&run->st, run->orbit, pb->discretization, pb->theta1_rad, pb->theta2_rad,
                        n);
    run->bscale = FF_R(-0.5) / run->st.dtheta;
    ff_pmp_frame_init(&fr, ff_pmp_sweep_begin(run, av, &acc, dp, dn, yv));
    for (k = 0; (k < FF_MAX_STEPS) && (k < n); ++k) {
        ff_pmp_frame_step(&run->st, k, &fr);
        if (av != NULL) {
            ff_pmp_avoid_node(av, (plan != 0) ? run->sw.x : NULL, k, n, dp, dn);
        } else {
            /* no avoidance */
        }
        if (plan != 0) {
            ff_pmp_sweep_plan_step(run, &fr, k, av, dp, yv, &acc);
        } else {
            /* S/V only */
        }
        if (av != NULL) {
            if (av->parts.next_s != 0) {
                ff_pmp_sweep_next_s(run, &fr, k, av, dn);
            } else {
                /* no next S/V */
            }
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
        ff_pmp_avoid_node(av, (plan != 0) ? run->sw.x : NULL, n, n, dp, dn);
    } else {
        /* no avoidance */
    }
    if (plan != 0) {
        status = ff_pmp_sweep_finish(run, &acc);
    } else {
        /* S/V only */
    }
    return status;
}

/**
 * @file ff_pmp_run.h
 * @brief Private: what the files of the Pontryagin planner share: the sweep state, the
 *        avoidance context of a sweep, and the passes, solves and avoidance steps
 *        (ff_pmp_passes.c, ff_pmp_avoid.c) that the public entry points (ff_pontryagin.c) run.
 */
#ifndef FFCORE_FF_PMP_RUN_H
#define FFCORE_FF_PMP_RUN_H

#include "ffcore/ff_pontryagin.h"
#include "ff_pmp_steps.h"

/** Per-spacecraft propagation state of the second pass (internal scaling). */
typedef struct {
    ff_real x[FF_MAX_SPACECRAFT * FF_STATE_DIM];   /* X(k) */
    ff_real lam[FF_MAX_SPACECRAFT * FF_STATE_DIM]; /* Lambda(k) */
} FfPmpSweep;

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

/** First pass: P(n-1), Q(n-1) (eqs. 15-18). */
void ff_pmp_pass_pq(FfPmpStepper *st, ff_real p_xz[FF_MAT4_LEN], ff_real p_y[FF_MAT2_LEN],
                    ff_real q_xz[FF_MAT4_LEN], ff_real q_y[FF_MAT2_LEN]);
/** Equilibrated solve of one eq. (19) block. */
FfStatus ff_pmp_solve(int dim, const ff_real *q, const ff_real *rhs, ff_real *x, ff_real *cond,
                      FfPmpWork *w);
/** Eq. (19) for every spacecraft and block. */
FfStatus ff_pmp_solve_all(int n_sc, const ff_real q_xz[FF_MAT4_LEN],
                          const ff_real q_y[FF_MAT2_LEN], const ff_real *rhs0,
                          const ff_real *s, ff_real *lam, ff_real *lam0_copy,
                          ff_real *cond_xz, ff_real *cond_y, FfPmpWork *work);
/** Second pass. */
FfStatus ff_pmp_pass_controls(FfPmpStepper *st, const FfPmpProblem *pb, ff_real gamma4,
                              FfPmpSweep *sw, FfPmpPlan *plan, FfPmpOutputs *outputs,
                              FfPmpAvoidCtx *av, int do_plan);
/** Reset the plan's sweep state to X(0) = a. */
void ff_pmp_reset_x(const FfPmpProblem *pb, FfPmpSweep *sw);
/** Node k of a sweep: avoidance statistics, relaxation, D(k). */
void ff_pmp_avoid_node(FfPmpAvoidCtx *av, const ff_real *x, int k, int steps,
                       ff_real dp[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                       ff_real dn[FF_MAX_SPACECRAFT * FF_STATE_DIM]);
/** Gamma^4 = (1-e^2)^3 / n^2 [s^2] of an initialised orbit. */
ff_real ff_pmp_gamma4(const FfOrbit *orbit);
/** Mode, reference workspace, values, then the reference itself when it is read. */
FfStatus ff_pmp_check_avoid(const FfPmpAvoidance *av, const FfPmpAvoidWork *aw,
                            const FfPmpProblem *pb);
/** 1 if a pair of the states (6 per spacecraft) is closer than rho_min. */
int ff_pmp_states_violate(const ff_real *states, int n_sc, ff_real rho_min);
/** The damped iteration (modes FIXED and AUTO). */
FfStatus ff_pmp_avoid_iterate(FfPmpStepper *st, const FfOrbit *orbit, const FfPmpProblem *pb,
                              const FfPmpAvoidance *avoid, const ff_real *q_xz,
                              const ff_real *q_y, const ff_real *rhs0, ff_real gamma4,
                              FfPmpWork *work, FfPmpSweep *sw, FfPmpAvoidCtx *av,
                              FfPmpPlan *plan, FfPmpAvoidReport *report,
                              FfPmpOutputs *outputs, ff_real *lam0, ff_real *cond_xz,
                              ff_real *cond_y, ff_real *delta0);

#endif /* FFCORE_FF_PMP_RUN_H */

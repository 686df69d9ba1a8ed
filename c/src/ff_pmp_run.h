/**
 * @file ff_pmp_run.h
 * @brief Private: what the files of the Pontryagin planner share: the run of one public call
 *        (FfPmpRun), the roles of a sweep of the second pass (FfPmpSweepRole), the avoidance
 *        context of a sweep, and the passes, solves and avoidance steps (ff_pmp_passes.c,
 *        ff_pmp_avoid.c) that the public entry points (ff_pontryagin.c) run.
 *
 * One pipeline for ff_pmp_plan() and ff_pmp_plan_avoid(): checks, ff_pmp_run_start() (first
 * pass), the eq. (19) solve ff_pmp_solve_all() and a sweep ff_pmp_sweep() of the second pass,
 * then the finish. ff_pmp_plan() sweeps with ::FF_PMP_SWEEP_PLAN; ff_pmp_plan_avoid() runs
 * ff_pmp_avoid_run(), whose avoidance-off path is the same solve and sweep with
 * ::FF_PMP_SWEEP_PLAN_STATS (the plan's operations unchanged, plus the closest approach).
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

/** One public call of the planner: its arguments, the first pass, and the sweep state. */
typedef struct {
    const FfOrbit *orbit;
    const FfPmpProblem *pb;
    FfPmpWork *work;
    FfPmpPlan *plan;              /* lambda0 holds the internal Lambda(0) of the last solve
                                   * until ff_pmp_plan()'s finish scales it (/ Gamma^8) */
    FfPmpOutputs *outputs;        /* may be NULL */
    FfPmpStepper st;
    FfPmpSweep sw;
    ff_real p_xz[FF_MAT4_LEN];    /* P(n-1), in-plane */
    ff_real p_y[FF_MAT2_LEN];     /* P(n-1), out-of-plane */
    ff_real q_xz[FF_MAT4_LEN];    /* Q(n-1), in-plane */
    ff_real q_y[FF_MAT2_LEN];     /* Q(n-1), out-of-plane */
    ff_real gamma4;               /* Gamma^4 = (1-e^2)^3 / n^2 [s^2] */
    ff_real gamma8;               /* Gamma^8 [s^4] */
    ff_real bscale;               /* -1 / (2 dtheta) of the sweep [1/rad] */
    ff_real cond_xz;              /* largest condition estimate of the in-plane solves */
    ff_real cond_y;               /* same, out-of-plane */
} FfPmpRun;

/** What one sweep of the second pass does. */
typedef enum {
    /** the plan alone (ff_pmp_plan()): X(k) between block ends only when the trajectory is output */
    FF_PMP_SWEEP_PLAN = 0,
    /** the plan and its closest approach (avoidance off; the free plan before a warm start) */
    FF_PMP_SWEEP_PLAN_STATS = 1,
    /** the free plan, copied into the reference as r_1, and the S(n-1) of that reference */
    FF_PMP_SWEEP_FREE_TO_REF = 2,
    /** no plan: the S(n-1) and the closest approach of the reference as it is */
    FF_PMP_SWEEP_REF_S = 3,
    /** the plan with D(k) from the reference (::FF_PMP_AVOID_REFERENCE) and its closest approach */
    FF_PMP_SWEEP_FORCED = 4,
    /** one damped iteration: the plan with D from r_m, r_m relaxed towards it, S(n-1) of r_m+1 */
    FF_PMP_SWEEP_ITERATE = 5
} FfPmpSweepRole;

/** What a sweep does to the reference at each node. */
typedef enum {
    FF_PMP_REF_KEEP = 0,  /* left as it is */
    FF_PMP_REF_COPY = 1,  /* r = X (the first reference: a copy of the plan) */
    FF_PMP_REF_RELAX = 2  /* r += omega (X - r) */
} FfPmpRefUpdate;

/** The parts of a sweep, as its role implies them (ff_pmp_sweep_parts(), the one table). */
typedef struct {
    int plan;              /* Lambda, U, X, outputs, cost and miss of the plan */
    int forcing;           /* the plan's costate gets D from the reference (eq. 16 with Dbar) */
    FfPmpRefUpdate update; /* what happens to the reference */
    int next_s;            /* accumulate S(n-1) of the (updated) reference: zero start, D forcing only */
    int stats_ref;         /* closest-approach statistics of the reference instead of the plan */
} FfPmpSweepParts;

/** Avoidance part of a sweep (none for ::FF_PMP_SWEEP_PLAN). */
typedef struct {
    FfPmpSweepParts parts; /* set by ff_pmp_sweep() from its role */
    int n_sc;
    ff_real omega;      /* relaxation of the update */
    ff_real delta_int;  /* Gamma^8 delta0: the weight in the internal scaling */
    ff_real rho_min;    /* [m] */
    ff_real *ref;       /* (n+1) N positions (x, y, z) LVLH_D [m], 3 (k N + i); NULL: avoidance off */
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

/** The avoidance of one ff_pmp_plan_avoid() call. */
typedef struct {
    const FfPmpAvoidance *avoid;
    FfPmpAvoidWork *avoid_work;  /* NULL only with ::FF_PMP_AVOID_OFF */
    FfPmpAvoidReport *report;
    FfPmpAvoidCtx av;
    ff_real delta0;              /* weight of the current plan [1/s^4] (0 when off) */
    int warm;                    /* r_1 is the caller's reference (warm start) */
} FfPmpAvoidRun;

/** Gamma^4 = (1-e^2)^3 / n^2 [s^2] of an initialised orbit. */
static inline ff_real ff_pmp_gamma4(const FfOrbit *orbit)
{
    ff_real g = (orbit->eta * orbit->eta * orbit->eta) / orbit->n_rad_s;
    return g * g;
}

/** Gamma^4, Gamma^8 and the first pass P(n-1), Q(n-1) of a checked run. */
void ff_pmp_run_start(FfPmpRun *run);

/**
 * Eq. (19) for every spacecraft and block: Q(n-1) Lambda(0) = b - P(n-1) a - s (s NULL: S = 0),
 * Lambda(0) into run->sw.lam and run->plan->lambda0, condition estimates into run->cond_*.
 */
FfStatus ff_pmp_solve_all(FfPmpRun *run, const ff_real *s);

/**
 * One sweep of the second pass in the given role (av NULL only for ::FF_PMP_SWEEP_PLAN):
 * Lambda(k), U(k) (eq. 13), X(k) (eq. 17), clamp (eq. 9), outputs, cost and planned miss;
 * with av, the avoidance term of the plan, the update of the reference, the S(n-1) of the
 * next reference (av->s) and the closest approach.
 */
FfStatus ff_pmp_sweep(FfPmpRun *run, FfPmpAvoidCtx *av, FfPmpSweepRole role);

/**
 * Node k of a sweep, before step k (k = n: after the last step): statistics, residual and
 * update of ref(k), and the D(k) of the plan (from ref(k) before its update) into dp and of
 * the next S/V (from ref(k) after it) into dn. x holds the plan's X(k) (NULL when no plan is
 * swept).
 */
void ff_pmp_avoid_node(FfPmpAvoidCtx *av, const ff_real *x, int k, int steps,
                       ff_real dp[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                       ff_real dn[FF_MAX_SPACECRAFT * FF_STATE_DIM]);

/** The avoidance checks of ff_pmp_plan_avoid(): mode, reference workspace, values, reference. */
FfStatus ff_pmp_check_avoid(const FfPmpAvoidance *av, const FfPmpAvoidWork *aw,
                            const FfPmpProblem *pb);

/**
 * The avoidance of a checked ff_pmp_plan_avoid() call (ar->avoid, avoid_work, report set) after
 * ff_pmp_run_start(): the weight, the warm start, the context of its sweeps, and the report's
 * mode and end-point check.
 */
void ff_pmp_avoid_start(const FfPmpRun *run, FfPmpAvoidRun *ar);

/**
 * The plans of ff_pmp_plan_avoid() after ff_pmp_avoid_start(): the first plan (free, or forced
 * by the caller's reference), then the damped iteration when a pair is inside rho_min.
 */
FfStatus ff_pmp_avoid_run(FfPmpRun *run, FfPmpAvoidRun *ar);

/** The report of a successful ff_pmp_avoid_run() (::FF_ERR_NOT_FINITE if it overflowed). */
FfStatus ff_pmp_avoid_report(const FfPmpRun *run, FfPmpAvoidRun *ar);

#endif /* FFCORE_FF_PMP_RUN_H */

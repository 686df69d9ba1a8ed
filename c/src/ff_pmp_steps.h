/**
 * @file ff_pmp_steps.h
 * @brief Private: step generation of the Pontryagin planner (ff_pmp_steps.c): the stepper that
 *        produces each step's matrices in order, Euler or exact, and the block frame that both
 *        passes share in ::FF_PMP_EXACT (blocks of FF_PMP_TRIG_ANCHOR steps).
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
#ifndef FFCORE_FF_PMP_STEPS_H
#define FFCORE_FF_PMP_STEPS_H

#include "ffcore/ff_pontryagin.h"
#include "ff_lvlh_kernel.h"
#include "ff_math.h"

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

/** theta_k = theta1 + k dtheta, exactly theta2 at k = n (no accumulated drift). */
static inline ff_real ff_pmp_theta(const FfPmpStepper *st, int k)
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
static inline int ff_pmp_is_anchor(const FfPmpStepper *st, int k)
{
    int anchor = 0;
    if ((((k + 1) % FF_PMP_TRIG_ANCHOR) == 0) || ((k + 1) >= st->steps)) {
        anchor = 1;
    } else {
        /* between anchors */
    }
    return anchor;
}

/** Stepper at theta1 for a plan of steps steps over [theta1, theta2] (F, F^-1 and A at theta1). */
void ff_pmp_stepper_init(FfPmpStepper *st, const FfOrbit *orbit, FfPmpDiscretization mode,
                         ff_real theta1, ff_real theta2, int steps);
/** Exact mode, step k: the input integral H(k); the stepper moved to theta_k+1. */
void ff_pmp_exact_input(FfPmpStepper *st, int k, ff_real h_xz[8], ff_real h_y[2]);
/** Euler step k: Abar(k), G(k), Cbar(k-1). */
void ff_pmp_step_euler(FfPmpStepper *st, int k, FfPmpStep *out);
/** F(s) H(k): a step's input integral in the frame of its block's start. */
void ff_pmp_block_input(const FfPmpStepper *st, const ff_real h_xz[8], const ff_real h_y[2],
                        ff_real hb_xz[8], ff_real hb_y[2]);
/** T = F(theta) F(s)^-1 at the stepper's current node theta; F(theta) in f1. */
void ff_pmp_transition(const FfPmpStepper *st, ff_real f1_xz[FF_MAT4_LEN],
                       ff_real f1_y[FF_MAT2_LEN], ff_real t_xz[FF_MAT4_LEN],
                       ff_real t_y[FF_MAT2_LEN]);
/** Block end at the current node: A_b, A_b^-T; the block start moved there. */
void ff_pmp_block_end(FfPmpStepper *st, ff_real ab_xz[FF_MAT4_LEN], ff_real ab_y[FF_MAT2_LEN],
                      ff_real ait_xz[FF_MAT4_LEN], ff_real ait_y[FF_MAT2_LEN]);
/** Start of the second pass's frame. */
void ff_pmp_frame_init(FfPmpFrame *fr, int need_x);
/** Operators of step k for the second pass (stepper at theta_k; moved to theta_k+1). */
void ff_pmp_frame_step(FfPmpStepper *st, int k, FfPmpFrame *fr);

#endif /* FFCORE_FF_PMP_STEPS_H */

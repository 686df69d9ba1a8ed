/**
 * @file fuzz_emit.h
 * @brief Output hooks of the golden replay (tests/golden/README.md), test code.
 *
 * Compiled with FZ_GOLDEN defined (the golden executables of tests/golden), every hook prints
 * one line on stdout, so that a replay of the fuzz corpus, of the crash reproducers and of the
 * long cases of tests/golden/golden_cases.c shows every status and every output bit for bit:
 *   <what>: status <code>                 a status (decimal)
 *   <what>: text <string>                 a string output (ff_status_message)
 *   <what>[n]: int <v> <v> ...            integer outputs (decimal)
 *   <what>[n]: <a> <a> ...                n <= FZ_EMIT_INLINE_MAX reals, each printed with %a
 *                                         of its value as double (exact in float and double);
 *                                         k >= 3 consecutive equal values as one "<a>*k"
 *   <what>[n]: fnv1a64 <16 hex> first <a> last <a> maxabs <a>
 *                                         a longer array: FNV-1a (64 bit) of the IEEE bit
 *                                         patterns of the values as doubles, each taken as a
 *                                         64-bit integer and fed from its least significant
 *                                         byte up (so big- and little-endian targets agree),
 *                                         and its first, last and largest-magnitude elements
 * Without FZ_GOLDEN (the libFuzzer build of scripts/fuzz.sh) every hook is an empty inline
 * function and compiles to nothing.
 */
#ifndef FFCORE_TESTS_FUZZ_EMIT_H
#define FFCORE_TESTS_FUZZ_EMIT_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "ffcore/ffcore.h"

/** Longest array printed element by element; longer ones are printed as a hash line. */
#define FZ_EMIT_INLINE_MAX (64u)

#ifdef FZ_GOLDEN

static inline void fz_emit_status(const char *what, FfStatus st)
{
    (void)printf("%s: status %d\n", what, (int)st);
}

static inline void fz_emit_text(const char *what, const char *text)
{
    (void)printf("%s: text %s\n", what, (text != NULL) ? text : "(null)");
}

/** "<what> <field>[n]: v v ..." (field NULL: "<what>[n]:"), integers in decimal. */
static inline void fz_emit_field_ints(const char *what, const char *field, const long *v, size_t n)
{
    size_t i;
    (void)printf("%s%s%s[%zu]: int", what, (field != NULL) ? " " : "", (field != NULL) ? field : "", n);
    for (i = 0u; i < n; i++) {
        (void)printf(" %ld", v[i]);
    }
    (void)printf("\n");
}

/** FNV-1a (64 bit) over the bit patterns of x[0..n) as doubles, least significant byte first. */
static inline uint64_t fz_emit_hash(const ff_real *x, size_t n)
{
    uint64_t h = 0xcbf29ce484222325u;
    size_t i;
    for (i = 0u; i < n; i++) {
        const double v = (double)x[i];
        uint64_t bits;
        unsigned int b;
        (void)memcpy(&bits, &v, sizeof bits);
        for (b = 0u; b < 8u; b++) {
            h ^= (bits >> (8u * b)) & 0xffu;
            h *= 0x100000001b3u;
        }
    }
    return h;
}

/** Same bit pattern (as doubles). */
static inline int fz_emit_same(ff_real a, ff_real b)
{
    const double da = (double)a;
    const double db = (double)b;
    return (memcmp(&da, &db, sizeof da) == 0) ? 1 : 0;
}

/** "<what> <field>[n]: v v ..." with %a (a run of k >= 3 equal values as "v*k"), or the hash line
 *  above FZ_EMIT_INLINE_MAX elements. */
static inline void fz_emit_field_reals(const char *what, const char *field, const ff_real *x, size_t n)
{
    size_t i;
    (void)printf("%s%s%s[%zu]:", what, (field != NULL) ? " " : "", (field != NULL) ? field : "", n);
    if (n <= FZ_EMIT_INLINE_MAX) {
        i = 0u;
        while (i < n) {
            size_t run = 1u;
            while (((i + run) < n) && (fz_emit_same(x[i + run], x[i]) != 0)) {
                run++;
            }
            if (run >= 3u) {
                (void)printf(" %a*%zu", (double)x[i], run);
            } else {
                run = 1u;
                (void)printf(" %a", (double)x[i]);
            }
            i += run;
        }
    } else {
        size_t k = 0u;
        for (i = 1u; i < n; i++) {
            k = (fabs((double)x[i]) > fabs((double)x[k])) ? i : k;
        }
        (void)printf(" fnv1a64 %016llx first %a last %a maxabs %a", (unsigned long long)fz_emit_hash(x, n),
                     (double)x[0], (double)x[n - 1u], (double)x[k]);
    }
    (void)printf("\n");
}

#else

static inline void fz_emit_status(const char *what, FfStatus st)
{
    (void)what;
    (void)st;
}

static inline void fz_emit_text(const char *what, const char *text)
{
    (void)what;
    (void)text;
}

static inline void fz_emit_field_ints(const char *what, const char *field, const long *v, size_t n)
{
    (void)what;
    (void)field;
    (void)v;
    (void)n;
}

static inline void fz_emit_field_reals(const char *what, const char *field, const ff_real *x, size_t n)
{
    (void)what;
    (void)field;
    (void)x;
    (void)n;
}

#endif /* FZ_GOLDEN */

static inline void fz_emit_reals(const char *what, const ff_real *x, size_t n)
{
    fz_emit_field_reals(what, NULL, x, n);
}

static inline void fz_emit_real(const char *what, ff_real x)
{
    fz_emit_field_reals(what, NULL, &x, 1u);
}

static inline void fz_emit_int(const char *what, long value)
{
    fz_emit_field_ints(what, NULL, &value, 1u);
}

/* ---- the public structs: every field a caller may read, one line per field or group ---- */

static inline void fz_emit_orbit(const char *what, const FfOrbit *o)
{
    const ff_real v[8] = {o->sma_m, o->ecc, o->mu_m3s2, o->n_rad_s, o->p_m, o->h_m2_s, o->gamma_s05, o->eta};
    const long marker = (long)o->valid_marker;
    fz_emit_field_reals(what, "orbit (a e mu n p h gamma eta)", v, 8u);
    fz_emit_field_ints(what, "orbit marker", &marker, 1u);
}

static inline void fz_emit_eo_plan(const char *what, const FfEoPlan *p)
{
    const ff_real sc[15] = {p->theta0_rad, p->thetaf_rad, p->cost_j, p->cond_estimate, p->ecc_anom0_rad,
                            p->ecc_anomf_rad, p->mean0_principal_rad, p->mean0_rev, p->theta_m_rad,
                            p->ecc_anomm_rad, p->meanm_principal_rad, p->meanm_rev, p->meanf_principal_rad,
                            p->meanf_rev, p->miss_rel};
    const long iv[3] = {(long)p->nodes, (long)p->basis_kind, (long)p->valid_marker};
    fz_emit_orbit(what, &p->orbit);
    fz_emit_field_ints(what, "(nodes basis_kind marker)", iv, 3u);
    fz_emit_field_reals(what, "(th0 thf J cond E0 Ef M0 M0rev thm Em Mm Mmrev Mf Mfrev miss_rel)", sc, 15u);
    fz_emit_field_reals(what, "xi0_rsw", p->xi0_rsw, FF_STATE_DIM);
    fz_emit_field_reals(what, "xif_rsw", p->xif_rsw, FF_STATE_DIM);
    fz_emit_field_reals(what, "k", p->k, FF_STATE_DIM);
    fz_emit_field_reals(what, "s_f", p->s_f, FF_MAT6_LEN);
    fz_emit_field_reals(what, "lambda0", p->lambda0, FF_STATE_DIM);
    fz_emit_field_reals(what, "a0", p->a0, FF_STATE_DIM);
    fz_emit_field_reals(what, "sf_inv_ck", p->sf_inv_ck, FF_STATE_DIM);
    fz_emit_field_reals(what, "thrust_coef", p->thrust_coef, FF_STATE_DIM);
    fz_emit_field_reals(what, "basis_m", p->basis_m, FF_MAT6_LEN);
    fz_emit_field_reals(what, "s_local", p->s_local, FF_MAT6_LEN);
    fz_emit_field_reals(what, "mu_local", p->mu_local, FF_STATE_DIM);
    fz_emit_field_reals(what, "a0_mid", p->a0_mid, FF_STATE_DIM);
    fz_emit_field_reals(what, "state_map", p->state_map, FF_MAT6_LEN);
    fz_emit_field_reals(what, "af_end", p->af_end, FF_STATE_DIM);
}

/** Every field of an FfPmpPlan; lambda0 over its N spacecraft (all FF_MAX_SPACECRAFT when N is out of range). */
static inline void fz_emit_pmp_plan(const char *what, const FfPmpPlan *p)
{
    const ff_real sc[10] = {p->theta1_rad, p->theta2_rad, p->dtheta_rad, p->cost_energy, p->miss_pos_m,
                            p->miss_vel_m_rad, p->cond_xz, p->cond_y, p->max_accel_mps2, p->clamped_fraction};
    const long iv[5] = {(long)p->num_spacecraft, (long)p->steps, (long)p->discretization, (long)p->clamped_count,
                        (long)p->valid_marker};
    const int n = ((p->num_spacecraft >= 1) && (p->num_spacecraft <= FF_MAX_SPACECRAFT)) ? p->num_spacecraft
                                                                                        : FF_MAX_SPACECRAFT;
    fz_emit_field_ints(what, "plan (N n disc clamped_count marker)", iv, 5u);
    fz_emit_field_reals(what, "plan (th1 th2 dth cost miss_pos miss_vel cond_xz cond_y max_accel clamped_frac)",
                        sc, 10u);
    fz_emit_field_reals(what, "plan lambda0", p->lambda0, (size_t)n * FF_STATE_DIM);
}

static inline void fz_emit_avoid_report(const char *what, const FfPmpAvoidReport *r)
{
    const ff_real sc[7] = {r->residual_m, r->relaxation_final, r->delta0_used, r->cost_avoidance, r->closest_m,
                           r->closest_theta_rad, r->unprotected_closest_m};
    const long iv[9] = {(long)r->mode, (long)r->converged, (long)r->iterations, (long)r->auto_steps,
                        (long)r->auto_reached, (long)r->endpoint_violation, (long)r->closest_i,
                        (long)r->closest_j, (long)r->closest_step};
    fz_emit_field_ints(what, "report (mode conv iter auto_steps auto_reached endpoint_viol closest_i j step)",
                       iv, 9u);
    fz_emit_field_reals(what, "report (residual omega_final delta0 cost_avoid closest closest_th unprotected)",
                        sc, 7u);
}

/** The guidance object's state (not its config copy, an input): its scalars and, with a stored
 *  plan, that plan's problem, the plan, its report, its clamped controls and (avoidance on) its
 *  avoidance reference over the plan's grid. */
static inline void fz_emit_guidance(const char *what, const FfGuidance *g)
{
    const ff_real sc[6] = {g->theta1_rad, g->theta2_rad, g->dtheta_nominal_rad, g->plan_t_s, g->plan_theta_rad,
                           g->next_replan_s};
    const long iv[7] = {(long)g->have_plan, (long)g->replans, (long)g->failed_replans, (long)g->last_replan_status,
                        (long)g->warm_replans, (long)g->last_replan_warm, (long)g->valid_marker};
    const int nsc = ((g->plan.num_spacecraft >= 1) && (g->plan.num_spacecraft <= FF_MAX_SPACECRAFT))
                        ? g->plan.num_spacecraft
                        : 0;
    const int steps = ((g->plan.steps >= 0) && (g->plan.steps <= FF_MAX_STEPS)) ? g->plan.steps : 0;
    fz_emit_field_ints(what, "(have_plan replans failed last_status warm_replans last_warm marker)", iv, 7u);
    fz_emit_field_reals(what, "(th1 th2 dth_nominal plan_t plan_th next_replan)", sc, 6u);
    if (g->have_plan != 0) {
        const ff_real pb[2] = {g->problem.theta1_rad, g->problem.theta2_rad};
        const long pbi[2] = {(long)g->problem.num_spacecraft, (long)g->problem.steps};
        fz_emit_field_ints(what, "problem (N n)", pbi, 2u);
        fz_emit_field_reals(what, "problem (th1 th2)", pb, 2u);
        fz_emit_field_reals(what, "problem initial", g->problem.initial_lvlhd_dth, (size_t)(nsc * FF_STATE_DIM));
        fz_emit_pmp_plan(what, &g->plan);
        fz_emit_avoid_report(what, &g->report);
        fz_emit_field_reals(what, "u_clamped", g->u_clamped_lvlhd_mps2, (size_t)(steps * nsc * 3));
        if (g->report.mode != FF_PMP_AVOID_OFF) {
            fz_emit_field_reals(what, "avoid_work ref", g->avoid_work.ref_pos_lvlhd_m,
                                (size_t)((steps + 1) * nsc * 3));
        }
    }
}

#endif /* FFCORE_TESTS_FUZZ_EMIT_H */

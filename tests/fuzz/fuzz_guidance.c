/**
 * @file fuzz_guidance.c
 * @brief libFuzzer harness: ff_guidance_config_init, ff_guidance_init, then a few
 *        ff_guidance_step_lvlhd_dt / ff_guidance_replan_lvlhd_dt / ff_guidance_command_lvlhd /
 *        ff_guidance_next_replan_s calls at fuzzed times and states; steps <= 96 (plus
 *        out-of-range values) so that one execution stays fast. FfGuidance (~3 MB) is static.
 * Invariants: status in range; every command finite, zero on error, and within
 * u_max / mass per axis; next_s finite on FF_OK, 0 on error; init error -> valid_marker 0.
 */
#include "fuzz_common.h"

static FfGuidance g;

static void check_cmd(const char *what, FfStatus st, const ff_real *cmd, const FfGuidanceConfig *cfg)
{
    int i;
    fz_check_outputs(what, st, cmd, FF_GUIDANCE_CMD_LEN);
    for (i = 0; i < FF_GUIDANCE_CMD_LEN; i++) {
        const int sc = i / 3;
        if (sc < cfg->num_spacecraft) {
            const double lim = (double)cfg->u_max_n / (double)cfg->mass_kg[sc];
            if (fabs((double)cmd[i]) > (lim * (1.0 + (4.0 * DBL_EPSILON)))) {
                FZ_FAIL("%s: cmd[%d] = %.17g above u_max/m = %.17g", what, i, (double)cmd[i], lim);
            }
        } else if (cmd[i] != (ff_real)0) {
            FZ_FAIL("%s: unused slot %d = %.17g not 0", what, i, (double)cmd[i]);
        } else {
            /* unused slot, zero */
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FzCursor c = {data, size, 0u};
    FfOrbit orbit;
    FfGuidanceConfig cfg;
    ff_real states[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real cmd[FF_GUIDANCE_CMD_LEN];
    ff_real next = (ff_real)1;
    FfStatus st;
    int i;
    int k;
    double period;
    const FfStatus ost = fz_orbit(&c, &orbit);
    fz_check_status("ff_orbit_init", ost);
    (void)ff_guidance_config_init(&cfg);
    period = (ost == FF_OK) ? (6.283185307179586 / (double)orbit.n_rad_s) : 6000.0;
    cfg.t1_s = (ff_real)fz_real(&c, -period, period);
    cfg.t2_s = (ff_real)((double)cfg.t1_s + fz_real(&c, 0.0, 3.0 * period));
    cfg.num_spacecraft = fz_int(&c, 1, 3);
    cfg.steps = fz_int(&c, 16, 96);
    if (cfg.steps > 96) {
        cfg.steps = FF_MAX_STEPS + 1;
    }
    cfg.discretization = (FfPmpDiscretization)fz_int(&c, 0, 1);
    for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); i++) {
        cfg.target_lvlhd_dt[i] = (ff_real)fz_real(&c, -1e3, 1e3);
    }
    for (i = 0; i < FF_MAX_SPACECRAFT; i++) {
        cfg.mass_kg[i] = (ff_real)fz_real(&c, 1.0, 500.0);
    }
    cfg.u_min_n = (ff_real)fz_real(&c, 0.0, 1e-3);
    cfg.u_max_n = (ff_real)fz_real(&c, 1e-3, 1.0);
    cfg.avoidance.mode = (FfPmpAvoidMode)fz_int(&c, 0, 3);
    cfg.avoidance.rho_min_m = (ff_real)fz_real(&c, 1.0, 500.0);
    cfg.avoidance.delta0 = (ff_real)fz_real(&c, 0.0, 1e-20);
    cfg.avoidance.max_iterations = fz_int(&c, 1, 4);
    if (cfg.avoidance.max_iterations > 4) {
        cfg.avoidance.max_iterations = FF_PMP_AVOID_MAX_ITER + 1;
    }
    cfg.replan_every_s = (ff_real)fz_real(&c, -10.0, period);
    cfg.final_replan_every_s = (ff_real)fz_real(&c, -10.0, period / 10.0);
    cfg.final_window_s = (ff_real)fz_real(&c, -10.0, period);
    cfg.min_replan_window_s = (ff_real)fz_real(&c, -1.0, 100.0);
    for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); i++) {
        states[i] = (ff_real)fz_real(&c, -1e3, 1e3);
    }

    g.valid_marker = 0u;
    st = ff_guidance_init(&g, &orbit, &cfg);
    if (fz_verbose() != 0) {
        (void)fprintf(stderr, "orbit a %.17g e %.17g (status %d); init %d: t %.17g..%.17g N %d steps %d u %.17g..%.17g\n",
                      (double)orbit.sma_m, (double)orbit.ecc, (int)ost, (int)st, (double)cfg.t1_s, (double)cfg.t2_s,
                      cfg.num_spacecraft, cfg.steps, (double)cfg.u_min_n, (double)cfg.u_max_n);
        fz_print_reals("mass", cfg.mass_kg, FF_MAX_SPACECRAFT);
    }
    fz_check_status("ff_guidance_init", st);
    fz_emit_guidance("after init", &g);
    if (st != FF_OK) {
        if (g.valid_marker != 0u) {
            FZ_FAIL("ff_guidance_init error %d left valid_marker set", (int)st);
        }
        st = ff_guidance_step_lvlhd_dt(&g, cfg.t1_s, states, cmd, NULL);
        if (st != FF_ERR_NOT_INITIALISED) {
            FZ_FAIL("step on a failed init returned %d", (int)st);
        }
        fz_check_outputs("step (not initialised)", st, cmd, FF_GUIDANCE_CMD_LEN);
        return 0;
    }
    for (k = 0; k < 4; k++) {
        const uint8_t op = fz_byte(&c);
        const double t = (double)cfg.t1_s + (fz_real(&c, -0.1, 1.2) * (double)(cfg.t2_s - cfg.t1_s));
        int replanned = 7;
        (void)memset(cmd, 0x55, sizeof cmd);
        if ((op % 4u) == 0u) {
            st = ff_guidance_replan_lvlhd_dt(&g, (ff_real)t, states);
            fz_check_status("ff_guidance_replan_lvlhd_dt", st);
            fz_emit_guidance("after replan", &g);
        } else if ((op % 4u) == 1u) {
            st = ff_guidance_command_lvlhd(&g, (ff_real)t, cmd);
            check_cmd("ff_guidance_command_lvlhd", st, cmd, &cfg);
        } else if ((op % 4u) == 2u) {
            st = ff_guidance_next_replan_s(&g, (ff_real)t, &next);
            fz_check_outputs("ff_guidance_next_replan_s", st, &next, 1u);
        } else {
            st = ff_guidance_step_lvlhd_dt(&g, (ff_real)t, states, cmd, &replanned);
            check_cmd("ff_guidance_step_lvlhd_dt", st, cmd, &cfg);
            fz_emit_int("ff_guidance_step_lvlhd_dt replanned", (long)replanned);
            fz_emit_guidance("after step", &g);
            if ((replanned != 0) && (replanned != 1)) {
                FZ_FAIL("replanned = %d", replanned);
            }
        }
        states[k] = (ff_real)fz_real(&c, -1e3, 1e3);
    }
    return 0;
}

/**
 * @file fuzz_th.c
 * @brief libFuzzer harness: ff_th_phi, ff_th_psi, ff_th_c, ff_th_c_inv, ff_th_phi_inv,
 *        ff_th_stm, ff_th_physical_to_pseudo / pseudo_to_physical, ff_th_s_matrix,
 *        and the LVLH_D helpers (ff_lvlh_*).
 * Invariants (besides status range, finite on FF_OK, zeroed on error): C~ C~^-1 = I to
 * 1e-12 (max|C~| max|C~^-1|); S~ symmetric (bitwise: filled symmetrically).
 */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FzCursor c = {data, size, 0u};
    FfOrbit orbit;
    ff_real m[FF_MAT6_LEN];
    ff_real m2[FF_MAT6_LEN];
    ff_real v[FF_STATE_DIM];
    ff_real w[FF_STATE_DIM];
    ff_real a4[FF_MAT4_LEN];
    ff_real a2[FF_MAT2_LEN];
    ff_real s2 = (ff_real)1;
    FfStatus st;
    int i;
    const FfStatus ost = fz_orbit(&c, &orbit);
    const double th = fz_real(&c, -20.0, 20.0);
    const double th0 = fz_real(&c, -20.0, 20.0);
    const double ecc = fz_real(&c, 0.0, 0.99);
    const int nodes = fz_int(&c, 0, 80);
    for (i = 0; i < FF_STATE_DIM; i++) {
        v[i] = (ff_real)fz_real(&c, -1e5, 1e5);
    }
    fz_check_status("ff_orbit_init", ost);
    if (fz_verbose() != 0) {
        (void)fprintf(stderr, "orbit a %.17g e %.17g mu %.17g (status %d) theta %.17g theta0 %.17g ecc %.17g nodes %d\n",
                      (double)orbit.sma_m, (double)orbit.ecc, (double)orbit.mu_m3s2, (int)ost, th, th0, ecc, nodes);
        fz_print_reals("v", v, FF_STATE_DIM);
    }

    (void)memset(m, 0x55, sizeof m);
    st = ff_th_phi(&orbit, (ff_real)th, (ff_real)th0, m);
    fz_check_outputs("ff_th_phi", st, m, FF_MAT6_LEN);
    (void)memset(m, 0x55, sizeof m);
    st = ff_th_psi(&orbit, (ff_real)th, (ff_real)th0, m);
    fz_check_outputs("ff_th_psi", st, m, FF_MAT6_LEN);
    (void)memset(m, 0x55, sizeof m);
    st = ff_th_phi_inv(&orbit, (ff_real)th, (ff_real)th0, m);
    fz_check_outputs("ff_th_phi_inv", st, m, FF_MAT6_LEN);
    (void)memset(m, 0x55, sizeof m);
    st = ff_th_stm(&orbit, (ff_real)th, (ff_real)th0, m);
    fz_check_outputs("ff_th_stm", st, m, FF_MAT6_LEN);

    (void)memset(m, 0x55, sizeof m);
    (void)memset(m2, 0x55, sizeof m2);
    st = ff_th_c((ff_real)ecc, m);
    fz_check_outputs("ff_th_c", st, m, FF_MAT6_LEN);
    {
        const FfStatus st2 = ff_th_c_inv((ff_real)ecc, m2);
        fz_check_outputs("ff_th_c_inv", st2, m2, FF_MAT6_LEN);
        if ((st == FF_OK) && (st2 == FF_OK)) {
            int r;
            int k;
            const double tol = 1e-12 * fz_max_abs(m, FF_MAT6_LEN) * fz_max_abs(m2, FF_MAT6_LEN);
            for (r = 0; r < 6; r++) {
                for (k = 0; k < 6; k++) {
                    double sum = 0.0;
                    int j;
                    for (j = 0; j < 6; j++) {
                        sum += (double)m[(r * 6) + j] * (double)m2[(j * 6) + k];
                    }
                    if (fabs(sum - ((r == k) ? 1.0 : 0.0)) > tol) {
                        FZ_FAIL("C~ C~^-1 [%d][%d] = %.17g (e = %.17g)", r, k, sum, ecc);
                    }
                }
            }
        }
    }

    (void)memset(w, 0x55, sizeof w);
    st = ff_th_physical_to_pseudo(&orbit, (ff_real)th, v, w);
    fz_check_outputs("ff_th_physical_to_pseudo", st, w, FF_STATE_DIM);
    (void)memset(w, 0x55, sizeof w);
    st = ff_th_pseudo_to_physical(&orbit, (ff_real)th, v, w);
    fz_check_outputs("ff_th_pseudo_to_physical", st, w, FF_STATE_DIM);

    (void)memset(m, 0x55, sizeof m);
    st = ff_th_s_matrix(&orbit, (ff_real)th0, (ff_real)th, nodes, m);
    fz_check_outputs("ff_th_s_matrix", st, m, FF_MAT6_LEN);
    if (st == FF_OK) {
        int r;
        int k;
        for (r = 0; r < 6; r++) {
            for (k = 0; k < r; k++) {
                if (m[(r * 6) + k] != m[(k * 6) + r]) {
                    FZ_FAIL("ff_th_s_matrix not symmetric at [%d][%d]", r, k);
                }
            }
        }
    }

    /* LVLH_D helpers */
    (void)memset(a4, 0x55, sizeof a4);
    (void)memset(a2, 0x55, sizeof a2);
    st = ff_lvlh_a_blocks((ff_real)ecc, (ff_real)th, a4, a2);
    fz_check_outputs("ff_lvlh_a_blocks xz", st, a4, FF_MAT4_LEN);
    fz_check_outputs("ff_lvlh_a_blocks y", st, a2, FF_MAT2_LEN);
    (void)memset(m, 0x55, sizeof m);
    st = ff_lvlh_a_matrix((ff_real)ecc, (ff_real)th, m);
    fz_check_outputs("ff_lvlh_a_matrix", st, m, FF_MAT6_LEN);
    (void)memset(m, 0x55, sizeof m);
    st = ff_lvlh_stm(&orbit, (ff_real)th, (ff_real)th0, m);
    fz_check_outputs("ff_lvlh_stm", st, m, FF_MAT6_LEN);
    st = ff_lvlh_input_scale(&orbit, (ff_real)th, &s2);
    fz_check_outputs("ff_lvlh_input_scale", st, &s2, 1u);
    (void)memset(w, 0x55, sizeof w);
    st = ff_lvlh_vec_from_rsw(v, w);
    fz_check_outputs("ff_lvlh_vec_from_rsw", st, w, 3u);
    (void)memset(w, 0x55, sizeof w);
    st = ff_lvlh_vec_to_rsw(v, w);
    fz_check_outputs("ff_lvlh_vec_to_rsw", st, w, 3u);
    (void)memset(w, 0x55, sizeof w);
    st = ff_lvlh_state_from_rsw_dt(&orbit, (ff_real)th, v, w);
    fz_check_outputs("ff_lvlh_state_from_rsw_dt", st, w, FF_STATE_DIM);
    (void)memset(w, 0x55, sizeof w);
    st = ff_lvlh_state_to_rsw_dt(&orbit, (ff_real)th, v, w);
    fz_check_outputs("ff_lvlh_state_to_rsw_dt", st, w, FF_STATE_DIM);
    (void)memset(w, 0x55, sizeof w);
    st = ff_lvlh_state_dt_to_dth(&orbit, (ff_real)th, v, w);
    fz_check_outputs("ff_lvlh_state_dt_to_dth", st, w, FF_STATE_DIM);
    (void)memset(w, 0x55, sizeof w);
    st = ff_lvlh_state_dth_to_dt(&orbit, (ff_real)th, v, w);
    fz_check_outputs("ff_lvlh_state_dth_to_dt", st, w, FF_STATE_DIM);
    return 0;
}

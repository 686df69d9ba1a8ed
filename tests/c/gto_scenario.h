/**
 * @file gto_scenario.h
 * @brief The built-in gto scenario (python/ffcore/scenario.py, docs/scenario.md) for the C
 *        programs that fly it (benchmarks/c/bench_pontryagin.c, tests/golden/golden_cases.c):
 *        its three spacecraft at t1 and their targets at t2, LVLH_D d/dt in paper order
 *        [x, x', z, z', y, y'] (m, m/s), as printed by
 *        core.lvlh_xyz_to_paper_order(scenario.gto().initial_states("lvlh")); masses 150 kg,
 *        rho_min 100 m, delta0 2.155e-11 1/s^4. Its free plans bring SC1-SC2 to 51 m.
 *        The orbit and window are the paper's GTO (Dumitriu et al. 2005, section 4):
 *        a = 26624.1 km, e = 0.7304, mu = 3.986e14 m^3/s^2, t1 = 14416.94 s, t2 = 28816.94 s
 *        from perigee, thrust limits 0.1 uN .. 50 mN.
 */
#ifndef FFCORE_TESTS_GTO_SCENARIO_H
#define FFCORE_TESTS_GTO_SCENARIO_H

#define GTO_SMA_M (2.66241e7)
#define GTO_ECC (0.7304)
#define GTO_MU_M3S2 (3.986e14)
#define GTO_T1_S (14416.94)
#define GTO_T2_S (28816.94)
#define GTO_U_MIN_N (1e-7)
#define GTO_U_MAX_N (0.05)
#define GTO_MASS_KG (150.0)
#define GTO_RHO_MIN_M (100.0)
#define GTO_DELTA0 (2.155e-11)

static const double gto_initial_lvlhd_dt[3][6] = {
    {-2788.3129796938997, 0.03660092460559433, -661.1056062863224, 0.007085310616461005,
     -723.4199684345914, 0.002216183042718936},
    {2996.28, -0.041224, -866.78, -0.040108, 296.12, -0.040155},
    {17.49539960173777, -0.018301021486995445, 518.5509718524515, 0.08688380335829834,
     -2711.112152339467, 0.031450193002961035}};
static const double gto_target_lvlhd_dt[3][6] = {
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {-242.1, 0.01199846770182634, 62.35, 0.007468198521793775, 0.0, 0.0},
    {67.05331607404018, -0.03113023241983426, -240.8397502562126, -0.01937637050983727, 0.0, 0.0}};

#endif /* FFCORE_TESTS_GTO_SCENARIO_H */

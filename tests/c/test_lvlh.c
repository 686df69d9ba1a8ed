/**
 * @file test_lvlh.c
 * @brief LVLH_D theta-domain model (ff_lvlh.h) against the Tschauner-Hempel
 *        equations of ff_th.h after the change of frame:
 *  - A_D(theta) equals the RSW pseudo-coordinate dynamics (Cho et al. eq. 5)
 *    mapped to physical d/dtheta coordinates and to LVLH_D (analytic map), and
 *    the central difference of ff_th_stm mapped through the conversions;
 *  - RK4 propagation of the LVLH_D model (free and with a constant thrust)
 *    equals ff_th_stm / an RK4 solve of the pseudo system mapped through the
 *    conversions, and ff_lvlh_stm equals the mapped ff_th_stm;
 *  - round trips of every conversion; bad inputs.
 */
#include <math.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

#define MU FF_MU_EARTH_M3S2

/** c = a b for 6x6 row-major doubles. */
static void mul6(const double *a, const double *b, double *c)
{
    int i, j, k;
    for (i = 0; i < 6; ++i) {
        for (j = 0; j < 6; ++j) {
            double s = 0.0;
            for (k = 0; k < 6; ++k) {
                s += a[i * 6 + k] * b[k * 6 + j];
            }
            c[i * 6 + j] = s;
        }
    }
}

/** max |a_ij - b_ij| / max(max|b_ij|, floor). */
static double rel_diff(const double *a, const double *b, int n, double floor_)
{
    double d = 0.0, m = floor_;
    int i;
    for (i = 0; i < n; ++i) {
        if (fabs(a[i] - b[i]) > d) {
            d = fabs(a[i] - b[i]);
        }
        if (fabs(b[i]) > m) {
            m = fabs(b[i]);
        }
    }
    return d / m;
}

/**
 * Analytic A of the LVLH_D d/dtheta model from Cho et al. eq. (5): pseudo
 * dynamics xi~' = A~ xi~ with A1 = diag(3/rho, 0, -1), A2 = [[0,2,0],[-2,0,0],[0,0,0]],
 * xi~ = T w (w = RSW [r; r'], Gamma-free T = [[rho I, 0], [rho' I, rho I]]), so
 * w' = T^-1 (A~ T - T') w, then s = M w with M the RSW -> LVLH_D permutation.
 */
static void a_from_th(double e, double th, double a_d[36])
{
    double rho = 1.0 + e * cos(th), rp = -e * sin(th), rpp = -e * cos(th);
    double at[36] = {0}, t[36] = {0}, tp[36] = {0}, tinv[36] = {0}, tmp[36], tmp2[36], aw[36];
    double m[36] = {0}, mt[36];
    int i, j;
    for (i = 0; i < 3; ++i) {
        at[i * 6 + 3 + i] = 1.0;
        t[i * 6 + i] = rho;
        t[(3 + i) * 6 + i] = rp;
        t[(3 + i) * 6 + 3 + i] = rho;
        tp[i * 6 + i] = rp;
        tp[(3 + i) * 6 + i] = rpp;
        tp[(3 + i) * 6 + 3 + i] = rp;
        tinv[i * 6 + i] = 1.0 / rho;
        tinv[(3 + i) * 6 + i] = -rp / (rho * rho);
        tinv[(3 + i) * 6 + 3 + i] = 1.0 / rho;
    }
    at[3 * 6 + 0] = 3.0 / rho;
    at[5 * 6 + 2] = -1.0;
    at[3 * 6 + 4] = 2.0;
    at[4 * 6 + 3] = -2.0;
    mul6(at, t, tmp);
    for (i = 0; i < 36; ++i) {
        tmp[i] -= tp[i];
    }
    mul6(tinv, tmp, aw);
    /* M: s = [x_D, x_D', z_D, z_D', y_D, y_D'] = [y, y', -x, -x', -z, -z'] of w = [x y z x' y' z'] */
    m[0 * 6 + 1] = 1.0;
    m[1 * 6 + 4] = 1.0;
    m[2 * 6 + 0] = -1.0;
    m[3 * 6 + 3] = -1.0;
    m[4 * 6 + 2] = -1.0;
    m[5 * 6 + 5] = -1.0;
    for (i = 0; i < 6; ++i) {
        for (j = 0; j < 6; ++j) {
            mt[i * 6 + j] = m[j * 6 + i];
        }
    }
    mul6(m, aw, tmp2);
    mul6(tmp2, mt, a_d);
}

/** LVLH_D d/dtheta state at th0 -> closed form ff_th_stm -> LVLH_D d/dtheta at th. */
static int th_propagate(const FfOrbit *o, double th, double th0, const double s0[6], double s1[6])
{
    double rsw[6], ps[6], ps1[6], stm[36];
    int st = 0;
    st |= (int)ff_lvlh_state_to_rsw_dt(o, th0, s0, rsw);
    st |= (int)ff_th_physical_to_pseudo(o, th0, rsw, ps);
    st |= (int)ff_th_stm(o, th, th0, stm);
    {
        int i, k;
        for (i = 0; i < 6; ++i) {
            ps1[i] = 0.0;
            for (k = 0; k < 6; ++k) {
                ps1[i] += stm[i * 6 + k] * ps[k];
            }
        }
    }
    st |= (int)ff_th_pseudo_to_physical(o, th, ps1, rsw);
    st |= (int)ff_lvlh_state_from_rsw_dt(o, th, rsw, s1);
    return st;
}

/** The mapped ff_th_stm as a 6x6 matrix (column by column). */
static int th_stm_mapped(const FfOrbit *o, double th, double th0, double phi[36])
{
    int j, i, st = 0;
    for (j = 0; j < 6; ++j) {
        double e_j[6] = {0}, col[6];
        e_j[j] = 1.0;
        st |= th_propagate(o, th, th0, e_j, col);
        for (i = 0; i < 6; ++i) {
            phi[i * 6 + j] = col[i];
        }
    }
    return st;
}

/** LVLH_D model right-hand side with a constant LVLH_D acceleration u = (u_x, u_y, u_z). */
static void rhs_lvlh(const FfOrbit *o, double th, const double s[6], const double u_xyz[3],
                     double ds[6])
{
    double a[36], sc = 0.0;
    int i, k;
    (void)ff_lvlh_a_matrix(o->ecc, th, a);
    (void)ff_lvlh_input_scale(o, th, &sc);
    for (i = 0; i < 6; ++i) {
        ds[i] = 0.0;
        for (k = 0; k < 6; ++k) {
            ds[i] += a[i * 6 + k] * s[k];
        }
    }
    ds[FF_LVLHD_XP] += sc * u_xyz[0];
    ds[FF_LVLHD_ZP] += sc * u_xyz[2];
    ds[FF_LVLHD_YP] += sc * u_xyz[1];
}

static void rk4_lvlh(const FfOrbit *o, double th0, double th1, int steps, double s[6],
                     const double u_xyz[3])
{
    double h = (th1 - th0) / steps;
    int k, i;
    for (k = 0; k < steps; ++k) {
        double t = th0 + k * h, k1[6], k2[6], k3[6], k4[6], y[6];
        rhs_lvlh(o, t, s, u_xyz, k1);
        for (i = 0; i < 6; ++i) y[i] = s[i] + 0.5 * h * k1[i];
        rhs_lvlh(o, t + 0.5 * h, y, u_xyz, k2);
        for (i = 0; i < 6; ++i) y[i] = s[i] + 0.5 * h * k2[i];
        rhs_lvlh(o, t + 0.5 * h, y, u_xyz, k3);
        for (i = 0; i < 6; ++i) y[i] = s[i] + h * k3[i];
        rhs_lvlh(o, t + h, y, u_xyz, k4);
        for (i = 0; i < 6; ++i) s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

/** Pseudo system of Cho et al. eq. (4)-(5) with thrust T (RSW, m/s^2): u~ = Gamma^3/rho^3 T. */
static void rhs_pseudo(const FfOrbit *o, double th, const double x[6], const double t_rsw[3],
                       double dx[6])
{
    double rho = 1.0 + o->ecc * cos(th);
    double g3 = pow(o->gamma_s05, 3.0) / (rho * rho * rho);
    dx[0] = x[3];
    dx[1] = x[4];
    dx[2] = x[5];
    dx[3] = 3.0 / rho * x[0] + 2.0 * x[4] + g3 * t_rsw[0];
    dx[4] = -2.0 * x[3] + g3 * t_rsw[1];
    dx[5] = -x[2] + g3 * t_rsw[2];
}

static void rk4_pseudo(const FfOrbit *o, double th0, double th1, int steps, double x[6],
                       const double t_rsw[3])
{
    double h = (th1 - th0) / steps;
    int k, i;
    for (k = 0; k < steps; ++k) {
        double t = th0 + k * h, k1[6], k2[6], k3[6], k4[6], y[6];
        rhs_pseudo(o, t, x, t_rsw, k1);
        for (i = 0; i < 6; ++i) y[i] = x[i] + 0.5 * h * k1[i];
        rhs_pseudo(o, t + 0.5 * h, y, t_rsw, k2);
        for (i = 0; i < 6; ++i) y[i] = x[i] + 0.5 * h * k2[i];
        rhs_pseudo(o, t + 0.5 * h, y, t_rsw, k3);
        for (i = 0; i < 6; ++i) y[i] = x[i] + h * k3[i];
        rhs_pseudo(o, t + h, y, t_rsw, k4);
        for (i = 0; i < 6; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

static void test_a_matches_th(void)
{
    unsigned long long rng = 0x1234567ULL;
    double worst_an = 0.0, worst_fd = 0.0;
    int trial;
    for (trial = 0; trial < 200; ++trial) {
        double e = ff_test_uniform(&rng, 0.0, 0.9);
        double th = ff_test_uniform(&rng, -10.0, 10.0);
        double a[36], a_ref[36], phi_p[36], phi_m[36], fd[36];
        double h = 1e-4;
        FfOrbit o;
        int i;
        FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6 + 3.0e7 * ff_test_uniform(&rng, 0.0, 1.0), e, MU),
                        FF_OK);
        FF_CHECK_STATUS(ff_lvlh_a_matrix(e, th, a), FF_OK);
        a_from_th(e, th, a_ref);
        if (rel_diff(a, a_ref, 36, 1.0) > worst_an) {
            worst_an = rel_diff(a, a_ref, 36, 1.0);
        }
        /* central difference of the mapped closed-form STM: (Phi(th+h) - Phi(th-h)) / 2h = A + O(h^2) */
        FF_CHECK(th_stm_mapped(&o, th + h, th, phi_p) == 0);
        FF_CHECK(th_stm_mapped(&o, th - h, th, phi_m) == 0);
        for (i = 0; i < 36; ++i) {
            fd[i] = (phi_p[i] - phi_m[i]) / (2.0 * h);
        }
        if (rel_diff(fd, a, 36, 1.0) > worst_fd) {
            worst_fd = rel_diff(fd, a, 36, 1.0);
        }
    }
    printf("A_D vs mapped TH: analytic %.2e, central difference of ff_th_stm %.2e\n", worst_an,
           worst_fd);
    FF_CHECK(worst_an <= 1e-14);
    /* O(h^2) with h = 1e-4, third derivatives growing like 1/(1-e)^3 up to e = 0.9 (seen: 5e-8) */
    FF_CHECK(worst_fd <= 1e-6);
}

static void test_propagation(void)
{
    unsigned long long rng = 0xfeedULL;
    double worst_rk = 0.0, worst_stm = 0.0, worst_u = 0.0;
    int trial;
    for (trial = 0; trial < 12; ++trial) {
        double e = ff_test_uniform(&rng, 0.0, 0.8);
        double th0 = ff_test_uniform(&rng, -4.0, 4.0);
        double th1 = th0 + ff_test_uniform(&rng, 0.3, 7.0);
        double s0[6], s_rk[6], s_th[6], phi[36], phi_ref[36], s_stm[6];
        double zero_u[3] = {0.0, 0.0, 0.0};
        FfOrbit o;
        int i, k;
        FF_CHECK_STATUS(ff_orbit_init(&o, 8.0e6 + 2.0e7 * ff_test_uniform(&rng, 0.0, 1.0), e, MU),
                        FF_OK);
        for (i = 0; i < 6; ++i) {
            s0[i] = ff_test_uniform(&rng, -1000.0, 1000.0);
        }
        memcpy(s_rk, s0, sizeof s0);
        rk4_lvlh(&o, th0, th1, 20000, s_rk, zero_u);
        FF_CHECK(th_propagate(&o, th1, th0, s0, s_th) == 0);
        if (rel_diff(s_rk, s_th, 6, 1.0) > worst_rk) {
            worst_rk = rel_diff(s_rk, s_th, 6, 1.0);
        }
        /* ff_lvlh_stm (own closed form) against ff_th_stm mapped */
        FF_CHECK_STATUS(ff_lvlh_stm(&o, th1, th0, phi), FF_OK);
        FF_CHECK(th_stm_mapped(&o, th1, th0, phi_ref) == 0);
        if (rel_diff(phi, phi_ref, 36, 1.0) > worst_stm) {
            worst_stm = rel_diff(phi, phi_ref, 36, 1.0);
        }
        for (i = 0; i < 6; ++i) {
            s_stm[i] = 0.0;
            for (k = 0; k < 6; ++k) {
                s_stm[i] += phi[i * 6 + k] * s0[k];
            }
        }
        FF_CHECK(rel_diff(s_stm, s_th, 6, 1.0) <= 1e-9);
        /* forced: constant thrust, LVLH_D model against the pseudo system of Cho et al. */
        {
            double t_rsw[3], u_d[3], rsw[6], ps[6], s_u[6], s_ref[6];
            for (i = 0; i < 3; ++i) {
                t_rsw[i] = ff_test_uniform(&rng, -1e-4, 1e-4);
            }
            FF_CHECK_STATUS(ff_lvlh_vec_from_rsw(t_rsw, u_d), FF_OK);
            memcpy(s_u, s0, sizeof s0);
            rk4_lvlh(&o, th0, th1, 20000, s_u, u_d);
            FF_CHECK_STATUS(ff_lvlh_state_to_rsw_dt(&o, th0, s0, rsw), FF_OK);
            FF_CHECK_STATUS(ff_th_physical_to_pseudo(&o, th0, rsw, ps), FF_OK);
            rk4_pseudo(&o, th0, th1, 20000, ps, t_rsw);
            FF_CHECK_STATUS(ff_th_pseudo_to_physical(&o, th1, ps, rsw), FF_OK);
            FF_CHECK_STATUS(ff_lvlh_state_from_rsw_dt(&o, th1, rsw, s_ref), FF_OK);
            if (rel_diff(s_u, s_ref, 6, 1.0) > worst_u) {
                worst_u = rel_diff(s_u, s_ref, 6, 1.0);
            }
        }
    }
    printf("propagation: RK4(LVLH_D) vs ff_th_stm %.2e, ff_lvlh_stm vs ff_th_stm %.2e, "
           "forced RK4 vs pseudo RK4 %.2e\n",
           worst_rk, worst_stm, worst_u);
    /* RK4, 20000 steps over <= 7 rad at e <= 0.8: truncation ~1e-10 relative */
    FF_CHECK(worst_rk <= 1e-8);
    FF_CHECK(worst_stm <= 1e-10);
    FF_CHECK(worst_u <= 1e-8);
}

static void test_stm_group(void)
{
    FfOrbit o;
    double p20[36], p21[36], p10[36], prod[36], eye[36] = {0}, p00[36];
    int i;
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, MU), FF_OK);
    FF_CHECK_STATUS(ff_lvlh_stm(&o, 3.4, 2.9, p10), FF_OK);
    FF_CHECK_STATUS(ff_lvlh_stm(&o, 8.1, 3.4, p21), FF_OK);
    FF_CHECK_STATUS(ff_lvlh_stm(&o, 8.1, 2.9, p20), FF_OK);
    mul6(p21, p10, prod);
    FF_CHECK(rel_diff(prod, p20, 36, 1.0) <= 1e-12);
    FF_CHECK_STATUS(ff_lvlh_stm(&o, 2.9, 2.9, p00), FF_OK);
    for (i = 0; i < 6; ++i) {
        eye[i * 7] = 1.0;
    }
    FF_CHECK(rel_diff(p00, eye, 36, 1.0) <= 1e-14);
    /* backwards: Phi(a, b) Phi(b, a) = I */
    FF_CHECK_STATUS(ff_lvlh_stm(&o, 2.9, 3.4, p21), FF_OK);
    mul6(p21, p10, prod);
    FF_CHECK(rel_diff(prod, eye, 36, 1.0) <= 1e-12);
    /* across the -pi / pi cut of the principal anomaly */
    FF_CHECK_STATUS(ff_lvlh_stm(&o, 3.3, 3.0, p10), FF_OK);
    FF_CHECK(th_stm_mapped(&o, 3.3, 3.0, prod) == 0);
    FF_CHECK(rel_diff(p10, prod, 36, 1.0) <= 1e-11);
}

static void test_round_trips(void)
{
    unsigned long long rng = 0xabcdefULL;
    FfOrbit o;
    int trial, i;
    double worst = 0.0;
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, MU), FF_OK);
    for (trial = 0; trial < 100; ++trial) {
        double th = ff_test_uniform(&rng, -20.0, 20.0);
        double rsw[6], d[6], back[6], dt[6], dth2[6], v[3], vd[3], vb[3], td = 0.0;
        for (i = 0; i < 6; ++i) {
            rsw[i] = ff_test_uniform(&rng, -1e4, 1e4) * (i >= 3 ? 1e-3 : 1.0);
        }
        FF_CHECK_STATUS(ff_lvlh_state_from_rsw_dt(&o, th, rsw, d), FF_OK);
        FF_CHECK_STATUS(ff_lvlh_state_to_rsw_dt(&o, th, d, back), FF_OK);
        worst = fmax(worst, rel_diff(back, rsw, 6, 1e-3));
        /* frame map: x_D = y_R, z_D = -x_R, y_D = -z_R; velocities / theta_dot */
        FF_CHECK_STATUS(ff_true_anomaly_rate(&o, th, &td), FF_OK);
        FF_CHECK_NEAR(d[FF_LVLHD_X], rsw[1], 0.0);
        FF_CHECK_NEAR(d[FF_LVLHD_Z], -rsw[0], 0.0);
        FF_CHECK_NEAR(d[FF_LVLHD_Y], -rsw[2], 0.0);
        FF_CHECK_REL(d[FF_LVLHD_XP] * td, rsw[4], 1e-15);
        FF_CHECK_REL(d[FF_LVLHD_ZP] * td, -rsw[3], 1e-15);
        FF_CHECK_REL(d[FF_LVLHD_YP] * td, -rsw[5], 1e-15);
        FF_CHECK_STATUS(ff_lvlh_state_dth_to_dt(&o, th, d, dt), FF_OK);
        FF_CHECK_STATUS(ff_lvlh_state_dt_to_dth(&o, th, dt, dth2), FF_OK);
        worst = fmax(worst, rel_diff(dth2, d, 6, 1e-3));
        FF_CHECK_REL(dt[FF_LVLHD_XP], rsw[4], 1e-15);
        /* in place (aliasing allowed) */
        memcpy(back, rsw, sizeof rsw);
        FF_CHECK_STATUS(ff_lvlh_state_from_rsw_dt(&o, th, back, back), FF_OK);
        FF_CHECK(rel_diff(back, d, 6, 1e-3) == 0.0);
        for (i = 0; i < 3; ++i) {
            v[i] = rsw[i];
        }
        FF_CHECK_STATUS(ff_lvlh_vec_from_rsw(v, vd), FF_OK);
        FF_CHECK_STATUS(ff_lvlh_vec_to_rsw(vd, vb), FF_OK);
        worst = fmax(worst, rel_diff(vb, v, 3, 1.0));
        {
            double sc = 0.0, rho = 1.0 + o.ecc * cos(th);
            FF_CHECK_STATUS(ff_lvlh_input_scale(&o, th, &sc), FF_OK);
            FF_CHECK_REL(sc, 1.0 / (td * td), 1e-13);
            FF_CHECK_REL(sc, pow(1.0 - o.ecc * o.ecc, 3.0) / (pow(rho, 4.0) * o.n_rad_s * o.n_rad_s),
                         1e-13);
        }
    }
    printf("round trips: worst %.2e\n", worst);
    FF_CHECK(worst <= 1e-15);
}

static void test_bad_input(void)
{
    FfOrbit o, bad;
    double s[6] = {1, 2, 3, 4, 5, 6}, out[6], m[36], a4[16], a2[4], v[3], sc = 1.0;
    int i, zero;
    memset(&bad, 0, sizeof bad);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6, 0.1, MU), FF_OK);
    FF_CHECK_STATUS(ff_lvlh_input_scale(NULL, 0.0, &sc), FF_ERR_NULL_POINTER);
    FF_CHECK(sc == 0.0);
    FF_CHECK_STATUS(ff_lvlh_input_scale(&o, 0.0, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_lvlh_input_scale(&bad, 0.0, &sc), FF_ERR_NOT_INITIALISED);
    FF_CHECK_STATUS(ff_lvlh_input_scale(&o, (double)NAN, &sc), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_lvlh_input_scale(&o, 1e8, &sc), FF_ERR_OUT_OF_RANGE);
    FF_CHECK_STATUS(ff_lvlh_a_blocks(1.0, 0.0, a4, a2), FF_ERR_ECC_RANGE);
    FF_CHECK_STATUS(ff_lvlh_a_blocks(-0.1, 0.0, a4, a2), FF_ERR_ECC_RANGE);
    FF_CHECK_STATUS(ff_lvlh_a_blocks((double)NAN, 0.0, a4, a2), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_lvlh_a_blocks(0.1, (double)INFINITY, a4, a2), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_lvlh_a_blocks(0.1, 0.0, NULL, a2), FF_ERR_NULL_POINTER);
    zero = 1;
    for (i = 0; i < 4; ++i) zero &= (a2[i] == 0.0);
    FF_CHECK(zero);
    for (i = 0; i < 36; ++i) m[i] = 7.0;
    FF_CHECK_STATUS(ff_lvlh_a_matrix(2.0, 0.0, m), FF_ERR_ECC_RANGE);
    zero = 1;
    for (i = 0; i < 36; ++i) zero &= (m[i] == 0.0);
    FF_CHECK(zero);
    FF_CHECK_STATUS(ff_lvlh_a_matrix(0.1, 0.0, NULL), FF_ERR_NULL_POINTER);
    for (i = 0; i < 36; ++i) m[i] = 7.0;
    FF_CHECK_STATUS(ff_lvlh_stm(&bad, 1.0, 0.0, m), FF_ERR_NOT_INITIALISED);
    zero = 1;
    for (i = 0; i < 36; ++i) zero &= (m[i] == 0.0);
    FF_CHECK(zero);
    FF_CHECK_STATUS(ff_lvlh_stm(&o, (double)NAN, 0.0, m), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_lvlh_stm(&o, 0.0, -1e8, m), FF_ERR_OUT_OF_RANGE);
    FF_CHECK_STATUS(ff_lvlh_stm(&o, 0.0, 0.0, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_lvlh_vec_from_rsw(NULL, v), FF_ERR_NULL_POINTER);
    FF_CHECK(v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0);
    {
        double vn[3] = {1.0, (double)NAN, 0.0};
        v[0] = 5.0;
        FF_CHECK_STATUS(ff_lvlh_vec_to_rsw(vn, v), FF_ERR_NOT_FINITE);
        FF_CHECK(v[0] == 0.0);
        FF_CHECK_STATUS(ff_lvlh_vec_to_rsw(vn, NULL), FF_ERR_NULL_POINTER);
    }
    for (i = 0; i < 6; ++i) out[i] = 9.0;
    FF_CHECK_STATUS(ff_lvlh_state_from_rsw_dt(&bad, 0.0, s, out), FF_ERR_NOT_INITIALISED);
    zero = 1;
    for (i = 0; i < 6; ++i) zero &= (out[i] == 0.0);
    FF_CHECK(zero);
    s[3] = (double)NAN;
    FF_CHECK_STATUS(ff_lvlh_state_to_rsw_dt(&o, 0.0, s, out), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_lvlh_state_dt_to_dth(&o, 0.0, s, out), FF_ERR_NOT_FINITE);
    s[3] = 4.0;
    FF_CHECK_STATUS(ff_lvlh_state_dth_to_dt(&o, 1e9, s, out), FF_ERR_OUT_OF_RANGE);
    FF_CHECK_STATUS(ff_lvlh_state_dth_to_dt(&o, 0.0, NULL, out), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_lvlh_state_dth_to_dt(&o, 0.0, s, NULL), FF_ERR_NULL_POINTER);
}

int main(void)
{
    test_a_matches_th();
    test_propagation();
    test_stm_group();
    test_round_trips();
    test_bad_input();
    FF_TEST_END();
}

/**
 * @file test_clamp.c
 * @brief Tests of ff_clamp_thrust().
 *
 * Expected values are worked by hand from the definitions in ff_clamp.h
 * (per axis: |u_i| < u_min -> 0, |u_i| > u_max -> sign(u_i) u_max, as
 * Dumitriu et al. eq. 9; norm: |u| < u_min -> 0, |u| > u_max -> u u_max/|u|).
 * Per-axis results involve no arithmetic and are compared exactly; norm
 * results involve a sqrt and a division, compared to a few eps.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"
#include "ff_math.h"

#define EPS ((double)FF_EPS)

static void set3(ff_real v[3], double a, double b, double c)
{
    v[0] = (ff_real)a;
    v[1] = (ff_real)b;
    v[2] = (ff_real)c;
}

static int eq3(const ff_real v[3], double a, double b, double c)
{
    return (v[0] == (ff_real)a) && (v[1] == (ff_real)b) && (v[2] == (ff_real)c);
}

static double norm3(const ff_real v[3])
{
    return sqrt((double)v[0] * (double)v[0] + (double)v[1] * (double)v[1] +
                (double)v[2] * (double)v[2]);
}

static void test_per_axis(void)
{
    ff_real u[3];
    ff_real out[3];
    int c = -1;

    /* dead band, pass-through, saturation, one of each, with signs */
    set3(u, 0.05, -0.5, 3.0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.1), FF_R(1.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, -0.5, 1.0));
    FF_CHECK(c == 1);
    set3(u, -0.09, 0.25, -7.0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.1), FF_R(1.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, 0.25, -1.0));
    FF_CHECK(c == 1);

    /* boundaries exactly at u_min and u_max are kept (strict inequalities) */
    set3(u, 0.125, -0.125, 1.0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.125), FF_R(1.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.125, -0.125, 1.0));
    FF_CHECK(c == 0);
    set3(u, -1.0, 1.0, 0.5);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.125), FF_R(1.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, -1.0, 1.0, 0.5));
    FF_CHECK(c == 0);
    /* one ulp outside each boundary is clamped */
    set3(u, nextafter(0.125, 0.0), nextafter(1.0, 2.0), 0.5);
    if (FF_REAL_IS_FLOAT) {
        set3(u, (double)nextafterf(0.125F, 0.0F), (double)nextafterf(1.0F, 2.0F), 0.5);
    }
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.125), FF_R(1.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, 1.0, 0.5));
    FF_CHECK(c == 1);

    /* zero components inside the dead band are not "changed" */
    set3(u, 0.0, 0.0, 0.5);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.1), FF_R(1.0), out, NULL), FF_OK);
    FF_CHECK(eq3(out, 0.0, 0.0, 0.5));
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.1), FF_R(1.0), out, &c), FF_OK);
    FF_CHECK(c == 0);

    /* u_min == u_max: only exactly that magnitude passes; u_max = 0 zeroes everything */
    set3(u, 0.5, -0.75, 0.25);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.5), FF_R(0.5), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.5, -0.5, 0.0));
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.0), FF_R(0.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, 0.0, 0.0));
    FF_CHECK(c == 1);
}

static void test_norm(void)
{
    ff_real u[3];
    ff_real out[3];
    int c = -1;

    /* |(3, 4, 12)| = 13 > 6.5: halved exactly in direction */
    set3(u, 3.0, -4.0, 12.0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(1.0), FF_R(6.5), out, &c), FF_OK);
    FF_CHECK_NEAR(out[0], 1.5, 2.0 * EPS * 1.5);
    FF_CHECK_NEAR(out[1], -2.0, 2.0 * EPS * 2.0);
    FF_CHECK_NEAR(out[2], 6.0, 2.0 * EPS * 6.0);
    FF_CHECK(norm3(out) <= 6.5 * (1.0 + 2.0 * EPS));
    FF_CHECK(c == 1);

    /* |u| < u_min: all zero, even though each component exceeds nothing per axis */
    set3(u, 0.3, 0.4, 0.0); /* |u| = 0.5 */
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(0.6), FF_R(2.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, 0.0, 0.0));
    FF_CHECK(c == 1);
    /* the same vector per axis with u_min 0.35 would zero only x: modes differ */
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.35), FF_R(2.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, 0.4, 0.0));

    /* norm within the limits: untouched, and saturation per axis would differ */
    set3(u, 0.8, 0.8, 0.0); /* |u| = 1.131..., each component < 1 */
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(0.1), FF_R(1.2), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.8, 0.8, 0.0));
    FF_CHECK(c == 0);

    /* boundaries: |(0, 3, 4)| = 5 exactly (sqrt of 25 is exact) */
    set3(u, 0.0, 3.0, 4.0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(5.0), FF_R(10.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, 3.0, 4.0));
    FF_CHECK(c == 0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(1.0), FF_R(5.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, 3.0, 4.0));
    FF_CHECK(c == 0);

    /* zero vector with zero dead band: unchanged */
    set3(u, 0.0, 0.0, 0.0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(0.0), FF_R(1.0), out, &c), FF_OK);
    FF_CHECK(eq3(out, 0.0, 0.0, 0.0));
    FF_CHECK(c == 0);

    /* components near the overflow threshold: naive sum of squares would be
     * +Inf and wrongly zero the command; direction (1,1,1)/sqrt(3) expected */
    {
        double big = FF_REAL_IS_FLOAT ? 1.0e38 : 1.0e300;
        double comp = 2.0 / sqrt(3.0);
        set3(u, big, big, big);
        FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(0.0), FF_R(2.0), out, &c), FF_OK);
        FF_CHECK_NEAR(out[0], comp, 4.0 * EPS);
        FF_CHECK_NEAR(out[2], comp, 4.0 * EPS);
        /* tiny components (squares underflow): kept if above the dead band */
        set3(u, 1.0e-30, -1.0e-30, 0.0);
        FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(1.0e-31), FF_R(1.0), out, &c), FF_OK);
        FF_CHECK(eq3(out, 1.0e-30, -1.0e-30, 0.0));
    }
}

static void test_aliasing(void)
{
    ff_real u[3];
    int c = -1;
    set3(u, 0.05, -0.5, 3.0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.1), FF_R(1.0), u, &c), FF_OK);
    FF_CHECK(eq3(u, 0.0, -0.5, 1.0));
    FF_CHECK(c == 1);
    set3(u, 3.0, -4.0, 12.0);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(1.0), FF_R(6.5), u, &c), FF_OK);
    FF_CHECK_NEAR(u[0], 1.5, 2.0 * EPS * 1.5);
    FF_CHECK_NEAR(u[1], -2.0, 2.0 * EPS * 2.0);
    FF_CHECK_NEAR(u[2], 6.0, 2.0 * EPS * 6.0);
    FF_CHECK(c == 1);
    set3(u, 0.5, 0.5, 0.5);
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, FF_R(0.1), FF_R(1.0), u, &c), FF_OK);
    FF_CHECK(eq3(u, 0.5, 0.5, 0.5));
    FF_CHECK(c == 0);
}

/* Each error: its status, u_out zeroed, clamped 0. */
static void expect_error(FfClampMode mode, const ff_real u[3], ff_real lo, ff_real hi,
                         FfStatus want)
{
    ff_real out[3] = {FF_R(9.0), FF_R(9.0), FF_R(9.0)};
    int c = 7;
    FF_CHECK_STATUS(ff_clamp_thrust(mode, u, lo, hi, out, &c), want);
    FF_CHECK(eq3(out, 0.0, 0.0, 0.0));
    FF_CHECK(c == 0);
}

static void test_bad_inputs(void)
{
    ff_real u[3];
    ff_real out[3] = {FF_R(9.0), FF_R(9.0), FF_R(9.0)};
    ff_real zero = FF_R(0.0);
    ff_real nan_v = zero / zero;
    ff_real inf_v = FF_R(1.0) / zero;
    int c = 7;
    int i;

    set3(u, 0.5, 0.5, 0.5);
    expect_error(FF_CLAMP_PER_AXIS, u, FF_R(-0.1), FF_R(1.0), FF_ERR_THRUST_LIMITS);
    expect_error(FF_CLAMP_NORM, u, FF_R(0.0), FF_R(-1.0), FF_ERR_THRUST_LIMITS);
    expect_error(FF_CLAMP_NORM, u, FF_R(-2.0), FF_R(-1.0), FF_ERR_THRUST_LIMITS);
    expect_error(FF_CLAMP_PER_AXIS, u, FF_R(1.5), FF_R(1.0), FF_ERR_THRUST_LIMITS);
    expect_error((FfClampMode)2, u, FF_R(0.1), FF_R(1.0), FF_ERR_BAD_MODE);
    expect_error((FfClampMode)-1, u, FF_R(0.1), FF_R(1.0), FF_ERR_BAD_MODE);
    expect_error(FF_CLAMP_PER_AXIS, u, nan_v, FF_R(1.0), FF_ERR_NOT_FINITE);
    expect_error(FF_CLAMP_PER_AXIS, u, FF_R(0.1), inf_v, FF_ERR_NOT_FINITE);
    expect_error(FF_CLAMP_NORM, u, FF_R(0.1), nan_v, FF_ERR_NOT_FINITE);
    for (i = 0; i < 3; i++) {
        set3(u, 0.5, 0.5, 0.5);
        u[i] = (i == 1) ? -inf_v : nan_v;
        expect_error(FF_CLAMP_PER_AXIS, u, FF_R(0.1), FF_R(1.0), FF_ERR_NOT_FINITE);
        expect_error(FF_CLAMP_NORM, u, FF_R(0.1), FF_R(1.0), FF_ERR_NOT_FINITE);
    }

    /* NULL pointers: u_out zeroed when it exists, clamped 0 */
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, NULL, FF_R(0.1), FF_R(1.0), out, &c),
                    FF_ERR_NULL_POINTER);
    FF_CHECK(eq3(out, 0.0, 0.0, 0.0));
    FF_CHECK(c == 0);
    set3(u, 0.5, 0.5, 0.5);
    c = 7;
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(0.1), FF_R(1.0), NULL, &c),
                    FF_ERR_NULL_POINTER);
    FF_CHECK(c == 0);
    /* aliasing on error: the (shared) buffer is zeroed */
    u[0] = nan_v;
    FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, FF_R(0.1), FF_R(1.0), u, NULL),
                    FF_ERR_NOT_FINITE);
    FF_CHECK(eq3(u, 0.0, 0.0, 0.0));
}

int main(void)
{

    test_per_axis();
    test_norm();
    test_aliasing();
    test_bad_inputs();
    FF_TEST_END();
}

/**
 * @file fuzz_linsolve.c
 * @brief libFuzzer harness: ff_linsolve on arbitrary n, A, b.
 * Invariants: FF_OK -> x finite, cond_estimate finite and >= 1 - 1e-12, and the backward
 * error of GEPP with one refinement step, ||b - A x||_inf <= 64 n eps (||A||_inf ||x||_inf +
 * ||b||_inf) (a growth-factor-free bound would need 2^(n-1): this is the practical one; a
 * failure here names a pathological growth case), plus 4 n (1 + ||A||_inf) DBL_TRUE_MIN for
 * results in the subnormal range: with gradual underflow a product or quotient carries an
 * absolute error up to DBL_TRUE_MIN / 2 besides the relative eps (Higham, Accuracy and Stability
 * of Numerical Algorithms, 2nd ed., sec. 2.1, the model fl(x op y) = (x op y)(1 + d) + e), so an
 * x that underflows is off by up to ~DBL_TRUE_MIN, which A turns into ||A|| DBL_TRUE_MIN of
 * residual (b = 2.2e-308 over A = 1.6e38 gives x = 0 and FF_OK), and this harness's own residual
 * sum of n subnormal products is off by up to n DBL_TRUE_MIN / 2 whatever ||A|| is (the 1 + ;
 * found by the fuzzer: n = 2, ||A|| = 2e-25, ||x|| = 2.3e-296, ||b|| = 4.9e-324, residual one
 * subnormal ulp, tests/fuzz/crashes/fuzz_linsolve-1528dcd38d). FF_ERR_ILL_CONDITIONED -> cond_estimate
 * finite and > FF_COND_MAX, x zeroed. Other errors: x zeroed (untouched with
 * FF_ERR_DIM_RANGE), cond_estimate 0.
 */
#include "fuzz_common.h"

static FfLinsolveWork work;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FzCursor c = {data, size, 0u};
    static ff_real a[FF_MAX_SOLVE_DIM * FF_MAX_SOLVE_DIM];
    static ff_real b[FF_MAX_SOLVE_DIM];
    static ff_real x[FF_MAX_SOLVE_DIM];
    ff_real cond = (ff_real)-1;
    const int n = fz_int(&c, 1, 12);
    const uint8_t scale_sel = fz_byte(&c);
    const double scale = ((scale_sel % 3u) == 0u) ? 1.0 : pow(10.0, (double)((int)(scale_sel % 61u) - 30));
    FfStatus st;
    int i;
    int j;
    const int nn = ((n >= 1) && (n <= FF_MAX_SOLVE_DIM)) ? n : 1;
    for (i = 0; i < (nn * nn); i++) {
        a[i] = (ff_real)(fz_real(&c, -1.0, 1.0) * scale);
    }
    for (i = 0; i < nn; i++) {
        b[i] = (ff_real)fz_real(&c, -1.0, 1.0);
        x[i] = (ff_real)7;
    }
    st = ff_linsolve(n, a, b, x, &cond, &work);
    if (fz_verbose() != 0) {
        (void)fprintf(stderr, "n %d scale %.17g; ff_linsolve status %d cond %.17g\n", n, scale, (int)st,
                      (double)cond);
        fz_print_reals("A (row-major)", a, (size_t)(nn * nn));
        fz_print_reals("b", b, (size_t)nn);
        fz_print_reals("x", x, (size_t)nn);
    }
    fz_check_status("ff_linsolve", st);
    fz_emit_reals("ff_linsolve x", x, (size_t)nn);
    fz_emit_real("ff_linsolve cond_estimate", cond);
    if (st == FF_OK) {
        double na = 0.0;
        double nx = fz_max_abs(x, (size_t)n);
        double nb = fz_max_abs(b, (size_t)n);
        double res = 0.0;
        fz_check_finite("ff_linsolve x", x, (size_t)n);
        fz_check_finite("ff_linsolve cond", &cond, 1u);
        if ((double)cond < (1.0 - 1e-12)) {
            FZ_FAIL("ff_linsolve cond_estimate %.17g < 1", (double)cond);
        }
        for (i = 0; i < n; i++) {
            double row = 0.0;
            double r = (double)b[i];
            for (j = 0; j < n; j++) {
                row += fabs((double)a[(i * n) + j]);
                r -= (double)a[(i * n) + j] * (double)x[j];
            }
            na = fmax(na, row);
            res = fmax(res, fabs(r));
        }
        if (res > ((64.0 * (double)n * DBL_EPSILON * ((na * nx) + nb)) +
                   (4.0 * (double)n * (1.0 + na) * 4.9406564584124654e-324))) {
            FZ_FAIL("ff_linsolve n %d residual %.3g > bound (||A|| %.3g ||x|| %.3g ||b|| %.3g cond %.3g)",
                    n, res, na, nx, nb, (double)cond);
        }
    } else if (st == FF_ERR_ILL_CONDITIONED) {
        fz_check_finite("ff_linsolve cond (ill-conditioned)", &cond, 1u);
        if (!((double)cond > FF_COND_MAX)) {
            FZ_FAIL("FF_ERR_ILL_CONDITIONED with cond_estimate %.17g", (double)cond);
        }
        fz_check_zero("ff_linsolve x", st, x, (size_t)n);
    } else if (st == FF_ERR_DIM_RANGE) {
        if (cond != (ff_real)0) {
            FZ_FAIL("FF_ERR_DIM_RANGE: cond_estimate %.17g not 0", (double)cond);
        }
    } else {
        fz_check_zero("ff_linsolve x", st, x, (size_t)n);
        fz_check_zero("ff_linsolve cond", st, &cond, 1u);
    }
    return 0;
}

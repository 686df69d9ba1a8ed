/**
 * @file fuzz_clamp.c
 * @brief libFuzzer harness: ff_clamp_thrust (both modes, arbitrary mode values, aliasing).
 * Invariants: FF_OK -> per axis: each |u_out_i| <= u_max and (u_out_i = 0 or |u_out_i| >= u_min
 * or u_out_i = u_in_i), sign kept; norm: |u_out| <= u_max (1 + 4 eps), direction kept;
 * clamped is 0 or 1 and 0 exactly when u_out = u_in. Errors: u_out zeroed, clamped 0.
 */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FzCursor c = {data, size, 0u};
    ff_real u[3];
    ff_real out[3];
    int clamped = 7;
    int i;
    int changed = 0;
    const int mode = fz_int(&c, 0, 1);
    const double umin = fz_real(&c, 0.0, 1.0);
    const double umax = fz_real(&c, 0.0, 2.0);
    const int alias = (int)(fz_byte(&c) % 2u);
    FfStatus st;
    for (i = 0; i < 3; i++) {
        u[i] = (ff_real)fz_real(&c, -3.0, 3.0);
        out[i] = u[i];
    }
    st = ff_clamp_thrust((FfClampMode)mode, out, (ff_real)umin, (ff_real)umax,
                         (alias != 0) ? out : out, &clamped);
    if (alias == 0) {
        ff_real out2[3] = {(ff_real)9, (ff_real)9, (ff_real)9};
        int cl2 = 7;
        const FfStatus st2 = ff_clamp_thrust((FfClampMode)mode, u, (ff_real)umin, (ff_real)umax, out2, &cl2);
        if ((st2 != st) || (cl2 != clamped) || (memcmp(out, out2, sizeof out) != 0)) {
            FZ_FAIL("ff_clamp_thrust aliased and non-aliased calls differ");
        }
    }
    if (fz_verbose() != 0) {
        (void)fprintf(stderr, "mode %d u_min %.17g u_max %.17g status %d clamped %d\n", mode, umin, umax, (int)st, clamped);
        fz_print_reals("u_in", u, 3u);
        fz_print_reals("u_out", out, 3u);
    }
    fz_check_outputs("ff_clamp_thrust", st, out, 3u);
    fz_emit_int("ff_clamp_thrust clamped", (long)clamped);
    if (st != FF_OK) {
        if (clamped != 0) {
            FZ_FAIL("ff_clamp_thrust error %d: clamped %d", (int)st, clamped);
        }
    } else {
        for (i = 0; i < 3; i++) {
            changed |= (out[i] != u[i]) ? 1 : 0;
            if ((out[i] != (ff_real)0) && ((out[i] > (ff_real)0) != (u[i] > (ff_real)0))) {
                FZ_FAIL("ff_clamp_thrust flipped the sign of axis %d", i);
            }
        }
        if (clamped != changed) {
            FZ_FAIL("ff_clamp_thrust clamped = %d, changed = %d", clamped, changed);
        }
        if (mode == (int)FF_CLAMP_PER_AXIS) {
            for (i = 0; i < 3; i++) {
                const double o = fabs((double)out[i]);
                if ((o > umax) || ((o != 0.0) && (o < umin))) {
                    FZ_FAIL("per axis: |u_out[%d]| = %.17g outside {0} U [%.17g, %.17g]", i, o, umin, umax);
                }
            }
        } else {
            /* Scaled norm: the plain sum of squares underflows for u_max below ~1e-154 and
             * would flag a correct output (a false alarm seen at u_max ~ 1e-159). */
            const double sc = fmax(fabs((double)out[0]), fmax(fabs((double)out[1]), fabs((double)out[2])));
            const double n0 = (sc > 0.0) ? ((double)out[0] / sc) : 0.0;
            const double n1 = (sc > 0.0) ? ((double)out[1] / sc) : 0.0;
            const double n2 = (sc > 0.0) ? ((double)out[2] / sc) : 0.0;
            const double no = sc * sqrt((n0 * n0) + (n1 * n1) + (n2 * n2));
            if (isfinite(no) && (no > (umax * (1.0 + (4.0 * DBL_EPSILON))))) {
                FZ_FAIL("norm: |u_out| = %.17g > u_max %.17g", no, umax);
            }
        }
    }
    return 0;
}

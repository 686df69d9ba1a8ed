/**
 * @file fuzz_resample.c
 * @brief libFuzzer harness: ff_pmp_resample_reference (warm-start resampling of an avoidance
 *        reference), with fuzzed grids, angles, spacecraft counts and reference contents.
 * Invariants: status in range; on error the reference is untouched (byte for byte); on FF_OK
 * every output value lies within the range of its column (spacecraft, axis) of the input,
 * exactly (the interpolation is clamped to its two nodes), the last node equals the old last
 * node exactly, and the outputs are finite (found by this harness: b - a overflowed for
 * references near +-DBL_MAX and gave -inf / NaN with FF_OK; fixed by the clamped convex form).
 */
#include <float.h>
#include <string.h>

#include "fuzz_common.h"

#define FZ_RS_MAX_STEPS 64

static FfPmpAvoidWork work;
static ff_real before[FF_PMP_REF_MAX_LEN]; /* whole work: raw draws may reach FF_MAX_STEPS */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FzCursor c = {data, size, 0u};
    const int n_sc = fz_int(&c, 1, FF_MAX_SPACECRAFT);
    const int steps_old = fz_int(&c, FF_PMP_MIN_STEPS, FZ_RS_MAX_STEPS);
    const int steps_new = fz_int(&c, FF_PMP_MIN_STEPS, FZ_RS_MAX_STEPS);
    const double th_old = fz_real(&c, -10.0, 10.0);
    const double th_new = th_old + fz_real(&c, 0.0, 5.0);
    const double th2 = th_new + fz_real(&c, 0.0, 5.0);
    int len;
    int i;
    int k;
    FfStatus st;
    /* fuzzed values over the harness's grid sizes; beyond, what earlier inputs left (raw draws
       of fz_int may give steps up to FF_MAX_STEPS: the whole work is compared) */
    const int ns = ((n_sc >= 1) && (n_sc <= FF_MAX_SPACECRAFT)) ? n_sc : 1;
    const int so = ((steps_old >= FF_PMP_MIN_STEPS) && (steps_old <= FZ_RS_MAX_STEPS)) ? steps_old : FZ_RS_MAX_STEPS;
    len = (so + 1) * ns * 3;
    for (i = 0; i < len; i++) {
        work.ref_pos_lvlhd_m[i] = (ff_real)fz_real(&c, -1e5, 1e5);
    }
    (void)memcpy(before, work.ref_pos_lvlhd_m, sizeof before);
    st = ff_pmp_resample_reference(&work, n_sc, (ff_real)th_old, steps_old, (ff_real)th_new, steps_new,
                                   (ff_real)th2);
    if (fz_verbose() != 0) {
        (void)fprintf(stderr, "N %d steps %d -> %d theta %.17g -> %.17g, theta2 %.17g: status %d\n", n_sc,
                      steps_old, steps_new, th_old, th_new, th2, (int)st);
    }
    fz_check_status("ff_pmp_resample_reference", st);
    if (st != FF_OK) {
        if (memcmp(before, work.ref_pos_lvlhd_m, sizeof before) != 0) {
            FZ_FAIL("ff_pmp_resample_reference error %d changed the reference", (int)st);
        }
        return 0;
    }
    fz_emit_reals("ff_pmp_resample_reference ref_pos_lvlhd_m", work.ref_pos_lvlhd_m,
                  (size_t)((steps_new + 1) * n_sc * 3));
    for (i = 0; i < n_sc * 3; i++) {
        double lo = DBL_MAX;
        double hi = -DBL_MAX;
        for (k = 0; k <= steps_old; k++) {
            const double v = (double)before[(k * n_sc * 3) + i];
            lo = (v < lo) ? v : lo;
            hi = (v > hi) ? v : hi;
        }
        for (k = 0; k <= steps_new; k++) {
            const double v = (double)work.ref_pos_lvlhd_m[(k * n_sc * 3) + i];
            if (!isfinite(v) || (v < lo) || (v > hi)) { /* exact: the C code clamps to the two nodes' range */
                FZ_FAIL("ff_pmp_resample_reference: node %d column %d = %.17g outside [%.17g, %.17g]", k, i,
                        v, lo, hi);
            }
        }
        if (work.ref_pos_lvlhd_m[(steps_new * n_sc * 3) + i] != before[(steps_old * n_sc * 3) + i]) {
            FZ_FAIL("ff_pmp_resample_reference: last node column %d not copied", i);
        }
    }
    return 0;
}

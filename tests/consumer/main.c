/*
 * Consumer smoke test of an installed ffcore: only the public umbrella header,
 * only the installed library. Exits 0 when every check passes.
 *
 * System: A = [4 1 0; 1 3 1; 0 1 2], x_true = (1, -2, 3), b = A x_true =
 * (2, -2, 4) (integers, exact). By cofactors det A = 18 and
 * A^-1 = [5 -2 1; -2 8 -4; 1 -4 11] / 18, so ||A^-1||_1 = 16/18 and with
 * ||A||_1 = 5, kappa_1 = 40/9 (the estimator finds it exactly on this matrix).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ffcore/ffcore.h"

int main(void)
{
    static const ff_real a[9] = {4, 1, 0, 1, 3, 1, 0, 1, 2};
    static const ff_real b[3] = {2, -2, 4};
    static const double x_true[3] = {1.0, -2.0, 3.0};
    FfLinsolveWork work;
    ff_real x[3] = {0, 0, 0};
    ff_real cond = 0;
    const char *msg = NULL;
    int failures = 0;
    int i;
    FfStatus st;

    st = ff_status_message(FF_ERR_SINGULAR, &msg);
    if (st != FF_OK || msg == NULL || strlen(msg) == 0U) {
        (void)printf("FAIL ff_status_message: status %d\n", (int)st);
        failures++;
    } else {
        (void)printf("ff_status_message(FF_ERR_SINGULAR) = \"%s\"\n", msg);
    }

    st = ff_linsolve(3, a, b, x, &cond, &work);
    if (st != FF_OK) {
        (void)printf("FAIL ff_linsolve: status %d\n", (int)st);
        failures++;
    }
    for (i = 0; i < 3; i++) {
        /* well conditioned (kappa_1 = 40/9): a few eps of the working precision */
        double tol = (sizeof(ff_real) == sizeof(float)) ? 1e-5 : 1e-13;
        if (fabs((double)x[i] - x_true[i]) > tol) {
            (void)printf("FAIL x[%d] = %.17g, want %.17g\n", i, (double)x[i], x_true[i]);
            failures++;
        }
    }
    if (fabs((double)cond - 40.0 / 9.0) > 1e-4) {
        (void)printf("FAIL cond estimate %.17g, want 40/9\n", (double)cond);
        failures++;
    }
    (void)printf("ffcore %d.%d.%d consumer: %s\n", FFCORE_VERSION_MAJOR, FFCORE_VERSION_MINOR,
                 FFCORE_VERSION_PATCH, failures == 0 ? "ok" : "FAILED");
    return failures == 0 ? 0 : 1;
}

/**
 * @file quad_convergence.c
 * @brief Convergence of the S~ quadrature (Gauss-Legendre in E): |dJ|/J of
 *        ff_eo_plan() versus node count, against a 2048-node reference, for
 *        the cases of docs/quadrature.md.
 *
 * Usage: quad_convergence          print the table (markdown)
 *        quad_convergence --check  also exit 1 if the default node count
 *                                  misses |dJ|/J <= max(1e-12, kappa eps) on any case
 *
 * kappa is the condition estimate of the equilibrated S' solve (local basis, ff_eo.h) and eps the
 * unit round-off: kappa eps is the first-order bound of the relative error of
 * J caused by relative errors eps in the entries of S', i.e. the round-off
 * floor under which no node count can go. With the paper basis that floor
 * exceeded 1e-12 on short arcs at e >= 0.9; with the local basis kappa <= 1e4
 * on every case (docs/quadrature.md, "Conditioning").
 * Node counts are per revolution of eccentric anomaly (ff_th.h).
 *
 * Benchmark/test code: uses stdio. Figures depend only on the arithmetic.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ffcore/ffcore.h"

/** Reference node count (FF_MAX_NODES must allow it). */
#define QC_REF_NODES (2048)
/** Acceptance threshold on |dJ|/J at the default node count. */
#define QC_TOL (1.0e-12)
/** Unit round-off of double. */
#define QC_EPS (2.220446049250313e-16)

typedef struct {
    const char *name;
    double ecc;
    double theta0;
    double thetaf;
} QcCase;

static const double qc_pi = 3.14159265358979323846;

/** Node counts of the table (multiples of 8; those not multiples of FF_GL_ORDER are skipped). */
static const int qc_nodes[] = {8, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512};

static int qc_plan(const QcCase *c, int nodes, double *cost, double *cond)
{
    FfOrbit orbit;
    FfEoPlan plan;
    FfEoWork work;
    /* paper's states (Cho et al. 2008 eq. 34): 250/500 m -> 500/1000 m formation resize */
    const double xi0[6] = {250.0, 0.0, 500.0, 0.0, -0.539385, 0.0};
    const double xif[6] = {500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0};
    FfStatus st = ff_orbit_init(&orbit, 7.78e6, c->ecc, FF_MU_EARTH_M3S2);
    if (st == FF_OK) {
        st = ff_eo_plan(&orbit, c->theta0, c->thetaf, xi0, xif, nodes, &plan, &work);
    } else {
        /* reported below */
    }
    *cost = (double)plan.cost_j;
    *cond = (double)plan.cond_estimate;
    return (int)st;
}

int main(int argc, char **argv)
{
    const double pi = qc_pi;
    const QcCase cases[] = {
        {"paper e=0.1, 0..2pi", 0.1, 0.0, 2.0 * pi},
        {"e=0.9, 0..2pi", 0.9, 0.0, 2.0 * pi},
        {"e=0.9, 0.2 rad at perigee", 0.9, -0.1, 0.1},
        {"e=0.9, 0.2 rad at apogee", 0.9, pi - 0.1, pi + 0.1},
        {"e=0.1, 0.05 rad at perigee", 0.1, -0.025, 0.025},
        {"e=0.9, 0.05 rad at perigee", 0.9, -0.025, 0.025},
        {"e=0.9, 0.05 rad at apogee", 0.9, pi - 0.025, pi + 0.025},
        {"e=0.1, 3 rev", 0.1, 0.0, 6.0 * pi},
        {"e=0.9, 3 rev", 0.9, 0.0, 6.0 * pi},
        {"e=0.1, 10 rev", 0.1, 0.0, 20.0 * pi},
        {"e=0.9, 10 rev", 0.9, 0.0, 20.0 * pi},
        {"e=0.5, 0.7..1.7", 0.5, 0.7, 1.7},
        {"e=0.5, 2.5..5.5", 0.5, 2.5, 5.5},
        {"e=0.5, -2.0..3.0", 0.5, -2.0, 3.0},
        {"e=0.5, 10.3..16.0", 0.5, 10.3, 16.0},
        {"e=0.95, 0..2pi", 0.95, 0.0, 2.0 * pi},
    };
    const int ncases = (int)(sizeof(cases) / sizeof(cases[0]));
    const int ncounts = (int)(sizeof(qc_nodes) / sizeof(qc_nodes[0]));
    int check = 0;
    int failures = 0;
    int ic;
    int in;

    if ((argc > 1) && (strcmp(argv[1], "--check") == 0)) {
        check = 1;
    } else {
        /* print only */
    }
    (void)printf("FF_GL_ORDER=%d FF_DEFAULT_NODES=%d reference=%d nodes\n\n", FF_GL_ORDER,
                 FF_DEFAULT_NODES, QC_REF_NODES);
    (void)printf("| case | kappa | kappa eps | default |");
    for (in = 0; in < ncounts; ++in) {
        if ((qc_nodes[in] % FF_GL_ORDER) == 0) {
            (void)printf(" %d |", qc_nodes[in]);
        } else {
            /* not a valid count for this order */
        }
    }
    (void)printf("\n|---|---|---|---|");
    for (in = 0; in < ncounts; ++in) {
        if ((qc_nodes[in] % FF_GL_ORDER) == 0) {
            (void)printf("---|");
        } else {
            /* skipped */
        }
    }
    (void)printf("\n");
    for (ic = 0; ic < ncases; ++ic) {
        double j_ref = 0.0;
        double cond = 0.0;
        double j = 0.0;
        double rel;
        int st = qc_plan(&cases[ic], QC_REF_NODES, &j_ref, &cond);
        if (st != 0) {
            (void)printf("| %s | reference plan failed, status %d |\n", cases[ic].name, st);
            failures++;
            continue;
        } else {
            /* reference available */
        }
        st = qc_plan(&cases[ic], FF_DEFAULT_NODES, &j, &cond);
        rel = fabs(j - j_ref) / j_ref;
        (void)printf("| %s | %.1e | %.1e | %.1e |", cases[ic].name, cond, cond * QC_EPS, rel);
        if ((st != 0) || !(rel <= fmax(QC_TOL, cond * QC_EPS))) {
            failures++;
        } else {
            /* default meets the tolerance */
        }
        for (in = 0; in < ncounts; ++in) {
            if ((qc_nodes[in] % FF_GL_ORDER) == 0) {
                st = qc_plan(&cases[ic], qc_nodes[in], &j, &cond);
                if (st == 0) {
                    (void)printf(" %.1e |", fabs(j - j_ref) / j_ref);
                } else {
                    (void)printf(" st%d |", st);
                }
            } else {
                /* skipped */
            }
        }
        (void)printf("\n");
    }
    (void)printf("\ncases missing |dJ|/J <= max(%.0e, kappa eps) at the default: %d\n", QC_TOL,
                 failures);
    return ((check != 0) && (failures != 0)) ? 1 : 0;
}

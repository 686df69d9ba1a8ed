/**
 * @file ff_quad.h
 * @brief Private: the composite Gauss-Legendre rule in the eccentric anomaly E that every
 *        integral of the library uses (S~ of ff_th.c; S', the costate integral of the planned
 *        state and the delta-v of ff_eo.c), written once: the node tables, the panel count,
 *        a node iterator over the panels and the compensated sum over panels.
 *
 * The rule (docs/quadrature.md): the span [E_lo, E_hi] is cut into ff_quad_panels() equal
 * panels of FF_GL_ORDER Gauss-Legendre nodes each. At every node the iterator gives the
 * orbit geometry there (sin and cos of theta, rho = 1 + e cos theta, q = 1 - e cos E), Omega
 * measured from a reference anomaly E_ref (eq. 17, Omega = (E - E_ref - e (sin E - sin E_ref))
 * / eta^3) and two weights: w_gl for an integral in dE, and w_rho6 = w_gl q^5 for an integral
 * of f / rho^6 in dtheta (dtheta / rho^6 = eta q^5 / (1 - e^2)^6 dE; the constant goes into
 * the final scale). The caller weights its integrand values and adds them; each finished
 * panel's sums are added into the running totals with Kahan's compensation, so long
 * multi-revolution integrals (thousands of panels) keep their accuracy.
 *
 * Use (n <= FF_QUAD_MAX_VALUES integrals at once, buf of FF_QUAD_SUM_LEN(n) reals):
 *
 *     ff_quad_begin(&qd, ecc, eta, e_lo, e_hi, e_ref, nodes);
 *     ff_quad_sum_init(&sum, n, buf);
 *     for (k = 0; (k < FF_QUAD_MAX_POINTS) && (k < qd.points); ++k) {
 *         ff_quad_next(&qd, k, &sum, &nd);
 *         ff_quad_add(&sum, j, nd.w_rho6 * f_j(nd));   (each j; nd.w_gl * f_j for dE)
 *     }
 *     ff_quad_end_rho6(&qd, &sum, out);     (or ff_quad_end_de(), ff_quad_end_gramian())
 *
 * The node step is a function of ff_quad.c, not inline: the sine and cosine calls then spill
 * only its few live values, and the integrals' callers (ff_eo_plan()'s chains) keep the stack
 * they had with one loop per integral. Arguments are checked by the public callers.
 */
#ifndef FFCORE_FF_QUAD_H
#define FFCORE_FF_QUAD_H

#include "ffcore/ff_th.h"
#include "ff_math.h"

/** Largest number of nodes of one integral (every panel of the longest span). */
#define FF_QUAD_MAX_POINTS ((FF_MAX_QUAD_PANELS) * (FF_GL_ORDER))

/** Largest number of integrals summed at once (the 13 distinct entries of S~ or S', eq. 33). */
#define FF_QUAD_MAX_VALUES (13)

/** Reals of caller storage for the sums of n integrals (ff_quad_sum_init()). */
#define FF_QUAD_SUM_LEN(n) (3 * (n))

/** One integral's rule: panels of equal width h in E from e_lo, Omega measured from E_ref. */
typedef struct {
    ff_real ecc;      /**< eccentricity */
    ff_real eta;      /**< sqrt(1 - e^2) */
    ff_real one_m_e2; /**< 1 - e^2, as (1 - e)(1 + e) */
    ff_real inv_eta3; /**< 1 / eta^3 */
    ff_real e_lo;     /**< start of the span [rad] */
    ff_real d_ref;    /**< E_lo - E_ref [rad] */
    ff_real sin_ref;  /**< sin(E_ref) */
    ff_real h;        /**< panel width in E [rad] */
    ff_real half_h;   /**< h / 2 [rad] */
    int points;       /**< panels * FF_GL_ORDER nodes */
} FfQuad;

/** The orbit at one node and its weights. */
typedef struct {
    ff_real sin_th; /**< sin(theta) */
    ff_real cos_th; /**< cos(theta) */
    ff_real rho;    /**< 1 + e cos(theta), as (1 - e^2) / q */
    ff_real q;      /**< 1 - e cos(E) */
    ff_real omega;  /**< Omega(theta; theta_ref) of eq. 17 */
    ff_real w_gl;   /**< Gauss-Legendre weight on [-1, 1] (integrals in dE) */
    ff_real w_rho6; /**< w_gl q^5 (integrals of f / rho^6 in dtheta) */
} FfQuadNode;

/**
 * Running sums of n integrals in caller storage of FF_QUAD_SUM_LEN(n) reals (sized where the
 * integral is, so a 6-vector integral does not carry the 13-entry Gramian's sums): totals
 * over the finished panels, their Kahan compensations, the current panel's sum.
 */
typedef struct {
    int n;          /**< number of integrals (<= FF_QUAD_MAX_VALUES) */
    ff_real *total; /**< n sums over the finished panels */
    ff_real *comp;  /**< n Kahan compensations of total */
    ff_real *part;  /**< n sums over the nodes of the current panel */
} FfQuadSum;

/**
 * @brief Gauss-Legendre node i in [0, FF_GL_ORDER) on [-1, 1] (ascending) and its weight
 *        (external for tests/c/test_th.c, which re-derives the rule).
 */
void ff_quad_gl_node(int i, ff_real *x, ff_real *w);

/**
 * @brief The rule of one integral from e_lo_rad to e_hi_rad (unwrapped eccentric anomalies,
 *        e_hi_rad >= e_lo_rad; equal ends put every node at e_lo_rad with a zero scale),
 *        Omega measured from e_ref_rad; nodes is a checked count per revolution of E:
 *        nodes / FF_GL_ORDER panels per revolution (2 pi) of E, never fewer than that for
 *        spans under one revolution, and a span within 1e-6 panel of a whole number of
 *        panels is not rounded up (exactly one revolution costs nodes, not nodes + FF_GL_ORDER).
 */
void ff_quad_begin(FfQuad *qd, ff_real ecc, ff_real eta, ff_real e_lo_rad, ff_real e_hi_rad,
                   ff_real e_ref_rad, int nodes);

/** @brief Zeroed sums of n (<= FF_QUAD_MAX_VALUES) integrals in buf[FF_QUAD_SUM_LEN(n)]. */
void ff_quad_sum_init(FfQuadSum *sum, int n, ff_real *buf);

/**
 * @brief Node k in [0, qd->points) of the rule (panel k / FF_GL_ORDER, node k % FF_GL_ORDER);
 *        at the first node of every panel after the first, the finished panel's sums are
 *        added into the totals of sum (compensated).
 */
void ff_quad_next(const FfQuad *qd, int k, FfQuadSum *sum, FfQuadNode *nd);

/** @brief Add one node's weighted value of integral j in [0, sum->n) to the current panel's sum. */
static inline void ff_quad_add(FfQuadSum *sum, int j, ff_real value)
{
    sum->part[j] += value;
}

/**
 * @brief out[j] = integral of f_j / rho^6 dtheta, j in [0, sum->n), from values weighted by
 *        w_rho6. Call once, after the last node (it adds the last panel into the totals).
 */
void ff_quad_end_rho6(const FfQuad *qd, FfQuadSum *sum, ff_real *out);

/** @brief out[j] = integral of f_j dE from values weighted by w_gl; once, after the last node. */
void ff_quad_end_de(const FfQuad *qd, FfQuadSum *sum, ff_real *out);

/**
 * @brief The 6x6 symmetric Gramian s (row-major) from its 13 distinct entries integrated as
 *        f / rho^6 dtheta, in the order of the zero pattern of eq. (33): 11 12 14 15 22 24 25
 *        33 36 44 45 55 66 (sum->n = FF_QUAD_MAX_VALUES); the other entries are exact zeros.
 *        Once, after the last node.
 */
void ff_quad_end_gramian(const FfQuad *qd, FfQuadSum *sum, ff_real s[FF_MAT6_LEN]);

#endif /* FFCORE_FF_QUAD_H */

/**
 * @file ff_quad.h
 * @brief Private: the composite Gauss-Legendre rule in the eccentric anomaly E that every
 *        integral of the library uses (S~ of ff_th.c; S', the costate integral of the planned
 *        state and the delta-v of ff_eo*.c), written once: the node tables, the panel count,
 *        the node of a panel and the compensated sum over panels.
 *
 * The rule (docs/quadrature.md): the span [E_lo, E_hi] is cut into qd.panels equal panels of
 * FF_GL_ORDER Gauss-Legendre nodes each. At every node ff_quad_node() gives the orbit
 * geometry there (sin and cos of theta, rho = 1 + e cos theta, q = 1 - e cos E), Omega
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
 *     for (p = 0; (p < FF_MAX_QUAD_PANELS) && (p < qd.panels); ++p) {
 *         for (i = 0; i < FF_GL_ORDER; ++i) {
 *             ff_quad_node(&qd, p, i, &nd);
 *             ff_quad_add(&sum, j, nd.w_rho6 * f_j(nd));   (each j; nd.w_gl * f_j for dE)
 *         }
 *         ff_quad_fold(&sum);
 *     }
 *     ff_quad_end_rho6(&qd, &sum, out);     (or ff_quad_end_de(), ff_quad_end_gramian())
 *
 * Everything but the tables (ff_quad.c) is static inline and the loops are the caller's: the
 * integrand and the node geometry are one loop body, and nothing of the rule or the sums is
 * passed to a function, so the compiler keeps them in registers or one stack slot each. A
 * node step called per node cost 3-6 % of bench_eo, and an out-of-line begin or end made the
 * caller keep a memory copy of the rule and the sums beside its register copies (frames up to
 * 65 % above those of the loops written into each integral); docs/quadrature.md has the
 * figures. Arguments are checked by the public callers.
 */
#ifndef FFCORE_FF_QUAD_H
#define FFCORE_FF_QUAD_H

#include "ffcore/ff_th.h"
#include "ff_math.h"

/** Largest number of integrals summed at once (the 13 distinct entries of S~ or S', eq. 33). */
#define FF_QUAD_MAX_VALUES (13)

/** Reals of caller storage for the sums of n integrals (ff_quad_sum_init()). */
#define FF_QUAD_SUM_LEN(n) (3 * (n))

#if (FF_GL_ORDER != 8) && (FF_GL_ORDER != 16)
#error "FF_GL_ORDER must be 8 or 16 (tables in ff_quad.c)"
#endif

/** The Gauss-Legendre nodes on [-1, 1], ascending. */
extern const ff_real ff_quad_gl_x[FF_GL_ORDER];

/** Their weights. */
extern const ff_real ff_quad_gl_w[FF_GL_ORDER];

/** Row-major index of each distinct entry of a Gramian with the zero pattern of eq. (33). */
extern const int ff_quad_gramian_index[FF_QUAD_MAX_VALUES];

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
    int panels;       /**< number of panels, in [1, FF_MAX_QUAD_PANELS] */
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
 *        (for tests/c/test_th.c, which re-derives the rule and checks it).
 */
static inline void ff_quad_gl_node(int i, ff_real *x, ff_real *w)
{
    *x = ff_quad_gl_x[i];
    *w = ff_quad_gl_w[i];
}

/** Panel count of the rule for a span of eccentric anomaly (ff_quad_begin()). */
static inline int ff_quad_panels(int nodes, ff_real span_e_rad)
{
    const int per_rev = nodes / FF_GL_ORDER;
    ff_real x = ((ff_real)per_rev * span_e_rad) / FF_TWO_PI;
    int panels = per_rev;
    if (x > (ff_real)per_rev) {
        /* ceil(x - 1e-6) */
        panels = (int)(-FF_FLOOR(-(x - FF_R(1.0e-6))));
    } else {
        /* short arc: the per-revolution count is the minimum */
    }
    if (panels > FF_MAX_QUAD_PANELS) {
        panels = FF_MAX_QUAD_PANELS;
    } else if (panels < 1) {
        panels = 1;
    } else {
        /* in range */
    }
    return panels;
}

/**
 * @brief The rule of one integral from e_lo_rad to e_hi_rad (unwrapped eccentric anomalies,
 *        e_hi_rad >= e_lo_rad; equal ends put every node at e_lo_rad with a zero scale),
 *        Omega measured from e_ref_rad; nodes is a checked count per revolution of E:
 *        nodes / FF_GL_ORDER panels per revolution (2 pi) of E, never fewer than that for
 *        spans under one revolution, and a span within 1e-6 panel of a whole number of
 *        panels is not rounded up (exactly one revolution costs nodes, not nodes + FF_GL_ORDER).
 */
static inline void ff_quad_begin(FfQuad *qd, ff_real ecc, ff_real eta, ff_real e_lo_rad,
                                 ff_real e_hi_rad, ff_real e_ref_rad, int nodes)
{
    const int panels = ff_quad_panels(nodes, e_hi_rad - e_lo_rad);
    qd->ecc = ecc;
    qd->eta = eta;
    qd->one_m_e2 = (FF_R(1.0) - ecc) * (FF_R(1.0) + ecc);
    qd->inv_eta3 = FF_R(1.0) / (eta * eta * eta);
    qd->e_lo = e_lo_rad;
    qd->d_ref = e_lo_rad - e_ref_rad;
    qd->sin_ref = FF_SIN(e_ref_rad);
    qd->h = (e_hi_rad - e_lo_rad) / (ff_real)panels;
    qd->half_h = FF_R(0.5) * qd->h;
    qd->panels = panels;
}

/** @brief Zeroed sums of n (<= FF_QUAD_MAX_VALUES) integrals in buf[FF_QUAD_SUM_LEN(n)]. */
static inline void ff_quad_sum_init(FfQuadSum *sum, int n, ff_real *buf)
{
    int j;
    sum->n = n;
    sum->total = &buf[0];
    sum->comp = &buf[n];
    sum->part = &buf[2 * n];
    for (j = 0; (j < FF_QUAD_SUM_LEN(FF_QUAD_MAX_VALUES)) && (j < FF_QUAD_SUM_LEN(n)); ++j) {
        buf[j] = FF_R(0.0);
    }
}

/** @brief Node i in [0, FF_GL_ORDER) of panel p in [0, qd->panels) of the rule. */
static inline void ff_quad_node(const FfQuad *qd, int p, int i, FfQuadNode *nd)
{
    const ff_real ecc = qd->ecc;
    const ff_real wg = ff_quad_gl_w[i];
    /* E - E_lo at the node */
    const ff_real d_e = (qd->h * ((ff_real)p + FF_R(0.5))) + (qd->half_h * ff_quad_gl_x[i]);
    const ff_real se = FF_SIN(qd->e_lo + d_e);
    const ff_real ce = FF_COS(qd->e_lo + d_e);
    const ff_real q = FF_R(1.0) - (ecc * ce);
    nd->q = q;
    nd->rho = qd->one_m_e2 / q;
    nd->cos_th = (ce - ecc) / q;
    nd->sin_th = (qd->eta * se) / q;
    /* Omega = (E - E_ref - e (sin E - sin E_ref)) / eta^3 with E - E_ref = d_ref + d_e */
    nd->omega = ((qd->d_ref + d_e) - (ecc * (se - qd->sin_ref))) * qd->inv_eta3;
    nd->w_gl = wg;
    /* dtheta / rho^6 = eta q^5 / (1-e^2)^6 dE; the constant part is in the final scale */
    nd->w_rho6 = wg * (q * q) * (q * q) * q;
}

/** @brief Add one node's weighted value of integral j in [0, sum->n) to the current panel's sum. */
static inline void ff_quad_add(FfQuadSum *sum, int j, ff_real value)
{
    sum->part[j] += value;
}

/**
 * @brief After the last node of each panel: the panel's sums added into the totals (Kahan's
 *        compensated sum) and restarted.
 */
static inline void ff_quad_fold(FfQuadSum *sum)
{
    ff_real y;
    ff_real t;
    int j;
    for (j = 0; (j < FF_QUAD_MAX_VALUES) && (j < sum->n); ++j) {
        y = sum->part[j] - sum->comp[j];
        t = sum->total[j] + y;
        sum->comp[j] = (t - sum->total[j]) - y;
        sum->total[j] = t;
        sum->part[j] = FF_R(0.0);
    }
}

/** Scale of sums of values weighted by w_rho6: (h/2) eta / (1-e^2)^6. */
static inline ff_real ff_quad_scale_rho6(const FfQuad *qd)
{
    const ff_real m = qd->one_m_e2;
    return (qd->half_h * qd->eta) / ((m * m * m) * (m * m * m));
}

/**
 * @brief out[j] = integral of f_j / rho^6 dtheta, j in [0, sum->n), from values weighted by
 *        w_rho6; after the last panel's ff_quad_fold().
 */
static inline void ff_quad_end_rho6(const FfQuad *qd, const FfQuadSum *sum, ff_real *out)
{
    const ff_real scale = ff_quad_scale_rho6(qd);
    int j;
    for (j = 0; (j < FF_QUAD_MAX_VALUES) && (j < sum->n); ++j) {
        out[j] = scale * sum->total[j];
    }
}

/** @brief out[j] = integral of f_j dE from values weighted by w_gl; after the last fold. */
static inline void ff_quad_end_de(const FfQuad *qd, const FfQuadSum *sum, ff_real *out)
{
    int j;
    for (j = 0; (j < FF_QUAD_MAX_VALUES) && (j < sum->n); ++j) {
        out[j] = qd->half_h * sum->total[j];
    }
}

/**
 * @brief The 6x6 symmetric Gramian s (row-major) from its 13 distinct entries integrated as
 *        f / rho^6 dtheta, in the order of the zero pattern of eq. (33): 11 12 14 15 22 24 25
 *        33 36 44 45 55 66 (sum->n = FF_QUAD_MAX_VALUES); the other entries are exact zeros.
 *        After the last fold.
 */
static inline void ff_quad_end_gramian(const FfQuad *qd, const FfQuadSum *sum,
                                       ff_real s[FF_MAT6_LEN])
{
    const ff_real scale = ff_quad_scale_rho6(qd);
    int idx;
    int j;
    for (j = 0; j < FF_MAT6_LEN; ++j) {
        s[j] = FF_R(0.0);
    }
    for (j = 0; (j < FF_QUAD_MAX_VALUES) && (j < sum->n); ++j) {
        idx = ff_quad_gramian_index[j];
        s[idx] = scale * sum->total[j];
        /* symmetric fill: (r, c) -> (c, r) */
        s[((idx % FF_STATE_DIM) * FF_STATE_DIM) + (idx / FF_STATE_DIM)] = s[idx];
    }
}

#endif /* FFCORE_FF_QUAD_H */

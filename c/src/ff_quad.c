/**
 * @file ff_quad.c
 * @brief The composite Gauss-Legendre rule in the eccentric anomaly (ff_quad.h): tables,
 *        panel count, the node iterator and the compensated sums.
 */
#include "ff_quad.h"

/*
 * Gauss-Legendre nodes and weights on [-1, 1], printed with "%.17e" from
 * numpy.polynomial.legendre.leggauss(FF_GL_ORDER) (numpy 2.x). Only the
 * non-negative half is stored (the rule is symmetric). tests/c/test_th.c
 * re-derives them by Newton's method on the Legendre three-term recurrence and
 * checks them to 1e-15.
 */
#if FF_GL_ORDER == 8
#define FF_QUAD_GL_HALF (4)
/** Non-negative GL nodes, numpy.polynomial.legendre.leggauss(8). */
static const ff_real ff_quad_gl_x[FF_QUAD_GL_HALF] = {
    FF_R(1.83434642495649780e-01), FF_R(5.25532409916328991e-01),
    FF_R(7.96666477413626728e-01), FF_R(9.60289856497536176e-01)};
/** Their weights, numpy.polynomial.legendre.leggauss(8). */
static const ff_real ff_quad_gl_w[FF_QUAD_GL_HALF] = {
    FF_R(3.62683783378361657e-01), FF_R(3.13706645877886880e-01),
    FF_R(2.22381034453374427e-01), FF_R(1.01228536290377064e-01)};
#elif FF_GL_ORDER == 16
#define FF_QUAD_GL_HALF (8)
/** Non-negative GL nodes, numpy.polynomial.legendre.leggauss(16). */
static const ff_real ff_quad_gl_x[FF_QUAD_GL_HALF] = {
    FF_R(9.50125098376374405e-02), FF_R(2.81603550779258915e-01),
    FF_R(4.58016777657227370e-01), FF_R(6.17876244402643771e-01),
    FF_R(7.55404408355002999e-01), FF_R(8.65631202387831755e-01),
    FF_R(9.44575023073232600e-01), FF_R(9.89400934991649939e-01)};
/** Their weights, numpy.polynomial.legendre.leggauss(16). */
static const ff_real ff_quad_gl_w[FF_QUAD_GL_HALF] = {
    FF_R(1.89450610455068641e-01), FF_R(1.82603415044923639e-01),
    FF_R(1.69156519395002647e-01), FF_R(1.49595988816576708e-01),
    FF_R(1.24628971255534071e-01), FF_R(9.51585116824926053e-02),
    FF_R(6.22535239386474565e-02), FF_R(2.71524594117541762e-02)};
#else
#error "FF_GL_ORDER must be 8 or 16 (tables in ff_quad.c)"
#endif

/** Row-major index of each distinct entry of a Gramian with the zero pattern of eq. (33). */
static const int ff_quad_gramian_index[FF_QUAD_MAX_VALUES] = {0,  1,  3,  4,  7,  9, 10,
                                                              14, 17, 21, 22, 28, 35};

/** Panel count of the rule for a span of eccentric anomaly (ff_quad_begin()). */
static int ff_quad_panels(int nodes, ff_real span_e_rad)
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

void ff_quad_gl_node(int i, ff_real *x, ff_real *w)
{
    if (i < FF_QUAD_GL_HALF) {
        *x = -ff_quad_gl_x[FF_QUAD_GL_HALF - 1 - i];
        *w = ff_quad_gl_w[FF_QUAD_GL_HALF - 1 - i];
    } else {
        *x = ff_quad_gl_x[i - FF_QUAD_GL_HALF];
        *w = ff_quad_gl_w[i - FF_QUAD_GL_HALF];
    }
}

void ff_quad_begin(FfQuad *qd, ff_real ecc, ff_real eta, ff_real e_lo_rad, ff_real e_hi_rad,
                   ff_real e_ref_rad, int nodes)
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
    qd->points = panels * FF_GL_ORDER;
}

void ff_quad_sum_init(FfQuadSum *sum, int n, ff_real *buf)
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

/** Add the current panel's sums into the totals (Kahan's compensated sum) and restart them. */
static void ff_quad_fold(FfQuadSum *sum)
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

void ff_quad_next(const FfQuad *qd, int k, FfQuadSum *sum, FfQuadNode *nd)
{
    const int p = k / FF_GL_ORDER;
    const int i = k % FF_GL_ORDER;
    const ff_real ecc = qd->ecc;
    ff_real xg = FF_R(0.0);
    ff_real wg = FF_R(0.0);
    ff_real d_e;
    ff_real se;
    ff_real ce;
    ff_real q;
    if ((i == 0) && (p > 0)) {
        ff_quad_fold(sum);
    } else {
        /* inside a panel, or the first panel */
    }
    ff_quad_gl_node(i, &xg, &wg);
    d_e = (qd->h * ((ff_real)p + FF_R(0.5))) + (qd->half_h * xg);
    se = FF_SIN(qd->e_lo + d_e);
    ce = FF_COS(qd->e_lo + d_e);
    q = FF_R(1.0) - (ecc * ce);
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

/** Scale of sums of values weighted by w_rho6: (h/2) eta / (1-e^2)^6. */
static ff_real ff_quad_scale_rho6(const FfQuad *qd)
{
    const ff_real m = qd->one_m_e2;
    return (qd->half_h * qd->eta) / ((m * m * m) * (m * m * m));
}

void ff_quad_end_rho6(const FfQuad *qd, FfQuadSum *sum, ff_real *out)
{
    const ff_real scale = ff_quad_scale_rho6(qd);
    int j;
    ff_quad_fold(sum);
    for (j = 0; (j < FF_QUAD_MAX_VALUES) && (j < sum->n); ++j) {
        out[j] = scale * sum->total[j];
    }
}

void ff_quad_end_de(const FfQuad *qd, FfQuadSum *sum, ff_real *out)
{
    int j;
    ff_quad_fold(sum);
    for (j = 0; (j < FF_QUAD_MAX_VALUES) && (j < sum->n); ++j) {
        out[j] = qd->half_h * sum->total[j];
    }
}

void ff_quad_end_gramian(const FfQuad *qd, FfQuadSum *sum, ff_real s[FF_MAT6_LEN])
{
    const ff_real scale = ff_quad_scale_rho6(qd);
    int idx;
    int j;
    ff_quad_fold(sum);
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

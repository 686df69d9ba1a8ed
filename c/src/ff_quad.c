/**
 * @file ff_quad.c
 * @brief The composite Gauss-Legendre rule in the eccentric anomaly (ff_quad.h): its
 *        tables (the rest of the rule is static inline in ff_quad.h).
 */
#include "ff_quad.h"

/*
 * Gauss-Legendre nodes and weights on [-1, 1], ascending, printed with "%.17e" from
 * numpy.polynomial.legendre.leggauss(FF_GL_ORDER) (numpy 2.x); the rule is symmetric, so the
 * first half is the second half negated and mirrored. Both halves are stored so that a node
 * is one table read (a branch on the half splits the callers' node loops in two, each with
 * its own spill slots). tests/c/test_th.c re-derives them by Newton's method on the Legendre
 * three-term recurrence and checks them to 1e-15.
 */
#if FF_GL_ORDER == 8
/** GL nodes, numpy.polynomial.legendre.leggauss(8). */
const ff_real ff_quad_gl_x[FF_GL_ORDER] = {
    FF_R(-9.60289856497536176e-01), FF_R(-7.96666477413626728e-01),
    FF_R(-5.25532409916328991e-01), FF_R(-1.83434642495649780e-01),
    FF_R(1.83434642495649780e-01), FF_R(5.25532409916328991e-01),
    FF_R(7.96666477413626728e-01), FF_R(9.60289856497536176e-01)};
/** Their weights, numpy.polynomial.legendre.leggauss(8). */
const ff_real ff_quad_gl_w[FF_GL_ORDER] = {
    FF_R(1.01228536290377064e-01), FF_R(2.22381034453374427e-01),
    FF_R(3.13706645877886880e-01), FF_R(3.62683783378361657e-01),
    FF_R(3.62683783378361657e-01), FF_R(3.13706645877886880e-01),
    FF_R(2.22381034453374427e-01), FF_R(1.01228536290377064e-01)};
#elif FF_GL_ORDER == 16
/** GL nodes, numpy.polynomial.legendre.leggauss(16). */
const ff_real ff_quad_gl_x[FF_GL_ORDER] = {
    FF_R(-9.89400934991649939e-01), FF_R(-9.44575023073232600e-01),
    FF_R(-8.65631202387831755e-01), FF_R(-7.55404408355002999e-01),
    FF_R(-6.17876244402643771e-01), FF_R(-4.58016777657227370e-01),
    FF_R(-2.81603550779258915e-01), FF_R(-9.50125098376374405e-02),
    FF_R(9.50125098376374405e-02), FF_R(2.81603550779258915e-01),
    FF_R(4.58016777657227370e-01), FF_R(6.17876244402643771e-01),
    FF_R(7.55404408355002999e-01), FF_R(8.65631202387831755e-01),
    FF_R(9.44575023073232600e-01), FF_R(9.89400934991649939e-01)};
/** Their weights, numpy.polynomial.legendre.leggauss(16). */
const ff_real ff_quad_gl_w[FF_GL_ORDER] = {
    FF_R(2.71524594117541762e-02), FF_R(6.22535239386474565e-02),
    FF_R(9.51585116824926053e-02), FF_R(1.24628971255534071e-01),
    FF_R(1.49595988816576708e-01), FF_R(1.69156519395002647e-01),
    FF_R(1.82603415044923639e-01), FF_R(1.89450610455068641e-01),
    FF_R(1.89450610455068641e-01), FF_R(1.82603415044923639e-01),
    FF_R(1.69156519395002647e-01), FF_R(1.49595988816576708e-01),
    FF_R(1.24628971255534071e-01), FF_R(9.51585116824926053e-02),
    FF_R(6.22535239386474565e-02), FF_R(2.71524594117541762e-02)};
#endif

/** Row-major index of each distinct entry of a Gramian with the zero pattern of eq. (33). */
const int ff_quad_gramian_index[FF_QUAD_MAX_VALUES] = {0,  1,  3,  4,  7,  9, 10,
                                                       14, 17, 21, 22, 28, 35};

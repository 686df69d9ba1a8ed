/**
 * @file ff_mat6.h
 * @brief Private: the 6x6 row-major matrix products of ff_th.c and ff_eo*.c (each a plain
 *        left-to-right dot product, so every caller rounds the same way).
 */
#ifndef FFCORE_FF_MAT6_H
#define FFCORE_FF_MAT6_H

#include "ffcore/ff_th.h"
#include "ff_math.h"

/**
 * out = a * B for 6x6 row-major a and out, B_kj = b[k * b_k + j * b_j] (b_k = 6, b_j = 1: B = b;
 * b_k = 1, b_j = 6: B = b^T); out may not alias a or b.
 */
static inline void ff_int_mat6_mul_strided(const ff_real a[FF_MAT6_LEN],
                                           const ff_real b[FF_MAT6_LEN], int b_k, int b_j,
                                           ff_real out[FF_MAT6_LEN])
{
    int i;
    int j;
    int k;
    ff_real acc;
    for (i = 0; i < FF_STATE_DIM; ++i) {
        for (j = 0; j < FF_STATE_DIM; ++j) {
            acc = FF_R(0.0);
            for (k = 0; k < FF_STATE_DIM; ++k) {
                acc += a[(i * FF_STATE_DIM) + k] * b[(k * b_k) + (j * b_j)];
            }
            out[(i * FF_STATE_DIM) + j] = acc;
        }
    }
}

/** out = a * b for 6x6 row-major matrices (out may not alias a or b). */
static inline void ff_int_mat6_mul(const ff_real a[FF_MAT6_LEN], const ff_real b[FF_MAT6_LEN],
                                   ff_real out[FF_MAT6_LEN])
{
    ff_int_mat6_mul_strided(a, b, FF_STATE_DIM, 1, out);
}

/** out = a * b^T for 6x6 row-major matrices (out may not alias a or b). */
static inline void ff_int_mat6_mul_bt(const ff_real a[FF_MAT6_LEN], const ff_real b[FF_MAT6_LEN],
                                      ff_real out[FF_MAT6_LEN])
{
    ff_int_mat6_mul_strided(a, b, 1, FF_STATE_DIM, out);
}

/** out = M v, M_ik = m[i * m_i + k * m_k] (m_i = 6, m_k = 1: M = m; 1, 6: M = m^T); out may not alias v. */
static inline void ff_int_mat6_vec_strided(const ff_real m[FF_MAT6_LEN], int m_i, int m_k,
                                           const ff_real v[FF_STATE_DIM], ff_real out[FF_STATE_DIM])
{
    int i;
    int k;
    ff_real acc;
    for (i = 0; i < FF_STATE_DIM; ++i) {
        acc = FF_R(0.0);
        for (k = 0; k < FF_STATE_DIM; ++k) {
            acc += m[(i * m_i) + (k * m_k)] * v[k];
        }
        out[i] = acc;
    }
}

/** out = m v for a 6x6 row-major m (out may not alias v). */
static inline void ff_int_mat6_vec(const ff_real m[FF_MAT6_LEN], const ff_real v[FF_STATE_DIM],
                                   ff_real out[FF_STATE_DIM])
{
    ff_int_mat6_vec_strided(m, FF_STATE_DIM, 1, v, out);
}

/** out = m^T v for a 6x6 row-major m (out may not alias v). */
static inline void ff_int_mat6_tvec(const ff_real m[FF_MAT6_LEN], const ff_real v[FF_STATE_DIM],
                                    ff_real out[FF_STATE_DIM])
{
    ff_int_mat6_vec_strided(m, 1, FF_STATE_DIM, v, out);
}

#endif /* FFCORE_FF_MAT6_H */

/**
 * @file ff_pmp_block.h
 * @brief Private: the block algebra of the Pontryagin planner on the in-plane (4x4) and
 *        out-of-plane (2x2) blocks of a 6-state [x, x', z, z', y, y'] (ff_pontryagin.h's
 *        "Structure used"): transposes, identity, left products, matrix-state products.
 */
#ifndef FFCORE_FF_PMP_BLOCK_H
#define FFCORE_FF_PMP_BLOCK_H

#include "ffcore/ff_lvlh.h"
#include "ff_lvlh_kernel.h"
#include "ff_math.h"

/** out = transpose of a 4x4. */
static inline void ff_pmp_transpose4(const ff_real a[FF_MAT4_LEN], ff_real out[FF_MAT4_LEN])
{
    int i;
    int j;
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            out[(j * 4) + i] = a[(i * 4) + j];
        }
    }
}

/** out = transpose of the in-plane (4x4) and out-of-plane (2x2) blocks. */
static inline void ff_pmp_transpose_blocks(const ff_real a_xz[FF_MAT4_LEN], const ff_real a_y[FF_MAT2_LEN],
                                    ff_real out_xz[FF_MAT4_LEN], ff_real out_y[FF_MAT2_LEN])
{
    ff_pmp_transpose4(a_xz, out_xz);
    out_y[0] = a_y[0];
    out_y[1] = a_y[2];
    out_y[2] = a_y[1];
    out_y[3] = a_y[3];
}

/** m = identity (4x4 and 2x2). */
static inline void ff_pmp_identity(ff_real m_xz[FF_MAT4_LEN], ff_real m_y[FF_MAT2_LEN])
{
    int i;
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        m_xz[i] = ((i % 5) == 0) ? FF_R(1.0) : FF_R(0.0);
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        m_y[i] = ((i % 3) == 0) ? FF_R(1.0) : FF_R(0.0);
    }
}

/** m <- a m for the in-plane (4x4) and out-of-plane (2x2) blocks. */
static inline void ff_pmp_left_mul(const ff_real a_xz[FF_MAT4_LEN], const ff_real a_y[FF_MAT2_LEN],
                            ff_real m_xz[FF_MAT4_LEN], ff_real m_y[FF_MAT2_LEN])
{
    ff_real t_xz[FF_MAT4_LEN];
    ff_real t_y[FF_MAT2_LEN];
    int i;
    ff_lvlh_mul4(a_xz, m_xz, t_xz);
    ff_lvlh_mul2(a_y, m_y, t_y);
    for (i = 0; i < FF_MAT4_LEN; ++i) {
        m_xz[i] = t_xz[i];
    }
    for (i = 0; i < FF_MAT2_LEN; ++i) {
        m_y[i] = t_y[i];
    }
}

/** x <- m x for the in-plane (offset 0, dim 4) or out-of-plane (offset 4, dim 2) part of a state. */
static inline void ff_pmp_apply(const ff_real *m_xz, const ff_real *m_y, ff_real s[FF_STATE_DIM])
{
    ff_real t[FF_STATE_DIM];
    int i;
    for (i = 0; i < 4; ++i) {
        t[i] = (m_xz[i * 4] * s[0]) + (m_xz[(i * 4) + 1] * s[1]) + (m_xz[(i * 4) + 2] * s[2]) +
               (m_xz[(i * 4) + 3] * s[3]);
    }
    t[4] = (m_y[0] * s[4]) + (m_y[1] * s[5]);
    t[5] = (m_y[2] * s[4]) + (m_y[3] * s[5]);
    for (i = 0; i < FF_STATE_DIM; ++i) {
        s[i] = t[i];
    }
}

/** out = m^T s for the in-plane and out-of-plane parts of a state. */
static inline void ff_pmp_apply_t(const ff_real *m_xz, const ff_real *m_y, const ff_real s[FF_STATE_DIM],
                           ff_real out[FF_STATE_DIM])
{
    int i;
    for (i = 0; i < 4; ++i) {
        out[i] = (m_xz[i] * s[0]) + (m_xz[4 + i] * s[1]) + (m_xz[8 + i] * s[2]) +
                 (m_xz[12 + i] * s[3]);
    }
    out[4] = (m_y[0] * s[4]) + (m_y[2] * s[5]);
    out[5] = (m_y[1] * s[4]) + (m_y[3] * s[5]);
}

#endif /* FFCORE_FF_PMP_BLOCK_H */

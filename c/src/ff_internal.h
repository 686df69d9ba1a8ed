/**
 * @file ff_internal.h
 * @brief Private umbrella of the helpers ff_orbit.c, ff_th.c and ff_eo*.c share, one header
 *        per topic (include the topical header where only one topic is needed):
 *        - ff_check.h     argument checks and output zeroing
 *        - ff_anomaly.h   angle reduction and the anomaly kernels
 *        - ff_mat6.h      6x6 matrix products
 *        - ff_quad.h      the composite Gauss-Legendre rule in E
 *        - ff_th_kernel.h the Tschauner-Hempel kernels (Phi~, Psi~, C~^-1, S~, Phi~_A rows)
 */
#ifndef FFCORE_FF_INTERNAL_H
#define FFCORE_FF_INTERNAL_H

#include "ff_anomaly.h"
#include "ff_check.h"
#include "ff_mat6.h"
#include "ff_quad.h"
#include "ff_th_kernel.h"

#endif /* FFCORE_FF_INTERNAL_H */

/**
 * @file ffcore.h
 * @brief ffcore umbrella header: include this one.
 *
 * ffcore: formation-flying guidance for spacecraft in elliptic orbits.
 * C99, no heap, no recursion, bounded loops, caller-owned workspaces.
 */
#ifndef FFCORE_FFCORE_H
#define FFCORE_FFCORE_H

#include "ffcore/ff_config.h"
#include "ffcore/ff_types.h"
#include "ffcore/ff_orbit.h"
#include "ffcore/ff_th.h"
#include "ffcore/ff_linsolve.h"
#include "ffcore/ff_eo.h"
#include "ffcore/ff_clamp.h"
#include "ffcore/ff_lvlh.h"
#include "ffcore/ff_pontryagin.h"
#include "ffcore/ff_guidance.h"

/** Library version. */
#define FFCORE_VERSION_MAJOR 0
#define FFCORE_VERSION_MINOR 1
#define FFCORE_VERSION_PATCH 0

#endif /* FFCORE_FFCORE_H */

/**
 * @file ff_status.c
 * @brief ff_status_message() and ff_status_name(): the message and name
 *        tables of ::FfStatus.
 *
 * Each table is a 2-D char array (no pointers), so it lives entirely in
 * read-only data even in position-independent code (an array of pointers
 * would need relocations and land in writable .data.rel.ro). Each length is
 * checked against FF_STATUS_COUNT at compile time; the row width bounds
 * every string, and one that does not fit fails the build.
 */
#include <stddef.h>

#include "ffcore/ff_config.h"
#include "ffcore/ff_types.h"
#include "ffcore/ff_pontryagin.h"

/** Row width of the message table: longest message + NUL must fit. */
#define FF_STATUS_MSG_LEN 72

/** Row width of the name table: longest enumerator + NUL must fit. */
#define FF_STATUS_NAME_LEN 32

/* Stringify a configuration constant into a message. */
#define FF_STATUS_STR2(x) #x
#define FF_STATUS_STR(x) FF_STATUS_STR2(x)

/** One message per status, in enum order (designated initialisers pin the mapping). */
static const char ff_status_messages[][FF_STATUS_MSG_LEN] = {
    [FF_OK] = "success",
    [FF_ERR_NULL_POINTER] = "null pointer argument",
    [FF_ERR_NOT_FINITE] = "non-finite value (nan or inf) in input or result",
    [FF_ERR_SMA_RANGE] = "semi-major axis out of range: need a > 0",
    [FF_ERR_ECC_RANGE] = "eccentricity out of range: need 0 <= e < 1 (ff_eo_plan: e <= 0.99)",
    [FF_ERR_MU_RANGE] = "gravitational parameter out of range: need mu > 0",
    [FF_ERR_ANGLE_ORDER] = "true anomalies out of order: need final > initial",
    [FF_ERR_SPAN_RANGE] = "span out of range: at most " FF_STATUS_STR(FF_MAX_SPAN_REV)
                          " rev (ff_eo_plan: at least 0.01 rad)",
    [FF_ERR_NODES_RANGE] = "quadrature node count out of range: need at most "
                           FF_STATUS_STR(FF_MAX_NODES),
    [FF_ERR_DIM_RANGE] = "matrix dimension out of range: need 1 <= n <= "
                         FF_STATUS_STR(FF_MAX_SOLVE_DIM),
    [FF_ERR_SINGULAR] = "matrix singular to working precision (pivot below threshold)",
    [FF_ERR_ILL_CONDITIONED] = "matrix ill-conditioned: condition estimate above limit",
    [FF_ERR_NO_CONVERGENCE] = "iteration did not converge within its bound",
    [FF_ERR_THRUST_LIMITS] = "thrust limits invalid: need 0 <= u_min <= u_max",
    [FF_ERR_NOT_INITIALISED] = "object used before successful initialisation",
    [FF_ERR_OUT_OF_RANGE] = "evaluation point outside the valid interval",
    [FF_ERR_BAD_MODE] = "enumerated argument not one of its values",
    [FF_ERR_SPACECRAFT_RANGE] = "spacecraft count out of range: need 1 <= N <= "
                                FF_STATUS_STR(FF_MAX_SPACECRAFT),
    [FF_ERR_STEPS_RANGE] = "step count out of range: need 2 <= n <= " FF_STATUS_STR(FF_MAX_STEPS),
    [FF_ERR_MASS_RANGE] = "spacecraft mass out of range: need mass >= 1e-6 kg (FF_PMP_MIN_MASS_KG)",
    [FF_ERR_BUFFER_SIZE] = "output buffer too small for the requested output",
    [FF_ERR_RHO_MIN_RANGE] = "avoidance distance out of range: need rho_min > 0",
    [FF_ERR_WEIGHT_RANGE] = "avoidance weight out of range: need delta0 >= 0 (> 0 in auto mode)",
    [FF_ERR_RELAXATION_RANGE] = "relaxation factor out of range: need 0 < omega <= 1",
    [FF_ERR_ITERATIONS_RANGE] = "iteration bound out of range: need 1 <= max <= "
                                FF_STATUS_STR(FF_PMP_AVOID_MAX_ITER),
    [FF_ERR_TOLERANCE_RANGE] = "convergence tolerance out of range: need tol > 0",
    [FF_ERR_CONTINUATION_RANGE] = "weight continuation invalid: need growth > 1, 0 < fraction <= 1",
    [FF_ERR_SCHEDULE_RANGE] = "guidance schedule invalid: need t2 > t1 and periods > 0",
};

/* One row of the name table: the enumerator at its own index, spelled by the
 * preprocessor, so a name cannot differ from its identifier. */
#define FF_STATUS_NAME_ROW(status) [status] = #status

/** The enumerator's identifier per status, in enum order. */
static const char ff_status_names[][FF_STATUS_NAME_LEN] = {
    FF_STATUS_NAME_ROW(FF_OK),
    FF_STATUS_NAME_ROW(FF_ERR_NULL_POINTER),
    FF_STATUS_NAME_ROW(FF_ERR_NOT_FINITE),
    FF_STATUS_NAME_ROW(FF_ERR_SMA_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_ECC_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_MU_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_ANGLE_ORDER),
    FF_STATUS_NAME_ROW(FF_ERR_SPAN_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_NODES_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_DIM_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_SINGULAR),
    FF_STATUS_NAME_ROW(FF_ERR_ILL_CONDITIONED),
    FF_STATUS_NAME_ROW(FF_ERR_NO_CONVERGENCE),
    FF_STATUS_NAME_ROW(FF_ERR_THRUST_LIMITS),
    FF_STATUS_NAME_ROW(FF_ERR_NOT_INITIALISED),
    FF_STATUS_NAME_ROW(FF_ERR_OUT_OF_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_BAD_MODE),
    FF_STATUS_NAME_ROW(FF_ERR_SPACECRAFT_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_STEPS_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_MASS_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_BUFFER_SIZE),
    FF_STATUS_NAME_ROW(FF_ERR_RHO_MIN_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_WEIGHT_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_RELAXATION_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_ITERATIONS_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_TOLERANCE_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_CONTINUATION_RANGE),
    FF_STATUS_NAME_ROW(FF_ERR_SCHEDULE_RANGE),
};

/** Text for a value outside the enum (message and name alike). */
static const char ff_status_unknown[] = "unknown status";

/*
 * Compile-time check (C99 has no _Static_assert): the array type has size -1,
 * a constraint violation, when the table does not have exactly
 * FF_STATUS_COUNT rows. A status appended to the enum without a message, or
 * a message without a status, stops the build here.
 */
typedef char ff_status_table_matches_enum
    [((sizeof(ff_status_messages) / sizeof(ff_status_messages[0])) ==
      (size_t)FF_STATUS_COUNT) ? 1 : -1];

/* The same check for the name table. */
typedef char ff_status_name_table_matches_enum
    [((sizeof(ff_status_names) / sizeof(ff_status_names[0])) ==
      (size_t)FF_STATUS_COUNT) ? 1 : -1];

/*
 * The one lookup behind both public functions: the name (@p want_name != 0)
 * or the message of @p status into *text, "unknown status" outside the enum.
 */
static FfStatus ff_status_lookup(FfStatus status, int want_name, const char **text)
{
    FfStatus result;
    int index = (int)status;

    if (text == NULL) {
        result = FF_ERR_NULL_POINTER;
    } else if ((index >= 0) && (index < (int)FF_STATUS_COUNT)) {
        if (want_name != 0) {
            *text = ff_status_names[index];
        } else {
            *text = ff_status_messages[index];
        }
        result = FF_OK;
    } else {
        *text = ff_status_unknown;
        result = FF_ERR_BAD_MODE;
    }
    return result;
}

FfStatus ff_status_message(FfStatus status, const char **message)
{
    return ff_status_lookup(status, 0, message);
}

FfStatus ff_status_name(FfStatus status, const char **name)
{
    return ff_status_lookup(status, 1, name);
}

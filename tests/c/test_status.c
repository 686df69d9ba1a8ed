/**
 * @file test_status.c
 * @brief Tests of the status enum and ff_status_message().
 *
 * Expected values come from the contract in ff_types.h: contiguous codes
 * from FF_OK = 0, one distinct non-empty message per code, "unknown status"
 * with FF_ERR_BAD_MODE for any other value, FF_ERR_NULL_POINTER for a NULL
 * message pointer.
 */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

/* Every enumerator, written out in declaration order. If a code is added with
 * an explicit value, or reordered, the contiguity check below fails; if one is
 * added without being listed here, the count check fails. */
static const FfStatus k_all[] = {
    FF_OK,
    FF_ERR_NULL_POINTER,
    FF_ERR_NOT_FINITE,
    FF_ERR_SMA_RANGE,
    FF_ERR_ECC_RANGE,
    FF_ERR_MU_RANGE,
    FF_ERR_ANGLE_ORDER,
    FF_ERR_SPAN_RANGE,
    FF_ERR_NODES_RANGE,
    FF_ERR_DIM_RANGE,
    FF_ERR_SINGULAR,
    FF_ERR_ILL_CONDITIONED,
    FF_ERR_NO_CONVERGENCE,
    FF_ERR_THRUST_LIMITS,
    FF_ERR_NOT_INITIALISED,
    FF_ERR_OUT_OF_RANGE,
    FF_ERR_BAD_MODE,
    FF_ERR_SPACECRAFT_RANGE,
    FF_ERR_STEPS_RANGE,
    FF_ERR_MASS_RANGE,
    FF_ERR_BUFFER_SIZE,
    FF_ERR_RHO_MIN_RANGE,
    FF_ERR_WEIGHT_RANGE,
    FF_ERR_RELAXATION_RANGE,
    FF_ERR_ITERATIONS_RANGE,
    FF_ERR_TOLERANCE_RANGE,
    FF_ERR_CONTINUATION_RANGE,
    FF_ERR_SCHEDULE_RANGE,
};

#define N_ALL ((int)(sizeof(k_all) / sizeof(k_all[0])))

static void test_enum_contiguous(void)
{
    int i;
    FF_CHECK(N_ALL == (int)FF_STATUS_COUNT);
    FF_CHECK((int)FF_OK == 0);
    for (i = 0; i < N_ALL; i++) {
        FF_CHECK((int)k_all[i] == i);
    }
}

static void test_messages_distinct_non_empty(void)
{
    const char *msg[FF_STATUS_COUNT];
    int i;
    int j;
    for (i = 0; i < (int)FF_STATUS_COUNT; i++) {
        msg[i] = NULL;
        FF_CHECK_STATUS(ff_status_message((FfStatus)i, &msg[i]), FF_OK);
        FF_CHECK(msg[i] != NULL);
        if (msg[i] == NULL) {
            continue;
        }
        FF_CHECK(strlen(msg[i]) > 0U);
        /* fits the table row (72 incl. NUL): a row without its NUL would run
         * into the next message and show up as a longer string here */
        FF_CHECK(strlen(msg[i]) < 72U);
        /* short lower-case phrase, no trailing full stop or newline */
        FF_CHECK(islower((unsigned char)msg[i][0]) != 0);
        FF_CHECK(msg[i][strlen(msg[i]) - 1U] != '.');
        FF_CHECK(strchr(msg[i], '\n') == NULL);
        FF_CHECK(strcmp(msg[i], "unknown status") != 0);
    }
    for (i = 0; i < (int)FF_STATUS_COUNT; i++) {
        for (j = i + 1; j < (int)FF_STATUS_COUNT; j++) {
            if (msg[i] != NULL && msg[j] != NULL) {
                FF_CHECK(strcmp(msg[i], msg[j]) != 0);
            }
        }
    }
}

/* A few messages name the problem with the configured limit: check the
 * stringified constants made it in, and the mapping is not shifted. */
static void test_message_content(void)
{
    const char *m = NULL;
    char want[32];
    FF_CHECK_STATUS(ff_status_message(FF_OK, &m), FF_OK);
    FF_CHECK(m != NULL && strcmp(m, "success") == 0);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_ECC_RANGE, &m), FF_OK);
    FF_CHECK(m != NULL && strstr(m, "eccentricity") != NULL);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_SINGULAR, &m), FF_OK);
    FF_CHECK(m != NULL && strstr(m, "singular") != NULL);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_THRUST_LIMITS, &m), FF_OK);
    FF_CHECK(m != NULL && strstr(m, "thrust") != NULL);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_BAD_MODE, &m), FF_OK);
    FF_CHECK(m != NULL && strstr(m, "enumerated") != NULL);
    (void)snprintf(want, sizeof(want), "n <= %d", FF_MAX_SOLVE_DIM);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_DIM_RANGE, &m), FF_OK);
    FF_CHECK(m != NULL && strstr(m, want) != NULL);
    (void)snprintf(want, sizeof(want), "at most %d", FF_MAX_NODES);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_NODES_RANGE, &m), FF_OK);
    FF_CHECK(m != NULL && strstr(m, want) != NULL);
}

static void test_out_of_range(void)
{
    static const int bad[] = {-1, -1000, (int)FF_STATUS_COUNT, (int)FF_STATUS_COUNT + 1, 0x7fffffff};
    int i;
    for (i = 0; i < (int)(sizeof(bad) / sizeof(bad[0])); i++) {
        const char *m = NULL;
        FF_CHECK_STATUS(ff_status_message((FfStatus)bad[i], &m), FF_ERR_BAD_MODE);
        FF_CHECK(m != NULL && strcmp(m, "unknown status") == 0);
    }
    FF_CHECK_STATUS(ff_status_message(FF_OK, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_status_message(FF_STATUS_COUNT, NULL), FF_ERR_NULL_POINTER);
}

int main(void)
{
    (void)ff_test_uniform; /* harness helper not needed here (silences -Wunused-function) */
    test_enum_contiguous();
    test_messages_distinct_non_empty();
    test_message_content();
    test_out_of_range();
    FF_TEST_END();
}

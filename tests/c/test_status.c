/**
 * @file test_status.c
 * @brief Tests of the status enum, ff_status_message() and ff_status_name().
 *
 * Expected values come from the contract in ff_types.h: contiguous codes
 * from FF_OK = 0, one distinct non-empty message and one distinct identifier
 * per code, "unknown status" with FF_ERR_BAD_MODE for any other value,
 * FF_ERR_NULL_POINTER for a NULL output pointer.
 */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

/* Every non-NULL string of text[0 .. FF_STATUS_COUNT-1] differs from every other. */
static void check_distinct(const char *const text[])
{
    int i;
    int j;
    for (i = 0; i < (int)FF_STATUS_COUNT; i++) {
        for (j = i + 1; j < (int)FF_STATUS_COUNT; j++) {
            if (text[i] != NULL && text[j] != NULL) {
                FF_CHECK(strcmp(text[i], text[j]) != 0);
            }
        }
    }
}

/* Contiguity and completeness come from the name table: a status appended
 * without a name (or a message) fails the build (the tables' length checks in
 * ff_status.c), and a code given an explicit value leaves a hole of empty
 * rows, which the checks below find. */
static void test_enum_contiguous(void)
{
    const char *name = NULL;
    FF_CHECK((int)FF_OK == 0);
    FF_CHECK((int)FF_STATUS_COUNT > 1);
    FF_CHECK_STATUS(ff_status_name(FF_OK, &name), FF_OK);
    FF_CHECK(name != NULL && strcmp(name, "FF_OK") == 0);
}

/* Every code has its own identifier: "FF_ERR_" then upper case, digits and
 * underscores, distinct, fitting the 32-char row. */
static void test_names_distinct_identifiers(void)
{
    const char *name[FF_STATUS_COUNT];
    int i;
    for (i = 0; i < (int)FF_STATUS_COUNT; i++) {
        size_t k;
        name[i] = NULL;
        FF_CHECK_STATUS(ff_status_name((FfStatus)i, &name[i]), FF_OK);
        FF_CHECK(name[i] != NULL);
        if (name[i] == NULL) {
            continue;
        }
        FF_CHECK(strlen(name[i]) < 32U);
        FF_CHECK(strncmp(name[i], (i == 0) ? "FF_OK" : "FF_ERR_", (i == 0) ? 6U : 7U) == 0);
        FF_CHECK(strlen(name[i]) > ((i == 0) ? 4U : 7U));
        for (k = 0U; name[i][k] != '\0'; k++) {
            const unsigned char c = (unsigned char)name[i][k];
            FF_CHECK((isupper(c) != 0) || (isdigit(c) != 0) || (c == (unsigned char)'_'));
        }
    }
    check_distinct(name);
}

/* The name is the enumerator's own spelling (the table is not shifted). */
static void test_name_content(void)
{
    const char *n = NULL;
    FF_CHECK_STATUS(ff_status_name(FF_ERR_NULL_POINTER, &n), FF_OK);
    FF_CHECK(n != NULL && strcmp(n, "FF_ERR_NULL_POINTER") == 0);
    FF_CHECK_STATUS(ff_status_name(FF_ERR_NOT_FINITE, &n), FF_OK);
    FF_CHECK(n != NULL && strcmp(n, "FF_ERR_NOT_FINITE") == 0);
    FF_CHECK_STATUS(ff_status_name(FF_ERR_BAD_MODE, &n), FF_OK);
    FF_CHECK(n != NULL && strcmp(n, "FF_ERR_BAD_MODE") == 0);
    FF_CHECK_STATUS(ff_status_name(FF_ERR_SCHEDULE_RANGE, &n), FF_OK);
    FF_CHECK(n != NULL && strcmp(n, "FF_ERR_SCHEDULE_RANGE") == 0);
    FF_CHECK_STATUS(ff_status_name((FfStatus)((int)FF_STATUS_COUNT - 1), &n), FF_OK);
    FF_CHECK(n != NULL && strncmp(n, "FF_ERR_", 7U) == 0);
}

static void test_messages_distinct_non_empty(void)
{
    const char *msg[FF_STATUS_COUNT];
    int i;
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
    check_distinct(msg);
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

/* ff_status_message and ff_status_name alike: "unknown status" with
 * FF_ERR_BAD_MODE outside the enum, FF_ERR_NULL_POINTER for a NULL output. */
static void check_out_of_range(FfStatus (*lookup)(FfStatus status, const char **text))
{
    static const int bad[] = {-1, -1000, (int)FF_STATUS_COUNT, (int)FF_STATUS_COUNT + 1, 0x7fffffff};
    int i;
    for (i = 0; i < (int)(sizeof(bad) / sizeof(bad[0])); i++) {
        const char *t = NULL;
        FF_CHECK_STATUS(lookup((FfStatus)bad[i], &t), FF_ERR_BAD_MODE);
        FF_CHECK(t != NULL && strcmp(t, "unknown status") == 0);
    }
    FF_CHECK_STATUS(lookup(FF_OK, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(lookup(FF_STATUS_COUNT, NULL), FF_ERR_NULL_POINTER);
}

static void test_out_of_range(void)
{
    check_out_of_range(ff_status_message);
    check_out_of_range(ff_status_name);
}

int main(void)
{
    (void)ff_test_uniform; /* harness helper not needed here (silences -Wunused-function) */
    test_enum_contiguous();
    test_names_distinct_identifiers();
    test_name_content();
    test_messages_distinct_non_empty();
    test_message_content();
    test_out_of_range();
    FF_TEST_END();
}

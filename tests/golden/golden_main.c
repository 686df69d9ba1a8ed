/**
 * @file golden_main.c
 * @brief Stand-alone driver of a fuzz harness for the golden replay (tests/golden/README.md):
 *        linked with one tests/fuzz/fuzz_<harness>.c compiled with FZ_GOLDEN (no libFuzzer),
 *        it reads each file named on its command line, in order, prints the header line
 *        "== <file name as given>" and calls LLVMFuzzerTestOneInput on its bytes; the harness
 *        prints every status and output (tests/fuzz/fuzz_emit.h). A failed invariant aborts
 *        (FZ_FAIL), as under libFuzzer (FF_REAL=float: recorded, fuzz_common.h). Exit status 0
 *        when every file was read and replayed.
 *        The harnesses keep static state between inputs (as under libFuzzer), so the output
 *        of one input can depend on the inputs before it: the replay order is the caller's.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/** Largest input replayed (libFuzzer runs use -max_len=512; the reproducers are smaller still). */
#define GOLDEN_MAX_INPUT_BYTES (1u << 20)

static uint8_t g_input[GOLDEN_MAX_INPUT_BYTES];

/** Read a whole file into g_input; -1 if it cannot be read or is too large. */
static long golden_read(const char *path)
{
    long n = -1;
    FILE *f = fopen(path, "rb");
    if (f != NULL) {
        const size_t got = fread(g_input, 1u, sizeof g_input, f);
        if ((ferror(f) == 0) && (feof(f) != 0)) {
            n = (long)got;
        }
        (void)fclose(f);
    }
    return n;
}

int main(int argc, char **argv)
{
    int i;
    int status = 0;
    for (i = 1; i < argc; i++) {
        const long n = golden_read(argv[i]);
        if (n < 0) {
            (void)fprintf(stderr, "golden: cannot read %s (or larger than %u bytes)\n", argv[i],
                          GOLDEN_MAX_INPUT_BYTES);
            status = 1;
        } else {
            (void)printf("== %s\n", argv[i]);
            (void)LLVMFuzzerTestOneInput(g_input, (size_t)n);
            (void)fflush(stdout); /* complete up to this input if the next one aborts */
        }
    }
    (void)fflush(stdout);
    return status;
}

#!/usr/bin/env bash
# Check the symbols of the static library libffcore.a:
#  1. every undefined symbol (not defined by another member of the archive)
#     is on the allow-list below -- libm only, plus the four functions a
#     C compiler may emit calls to by itself;
#  2. no object symbol lives in a writable section (.data, .bss, thread-local
#     or common): the core has no mutable global or static state.
#
# Allow-list and why:
#  - libm, the only library the core may use (through c/src/ff_math.h):
#    sqrt sin cos atan2 floor pow fabs and their float variants (…f);
#  - sincos/sincosf: GCC merges sin(x) and cos(x) of the same argument into
#    one sincos() call at -O1 and above (glibc libm provides it);
#  - memset memcpy memmove memcmp: GCC and Clang may turn zeroing/copying
#    loops and struct copies into these calls even with no <string.h> in the
#    source; the GCC manual requires them of every freestanding environment
#    ("Standards: ... GCC requires the freestanding environment provide
#    memcpy, memmove, memset and memcmp"). They allocate nothing.
#  Everything else (malloc, free, printf, abort, __stack_chk_fail, errno
#  helpers, ...) fails the check.
#  A cross target may name compiler-runtime helpers of its own in the
#  environment variable FF_SYMBOLS_EXTRA_ALLOWED (an extended regular
#  expression matched against the whole name, e.g. libgcc's software double
#  arithmetic on a single-precision FPU: '__aeabi_(dadd|dmul)');
#  scripts/flight_report.sh sets it per target and docs/flight-evidence.md
#  says why each is there.
#
# .data.rel.ro (pointer tables that are read-only after relocation) is
# accepted: it is const data that PIE code cannot place in .rodata.
#
# Usage: scripts/check_symbols.sh [path/to/libffcore.a]
#          without an argument, builds ffcore (tests and benchmarks off) in a
#          temporary directory with ${CC:-cc} and checks that library;
#        scripts/check_symbols.sh --self-test
#          builds a deliberately bad archive (malloc, printf, a mutable global)
#          and a clean one, and checks the checker rejects / accepts them.
# Env: NM, OBJDUMP (default nm, objdump; set for a cross toolchain), CC,
#      FF_SYMBOLS_EXTRA_ALLOWED (extra allowed names, regex; default none).
set -euo pipefail

NM="${NM:-nm}"
OBJDUMP="${OBJDUMP:-objdump}"
ALLOWED_RE='^(sqrtf?|sinf?|cosf?|sincosf?|atan2f?|floorf?|powf?|fabsf?|memset|memcpy|memmove|memcmp)$'
if [ -n "${FF_SYMBOLS_EXTRA_ALLOWED:-}" ]; then
    ALLOWED_RE="${ALLOWED_RE}|^(${FF_SYMBOLS_EXTRA_ALLOWED})\$"
fi

# check_lib LIB: prints findings, returns 0 if clean, 1 otherwise.
check_lib() {
    local lib="$1"
    local bad=0
    local defined undefined extra writable

    [ -f "${lib}" ] || { echo "no such library: ${lib}"; return 1; }
    defined="$("${NM}" -g --defined-only --format=posix "${lib}" 2>/dev/null \
               | awk 'NF >= 2 && $0 !~ /:$/ && $0 !~ /\[.*\]:$/ {print $1}' | sort -u)"
    undefined="$("${NM}" -u --format=posix "${lib}" 2>/dev/null \
                 | awk 'NF >= 2 && $2 == "U" {print $1}' | sort -u)"
    # references between members of the archive are not external
    extra="$(comm -23 <(printf '%s\n' "${undefined}" | sed '/^$/d') \
                      <(printf '%s\n' "${defined}" | sed '/^$/d'))"
    local name
    local external=""
    while IFS= read -r name; do
        [ -n "${name}" ] || continue
        external="${external} ${name}"
        if ! [[ "${name}" =~ ${ALLOWED_RE} ]]; then
            echo "FORBIDDEN undefined symbol: ${name}"
            bad=1
        fi
    done <<<"${extra}"
    echo "external references:${external:- none}"

    # objdump -t lines: VALUE FLAGS SECTION SIZE NAME; object symbols have 'O'
    # in the flags, common symbols the section *COM*.
    writable="$("${OBJDUMP}" -t "${lib}" | awk '
        /^[0-9a-fA-F]+ / {
            name = $NF; sec = $(NF - 2); flags = substr($0, index($0, " ") + 1, 7)
            is_obj = (flags ~ /O/) || (sec == "*COM*")
            if (!is_obj) next
            if (sec ~ /^\.data\.rel\.ro/) next
            if (sec == "*COM*" || sec ~ /^\.(data|bss|sdata|sbss|tdata|tbss|lbss|ldata)(\.|$)/) {
                print name " (" sec ")"
            }
        }')"
    if [ -n "${writable}" ]; then
        while IFS= read -r name; do
            echo "FORBIDDEN writable data symbol: ${name}"
        done <<<"${writable}"
        bad=1
    fi
    return "${bad}"
}

self_test() {
    local cc="${CC:-cc}"
    local d
    d="$(mktemp -d "${TMPDIR:-/tmp}/ffcore-symcheck.XXXXXX")"
    trap 'rm -rf "${d}"' RETURN
    cat >"${d}/bad.c" <<'CEOF'
#include <stdio.h>
#include <stdlib.h>
int ff_counter = 0;
static double ff_cache[4];
double ff_bad(double x);
double ff_bad(double x)
{
    double *p = malloc(sizeof(double));
    ff_counter++;
    ff_cache[ff_counter & 3] = x;
    printf("%g %p\n", x, (void *)p); /* p escapes: the allocation cannot be elided */
    free(p);
    return ff_cache[0];
}
CEOF
    cat >"${d}/good.c" <<'CEOF'
#include <math.h>
static const double ff_table[3] = {1.0, 2.0, 3.0};
double ff_good(double x);
double ff_other(double x);
double ff_good(double x) { return sqrt(x) + ff_table[(int)x & 1] + ff_other(x); }
CEOF
    cat >"${d}/good2.c" <<'CEOF'
double ff_other(double x);
double ff_other(double x) { return 2.0 * x; }
CEOF
    "${cc}" -O2 -c "${d}/bad.c" -o "${d}/bad.o"
    "${cc}" -O2 -c "${d}/good.c" -o "${d}/good.o"
    "${cc}" -O2 -c "${d}/good2.c" -o "${d}/good2.o"
    ar rcs "${d}/libbad.a" "${d}/bad.o" "${d}/good.o" "${d}/good2.o"
    ar rcs "${d}/libgood.a" "${d}/good.o" "${d}/good2.o"
    local out status=0
    if out="$(check_lib "${d}/libbad.a")"; then
        echo "self-test FAILED: bad archive accepted"; echo "${out}"; status=1
    else
        for want in malloc free printf "ff_counter" "ff_cache"; do
            if ! grep -q "FORBIDDEN.*${want}" <<<"${out}"; then
                echo "self-test FAILED: ${want} not reported"; status=1
            fi
        done
    fi
    if ! out="$(check_lib "${d}/libgood.a")"; then
        echo "self-test FAILED: clean archive rejected"; echo "${out}"; status=1
    fi
    if [ "${status}" -eq 0 ]; then
        echo "check_symbols self-test PASSED (bad archive rejected, clean archive accepted)"
    fi
    return "${status}"
}

if [ "${1:-}" = "--self-test" ]; then
    self_test
    exit $?
fi

lib="${1:-}"
tmp=""
if [ -z "${lib}" ]; then
    root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
    tmp="$(mktemp -d "${TMPDIR:-/tmp}/ffcore-symbuild.XXXXXX")"
    trap 'rm -rf "${tmp}"' EXIT
    cmake -S "${root}" -B "${tmp}" -DCMAKE_C_COMPILER="${CC:-cc}" -DFF_BUILD_TESTS=OFF \
        -DFF_BUILD_BENCH=OFF >"${tmp}/configure.log" 2>&1 || { cat "${tmp}/configure.log"; exit 1; }
    cmake --build "${tmp}" >"${tmp}/build.log" 2>&1 || { cat "${tmp}/build.log"; exit 1; }
    lib="$(find "${tmp}" -name libffcore.a -print -quit)"
fi

if check_lib "${lib}"; then
    echo "check_symbols PASSED: ${lib} uses only libm/compiler builtins and has no writable data"
else
    echo "check_symbols FAILED: ${lib}"
    exit 1
fi

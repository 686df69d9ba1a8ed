/*
 * ppc_mffs_compat.c - test-harness shim for running Debian powerpc executables under
 * qemu-ppc (QEMU 7.2) with a pre-POWER9 CPU model such as the PowerPC 750.
 *
 * Why: Debian's powerpc glibc 2.36 libm (sin, cos, tan, sincos, atan2, floor, ceil,
 * round, trunc, ldexp, fesetround, ... ) executes the Power ISA 3.0 extended forms of
 * mffs (mffscrni, mffscrn, mffsl, mffsce, mffscdrn[i]) unconditionally and only then
 * tests AT_HWCAP2 for ISA 3.00, setting the rounding mode the pre-3.0 way on older
 * processors. The ISA defines these forms to execute as a plain mffs on processors
 * that predate them, which is what real PowerPC 750/74xx/e500 hardware does; QEMU 7.2's
 * 32-bit qemu-ppc instead raises an illegal-instruction exception (SIGILL), and it has
 * no ISA 3.0 CPU model that would accept them. See docs/targets.md.
 *
 * What: a SIGILL handler, installed by a constructor when this library is preloaded
 * (LD_PRELOAD, set by tests/c/CMakeLists.txt only in powerpc cross builds), that checks
 * the faulting word is one of exactly those mffs forms and then does what the older
 * hardware does: FRT <- FPSCR (as mffs), next instruction. Any other illegal
 * instruction restores the default action and is re-raised, so a genuine fault still
 * fails the test. It is test plumbing, never linked into the library.
 */
#define _GNU_SOURCE 1 /* ucontext register names, sigaction, siginfo_t */
#include <signal.h>
#include <stdint.h>
#include <string.h>
#include <ucontext.h>

#define PPC_OPCD_FP 63u     /* primary opcode of the X-form FP instructions */
#define PPC_XO_MFFS 583u    /* extended opcode of mffs and its ISA 3.0 forms */
#define PPC_PT_NIP 32       /* gregs index of the next-instruction pointer */

static int is_isa300_mffs_form(uint32_t insn)
{
    const uint32_t opcd = insn >> 26;
    const uint32_t ra = (insn >> 16) & 0x1fu;
    const uint32_t xo = (insn >> 1) & 0x3ffu;
    /* RA field selects the form: 1 mffsce, 20 mffscdrn, 21 mffscdrni, 22 mffscrn,
       23 mffscrni, 24 mffsl. RA = 0 is mffs itself, which QEMU executes. */
    int form = 0;
    if ((opcd == PPC_OPCD_FP) && (xo == PPC_XO_MFFS)) {
        if ((ra == 1u) || ((ra >= 20u) && (ra <= 24u))) {
            form = 1;
        }
    }
    return form;
}

static void on_sigill(int sig, siginfo_t *info, void *ctx)
{
    ucontext_t *uc = (ucontext_t *)ctx;
    mcontext_t *mc = uc->uc_mcontext.uc_regs;
    uint32_t nip = (uint32_t)mc->gregs[PPC_PT_NIP];
    uint32_t insn;
    (void)info;
    (void)memcpy(&insn, (const void *)(uintptr_t)nip, sizeof insn);
    if (is_isa300_mffs_form(insn) != 0) {
        const uint32_t frt = (insn >> 21) & 0x1fu;
        uint64_t fpscr_bits;
        (void)memcpy(&fpscr_bits, &mc->fpregs.fpscr, sizeof fpscr_bits);
        fpscr_bits &= 0xffffffffu; /* mffs: FPSCR in the low word, high word zero */
        (void)memcpy(&mc->fpregs.fpregs[frt], &fpscr_bits, sizeof fpscr_bits);
        mc->gregs[PPC_PT_NIP] = (unsigned long)(nip + 4u);
    } else {
        struct sigaction dfl;
        (void)memset(&dfl, 0, sizeof dfl);
        dfl.sa_handler = SIG_DFL;
        (void)sigaction(sig, &dfl, NULL);
        (void)raise(sig);
    }
}

void ff_ppc_mffs_compat_install(void) __attribute__((constructor));
void ff_ppc_mffs_compat_install(void)
{
    struct sigaction sa;
    (void)memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_sigill;
    sa.sa_flags = SA_SIGINFO;
    (void)sigemptyset(&sa.sa_mask);
    (void)sigaction(SIGILL, &sa, NULL);
}

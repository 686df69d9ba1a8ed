/*
 * startup_cortexm.c - minimal start-up for the ffcore validation firmware on Cortex-M4F /
 * Cortex-M7 (QEMU mps2-an386 / mps2-an500). Firmware code, not core code.
 *
 * Reset: enable the FPU (CPACR CP10/CP11 full access) before any floating-point
 * instruction can run, copy .data from its load address, zero .bss, run static
 * constructors, open the semihosting handles, call main() and leave through exit()
 * (newlib's rdimon _exit: semihosting SYS_EXIT, QEMU's exit status 0 or 1).
 * Every other exception stops in a loop that reports over semihosting and exits 1.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

/* Linker-script symbols (firmware/mps2-an386.ld, firmware/mps2-an500.ld). */
extern uint32_t __data_load_start__;
extern uint32_t __data_start__;
extern uint32_t __data_end__;
extern uint32_t __bss_start__;
extern uint32_t __bss_end__;
extern uint32_t __stack_top__;

extern int main(void);
extern void initialise_monitor_handles(void);
extern void __libc_init_array(void);

void ff_reset_handler(void);
void ff_fault_handler(void);
void _init(void);
void _fini(void);

/* -nostartfiles drops crti.o/crtn.o, whose _init/_fini newlib's __libc_init_array and
   __libc_fini_array call; the image has nothing to run there (the names are newlib's). */
void _init(void)
{
}

void _fini(void)
{
}

#define FF_SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)
#define FF_CPACR_CP10_CP11_FULL (0xFu << 20)

void ff_reset_handler(void)
{
    const uint32_t *src = &__data_load_start__;
    uint32_t *dst = &__data_start__;
    FF_SCB_CPACR |= FF_CPACR_CP10_CP11_FULL;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    while (dst < &__data_end__) {
        *dst = *src;
        ++dst;
        ++src;
    }
    for (dst = &__bss_start__; dst < &__bss_end__; ++dst) {
        *dst = 0u;
    }
    __libc_init_array();
    initialise_monitor_handles();
    exit(main());
}

void ff_fault_handler(void)
{
    (void)printf("firmware: unexpected exception, stopping\n");
    exit(1);
}

/* Vector table: initial stack pointer, reset, then the 14 system exceptions
   (NMI .. SysTick); no external interrupts are enabled. */
typedef void (*FfVector)(void);
__attribute__((section(".isr_vector"), used))
static const FfVector ff_vectors[16] = {
    (FfVector)(uintptr_t)&__stack_top__,
    ff_reset_handler,
    ff_fault_handler, /* NMI */
    ff_fault_handler, /* HardFault */
    ff_fault_handler, /* MemManage */
    ff_fault_handler, /* BusFault */
    ff_fault_handler, /* UsageFault */
    0, 0, 0, 0,       /* reserved */
    ff_fault_handler, /* SVCall */
    ff_fault_handler, /* DebugMonitor */
    0,                /* reserved */
    ff_fault_handler, /* PendSV */
    ff_fault_handler  /* SysTick */
};

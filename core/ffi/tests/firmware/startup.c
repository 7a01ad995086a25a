/* startup.c: reset handler and vector table of the C firmware on QEMU mps2-an386: enables the
 * FPU, copies .data, zeroes .bss, calls main, exits through semihosting with its result. */
#include <stdint.h>

#include "semihosting.h"

extern uint32_t _stack_top, _data_start, _data_end, _data_load, _bss_start, _bss_end;
int main(void);

/* The copy and clear loops stay loops (no-tree-loop-distribute-patterns: GCC would otherwise
 * turn them into memcpy/memset calls, which the link then takes from libfoaic_ffi.a's
 * compiler_builtins): the firmware's own start-up must not count as the library's flash. */
__attribute__((noreturn, optimize("no-tree-loop-distribute-patterns"))) void reset_handler(void) {
    /* CPACR: full access to CP10/CP11 (the FPU), before any floating-point instruction. */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    uint32_t *src = &_data_load;
    for (uint32_t *dst = &_data_start; dst < &_data_end;) *dst++ = *src++;
    for (uint32_t *dst = &_bss_start; dst < &_bss_end;) *dst++ = 0;
    semihosting_exit(main() == 0);
}

/* Any fault ends the run with failure. */
__attribute__((noreturn)) static void fault_handler(void) {
    semihosting_write("FAIL fault exception\n");
    semihosting_exit(false);
}

/* The Cortex-M vector table: initial stack pointer, then the exception handlers. */
typedef void (*handler_t)(void);
__attribute__((section(".vector_table"), used)) static const struct {
    uint32_t *initial_sp;
    handler_t handlers[15];
} vector_table = {
    &_stack_top,
    {reset_handler, fault_handler, fault_handler, fault_handler, fault_handler, fault_handler, 0, 0, 0, 0,
     fault_handler, fault_handler, 0, fault_handler, fault_handler},
};

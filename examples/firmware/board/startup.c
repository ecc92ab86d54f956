/* Start-up for the Cortex-M boards: the vector table, the reset handler (the FPU on, .data copied
 * from its load address, .bss zeroed, the stack painted, static constructors, main, exit) and a
 * handler that reports any fault. The symbols come from sections.ld. */

#include "board.h"
#include "mps2.h"
#include "semihosting.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern uint32_t __stack_top[];
extern void (*__preinit_array_start[])(void), (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void), (*__init_array_end[])(void);
extern void (*__fini_array_start[])(void), (*__fini_array_end[])(void);

int main(void);

/* Names this image to __cxa_atexit, which registers the destructors of static objects; crtbegin.o
 * would define it, but -nostartfiles leaves the C runtime's start files out. */
__attribute__((visibility("hidden"))) void* __dso_handle = &__dso_handle;

void reset_handler(void);
void fault_handler(void);

/* The System Control Block's Coprocessor Access Control Register (Armv7-M ARM, B3.2.20). */
#define CPACR (*(volatile uint32_t*)0xE000ED88u)

static void run_fini_array(void) {
  for (void (**f)(void) = __fini_array_end; f > __fini_array_start;) (*--f)();
}

void reset_handler(void) {
  /* The FPU first (CP10 and CP11, full access): code built for the hard-float ABI may use its
   * registers anywhere, in memcpy too. */
  CPACR |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  memcpy(__data_start, __data_load, (size_t)((char*)__data_end - (char*)__data_start));
  memset(__bss_start, 0, (size_t)((char*)__bss_end - (char*)__bss_start));
  board_stack_paint();
  mps2_start_counter();
  for (void (**f)(void) = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();
  atexit(run_fini_array);
  exit(main()); /* flushes stdio and runs the destructors, then _exit (syscalls.c) */
}

/* Every exception but reset: none is enabled, so any that comes is a fault. Reports which (IPSR:
 * 2 NMI, 3 HardFault, 4 MemManage, 5 BusFault, 6 UsageFault, ...) and exits with 100 + it. */
void fault_handler(void) {
  uint32_t number;
  __asm__ volatile("mrs %0, ipsr" : "=r"(number));
  number &= 0x1FFu;
  char message[] = "omnitraj firmware: fault, exception 000\n";
  char* digit = message + sizeof message - 3;
  for (uint32_t n = number; digit >= message + sizeof message - 5; n /= 10) *digit-- = (char)('0' + n % 10);
  semihosting_write0(message);
  semihosting_exit(100 + (int)number);
}

/* The 16 system exceptions of Armv7-M; the boards' interrupts are never enabled. At address 0,
 * where VTOR points at reset. */
__attribute__((section(".vectors"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))__stack_top, /* initial main stack pointer */
    reset_handler,
    fault_handler, fault_handler, fault_handler, fault_handler, fault_handler, /* NMI .. UsageFault */
    0, 0, 0, 0,                                                                /* reserved */
    fault_handler, fault_handler,                                              /* SVCall, DebugMonitor */
    0,                                                                         /* reserved */
    fault_handler, fault_handler,                                              /* PendSV, SysTick */
};

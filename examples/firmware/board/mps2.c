/* board.h's name and counter on the emulated MPS2 boards.
 *
 * QEMU models no cycle counter (DWT CYCCNT reads 0 on both boards), but with -icount shift=0 its
 * virtual clock advances 1 ns per instruction executed, and the 25 MHz dual timer counts that
 * clock: 40 instructions per tick. Without -icount the count follows the host's time instead. */

#include "board.h"
#include "mps2.h"

#include <stdint.h>

enum {
  INSTRUCTIONS_PER_TICK = 40,         /* 1 ns per instruction, 25 MHz */
  TIMER_ENABLE = 1u << 7,             /* free-running: from 0xFFFFFFFF down, then around */
  TIMER_32_BIT = 1u << 1,
};

static uint32_t start;

void mps2_start_counter(void) {
  MPS2_TIMER1_LOAD = 0xFFFFFFFFu;
  MPS2_TIMER1_CONTROL = TIMER_ENABLE | TIMER_32_BIT;
  start = MPS2_TIMER1_VALUE;
}

/* The timer's 32 bits of ticks go around after 2^32 ticks, 171 s of virtual time: each read that
 * finds the count below the last adds a turn, so the counter keeps growing while it is read at
 * least once a turn (the clock of syscalls.c's _gettimeofday reads it too). */
uint64_t board_counter(void) {
  static uint32_t last;
  static uint64_t turns;
  const uint32_t ticks = start - MPS2_TIMER1_VALUE;
  if (ticks < last) ++turns;
  last = ticks;
  return ((turns << 32) | ticks) * INSTRUCTIONS_PER_TICK;
}

const char* board_counter_unit(void) { return "instructions"; }

const char* board_name(void) {
  const uint32_t image = (MPS2_SCC_ID >> 4) & 0xFFFu, part = (MPS2_CPUID >> 4) & 0xFFFu;
  const int double_fpu = ((MPS2_MVFR0 >> 8) & 0xFu) != 0;
  if (image == 0x500 && part == 0xC27 && double_fpu) return "mps2-an500 (Cortex-M7, double-precision FPU)";
  if (image == 0x386 && part == 0xC24 && !double_fpu) return "mps2-an386 (Cortex-M4, single-precision FPU)";
  return "an MPS2 board of another FPGA image or core";
}

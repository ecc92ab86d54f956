#pragma once

/* What a firmware program asks of its board: a counter, heap calls, the stack's and the heap's high
 * water. Implemented for the emulated MPS2 boards (mps2.c, with startup.c and syscalls.c) and for
 * the host (host.cpp), so that one program runs on both. */

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The board, e.g. "mps2-an500 (Cortex-M7)". */
const char* board_name(void);

/* A counter that only grows, from start-up: on the MPS2 boards the instructions executed when QEMU
 * runs with -icount shift=0 (read from a 25 MHz timer, so in steps of 40), on the host nanoseconds. */
uint64_t board_counter(void);
/* What board_counter counts: "instructions" or "ns". */
const char* board_counter_unit(void);

/* Calls of malloc, calloc and realloc so far (by the program and the libraries it links). */
unsigned long board_allocations(void);

/* The most bytes the heap has taken from RAM so far (the highest break _sbrk gave); -1 where unknown. */
long board_heap_high_water(void);

/* Paints the free stack below the caller with a pattern, so that board_stack_high_water measures
 * what runs after (start-up paints it once before main). */
void board_stack_paint(void);
/* How deep the stack is at the caller and the deepest it has been since the last paint [bytes
 * below its top]; -1 where unknown. */
long board_stack_depth(void);
long board_stack_high_water(void);

#ifdef __cplusplus
}
#endif

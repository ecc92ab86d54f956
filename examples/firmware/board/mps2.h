#pragma once

/* The few registers of the MPS2 FPGA images AN386 and AN500 (and of the Cortex-M core) that the
 * boards' support reads, as QEMU models them (hw/arm/mps2.c). */

#include <stdint.h>

/* CPUID (Armv7-M ARM, B3.2.3): the core's part number in bits 15:4, 0xC24 Cortex-M4, 0xC27 Cortex-M7. */
#define MPS2_CPUID (*(volatile const uint32_t*)0xE000ED00u)
/* MVFR0 (B4.1.3): bits 11:8 nonzero where the FPU computes double precision. */
#define MPS2_MVFR0 (*(volatile const uint32_t*)0xE000EF40u)
/* The serial communication controller's ID: the FPGA image's number in bits 15:4 (0x386, 0x500). */
#define MPS2_SCC_ID (*(volatile const uint32_t*)0x4002FFFCu)
/* The CMSDK APB dual timer's first counter, clocked at 25 MHz: load, value, control. */
#define MPS2_TIMER1_LOAD (*(volatile uint32_t*)0x40002000u)
#define MPS2_TIMER1_VALUE (*(volatile const uint32_t*)0x40002004u)
#define MPS2_TIMER1_CONTROL (*(volatile uint32_t*)0x40002008u)

/* Starts the counter behind board_counter (called by the reset handler). */
void mps2_start_counter(void);

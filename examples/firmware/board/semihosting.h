#pragma once

/* Arm semihosting: requests to the debugger or emulator (QEMU's -semihosting-config enable=on)
 * made with `bkpt 0xab`, r0 the operation and r1 its argument. Without one attached, the
 * breakpoint faults: these boards are for emulation and debugging. */

#include <stddef.h>

/* Opens a file of the host; ":tt" is the console (mode 4 "w": standard output, 8 "a": standard
 * error). Returns a handle, or -1. */
int semihosting_open(const char* name, int mode);
/* Writes size bytes to a handle; returns how many were not written. */
int semihosting_write(int handle, const void* data, size_t size);
/* Writes a NUL-terminated string to the debugger's console (QEMU: standard error). */
void semihosting_write0(const char* text);
/* Ends the program with its exit status, which QEMU returns as its own. */
_Noreturn void semihosting_exit(int status);

#include "semihosting.h"

#include <stdint.h>

enum {
  SYS_OPEN = 0x01,
  SYS_WRITE0 = 0x04,
  SYS_WRITE = 0x05,
  SYS_EXIT = 0x18,
  SYS_EXIT_EXTENDED = 0x20,
  ADP_Stopped_RunTimeErrorUnknown = 0x20023,
  ADP_Stopped_ApplicationExit = 0x20026,
};

static int call(int operation, const void* argument) {
  register int r0 __asm__("r0") = operation;
  register const void* r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

int semihosting_open(const char* name, int mode) {
  size_t length = 0;
  while (name[length] != '\0') ++length;
  const uintptr_t block[3] = {(uintptr_t)name, (uintptr_t)mode, length};
  return call(SYS_OPEN, block);
}

int semihosting_write(int handle, const void* data, size_t size) {
  const uintptr_t block[3] = {(uintptr_t)handle, (uintptr_t)data, size};
  return call(SYS_WRITE, block);
}

void semihosting_write0(const char* text) { call(SYS_WRITE0, text); }

void semihosting_exit(int status) {
  /* The 32-bit SYS_EXIT carries no status, only whether the exit was normal; SYS_EXIT_EXTENDED
   * (semihosting 2.0, which QEMU implements) carries it. */
  const uintptr_t block[2] = {ADP_Stopped_ApplicationExit, (uintptr_t)status};
  call(SYS_EXIT_EXTENDED, block);
  call(SYS_EXIT, (const void*)(uintptr_t)(status == 0 ? ADP_Stopped_ApplicationExit : ADP_Stopped_RunTimeErrorUnknown));
  for (;;) {
  }
}

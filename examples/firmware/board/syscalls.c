/* newlib's system calls for a program without an operating system: output and exit through
 * semihosting, the heap between .bss and the stack (sections.ld), and board.h's measures of both. */

#include "board.h"
#include "semihosting.h"

#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/stat.h>
#include <sys/time.h>

extern char __heap_start[], __stack_limit[];
extern uint32_t __stack_top[];

/* ---- the heap: _sbrk moves the break up from __heap_start, at most to the stack's limit ---- */

static char* heap_break = __heap_start;
static char* heap_high = __heap_start;

void* _sbrk(ptrdiff_t increment) {
  if (increment > __stack_limit - heap_break || increment < __heap_start - heap_break) {
    errno = ENOMEM;
    return (void*)-1;
  }
  char* previous = heap_break;
  heap_break += increment;
  if (heap_break > heap_high) heap_high = heap_break;
  return previous;
}

long board_heap_high_water(void) { return heap_high - __heap_start; }

/* ---- heap calls, counted: the link wraps malloc, calloc and realloc (-Wl,--wrap=...) ---- */

static unsigned long allocations;

void* __real_malloc(size_t size);
void* __real_calloc(size_t count, size_t size);
void* __real_realloc(void* pointer, size_t size);

void* __wrap_malloc(size_t size) {
  ++allocations;
  return __real_malloc(size);
}
void* __wrap_calloc(size_t count, size_t size) {
  ++allocations;
  return __real_calloc(count, size);
}
void* __wrap_realloc(void* pointer, size_t size) {
  ++allocations;
  return __real_realloc(pointer, size);
}

unsigned long board_allocations(void) { return allocations; }

/* ---- the stack: painted below the stack pointer, measured down to the deepest word changed ---- */

enum { STACK_PAINT = 0x5AC3A5C3u };

static uint32_t* stack_pointer(void) {
  uint32_t* sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

void board_stack_paint(void) {
  /* Word by word through a volatile pointer: a memset (which the compiler could make of a plain
   * loop) would paint over its own frame. */
  for (volatile uint32_t* p = (uint32_t*)__stack_limit; p < (volatile uint32_t*)stack_pointer(); ++p) *p = STACK_PAINT;
}

long board_stack_depth(void) { return (char*)__stack_top - (char*)stack_pointer(); }

long board_stack_high_water(void) {
  const uint32_t* p = (const uint32_t*)__stack_limit;
  while (p < __stack_top && *p == STACK_PAINT) ++p;
  return (char*)__stack_top - (char*)p;
}

/* ---- files: standard output and error go to the console, there is nothing else ---- */

int _write(int fd, const char* data, int size) {
  static int console[3] = {-1, -1, -1};
  if (fd != 1 && fd != 2) {
    errno = EBADF;
    return -1;
  }
  if (console[fd] < 0) console[fd] = semihosting_open(":tt", fd == 1 ? 4 : 8);
  return size - semihosting_write(console[fd], data, (size_t)size);
}

int _read(int fd, char* data, int size) {
  (void)fd, (void)data, (void)size;
  return 0; /* no input: at its end */
}

int _close(int fd) {
  (void)fd;
  errno = EBADF;
  return -1;
}

int _lseek(int fd, int offset, int whence) {
  (void)fd, (void)offset, (void)whence;
  errno = ESPIPE;
  return -1;
}

int _fstat(int fd, struct stat* status) {
  (void)fd;
  status->st_mode = S_IFCHR; /* a terminal: newlib buffers its lines */
  return 0;
}

int _isatty(int fd) { return fd >= 0 && fd <= 2; }

/* ---- the clock: time since start-up, from the board's counter ---- */

/* libstdc++'s std::chrono::steady_clock (and system_clock) read gettimeofday on newlib, and the
 * planning layer measures its deadlines (Options::max_time) with steady_clock. The board has no
 * calendar: this is the time since start-up, from the 25 MHz timer behind board_counter, which
 * adds 40 a tick and so counts nanoseconds of the board's time (with QEMU's -icount shift=0 one
 * per instruction, the count board_counter reports). */
int _gettimeofday(struct timeval* time, void* zone) {
  (void)zone;
  const uint64_t ns = board_counter();
  time->tv_sec = (time_t)(ns / 1000000000u);
  time->tv_usec = (suseconds_t)(ns % 1000000000u / 1000u);
  return 0;
}

/* ---- the process: one, which ends through semihosting ---- */

_Noreturn void _exit(int status) { semihosting_exit(status); }

int _kill(int pid, int signal) {
  (void)pid;
  _exit(128 + signal); /* abort() raises SIGABRT: end as a shell reports a signal */
}

int _getpid(void) { return 1; }

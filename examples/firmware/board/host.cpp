// board.h on the host (glibc), so that a firmware program also runs natively: the counter is the
// steady clock in nanoseconds, heap calls are counted by a malloc that forwards to glibc's, and the
// heap and the stack are not measured.

#include "board.h"

#include <chrono>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
}

namespace {
unsigned long allocations = 0;  // constant-initialized: counts from the loader's first call
const auto start = std::chrono::steady_clock::now();
}  // namespace

// Defined in the executable, these interpose on every library's calls (libstdc++'s operator new too).
extern "C" void* malloc(std::size_t size) {
  ++allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  ++allocations;
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  ++allocations;
  return __libc_realloc(pointer, size);
}

const char* board_name() { return "host"; }

uint64_t board_counter() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count());
}

const char* board_counter_unit() { return "ns"; }

unsigned long board_allocations() { return allocations; }

long board_heap_high_water() { return -1; }

void board_stack_paint() {}

long board_stack_depth() { return -1; }

long board_stack_high_water() { return -1; }

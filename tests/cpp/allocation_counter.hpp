#pragma once

// Counts heap calls, for the tests of the library's no-allocation promises. Include it in one
// translation unit of an executable: it replaces malloc, calloc, realloc, free, the aligned allocators and every global
// operator new / delete with counting versions that forward to glibc (__libc_malloc, ...). The
// library is linked statically, and the executable's definitions interpose on every shared library
// too, so any allocation anywhere in the process during a measured region is counted. Controls
// show the counter sees allocations made inside the library, so a zero is not a blind spot.

// Eigen first: its headers declare the aligned allocators (mm_malloc.h) that this file defines.
#include <Eigen/Core>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(__SANITIZE_MEMORY__)
#define OMNITRAJ_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define OMNITRAJ_SANITIZED 1
#endif
#endif

namespace {
// Constant-initialized, so they work before main and in the loader's first allocations.
std::atomic<long> allocations{0};
std::atomic<long> frees{0};
std::atomic<bool> measuring{false};
}  // namespace

// Called for every heap call inside a measured region: to see who allocates, run
//   gdb -ex 'break omnitraj_test_heap_call_in_region' -ex run -ex bt test_allocations
extern "C" __attribute__((noinline)) void omnitraj_test_heap_call_in_region() { asm volatile(""); }

namespace {
void counted(std::atomic<long>& counter) {
  counter.fetch_add(1, std::memory_order_relaxed);
  if (measuring.load(std::memory_order_relaxed)) omnitraj_test_heap_call_in_region();
}
}  // namespace

#ifndef OMNITRAJ_SANITIZED
// ---- the counting allocator (glibc) ----
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) {
  counted(allocations);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  counted(allocations);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  counted(allocations);
  return __libc_realloc(pointer, size);
}
void free(void* pointer) {
  if (pointer != nullptr) counted(frees);
  __libc_free(pointer);
}
void* memalign(std::size_t alignment, std::size_t size) {
  counted(allocations);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) { return memalign(alignment, size); }
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* pointer = memalign(alignment, size);
  if (pointer == nullptr) return ENOMEM;
  *out = pointer;
  return 0;
}
}  // extern "C"

// operator new goes through the counting malloc (counted once there); std::align_val_t through memalign.
namespace {
void* allocate(std::size_t size) {
  void* pointer = malloc(size == 0 ? 1 : size);
  if (pointer == nullptr) throw std::bad_alloc();
  return pointer;
}
void* allocate(std::size_t size, std::align_val_t alignment) {
  void* pointer = memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
  if (pointer == nullptr) throw std::bad_alloc();
  return pointer;
}
}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return malloc(size == 0 ? 1 : size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return malloc(size == 0 ? 1 : size); }
void* operator new(std::size_t size, std::align_val_t alignment) { return allocate(size, alignment); }
void* operator new[](std::size_t size, std::align_val_t alignment) { return allocate(size, alignment); }
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
}
void operator delete(void* pointer) noexcept { free(pointer); }
void operator delete[](void* pointer) noexcept { free(pointer); }
void operator delete(void* pointer, std::size_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::size_t) noexcept { free(pointer); }
void operator delete(void* pointer, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete[](void* pointer, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete(void* pointer, std::align_val_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::align_val_t) noexcept { free(pointer); }
void operator delete(void* pointer, std::size_t, std::align_val_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::size_t, std::align_val_t) noexcept { free(pointer); }
void operator delete(void* pointer, std::align_val_t, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete[](void* pointer, std::align_val_t, const std::nothrow_t&) noexcept { free(pointer); }
#endif  // OMNITRAJ_SANITIZED

namespace {

// Heap calls made from construction to stop(). Nothing in between may print: stdio allocates its
// buffer on first use.
class Count {
 public:
  Count() : allocations_(allocations.load()), frees_(frees.load()) { measuring = true; }
  ~Count() { stop(); }
  void stop() {
    if (!measuring.exchange(false)) return;
    allocations_ = allocations.load() - allocations_;
    frees_ = frees.load() - frees_;
  }
  long allocations_made() {
    stop();
    return allocations_;
  }
  long frees_made() {
    stop();
    return frees_;
  }

 private:
  long allocations_, frees_;
};

// Keeps results alive so no evaluation can be optimized away.
volatile double sink = 0.0;

bool report_region(const char* what, Count& count, long calls) {
  const long a = count.allocations_made(), f = count.frees_made();
  std::printf("  %-58s %8ld calls: %ld allocations, %ld frees\n", what, calls, a, f);
  return a == 0 && f == 0;
}

// Why this build cannot count (a sanitizer or valgrind owns the allocator), or nullptr.
inline const char* counting_unavailable() {
#ifdef OMNITRAJ_SANITIZED
  return "a sanitizer owns malloc in this build";
#else
  // Valgrind preloads its own allocator and redirects part of this file's to it: the counts would
  // be partial (the controls fail) and memcheck reports mismatched new / free.
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload != nullptr && std::strstr(preload, "vgpreload") != nullptr)
    return "valgrind replaces the allocator this test counts with";
  return nullptr;
#endif
}

}  // namespace

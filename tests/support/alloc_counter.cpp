#include "support/alloc_counter.hpp"

#include <cerrno>
#include <cstdlib>
#include <malloc.h>

// The C allocator itself is replaced for the whole test program, not only operator new: Eigen
// (dynamic matrices, aligned_malloc), C libraries and libstdc++'s operator new all end in
// malloc/calloc/realloc/memalign, so counting there sees every heap operation. The replacements
// forward to glibc's own implementations (__libc_*), which glibc provides for exactly this.
// A program that links this object replaces malloc; the counts are per thread and only taken
// while an AllocationCounter is alive (thread_local of trivial type: static TLS, no allocation).
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {
thread_local bool g_counting = false;
thread_local std::size_t g_allocations = 0;
thread_local std::size_t g_frees = 0;

}  // namespace

// Called on every counted operation: `break teleomap_test_heap_operation` in gdb shows who.
extern "C" __attribute__((noinline)) void teleomap_test_heap_operation() { asm volatile(""); }

namespace {
inline void countAllocation() {
  if (g_counting) {
    ++g_allocations;
    teleomap_test_heap_operation();
  }
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) noexcept {
  countAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  countAllocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  countAllocation();
  return __libc_realloc(p, size);
}
void free(void* p) noexcept {
  if (p != nullptr && g_counting) {
    ++g_frees;
    teleomap_test_heap_operation();
  }
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  countAllocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  countAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  countAllocation();
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}

namespace teleomap::test {
AllocationCounter::AllocationCounter() {
  g_allocations = 0;
  g_frees = 0;
  g_counting = true;
}
AllocationCounter::~AllocationCounter() { g_counting = false; }
std::size_t AllocationCounter::count() const { return g_allocations + g_frees; }
std::size_t AllocationCounter::allocations() const { return g_allocations; }
std::size_t AllocationCounter::frees() const { return g_frees; }
}  // namespace teleomap::test

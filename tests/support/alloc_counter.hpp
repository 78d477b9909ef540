#pragma once
// Counts heap operations made by this thread while an AllocationCounter is alive: every
// malloc, calloc, realloc, memalign / aligned_alloc / posix_memalign and free, whoever calls
// them (operator new, Eigen, C libraries), by replacing the C allocator for the whole test
// program (alloc_counter.cpp). Used to prove that the hot paths (forward kinematics, the mapper,
// the safety filter, one control cycle) never touch the heap. To find a counted operation, run
// the test in gdb with `break teleomap_test_heap_operation` and look at the backtrace.
#include <cstddef>

namespace teleomap::test {

class AllocationCounter {
 public:
  AllocationCounter();   // starts counting (from zero)
  ~AllocationCounter();  // stops counting
  /// Heap operations so far: allocations() + frees(). 0 = the scope never touched the heap.
  std::size_t count() const;
  std::size_t allocations() const;  // malloc, calloc, realloc, the aligned variants
  std::size_t frees() const;        // free of a non-null pointer
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
};

}  // namespace teleomap::test

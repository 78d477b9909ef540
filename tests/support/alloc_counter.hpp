#pragma once
// Counts heap allocations made by this thread between start and stop, by replacing the global
// operator new for the whole test program (alloc_counter.cpp). Used to prove that the hot paths
// (forward kinematics, one control cycle) never allocate.
#include <cstddef>

namespace teleomap::test {

class AllocationCounter {
 public:
  AllocationCounter();   // starts counting
  ~AllocationCounter();  // stops counting
  std::size_t count() const;
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
};

}  // namespace teleomap::test

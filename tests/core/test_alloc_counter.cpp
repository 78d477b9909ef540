// The allocation counter used by every "allocates nothing" test must see what those tests are
// about: Eigen's dynamic matrices (malloc, not operator new), C allocations, frees.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <thread>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "support/alloc_counter.hpp"

namespace {

// Keep the compiler from removing an allocation whose memory is never used.
void escape(const void* p) { asm volatile("" : : "g"(p) : "memory"); }

TEST(AllocationCounter, SeesEigenMallocAndFree) {
  teleomap::test::AllocationCounter counter;
  {
    Eigen::VectorXd v = Eigen::VectorXd::Constant(64, 1.0);
    escape(v.data());
  }
  EXPECT_GE(counter.allocations(), 1u);
  EXPECT_GE(counter.frees(), 1u);
}

TEST(AllocationCounter, SeesEveryCAllocator) {
  teleomap::test::AllocationCounter counter;
  void* a = std::malloc(32);
  escape(a);
  void* b = std::calloc(4, 8);
  escape(b);
  a = std::realloc(a, 4096);
  escape(a);
  void* c = nullptr;
  ASSERT_EQ(posix_memalign(&c, 64, 128), 0);
  escape(c);
  void* d = std::aligned_alloc(64, 128);
  escape(d);
  EXPECT_EQ(counter.allocations(), 5u);
  std::free(a);
  std::free(b);
  std::free(c);
  std::free(d);
  std::free(nullptr);  // not a heap operation
  EXPECT_EQ(counter.frees(), 4u);
  EXPECT_EQ(counter.count(), 9u);
}

TEST(AllocationCounter, SeesOperatorNewAndContainers) {
  teleomap::test::AllocationCounter counter;
  auto p = std::make_unique<int[]>(100);
  escape(p.get());
  std::vector<double> v(100, 1.0);
  escape(v.data());
  std::string s(100, 'x');
  escape(s.data());
  EXPECT_GE(counter.allocations(), 3u);
}

TEST(AllocationCounter, CountsOnlyWhileArmed) {
  std::vector<double> before(100, 1.0);
  {
    teleomap::test::AllocationCounter counter;
    EXPECT_EQ(counter.count(), 0u);
    double sum = 0;
    for (double x : before) sum += x;
    EXPECT_EQ(sum, 100.0);
    EXPECT_EQ(counter.count(), 0u);
  }
  Eigen::VectorXd after = Eigen::VectorXd::Ones(100);
  escape(after.data());
  teleomap::test::AllocationCounter again;  // a new counter starts from zero
  EXPECT_EQ(again.count(), 0u);
}

// Per thread: another thread's allocations (the logger, the viewer) are not the hot path's.
TEST(AllocationCounter, CountsOnlyThisThread) {
  std::atomic<int> phase{0};
  std::thread other([&] {
    while (phase.load() == 0) std::this_thread::yield();
    std::vector<double> v(1000, 1.0);
    escape(v.data());
    phase = 2;
  });
  std::size_t seen = 0;
  {
    teleomap::test::AllocationCounter counter;
    phase = 1;
    while (phase.load() != 2) std::this_thread::yield();
    seen = counter.count();
  }
  other.join();
  EXPECT_EQ(seen, 0u);
}

}  // namespace

// main() of every test program: GoogleTest plus `--count N`, the number of random cases the
// property tests run (default per test; also $TELEOMAP_TEST_COUNT), and `--seed S`.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace teleomap::test {
int g_count_override = 0;
unsigned long long g_seed_override = 0;
bool g_seed_given = false;
}  // namespace teleomap::test

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* flag) -> const char* {
      const size_t n = std::strlen(flag);
      if (arg.compare(0, n, flag) == 0 && arg.size() > n && arg[n] == '=') return argv[i] + n + 1;
      if (arg == flag && i + 1 < argc) return argv[++i];
      return nullptr;
    };
    if (const char* v = value("--count")) {
      teleomap::test::g_count_override = std::atoi(v);
    } else if (const char* s = value("--seed")) {
      teleomap::test::g_seed_override = std::strtoull(s, nullptr, 10);
      teleomap::test::g_seed_given = true;
    }
  }
  return RUN_ALL_TESTS();
}

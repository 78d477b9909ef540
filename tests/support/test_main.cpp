// main() of every test program: GoogleTest plus `--count N`, the number of random cases the
// property tests run (default per test; also $TELEOMAP_TEST_COUNT), and `--seed S`.
#include <gtest/gtest.h>

#include <cstdio>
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
    // Strict: "--count 0", "--count -3" or "--count x" would otherwise fall back to the default
    // silently, and a typo would pass a run that checked something other than what was asked.
    if (const char* v = value("--count")) {
      char* end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (end == v || *end != '\0' || n < 1 || n > 1000000000) {
        std::fprintf(stderr, "--count: '%s' is not a whole number of cases >= 1\n", v);
        return 2;
      }
      teleomap::test::g_count_override = static_cast<int>(n);
    } else if (const char* s = value("--seed")) {
      char* end = nullptr;
      teleomap::test::g_seed_override = std::strtoull(s, &end, 10);
      if (end == s || *end != '\0' || *s == '-') {
        std::fprintf(stderr, "--seed: '%s' is not a whole number >= 0\n", s);
        return 2;
      }
      teleomap::test::g_seed_given = true;
    }
  }
  return RUN_ALL_TESTS();
}

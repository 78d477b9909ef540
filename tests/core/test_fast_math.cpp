#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "support/kdl_oracle.hpp"
#include "teleomap/core/fast_math.hpp"

namespace {

TEST(FastMath, SincosMatchesLibmWithinTwoUlpScale) {
  std::mt19937_64 rng(teleomap::test::testSeed(3));
  const int n = teleomap::test::testCount(200000);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    const double range = (i % 3 == 0) ? 4.0 : (i % 3 == 1 ? 50.0 : 2e5);
    const double x = std::uniform_real_distribution<double>(-range, range)(rng);
    double s = 0, c = 0;
    teleomap::math::sincos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(FastMath, SpecialValues) {
  double s = 0, c = 0;
  teleomap::math::sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  teleomap::math::sincos(M_PI / 2, s, c);
  EXPECT_NEAR(s, 1.0, 1e-16);
  EXPECT_NEAR(c, std::cos(M_PI / 2), 1e-16);
  teleomap::math::sincos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace

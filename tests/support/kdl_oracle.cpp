#include "support/kdl_oracle.hpp"
#include "support/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace teleomap::test {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Eigen::VectorXd randomConfiguration(const kinematics::Model& model, std::mt19937_64& rng) {
  const Eigen::VectorXd lo = model.lowerLimits();
  const Eigen::VectorXd hi = model.upperLimits();
  Eigen::VectorXd q(model.nq());
  for (int k = 0; k < model.nq(); ++k) {
    const double a = std::isfinite(lo[k]) ? lo[k] : -M_PI;
    const double b = std::isfinite(hi[k]) ? hi[k] : M_PI;
    q[k] = std::uniform_real_distribution<double>(a, b)(rng);
  }
  return q;
}

extern int g_count_override;
extern unsigned long long g_seed_override;
extern bool g_seed_given;

int testCount(int fallback) {
  if (g_count_override > 0) return g_count_override;
  if (const char* env = std::getenv("TELEOMAP_TEST_COUNT"); env != nullptr && *env != '\0') {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  return fallback;
}

unsigned long long testSeed(unsigned long long fallback) {
  return g_seed_given ? g_seed_override : fallback;
}

std::string dataPath(const std::string& relative) {
  return teleomap::test::testDataDir() + "/" + relative;
}

}  // namespace teleomap::test

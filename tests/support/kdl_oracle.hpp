#pragma once
// Orocos KDL as an independent oracle: the chain is built from urdfdom's parse of the same URDF
// text (support/urdf_kdl.hpp, as kdl_parser builds it), without any of teleomap's own model code.
#include <Eigen/Core>
#include <random>
#include <string>

#include "support/urdf_kdl.hpp"
#include "teleomap/kinematics/model.hpp"

namespace teleomap::test {

std::string readFile(const std::string& path);

/// A uniformly random configuration inside the model's limits (+-pi for unlimited joints).
Eigen::VectorXd randomConfiguration(const kinematics::Model& model, std::mt19937_64& rng);

/// Count of random cases for property tests: `--count N` on the test program's command line,
/// else $TELEOMAP_TEST_COUNT, else `fallback`. A test runs exactly this many cases: never scale
/// the result (pass the scaled default as `fallback` instead), or `--count N` stops meaning N.
int testCount(int fallback);
/// Seed of the random cases: `--seed S` on the command line, else the test's fixed `fallback`.
unsigned long long testSeed(unsigned long long fallback);

/// Path of a built-in data file (data/...).
std::string dataPath(const std::string& relative);

}  // namespace teleomap::test

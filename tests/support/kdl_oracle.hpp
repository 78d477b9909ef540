#pragma once
// Orocos KDL as an independent oracle: the chain is built by kdl_parser from the same URDF text,
// without any of teleomap's own parsing.
#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <random>
#include <string>

#include "teleomap/kinematics/model.hpp"

namespace teleomap::test {

std::string readFile(const std::string& path);

/// The KDL chain between two links of a URDF, through kdl_parser.
KDL::Chain kdlChainFromUrdf(const std::string& urdf_xml, const std::string& base,
                            const std::string& tip);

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

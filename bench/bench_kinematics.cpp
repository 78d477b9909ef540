// Forward kinematics, and FK plus the Jacobian of every link, teleomap against Orocos KDL on the
// same chain (KDL's chain built from urdfdom's parse of the same URDF, tests/support/urdf_kdl), same configurations, same run.
#include <benchmark/benchmark.h>

#include <fstream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>
#include <sstream>

#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "support/urdf_kdl.hpp"

namespace tk = teleomap::kinematics;

namespace {

struct Setup {
  std::string file, base, tip;
  tk::Model model;
  KDL::Chain chain;
  std::vector<Eigen::VectorXd> qs;
  std::vector<KDL::JntArray> qk;
};

Setup makeSetup(const std::string& name, const std::string& base, const std::string& tip) {
  Setup s;
  s.file = std::string(TELEOMAP_BENCH_DATA_DIR) + "/robots/" + name + ".urdf";
  std::ifstream in(s.file);
  std::stringstream ss;
  ss << in.rdbuf();
  s.model = tk::loadUrdfModelFromString(ss.str(), s.file, {base, tip, 1.0});
  s.chain = teleomap::test::kdlChainFromUrdf(ss.str(), base, tip);
  std::mt19937_64 rng(42);
  const Eigen::VectorXd lo = s.model.lowerLimits(), hi = s.model.upperLimits();
  for (int i = 0; i < 256; ++i) {
    Eigen::VectorXd q(s.model.nq());
    KDL::JntArray k(s.chain.getNrOfJoints());
    for (int j = 0; j < s.model.nq(); ++j) {
      q[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
      k(static_cast<unsigned>(j)) = q[j];
    }
    s.qs.push_back(q);
    s.qk.push_back(k);
  }
  return s;
}

void fkOurs(benchmark::State& state, const Setup* s) {
  tk::Data data(s->model);
  size_t i = 0;
  for (auto _ : state) {
    tk::forwardKinematics(s->model, data, s->qs[i++ & 255]);
    benchmark::DoNotOptimize(data.link_pose.back().p.data());
    benchmark::ClobberMemory();
  }
}

void fkKdl(benchmark::State& state, const Setup* s) {
  KDL::ChainFkSolverPos_recursive fk(s->chain);
  KDL::Frame f;
  size_t i = 0;
  for (auto _ : state) {
    fk.JntToCart(s->qk[i++ & 255], f);
    benchmark::DoNotOptimize(f.p.data);
    benchmark::ClobberMemory();
  }
}

void fkJacOurs(benchmark::State& state, const Setup* s) {
  tk::Data data(s->model);
  size_t i = 0;
  for (auto _ : state) {
    tk::forwardKinematicsAndJacobians(s->model, data, s->qs[i++ & 255]);
    benchmark::DoNotOptimize(data.link_jacobian.back().data());
    benchmark::ClobberMemory();
  }
}

// KDL's way to the same result: the tip frame and one ChainJntToJacSolver call per link.
void fkJacKdl(benchmark::State& state, const Setup* s) {
  KDL::ChainFkSolverPos_recursive fk(s->chain);
  KDL::ChainJntToJacSolver jac(s->chain);
  std::vector<KDL::Jacobian> jacs(s->chain.getNrOfSegments() + 1, KDL::Jacobian(s->chain.getNrOfJoints()));
  KDL::Frame f;
  size_t i = 0;
  for (auto _ : state) {
    const KDL::JntArray& q = s->qk[i++ & 255];
    fk.JntToCart(q, f);
    for (unsigned l = 1; l <= s->chain.getNrOfSegments(); ++l) jac.JntToJac(q, jacs[l], static_cast<int>(l));
    benchmark::DoNotOptimize(jacs.back().data.data());
    benchmark::ClobberMemory();
  }
}

const Setup& setup(const std::string& name) {
  static std::map<std::string, Setup> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  if (name == "lingxi5") return cache[name] = makeSetup(name, "base_link", "tool_link");
  if (name == "human_right_arm") return cache[name] = makeSetup(name, "shoulder", "palm");
  return cache[name] = makeSetup(name, "base_link", "tool0");
}

const int registered = [] {
  for (const std::string name : {"lingxi5", "human_right_arm", "ur5"}) {
    const Setup* s = &setup(name);
    benchmark::RegisterBenchmark(("fk/" + name + "/teleomap").c_str(), fkOurs, s);
    benchmark::RegisterBenchmark(("fk/" + name + "/kdl").c_str(), fkKdl, s);
    benchmark::RegisterBenchmark(("fk_all_link_jacobians/" + name + "/teleomap").c_str(), fkJacOurs, s);
    benchmark::RegisterBenchmark(("fk_all_link_jacobians/" + name + "/kdl").c_str(), fkJacKdl, s);
  }
  return 0;
}();

}  // namespace

// One control cycle on the same frames: the joint-group mapper (human FK for the elbow
// condition, Table 1, habitual clamp, position and velocity limits) against the Cartesian
// forward-inverse baseline (human FK, scaling, KDL IK warm-started from the last solution, the
// same limits). Names "cycle/<motion>/teleomap" and "cycle/<motion>/kdl_nrjl|kdl_lma": bench_main
// prints the ratios. "synth_vs_table1/<motion>/...": the synthesized default table against Table 1.
#include <benchmark/benchmark.h>

#include "mapping_fixture.hpp"

#include "teleomap/human/human_arm.hpp"
#include "teleomap/human/synthetic_motion.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/cartesian_baseline.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;

namespace {

using Fixture = teleomap::bench::MappingFixture;

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

const teleomap::human::MotionClip& clip(const std::string& name) {
  static const auto ww = teleomap::human::makeSyntheticMotion("wrist_wrestling");
  static const auto kite = teleomap::human::makeSyntheticMotion("kite");
  return name == "kite" ? kite : ww;
}

void mapperCycle(benchmark::State& state, const std::string& motion, bool synthesized) {
  const Fixture& f = fixture();
  const auto& c = clip(motion);
  tmap::JointGroupMapper m(synthesized ? f.synth : f.table, f.master, f.slave, &f.habitual);
  const Eigen::VectorXd start = m.update(c.q[0], 0.01).mapped;
  m.engage(start);
  size_t i = 0;
  for (auto _ : state) {
    const tmap::MapResult r = m.update(c.q[i], 0.01);
    benchmark::DoNotOptimize(r.target.data());
    if (++i == c.size()) i = 0;
  }
}

// A real recording (CMU 13_26, the fastest waving of the repository: the Lingxi's command lags the
// target on most frames, so the tool-direction correction runs) through the shipped default (the
// synthesized table, the tool-direction limiter) against Table 1 with the joint-step limiter, the
// paper's cycle (issue 21: within 5x). Counter: the share of frames whose command lagged.
void recordingCycle(benchmark::State& state, bool shipped) {
  const Fixture& f = fixture();
  static const auto clip = teleomap::io::loadMotion(std::string(TELEOMAP_BENCH_DATA_DIR) + "/mocap/cmu_13_26_direct_traffic_wave.bvh");
  tmap::MapperOptions o;
  if (!shipped) o.limiter = tmap::Limiter::FollowJoint;
  tmap::JointGroupMapper m(shipped ? f.synth : f.table, f.master, f.slave, &f.habitual, o);
  const Eigen::VectorXd start = m.update(clip.q[0], 0.01).mapped;
  m.engage(start);
  size_t i = 0;
  long lagging = 0, frames = 0;
  for (auto _ : state) {
    const tmap::MapResult r = m.update(clip.q[i], 1.0 / clip.rate);
    lagging += r.status.has(tmap::kVelocityLimited);
    ++frames;
    benchmark::DoNotOptimize(r.target.data());
    if (++i == clip.size()) i = 0;
  }
  state.counters["velocity_limited_share"] = static_cast<double>(lagging) / static_cast<double>(std::max(1L, frames));
}

void baselineCycle(benchmark::State& state, const std::string& motion, tmap::IkSolver solver) {
  const Fixture& f = fixture();
  const auto& c = clip(motion);
  tmap::BaselineOptions opt;
  opt.solver = solver;
  tmap::CartesianBaseline b(f.master, f.slave, opt);
  b.initialize(c.q[0]);
  size_t i = 0;
  for (auto _ : state) {
    const tmap::BaselineResult r = b.update(c.q[i], 0.01);
    benchmark::DoNotOptimize(r.target.data());
    if (++i == c.size()) i = 0;
  }
  state.counters["ik_failure_rate"] = static_cast<double>(b.failures()) / static_cast<double>(std::max(1L, b.frames()));
}

}  // namespace

BENCHMARK_CAPTURE(mapperCycle, "wrist_wrestling", std::string("wrist_wrestling"), false)->Name("cycle/wrist_wrestling/teleomap");
BENCHMARK_CAPTURE(baselineCycle, "ww_nrjl", std::string("wrist_wrestling"), tmap::IkSolver::NrJl)->Name("cycle/wrist_wrestling/kdl_nrjl");
BENCHMARK_CAPTURE(baselineCycle, "ww_lma", std::string("wrist_wrestling"), tmap::IkSolver::Lma)->Name("cycle/wrist_wrestling/kdl_lma");
BENCHMARK_CAPTURE(mapperCycle, "kite", std::string("kite"), false)->Name("cycle/kite/teleomap");
// The synthesized default table (~90 rows, no condition) against Table 1 (11 rows, the elbow
// condition's FK): the ratio is Table 1's time over the synthesized table's (issue 11: >= 1/1.5).
BENCHMARK_CAPTURE(mapperCycle, "ww_synth", std::string("wrist_wrestling"), true)->Name("synth_vs_table1/wrist_wrestling/teleomap");
BENCHMARK_CAPTURE(mapperCycle, "ww_table1", std::string("wrist_wrestling"), false)->Name("synth_vs_table1/wrist_wrestling/table1");
BENCHMARK_CAPTURE(mapperCycle, "kite_synth", std::string("kite"), true)->Name("synth_vs_table1/kite/teleomap");
BENCHMARK_CAPTURE(mapperCycle, "kite_table1", std::string("kite"), false)->Name("synth_vs_table1/kite/table1");
BENCHMARK_CAPTURE(recordingCycle, "shipped", true)->Name("recording_vs_table1/cmu_13_26/teleomap");
BENCHMARK_CAPTURE(recordingCycle, "table1", false)->Name("recording_vs_table1/cmu_13_26/table1_joint_step");
BENCHMARK_CAPTURE(baselineCycle, "kite_nrjl", std::string("kite"), tmap::IkSolver::NrJl)->Name("cycle/kite/kdl_nrjl");
BENCHMARK_CAPTURE(baselineCycle, "kite_lma", std::string("kite"), tmap::IkSolver::Lma)->Name("cycle/kite/kdl_lma");

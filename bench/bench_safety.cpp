// One safety cycle with the paper's rig (125 sensors x 5 rays = 625 rays; and the designed rig) against the built-in
// kitchen scene (ten primitives: 3 planes, 3 boxes, 3 capsules, 1 sphere): simulated readings by
// ray casting, then the safety filter (FK, Eq. 2 terms of the sensors in the caution zone, Eq. 3,
// limits, alarms). The slave follows the kite motion through the Table 1 mapper, so the poses
// are those of a real run (which stays clear of the kitchen), and a joint-space sweep in front of
// the robot over the table, cup, bottle and towards the front wall (sensors inside the caution
// zone most of the time). In the same run: the mapping cycle alone, and mapping
// plus safety (the whole per-cycle pipeline without I/O). Peers: the uniform scale (MoveIt Servo
// way) on the same cycle. Target: under 5 us per safety cycle; no allocation (tested in
// tests/safety/test_safety_units.cpp, ACycleWithRayCastingAllocatesNothing).
#include <benchmark/benchmark.h>

#include "mapping_fixture.hpp"

#include "teleomap/human/human_arm.hpp"
#include "teleomap/human/synthetic_motion.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
namespace tmap = teleomap::mapping;

namespace {

struct Fixture : teleomap::bench::MappingFixture {
  teleomap::human::MotionClip kite = teleomap::human::makeSyntheticMotion("kite");
  tsim::Scene scene = tsim::loadScene("kitchen");
  ts::SensorRig rig = ts::makeSensorRig(slave);  // the paper's layout
  ts::SensorRig designed = ts::makeSensorRig(slave, ts::designedRigConfig());  // the default of sim/serve
  std::vector<Eigen::VectorXd> targets;  // the mapped kite, one per frame
  std::vector<Eigen::VectorXd> near;     // a joint-space sweep over the table, cup and bottle
  Fixture() {
    for (int k = 0; k < 2000; ++k) {
      const double t = 0.01 * k;
      Eigen::VectorXd q(slave.nq());
      q << 0.5 * std::sin(0.9 * t), -0.35 + 0.2 * std::sin(0.7 * t), 0.5 + 0.4 * std::sin(0.5 * t),
          0.3 * std::sin(1.1 * t), 0.0;
      near.push_back(q);
    }
    tmap::JointGroupMapper m(table, master, slave, &habitual);
    m.engage(m.update(kite.q[0], 0.01).mapped);
    for (const auto& q : kite.q) targets.push_back(m.update(q, 0.01).target);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void safetyCycle(benchmark::State& state, ts::JointSelection selection, bool cast, bool filter,
                 bool near_obstacles, bool designed_rig = false) {
  const Fixture& f = fixture();
  const ts::SensorRig& rig = designed_rig ? f.designed : f.rig;
  const std::vector<Eigen::VectorXd>& targets = near_obstacles ? f.near : f.targets;
  ts::SafetyConfig cfg;
  cfg.selection = selection;
  ts::SafetyFilter sf(f.slave, rig, cfg);
  tsim::ProximitySimulator prox(f.slave, rig);
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  Eigen::VectorXd q = targets[0];
  sf.reset(q);
  prox.read(q, f.scene, 0.0, readings);
  size_t i = 0;
  long near = 0, cycles = 0;
  for (auto _ : state) {
    if (cast) prox.read(q, f.scene, 0.0, readings);
    if (filter) {
      const ts::SafetyResult& r = sf.update(q, targets[i], readings, 0.01);
      q = r.command;
      near += r.status != ts::SafetyStatus::Free;
      benchmark::DoNotOptimize(r.command.data());
    } else {
      q = targets[i];
      benchmark::DoNotOptimize(readings.data());
    }
    ++cycles;
    if (++i == targets.size()) {
      i = 0;
      q = targets[0];
      sf.reset(q);
    }
  }
  state.counters["rays"] = rig.numRays();
  state.counters["not_free_share"] = static_cast<double>(near) / static_cast<double>(std::max(1L, cycles));
}

void pipelineCycle(benchmark::State& state, bool with_safety) {
  const Fixture& f = fixture();
  tmap::JointGroupMapper m(f.table, f.master, f.slave, &f.habitual);
  m.engage(m.update(f.kite.q[0], 0.01).mapped);
  ts::SafetyFilter sf(f.slave, f.rig);
  tsim::ProximitySimulator prox(f.slave, f.rig);
  std::vector<ts::Reading> readings(static_cast<size_t>(f.rig.numSensors()));
  Eigen::VectorXd q = f.targets[0];
  sf.reset(q);
  size_t i = 0;
  for (auto _ : state) {
    const tmap::MapResult mr = m.update(f.kite.q[i], 0.01);
    if (with_safety) {
      prox.read(q, f.scene, 0.0, readings);
      q = sf.update(q, mr.target, readings, 0.01).command;
    }
    benchmark::DoNotOptimize(mr.target.data());
    if (++i == f.kite.size()) i = 0;
  }
}

}  // namespace

BENCHMARK_CAPTURE(safetyCycle, "kite", ts::JointSelection::Jacobian, true, true, false)->Name("safety/cycle_kite/teleomap");
BENCHMARK_CAPTURE(safetyCycle, "kite_uniform", ts::JointSelection::Uniform, true, true, false)->Name("safety/cycle_kite/uniform");
BENCHMARK_CAPTURE(safetyCycle, "near", ts::JointSelection::Jacobian, true, true, true)->Name("safety/cycle_near/teleomap");
BENCHMARK_CAPTURE(safetyCycle, "near_uniform", ts::JointSelection::Uniform, true, true, true)->Name("safety/cycle_near/uniform");
BENCHMARK_CAPTURE(safetyCycle, "near_raycast", ts::JointSelection::Jacobian, true, false, true)->Name("safety/raycast_only_near/teleomap");
BENCHMARK_CAPTURE(safetyCycle, "near_filter", ts::JointSelection::Jacobian, false, true, true)->Name("safety/filter_only_near/teleomap");
// The designed rig (189 sensors x 9 rays = 1,701 rays) on the same cycles, beside the paper's layout.
BENCHMARK_CAPTURE(safetyCycle, "kite_designed", ts::JointSelection::Jacobian, true, true, false, true)->Name("safety/cycle_kite/designed_rig");
BENCHMARK_CAPTURE(safetyCycle, "near_designed", ts::JointSelection::Jacobian, true, true, true, true)->Name("safety/cycle_near/designed_rig");
BENCHMARK_CAPTURE(safetyCycle, "near_raycast_designed", ts::JointSelection::Jacobian, true, false, true, true)->Name("safety/raycast_only_near/designed_rig");
BENCHMARK_CAPTURE(safetyCycle, "near_filter_designed", ts::JointSelection::Jacobian, false, true, true, true)->Name("safety/filter_only_near/designed_rig");
BENCHMARK_CAPTURE(pipelineCycle, "map", false)->Name("pipeline/mapping_only/teleomap");
BENCHMARK_CAPTURE(pipelineCycle, "map_safety", true)->Name("pipeline/mapping_and_safety/teleomap");

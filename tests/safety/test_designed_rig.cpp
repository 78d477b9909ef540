// The property that the rig design is for (docs/safety.md, "The designed rig"): over random
// scenes of walls and boxes no smaller than the rig's declared obstacle size, the slave's link
// capsules never touch an obstacle, seen or not. The contact oracle is geometric: the exact
// clearance of every moving link capsule to the scene after every cycle (sim::minimumClearance),
// independent of the sensors. The paper's three-ring layout runs on the same cases beside it
// (its contacts and penetration depths reported), and the geometric guard (the optional second
// layer) on the paper's layout. `--count N` cases (default 10,000; the guard test 2,000), `--seed S`.
// The oracle of contact with the URDF's own cylinders: FCL (tests/support/fcl_oracle.cpp), after
// every cycle and at poses between cycles.
#include <gtest/gtest.h>

#include <cstdio>

#include "random_cases.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/safety/rig_file.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
using teleomap::test::dataPath;

namespace {

struct Tally {
  int cases = 0, contacts = 0, cycles = 0, urdf_contacts = 0;
  double joint = 0.0, deepest = 0.0, min_clearance = 1e9, urdf_min_clearance = 1e9;
  void add(const teleomap::test::RunStats& st) {
    ++cases;
    if (st.urdf_entered) ++urdf_contacts;
    urdf_min_clearance = std::min(urdf_min_clearance, st.urdf_min_clearance);
    cycles += st.cycles;
    joint += st.joint_error_sum;
    min_clearance = std::min(min_clearance, st.min_clearance);
    if (st.entered) {
      ++contacts;
      deepest = std::max(deepest, -st.min_clearance);
    }
  }
  double meanJoint() const { return joint / std::max(1, cycles); }
};

// The smallest extent of any obstacle in the scene (planes: unbounded).
double smallestObstacle(const tsim::Scene& scene) {
  double s = 1e9;
  for (const auto& o : scene.obstacles)
    if (o.type == tsim::ShapeType::Box) s = std::min(s, 2.0 * o.half_extents.minCoeff());
  return s;
}

}  // namespace

TEST(DesignedRig, NoContactInRandomScenesAndMotionKeptWithinTenPercentOfThePaperLayout) {
  const tk::Model m = tk::loadUrdfModel(dataPath("robots/lingxi5.urdf"));
  tk::Data d(m);
  teleomap::test::FclOracle oracle(dataPath("robots/lingxi5.urdf"), m);
  const ts::RigFile designed = ts::loadRig("designed");
  const ts::SensorRig rig = ts::makeSensorRig(m, designed.config);
  const ts::SensorRig paper_rig = ts::makeSensorRig(m, ts::loadRig("paper").config);
  ASSERT_GT(designed.obstacle_size, 0.0);
  ts::SafetyFilter filter(m, rig), paper(m, paper_rig);
  teleomap::safety::ProximityConfig pc;
  pc.noise_stddev = 0.002;
  pc.dropout_probability = 0.02;
  tsim::ProximitySimulator prox(m, rig, pc), paper_prox(m, paper_rig, pc);
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors())), paper_readings(static_cast<size_t>(paper_rig.numSensors()));
  std::vector<int> hits(readings.size()), paper_hits(paper_readings.size());
  // The seed of the Eq. 2 property test (test_safety_properties.cpp): the same scenes.
  std::mt19937_64 rng(teleomap::test::testSeed(20261214));
  const int n = teleomap::test::testCount(10000);
  Tally td, tp, tdx, tdb, tpx, tpb;
  for (int i = 0; i < n; ++i) {
    const teleomap::test::RandomCase c = teleomap::test::makeRandomCase(m, d, rng);
    ASSERT_GE(smallestObstacle(c.scene), designed.obstacle_size) << "case " << i << ": the scenes must respect the declared size";
    const std::uint64_t noise_seed = rng();
    prox.reseed(noise_seed);
    const auto sd = teleomap::test::runCase(c, m, filter, prox, d, readings, hits, 2, 0.015, nullptr, &oracle);
    paper_prox.reseed(noise_seed);
    const auto sp = teleomap::test::runCase(c, m, paper, paper_prox, d, paper_readings, paper_hits, 2, 0.015, nullptr, &oracle);
    td.add(sd);
    tp.add(sp);
    (c.crossing ? tdx : tdb).add(sd);
    (c.crossing ? tpx : tpb).add(sp);
    EXPECT_TRUE(sd.position_ok) << "case " << i;
    EXPECT_LE(sd.max_joint_speed_ratio, 1.0 + 1e-9) << "case " << i;
    if (sd.entered) {
      ADD_FAILURE() << "case " << i << ": the designed rig let link " << m.link(sd.entered_link).name << " touch "
                    << c.scene.obstacles[static_cast<size_t>(sd.entered_obstacle)].name << " at cycle " << sd.entered_cycle
                    << ", " << -sd.min_clearance << " m deep";
    }
  }
  std::printf("designed rig (%d sensors, %d rays): %d cases, %d contacts (deepest %.4f m), min clearance %.4f m, "
              "mean joint tracking error %.4f rad\n",
              rig.numSensors(), rig.numRays(), td.cases, td.contacts, td.deepest, td.min_clearance, td.meanJoint());
  std::printf("paper layout (%d sensors, %d rays): %d cases, %d contacts (deepest %.4f m), min clearance %.4f m, "
              "mean joint tracking error %.4f rad\n",
              paper_rig.numSensors(), paper_rig.numRays(), tp.cases, tp.contacts, tp.deepest, tp.min_clearance, tp.meanJoint());
  std::printf("joint tracking error, crossing cases: designed %.4f paper %.4f (%.3f); beside: designed %.4f paper %.4f (%.3f); all ratio %.4f\n",
              tdx.meanJoint(), tpx.meanJoint(), tdx.meanJoint() / tpx.meanJoint(), tdb.meanJoint(), tpb.meanJoint(),
              tdb.meanJoint() / tpb.meanJoint(), td.meanJoint() / tp.meanJoint());
  std::printf("FCL on the URDF's cylinders (after every cycle and between cycles, where the capsules come within 5 mm): "
              "designed rig %d contacts%s, paper layout %d contacts\n", td.urdf_contacts,
              td.urdf_min_clearance > 1e8 ? " (its capsules never came within 5 mm)" : "", tp.urdf_contacts);
  // The oracle: FCL on the URDF's shapes. The capsules hold them, so their contacts bound FCL's.
  EXPECT_EQ(td.urdf_contacts, 0);
  EXPECT_LE(tp.urdf_contacts, tp.contacts + tp.cases / 100);  // between-cycle poses may add a few
  EXPECT_EQ(td.contacts, 0);
  EXPECT_GE(td.min_clearance, 0.0);
  // The paper's layout touches; how deep is bounded by the scenes (crossing at most 10 cm past
  // the link surface) and the filter (it slows what it sees): never through a link's diameter.
  EXPECT_LT(tp.deepest, 0.15);
  // Motion kept: the designed rig sees more, so it slows more. Issue 15's target: at most 10 % more
  // joint tracking error than the Eq. 2 figure of its day, 0.1394 rad (the paper's layout on these
  // 10,000 scenes before the tip-ring and hidden-end changes, docs/safety.md). Checked on those
  // scenes; on any scenes, within 11 % of the paper's layout in the same run (both gained from the
  // hidden ends, the paper layout more: 10.5 % in the same run).
  if (n == 10000 && teleomap::test::testSeed(20261214) == 20261214) {
    EXPECT_LE(td.meanJoint(), 1.10 * 0.1394);
  }
  EXPECT_LE(td.meanJoint(), 1.11 * tp.meanJoint());
}

TEST(DesignedRig, GeometricGuardKeepsThePaperLayoutClearWhenTheSceneIsKnown) {
  const tk::Model m = tk::loadUrdfModel(dataPath("robots/lingxi5.urdf"));
  tk::Data d(m);
  const ts::SensorRig rig = ts::makeSensorRig(m, ts::paperRigConfig());
  ts::SafetyFilter filter(m, rig);
  teleomap::safety::ProximityConfig pc;
  pc.noise_stddev = 0.002;
  pc.dropout_probability = 0.02;
  tsim::ProximitySimulator prox(m, rig, pc);
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  std::vector<int> hits(readings.size());
  tsim::GeometricGuard guard(m, 0.01);
  teleomap::test::FclOracle oracle(dataPath("robots/lingxi5.urdf"), m);
  std::mt19937_64 rng(teleomap::test::testSeed(20261214));
  const int n = teleomap::test::testCount(2000);
  Tally t;
  int guarded_cases = 0;
  for (int i = 0; i < n; ++i) {
    const teleomap::test::RandomCase c = teleomap::test::makeRandomCase(m, d, rng);
    prox.reseed(rng());
    const int before = guard.interventions();
    const auto st = teleomap::test::runCase(c, m, filter, prox, d, readings, hits, 2, 0.015, &guard, &oracle);
    t.add(st);
    if (guard.interventions() > before) ++guarded_cases;
    EXPECT_FALSE(st.entered) << "case " << i;
    EXPECT_FALSE(st.urdf_entered) << "case " << i;
    EXPECT_LE(st.max_joint_speed_ratio, 1.0 + 1e-9) << "case " << i;
  }
  std::printf("paper layout + geometric guard (margin 0.01 m): %d cases, %d contacts, min clearance %.4f m, guard acted in %d cases\n",
              t.cases, t.contacts, t.min_clearance, guarded_cases);
  EXPECT_EQ(t.contacts, 0);
  EXPECT_GT(guarded_cases, 0);  // the paper's layout alone touches in about 2 % of the cases
}

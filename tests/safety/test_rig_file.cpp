// Rig files (safety/rig_file.hpp), the coverage analysis behind `teleomap rig`
// (sim/rig_coverage.hpp), the geometric guard (sim/geometric_guard.hpp), and the CLI round trip:
// `teleomap rig --out` writes a rig that `sim --rig` runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/cli_runner.hpp"
#include "support/kdl_oracle.hpp"
#include "support/scratch.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/sim/geometric_guard.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/rig_coverage.hpp"
#include "teleomap/sim/scenario.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
using teleomap::test::dataPath;

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    (void)ts::loadRigFromString(yaml, "r.yaml");
  } catch (const teleomap::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RigFile, RoundTripAndBuiltins) {
  ts::RigFile r;
  r.name = "mine";
  r.robot = "lingxi5";
  r.obstacle_size = 0.07;
  r.config.ring_spacing = 0.12;
  r.config.sensors_per_ring = 10;
  r.config.tip_ring_sensors = 6;
  r.config.cone_half_angle = 0.4;
  r.config.rays_per_sensor = 9;
  r.config.link_segments = {{"wrist_link", ts::HumanSegment::Hand}};
  const ts::RigFile back = ts::loadRigFromString(ts::rigYaml(r), "mine.yaml");
  EXPECT_EQ(back.name, "mine");
  EXPECT_EQ(back.robot, "lingxi5");
  EXPECT_DOUBLE_EQ(back.obstacle_size, 0.07);
  EXPECT_DOUBLE_EQ(back.config.ring_spacing, 0.12);
  EXPECT_EQ(back.config.sensors_per_ring, 10);
  EXPECT_EQ(back.config.tip_ring_sensors, 6);
  EXPECT_DOUBLE_EQ(back.config.cone_half_angle, 0.4);
  EXPECT_EQ(back.config.rays_per_sensor, 9);
  ASSERT_EQ(back.config.link_segments.size(), 1u);
  const tk::Model m = tk::loadUrdfModel(dataPath("robots/lingxi5.urdf"));
  EXPECT_EQ(ts::makeSensorRig(m, ts::loadRig("paper").config).numSensors(), 125);  // the paper's layout
  const ts::SensorRig designed = ts::makeSensorRig(m, ts::loadRig("designed").config);
  EXPECT_GT(designed.numSensors(), 125);
  // Rings at most ring_spacing apart on every link.
  for (int l = 0; l < m.numLinks(); ++l) {
    std::vector<double> along;
    for (const auto& s : designed.sensors)
      if (s.link == l && !s.axial) along.push_back(s.axial_fraction * m.link(l).geometry.length);
    std::sort(along.begin(), along.end());
    for (size_t k = 1; k < along.size(); ++k) EXPECT_LE(along[k] - along[k - 1], 0.1 + 1e-9) << m.link(l).name;
  }
  // The default of sim and serve is the designed rig.
  EXPECT_DOUBLE_EQ(teleomap::cycle::SafetySettings{}.rig.ring_spacing, ts::designedRigConfig().ring_spacing);
}

TEST(RigFile, ErrorsNameFileLineAndKey) {
  EXPECT_NE(errorOf("sensors_per_ring: 8\nrings: 3\n").find("r.yaml:2: rings: unknown key"), std::string::npos)
      << errorOf("sensors_per_ring: 8\nrings: 3\n");
  EXPECT_NE(errorOf("sensors_per_ring: many\n").find("r.yaml:1: sensors_per_ring: expected a number"), std::string::npos);
  EXPECT_NE(errorOf("sensors_per_ring: 2.5\n").find("whole number"), std::string::npos);
  EXPECT_NE(errorOf("range: .nan\n").find("range"), std::string::npos);
  EXPECT_NE(errorOf("cone_half_angle: 2\n").find("outside"), std::string::npos);
  EXPECT_NE(errorOf("rings_per_link: 3\nring_spacing: 0.1\n").find("give one of them"), std::string::npos);
  EXPECT_NE(errorOf("link_segments: {wrist_link: foot}\n").find("not one of"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]\n").find("expected a mapping"), std::string::npos);
  EXPECT_NE(errorOf("a: [\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(errorOf("{[1]: 2}\n").find("plain name"), std::string::npos);
  EXPECT_THROW((void)ts::loadRig("/no/such/rig.yaml"), teleomap::InputError);
  // The block's rig keys apply on top of a rig file; rings_per_link replaces the spacing.
  const ts::RigFile designed = ts::loadRig("designed");
  const auto s = teleomap::cycle::parseSafetySettings("rings_per_link: 4\n", "s.yaml", &designed);
  EXPECT_EQ(s.rig.rings_per_link, 4);
  EXPECT_DOUBLE_EQ(s.rig.ring_spacing, 0.0);
  EXPECT_EQ(s.rig.tip_ring_sensors, designed.config.tip_ring_sensors);
}

TEST(RigCoverage, PaperLayoutIsBlindBetweenRingsAndTheProposalSeesEveryProbe) {
  const tk::Model m = tk::loadUrdfModel(dataPath("robots/lingxi5.urdf"));
  tsim::CoverageOptions o;
  o.obstacle_size = 0.05;
  const tsim::RigCoverage paper = tsim::analyseCoverage(m, ts::paperRigConfig(), o);
  EXPECT_FALSE(paper.seesAll());
  int blind = 0;
  for (const auto& l : paper.links) {
    blind += l.blind;
    EXPECT_GE(l.required_clearance, 0.0);
    for (const auto& b : l.blind_spots) EXPECT_TRUE(b.point.allFinite());
  }
  EXPECT_GT(blind, 0);
  const tsim::RigProposal p = tsim::proposeRig(m, ts::paperRigConfig(), o);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(p.coverage.seesAll());
  EXPECT_GT(p.coverage.sensors, paper.sensors);
  // The built-in designed rig (the proposal of the smaller candidate space of issue 15) sees every
  // probe too; the wider candidate space of issue 23 (end rings, wider cones, 17 rays) finds one
  // with no more sensors.
  const tsim::RigCoverage designed = tsim::analyseCoverage(m, ts::designedRigConfig(), o);
  EXPECT_TRUE(designed.seesAll());
  EXPECT_LE(p.coverage.sensors, designed.sensors);
  // Bigger obstacles need no more sensors.
  o.obstacle_size = 0.2;
  const tsim::RigProposal big = tsim::proposeRig(m, ts::paperRigConfig(), o);
  ASSERT_TRUE(big.found);
  EXPECT_LE(big.coverage.sensors, p.coverage.sensors);
}

TEST(GeometricGuard, ShortensAStepIntoAWallAndPassesOthers) {
  const tk::Model m = tk::loadUrdfModel(dataPath("robots/lingxi5.urdf"));
  tsim::Scene scene;
  // A floor 3 cm below the turret's rounded lower end (z = -0.05); the straight arm is horizontal
  // at z = 0.2 (r = 0.05), 0.23 m above it.
  scene.obstacles.push_back(tsim::Obstacle::plane("floor", Eigen::Vector3d(0, 0, -0.08), Eigen::Vector3d::UnitZ()));
  tsim::GeometricGuard guard(m, 0.01);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(m.nq());
  Eigen::VectorXd down = q0;
  down[1] = -0.5;  // the shoulder lowers the arm into the floor (the tip by 0.66 m)
  Eigen::VectorXd cmd = down;
  const double kept = guard.limit(q0, cmd, scene, 0.0);
  EXPECT_GT(kept, 0.0);
  EXPECT_LT(kept, 1.0);
  EXPECT_EQ(guard.interventions(), 1);
  tk::Data d(m);
  tk::forwardKinematics(m, d, cmd);
  EXPECT_GE(tsim::minimumClearance(m, d, scene, 0.0), 0.01 - 1e-9);
  EXPECT_NEAR(tsim::minimumClearance(m, d, scene, 0.0), 0.01, 1e-4);  // as far as the margin allows
  Eigen::VectorXd up = q0;
  up[1] = 0.3;
  cmd = up;
  EXPECT_EQ(guard.limit(q0, cmd, scene, 0.0), 1.0);
  EXPECT_EQ(cmd, up);
}

TEST(RigCli, RigWritesAFileThatSimRuns) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "teleomap_rig_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto r = teleomap::test::runCli("rig lingxi5 --obstacle-size 0.2 --scenes 300 --out " + (dir / "big.yaml").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("blind"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("proposed"), std::string::npos) << r.output;
  const ts::RigFile rig = ts::loadRig((dir / "big.yaml").string());
  EXPECT_DOUBLE_EQ(rig.obstacle_size, 0.2);
  const auto sim = teleomap::test::runCli("sim kite_wall_table --rig " + (dir / "big.yaml").string() + " --out " +
                                          (dir / "sim").string());
  EXPECT_EQ(sim.code, 0) << sim.output;
  const auto bad = teleomap::test::runCli("sim kite_wall_table --rig " + (dir / "nothing.yaml").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--rig"), std::string::npos) << bad.output;
  // serve takes the same files.
  const auto serve = teleomap::test::runCli("serve kite --rig " + (dir / "big.yaml").string() +
                                            " --scene kitchen --no-send --duration 0.2 --speed 10");
  EXPECT_EQ(serve.code, 0) << serve.output;
  const auto serve_bad = teleomap::test::runCli("serve kite --rig " + (dir / "nothing.yaml").string() + " --no-send --duration 0.2");
  EXPECT_EQ(serve_bad.code, 2) << serve_bad.output;
  EXPECT_NE(serve_bad.output.find("--rig"), std::string::npos) << serve_bad.output;
  const auto bad2 = teleomap::test::runCli("rig lingxi5 --obstacle-size -1");
  EXPECT_EQ(bad2.code, 2) << bad2.output;
  fs::remove_all(dir);
}

// Issue 23: a robot's own rig. UR5's profile names data/rigs/ur5.yaml (the designed rig plus end
// rings: 0 contacts in 10,000 recorded scenes, the built-in one 2); sim, serve and robot-sim use
// it when no rig is given, and the name works wherever a rig file does. A profile naming a rig
// that does not load is an error naming the profile.
TEST(RigFile, ARobotUsesTheRigItsProfileNames) {
  const auto named = teleomap::cycle::defaultRig("ur5");
  ASSERT_TRUE(named.has_value());
  EXPECT_EQ(named->name, "ur5");
  EXPECT_FALSE(teleomap::cycle::defaultRig("lingxi5").has_value());
  const ts::RigFile own = ts::loadRig("ur5");
  EXPECT_EQ(own.name, "ur5_designed");
  EXPECT_EQ(named->rig.name, own.name);
  EXPECT_EQ(named->rig.source, own.source);
  EXPECT_EQ(own.robot, "ur5");
  const auto names = ts::builtinRigNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "ur5"), names.end());
  try {
    ts::loadRig("no_such_rig");
    ADD_FAILURE() << "an unknown rig name loaded";
  } catch (const teleomap::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("paper, designed, ur5"), std::string::npos) << e.what();
  }
  // A scenario without `rig:` on UR5 gets UR5's rig: more sensors than the built-in on that arm.
  const tsim::Scenario kite = tsim::loadScenario("kite_ur5");
  EXPECT_EQ(kite.rig, "ur5");
  const tk::Model ur5 = tk::loadUrdfModel(tk::resolveRobot("ur5"));
  const int own_sensors = ts::makeSensorRig(ur5, own.config).numSensors();
  EXPECT_EQ(ts::makeSensorRig(ur5, kite.teleop.safety.rig).numSensors(), own_sensors);
  EXPECT_GT(own_sensors, ts::makeSensorRig(ur5, ts::loadRig("designed").config).numSensors());
  EXPECT_EQ(tsim::loadScenario("kite_wall_table").rig, "");  // lingxi5: the built-in designed rig
  // A profile whose rig does not load names the profile and the key.
  const teleomap::test::Scratch dir("profile_rig");
  std::filesystem::copy_file(tk::resolveRobot("ur5"), dir.path("myarm.urdf"));
  dir.write("myarm.profile.yaml", "robot: myarm\ntip: tool0\nrig: nowhere.yaml\n");
  try {
    teleomap::cycle::defaultRig(dir.path("myarm.urdf"));
    ADD_FAILURE() << "a profile naming a missing rig was accepted";
  } catch (const teleomap::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("myarm.profile.yaml: rig: rig 'nowhere.yaml'"), std::string::npos) << e.what();
  }
}

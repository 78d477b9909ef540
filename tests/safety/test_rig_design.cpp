// `rig` on arms the project does not ship (tests/data/arms: 4, 6 and 7 joints, boxes, spheres,
// several collision shapes per link): the proposal, checked by the tool in its own random scenes,
// is then run on other random scenes with FCL between the URDF's own shapes and the obstacles
// (tests/support/fcl_oracle.cpp) as the judge; the tool's time; the exit 2 naming the smallest
// coverable size; the new rig keys read back. `--count N` scales the judge's scenes (default 400
// per arm).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <unistd.h>

#include "support/cli_runner.hpp"
#include "support/fcl_oracle.hpp"
#include "support/kdl_oracle.hpp"
#include "support/paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/sim/rig_check.hpp"
#include "teleomap/sim/rig_coverage.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
namespace fs = std::filesystem;

namespace {

tsim::SceneCheckOptions judgeOptions(const std::string& urdf, const tk::Model& m, int n, double size) {
  tsim::SceneCheckOptions o;
  o.obstacle_size = size;
  o.scenes = n;
  o.seed = 777;  // not the tool's seed: scenes it never saw
  o.threads = 2;
  o.make_oracle = [urdf, &m] {
    auto oracle = std::make_shared<teleomap::test::FclOracle>(urdf, m);
    return tsim::ClearanceOracle([oracle](const tk::Data& d, const tsim::Scene& scene, double t) {
      oracle->setScene(scene);
      return oracle->clearance(d, t, 0.05).clearance;
    });
  };
  return o;
}

}  // namespace

TEST(RigDesign, OnArmsNotInTheRepoTheCheckedProposalTouchesNothingInOtherScenesWithFclOnTheUrdfShapes) {
  const int n = teleomap::test::testCount(400);
  for (const char* file : {"desk4.urdf", "shelf6.urdf", "assist7.urdf"}) {
    const std::string urdf = teleomap::test::testArmPath(file);
    const tk::Model m = tk::loadUrdfModel(urdf);
    const teleomap::cycle::SafetySettings defaults;
    tsim::CoverageOptions co;
    co.obstacle_size = 0.05;
    co.stop_distance = defaults.filter.zones.stop_distance;
    co.detect_distance = defaults.filter.zones.caution_distance;
    tsim::RigDesignOptions design;
    design.scenes = 2000;  // the tool's own check (the CLI's default is 4,000)
    design.time_limit = 0.0;
    design.check.safety = defaults.filter;
    const tsim::RigProposal p = tsim::designRig(m, ts::paperRigConfig(), co, design);
    ASSERT_TRUE(p.found) << file;
    EXPECT_TRUE(p.simulated);
    EXPECT_TRUE(p.coverage.seesAll());
    EXPECT_EQ(p.check.contacts, 0);
    EXPECT_EQ(p.check.scenes, 2000);
    EXPECT_EQ(p.paper_check.scenes, p.motion_check.scenes);
    // The judge: other scenes, FCL on the URDF's cylinders, boxes and spheres.
    tsim::SceneCheckOptions jo = judgeOptions(urdf, m, n, 0.05);
    jo.safety = defaults.filter;
    const tsim::SceneCheck judged = tsim::checkRigInScenes(m, p.config, jo);
    const tsim::SceneCheck paper = tsim::checkRigInScenes(m, ts::paperRigConfig(), jo);
    std::printf("%s: proposal %d sensors / %d rays (spacing %.2f, %d per ring, tip %d, end rings %d, cone %.2f, %d rays), "
                "%.1f s; judged: %d of %d scenes touched the URDF shapes (capsules %d), paper layout %d (capsules %d); "
                "joint error %.4f vs paper %.4f (x%.3f)\n",
                file, p.coverage.sensors, p.coverage.rays, p.config.ring_spacing, p.config.sensors_per_ring,
                p.config.tip_ring_sensors, p.config.end_ring_sensors, p.config.cone_half_angle, p.config.rays_per_sensor,
                p.seconds, judged.contacts, judged.scenes, judged.capsule_contacts, paper.contacts, paper.capsule_contacts,
                judged.joint_error, paper.joint_error, judged.joint_error / paper.joint_error);
    EXPECT_EQ(judged.scenes, n);
    EXPECT_EQ(judged.contacts, 0) << file;
    EXPECT_LE(paper.contacts, paper.capsule_contacts);  // the URDF shapes lie inside the capsules
  }
}

TEST(RigDesign, CliDesignsWithinAMinuteWritesAFileThatReadsBackAndExitsTwoNamingTheSmallestCoverableSize) {
  const fs::path dir = fs::temp_directory_path() / ("teleomap_rig_design_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string urdf = teleomap::test::testArmPath("desk4.urdf");
  const auto t0 = std::chrono::steady_clock::now();
  const auto ok = teleomap::test::runCli("rig " + urdf + " --obstacle-size 0.05 --out " + (dir / "desk4.yaml").string());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("touched in none of 4000 random scenes"), std::string::npos) << ok.output;
  EXPECT_NE(ok.output.find("per 10,000"), std::string::npos) << ok.output;
  EXPECT_NE(ok.output.find("motion cost: joint error x"), std::string::npos) << ok.output;
  std::printf("rig desk4 took %.1f s\n", secs);
  EXPECT_LT(secs, 120.0);  // the target is a minute on 2 idle cores; the test machine is shared
  const ts::RigFile rf = ts::loadRig((dir / "desk4.yaml").string());
  EXPECT_EQ(rf.robot, "desk4");
  EXPECT_DOUBLE_EQ(rf.obstacle_size, 0.05);
  // Too small to cover: exit 2, the file not written, the smallest coverable size named.
  const auto bad = teleomap::test::runCli("rig " + urdf + " --obstacle-size 0.002 --static-only --out " +
                                          (dir / "tiny.yaml").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "tiny.yaml"));
  EXPECT_NE(bad.output.find("the smallest size some candidate covers is"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

TEST(RigDesign, EndRingsAndMinimumRingsArePlacedAndRoundTripThroughARigFile) {
  const tk::Model m = tk::loadUrdfModel(teleomap::test::testArmPath("desk4.urdf"));
  ts::RigConfig c;
  c.ring_spacing = 0.3;
  c.min_rings = 3;
  c.end_ring_sensors = 6;
  c.rays_per_sensor = 17;
  c.cone_half_angle = 0.7;
  const ts::SensorRig rig = ts::makeSensorRig(m, c);
  int ends = 0, stand_ins = 0;
  std::map<int, std::set<double>> rings;
  for (const auto& s : rig.sensors) {
    if (s.name.find("_end/") != std::string::npos) ++ends;
    if (s.covers_end) ++stand_ins;
    if (!s.axial && s.name.find("_end/") == std::string::npos) rings[s.link].insert(s.axial_fraction);
  }
  // Every sensed link: two rounded ends of 6 (the last link's distal end too: no tip ring).
  EXPECT_EQ(ends, 6 * 2 * static_cast<int>(rings.size()));
  EXPECT_EQ(stand_ins, 0);  // real sensors on every end: no stand-in points
  for (const auto& [l, r] : rings) EXPECT_GE(r.size(), 3u) << m.link(l).name;
  ts::RigFile rf;
  rf.config = c;
  rf.obstacle_size = 0.05;
  const ts::RigFile back = ts::loadRigFromString(ts::rigYaml(rf), "rig.yaml");
  EXPECT_EQ(back.config.min_rings, 3);
  EXPECT_EQ(back.config.end_ring_sensors, 6);
  EXPECT_EQ(ts::makeSensorRig(m, back.config).numSensors(), rig.numSensors());
  EXPECT_THROW(ts::loadRigFromString("end_ring_sensors: -1\n", "r.yaml"), teleomap::InputError);
  EXPECT_THROW(ts::loadRigFromString("min_rings: 0\n", "r.yaml"), teleomap::InputError);
}

TEST(RigCheck, ClopperPearsonBoundsAndDeterministicScenes) {
  // 0 of 10,000: the upper bound is 3.69 per 10,000 (1 - 0.025^(1/n)).
  EXPECT_NEAR(tsim::binomialUpper95(0, 10000), 1e4 * (1.0 - std::pow(0.025, 1e-4)), 0.01);
  EXPECT_EQ(tsim::binomialLower95(0, 10000), 0.0);
  // 218 of 10,000 (2.18 %): about 1.90 ... 2.49 %.
  EXPECT_NEAR(tsim::binomialLower95(218, 10000), 190.0, 2.0);
  EXPECT_NEAR(tsim::binomialUpper95(218, 10000), 248.5, 2.0);
  const tk::Model m = tk::loadUrdfModel(teleomap::test::testArmPath("shelf6.urdf"));
  const tsim::RandomScene a = tsim::makeRandomScene(m, 5, 17, 0.08), b = tsim::makeRandomScene(m, 5, 17, 0.08);
  ASSERT_EQ(a.scene.obstacles.size(), b.scene.obstacles.size());
  EXPECT_EQ(a.q0, b.q0);
  for (const auto& o : a.scene.obstacles)
    if (o.type == tsim::ShapeType::Box) {
      EXPECT_GE(2.0 * o.half_extents.minCoeff(), 0.08 - 1e-12);
    }
}

#include <algorithm>
// Table synthesis (issue 11): deterministic, loadable tables for any serial arm, clear errors for
// arms that cannot take one, and the operator-felt metrics of the shipped tables on the shipped
// motions (none of which the fit uses).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli_runner.hpp"
#include "support/models.hpp"
#include "support/paths.hpp"
#include "support/synthesis_fixtures.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/clip_runner.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/mapping/table_synthesis.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;

namespace {

// A revolute joint of a test URDF: axis in the joint frame, limits in rad.
std::string joint(const std::string& name, const std::string& parent, const std::string& child, const std::string& xyz,
                  const std::string& axis, double lo, double hi, const std::string& type = "revolute") {
  std::string s = "<joint name='" + name + "' type='" + type + "'><parent link='" + parent + "'/><child link='" + child +
                  "'/><origin xyz='" + xyz + "'/><axis xyz='" + axis + "'/>";
  if (type == "revolute") s += "<limit lower='" + std::to_string(lo) + "' upper='" + std::to_string(hi) + "' velocity='2' effort='10'/>";
  return s + "</joint>";
}
std::string links(std::initializer_list<const char*> names) {
  std::string s;
  for (const char* n : names) s += std::string("<link name='") + n + "'/>";
  return s;
}

// Arms that are not in the repository: 4 joints (yaw, three pitches) and 7 joints (an
// anthropomorphic arm with upper-arm, forearm and wrist rolls).
tk::Model arm4() {
  const std::string xml = "<robot name='arm4'>" + links({"base", "l1", "l2", "l3", "l4", "tip"}) +
                          joint("j1", "base", "l1", "0 0 0", "0 0 1", -2.5, 2.5) +
                          joint("j2", "l1", "l2", "0 0 0.3", "0 -1 0", -1.2, 2.0) +
                          joint("j3", "l2", "l3", "0.5 0 0", "0 -1 0", -2.6, 2.6) +
                          joint("j4", "l3", "l4", "0.45 0 0", "0 -1 0", -2.0, 2.0) +
                          "<joint name='jt' type='fixed'><parent link='l4'/><child link='tip'/><origin xyz='0.15 0 0'/></joint></robot>";
  return tk::loadUrdfModelFromString(xml, "arm4.urdf");
}
tk::Model arm7() {
  const std::string xml = "<robot name='arm7'>" + links({"base", "l1", "l2", "l3", "l4", "l5", "l6", "l7", "tip"}) +
                          joint("j1", "base", "l1", "0 0 0", "0 0 1", -2.5, 2.5) +
                          joint("j2", "l1", "l2", "0 0 0.3", "0 -1 0", -1.5, 2.0) +
                          joint("j3", "l2", "l3", "0 0 0", "1 0 0", -2.5, 2.5) +
                          joint("j4", "l3", "l4", "0.4 0 0", "0 -1 0", 0.0, 2.6) +
                          joint("j5", "l4", "l5", "0 0 0", "1 0 0", -2.5, 2.5) +
                          joint("j6", "l5", "l6", "0.39 0 0", "0 -1 0", -1.8, 1.8) +
                          joint("j7", "l6", "l7", "0 0 0", "1 0 0", -2.5, 2.5) +
                          "<joint name='jt' type='fixed'><parent link='l7'/><child link='tip'/><origin xyz='0.12 0 0'/></joint></robot>";
  return tk::loadUrdfModelFromString(xml, "arm7.urdf");
}

using teleomap::test::operatorHabitual;
using teleomap::test::quickSynthesis;

double mappedCosine(const tk::Model& slave, const std::string& table_yaml, const std::string& motion,
                    const tmap::RobotProfile& p) {
  const std::string path = (std::filesystem::temp_directory_path() / ("teleomap_synth_" + slave.name() + ".yaml")).string();
  std::ofstream(path) << table_yaml;
  tmap::ClipRunOptions ro;
  ro.table = path;
  ro.habitual = "operator_habitual";
  ro.tip_link = p.tip_link;
  ro.timing_repeat = 1;
  const auto clip = teleomap::io::loadMotion(motion);
  const tmap::ClipRun run = tmap::runClip(clip, teleomap::test::builtinHuman(), slave, ro);
  std::filesystem::remove(path);
  return run.metrics.mapped.direction.mean_cosine.value_or(-2.0);
}

}  // namespace

TEST(Synthesis, DeterministicForASeedAndLoadsBackContinuous) {
  const tk::Model& slave = teleomap::test::builtinSlave();
  const tmap::RobotProfile p = tmap::loadRobotProfile("lingxi5", slave);
  const tmap::HabitualWorkspace h = tmap::loadHabitualWorkspace("lingxi5_habitual", &teleomap::test::builtinHuman(), &slave);
  const tmap::SynthesisResult a = tmap::synthesizeTable(teleomap::test::builtinHuman(), slave, p, h, quickSynthesis());
  const tmap::SynthesisResult b = tmap::synthesizeTable(teleomap::test::builtinHuman(), slave, p, h, quickSynthesis());
  EXPECT_EQ(a.yaml, b.yaml);
  tmap::SynthesisOptions other = quickSynthesis();
  other.seed = 2;
  EXPECT_NE(tmap::synthesizeTable(teleomap::test::builtinHuman(), slave, p, h, other).yaml, a.yaml);
  const tmap::MappingTable t = tmap::loadMappingTableFromString(a.yaml, "synth.yaml", slave, &teleomap::test::builtinHuman());
  EXPECT_EQ(static_cast<int>(t.rows.size()), a.rows);
  EXPECT_LT(t.maxDiscontinuity(), 1e-6);  // continuous across segments by construction
  EXPECT_TRUE(t.warnings.empty());
  ASSERT_EQ(a.residual_rms.size(), 5u);
  for (double r : a.residual_rms) EXPECT_TRUE(std::isfinite(r));
}

TEST(Synthesis, ArmsOfOtherDofCountsFromTheirUrdfAlone) {
  for (const tk::Model& slave : {arm4(), arm7()}) {
    const tmap::RobotProfile p = tmap::deriveRobotProfile(slave);
    EXPECT_TRUE(p.derived_counterparts);
    const tmap::SynthesisResult r = tmap::synthesizeTable(teleomap::test::builtinHuman(), slave, p, operatorHabitual());
    EXPECT_GT(r.rows, 0) << slave.name();
    // The tool follows the palm on the paper's motions (mapped target).
    for (const char* motion : {"kite", "wrist_wrestling"}) {
      EXPECT_GT(mappedCosine(slave, r.yaml, motion, p), 0.8) << slave.name() << " " << motion;
    }
  }
}

TEST(Synthesis, DerivedCounterpartsFollowTheOperatorsProportions) {
  const tmap::RobotProfile p4 = tmap::deriveRobotProfile(arm4());
  EXPECT_EQ(p4.upper_arm_from, "l2");
  EXPECT_EQ(p4.upper_arm_to, "l3");
  EXPECT_EQ(p4.forearm_to, "l4");
  EXPECT_EQ(p4.tip_link, "tip");
  const tmap::RobotProfile p7 = tmap::deriveRobotProfile(arm7());
  EXPECT_EQ(p7.upper_arm_from, "l2");  // j2's origin: the first joint across j1's axis
  EXPECT_EQ(p7.upper_arm_to, "l4");    // elbow, 0.4 m along
  EXPECT_EQ(p7.forearm_to, "l6");      // wrist, 0.39 m further
  // The shipped profiles declare theirs.
  const tk::Model ur5 = tk::loadUrdfModel(tk::resolveRobot("ur5"));
  const tmap::RobotProfile pu = tmap::loadRobotProfile("ur5", ur5);
  EXPECT_FALSE(pu.derived_counterparts);
  EXPECT_EQ(pu.tip_link, "tool0");
  EXPECT_EQ(pu.table, "ur5_synth");
  EXPECT_EQ(pu.habitual, "ur5_habitual");
}

TEST(Synthesis, ArmsThatCannotTakeATableAreRefusedClearly) {
  const std::string one = "<robot name='one'>" + links({"base", "l1"}) + joint("j1", "base", "l1", "0 0 0", "0 0 1", -1, 1) + "</robot>";
  const tk::Model m1 = tk::loadUrdfModelFromString(one, "one.urdf");
  try {
    tmap::deriveRobotProfile(m1);
    FAIL() << "no error";
  } catch (const teleomap::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2"), std::string::npos) << e.what();
  }
  // A joint without position limits (a model built in code: a URDF "continuous" joint has the
  // loader's default range, tests/mapping/test_any_arm.cpp) and no habitual range.
  const std::string cont = "<robot name='cont'>" + links({"base", "l1", "l2", "l3", "tip"}) +
                           joint("j1", "base", "l1", "0 0 0", "0 0 1", -1, 1) +
                           joint("j2", "l1", "l2", "0 0 0.3", "0 -1 0", -1, 2) + joint("j3", "l2", "l3", "0.5 0 0", "0 -1 0", -2, 2) +
                           "<joint name='jt' type='fixed'><parent link='l3'/><child link='tip'/><origin xyz='0.4 0 0'/></joint></robot>";
  const tk::Model parsed = tk::loadUrdfModelFromString(cont, "cont.urdf");
  std::vector<tk::Joint> joints = parsed.joints();
  joints[0].limits.has_position_limits = false;
  const tk::Model mc(parsed.name(), parsed.links(), joints);
  try {
    tmap::synthesizeTable(teleomap::test::builtinHuman(), mc, tmap::deriveRobotProfile(mc), operatorHabitual(), quickSynthesis());
    FAIL() << "no error";
  } catch (const teleomap::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'j1' has no position limits"), std::string::npos) << e.what();
  }
  tmap::SynthesisOptions bad = quickSynthesis();
  bad.segments = 0;
  EXPECT_THROW(tmap::synthesizeTable(teleomap::test::builtinHuman(), arm4(), tmap::deriveRobotProfile(arm4()), operatorHabitual(), bad),
               teleomap::InputError);
  bad = quickSynthesis();
  bad.limit_margin = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(tmap::synthesizeTable(teleomap::test::builtinHuman(), arm4(), tmap::deriveRobotProfile(arm4()), operatorHabitual(), bad),
               teleomap::InputError);
}

TEST(Synthesis, CliWritesTheTableAndRefusesBadRobots) {
  const std::string out = (std::filesystem::temp_directory_path() / "teleomap_cli_synth.yaml").string();
  const auto ok = teleomap::test::runCli("synthesize lingxi5 --samples 300 --no-evaluate --out " + out);
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("fit residual"), std::string::npos) << ok.output;
  EXPECT_TRUE(std::filesystem::exists(out));
  std::filesystem::remove(out);
  // --seed reaches the sampling: another seed, another table; the same seed, the same bytes.
  const std::string a = out + ".a", b = out + ".b", c = out + ".c";
  ASSERT_EQ(teleomap::test::runCli("synthesize lingxi5 --samples 300 --no-evaluate --seed 2 --out " + a).code, 0);
  ASSERT_EQ(teleomap::test::runCli("synthesize lingxi5 --samples 300 --no-evaluate --seed 2 --out " + b).code, 0);
  ASSERT_EQ(teleomap::test::runCli("synthesize lingxi5 --samples 300 --no-evaluate --seed 3 --out " + c).code, 0);
  EXPECT_EQ(teleomap::readTextFile(a), teleomap::readTextFile(b));
  EXPECT_NE(teleomap::readTextFile(a), teleomap::readTextFile(c));
  for (const auto& f : {a, b, c}) std::filesystem::remove(f);
  const auto missing = teleomap::test::runCli("synthesize no_such_robot --no-evaluate");
  EXPECT_EQ(missing.code, 2) << missing.output;
  const auto tip = teleomap::test::runCli("synthesize lingxi5 --tip no_link --no-evaluate");
  EXPECT_EQ(tip.code, 2) << tip.output;
  const auto few = teleomap::test::runCli("synthesize lingxi5 --samples 10 --no-evaluate");
  EXPECT_EQ(few.code, 2) << few.output;
  // The tuning options are checked like the others, and each names itself.
  for (const std::string bad : {"--auto-scale 0", "--auto-scale nan", "--posture-weight -1", "--orientation-weight inf",
                                "--joint-weight 1", "--joint-weight 0", "--derivative-weight -0.5"}) {
    const auto r = teleomap::test::runCli("synthesize lingxi5 --samples 300 --no-evaluate --out " + a + " " + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    const std::string name = bad.substr(2, bad.find(' ') - 2);
    std::string words = name;
    std::replace(words.begin(), words.end(), '-', ' ');
    // Named as the option (the CLI's check of a plain number, e.g. for nan and inf) or in the
    // library's words (its range check).
    EXPECT_TRUE(r.output.find("--" + name + ":") != std::string::npos || r.output.find(words) != std::string::npos)
        << bad << ": " << r.output;
  }
  // --condition: the paper's two states, elbow above / below the shoulder, in the table it writes.
  ASSERT_EQ(teleomap::test::runCli("synthesize lingxi5 --samples 400 --no-evaluate --condition --pair-segments 0 --out " + a).code, 0);
  const tk::Model lx = tk::loadUrdfModel(tk::resolveRobot("lingxi5"));
  const tmap::MappingTable t = tmap::loadMappingTable(a, lx);
  EXPECT_TRUE(t.usesElbowCondition());
  // Joined where the elbow passes shoulder height by a penalty (an additive table cannot match two
  // functions on that curved boundary exactly): the jump left is small against Table 1's 5.07 rad,
  // and the loader reports it.
  EXPECT_LT(t.max_condition_jump, 0.2);
  ASSERT_GT(t.max_condition_jump, 1e-6);
  ASSERT_FALSE(t.warnings.empty());
  EXPECT_NE(t.warnings.front().find("elbow passes shoulder height"), std::string::npos) << t.warnings.front();
  std::filesystem::remove(a);
}

// The shipped tables are what `teleomap synthesize` writes with its defaults.
TEST(Synthesis, ShippedTablesRegenerateExactly) {
  for (const std::string robot : {"lingxi5", "ur5", "jaco2"}) {
    const tk::Model slave = tk::loadUrdfModel(tk::resolveRobot(robot));
    const tmap::RobotProfile p = tmap::loadRobotProfile(robot, slave);
    const tmap::HabitualWorkspace h = tmap::loadHabitualWorkspace(p.habitual, &teleomap::test::builtinHuman(), &slave);
    const tmap::SynthesisResult r = tmap::synthesizeTable(teleomap::test::builtinHuman(), slave, p, h);
    const std::string shipped = teleomap::readTextFile(teleomap::test::testDataDir() + "/tables/" + robot + "_synth.yaml");
    EXPECT_EQ(r.yaml, shipped) << robot << ": regenerate with `teleomap synthesize " << robot << " --out data/tables/"
                               << robot << "_synth.yaml`";
  }
}

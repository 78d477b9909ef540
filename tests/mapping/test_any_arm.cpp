// Issue 21, item 5 ("any arm, really"): arms that are not in the repository, from their URDF
// alone (tests/data/arms: 4-, 5-, 6- and 7-joint arms; Kinova's continuous joints; a prismatic
// lift; a branching URDF with a two-finger gripper below the wrist). Continuous joints get a
// default range with a note, prismatic joints their margin in metres, --tip selects the chain in
// every verb, the baseline converges on position on 4- and 5-joint arms (and `map` refuses a
// baseline run that failed on most frames), and a 7-joint synthesis is fast and gives the table
// of the pass-by-pass reference.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/alloc_counter.hpp"
#include "support/cli_runner.hpp"
#include "support/models.hpp"
#include "support/paths.hpp"
#include "support/synthesis_fixtures.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/cartesian_baseline.hpp"
#include "teleomap/mapping/clip_runner.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/mapping/table_synthesis.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;
namespace fs = std::filesystem;

namespace {

std::string fixture(const std::string& name) { return teleomap::test::testArmPath(name); }

using teleomap::test::operatorHabitual;
using teleomap::test::quickSynthesis;

tmap::SynthesisResult synthesize(const tk::Model& slave, tmap::SynthesisOptions o = quickSynthesis()) {
  return tmap::synthesizeTable(teleomap::test::builtinHuman(), slave, tmap::deriveRobotProfile(slave), operatorHabitual(), o);
}

std::string tempPath(const std::string& name) { return (fs::temp_directory_path() / ("teleomap_any_arm_" + name)).string(); }

// A quick table for a fixture arm, written by the CLI as a user would.
std::string cliTable(const std::string& urdf, const std::string& extra = "") {
  const std::string out = tempPath(fs::path(urdf).stem().string() + ".yaml");
  const auto r = teleomap::test::runCli("synthesize " + fixture(urdf) + " --samples 300 --pair-segments 0 --no-evaluate --out " +
                                        out + " " + extra);
  EXPECT_EQ(r.code, 0) << r.output;
  return out;
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// The joint columns of a slave.csv written by `map` (names ending in _rad before ee_x_m).
std::vector<std::string> slaveColumns(const std::string& csv) {
  std::ifstream f(csv);
  std::string header;
  std::getline(f, header);
  std::vector<std::string> cols;
  std::stringstream ss(header);
  for (std::string c; std::getline(ss, c, ',');) {
    if (c == "ee_x_m") break;
    if (c != "time_s") cols.push_back(c);
  }
  return cols;
}

}  // namespace

// Kinova's own URDFs declare joints 1, 4, 5 and 6 "continuous": no limits in the file.
TEST(AnyArm, ContinuousJointsGetTheDefaultRangeWithANote) {
  const tk::Model m = tk::loadUrdfModel(fixture("j2n6_continuous.urdf"));
  ASSERT_EQ(m.nq(), 6);
  for (int k : {0, 3, 4, 5}) {
    const tk::JointLimits& l = m.joint(m.jointOfCoordinate(k)).limits;
    EXPECT_TRUE(l.continuous) << k;
    EXPECT_EQ(m.lowerLimits()[k], -tk::kContinuousJointRange) << k;
    EXPECT_EQ(m.upperLimits()[k], tk::kContinuousJointRange) << k;
  }
  EXPECT_FALSE(m.joint(m.jointOfCoordinate(1)).limits.continuous);
  EXPECT_DOUBLE_EQ(m.lowerLimits()[1], 0.82);
  EXPECT_DOUBLE_EQ(m.upperLimits()[2], 5.952);
  EXPECT_DOUBLE_EQ(tk::kContinuousJointRange, 2 * M_PI);
  const auto notes = tk::continuousJointNotes(m);
  ASSERT_EQ(notes.size(), 4u);
  EXPECT_TRUE(contains(notes[0], "joint 'joint_1' is continuous")) << notes[0];
  EXPECT_TRUE(contains(notes[0], "[-6.2832, 6.2832] rad")) << notes[0];
  EXPECT_TRUE(contains(notes[3], "'joint_6'")) << notes[3];
  EXPECT_TRUE(tk::continuousJointNotes(tk::loadUrdfModel(tk::resolveRobot("ur5"))).empty());
}

// Synthesis used to refuse such an arm unless a habitual file gave every continuous joint a range.
TEST(AnyArm, ContinuousJointsSynthesizeInsideTheirDefaultRange) {
  const tk::Model m = tk::loadUrdfModel(fixture("j2n6_continuous.urdf"));
  tmap::SynthesisOptions o = quickSynthesis();
  o.keep_samples = true;
  const tmap::SynthesisResult r = synthesize(m, o);
  ASSERT_FALSE(r.sample_slave.empty());
  for (const auto& q : r.sample_slave) {
    for (int k : {0, 3, 4, 5}) {
      EXPECT_GE(q[k], -2 * M_PI + o.limit_margin - 1e-9);
      EXPECT_LE(q[k], 2 * M_PI - o.limit_margin + 1e-9);
    }
  }
  EXPECT_TRUE(contains(r.yaml, "# Continuous in the URDF, bounded to the default range (docs/kinematics.md): joint_1 "
                               "[-6.2832, 6.2832], joint_4 [-6.2832, 6.2832], joint_5 [-6.2832, 6.2832], joint_6 "
                               "[-6.2832, 6.2832].\n"))
      << r.yaml.substr(0, 600);
  const tmap::MappingTable t = tmap::loadMappingTableFromString(r.yaml, "j2n6.yaml", m, &teleomap::test::builtinHuman());
  EXPECT_EQ(static_cast<int>(t.rows.size()), r.rows);
}

// Every verb that bounds a joint says where the bound comes from, and the mapped and baseline
// commands stay inside it.
TEST(AnyArm, ContinuousJointsThroughTheVerbs) {
  const std::string urdf = fixture("j2n6_continuous.urdf");
  const std::string note = "note: j2n6_continuous: joint 'joint_1' is continuous (no limits in the URDF): bounded to [-6.2832, 6.2832] rad";
  const std::string table = tempPath("j2n6.yaml");
  const auto s = teleomap::test::runCli("synthesize " + urdf + " --samples 300 --pair-segments 0 --no-evaluate --out " + table);
  ASSERT_EQ(s.code, 0) << s.output;
  EXPECT_TRUE(contains(s.output, note)) << s.output;
  for (const std::string& mapping : {table, std::string("baseline")}) {
    const std::string out = tempPath("j2n6_map");
    const auto r = teleomap::test::runCli("map kite --robot " + urdf + " --mapping " + mapping + " --repeat 1 --out " + out);
    ASSERT_EQ(r.code, 0) << mapping << ": " << r.output;
    EXPECT_TRUE(contains(r.output, note)) << r.output;
    std::ifstream f(out + "/slave.csv");
    std::string line;
    std::getline(f, line);
    int rows = 0;
    while (std::getline(f, line)) {
      std::stringstream ss(line);
      std::string cell;
      std::getline(ss, cell, ',');  // time
      for (int k = 0; k < 6; ++k) {
        std::getline(ss, cell, ',');
        EXPECT_LE(std::abs(std::stod(cell)), 2 * M_PI + 1e-9) << mapping << " row " << rows << " joint " << k;
      }
      ++rows;
    }
    EXPECT_GT(rows, 1000);
    fs::remove_all(out);
  }
  const auto rig = teleomap::test::runCli("rig " + urdf + " --rings 1 --per-ring 4");
  EXPECT_TRUE(contains(rig.output, note)) << rig.output;
  const auto fk = teleomap::test::runCli("fk " + urdf);
  EXPECT_EQ(fk.code, 0) << fk.output;
  EXPECT_TRUE(contains(fk.output, note)) << fk.output;
  fs::remove(table);
}

// A prismatic joint's margin is metres, its own; the table says which unit each joint has.
TEST(AnyArm, PrismaticJointsKeepTheirMarginInMetres) {
  const tk::Model m = tk::loadUrdfModel(fixture("lift5_prismatic.urdf"));
  ASSERT_EQ(m.joint(m.jointOfCoordinate(0)).type, tk::JointType::Prismatic);
  tmap::SynthesisOptions o = quickSynthesis();
  o.keep_samples = true;
  o.prismatic_margin = 0.02;
  const tmap::SynthesisResult r = synthesize(m, o);
  double lo = 1e9, hi = -1e9;
  for (const auto& q : r.sample_slave) lo = std::min(lo, q[0]), hi = std::max(hi, q[0]);
  EXPECT_GE(lo, 0.02 - 1e-9);
  EXPECT_LE(hi, 0.45 - 0.02 + 1e-9);
  EXPECT_LT(lo, hi);
  EXPECT_TRUE(contains(r.yaml, "# Units per slave joint (slave_offset, d and range in it; k in it per operator rad): lift m, "
                               "yaw rad, shoulder rad, elbow rad, wrist rad.\n"))
      << r.yaml.substr(0, 600);
  EXPECT_TRUE(contains(r.yaml, "limit_margin: 0.05, prismatic_margin: 0.02, ")) << r.yaml.substr(0, 900);
  tmap::loadMappingTableFromString(r.yaml, "lift5.yaml", m, &teleomap::test::builtinHuman());
  // A margin of 0.23 rad leaves the 0.45 m stroke alone (it used to empty it) ...
  tmap::SynthesisOptions wide = quickSynthesis();
  wide.limit_margin = 0.23;
  EXPECT_NO_THROW(synthesize(m, wide));
  // ... and 0.23 m of the stroke's 0.45 m is too much, said in metres.
  tmap::SynthesisOptions full = quickSynthesis();
  full.prismatic_margin = 0.23;
  try {
    synthesize(m, full);
    FAIL() << "no error";
  } catch (const teleomap::InputError& e) {
    EXPECT_TRUE(contains(e.what(), "joint 'lift': no room inside its limits with a margin of 0.23 m")) << e.what();
  }
  // An all-revolute arm's table keeps the old header (the shipped tables keep their bytes).
  const tmap::SynthesisResult r4 = synthesize(tk::loadUrdfModel(fixture("arm4.urdf")));
  EXPECT_FALSE(contains(r4.yaml, "Units per slave joint"));
  EXPECT_FALSE(contains(r4.yaml, "prismatic_margin"));
  // The CLI takes the option and prints the lift's residual in metres.
  const std::string out = tempPath("lift5.yaml");
  const auto c = teleomap::test::runCli("synthesize " + fixture("lift5_prismatic.urdf") +
                                        " --samples 300 --pair-segments 0 --no-evaluate --prismatic-margin 0.01 --out " + out);
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_TRUE(contains(c.output, " m, max ")) << c.output;
  EXPECT_TRUE(contains(teleomap::readTextFile(out), "prismatic_margin: 0.01, "));
  const auto bad = teleomap::test::runCli("synthesize " + fixture("lift5_prismatic.urdf") + " --no-evaluate --prismatic-margin -1");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_TRUE(contains(bad.output, "prismatic margin")) << bad.output;
  fs::remove(out);
}

// `synthesize --tip` and `fk --tip` selected the chain; `map`, `motion` and the baseline now do too.
TEST(AnyArm, BranchingUrdfWithTipInMapMotionAndTheBaseline) {
  const std::string urdf = fixture("ur_gripper_branching.urdf");
  const std::string table = cliTable("ur_gripper_branching.urdf", "--tip tcp");
  const tk::Model chain = tk::loadUrdfModel(urdf, {"", "tcp", 1.0});
  ASSERT_EQ(chain.nq(), 6);  // the fingers are not part of the arm
  for (const std::string& mapping : {table, std::string("baseline")}) {
    const std::string out = tempPath("branch_map");
    const auto r = teleomap::test::runCli("map kite --robot " + urdf + " --tip tcp --mapping " + mapping + " --repeat 1 --out " + out);
    ASSERT_EQ(r.code, 0) << mapping << ": " << r.output;
    const auto cols = slaveColumns(out + "/slave.csv");
    ASSERT_EQ(cols.size(), 6u) << mapping;
    EXPECT_EQ(cols.front(), "shoulder_pan_joint_rad");
    EXPECT_EQ(cols.back(), "wrist_3_joint_rad");
    fs::remove_all(out);
  }
  const auto motion = teleomap::test::runCli("motion kite --robot " + urdf + " --tip tcp --table " + table);
  EXPECT_EQ(motion.code, 0) << motion.output;
  EXPECT_TRUE(contains(motion.output, "frames outside the habitual workspace")) << motion.output;
  // Without --tip the tree is ambiguous: a clear error that names the option.
  const auto none = teleomap::test::runCli("map kite --robot " + urdf + " --mapping " + table + " --out " + tempPath("branch_none"));
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_TRUE(contains(none.output, "3 tips (left_finger, right_finger, tcp)")) << none.output;
  EXPECT_TRUE(contains(none.output, "(--tip)")) << none.output;
  const auto unknown = teleomap::test::runCli("map kite --robot " + urdf + " --tip no_link --mapping baseline");
  EXPECT_EQ(unknown.code, 2) << unknown.output;
  EXPECT_TRUE(contains(unknown.output, "no link named 'no_link'")) << unknown.output;
  fs::remove(table);
}

// The Cartesian baseline on 4- and 5-joint arms: their orientation target is out of reach, the
// position is not, so the IK converges on the position (a scaled copy of the palm). It used to
// fail on every frame (cosine 0.000). The kite leaves some of these arms' reach from the branch
// they start on (arm4's shoulder stops at -1.2 rad): fewer failures than half, not none.
TEST(AnyArm, BaselineConvergesOnPositionOnFourAndFiveJointArms) {
  for (const std::string urdf : {"arm4.urdf", "arm5.urdf", "lift5_prismatic.urdf"}) {
    const tk::Model m = tk::loadUrdfModel(fixture(urdf));
    for (const char* motion : {"wrist_wrestling", "lucky_cat", "kite"}) {
      tmap::ClipRunOptions ro;
      ro.baseline = true;
      ro.timing_repeat = 1;
      const auto clip = teleomap::io::loadMotion(motion);
      const tmap::ClipRun run = tmap::runClip(clip, teleomap::test::builtinHuman(), m, ro);
      const double n = static_cast<double>(clip.size());
      const bool kite = std::string(motion) == "kite";
      EXPECT_LE(static_cast<double>(run.counts.ik_failures), kite ? 0.5 * n : 0.0) << urdf << " " << motion;
      EXPECT_GT(run.counts.ik_position_only, 0) << urdf << " " << motion;
      ASSERT_TRUE(run.metrics.mapped.direction.mean_cosine) << urdf << " " << motion;
      EXPECT_GT(*run.metrics.mapped.direction.mean_cosine, kite ? 0.4 : 0.99) << urdf << " " << motion;
      // The first frame converged (no warning).
      if (!kite) {
        EXPECT_EQ(run.warnings.size(), 0u) << urdf << " " << motion;
      }
    }
  }
}

// The position fallback is part of the baseline's cycle: it touches no heap either.
TEST(AnyArm, BaselinePositionFallbackAllocatesNothing) {
  const tk::Model m = tk::loadUrdfModel(fixture("arm4.urdf"));
  tmap::BaselineOptions o;
  o.slave_tip = "tool";
  tmap::CartesianBaseline b(teleomap::test::builtinHuman(), m, o);
  const auto clip = teleomap::io::loadMotion("wrist_wrestling");
  ASSERT_TRUE(b.initialize(clip.q[0]));
  for (int i = 0; i < 5; ++i) b.update(clip.q[static_cast<size_t>(i)], 0.01);  // warm up
  long position_only = 0;
  {
    teleomap::test::AllocationCounter counter;
    for (size_t i = 5; i < clip.size(); ++i) position_only += (b.update(clip.q[i], 0.01).flags & tmap::kIkPositionOnly) != 0;
    EXPECT_EQ(counter.count(), 0u);
  }
  EXPECT_GT(position_only, 100);
  EXPECT_EQ(b.failures(), 0);
}

// When the baseline's IK fails on most frames, `map` says so and exits 2 instead of reporting the
// held pose (a cosine of 0.00 with exit 0).
TEST(AnyArm, MapRefusesABaselineThatFailedOnMostFrames) {
  const std::string urdf = fixture("arm4.urdf");
  const std::string out = tempPath("arm4_baseline");
  const auto far = teleomap::test::runCli("map kite --robot " + urdf + " --mapping baseline --scale 10 --repeat 1 --out " + out);
  EXPECT_EQ(far.code, 2) << far.output;
  EXPECT_TRUE(contains(far.output, "the baseline's IK failed on")) << far.output;
  EXPECT_TRUE(contains(far.output, "frames (100 %, more than 50 %)")) << far.output;
  EXPECT_FALSE(contains(far.output, "direction cosine")) << far.output;
  EXPECT_FALSE(fs::exists(out + "/metrics.json"));
  const auto ok = teleomap::test::runCli("map kite --robot " + urdf + " --mapping baseline --repeat 1 --out " + out);
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(contains(ok.output, "frames solved on position alone")) << ok.output;
  fs::remove_all(out);
}

// The predicted terms give the pass-by-pass table, bit for bit, in one exact pass; so does any
// number of threads.
TEST(AnyArm, FastSynthesisGivesTheReferenceTable) {
  // (arm, larger drop thresholds: more rounds of drops)
  for (const auto& [urdf, drop] : {std::pair{"iiwa7.urdf", false}, {"arm5.urdf", true}, {"lift5_prismatic.urdf", false}}) {
    const tk::Model m = tk::loadUrdfModel(fixture(urdf));
    tmap::SynthesisOptions ref = quickSynthesis();
    ref.samples = 600;
    if (drop) ref.min_contribution = ref.pair_min_contribution = 0.1;
    ref.predict_terms = false;
    ref.threads = 1;
    const tmap::SynthesisResult a = synthesize(m, ref);
    tmap::SynthesisOptions fast = ref;
    fast.predict_terms = true;
    fast.threads = 3;
    const tmap::SynthesisResult b = synthesize(m, fast);
    EXPECT_EQ(a.yaml, b.yaml) << urdf;
    EXPECT_EQ(b.fit_passes, 1) << urdf;  // the predicted terms, confirmed
    if (std::string(urdf) != "lift5_prismatic.urdf") {
      EXPECT_GT(a.fit_passes, 1) << urdf;  // drops, then confirms
    }
    std::cout << urdf << ": " << a.rows << " rows; reference " << a.fit_passes << " exact passes, predicted " << b.fit_passes << "\n";
  }
}

// The bound: a 7-joint arm (a KUKA iiwa-like chain) in under 60 s on 2 cores, as a user
// runs it (with the held-out evaluation). Judged on the CPU time of all its threads, which a
// machine shared with other jobs does not inflate much: under 60 s of CPU is under 60 s of wall
// time on 2 idle cores whatever the split (2026-12-21: about 24 s, 54 s wall at a load of 10).
TEST(AnyArm, SevenJointSynthesisUnderAMinute) {
  const std::string out = tempPath("iiwa7.yaml");
  const auto cpu = [] {
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  const double c0 = cpu();
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = teleomap::test::runCli("synthesize " + fixture("iiwa7.urdf") + " --out " + out);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double used = cpu() - c0;
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_LT(used, 60.0) << r.output;
  std::cout << "synthesize iiwa7.urdf (7 joints, with the held-out evaluation): " << used << " s CPU, " << wall << " s wall\n";
  fs::remove(out);
}

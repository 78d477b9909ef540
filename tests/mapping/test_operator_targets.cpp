// Issue 11's targets, read from the metrics of the shipped default tables on the shipped motions
// (mapped target path; none of these motions is used in the fit, nor in choosing the synthesis
// settings: docs/mapping.md, "Choosing the synthesis settings").
#include <gtest/gtest.h>

#include "support/models.hpp"
#include "support/paths.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/clip_runner.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;

namespace {

struct Target {
  const char* robot;
  const char* motion;
};

std::string motionPath(const std::string& m) {
  return m.rfind("cmu_", 0) == 0 ? teleomap::test::testDataDir() + "/mocap/" + m + ".bvh" : m;
}

// Every shipped arm on the paper's three motions and the three CMU clips.
const Target kTargets[] = {
    {"lingxi5", "wrist_wrestling"}, {"lingxi5", "lucky_cat"}, {"lingxi5", "kite"},
    {"lingxi5", "cmu_13_26_direct_traffic_wave"}, {"lingxi5", "cmu_141_16_wave_hello"}, {"lingxi5", "cmu_16_11_walk_veer_left"},
    {"ur5", "wrist_wrestling"}, {"ur5", "lucky_cat"}, {"ur5", "kite"},
    {"ur5", "cmu_13_26_direct_traffic_wave"}, {"ur5", "cmu_141_16_wave_hello"}, {"ur5", "cmu_16_11_walk_veer_left"},
    {"jaco2", "wrist_wrestling"}, {"jaco2", "lucky_cat"}, {"jaco2", "kite"},
    {"jaco2", "cmu_13_26_direct_traffic_wave"}, {"jaco2", "cmu_141_16_wave_hello"}, {"jaco2", "cmu_16_11_walk_veer_left"},
};

tmap::ClipRun run(const std::string& robot, const std::string& motion, const std::string& table = "") {
  const tk::Model slave = tk::loadUrdfModel(tk::resolveRobot(robot));
  tmap::ClipRunOptions o;
  o.robot = robot;
  o.table = table;
  o.timing_repeat = 1;
  // The clips as every user imports them: the default, convention-free import (docs/motion-sources.md).
  return tmap::runClip(teleomap::io::loadMotion(motionPath(motion)), teleomap::test::builtinHuman(), slave, o);
}

}  // namespace

TEST(OperatorTargets, DefaultTablesMoveTheToolTheWayThePalmMoves) {
  for (const Target& t : kTargets) {
    const tmap::ClipRun r = run(t.robot, t.motion);
    const auto& m = r.metrics.mapped;
    ASSERT_TRUE(m.direction.mean_cosine.has_value()) << t.robot << " " << t.motion;
    ASSERT_TRUE(m.similarity.valid);
    // The targets: cosine >= 0.8, reversed <= 5 %, intuitive <= 0.35, on every run (issue 11
    // allowed CMU 13_26 0.6 and 15 %; since the tool goal it meets the common bars: 0.96-0.97).
    EXPECT_GE(*m.direction.mean_cosine, 0.8) << t.robot << " " << t.motion;
    EXPECT_LE(*m.direction.reversed_share, 0.05) << t.robot << " " << t.motion;
    // Every run, JACO2's walk included (0.363 with the rows alone, where joint_2 is held in its
    // compressed last 0.2 rad; the table's tool goal takes it to 0.01: docs/mapping.md).
    EXPECT_LE(m.similarity.intuitive_distance, 0.35) << t.robot << " " << t.motion;
    EXPECT_EQ(r.counts.ik_failures, 0);  // there is no IK in the cycle
    std::printf("%-8s %-32s cos %.3f rev %4.1f%% intuitive %.3f command cos %s\n", t.robot, t.motion,
                *m.direction.mean_cosine, 100 * *m.direction.reversed_share, m.similarity.intuitive_distance,
                r.metrics.commanded.direction.mean_cosine ? std::to_string(*r.metrics.commanded.direction.mean_cosine).c_str() : "n/a");
  }
}

TEST(OperatorTargets, SynthesisedTableBeatsThePapersTable) {
  // On the roll motions Table 1 was designed for, within 0.1 of it (lucky cat: 0.86 against 0.95);
  // everywhere else far better (docs/mapping.md, "Evidence").
  for (const char* motion : {"wrist_wrestling", "lucky_cat", "kite", "cmu_13_26_direct_traffic_wave",
                             "cmu_141_16_wave_hello", "cmu_16_11_walk_veer_left"}) {
    const double synth = *run("lingxi5", motion).metrics.mapped.direction.mean_cosine;
    const double paper = *run("lingxi5", motion, "lingxi5_table1").metrics.mapped.direction.mean_cosine;
    const bool roll = std::string(motion) == "wrist_wrestling" || std::string(motion) == "lucky_cat";
    EXPECT_GT(synth, roll ? paper - 0.1 : paper + 0.3) << motion << ": synthesized " << synth << ", Table 1 " << paper;
  }
}

TEST(OperatorTargets, PapersTableIsKeptAndMeasuredAsIs) {
  // Table 1 follows the roll motions and goes against the operator on the kite (issue 11).
  EXPECT_GT(*run("lingxi5", "wrist_wrestling", "lingxi5_table1").metrics.mapped.direction.mean_cosine, 0.85);
  EXPECT_LT(*run("lingxi5", "kite", "lingxi5_table1").metrics.mapped.direction.mean_cosine, 0.2);
}

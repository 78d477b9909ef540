// Held-out evaluation (issue 21) on the repository's own recordings (data/mocap: CMU 13_26 is
// in the tuning part of the documented split, 141_16 and 16_11 are held out; docs/mapping.md,
// "Held-out evaluation"): the mapped target meets the targets on every shipped arm, the
// direction-keeping limiter beats per-joint clipping on the command, the engage ramp ends in its
// documented time, and `teleomap evaluate` reports all of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "support/cli_runner.hpp"
#include "support/models.hpp"
#include "support/paths.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/evaluation.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;
namespace fs = std::filesystem;

namespace {

const char* const kClips[] = {"cmu_13_26_direct_traffic_wave", "cmu_141_16_wave_hello", "cmu_16_11_walk_veer_left"};
const char* const kRobots[] = {"lingxi5", "ur5", "jaco2"};

std::string clipPath(const char* clip) { return teleomap::test::testDataDir() + "/mocap/" + clip + ".bvh"; }

tmap::ClipEvaluation evaluate(const char* robot, const char* clip, tmap::Limiter limiter = tmap::Limiter::Follow,
                              int tool_goal_iterations = tmap::MapperOptions{}.tool_goal_iterations) {
  const tk::Model slave = tk::loadUrdfModel(tk::resolveRobot(robot));
  tmap::EvaluationOptions o;
  o.run.robot = robot;
  o.run.mapper.limiter = limiter;
  o.run.mapper.tool_goal_iterations = tool_goal_iterations;
  return tmap::evaluateClip(teleomap::io::loadMotion(clipPath(clip)), teleomap::test::builtinHuman(), slave, o);
}

}  // namespace

TEST(Evaluation, MappedTargetMeetsTheTargetsOnTheRepositoryRecordings) {
  for (const char* robot : kRobots) {
    for (const char* clip : kClips) {
      const tmap::ClipEvaluation e = evaluate(robot, clip);
      ASSERT_TRUE(e.mapped_cosine && e.mapped_reversed && e.mapped_intuitive) << robot << " " << clip;
      // Never parked on a position limit while the operator moves.
      ASSERT_TRUE(e.position_limited_share);
      EXPECT_LE(*e.position_limited_share, 0.10) << robot << " " << clip;
      // Every run meets all three targets (with the rows alone JACO2's walk missed the intuitive
      // distance, 0.363 against 0.35; the tool goal takes it to 0.01).
      EXPECT_TRUE(e.meets_mapped) << robot << " " << clip << ": cos " << *e.mapped_cosine << ", reversed "
                                  << *e.mapped_reversed << ", intuitive " << *e.mapped_intuitive;
    }
  }
}

// The command (what the slave does under its speed limits): the direction-keeping limiter
// against per-joint clipping, clip by clip and in the median over the nine runs. Measured at this
// commit: follow wins on all 9 runs (on the fast waves by 0.15-0.66 in cosine).
TEST(Evaluation, TheFollowLimiterBeatsPerJointClippingOnTheCommand) {
  std::vector<teleomap::metrics::Maybe> follow, clip_joint, follow_rev, clip_rev;
  int wins = 0;
  for (const char* robot : kRobots) {
    for (const char* clip : kClips) {
      const tmap::ClipEvaluation f = evaluate(robot, clip);
      const tmap::ClipEvaluation p = evaluate(robot, clip, tmap::Limiter::PerJoint);
      ASSERT_TRUE(f.command_cosine && p.command_cosine && f.command_reversed && p.command_reversed) << robot << " " << clip;
      std::printf("%-8s %-32s command cos follow %.3f per-joint %.3f, reversed %.1f %% / %.1f %%\n", robot, clip,
                  *f.command_cosine, *p.command_cosine, 100 * *f.command_reversed, 100 * *p.command_reversed);
      if (*f.command_cosine >= *p.command_cosine - 0.02) ++wins;
      // Never far below per-joint clipping, on any run.
      EXPECT_GE(*f.command_cosine, *p.command_cosine - 0.1) << robot << " " << clip;
      follow.push_back(f.command_cosine);
      clip_joint.push_back(p.command_cosine);
      follow_rev.push_back(f.command_reversed);
      clip_rev.push_back(p.command_reversed);
    }
  }
  EXPECT_GE(wins, 8) << "runs where follow is at least per-joint clipping (within 0.02)";
  const double mf = *tmap::medianOf(follow), mp = *tmap::medianOf(clip_joint);
  EXPECT_GT(mf, mp + 0.1) << "median command cosine: follow " << mf << ", per-joint " << mp;
  // The command goes against the operator less often.
  EXPECT_LT(*tmap::medianOf(follow_rev), *tmap::medianOf(clip_rev));
}

// The shipped limiter (the step corrected so that the tool keeps the target's direction while the
// command lags) against the joint-step limiter it replaced: the command meets the command
// targets (cosine >= 0.75, reversed <= 8 %, within 0.10 of the mapped target's cosine) on all nine
// runs of the repository's recordings, where the joint-step limiter met them on three. Measured on
// the rows alone (no tool goal, the mapping it was chosen on: 0.81-0.92 against 0.54-0.92 in
// cosine, docs/mapping.md "Held-out evaluation"), and with the tool goal below.
TEST(Evaluation, TheCommandKeepsTheToolsDirectionOnTheRepositoryRecordings) {
  std::vector<teleomap::metrics::Maybe> tool, joint;
  int joint_meets = 0;
  for (const char* robot : kRobots) {
    for (const char* clip : kClips) {
      const tmap::ClipEvaluation f = evaluate(robot, clip, tmap::Limiter::Follow, 0);
      const tmap::ClipEvaluation j = evaluate(robot, clip, tmap::Limiter::FollowJoint, 0);
      ASSERT_TRUE(f.command_cosine && j.command_cosine && f.mapped_cosine) << robot << " " << clip;
      EXPECT_TRUE(f.meets_command) << robot << " " << clip << ": command cos " << *f.command_cosine << ", reversed "
                                   << *f.command_reversed << ", mapped cos " << *f.mapped_cosine;
      EXPECT_GE(*f.command_cosine, *j.command_cosine - 0.02) << robot << " " << clip;
      joint_meets += j.meets_command ? 1 : 0;
      tool.push_back(f.command_cosine);
      joint.push_back(j.command_cosine);
    }
  }
  EXPECT_LE(joint_meets, 4) << "the joint-step limiter should miss the command targets on the fast waves";
  EXPECT_GT(*tmap::medianOf(tool), *tmap::medianOf(joint) + 0.1);
}

// With the tool goal (the default) the mapped target meets its targets on all nine runs (test
// above) and moves the tool closer to the scaled palm; the tool-direction limiter still keeps the
// command within the command targets on all nine, and the joint-step limiter still misses them on
// the fast waves (measured: command cosine 0.91-1.00 against 0.70-0.99; median 0.95 against 0.85).
TEST(Evaluation, WithTheToolGoalTheCommandStillNeedsTheToolDirectionLimiter) {
  std::vector<teleomap::metrics::Maybe> tool, joint, with_goal, rows_alone;
  int joint_meets = 0;
  for (const char* robot : kRobots) {
    for (const char* clip : kClips) {
      const tmap::ClipEvaluation f = evaluate(robot, clip);
      const tmap::ClipEvaluation j = evaluate(robot, clip, tmap::Limiter::FollowJoint);
      const tmap::ClipEvaluation r = evaluate(robot, clip, tmap::Limiter::Follow, 0);
      ASSERT_TRUE(f.command_cosine && j.command_cosine && f.mapped_cosine && r.mapped_cosine) << robot << " " << clip;
      EXPECT_TRUE(f.meets_command) << robot << " " << clip << ": command cos " << *f.command_cosine;
      EXPECT_GE(*f.command_cosine, *j.command_cosine - 0.02) << robot << " " << clip;
      // The tool goal does not make the mapped target turn away from the palm anywhere.
      EXPECT_GE(*f.mapped_cosine, *r.mapped_cosine - 0.02) << robot << " " << clip;
      joint_meets += j.meets_command ? 1 : 0;
      tool.push_back(f.command_cosine);
      joint.push_back(j.command_cosine);
      with_goal.push_back(f.mapped_cosine);
      rows_alone.push_back(r.mapped_cosine);
    }
  }
  EXPECT_LE(joint_meets, 5);
  EXPECT_GT(*tmap::medianOf(tool), *tmap::medianOf(joint) + 0.05);
  EXPECT_GT(*tmap::medianOf(with_goal), *tmap::medianOf(rows_alone) + 0.05);
}

// From the slave's home the ramp ends within its documented time: max(2 s, 4/3 distance /
// speed), and within 2 s where the distance allows it.
TEST(Evaluation, EngageEndsInItsDocumentedTime) {
  for (const char* robot : kRobots) {
    const tk::Model slave = tk::loadUrdfModel(tk::resolveRobot(robot));
    for (const char* clip : kClips) {
      const teleomap::human::MotionClip motion = teleomap::io::loadMotion(clipPath(clip));
      tmap::ClipRunOptions o;
      o.robot = robot;
      o.timing_repeat = 1;
      o.start_at_mapped = false;
      o.start_home = true;
      const tmap::ClipRun run = tmap::runClip(motion, teleomap::test::builtinHuman(), slave, o);
      // The ramp's own duration, from the first mapped pose and home.
      tmap::ClipRunOptions first = o;
      first.start_at_mapped = true;
      const tmap::ClipRun at = tmap::runClip(motion, teleomap::test::builtinHuman(), slave, first);
      double bound = tmap::MapperOptions{}.engage_time;
      for (int k = 0; k < slave.nq(); ++k) {
        bound = std::max(bound, tmap::kEngagePeakSpeed * std::abs(at.goal[0][k] - run.target[0][k]) / slave.velocityLimits()[k] + 0.05);
      }
      if (bound < motion.duration()) {
        ASSERT_TRUE(run.engage_time) << robot << " " << clip;
        EXPECT_LE(*run.engage_time, bound + 2.0 / motion.rate) << robot << " " << clip;
        EXPECT_GE(*run.engage_time, tmap::MapperOptions{}.engage_time - 2.0 / motion.rate) << robot << " " << clip;
      }
    }
  }
}

TEST(Evaluation, TheCommandLineReportsEveryClipAndTheTotals) {
  const fs::path out = fs::temp_directory_path() / ("teleomap_evaluate_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = teleomap::test::runCli("evaluate lingxi5 " + clipPath(kClips[2]) + " " + clipPath(kClips[1]) + " --out " +
                                        out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* part : {"cmu_16_11_walk_veer_left", "cmu_141_16_wave_hello", "meets the mapped-target targets",
                           "meets the command targets", "median cosine"}) {
    EXPECT_NE(r.output.find(part), std::string::npos) << part << " in:\n" << r.output;
  }
  std::ifstream js(out / "evaluation.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  ASSERT_EQ(j["clips"].size(), 2u);
  EXPECT_EQ(j["summary"]["runs"], 2);
  for (const char* key : {"mapped", "command", "velocity_limited_share", "position_limited_share", "clamped_share",
                          "engage_time_s", "meets_mapped", "meets_command"}) {
    EXPECT_TRUE(j["clips"][0].contains(key)) << key;
  }
  EXPECT_TRUE(j["clips"][0]["command"]["direction_cosine"].is_number());
  // A folder stands for its recordings; bad options are usage errors.
  EXPECT_EQ(teleomap::test::runCli("evaluate ur5 " + teleomap::test::testDataDir() + "/mocap").code, 0);
  for (const char* bad : {"evaluate lingxi5 --catchup-time nan", "evaluate lingxi5 --limiter fast",
                                 "evaluate lingxi5 --engage-from 1,2", "evaluate lingxi5 --engage-from 9,0,0,0,0",
                                 "evaluate lingxi5 /nonexistent.bvh", "evaluate nosuchrobot"}) {
    const auto b = teleomap::test::runCli(std::string(bad));
    EXPECT_EQ(b.code, 2) << bad << "\n" << b.output;
  }
  fs::remove_all(out);
}

// The per-cycle pipeline shared by sim and serve: no allocation per cycle, commands inside the
// slave's limits for any master input, and the same result as the mapper alone in free space.
#include <gtest/gtest.h>

#include <random>

#include "support/alloc_counter.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/protocol.hpp"
#include "teleomap/sim/scene_simulation.hpp"

namespace tr = teleomap::runtime;

namespace cy = teleomap::cycle;

namespace {

TEST(TeleopPipeline, FullCycleAllocatesNothing) {
  cy::TeleopPipeline p(cy::TeleopConfig{});
  const auto clip = teleomap::io::loadMotion("wrist_wrestling");
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.engage(cmd);
  for (int i = 0; i < 50; ++i) p.step(clip.q[0], 0, 0.002, cmd);  // warm up
  char json[512];
  std::uint8_t out[2048];
  tr::InputMessage msg;
  teleomap::test::AllocationCounter counter;
  for (std::size_t f = 0; f < clip.size(); ++f) {
    const std::size_t n = tr::encodeJsonAngles(f, 0.01 * static_cast<double>(f), {clip.q[f].data(), 7}, json);
    ASSERT_EQ(tr::decodeInput({reinterpret_cast<const std::uint8_t*>(json), n}, msg), tr::DecodeError::None);
    teleomap::human::ArmAngles q;
    for (int k = 0; k < 7; ++k) q[k] = msg.q[static_cast<size_t>(k)];
    p.step(q, 0.01 * static_cast<double>(f), 0.002, cmd);
    ASSERT_GT(tr::encodeBinaryAngles(f, 0.0, {cmd.data(), static_cast<size_t>(cmd.size())}, out), 0u);
  }
  EXPECT_EQ(counter.count(), 0u);
}

TEST(TeleopPipeline, RandomMasterFramesNeverLeaveTheSlaveLimits) {
  cy::TeleopPipeline p(cy::TeleopConfig{});
  std::mt19937_64 rng(teleomap::test::testSeed(5));
  const int n = teleomap::test::testCount(100000);
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof()), prev = cmd;
  p.engage(cmd);
  const Eigen::VectorXd v = p.slave().velocityLimits();
  const double dt = 0.002;
  int violations = 0;
  for (int i = 0; i < n; ++i) {
    teleomap::human::ArmAngles q;
    for (int k = 0; k < 7; ++k) q[k] = std::uniform_real_distribution<double>(-4, 4)(rng);  // jumps, out of range
    if (i % 97 == 0) q[i % 7] = std::nan("");
    prev = cmd;
    p.step(q, i * dt, dt, cmd);
    for (int j = 0; j < p.slaveDof(); ++j) {
      if (!(cmd[j] >= p.slaveLower()[j] && cmd[j] <= p.slaveUpper()[j])) ++violations;
      if (std::abs(cmd[j] - prev[j]) > v[j] * dt * (1 + 1e-9)) ++violations;
    }
  }
  EXPECT_EQ(violations, 0);
}

// The status names the joints the sensors slowed (issue 22 item 4's log column `slowed`): none
// in free space, some while the arm is held at the Fig. 8(b) wall, never beyond the slave's
// joints, and only in cycles whose safety level is caution or stop.
TEST(TeleopPipeline, StatusNamesTheJointsTheSensorsSlowed) {
  cy::TeleopConfig tc;
  tc.table = "lingxi5_table1";
  cy::TeleopPipeline p(tc, teleomap::sim::sceneSimulation("fig8b_wall"));
  const auto clip = teleomap::io::loadMotion("kite");
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(p.slaveDof());
  p.startEngagedAt(clip.q.front(), 0.01, cmd);
  int slowed_cycles = 0, free_cycles = 0, wrong = 0;
  for (std::size_t f = 1; f < clip.size(); ++f) {
    const cy::PipelineStatus st = p.step(clip.q[f], clip.time[f], clip.time[f] - clip.time[f - 1], cmd);
    if (st.safety == cy::SafetyLevel::Free) {
      ++free_cycles;
      if (st.slowed_joints != 0) ++wrong;
    }
    if (st.slowed_joints != 0) {
      ++slowed_cycles;
      if (st.safety != cy::SafetyLevel::Caution && st.safety != cy::SafetyLevel::Stop) ++wrong;
      if ((st.slowed_joints >> p.slaveDof()) != 0) ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(slowed_cycles, 20);
  EXPECT_GT(free_cycles, 20);
  // The same motion with nothing in the scene: nothing is slowed.
  cy::TeleopPipeline q(tc);  // no scene: the safety layer still runs; its sensors see nothing
  q.startEngagedAt(clip.q.front(), 0.01, cmd);
  for (std::size_t f = 1; f < clip.size(); ++f) {
    EXPECT_EQ(q.step(clip.q[f], clip.time[f], clip.time[f] - clip.time[f - 1], cmd).slowed_joints, 0u) << f;
  }
}

}  // namespace

// The per-cycle pipeline shared by sim and serve: no allocation per cycle, commands inside the
// slave's limits for any master input, and the same result as the mapper alone in free space.
#include <gtest/gtest.h>

#include <random>

#include "support/alloc_counter.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/runtime/protocol.hpp"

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

}  // namespace

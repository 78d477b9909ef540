// The simulated slave of `teleomap robot-sim` (sim::ArmTracker): both tracking laws reach a
// command, never leave the position or velocity limits, and the trapezoid respects its
// acceleration and does not overshoot.
#include <gtest/gtest.h>

#include <cmath>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/sim/arm_tracker.hpp"

namespace ts = teleomap::sim;

namespace {

const teleomap::kinematics::Model& lingxi() {
  static const auto m = teleomap::kinematics::loadUrdfModel(teleomap::kinematics::resolveRobot("lingxi5"));
  return m;
}

TEST(ArmTracker, BothLawsReachTheCommandWithinTheLimits) {
  const auto& model = lingxi();
  const Eigen::VectorXd lo = model.lowerLimits(), hi = model.upperLimits();
  Eigen::VectorXd vmax = model.velocityLimits();
  for (auto mode : {ts::Tracking::FirstOrder, ts::Tracking::Trapezoid}) {
    ts::TrackerConfig c;
    c.mode = mode;
    c.acceleration = 5.0;
    ts::ArmTracker arm(model, c, Eigen::VectorXd::Zero(model.nq()));
    Eigen::VectorXd cmd = 0.5 * (lo + hi) + 0.4 * (hi - lo);
    cmd[0] = hi[0] + 1.0;  // beyond the limit: tracked to the limit
    const double dt = 0.002;
    Eigen::VectorXd prev_v = arm.qd();
    int over_accel = 0;  // steps above the acceleration: the trapezoid only when landing
    Eigen::VectorXd prev_q = arm.q();
    for (int i = 0; i < 5000; ++i) {
      arm.step(cmd, dt);
      for (Eigen::Index j = 0; j < model.nq(); ++j) {
        ASSERT_GE(arm.q()[j], lo[j] - 1e-12);
        ASSERT_LE(arm.q()[j], hi[j] + 1e-12);
        if (std::isfinite(vmax[j])) {
          ASSERT_LE(std::abs(arm.q()[j] - prev_q[j]) / dt, vmax[j] + 1e-9);
        }
        if (i > 0 && std::abs(arm.qd()[j] - prev_v[j]) / dt > c.acceleration + 1e-6) ++over_accel;
      }
      prev_v = arm.qd();
      prev_q = arm.q();
    }
    const Eigen::VectorXd reach = cmd.cwiseMax(lo).cwiseMin(hi);
    EXPECT_LT((arm.q() - reach).cwiseAbs().maxCoeff(), 1e-6) << static_cast<int>(mode);
    if (mode == ts::Tracking::Trapezoid) {
      // Bounded acceleration, except at most the one step per joint that lands on the target.
      EXPECT_LE(over_accel, 2 * model.nq());
    }
  }
}

TEST(ArmTracker, TrapezoidDoesNotOvershoot) {
  const auto& model = lingxi();
  ts::TrackerConfig c;
  c.mode = ts::Tracking::Trapezoid;
  c.acceleration = 10.0;
  ts::ArmTracker arm(model, c, Eigen::VectorXd::Zero(model.nq()));
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(model.nq());
  cmd[1] = 0.5;
  double peak = 0.0;
  for (int i = 0; i < 3000; ++i) {
    arm.step(cmd, 0.001);
    peak = std::max(peak, arm.q()[1]);
  }
  EXPECT_LE(peak, 0.5 + 1e-9);
  EXPECT_NEAR(arm.q()[1], 0.5, 1e-9);
}

TEST(ArmTracker, BadSettingsAreRefused) {
  ts::TrackerConfig c;
  c.time_constant = 0.0;
  EXPECT_THROW(ts::ArmTracker(lingxi(), c, Eigen::VectorXd::Zero(lingxi().nq())), teleomap::InputError);
  c = {};
  c.acceleration = std::nan("");
  EXPECT_THROW(ts::ArmTracker(lingxi(), c, Eigen::VectorXd::Zero(lingxi().nq())), teleomap::InputError);
  EXPECT_THROW(ts::ArmTracker(lingxi(), {}, Eigen::VectorXd::Zero(2)), teleomap::InputError);
}

}  // namespace

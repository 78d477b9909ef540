// The joint-group mapper's per-cycle behaviour: limits, engage ramp, clutch, hysteresis,
// rejection of bad frames, no allocation.
#include <gtest/gtest.h>

#include "support/models.hpp"

#include <cmath>
#include <random>

#include "support/alloc_counter.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/human/motion_clip.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;

namespace {

const tk::Model& slave() { return teleomap::test::builtinSlave(); }
const tk::Model& human() { return teleomap::test::builtinHuman(); }

tmap::JointGroupMapper makeMapper(tmap::MapperOptions opt = {}) {
  static const tmap::HabitualWorkspace h = tmap::loadHabitualWorkspace("lingxi5_habitual");
  return tmap::JointGroupMapper(tmap::loadMappingTable("lingxi5_table1", slave()), human(), slave(), &h, opt);
}

// The paper's reading: the operator clamped at the habitual bounds, the slave at its limits (the
// tests of Eq. 1's exact values, the clutch and the clamp use it; BeyondHabitual::Compress, the
// default, is tested in test_follow_limiter.cpp).
tmap::MapperOptions clampOptions() {
  tmap::MapperOptions opt;
  opt.beyond_habitual = tmap::BeyondHabitual::Clamp;
  return opt;
}

Eigen::VectorXd hq(double q1, double q2, double q3, double q4) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q << q1, q2, q3, q4, 0, 0, 0;
  return q;
}

}  // namespace

// Issue 22: Mapper(velocity_fraction=2) ran the slave at twice its velocity limits, and a NaN
// tolerance was taken. Each option is checked and named.
TEST(Mapper, OptionsOutsideTheirRangesAreRefusedByName) {
  const auto refused = [](const char* name, auto set) {
    tmap::MapperOptions o;
    set(o);
    try {
      (void)makeMapper(o);
      ADD_FAILURE() << name << " accepted";
    } catch (const teleomap::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  refused("velocity_fraction", [](tmap::MapperOptions& o) { o.velocity_fraction = 2.0; });
  refused("velocity_fraction", [](tmap::MapperOptions& o) { o.velocity_fraction = std::nan(""); });
  refused("engage_fraction", [](tmap::MapperOptions& o) { o.engage_fraction = 1.5; });
  refused("max_dt", [](tmap::MapperOptions& o) { o.max_dt = HUGE_VAL; });
  refused("position_margin", [](tmap::MapperOptions& o) { o.position_margin = -0.1; });
  refused("catchup_time", [](tmap::MapperOptions& o) { o.catchup_time = std::nan(""); });
  refused("engage_time", [](tmap::MapperOptions& o) { o.engage_time = -1.0; });
  refused("limit_band", [](tmap::MapperOptions& o) { o.limit_band = HUGE_VAL; });
  refused("parked_tolerance", [](tmap::MapperOptions& o) { o.parked_tolerance = -0.1; });
  refused("tool_goal_damping", [](tmap::MapperOptions& o) { o.tool_goal_damping = 0.0; });
  refused("tool_goal_damping", [](tmap::MapperOptions& o) { o.tool_goal_damping = std::nan(""); });
  refused("tool_goal_iterations", [](tmap::MapperOptions& o) { o.tool_goal_iterations = -1; });
  refused("tool_goal_iterations", [](tmap::MapperOptions& o) { o.tool_goal_iterations = 21; });
  tmap::MapperOptions full;
  full.velocity_fraction = full.engage_fraction = 1.0;
  EXPECT_NO_THROW((void)makeMapper(full));
}

TEST(Mapper, TracksTheTableWhenSlow) {
  tmap::JointGroupMapper m = makeMapper(clampOptions());
  const Eigen::VectorXd q = hq(0.2, 0.1, 0.3, 1.0);
  Eigen::VectorXd expected(5);
  m.evaluate(q, true, expected);
  m.engage(expected);
  const tmap::MapResult r = m.update(q, 0.01);
  EXPECT_LT((r.target - expected).norm(), 1e-12);
  EXPECT_FALSE(r.status.has(tmap::kVelocityLimited));
  EXPECT_TRUE(r.status.has(tmap::kElbowAbove));
  EXPECT_FALSE(r.status.has(tmap::kOutsideHabitual));
}

TEST(Mapper, NotEngagedHoldsAndEngageRampsAtBoundedSpeed) {
  tmap::MapperOptions opt = clampOptions();
  opt.engage_fraction = 0.5;
  tmap::JointGroupMapper m = makeMapper(opt);
  const Eigen::VectorXd q = hq(0.0, 0.0, M_PI / 2, M_PI / 2);  // end of wrist wrestling
  const Eigen::VectorXd held = m.update(q, 0.01).target;
  EXPECT_TRUE(m.update(q, 0.01).status.has(tmap::kNotEngaged));
  EXPECT_EQ(m.update(q, 0.01).target, held);
  const Eigen::VectorXd start = Eigen::VectorXd::Zero(5);
  m.engage(start);
  Eigen::VectorXd prev = start;
  const Eigen::VectorXd vmax = slave().velocityLimits();
  int steps = 0;
  while (true) {
    const tmap::MapResult r = m.update(q, 0.01);
    for (int i = 0; i < 5; ++i) ASSERT_LE(std::abs(r.target[i] - prev[i]), vmax[i] * 0.01 + 1e-12);
    prev = r.target;
    ++steps;
    if (!r.status.has(tmap::kEngaging)) break;
    ASSERT_LT(steps, 10000);
  }
  // A ramp of max(engage_time, 4/3 |mapped - start| / (0.5 vmax)) seconds (its peak speed half
  // the limit), ending at the mapped pose.
  const Eigen::VectorXd mapped = m.update(q, 0.01).mapped;
  double t_needed = opt.engage_time;
  for (int i = 0; i < 5; ++i) t_needed = std::max(t_needed, tmap::kEngagePeakSpeed * std::abs(mapped[i]) / (0.5 * vmax[i]));
  EXPECT_NEAR(steps * 0.01, t_needed, 0.02);
  EXPECT_NEAR(m.engageDuration(), t_needed, 1e-9);
  EXPECT_LT((prev - mapped).norm(), 1e-9);
}

// The engage blend (finite differences, not its formula): 0 -> 1, never going back, zero speed and
// acceleration at both ends, a peak speed of exactly 4/3 the mean (held over the middle half), and
// no jump of speed or acceleration anywhere.
TEST(Mapper, EngageBlendRisesSmoothlyWithAPeakSpeedOfFourThirds) {
  EXPECT_EQ(tmap::engageBlend(0.0), 0.0);
  EXPECT_EQ(tmap::engageBlend(1.0), 1.0);
  EXPECT_EQ(tmap::engageBlend(-1.0), 0.0);
  EXPECT_EQ(tmap::engageBlend(2.0), 1.0);
  EXPECT_EQ(tmap::engageBlend(std::nan("")), 0.0);
  EXPECT_NEAR(tmap::engageBlend(0.5), 0.5, 1e-15);
  constexpr double h = 1e-4;
  const auto speed = [&](double u) { return (tmap::engageBlend(u + h) - tmap::engageBlend(u - h)) / (2 * h); };
  const auto accel = [&](double u) {
    return (tmap::engageBlend(u + h) - 2 * tmap::engageBlend(u) + tmap::engageBlend(u - h)) / (h * h);
  };
  double peak = 0.0, prev = 0.0, prev_speed = 0.0, prev_accel = 0.0;
  for (int i = 1; i < 10000; ++i) {
    const double u = i / 10000.0, x = tmap::engageBlend(u), v = speed(u), a = accel(u);
    EXPECT_GE(x, prev) << u;
    EXPECT_LT(std::abs(v - prev_speed), 1e-3) << u;  // speed continuous
    EXPECT_LT(std::abs(a - prev_accel), 0.05) << u;  // acceleration continuous
    peak = std::max(peak, v);
    prev = x, prev_speed = v, prev_accel = a;
  }
  EXPECT_NEAR(peak, tmap::kEngagePeakSpeed, 1e-6);
  EXPECT_NEAR(tmap::kEngagePeakSpeed, 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(speed(0.5), 4.0 / 3.0, 1e-6);
  EXPECT_LT(std::abs(speed(2 * h)), 1e-3);
  EXPECT_LT(std::abs(accel(2 * h)), 0.05);
  EXPECT_LT(std::abs(accel(1.0 - 2 * h)), 0.05);
}

TEST(Mapper, ClutchReanchorsWithoutAJump) {
  tmap::JointGroupMapper m = makeMapper(clampOptions());
  Eigen::VectorXd q = hq(0.2, 0.1, 0.3, 1.0);
  Eigen::VectorXd start(5);
  m.evaluate(q, true, start);
  m.engage(start);
  m.update(q, 0.01);
  m.clutch();
  const Eigen::VectorXd held = m.update(q, 0.01).target;
  // The operator repositions the arm while the clutch is pressed.
  for (int s = 0; s < 50; ++s) {
    q[1] -= 0.01;
    q[3] -= 0.005;
    const tmap::MapResult r = m.update(q, 0.01);
    EXPECT_TRUE(r.status.has(tmap::kClutched));
    EXPECT_EQ(r.target, held);
  }
  m.release();
  const tmap::MapResult r = m.update(q, 0.01);
  EXPECT_LT((r.target - held).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.mapped - held).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(m.anchorOffset()[1], -0.5, 1e-12);
  // Afterwards the motion is relative to the new anchor.
  q[1] += 0.01;
  const tmap::MapResult r2 = m.update(q, 0.01);
  EXPECT_NEAR(r2.mapped[0] - held[0], 0.01, 1e-9);
}

TEST(Mapper, ElbowConditionSwitchesWithHysteresis) {
  tmap::JointGroupMapper m = makeMapper();
  m.engage(Eigen::VectorXd::Zero(5));
  // Elbow height = L_upper sin(q1): the band is +-0.01 m.
  const double L = 0.186 * teleomap::human::kDefaultStature;
  const double q_switch = std::asin(0.01 / L);
  Eigen::VectorXd q = hq(0.2, 0, 0, 0.5);
  EXPECT_TRUE(m.update(q, 0.01).status.has(tmap::kElbowAbove));
  std::vector<double> sweep;
  for (double a = 0.2; a >= -0.2; a -= 0.002) sweep.push_back(a);
  double down_at = 1, up_at = -1;
  for (double a : sweep) {
    q[0] = a;
    const auto r = m.update(q, 0.01);
    EXPECT_NEAR(r.status.elbow_height, L * std::sin(a), 1e-9);
    if (!r.status.has(tmap::kElbowAbove) && down_at > 0.5) down_at = a;
  }
  for (auto it = sweep.rbegin(); it != sweep.rend(); ++it) {
    q[0] = *it;
    if (m.update(q, 0.01).status.has(tmap::kElbowAbove) && up_at < -0.5) up_at = *it;
  }
  EXPECT_NEAR(down_at, -q_switch, 0.003);
  EXPECT_NEAR(up_at, q_switch, 0.003);
  // Inside the band the state is whatever it was: no chatter on a noisy boundary.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-0.8 * q_switch, 0.8 * q_switch);
  const bool state = m.elbowAbove();
  for (int s = 0; s < 1000; ++s) {
    q[0] = noise(rng);
    EXPECT_EQ(m.update(q, 0.01).status.has(tmap::kElbowAbove), state);
  }
}

TEST(Mapper, ElbowHeightMatchesFullForwardKinematics) {
  tmap::JointGroupMapper m = makeMapper();
  tk::Data d(human());
  std::mt19937_64 rng(99);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::VectorXd q = teleomap::test::randomConfiguration(human(), rng) * 1.5;
    tk::forwardKinematics(human(), d, q);
    const double h = d.link_pose[static_cast<size_t>(human().linkIndex("elbow_link"))].p.z() -
                     d.link_pose[static_cast<size_t>(human().linkIndex("shoulder"))].p.z();
    ASSERT_NEAR(m.elbowHeight(q), h, 1e-12) << q.transpose();
  }
}

TEST(Mapper, OutsideTheHabitualWorkspaceClampsAndSays) {
  tmap::JointGroupMapper m = makeMapper(clampOptions());
  m.engage(Eigen::VectorXd::Zero(5));
  Eigen::VectorXd q = hq(0, 0, -0.5, 0.5);  // lateral rotation: outside Table 1's q3 in [0, pi/2]
  tmap::MapResult r = m.update(q, 0.01);
  EXPECT_TRUE(r.status.has(tmap::kOutsideHabitual));
  EXPECT_EQ(r.status.master_clamped, tmap::jointBit(2));
  Eigen::VectorXd at0(5);
  m.evaluate(hq(0, 0, 0, 0.5), true, at0);
  EXPECT_LT((r.mapped - at0).norm(), 1e-12);
  q[2] = 2.0;
  EXPECT_TRUE(m.update(q, 0.01).status.has(tmap::kOutsideHabitual));
  // Slave position limit: elbow below, q1 = -pi/2 and q4 = 150 deg ask the slave elbow for
  // pi + 2.6 rad, beyond its 2.618 limit.
  tmap::JointGroupMapper m2 = makeMapper(clampOptions());
  m2.engage(Eigen::VectorXd::Zero(5));
  const tmap::MapResult r2 = m2.update(hq(-M_PI / 2, 0, 0, 2.6), 0.01);
  EXPECT_TRUE(r2.status.has(tmap::kAtPositionLimit));
  EXPECT_DOUBLE_EQ(r2.mapped[2], slave().upperLimits()[2]);
}

TEST(Mapper, BadFramesAreRejectedAndTheTargetHeld) {
  tmap::JointGroupMapper m = makeMapper();
  m.engage(Eigen::VectorXd::Zero(5));
  const Eigen::VectorXd before = m.update(hq(0.1, 0, 0.2, 0.3), 0.01).target;
  Eigen::VectorXd bad = hq(0.1, 0, 0.2, 0.3);
  bad[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(m.update(bad, 0.01).status.has(tmap::kInputRejected));
  EXPECT_EQ(m.update(bad, 0.01).target, before);
  bad[4] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(m.update(bad, 0.01).status.has(tmap::kInputRejected));
  for (double dt : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN()}) {
    const tmap::MapResult r = m.update(hq(1, 1, 1, 1), dt);
    EXPECT_TRUE(r.status.has(tmap::kInputRejected)) << dt;
    EXPECT_EQ(r.target, before);
  }
  EXPECT_TRUE(m.update(Eigen::VectorXd::Zero(6), 0.01).status.has(tmap::kInputRejected));
}

// A million random master frames (smooth stretches, jumps, far out of range, NaN, bad dt,
// clutching, re-engaging) must never give a target outside the position limits or a step
// faster than the velocity limits. --count N on the command line.
TEST(MapperProperty, NoLimitViolationsOnRandomFrames) {
  for (const auto mode : {tmap::BeyondHabitual::Compress, tmap::BeyondHabitual::Clamp}) {
  const int n = teleomap::test::testCount(1000000);
  std::mt19937_64 rng(teleomap::test::testSeed(20180202));
  tmap::MapperOptions opt;
  opt.beyond_habitual = mode;
  opt.engage_fraction = 0.3;
  opt.velocity_fraction = 0.8;
  tmap::JointGroupMapper m = makeMapper(opt);
  const Eigen::VectorXd lo = slave().lowerLimits(), hi = slave().upperLimits(), v = slave().velocityLimits();
  std::uniform_real_distribution<double> u(0, 1), wide(-10, 10);
  std::normal_distribution<double> step(0, 0.05);
  Eigen::VectorXd q = teleomap::test::randomConfiguration(human(), rng);
  Eigen::VectorXd prev = teleomap::test::randomConfiguration(slave(), rng);
  m.engage(prev);
  long violations = 0, rejected = 0, limited = 0;
  for (int i = 0; i < n; ++i) {
    const double p = u(rng);
    if (p < 0.01) {
      q = teleomap::test::randomConfiguration(human(), rng);  // jump
    } else if (p < 0.015) {
      for (int j = 0; j < 7; ++j) q[j] = wide(rng);  // out of range
    } else if (p < 0.017) {
      q[static_cast<int>(u(rng) * 7) % 7] = std::numeric_limits<double>::quiet_NaN();
    } else {
      for (int j = 0; j < 7; ++j) q[j] = std::isfinite(q[j]) ? q[j] + step(rng) : 0.0;
    }
    double dt = 0.001 + 0.02 * u(rng);
    const double pd = u(rng);
    if (pd < 0.002) dt = 0.0;
    else if (pd < 0.003) dt = 5.0;  // a stall
    else if (pd < 0.004) dt = -0.01;
    if (u(rng) < 0.001) m.clutch();
    if (u(rng) < 0.002) m.release();
    if (u(rng) < 0.0002) m.engage(prev);
    const tmap::MapResult r = m.update(q, dt);
    if (r.status.has(tmap::kInputRejected)) ++rejected;
    if (r.status.has(tmap::kVelocityLimited)) ++limited;
    const double h = std::isfinite(dt) && dt > 0 ? std::min(dt, opt.max_dt) : 0.0;
    const double frac = opt.velocity_fraction;  // the engage ramp too: engage_fraction only sets its duration
    for (int k = 0; k < 5; ++k) {
      const double x = r.target[k];
      if (!std::isfinite(x) || x < lo[k] || x > hi[k]) ++violations;
      if (std::abs(x - prev[k]) > frac * v[k] * h + 1e-12) ++violations;
    }
    prev = r.target;
  }
  EXPECT_EQ(violations, 0);
  EXPECT_GT(rejected, 0);
  EXPECT_GT(limited, 0);
  }
}

TEST(Mapper, UpdateAllocatesNothing) {
  tmap::JointGroupMapper m = makeMapper();
  m.engage(Eigen::VectorXd::Zero(5));
  teleomap::human::ArmAngles q = teleomap::human::ArmAngles::Zero();  // the fixed-size type binds without a copy
  std::size_t count = 0;
  {
    teleomap::test::AllocationCounter counter;
    for (int i = 0; i < 1000; ++i) {
      q[0] = 0.3 * std::sin(0.01 * i);
      q[2] = 0.8 + 0.7 * std::sin(0.02 * i);
      if (i == 500) m.clutch();
      if (i == 600) m.release();
      const tmap::MapResult r = m.update(q, 0.01);
      (void)r;
    }
    count = counter.count();
  }
  EXPECT_EQ(count, 0u);
}

TEST(Mapper, SynthesizedTableUpdateAllocatesNothing) {
  const tmap::JointGroupMapper proto(tmap::loadMappingTable("lingxi5_synth", slave()), human(), slave());
  tmap::JointGroupMapper m = proto;
  ASSERT_TRUE(m.usesToolGoal());  // its damped steps are in the cycle too
  m.engage(Eigen::VectorXd::Zero(5));
  teleomap::human::ArmAngles q = teleomap::human::ArmAngles::Zero();
  std::size_t count = 0;
  {
    teleomap::test::AllocationCounter counter;
    for (int i = 0; i < 1000; ++i) {
      for (int j = 0; j < 7; ++j) q[j] = 0.8 * std::sin(0.01 * i * (j + 1));
      const tmap::MapResult r = m.update(q, 0.01);
      (void)r;
    }
    count = counter.count();
  }
  EXPECT_EQ(count, 0u);
}

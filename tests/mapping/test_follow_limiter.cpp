// The command under the slave's speed limits (issue 21): the direction-keeping limiter
// (mapping::followLimit), the mapper's bounded engage ramp, the map past the habitual workspace
// (compressed, not a wall) and the table's hand-edited layer (adjust:).
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "support/kdl_oracle.hpp"
#include "support/models.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/mapping/limits.hpp"

namespace tmap = teleomap::mapping;

namespace {

// The limiter without the jump rule: every lag pulled in over the time constant.
constexpr double kNoJump = std::numeric_limits<double>::infinity();

const teleomap::kinematics::Model& slave() { return teleomap::test::builtinSlave(); }
const teleomap::kinematics::Model& human() { return teleomap::test::builtinHuman(); }

tmap::SlaveLimits limitsOf(int n, double lo, double hi, double v) {
  tmap::SlaveLimits l;
  l.lower = Eigen::VectorXd::Constant(n, lo);
  l.upper = Eigen::VectorXd::Constant(n, hi);
  l.velocity = Eigen::VectorXd::Constant(n, v);
  return l;
}

// A table whose rows map the operator's joint q3 (upper-arm roll) onto the slave's base yaw and
// shoulder pitch with the given gains, and nothing else.
tmap::MappingTable rollTable(double k_yaw, double k_pitch, const std::string& extra = "") {
  return tmap::loadMappingTableFromString(
      fmt::format("rows:\n  - {{master: 3, slave: 1, k: {}}}\n  - {{master: 3, slave: 2, k: {}}}\n{}", k_yaw, k_pitch, extra),
      "roll_table", slave(), &human());
}

}  // namespace

// Random previous commands, targets, budgets and time steps: the command never leaves the
// position limits nor moves a joint further than its budget; when the catch-up is off and there
// is no lag, its step is parallel to the operator's (the direction is kept) and as large as the
// budget allows. --count N.
TEST(FollowLimitProperty, InsideTheLimitsAndAlongTheOperatorsStep) {
  const int n = teleomap::test::testCount(200000);
  std::mt19937_64 rng(teleomap::test::testSeed(2126));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  long violations = 0, bent = 0, checked_direction = 0;
  for (int c = 0; c < n; ++c) {
    const int nq = 1 + static_cast<int>(u(rng) * 7);
    tmap::SlaveLimits lim = limitsOf(nq, -2.0, 2.0, 1.0);
    for (int k = 0; k < nq; ++k) lim.velocity[k] = 0.05 + 3.0 * u(rng);
    const double dt = u(rng) < 0.05 ? 0.0 : 0.0005 + 0.05 * u(rng);
    const double fraction = 0.1 + u(rng);
    const double tau = u(rng) < 0.3 ? 1e9 : 5.0 * u(rng);
    Eigen::VectorXd prev(nq), prev_mapped(nq), mapped(nq), out(nq);
    for (int k = 0; k < nq; ++k) {
      prev[k] = -2.0 + 4.0 * u(rng);
      mapped[k] = -2.0 + 4.0 * u(rng);
      // A small step usually, a jump sometimes.
      prev_mapped[k] = u(rng) < 0.9 ? std::clamp(mapped[k] + 0.1 * (u(rng) - 0.5), -2.0, 2.0) : -2.0 + 4.0 * u(rng);
    }
    const bool no_lag = u(rng) < 0.3;
    if (no_lag) prev = prev_mapped;
    tmap::followLimit(prev, prev_mapped, mapped, lim, fraction, dt, tau, kNoJump, out);
    for (int k = 0; k < nq; ++k) {
      const double budget = fraction * lim.velocity[k] * dt;
      if (!std::isfinite(out[k]) || out[k] < lim.lower[k] || out[k] > lim.upper[k]) ++violations;
      if (std::abs(out[k] - prev[k]) > budget + 1e-12) ++violations;
    }
    if (no_lag && tau > 1e8 && dt > 0) {
      const Eigen::VectorXd step = out - prev, s = mapped - prev_mapped;
      if (s.norm() > 1e-9) {
        ++checked_direction;
        const double cosine = step.dot(s) / (step.norm() * s.norm() + 1e-300);
        // Along the operator's step, and scaled by the tightest joint: some joint uses its budget.
        double used = 0.0;
        for (int k = 0; k < nq; ++k) used = std::max(used, std::abs(step[k]) / (fraction * lim.velocity[k] * dt));
        const bool fits = (s.array().abs() <= fraction * lim.velocity.array() * dt).all();
        if (cosine < 1.0 - 1e-9 || (!fits && used < 1.0 - 1e-9) || (fits && (step - s).norm() > 1e-12)) ++bent;
      }
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_EQ(bent, 0);
  EXPECT_GT(checked_direction, n / 20);
}

// An operator faster than the slave: the command is the same motion smaller and in phase (its
// velocity never opposes the target's, its turning points are the target's), not a saturated
// path that lags behind; when the operator slows down it grows back to the full size.
TEST(FollowLimit, InPhaseOnAFastSineAndFullSizeAgainWhenSlow) {
  const tmap::SlaveLimits lim = limitsOf(1, -3.0, 3.0, 1.0);
  const double dt = 0.01, f_fast = 2.0, amp = 0.4;  // peak speed 2 pi f A = 5 rad/s: 5x the limit
  Eigen::VectorXd prev(1), prev_m(1), m(1), out(1), clip(1);
  prev.setZero();
  prev_m.setZero();
  Eigen::VectorXd clip_prev = prev;
  double max_follow = 0.0, max_clip_lag_err = 0.0;
  int opposed = 0, clip_opposed = 0;
  for (int i = 1; i <= 400; ++i) {  // 4 s of the fast sine
    m[0] = amp * std::sin(2 * M_PI * f_fast * i * dt);
    tmap::followLimit(prev, prev_m, m, lim, 1.0, dt, 5.0, kNoJump, out);
    tmap::rateLimit(clip_prev, m, lim, 1.0, dt, clip);
    const double vm = m[0] - prev_m[0], vc = out[0] - prev[0], vclip = clip[0] - clip_prev[0];
    if (i > 100 && vm * vc < -1e-12) ++opposed;
    if (i > 100 && vm * vclip < -1e-12) ++clip_opposed;
    if (i > 100) max_follow = std::max(max_follow, std::abs(out[0]));
    max_clip_lag_err = std::max(max_clip_lag_err, std::abs(clip[0] - m[0]));
    prev = out;
    prev_m = m;
    clip_prev = clip;
  }
  EXPECT_EQ(opposed, 0) << "the command moved against the operator";
  EXPECT_GT(clip_opposed, 20) << "per-joint clipping of the error should lag and oppose (the comparison)";
  EXPECT_GT(max_follow, 0.05);  // it does move: smaller, not frozen
  EXPECT_LT(max_follow, amp);
  // The operator slows to 0.2 Hz (peak 0.5 rad/s, within the limit): the command converges to the
  // full motion (catch-up time 5 s).
  double err_late = 0.0;
  for (int i = 1; i <= 3000; ++i) {
    m[0] = amp * std::sin(2 * M_PI * 0.2 * i * dt);
    tmap::followLimit(prev, prev_m, m, lim, 1.0, dt, 5.0, kNoJump, out);
    if (i > 2500) err_late = std::max(err_late, std::abs(out[0] - m[0]));
    prev = out;
    prev_m = m;
  }
  EXPECT_LT(err_late, 0.1 * amp);
}

// Two joints, one saturating: the per-joint clip bends the direction of the step, the follow
// limiter keeps it.
TEST(FollowLimit, KeepsTheDirectionWherePerJointClippingBendsIt) {
  tmap::SlaveLimits lim = limitsOf(2, -3.0, 3.0, 1.0);
  lim.velocity[1] = 0.2;
  Eigen::VectorXd prev = Eigen::VectorXd::Zero(2), m(2), out(2), clip(2);
  m << 0.01, 0.01;  // a 45-degree step, 1 rad/s on each joint at dt = 0.01: joint 1 saturates
  tmap::followLimit(prev, prev, m, lim, 1.0, 0.01, 5.0, kNoJump, out);
  tmap::rateLimit(prev, m, lim, 1.0, 0.01, clip);
  EXPECT_NEAR(out[0], out[1], 1e-15);
  EXPECT_NEAR(out[1], 0.002, 1e-15);
  EXPECT_GT(clip[0] - clip[1], 0.007);
}

// A jump of the target (the arm decomposition changing branch turns some slave joints by ~1 rad
// in one frame): the part of the lag beyond catchup_lag is closed at the speed the budget leaves,
// not over many time constants; the part within it still over the time constant.
TEST(FollowLimit, AJumpOfTheTargetIsClosedAtTheRemainingSpeed) {
  const tmap::SlaveLimits lim = limitsOf(2, -3.0, 3.0, 1.0);
  const double dt = 0.01, lag = 1.0;
  auto closeTime = [&](double catchup_lag) {
    Eigen::VectorXd prev = Eigen::VectorXd::Zero(2), m(2), out(2);
    m << 1.5, 0.0;  // the operator holds still after a 1.5 rad jump of joint 0's target
    for (int i = 1; i <= 5000; ++i) {
      tmap::followLimit(prev, m, m, lim, 1.0, dt, 5.0, catchup_lag, out);
      // Never faster than the limit, never past the target.
      EXPECT_LE(std::abs(out[0] - prev[0]), lim.velocity[0] * dt + 1e-12);
      EXPECT_LE(out[0], 1.5 + 1e-12);
      prev = out;
      if (std::abs(m[0] - out[0]) <= 0.05) return i * dt;
    }
    return 1e9;
  };
  const double t_jump = closeTime(lag), t_plain = closeTime(kNoJump);
  // 0.5 rad beyond the threshold at 1 rad/s (0.5 s), then 1 rad to 0.05 over tau = 5 s: ln(20) tau.
  EXPECT_NEAR(t_jump, 0.5 + 5.0 * std::log(1.0 / 0.05), 0.2);
  EXPECT_NEAR(t_plain, 5.0 * std::log(1.5 / 0.05), 0.2);
  // The mapper's option is validated: infinity allowed (never), 0 or NaN refused.
  tmap::MapperOptions o;
  o.catchup_lag = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(tmap::JointGroupMapper(rollTable(1.0, 0.0), human(), slave(), nullptr, o));
  for (double bad : {0.0, -1.0, std::nan("")}) {
    o.catchup_lag = bad;
    EXPECT_THROW(tmap::JointGroupMapper(rollTable(1.0, 0.0), human(), slave(), nullptr, o),
                 teleomap::InputError)
        << bad;
  }
}

// The engage ramp reaches a moving operator within a bounded time: engage_time, or longer only
// as the distance needs at the speed limits; the command stays within the limits throughout and
// does not jump where the ramp ends.
TEST(MapperEngage, ReachesAMovingOperatorInBoundedTime) {
  const tmap::MappingTable table = tmap::loadMappingTable("lingxi5_synth", slave());
  for (const double start_offset : {0.3, 2.0}) {
    tmap::MapperOptions opt;
    tmap::JointGroupMapper m(table, human(), slave(), nullptr, opt);
    const double dt = 0.01;
    const auto operatorAt = [](double t) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
      q << -0.6 + 0.3 * std::sin(2.0 * t), 0.2, 0.3 + 0.3 * std::sin(1.3 * t), 1.2, 1.5, 0, 0;
      return q;
    };
    const Eigen::VectorXd mapped0 = m.update(operatorAt(0), dt).mapped;
    Eigen::VectorXd start = mapped0;
    start[1] = std::max(start[1] - start_offset, slave().lowerLimits()[1]);
    m.engage(start);
    Eigen::VectorXd prev = start;
    const Eigen::VectorXd v = slave().velocityLimits();
    int engaging = 0;
    double max_step_ratio = 0.0;
    for (int i = 1; i <= 1000; ++i) {
      const tmap::MapResult r = m.update(operatorAt(i * dt), dt);
      if (r.status.has(tmap::kEngaging)) ++engaging;
      for (int k = 0; k < 5; ++k) max_step_ratio = std::max(max_step_ratio, std::abs(r.target[k] - prev[k]) / (v[k] * dt));
      prev = r.target;
    }
    const double bound = std::max(opt.engage_time, 1.05 * tmap::kEngagePeakSpeed * start_offset / v[1]);
    EXPECT_NEAR(engaging * dt, m.engageDuration(), 1.5 * dt);
    EXPECT_LE(m.engageDuration(), bound + 1e-9);
    EXPECT_GE(m.engageDuration(), opt.engage_time - 1e-9);
    EXPECT_LE(max_step_ratio, 1.0 + 1e-9);
  }
}

// Engaged where the operator is: no ramp at all.
TEST(MapperEngage, NoRampWhenStartedAtTheMappedPose) {
  tmap::JointGroupMapper m(tmap::loadMappingTable("lingxi5_synth", slave()), human(), slave());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q << -0.5, 0.2, 0.3, 1.0, 1.5, 0, 0;
  m.engage(m.update(q, 0.01).mapped);
  const tmap::MapResult r = m.update(q, 0.01);
  EXPECT_FALSE(r.status.has(tmap::kEngaging));
  EXPECT_LT((r.target - r.mapped).norm(), 1e-12);
}

// Past the habitual workspace the map goes on: an operator raising the upper-arm roll beyond its
// habitual bound keeps moving the slave (compressed, never past its limits, never parked on
// one), where the paper's reading (Clamp) stops it at the bound.
TEST(MapperBeyondHabitual, TheSlaveKeepsMovingWithTheHand) {
  const tmap::HabitualWorkspace hab = tmap::loadHabitualWorkspace("lingxi5_habitual", &human(), &slave());
  const tmap::MappingTable table = rollTable(1.5, 0.0);
  const double q3_hi = hab.masterRange("upper_arm_roll")->upper;
  for (const auto mode : {tmap::BeyondHabitual::Compress, tmap::BeyondHabitual::Clamp}) {
    tmap::MapperOptions opt;
    opt.beyond_habitual = mode;
    tmap::JointGroupMapper m(table, human(), slave(), &hab, opt);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    double last = -1e9;
    int moved = 0, steps = 0, parked = 0;
    for (double x = q3_hi - 0.2; x <= human().upperLimits()[2] + 0.5; x += 0.01, ++steps) {
      q[2] = x;
      const tmap::MapResult r = m.update(q, 0.01);
      const double y = r.mapped[0];
      EXPECT_LE(y, slave().upperLimits()[0] + 1e-12);
      if (x > q3_hi && y > last + 1e-9) ++moved;
      if (r.status.has(tmap::kAtPositionLimit)) ++parked;
      if (x > q3_hi) {
        EXPECT_TRUE(r.status.has(tmap::kOutsideHabitual));
      }
      last = y;
    }
    if (mode == tmap::BeyondHabitual::Compress) {
      EXPECT_GT(moved, steps - 25) << "the slave stopped while the hand moved on";
      EXPECT_EQ(parked, 0);
    } else {
      EXPECT_LE(moved, 1);  // the step across the bound, then nothing
    }
  }
}

// A slave output past its limits is compressed into the rest of its range: it approaches the
// limit without reaching it, and only then counts as at the limit.
TEST(MapperBeyondHabitual, SlaveOutputCompressedIntoItsRemainingRange) {
  tmap::JointGroupMapper m(rollTable(2.5, 0.0), human(), slave());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  double last = -1e9;
  for (double x = 0.0; x <= 1.6; x += 0.01) {
    q[2] = x;
    const double y = m.update(q, 0.01).mapped[0];
    EXPECT_LT(y, slave().upperLimits()[0]);
    EXPECT_GT(y, last);  // strictly increasing: no flat stretch on a limit
    last = y;
  }
  q[2] = 1.6;
  EXPECT_TRUE(m.update(q, 0.01).status.has(tmap::kInLimitBand));
}

// A joint compressed so deep that it follows less than parked_slope (10 %) of the table's motion
// counts as at its limit although it stays more than parked_tolerance (0.01 rad) short of it (a
// count by distance alone said 0 % of frames while the joint stood all but still); a shallow
// compression does not.
TEST(MapperBeyondHabitual, AJointAllButFrozenInTheBandCountsAsAtItsLimit) {
  tmap::JointGroupMapper m(rollTable(2.5, 0.0), human(), slave());
  const double upper = m.limits().upper[0];
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  Eigen::VectorXd raw(slave().nq());
  bool saw_shallow = false, saw_deep_but_short = false;
  for (double x = 0.0; x <= 3.0; x += 0.005) {
    q[2] = x;
    const tmap::MapResult r = m.update(q, 0.01);
    m.evaluate(q, m.elbowAbove(), raw);
    if (!r.status.has(tmap::kInLimitBand) || !(r.status.limit_band & 1u)) continue;
    // The band's knee and width: the output's compression is y = knee + w s((raw - knee) / w).
    const double y = r.mapped[0];
    const double w = std::min(m.options().limit_band, 0.25 * (upper - m.limits().lower[0]));
    const double knee = upper - w;
    const double u = (raw[0] - knee) / w;
    const double slope = std::pow(1.0 + u * u, -1.5);
    const bool flagged = (r.status.position_limited & 1u) != 0;
    EXPECT_EQ(flagged, slope < 0.1 || upper - y <= 0.01) << "x " << x << " u " << u;
    if (slope > 0.5) saw_shallow = true;
    if (slope < 0.1 && upper - y > 0.01) saw_deep_but_short = true;
  }
  EXPECT_TRUE(saw_shallow);
  EXPECT_TRUE(saw_deep_but_short);
  tmap::MapperOptions bad;
  bad.parked_slope = 0.0;
  EXPECT_THROW(tmap::JointGroupMapper(rollTable(2.5, 0.0), human(), slave(), nullptr, bad), teleomap::InputError);
}

// The hand-edited layer: sign, gain and offset act about the slave's home (the rows' output at
// the middle of the habitual workspace), the range narrows the limits; bad values are refused
// naming the key.
TEST(MapperAdjust, SignGainOffsetAndRangeAboutHome) {
  const tmap::HabitualWorkspace hab = tmap::loadHabitualWorkspace("lingxi5_habitual", &human(), &slave());
  tmap::MapperOptions opt;
  opt.beyond_habitual = tmap::BeyondHabitual::Clamp;  // the linear rows alone
  const tmap::JointGroupMapper plain(rollTable(0.5, 0.3), human(), slave(), &hab, opt);
  tmap::JointGroupMapper edited(
      rollTable(0.5, 0.3, "adjust:\n  base_yaw: {sign: -1, gain: 2}\n  shoulder_pitch: {offset: 0.1, range: [-0.5, 0.5]}\n"),
      human(), slave(), &hab, opt);
  tmap::JointGroupMapper p = plain;
  const double home_yaw = edited.adjustCentre()[0];
  EXPECT_NEAR(home_yaw, 0.5 * 0.5 * (hab.masterRange("upper_arm_roll")->lower + hab.masterRange("upper_arm_roll")->upper), 1e-12);
  EXPECT_EQ(edited.limits().lower[1], -0.5);
  EXPECT_EQ(edited.limits().upper[1], 0.5);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  for (const double x : {-0.8, 0.0, 0.4, 1.2}) {
    q[2] = x;
    const Eigen::VectorXd a = p.update(q, 0.01).mapped;
    const Eigen::VectorXd b = edited.update(q, 0.01).mapped;
    EXPECT_NEAR(b[0] - home_yaw, -2.0 * (a[0] - home_yaw), 1e-12);
    EXPECT_NEAR(b[1], std::clamp(a[1] + 0.1, -0.5, 0.5), 1e-12);
  }
  for (const auto& [text, key] : {std::pair{"adjust:\n  base_yaw: {sign: 2}\n", "sign"},
                                  {"adjust:\n  base_yaw: {gain: -1}\n", "gain"},
                                  {"adjust:\n  base_yaw: {gian: 1}\n", "gian"},
                                  {"adjust:\n  base_yaw: {range: [1, -1]}\n", "range"},
                                  {"adjust:\n  base_yaw: {range: [-9, 1]}\n", "limits"},
                                  {"adjust:\n  ghost_joint: {gain: 1}\n", "ghost_joint"}}) {
    try {
      rollTable(0.5, 0.3, text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const teleomap::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("roll_table:"), std::string::npos) << e.what();
    }
  }
}

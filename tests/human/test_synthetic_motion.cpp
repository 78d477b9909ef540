// The paper's synthetic motions (Figs. 6-8): poses, timing, hand paths.
#include <gtest/gtest.h>

#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/human/synthetic_motion.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace th = teleomap::human;
namespace tk = teleomap::kinematics;

namespace {
constexpr double kDeg = M_PI / 180.0;

double peakSpeed(const th::MotionClip& c, int k) {
  double v = 0;
  for (size_t i = 1; i < c.size(); ++i) {
    v = std::max(v, std::abs(c.q[i][k] - c.q[i - 1][k]) / (c.time[i] - c.time[i - 1]));
  }
  return v;
}

Eigen::Vector3d linkPos(const tk::Model& m, tk::Data& d, const th::ArmAngles& q, const char* link) {
  tk::forwardKinematics(m, d, q);
  return d.link_pose[static_cast<size_t>(m.linkIndex(link))].p;
}
}  // namespace

TEST(SyntheticMotion, WristWrestlingTurnsForearmFromUpToLeft) {
  const th::MotionClip c = th::makeSyntheticMotion("wrist_wrestling");
  ASSERT_GT(c.size(), 100u);
  EXPECT_EQ(c.rate, 100.0);
  EXPECT_EQ(c.time[0], 0.0);
  EXPECT_NEAR(c.time[1], 0.01, 1e-12);
  const tk::Model m = th::loadHumanArm();
  tk::Data d(m);
  const th::ArmAngles& a = c.q.front();
  const th::ArmAngles& b = c.q.back();
  EXPECT_EQ(a[0], 0.0);
  EXPECT_EQ(a[1], 0.0);
  EXPECT_NEAR(a[3], M_PI / 2, 1e-12);
  EXPECT_NEAR(a[2], 0.0, 1e-12);
  EXPECT_NEAR(b[2], M_PI / 2, 1e-12);
  // Forearm up at the start, horizontal to the left at the end; the elbow stays in front.
  const Eigen::Vector3d f0 = linkPos(m, d, a, "wrist_link") - linkPos(m, d, a, "elbow_link");
  const Eigen::Vector3d f1 = linkPos(m, d, b, "wrist_link") - linkPos(m, d, b, "elbow_link");
  EXPECT_GT(f0.normalized().z(), 0.999999);
  EXPECT_GT(f1.normalized().y(), 0.999999);
  // Smooth, and slow enough for a 1 rad/s slave (Table 1 scales q3 by at most 0.9).
  EXPECT_LT(peakSpeed(c, 2), 1.0);
  EXPECT_NEAR(peakSpeed(c, 2), 1.875 * (M_PI / 2) / 4.0, 0.01);
  ASSERT_EQ(c.reference_hand.size(), c.size());
  EXPECT_LT((c.reference_hand.back() - linkPos(m, d, b, "palm")).norm(), 1e-12);
}

TEST(SyntheticMotion, LuckyCatTurnsForearmFromUpToForward) {
  const th::MotionClip c = th::makeSyntheticMotion("lucky_cat");
  const tk::Model m = th::loadHumanArm();
  tk::Data d(m);
  const th::ArmAngles& a = c.q.front();
  const th::ArmAngles& b = c.q.back();
  EXPECT_NEAR(a[1], M_PI / 2, 1e-12);  // upper arm swung out to the right
  const Eigen::Vector3d elbow = linkPos(m, d, a, "elbow_link");
  EXPECT_LT(elbow.normalized().y(), -0.999999);
  const Eigen::Vector3d f0 = linkPos(m, d, a, "wrist_link") - elbow;
  const Eigen::Vector3d f1 = linkPos(m, d, b, "wrist_link") - linkPos(m, d, b, "elbow_link");
  EXPECT_GT(f0.normalized().z(), 0.999999);
  EXPECT_GT(f1.normalized().x(), 0.999999);
  EXPECT_LT(peakSpeed(c, 2), 1.0);
}

TEST(SyntheticMotion, KiteHandPathIsTheKiteWithinAMillimetre) {
  th::SyntheticOptions o;
  const th::MotionClip c = th::makeSyntheticMotion("kite", o);
  const tk::Model m = th::loadHumanArm(o.stature);
  tk::Data d(m);
  const auto corners = th::kiteCorners(o);
  ASSERT_EQ(corners.size(), 5u);
  ASSERT_EQ(c.reference_hand.size(), c.size());
  const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
  double worst = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3d p = linkPos(m, d, c.q[i], "palm");
    // Distance to the closed polygon of the kite.
    double dist = 1e9;
    for (size_t e = 0; e + 1 < corners.size(); ++e) {
      const Eigen::Vector3d ab = corners[e + 1] - corners[e];
      const double s = std::clamp((p - corners[e]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      dist = std::min(dist, (p - (corners[e] + s * ab)).norm());
    }
    worst = std::max(worst, dist);
    EXPECT_LT((p - c.reference_hand[i]).norm(), 1e-6) << "frame " << i;
    for (int k = 0; k < 7; ++k) {
      EXPECT_GE(c.q[i][k], lo[k] - 1e-9);
      EXPECT_LE(c.q[i][k], hi[k] + 1e-9);
    }
  }
  EXPECT_LT(worst, 1e-3);
  std::cout << "kite: worst distance of the FK palm from the kite " << worst << " m over " << c.size() << " frames\n";
  // It passes every corner and closes.
  for (const auto& corner : corners) {
    double best = 1e9;
    for (const auto& p : c.reference_hand) best = std::min(best, (p - corner).norm());
    EXPECT_LT(best, 1e-9);
  }
  EXPECT_LT((c.reference_hand.front() - c.reference_hand.back()).norm(), 1e-12);
  // Slow enough that Table 1 (q1 below the shoulder drives the slave elbow with k = -2) stays
  // under 1 rad/s on the slave.
  EXPECT_LT(peakSpeed(c, 0), 0.5);
  for (int k = 1; k < 4; ++k) EXPECT_LT(peakSpeed(c, k), 1.0) << "q" << k + 1;
  // Continuous angles: no jump bigger than the speed allows.
  for (size_t i = 1; i < c.size(); ++i) EXPECT_LT((c.q[i] - c.q[i - 1]).cwiseAbs().maxCoeff(), 0.02);
}

TEST(SyntheticMotion, KitePathIsClosedAndOnThePlane) {
  th::SyntheticOptions o;
  const auto path = th::kitePath(o, 10);
  EXPECT_EQ(path.size(), 41u);
  for (const auto& p : path) EXPECT_DOUBLE_EQ(p.x(), o.kite_distance);
  EXPECT_EQ(path.front(), path.back());
}

TEST(SyntheticMotion, OptionsAndErrors) {
  th::SyntheticOptions o;
  o.rate = 50;
  o.roll_back = true;
  o.cycles = 2;
  const th::MotionClip c = th::makeSyntheticMotion("wrist_wrestling", o);
  EXPECT_NEAR(c.duration(), 2 * o.hold + 4 * o.roll_duration, 1e-9);
  EXPECT_NEAR(c.q.back()[2], 0.0, 1e-12);
  EXPECT_THROW(th::makeSyntheticMotion("nope"), teleomap::InputError);
  o.rate = 0;
  EXPECT_THROW(th::makeSyntheticMotion("kite", o), teleomap::InputError);
  th::SyntheticOptions far;
  far.kite_distance = 0.9;
  EXPECT_THROW(th::makeSyntheticMotion("kite", far), teleomap::InputError);
}

TEST(MotionSource, LoadsBuiltinNames) {
  const auto names = teleomap::io::builtinMotionNames();
  for (const char* n : {"wrist_wrestling", "lucky_cat", "kite"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    const th::MotionClip c = teleomap::io::loadMotion(n);
    EXPECT_EQ(c.name, n);
    EXPECT_EQ(c.source, std::string("builtin:") + n);
    EXPECT_NO_THROW(th::validateMotionClip(c, n));
  }
  teleomap::io::MotionLoadOptions o;
  o.frame_rate_override = 200;
  EXPECT_EQ(teleomap::io::loadMotion("kite", o).rate, 200.0);
  EXPECT_THROW(teleomap::io::loadMotion("no_such_motion"), teleomap::InputError);
}

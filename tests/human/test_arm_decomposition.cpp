// The decomposition against the model's own forward kinematics (the URDF, through our FK).
#include <gtest/gtest.h>

#include <random>

#include "support/kdl_oracle.hpp"
#include "teleomap/human/arm_decomposition.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace th = teleomap::human;
namespace tk = teleomap::kinematics;

namespace {
constexpr double kDeg = M_PI / 180.0;

struct Fixture {
  tk::Model model = th::loadHumanArm();
  tk::Data data{model};
  th::ArmAngles lo = model.lowerLimits(), hi = model.upperLimits();
  const tk::Pose& pose(const char* link) { return data.link_pose[static_cast<size_t>(model.linkIndex(link))]; }
};
}  // namespace

TEST(ArmDecomposition, FramesAgreeWithUrdfForwardKinematics) {
  Fixture f;
  std::mt19937_64 rng(teleomap::test::testSeed(11));
  for (int i = 0; i < teleomap::test::testCount(500); ++i) {
    const th::ArmAngles q = teleomap::test::randomConfiguration(f.model, rng);
    tk::forwardKinematics(f.model, f.data, q);
    EXPECT_LT((f.pose("upper_arm").R - th::upperArmFrame(q[0], q[1], q[2])).norm(), 1e-12);
    EXPECT_LT((f.pose("elbow_link").R - th::elbowFrame(q)).norm(), 1e-12);
    EXPECT_LT((f.pose("hand").R - th::handFrame(q)).norm(), 1e-12);
  }
}

TEST(ArmDecomposition, RecoversRandomPosesFromForwardKinematics) {
  Fixture f;
  std::mt19937_64 rng(teleomap::test::testSeed(12));
  int checked = 0;
  const int n = teleomap::test::testCount(2000);
  for (int i = 0; i < n; ++i) {
    const th::ArmAngles q = teleomap::test::randomConfiguration(f.model, rng);
    // Away from the gimbal (q2 = 90 deg) the angles are unique; there only q1 -+ q3 is.
    if (std::abs(q[1] - M_PI / 2) < 1.5 * kDeg) continue;  // no previous frame: only the inner band
    tk::forwardKinematics(f.model, f.data, q);
    th::ArmSegments seg;
    seg.upper_arm = f.pose("elbow_link").p - f.pose("upper_arm").p;
    seg.forearm = f.pose("wrist_link").p - f.pose("elbow_link").p;
    seg.hand_frame = f.pose("hand").R;
    seg.upper_arm_frame = f.pose("upper_arm").R;
    const th::ArmAngles r = th::decomposeArm(seg, nullptr, f.lo, f.hi);
    for (int k = 0; k < 7; ++k) EXPECT_NEAR(r[k], q[k], 1e-9) << "q" << k + 1 << " case " << i;
    ++checked;
  }
  EXPECT_GE(checked, n * 9 / 10);
}

TEST(ArmDecomposition, GimbalKeepsPreviousShoulderPitch) {
  // Upper arm straight to the right: q1 and q3 turn about the same line.
  th::ArmAngles q;
  q << 0.3, M_PI / 2, 0.4, 1.2, 0.1, 0.2, 0.1;
  Fixture f;
  tk::forwardKinematics(f.model, f.data, q);
  th::ArmSegments seg;
  seg.upper_arm = f.pose("elbow_link").p;
  seg.forearm = f.pose("wrist_link").p - f.pose("elbow_link").p;
  seg.hand_frame = f.pose("hand").R;
  th::ArmAngles prev = q;
  prev[0] = 0.1;  // previous frame had q1 = 0.1
  th::DecompositionInfo info;
  const th::ArmAngles r = th::decomposeArm(seg, &prev, f.lo, f.hi, {}, &info);
  EXPECT_TRUE(info.gimbal);
  EXPECT_DOUBLE_EQ(r[0], 0.1);
  // The same arm: every frame of the chain coincides.
  EXPECT_LT((th::handFrame(r) - th::handFrame(q)).norm(), 1e-9);
  EXPECT_LT((th::elbowFrame(r).col(0) - th::elbowFrame(q).col(0)).norm(), 1e-9);
}

TEST(ArmDecomposition, StraightElbowTakesRollFromUpperArmFrame) {
  th::ArmAngles q;
  q << 0.2, 0.3, 0.7, 0.01, 0.0, 0.0, 0.0;
  th::ArmSegments seg;
  seg.upper_arm = th::upperArmFrame(q[0], q[1], q[2]).col(0);
  seg.forearm = th::elbowFrame(q).col(0);
  seg.upper_arm_frame = th::upperArmFrame(q[0], q[1], q[2]);
  th::ArmAngles lo = th::ArmAngles::Constant(-3), hi = th::ArmAngles::Constant(3);
  th::DecompositionInfo info;
  const th::ArmAngles r = th::decomposeArm(seg, nullptr, lo, hi, {}, &info);
  EXPECT_TRUE(info.straight_elbow);
  EXPECT_NEAR(r[2], 0.7, 1e-9);
  EXPECT_NEAR(r[3], 0.01, 1e-9);
}

TEST(ArmDecomposition, PalmIkReachesTargetsWithElbowDown) {
  Fixture f;
  th::ArmLengths len{0.3162, 0.2482, 0.0918};
  const int palm = f.model.linkIndex("palm");
  std::mt19937_64 rng(teleomap::test::testSeed(13));
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int solved = 0;
  for (int i = 0; i < teleomap::test::testCount(1000); ++i) {
    const Eigen::Vector3d p(0.2 + 0.3 * (u(rng) + 0.5), u(rng), u(rng));
    for (double swivel : {0.0, 0.5}) {
      auto q = th::palmPositionIk(p, len, swivel, nullptr, f.lo, f.hi);
      if (!q) {
        EXPECT_GT(p.norm(), 0.3162 + 0.34 - 1e-6);
        continue;
      }
      tk::forwardKinematics(f.model, f.data, *q);
      EXPECT_LT((f.data.link_pose[static_cast<size_t>(palm)].p - p).norm(), 1e-9);
      // Swivel 0: the elbow is at the lowest point of its circle, so below the shoulder-palm line.
      const Eigen::Vector3d e = f.pose("elbow_link").p;
      const Eigen::Vector3d n = p.normalized();
      const Eigen::Vector3d off = e - e.dot(n) * n;
      if (swivel == 0.0) {
        EXPECT_LE(off.z(), 1e-12);
      }
      ++solved;
    }
  }
  EXPECT_GT(solved, 100);
}

TEST(ArmDecomposition, SweepThroughTheGimbalStaysContinuousAndClose) {
  // The upper arm sweeps past straight-right (q2 = 90 deg) at 0.5 deg distance, from below-front to
  // above-back; the exact q1 would turn by about 180 deg within a few frames.
  th::ArmAngles lo = th::ArmAngles::Constant(-4), hi = th::ArmAngles::Constant(4);
  th::ArmAngles prev;
  bool have_prev = false;
  double worst_dir = 0, worst_step = 0;
  int gimbal = 0;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double t = -1.0 + 2.0 * i / n;  // path parameter
    const double miss = 0.5 * M_PI / 180;
    // Directions near -y: a great-circle arc passing `miss` from it.
    const Eigen::Vector3d u = Eigen::Vector3d(std::sin(0.3 * t), -1.0, std::sin(miss) + 0.2 * t).normalized();
    th::ArmAngles qtrue;
    qtrue << 0, 0, 0, 1.0, 0, 0, 0;  // forearm: bent 1 rad, some direction
    th::ArmSegments seg;
    seg.upper_arm = u;
    seg.forearm = Eigen::Vector3d(0.3, -0.2, 0.9);
    th::DecompositionInfo info;
    const th::ArmAngles q = th::decomposeArm(seg, have_prev ? &prev : nullptr, lo, hi, {}, &info);
    gimbal += info.gimbal;
    const Eigen::Vector3d mu = th::upperArmFrame(q[0], q[1], q[2]).col(0);
    worst_dir = std::max(worst_dir, std::acos(std::clamp(mu.dot(u), -1.0, 1.0)));
    // The forearm is exact whatever q1 does.
    EXPECT_LT((th::elbowFrame(q).col(0) - seg.forearm.normalized()).norm(), 1e-9);
    if (have_prev) worst_step = std::max(worst_step, std::abs(std::remainder(q[0] - prev[0], 2 * M_PI)));
    prev = q;
    have_prev = true;
  }
  EXPECT_GT(gimbal, 0);
  EXPECT_LT(worst_dir, 3.0 * M_PI / 180);
  EXPECT_LT(worst_step, 0.1);  // the exact solution would jump by ~pi/2 per frame at the closest point
  std::cout << "gimbal sweep: worst upper-arm error " << worst_dir * 180 / M_PI << " deg, largest q1 step "
            << worst_step << " rad, " << gimbal << " frames in the band\n";
}

// The conventions of SPEC 1, pinned down on the built-in models.
#include <gtest/gtest.h>

#include "support/kdl_oracle.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

namespace tk = teleomap::kinematics;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Arm {
  tk::Model model;
  tk::Data data;
  explicit Arm(tk::Model m) : model(std::move(m)), data(model) {}
  const tk::Pose& at(const Eigen::VectorXd& q, const char* link) {
    tk::forwardKinematics(model, data, q);
    const int i = model.linkIndex(link);
    EXPECT_GE(i, 0) << link;
    return data.link_pose[static_cast<size_t>(i)];
  }
  Eigen::Vector3d pos(const Eigen::VectorXd& q, const char* link) { return at(q, link).p; }
};

Eigen::VectorXd humanQ(double q1, double q2, double q3, double q4, double q5 = 0, double q6 = 0,
                       double q7 = 0) {
  Eigen::VectorXd q(7);
  q << q1, q2, q3, q4, q5, q6, q7;
  return q;
}

TEST(HumanArm, SegmentLengthsFollowStature) {
  for (double H : {1.50, 1.70, 1.90}) {
    Arm arm(teleomap::human::loadHumanArm(H));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
    EXPECT_NEAR(arm.pos(zero, "elbow_link").x(), 0.186 * H, 1e-4);
    EXPECT_NEAR(arm.pos(zero, "wrist_link").x(), (0.186 + 0.146) * H, 1e-4);
    EXPECT_NEAR(arm.pos(zero, "palm").x(), (0.186 + 0.146 + 0.054) * H, 1e-4);
    EXPECT_NEAR(arm.pos(zero, "palm").y(), 0.0, 1e-15);
    EXPECT_NEAR(arm.pos(zero, "palm").z(), 0.0, 1e-15);
  }
  EXPECT_THROW(teleomap::human::loadHumanArm(0.3), teleomap::InputError);
}

TEST(HumanArm, ZeroPoseIsUpperArmForwardElbowStraight) {
  Arm arm(teleomap::human::loadHumanArm());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  const Eigen::Vector3d elbow = arm.pos(zero, "elbow_link");
  EXPECT_GT(elbow.x(), 0.3);
  EXPECT_NEAR(elbow.y(), 0, 1e-15);
  EXPECT_NEAR(elbow.z(), 0, 1e-15);
  // Palm down: the back of the hand (hand z axis) points up.
  EXPECT_NEAR(arm.at(zero, "hand").R.col(2).z(), 1.0, 1e-15);
}

TEST(HumanArm, PositiveShoulderPitchRaisesTheElbow) {
  Arm arm(teleomap::human::loadHumanArm());
  EXPECT_GT(arm.pos(humanQ(0.3, 0, 0, 0), "elbow_link").z(), 0.05);
  EXPECT_LT(arm.pos(humanQ(-0.3, 0, 0, 0), "elbow_link").z(), -0.05);
}

TEST(HumanArm, PositiveShoulderYawTurnsTheArmRight) {
  Arm arm(teleomap::human::loadHumanArm());
  EXPECT_LT(arm.pos(humanQ(0, 0.5, 0, 0), "elbow_link").y(), -0.1);
}

TEST(HumanArm, ElbowFlexionLiftsTheForearmAndUpperArmRollTurnsItLeft) {
  Arm arm(teleomap::human::loadHumanArm());
  // q4 = 90 deg, q3 = 0: the hand is straight above the elbow.
  const Eigen::VectorXd up = humanQ(0, 0, 0, 90 * kDeg);
  const Eigen::Vector3d e = arm.pos(up, "elbow_link");
  const Eigen::Vector3d w = arm.pos(up, "wrist_link");
  EXPECT_NEAR((w - e).normalized().z(), 1.0, 1e-12);
  EXPECT_GT(arm.pos(up, "palm").z(), e.z() + 0.3);
  // q3 = 90 deg then puts the forearm to the operator's left (+y), counter-clockwise as seen from
  // behind: the wrist-wrestling motion.
  const Eigen::VectorXd left = humanQ(0, 0, 90 * kDeg, 90 * kDeg);
  const Eigen::Vector3d d = (arm.pos(left, "wrist_link") - arm.pos(left, "elbow_link")).normalized();
  EXPECT_NEAR(d.y(), 1.0, 1e-12);
  // Half way, the forearm points up and left.
  const Eigen::VectorXd mid = humanQ(0, 0, 45 * kDeg, 90 * kDeg);
  const Eigen::Vector3d m = (arm.pos(mid, "wrist_link") - arm.pos(mid, "elbow_link")).normalized();
  EXPECT_GT(m.y(), 0.6);
  EXPECT_GT(m.z(), 0.6);
}

TEST(HumanArm, LuckyCatRollTurnsTheForearmForward) {
  Arm arm(teleomap::human::loadHumanArm());
  // Upper arm swung out to the right (q2 = 90 deg), elbow at 90: forearm up; the roll turns it
  // forward.
  const Eigen::VectorXd up = humanQ(0, 90 * kDeg, 0, 90 * kDeg);
  EXPECT_NEAR(arm.pos(up, "elbow_link").normalized().y(), -1.0, 1e-12);
  EXPECT_NEAR((arm.pos(up, "wrist_link") - arm.pos(up, "elbow_link")).normalized().z(), 1.0, 1e-12);
  const Eigen::VectorXd fwd = humanQ(0, 90 * kDeg, 90 * kDeg, 90 * kDeg);
  EXPECT_NEAR((arm.pos(fwd, "wrist_link") - arm.pos(fwd, "elbow_link")).normalized().x(), 1.0, 1e-12);
}

TEST(HumanArm, ForearmWristSigns) {
  Arm arm(teleomap::human::loadHumanArm());
  // q5 > 0 (supination): the thumb side (hand +y) rises.
  EXPECT_GT(arm.at(humanQ(0, 0, 0, 0, 0.5), "hand").R.col(1).z(), 0.4);
  // q6 > 0 lifts the hand.
  const Eigen::VectorXd q6 = humanQ(0, 0, 0, 0, 0, 0.5);
  EXPECT_GT(arm.pos(q6, "palm").z(), arm.pos(q6, "wrist_link").z() + 0.03);
  // q7 > 0 turns the hand to the right.
  const Eigen::VectorXd q7 = humanQ(0, 0, 0, 0, 0, 0, 0.5);
  EXPECT_LT(arm.pos(q7, "palm").y(), -0.03);
}

TEST(HumanArm, JointOrderAndLimitsFromRangeOfMotionTables) {
  const tk::Model m = teleomap::human::loadHumanArm();
  for (int k = 0; k < 7; ++k) EXPECT_EQ(m.coordinateName(k), teleomap::human::kJointNames[k]);
  EXPECT_NEAR(m.upperLimits()[3], 150 * kDeg, 1e-4);  // elbow flexion 150 (AAOS)
  EXPECT_NEAR(m.lowerLimits()[3], 0.0, 1e-12);
  EXPECT_GE(m.upperLimits()[2], 90 * kDeg);  // the paper's motions need 90 deg of roll
}

TEST(SlaveArm, ZeroPoseSignsAndReach) {
  Arm arm(tk::loadUrdfModel(tk::resolveRobot("lingxi5")));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(5);
  const Eigen::Vector3d shoulder = arm.pos(zero, "upper_arm_link");
  const double reach = (arm.pos(zero, "tool_link") - shoulder).norm();
  EXPECT_GE(reach, 1.2);
  EXPECT_LE(reach, 1.5);
  Eigen::VectorXd q = zero;
  q[1] = 0.3;  // shoulder pitch up
  EXPECT_GT(arm.pos(q, "forearm_link").z(), shoulder.z() + 0.1);
  q = zero;
  q[0] = 0.3;  // base yaw positive turns right, like the human shoulder yaw
  EXPECT_LT(arm.pos(q, "tool_link").y(), -0.2);
  q = zero;
  q[2] = M_PI / 2;  // elbow up
  EXPECT_NEAR((arm.pos(q, "wrist_link") - arm.pos(q, "forearm_link")).normalized().z(), 1.0, 1e-12);
}

}  // namespace

// data/robots/jaco2.urdf against Kinova's classic DH table built independently with KDL's own
// Frame::DH (the URDF was written from the same table; here KDL composes the rows itself).
#include <gtest/gtest.h>

#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/jntarray.hpp>
#include <random>

#include "support/kdl_oracle.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

namespace tk = teleomap::kinematics;

TEST(Jaco2, UrdfMatchesKinovasDhTable) {
  // JACO2 6 DOF (curved wrist): lengths [m], wrist bend aa = 30 deg.
  const double D1 = 0.2755, D2 = 0.4100, D3 = 0.2073, D4 = 0.0741, D5 = 0.0741, D6 = 0.1600, e2 = 0.0098;
  const double aa = M_PI / 6, sa = std::sin(aa), s2a = std::sin(2 * aa);
  const double d4b = D3 + sa / s2a * D4, d5b = sa / s2a * D4 + sa / s2a * D5, d6b = sa / s2a * D5 + D6;
  // Rows: a, alpha, d, and Kinova's angle -> DH angle: theta = sign q + offset.
  struct Row { double a, alpha, d, sign, offset; };
  const Row rows[6] = {{0, M_PI / 2, D1, -1, 0},         {D2, M_PI, 0, 1, -M_PI / 2},  {0, M_PI / 2, -e2, 1, M_PI / 2},
                       {0, 2 * aa, -d4b, 1, 0},          {0, 2 * aa, -d5b, 1, -M_PI}, {0, M_PI, -d6b, 1, M_PI / 2}};
  KDL::Chain chain;
  for (const Row& r : rows) {
    // The joint's scale is the DH sign; the offset goes into the DH angle of the fixed frame.
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ, r.sign), KDL::Frame::DH(r.a, r.alpha, r.d, r.offset)));
  }
  KDL::ChainFkSolverPos_recursive fk(chain);
  const tk::Model model = tk::loadUrdfModel(tk::resolveRobot("jaco2"));
  ASSERT_EQ(model.nq(), 6);
  tk::Data data(model);
  const int tool = model.linkIndex("tool_link");
  ASSERT_GE(tool, 0);
  std::mt19937_64 rng(teleomap::test::testSeed(7));
  double worst_p = 0, worst_r = 0;
  const int n = teleomap::test::testCount(2000);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd q = teleomap::test::randomConfiguration(model, rng);
    KDL::JntArray jq(6);
    for (int k = 0; k < 6; ++k) jq(static_cast<unsigned>(k)) = q[k];
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(jq, f), 0);
    tk::forwardKinematics(model, data, q);
    const tk::Pose& p = data.link_pose[static_cast<size_t>(tool)];
    for (int r = 0; r < 3; ++r) {
      worst_p = std::max(worst_p, std::abs(p.p[r] - f.p(static_cast<unsigned>(r))));
      for (int c = 0; c < 3; ++c) worst_r = std::max(worst_r, std::abs(p.R(r, c) - f.M(static_cast<unsigned>(r), static_cast<unsigned>(c))));
    }
  }
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
  // Reach: the arm straight out is D2 + d4b + d5b + d6b-ish; every pose stays inside the sum of the rows.
  double reach = 0;
  for (const Row& r : rows) reach += std::abs(r.a) + std::abs(r.d);
  EXPECT_LT(reach, 1.4);
}

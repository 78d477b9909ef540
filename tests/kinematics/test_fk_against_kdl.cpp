// Forward kinematics and every link Jacobian against Orocos KDL on the same URDF chain, and the
// Jacobians against finite differences of our own forward kinematics.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames_io.hpp>
#include <kdl/jntarray.hpp>
#include <random>

#include "support/alloc_counter.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

namespace tk = teleomap::kinematics;
using teleomap::test::dataPath;

namespace {

struct ChainCase {
  const char* file;
  const char* base;
  const char* tip;
  int nq;
};

class AgainstKdl : public ::testing::TestWithParam<ChainCase> {};

TEST_P(AgainstKdl, EveryLinkFrameAndJacobianMatchesKdl) {
  const ChainCase c = GetParam();
  const std::string xml = teleomap::test::readFile(dataPath(c.file));
  const tk::Model model = tk::loadUrdfModelFromString(xml, c.file, {c.base, c.tip, 1.0});
  ASSERT_EQ(model.nq(), c.nq);
  const KDL::Chain chain = teleomap::test::kdlChainFromUrdf(xml, c.base, c.tip);
  ASSERT_EQ(static_cast<int>(chain.getNrOfSegments()), model.numJoints());
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), model.nq());

  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac_solver(chain);
  tk::Data data(model);
  std::mt19937_64 rng(teleomap::test::testSeed(20261214));
  const int n = teleomap::test::testCount(10000);
  KDL::JntArray qk(chain.getNrOfJoints());
  KDL::Jacobian jk(chain.getNrOfJoints());
  KDL::Frame fk_frame;
  double worst_pos = 0, worst_rot = 0, worst_jac = 0;
  for (int trial = 0; trial < n; ++trial) {
    const Eigen::VectorXd q = teleomap::test::randomConfiguration(model, rng);
    for (int k = 0; k < model.nq(); ++k) qk(static_cast<unsigned>(k)) = q[k];
    tk::forwardKinematicsAndJacobians(model, data, q);
    for (int l = 1; l < model.numLinks(); ++l) {
      ASSERT_GE(fk.JntToCart(qk, fk_frame, l), 0);
      const auto& pose = data.link_pose[static_cast<size_t>(l)];
      for (int r = 0; r < 3; ++r) {
        worst_pos = std::max(worst_pos, std::abs(pose.p[r] - fk_frame.p(r)));
        for (int s = 0; s < 3; ++s) {
          worst_rot = std::max(worst_rot, std::abs(pose.R(r, s) - fk_frame.M(r, s)));
        }
      }
      ASSERT_GE(jac_solver.JntToJac(qk, jk, l), 0);
      const auto& J = data.link_jacobian[static_cast<size_t>(l)];
      for (int r = 0; r < 6; ++r) {
        for (int k = 0; k < model.nq(); ++k) {
          worst_jac = std::max(worst_jac, std::abs(J(r, k) - jk(static_cast<unsigned>(r), static_cast<unsigned>(k))));
        }
      }
    }
  }
  EXPECT_LE(worst_pos, 1e-12) << c.file;
  EXPECT_LE(worst_rot, 1e-12) << c.file;
  EXPECT_LE(worst_jac, 1e-12) << c.file;
}

TEST_P(AgainstKdl, JacobiansMatchFiniteDifferences) {
  const ChainCase c = GetParam();
  const tk::Model model = tk::loadUrdfModel(dataPath(c.file), {c.base, c.tip, 1.0});
  tk::Data data(model), plus(model), minus(model);
  std::mt19937_64 rng(teleomap::test::testSeed(7));
  const double h = 1e-6;
  const int n = teleomap::test::testCount(1000);
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jp(6, model.nq());
  for (int trial = 0; trial < n; ++trial) {
    const Eigen::VectorXd q = teleomap::test::randomConfiguration(model, rng);
    tk::forwardKinematicsAndJacobians(model, data, q);
    // A point fixed on each link but away from its origin, to exercise pointJacobian too.
    for (int l = 1; l < model.numLinks(); ++l) {
      const auto& pose = data.link_pose[static_cast<size_t>(l)];
      const Eigen::Vector3d local(0.03, -0.02, 0.05);
      tk::pointJacobian(model, data, l, pose * local, Jp);
      for (int k = 0; k < model.nq(); ++k) {
        Eigen::VectorXd qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        tk::forwardKinematics(model, plus, qp);
        tk::forwardKinematics(model, minus, qm);
        const auto& P = plus.link_pose[static_cast<size_t>(l)];
        const auto& M = minus.link_pose[static_cast<size_t>(l)];
        const Eigen::Vector3d v_fd = (P * local - M * local) / (2 * h);
        const Eigen::AngleAxisd dR(P.R * M.R.transpose());
        const Eigen::Vector3d w_fd = dR.axis() * dR.angle() / (2 * h);
        EXPECT_LT((Jp.col(k).head<3>() - v_fd).norm(), 1e-7) << c.file << " link " << l << " q" << k;
        EXPECT_LT((Jp.col(k).tail<3>() - w_fd).norm(), 1e-7) << c.file << " link " << l << " q" << k;
        const Eigen::Vector3d o_fd = (P.p - M.p) / (2 * h);
        EXPECT_LT((data.link_jacobian[static_cast<size_t>(l)].col(k).head<3>() - o_fd).norm(), 1e-7);
      }
    }
  }
}

TEST_P(AgainstKdl, HotPathAllocatesNothing) {
  const ChainCase c = GetParam();
  const tk::Model model = tk::loadUrdfModel(dataPath(c.file), {c.base, c.tip, 1.0});
  tk::Data data(model);
  Eigen::VectorXd q = model.neutralConfiguration();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.nq());
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jv(3, model.nq());
  teleomap::test::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    q[0] += 0.01;
    tk::forwardKinematicsAndJacobians(model, data, q);
    tk::pointJacobian(model, data, model.numLinks() - 1, data.link_pose.back().p, J);
    tk::pointLinearJacobian(model, data, model.numLinks() - 1, data.link_pose.back().p, Jv);
  }
  EXPECT_EQ(counter.count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    BuiltinArms, AgainstKdl,
    ::testing::Values(ChainCase{"robots/lingxi5.urdf", "base_link", "tool_link", 5},
                      ChainCase{"robots/human_right_arm.urdf", "shoulder", "palm", 7},
                      ChainCase{"robots/ur5.urdf", "base_link", "tool0", 6}),
    [](const ::testing::TestParamInfo<ChainCase>& param_info) {
      std::string s = param_info.param.file;
      s = s.substr(s.find('/') + 1);
      s = s.substr(0, s.find('.'));
      return s;
    });

// The UR5 URDF against its published DH parameters, through KDL's own DH frames: checks that the
// URDF we wrote is the arm it claims to be.
TEST(Ur5, UrdfEqualsPublishedDhParameters) {
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  KDL::Chain dh;
  for (int i = 0; i < 6; ++i) {
    dh.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(a[i], alpha[i], d[i], 0.0)));
  }
  KDL::ChainFkSolverPos_recursive fk(dh);
  const tk::Model model = tk::loadUrdfModel(dataPath("robots/ur5.urdf"));
  tk::Data data(model);
  std::mt19937_64 rng(11);
  KDL::JntArray qk(6);
  KDL::Frame f;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::VectorXd q = teleomap::test::randomConfiguration(model, rng);
    for (unsigned k = 0; k < 6; ++k) qk(k) = q[static_cast<int>(k)];
    tk::forwardKinematics(model, data, q);
    ASSERT_GE(fk.JntToCart(qk, f), 0);
    const auto& tip = data.link_pose.back();
    for (int r = 0; r < 3; ++r) {
      ASSERT_NEAR(tip.p[r], f.p(r), 1e-12);
      for (int s = 0; s < 3; ++s) ASSERT_NEAR(tip.R(r, s), f.M(r, s), 1e-12);
    }
  }
}

}  // namespace

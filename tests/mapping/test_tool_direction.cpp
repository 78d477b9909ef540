// The tool-direction limiter (issue 21, mapping/tool_direction.hpp): while the command lags the
// mapped target, the operator's joint step is corrected at the command's pose so that the tool
// moves as the target's tool does, and the catch-up is kept from bending the tool's path. Checked
// against forward kinematics by finite differences (not the Jacobians the code uses), on the
// shipped arms at random poses, lags and steps (seeded, --count N).
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <cmath>
#include <random>

#include "support/alloc_counter.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/limits.hpp"
#include "teleomap/mapping/tool_direction.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;

namespace {

const char* const kRobots[] = {"lingxi5", "ur5", "jaco2"};

tk::Model robot(const char* name) { return tk::loadUrdfModel(tk::resolveRobot(name)); }

Eigen::Vector3d toolAt(const tk::Model& m, tk::Data& d, const Eigen::VectorXd& q) {
  tk::forwardKinematics(m, d, q);
  return d.link_pose.back().p;
}

// The tool's motion for a joint step dq at q, by a central finite difference of forward kinematics.
Eigen::Vector3d toolMotion(const tk::Model& m, tk::Data& d, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  constexpr double h = 1e-6;
  return (toolAt(m, d, q + h * dq) - toolAt(m, d, q - h * dq)) / (2 * h);
}

tmap::SlaveLimits limitsOf(const tk::Model& m) {
  tmap::SlaveLimits l;
  l.lower = m.lowerLimits();
  l.upper = m.upperLimits();
  l.velocity = m.velocityLimits();
  return l;
}

double cosine(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.dot(b) / (a.norm() * b.norm()); }

// An arm with its limits and the workspaces the limiter and the finite differences need.
struct Arm {
  explicit Arm(const char* name) : m(robot(name)), lim(limitsOf(m)), d(m), ws(m) {}
  tk::Model m;
  tmap::SlaveLimits lim;
  tk::Data d;
  tmap::ToolStepWorkspace ws;
};

}  // namespace

// Without lag the step is the operator's, bit for bit (nothing computed); with lag, at the
// command's pose the corrected step moves the tool as the operator's step moves the target's tool
// (finite differences of FK; a negligible damping at poses away from singularities).
TEST(ToolDirectionStep, AtTheCommandsPoseTheToolMovesAsTheTargetsTool) {
  std::mt19937_64 rng(teleomap::test::testSeed(2131));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = teleomap::test::testCount(2000);
  for (const char* name : kRobots) {
    const tk::Model m = robot(name);
    tk::Data d(m);
    tmap::ToolStepWorkspace ws(m);
    const int nq = m.nq();
    const int tool = m.numLinks() - 1;
    int checked = 0;
    for (int c = 0; c < n; ++c) {
      const Eigen::VectorXd goal = teleomap::test::randomConfiguration(m, rng);
      Eigen::VectorXd step(nq), budget = Eigen::VectorXd::Constant(nq, 0.01), out(nq);
      for (int k = 0; k < nq; ++k) step[k] = 0.01 * u(rng);
      // No lag: the step as it is.
      ASSERT_FALSE(tmap::toolDirectionStep(m, tool, goal, goal, step, budget, 0.1, ws, out));
      ASSERT_EQ(out, step);
      Eigen::VectorXd command = goal;
      for (int k = 0; k < nq; ++k) command[k] += 0.8 * u(rng);
      ASSERT_TRUE(tmap::toolDirectionStep(m, tool, command, goal, step, budget, 1e-9, ws, out));
      // Only where the command's pose can move the tool every way (smallest singular value of
      // its tool Jacobian >= 0.05 m/rad): elsewhere the damping rightly gives up some of the match.
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(ws.j_command);
      if (svd.singularValues().minCoeff() < 0.05) continue;
      ++checked;
      const Eigen::Vector3d want = toolMotion(m, d, goal, step);
      const Eigen::Vector3d got = toolMotion(m, d, command, out);
      EXPECT_LT((got - want).norm(), 1e-6 * (1.0 + want.norm())) << name << " case " << c;
      // The target's tool step the workspace keeps is the same motion.
      EXPECT_LT((ws.tool_step - want).norm(), 1e-6 * (1.0 + want.norm())) << name << " case " << c;
    }
    EXPECT_GT(checked, n / 4) << name;
  }
}

// Random poses, lags up to 1 rad, operator steps up to 3x the budget, budgets from the arm's own
// speed limits: the command never leaves the position limits or moves a joint further than its
// budget; away from singular poses and position limits (a negligible damping) its tool motion
// points exactly along the target's tool step (never across it, never against it); the joint-step
// limiter on the same cases bends it. --count N.
TEST(FollowToolLimitProperty, InsideTheLimitsAndTheToolAlongTheTargetsStep) {
  const int n = teleomap::test::testCount(20000);
  std::mt19937_64 rng(teleomap::test::testSeed(2132));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const char* name : kRobots) {
    const tk::Model m = robot(name);
    const tmap::SlaveLimits lim = limitsOf(m);
    tk::Data d(m);
    tmap::ToolStepWorkspace ws(m);
    const int nq = m.nq();
    const int tool = m.numLinks() - 1;
    long violations = 0, checked = 0, bent_joint = 0;
    double worst = 1.0;
    Eigen::VectorXd out(nq), out_joint(nq);
    for (int c = 0; c < n; ++c) {
      const double dt = 0.002 + 0.03 * u(rng);
      const Eigen::VectorXd prev_goal = teleomap::test::randomConfiguration(m, rng);
      Eigen::VectorXd command = prev_goal, goal = prev_goal;
      const double lag = u(rng) < 0.1 ? 0.0 : u(rng);
      const double speed = 3.0 * u(rng);
      for (int k = 0; k < nq; ++k) {
        command[k] = std::clamp(prev_goal[k] + lag * (2 * u(rng) - 1), lim.lower[k], lim.upper[k]);
        goal[k] = std::clamp(prev_goal[k] + speed * lim.velocity[k] * dt * (2 * u(rng) - 1), lim.lower[k], lim.upper[k]);
      }
      const double tau = u(rng) < 0.3 ? 1e9 : 5.0 * u(rng);
      const double damping = u(rng) < 0.5 ? 0.1 : 1e-9;
      tmap::followToolLimit(m, tool, command, prev_goal, goal, lim, 1.0, dt, tau, 1.0, damping, ws, out);
      for (int k = 0; k < nq; ++k) {
        const double b = lim.velocity[k] * dt;
        if (!(out[k] >= lim.lower[k] && out[k] <= lim.upper[k]) || std::abs(out[k] - command[k]) > b * (1 + 1e-12) + 1e-15)
          ++violations;
      }
      if (damping > 1e-6 || lag == 0.0 || tau < 1e8) continue;
      // The direction: without catch-up (tau huge), away from the limits and singular poses.
      bool near_limit = false;
      for (int k = 0; k < nq; ++k)
        near_limit = near_limit || out[k] <= lim.lower[k] + 1e-9 || out[k] >= lim.upper[k] - 1e-9;
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(ws.j_command);
      if (near_limit || svd.singularValues().minCoeff() < 0.05) continue;
      const Eigen::Vector3d want = toolMotion(m, d, prev_goal, goal - prev_goal);
      if (want.norm() < 1e-3 * dt) continue;
      const Eigen::Vector3d got = toolMotion(m, d, command, out - command);
      ++checked;
      worst = std::min(worst, cosine(got, want));
      tmap::followLimit(command, prev_goal, goal, lim, 1.0, dt, tau, 1.0, out_joint);
      if (cosine(toolMotion(m, d, command, out_joint - command), want) < 0.99) ++bent_joint;
    }
    EXPECT_EQ(violations, 0) << name;
    EXPECT_GT(checked, n / 50) << name;
    EXPECT_GT(worst, 1.0 - 1e-6) << name << ": the tool's motion left the target's direction";
    EXPECT_GT(bent_joint, checked / 4) << name << ": the joint-step limiter should bend these cases";
  }
}

// While the operator moves, the catch-up (tau 0.5 s, a lag of 0.6 rad) moves the tool along the
// target's tool step or not at all; once the operator holds still it converges to the target.
TEST(FollowToolLimit, TheCatchUpFollowsTheHandAndConvergesWhenItHolds) {
  Arm arm("jaco2");
  auto& [m, lim, d, ws] = arm;
  const int nq = m.nq();
  Eigen::VectorXd goal = 0.5 * (lim.lower + lim.upper), command = goal, out(nq);
  for (int k = 0; k < nq; ++k) command[k] += k % 2 == 0 ? 0.6 : -0.6;
  const double dt = 0.01;
  Eigen::VectorXd dir = Eigen::VectorXd::Zero(nq);
  dir[0] = 1.0;
  dir[1] = 0.5;
  for (int c = 0; c < 100; ++c) {  // 1 s of slow motion
    const Eigen::VectorXd next = goal + 0.2 * dt * dir;
    tmap::followToolLimit(m, m.numLinks() - 1, command, goal, next, lim, 1.0, dt, 0.5, 1.0, 1e-9, ws, out);
    const Eigen::Vector3d want = toolMotion(m, d, goal, next - goal);
    const Eigen::Vector3d got = toolMotion(m, d, command, out - command);
    ASSERT_GT(cosine(got, want), 1.0 - 1e-6) << "cycle " << c;
    command = out;
    goal = next;
  }
  const double lag_moving = (goal - command).cwiseAbs().maxCoeff();
  for (int c = 0; c < 2000; ++c) {  // 20 s holding still
    tmap::followToolLimit(m, m.numLinks() - 1, command, goal, goal, lim, 1.0, dt, 0.5, 1.0, 0.1, ws, out);
    command = out;
  }
  EXPECT_GT(lag_moving, 0.05);
  EXPECT_LT((goal - command).cwiseAbs().maxCoeff(), 1e-6);
}

// One cycle of the limiter allocates nothing (the counter sees malloc as well as new).
TEST(FollowToolLimit, AllocatesNothing) {
  const tk::Model m = robot("ur5");
  const tmap::SlaveLimits lim = limitsOf(m);
  tmap::ToolStepWorkspace ws(m);
  Eigen::VectorXd goal = 0.3 * Eigen::VectorXd::Ones(m.nq()), command = goal, next = goal, out(m.nq());
  command[1] += 0.4;
  next[0] += 0.01;
  teleomap::test::AllocationCounter counter;
  for (int c = 0; c < 100; ++c) tmap::followToolLimit(m, m.numLinks() - 1, command, goal, next, lim, 1.0, 0.01, 5.0, 1.0, 0.1, ws, out);
  EXPECT_EQ(counter.count(), 0u);
}

// A fast sine of two JACO2 joints (5x their speed limit): the command's tool never moves against
// the target's tool (finite differences of FK), it moves smaller, not frozen; slowed to within the
// limits, the command converges to the full motion.
TEST(FollowToolLimit, InPhaseOnAFastSineAndFullSizeAgainWhenSlow) {
  Arm arm("jaco2");
  auto& [m, lim, d, ws] = arm;
  const int nq = m.nq();
  const Eigen::VectorXd centre = 0.5 * (lim.lower + lim.upper);
  Eigen::VectorXd dir = Eigen::VectorXd::Zero(nq);
  dir[1] = 1.0;
  dir[2] = -0.6;
  const double dt = 0.01, amp = 0.4;
  const double v = std::min(lim.velocity[1], lim.velocity[2]);
  const double f_fast = 5.0 * v / (2 * M_PI * amp);  // peak speed 5x the limit
  Eigen::VectorXd prev = centre, prev_goal = centre, goal(nq), out(nq);
  int opposed = 0, counted = 0;
  double reach = 0.0;
  for (int i = 1; i <= 400; ++i) {
    goal = centre + amp * std::sin(2 * M_PI * f_fast * i * dt) * dir;
    tmap::followToolLimit(m, m.numLinks() - 1, prev, prev_goal, goal, lim, 1.0, dt, 5.0, 1.0, 0.03, ws, out);
    const Eigen::Vector3d want = toolMotion(m, d, prev_goal, goal - prev_goal);
    const Eigen::Vector3d got = toolMotion(m, d, prev, out - prev);
    if (i > 100 && want.norm() > 1e-4) {
      ++counted;
      if (got.dot(want) < 0.0) ++opposed;
    }
    if (i > 100) reach = std::max(reach, (out - centre).cwiseAbs().maxCoeff());
    prev = out;
    prev_goal = goal;
  }
  EXPECT_GT(counted, 200);
  EXPECT_EQ(opposed, 0) << "the tool moved against the target's tool";
  EXPECT_GT(reach, 0.05);
  EXPECT_LT(reach, amp);
  double err_late = 0.0;
  const double f_slow = 0.5 * v / (2 * M_PI * amp);
  for (int i = 1; i <= 4000; ++i) {
    goal = centre + amp * std::sin(2 * M_PI * f_slow * i * dt) * dir;
    tmap::followToolLimit(m, m.numLinks() - 1, prev, prev_goal, goal, lim, 1.0, dt, 5.0, 1.0, 0.03, ws, out);
    if (i > 3500) err_late = std::max(err_late, (out - goal).cwiseAbs().maxCoeff());
    prev = out;
    prev_goal = goal;
  }
  EXPECT_LT(err_late, 0.1 * amp);
}

// The tool-direction correction of the operator's step (see tool_direction.hpp).
#include "teleomap/mapping/tool_direction.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "follow_limit_impl.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace teleomap::mapping {

ToolStepWorkspace::ToolStepWorkspace(const kinematics::Model& slave)
    : data(slave),
      j_goal(3, slave.nq()),
      j_command(3, slave.nq()),
      weight(Eigen::VectorXd::Zero(slave.nq())),
      step(Eigen::VectorXd::Zero(slave.nq())),
      budget(Eigen::VectorXd::Zero(slave.nq())) {}

namespace {
// dq = W Jc^T (Jc W Jc^T + damping^2 I)^-1 v, from the factors toolDirectionStep() left in ws: the
// weighted, damped joint motion moving the tool by v.
template <class Out>
void jointMotionFor(const ToolStepWorkspace& ws, const Eigen::Vector3d& v, Out&& apply) {
  const Eigen::Vector3d y = ws.inverse * v;
  for (Eigen::Index k = 0; k < ws.weight.size(); ++k) {
    const double c = ws.weight[k] * ws.j_command.col(k).dot(y);
    apply(k, std::isfinite(c) ? c : 0.0);
  }
}
}  // namespace

bool toolDirectionStep(const kinematics::Model& slave, int tool_link,
                       const Eigen::Ref<const Eigen::VectorXd>& command,
                       const Eigen::Ref<const Eigen::VectorXd>& previous_goal,
                       const Eigen::Ref<const Eigen::VectorXd>& step, const Eigen::Ref<const Eigen::VectorXd>& budget,
                       double damping, ToolStepWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out) noexcept {
  const Eigen::Index n = step.size();
  ws.corrected = false;
  double lag = 0.0, size = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    lag = std::max(lag, std::abs(command[k] - previous_goal[k]));
    size = std::max(size, std::abs(step[k]));
  }
  if (!(lag > 1e-12) || !(size > 0.0) || tool_link < 0) {
    if (out.data() != step.data()) out = step;
    return false;
  }
  const auto tool = static_cast<std::size_t>(tool_link);
  kinematics::forwardKinematics(slave, ws.data, previous_goal);
  kinematics::pointLinearJacobian(slave, ws.data, tool_link, ws.data.link_pose[tool].p, ws.j_goal);
  kinematics::forwardKinematics(slave, ws.data, command);
  kinematics::pointLinearJacobian(slave, ws.data, tool_link, ws.data.link_pose[tool].p, ws.j_command);
  // miss = (Jg - Jc) s: the tool step the target makes that the command's pose would not.
  Eigen::Vector3d miss = Eigen::Vector3d::Zero();
  ws.tool_step.setZero();
  for (Eigen::Index k = 0; k < n; ++k) {
    miss += (ws.j_goal.col(k) - ws.j_command.col(k)) * step[k];
    ws.tool_step += ws.j_goal.col(k) * step[k];
  }
  // W: each joint's budget squared, relative to the largest finite one (1 for an infinite one).
  double largest = 0.0;
  for (Eigen::Index k = 0; k < n; ++k)
    if (std::isfinite(budget[k])) largest = std::max(largest, budget[k]);
  Eigen::Matrix3d a = damping * damping * Eigen::Matrix3d::Identity();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double r = largest > 0.0 && std::isfinite(budget[k]) ? budget[k] / largest : 1.0;
    ws.weight[k] = r * r;
    a.noalias() += ws.weight[k] * ws.j_command.col(k) * ws.j_command.col(k).transpose();
  }
  ws.inverse = a.inverse();
  ws.corrected = true;
  jointMotionFor(ws, miss, [&](Eigen::Index k, double c) { out[k] = step[k] + c; });
  return true;
}

std::uint64_t followToolLimit(const kinematics::Model& slave, int tool_link,
                              const Eigen::Ref<const Eigen::VectorXd>& previous_command,
                              const Eigen::Ref<const Eigen::VectorXd>& previous_goal,
                              const Eigen::Ref<const Eigen::VectorXd>& goal, const SlaveLimits& limits,
                              double fraction, double dt, double catchup_time, double catchup_lag, double damping,
                              ToolStepWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out) noexcept {
  const Eigen::Index n = goal.size();
  const double h = dt > 0.0 ? dt : 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    ws.step[k] = goal[k] - previous_goal[k];
    ws.budget[k] = fraction * limits.velocity[k] * h;
  }
  toolDirectionStep(slave, tool_link, previous_command, previous_goal, ws.step, ws.budget, damping, ws, ws.step);
  // Without a correction (no lag) the catch-up moves along the step: nothing to take out.
  const auto keep_direction = [&](Eigen::Ref<Eigen::VectorXd> catchup, double) {
    const double u2 = ws.tool_step.squaredNorm();
    if (!ws.corrected || !(u2 > 0.0)) return;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (Eigen::Index k = 0; k < n; ++k) v += ws.j_command.col(k) * catchup[k];
    const double along = v.dot(ws.tool_step) / u2;
    const Eigen::Vector3d across = along >= 0.0 ? Eigen::Vector3d(v - along * ws.tool_step) : v;
    jointMotionFor(ws, across, [&](Eigen::Index k, double c) { catchup[k] -= c; });
  };
  return detail::follow(previous_command, [&](Eigen::Index k) { return ws.step[k]; }, goal, limits, fraction, dt,
                        catchup_time, catchup_lag, out, keep_direction);
}

}  // namespace teleomap::mapping

#pragma once
// Keeping the tool's direction while the command lags the mapped target (issue 21, docs/mapping.md
// "The mapper", step 5). When the operator moves faster than the slave, the command trails the
// target by up to a radian or more; the target's own joint step, taken at the command's pose,
// then moves the tool in another direction than the target's tool moves (the Jacobian differs).
// This corrects the step, before it is scaled into the speed budget, so that at the command's
// pose the tool moves as the target's tool does at the target's pose:
//   s' = s + W Jc^T (Jc W Jc^T + damping^2 I)^-1 (Jg s - Jc s)
// with Jg, Jc the tool point's linear Jacobians at the previous goal and at the command, and W the
// joints' weights (their speed budgets squared, relative to the largest: a fast joint takes more
// of the correction, so the step needs less scaling). Without lag Jc = Jg and s' = s exactly: the
// correction is skipped. The mapped target itself (the static map) is untouched.
#include <Eigen/Core>
#include <cstdint>

#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/mapping/limits.hpp"

namespace teleomap::mapping {

// The preallocated workspace of toolDirectionStep() for one slave model.
struct ToolStepWorkspace {
  // Sized for `slave`; toolDirectionStep() then allocates nothing.
  explicit ToolStepWorkspace(const kinematics::Model& slave);
  kinematics::Data data;                                   // forward kinematics at either pose
  Eigen::Matrix<double, 3, Eigen::Dynamic> j_goal, j_command;  // [m/rad] the tool point's linear Jacobians
  Eigen::Vector3d tool_step = Eigen::Vector3d::Zero();     // [m] Jg s: the target's tool step
  Eigen::VectorXd weight;                                  // the joints' weights W (diagonal)
  Eigen::Matrix3d inverse = Eigen::Matrix3d::Identity();   // (Jc W Jc^T + damping^2 I)^-1 (cofactors: symmetric
                                                           // positive definite, at least damping^2)
  bool corrected = false;                                  // the last call computed the above
  Eigen::VectorXd step, budget;                            // followToolLimit's (slave nq)
};

/// The operator's joint step `step` (goal - previous_goal) corrected as in the header above, into
/// `out` (slave nq; may alias `step`). `budget` [rad] is each joint's speed budget this cycle
/// (weights: (budget / largest finite budget)^2, 1 for an infinite one); `damping` [m] > 0 bounds
/// the correction near singular poses. Returns false (and copies the step) when the command is at
/// the previous goal (within 1e-12 rad on every joint) or the step is zero: nothing to correct.
/// Allocates and throws nothing.
bool toolDirectionStep(const kinematics::Model& slave, int tool_link,
                       const Eigen::Ref<const Eigen::VectorXd>& command,
                       const Eigen::Ref<const Eigen::VectorXd>& previous_goal,
                       const Eigen::Ref<const Eigen::VectorXd>& step, const Eigen::Ref<const Eigen::VectorXd>& budget,
                       double damping, ToolStepWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out) noexcept;

/// The follow limiter (limits.hpp, followLimit) on the operator's step corrected by
/// toolDirectionStep(), and with its catch-up kept from bending the tool's path: while the operator
/// moves, the part of the catch-up's tool motion across the target's tool step (or all of it,
/// when it would move the tool against that step) is taken out through the same weighted, damped
/// inverse, so the lag is pulled in along the hand's motion and in the joints' null space; when the
/// operator holds still the catch-up is whole and the slave converges to the target. Inside the
/// position limits and the budget like followLimit (the same final scaling and clamp). Returns
/// the bit mask of joints whose budget bounded the step. Allocates and throws nothing.
std::uint64_t followToolLimit(const kinematics::Model& slave, int tool_link,
                              const Eigen::Ref<const Eigen::VectorXd>& previous_command,
                              const Eigen::Ref<const Eigen::VectorXd>& previous_goal,
                              const Eigen::Ref<const Eigen::VectorXd>& goal, const SlaveLimits& limits,
                              double fraction, double dt, double catchup_time, double catchup_lag, double damping,
                              ToolStepWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out) noexcept;

}  // namespace teleomap::mapping

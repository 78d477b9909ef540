#pragma once
// The control loop's stop ramp (watchdog, robot loss; docs/runtime.md, "The loop"): every joint
// decelerates from the velocity of the last command at the stop deceleration, each step through
// the safety layer (cycle::CyclePipeline::guard), and no joint ever speeds up during a stop.
//
// Where the safety layer was already slowing a joint (Eq. 3: the increment divided by kappa in the
// caution zone), the ramp continues from the velocity that was asked of the layer, not from the
// command's, so that the layer's same factor gives the same speed and the joint decelerates
// smoothly instead of being divided by kappa a second time. Each joint is capped by its speed in
// the cycle before (max_step), so that a layer that lets more through (an obstacle that recedes)
// cannot start a joint again. Allocation-free after resize().
#include <Eigen/Core>
#include <span>

namespace teleomap::runtime {

/// The ramp of one stop (the header above): begin() once, then next() and observe() every cycle.
class StopRamp {
 public:
  /// For `n` joints, at rest; the only call that allocates.
  void resize(int n);
  /// Start from the last cycle: `actual` [rad/s] the command's velocity, `requested` [rad/s] what was
  /// asked of the safety layer (the same size, or empty: no safety layer). Per joint the ramp
  /// starts from the requested velocity when it points the same way and is at least as fast (the
  /// layer was scaling it), else from the actual one.
  void begin(const Eigen::VectorXd& actual, std::span<const double> requested);
  /// This cycle's move before safety: `step` [rad] from `command`, inside [lower, upper], at
  /// `deceleration` [rad/s^2] less than the last cycle's speed; `max_step` [rad] the most each joint
  /// may move (its speed in the cycle before times dt).
  void next(const Eigen::VectorXd& command, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
            double deceleration, double dt, Eigen::VectorXd& step, Eigen::VectorXd& max_step);
  /// What the safety layer let through (the command's move this cycle) over `dt`: the caps of the
  /// next cycle; a joint it held still stays still for the rest of the stop.
  void observe(const Eigen::VectorXd& moved, double dt);
  /// False once every joint's ramp velocity is 0 (the slave is at rest).
  bool moving() const;
  const Eigen::VectorXd& velocity() const { return nominal_; }  // [rad/s] before safety

 private:
  Eigen::VectorXd nominal_, actual_;
};

}  // namespace teleomap::runtime

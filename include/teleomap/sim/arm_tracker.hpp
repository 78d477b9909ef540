#pragma once
// The simulated slave of `teleomap robot-sim`: a joint-space position servo that follows the
// commands within the arm's limits (docs/runtime.md, "teleomap robot-sim"):
//  - first order: qd = (command - q) / time_constant, then bounded by the velocity limits;
//  - trapezoid: per joint, accelerate at `acceleration` towards the speed that still stops at the
//    command (sqrt(2 a |e|), at most the velocity limit), decelerate the same way: a trapezoidal
//    velocity profile to each new command.
// Positions stay inside the limits. No allocation after construction.
#include <Eigen/Core>

#include "teleomap/kinematics/model.hpp"

namespace teleomap::sim {

enum class Tracking { FirstOrder, Trapezoid };

struct TrackerConfig {
  Tracking mode = Tracking::FirstOrder;
  double time_constant = 0.02;     // [s] first order
  double acceleration = 20.0;      // [rad/s^2] trapezoid
  double default_velocity = 1.0;   // [rad/s] joints without a velocity limit in the model
};

/// Throws InputError naming the field.
void validate(const TrackerConfig& config);

class ArmTracker {
 public:
  ArmTracker(const kinematics::Model& model, const TrackerConfig& config, const Eigen::VectorXd& q0);
  /// Move for dt [s] towards `command` (clamped into the limits first).
  void step(const Eigen::VectorXd& command, double dt);
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }

 private:
  TrackerConfig config_;
  Eigen::VectorXd lower_, upper_, vmax_, q_, qd_;
};

}  // namespace teleomap::sim

#include "teleomap/sim/arm_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "teleomap/core/error.hpp"

namespace teleomap::sim {

void validate(const TrackerConfig& c) {
  if (!(c.time_constant > 0.0 && std::isfinite(c.time_constant))) throw InputError("tracking time constant: must be > 0 [s]");
  if (!(c.acceleration > 0.0 && std::isfinite(c.acceleration))) throw InputError("tracking acceleration: must be > 0 [rad/s^2]");
  if (!(c.default_velocity > 0.0 && std::isfinite(c.default_velocity))) throw InputError("default velocity: must be > 0 [rad/s]");
}

ArmTracker::ArmTracker(const kinematics::Model& model, const TrackerConfig& config, const Eigen::VectorXd& q0)
    : config_(config), lower_(model.lowerLimits()), upper_(model.upperLimits()), vmax_(model.velocityLimits()) {
  validate(config_);
  if (q0.size() != model.nq() || !q0.allFinite()) throw InputError("robot-sim: the initial pose needs one finite angle per joint");
  for (Eigen::Index j = 0; j < vmax_.size(); ++j) {
    if (!(std::isfinite(vmax_[j]) && vmax_[j] > 0.0)) vmax_[j] = config_.default_velocity;
  }
  q_ = q0.cwiseMax(lower_).cwiseMin(upper_);
  qd_ = Eigen::VectorXd::Zero(q_.size());
}

void ArmTracker::step(const Eigen::VectorXd& command, double dt) {
  if (command.size() != q_.size() || !command.allFinite() || !(dt > 0.0)) return;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const double target = std::clamp(command[j], lower_[j], upper_[j]);
    const double e = target - q_[j];
    double v = 0.0;
    if (config_.mode == Tracking::FirstOrder) {
      v = std::clamp(e / std::max(config_.time_constant, dt), -vmax_[j], vmax_[j]);
    } else {
      const double a = config_.acceleration;
      // The fastest speed from which the joint still stops at the target, reached within a*dt.
      const double stop_speed = std::min(vmax_[j], std::sqrt(2.0 * a * std::abs(e)));
      const double wanted = std::copysign(stop_speed, e);
      v = std::clamp(wanted, qd_[j] - a * dt, qd_[j] + a * dt);
      if (std::abs(e) <= std::abs(v) * dt) v = e / dt;  // arrive without overshoot
      v = std::clamp(v, -vmax_[j], vmax_[j]);
    }
    q_[j] = std::clamp(q_[j] + v * dt, lower_[j], upper_[j]);
    qd_[j] = v;
  }
}

}  // namespace teleomap::sim

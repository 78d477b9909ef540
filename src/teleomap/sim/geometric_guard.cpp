#include "teleomap/sim/geometric_guard.hpp"

#include <algorithm>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/sim/proximity.hpp"

namespace teleomap::sim {

GeometricGuard::GeometricGuard(const kinematics::Model& model, double margin)
    : model_(model), margin_(margin), data_(model), step_(model.nq()), trial_(model.nq()) {
  if (!(margin >= 0.0) || !(margin < 1e3)) throw InputError("geometric guard: margin must be >= 0 [m]");
}

double GeometricGuard::clearance(const Eigen::Ref<const Eigen::VectorXd>& q, const Scene& scene,
                                 double time) noexcept {
  kinematics::forwardKinematics(model_, data_, q);
  // Pairs beyond a metre cannot matter to a step of one cycle: the broad phase skips them.
  return minimumClearance(model_, data_, scene, time, nullptr, nullptr, 1.0, index_, &candidates_);
}

double GeometricGuard::limit(const Eigen::Ref<const Eigen::VectorXd>& previous, Eigen::Ref<Eigen::VectorXd> command,
                             const Scene& scene, double time) noexcept {
  if (previous.size() != model_.nq() || command.size() != model_.nq() || scene.obstacles.empty()) return 1.0;
  last_clearance_ = clearance(command, scene, time);
  if (last_clearance_ >= margin_) return 1.0;
  const double now = clearance(previous, scene, time);
  const double keep = std::min(margin_, now);
  if (last_clearance_ >= keep) return 1.0;  // inside the margin but not closer than before
  ++interventions_;
  // The largest share of the step found that keeps the clearance (0 always does).
  step_ = command - previous;
  double lo = 0.0, hi = 1.0, lo_clearance = now;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    trial_ = previous + mid * step_;
    const double c = clearance(trial_, scene, time);
    if (c >= keep) {
      lo = mid;
      lo_clearance = c;
    } else {
      hi = mid;
    }
  }
  command = previous + lo * step_;
  last_clearance_ = lo_clearance;
  return lo;
}

}  // namespace teleomap::sim

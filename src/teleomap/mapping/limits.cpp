#include "teleomap/mapping/limits.hpp"

#include "follow_limit_impl.hpp"

#include <algorithm>
#include <cmath>

namespace teleomap::mapping {

std::uint64_t clampToPositionLimits(Eigen::Ref<Eigen::VectorXd> q, const SlaveLimits& limits) {
  std::uint64_t mask = 0;
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const double v = std::clamp(q[k], limits.lower[k], limits.upper[k]);
    if (v != q[k]) mask |= jointBit(static_cast<int>(k));
    q[k] = v;
  }
  return mask;
}

std::uint64_t rateLimit(const Eigen::Ref<const Eigen::VectorXd>& previous,
                        const Eigen::Ref<const Eigen::VectorXd>& target, const SlaveLimits& limits,
                        double fraction, double dt, Eigen::Ref<Eigen::VectorXd> out) {
  std::uint64_t mask = 0;
  for (Eigen::Index k = 0; k < previous.size(); ++k) {
    const double max_step = fraction * limits.velocity[k] * dt;
    const double step = target[k] - previous[k];
    if (step > max_step) {
      out[k] = previous[k] + max_step;
      mask |= jointBit(static_cast<int>(k));
    } else if (step < -max_step) {
      out[k] = previous[k] - max_step;
      mask |= jointBit(static_cast<int>(k));
    } else {
      out[k] = target[k];
    }
  }
  return mask;
}

std::uint64_t followLimit(const Eigen::Ref<const Eigen::VectorXd>& previous_command,
                          const Eigen::Ref<const Eigen::VectorXd>& previous_mapped,
                          const Eigen::Ref<const Eigen::VectorXd>& mapped, const SlaveLimits& limits,
                          double fraction, double dt, double catchup_time, double catchup_lag,
                          Eigen::Ref<Eigen::VectorXd> out) {
  return detail::follow(previous_command, [&](Eigen::Index k) { return mapped[k] - previous_mapped[k]; }, mapped,
                        limits, fraction, dt, catchup_time, catchup_lag, out, [](auto&&, double) {});
}

}  // namespace teleomap::mapping

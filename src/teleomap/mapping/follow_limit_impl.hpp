#pragma once
// The follow limiter's body (limits.hpp, followLimit), shared by its variants (tool_direction.cpp).
// Private to the library.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "teleomap/mapping/limits.hpp"

namespace teleomap::mapping::detail {

// The share of a lag e pulled in this cycle: g of it up to `lag`, all of what lies beyond (a
// jump of the target, e.g. the arm decomposition changing branch, is closed at the speed the
// budget leaves instead of over many time constants).
inline double catchup(double e, double g, double lag) {
  const double small = std::clamp(e, -lag, lag);
  return g * small + (e - small);
}
// followLimit and its variants: the operator's step as step(k); filter(catchup, alpha) may change the
// catch-up vector (held in `out` until the end) before it is scaled into the remaining budget.
template <class Step, class Filter>
std::uint64_t follow(const Eigen::Ref<const Eigen::VectorXd>& previous_command, const Step& step,
                     const Eigen::Ref<const Eigen::VectorXd>& mapped, const SlaveLimits& limits, double fraction,
                     double dt, double catchup_time, double catchup_lag, Eigen::Ref<Eigen::VectorXd> out,
                     const Filter& filter) {
  const Eigen::Index n = previous_command.size();
  const double h = dt > 0.0 ? dt : 0.0;
  // 1. The operator's step, scaled uniformly into the budget.
  double alpha = 1.0;
  int alpha_joint = -1;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double b = fraction * limits.velocity[k] * h;
    const double s = std::abs(step(k));
    if (s > b && b < alpha * s) {
      alpha = b / s;
      alpha_joint = static_cast<int>(k);
    }
  }
  // 2. The error left, a share of it, scaled uniformly into each joint's remaining interval
  // [-b - p, b - p] (p the joint's part of the step).
  const double g = catchup_time > h ? h / catchup_time : 1.0;
  for (Eigen::Index k = 0; k < n; ++k) out[k] = catchup(mapped[k] - previous_command[k] - alpha * step(k), g, catchup_lag);
  filter(out, alpha);
  double beta = 1.0;
  int beta_joint = -1;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double b = fraction * limits.velocity[k] * h;
    const double p = alpha * step(k);
    const double r = out[k];
    const double room = r > 0.0 ? b - p : b + p;
    const double need = std::abs(r);
    if (need > room && std::max(room, 0.0) < beta * need) {
      beta = std::max(room, 0.0) / need;
      beta_joint = static_cast<int>(k);
    }
  }
  std::uint64_t mask = 0;
  if (alpha_joint >= 0) mask |= jointBit(alpha_joint);
  if (beta_joint >= 0) mask |= jointBit(beta_joint);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double p = alpha * step(k);
    out[k] = std::clamp(previous_command[k] + p + beta * out[k], limits.lower[k], limits.upper[k]);
  }
  return mask;
}

}  // namespace teleomap::mapping::detail

#pragma once
// The slave's limits as pure functions, shared by the joint-group mapper and the Cartesian
// baseline: a target is clamped into the position limits, then its step from the previous
// command is bounded by the velocity limits. The result is inside both whenever the previous
// command was inside the position limits (the feasible set is convex). None allocates or throws.
#include <Eigen/Core>
#include <cstdint>

namespace teleomap::mapping {

struct SlaveLimits {
  Eigen::VectorXd lower;     // [rad] position limits (margin already applied)
  Eigen::VectorXd upper;     // [rad]
  Eigen::VectorXd velocity;  // [rad/s] > 0 (infinite for none)
};

/// Clamp `q` into [lower, upper] in place; bit k of the result is set when joint k was clamped
/// (joints past 63 share bit 63).
std::uint64_t clampToPositionLimits(Eigen::Ref<Eigen::VectorXd> q, const SlaveLimits& limits);

/// Move `previous` towards `target` by at most fraction * velocity * dt per joint (dt >= 0),
/// writing the result to `out` (may alias target). Returns the bit mask of limited joints.
std::uint64_t rateLimit(const Eigen::Ref<const Eigen::VectorXd>& previous,
                        const Eigen::Ref<const Eigen::VectorXd>& target, const SlaveLimits& limits,
                        double fraction, double dt, Eigen::Ref<Eigen::VectorXd> out);

/// Bit mask helper.
inline std::uint64_t jointBit(int k) { return std::uint64_t{1} << (k < 63 ? k : 63); }

}  // namespace teleomap::mapping

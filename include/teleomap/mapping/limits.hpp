#pragma once
// The slave's limits as pure functions, shared by the joint-group mapper and the Cartesian
// baseline: a target is clamped into the position limits, then its step from the previous
// command is bounded by the velocity limits. The result is inside both whenever the previous
// command was inside the position limits (the feasible set is convex). None allocates or throws.
#include <Eigen/Core>
#include <cstdint>

namespace teleomap::mapping {

// The slave's position and velocity limits, per joint.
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

/// Speed limiting that keeps the direction of the operator's motion (issue 21; SPEC 7). Per-joint
/// clipping (rateLimit) bends the direction whenever one joint saturates, and its lag then
/// outlives every reversal of the hand. Here, with the budget b = fraction * velocity * dt per
/// joint:
///  1. the mapped target's own step this cycle, s = mapped - previous_mapped, is taken whole when
///     it fits every joint's budget, else scaled down uniformly until it does (its direction, so
///     the tool's, is kept): a motion faster than the slave becomes a smaller one, in phase;
///  2. the error left, e = mapped - (previous_command + that step), is pulled in at the share
///     dt / catchup_time of it (catchup_time <= dt: all of it), scaled uniformly into the budget
///     each joint has left: the slave regains the motion's full size as the operator slows, and
///     converges straight to the target when the operator holds still. A lag beyond catchup_lag
///     [rad] on a joint is a jump of the target rather than motion the slave could not keep up
///     with (the arm decomposition changing branch, a table switching): that part is pulled in
///     whole, within the same remaining budget (infinity: never).
/// The result is clamped into the position limits (a step towards the limits from inside only
/// shrinks). Returns the bit mask of joints whose budget bounded the step (the step's scale, or
/// the catch-up's, set by that joint). `out` may alias neither input.
std::uint64_t followLimit(const Eigen::Ref<const Eigen::VectorXd>& previous_command,
                          const Eigen::Ref<const Eigen::VectorXd>& previous_mapped,
                          const Eigen::Ref<const Eigen::VectorXd>& mapped, const SlaveLimits& limits,
                          double fraction, double dt, double catchup_time, double catchup_lag,
                          Eigen::Ref<Eigen::VectorXd> out);

/// Bit mask helper.
inline std::uint64_t jointBit(int k) { return std::uint64_t{1} << (k < 63 ? k : 63); }

}  // namespace teleomap::mapping

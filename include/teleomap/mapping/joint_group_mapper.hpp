#pragma once
// The joint-group mapper (paper section 3, Eq. 1, Table 1; SPEC 2): per control cycle, the
// operator's arm angles q^H -> the slave target q^R*, always inside the slave's position and
// velocity limits.
//
// Per cycle (update): reject non-finite input or dt (hold the last target); subtract the clutch
// offset; clamp into the habitual workspace and the ranges the table covers (flagged); judge
// "elbow above/below shoulder" from the master model's forward kinematics with hysteresis; sum
// the active rows of Eq. 1; clamp into the position limits (flagged); bound the step from the
// last target by the velocity limits (flagged; a slower fraction while engaging).
//
// Immutable configuration + preallocated state: update() allocates nothing and throws nothing.
// Not thread-safe: one mapper per control loop.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/limits.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/mapping/tool_direction.hpp"

namespace teleomap::mapping {

/// How the command follows the mapped target within the slave's velocity limits.
enum class Limiter {
  Follow,       // the operator's step, corrected at the command's pose so that the tool keeps the target's
                // direction (toolDirectionStep), scaled uniformly into the budget, plus a bounded catch-up
  FollowJoint,  // the same without the correction: the joint step as it is (the earlier Follow; for comparison)
  PerJoint,     // each joint's step clipped on its own (rateLimit): bends the direction; for comparison
};

/// [-] the engage blend's share of its duration spent speeding up (and as much slowing down).
inline constexpr double kEngageRampShare = 0.25;
/// [-] the engage blend's peak speed over its mean speed: 1 / (1 - kEngageRampShare) = 4/3.
inline constexpr double kEngagePeakSpeed = 1.0 / (1.0 - kEngageRampShare);
/// The engage blend at u = elapsed / duration in [0, 1]: 0 -> 1 with zero speed and acceleration
/// at both ends; speed rising as (1 - cos) over the first kEngageRampShare of the ramp, constant,
/// then falling symmetrically (peak kEngagePeakSpeed). Clamped outside [0, 1].
double engageBlend(double u) noexcept;

/// The limiter named as the command line and the Python module name it ("follow", "follow-joint",
/// "per-joint"); nullopt for any other name.
std::optional<Limiter> limiterFromName(std::string_view name);

/// What the map does past the habitual workspace.
enum class BeyondHabitual {
  Compress,  // it goes on: the operator's angle past a habitual bound is compressed (u / sqrt(1 + u^2)) into the rest of
             // the model's range and the table's outer segments extend linearly; the slave's output past
             // its habitual range is compressed into the rest of its range, so it keeps moving with the hand
  Clamp,     // the operator's angle is clamped at the bound (and the slave's at its limits): the paper's reading
};

// How the joint-group mapper bounds and shapes the command.
struct MapperOptions {
  double velocity_fraction = 1.0;   // [-] share of the slave's velocity limits the command may use
  Limiter limiter = Limiter::Follow;  // how the command follows the target
  double catchup_time = 5.0;        // [s] Follow: time constant pulling in the lag the limits left (chosen on
                                    //     the tuning recordings, docs/mapping.md "Held-out evaluation")
  double catchup_lag = 1.0;         // [rad] Follow: a lag beyond this (a jump of the target) is pulled in whole
                                    //     within the remaining budget (chosen on the tuning recordings)
  double engage_time = 2.0;         // [s] the engage ramp's duration (longer only when a joint needs it, below)
  double engage_fraction = 1.0;     // [-] share of the velocity limits the ramp's own peak speed may reach:
                                    //     the ramp lasts max(engage_time, kEngagePeakSpeed distance / (fraction v))
  double max_dt = 0.05;             // [s] a longer gap between frames is credited as this much
  double position_margin = 0.0;     // [rad] kept clear of every position limit
  bool clamp_to_habitual = true;    // bound master angles by the habitual ranges (when given)
  BeyondHabitual beyond_habitual = BeyondHabitual::Compress;  // past the habitual workspace
  double limit_band = 0.2;          // [rad] Compress: the slave's output is compressed over at least this much
                                    //     before each position limit (its habitual range can start it earlier)
  double parked_tolerance = 0.01;   // [rad] a slave joint this close to a position limit counts as at the limit
  double parked_slope = 0.1;        // [-] Compress: so does one compressed so deep that it follows less than this
                                    //     share of the table's motion (in (0, 1])
  std::string tool_link;            // Follow: the slave link whose origin keeps its direction ("": the model's last link)
  double tool_damping = 0.03;       // [m] Follow: damping of the correction near singular poses (> 0; chosen on
                                    //     the tuning recordings: 0.001-1 tried)
  int tool_goal_iterations = 2;     // [-] damped least-squares steps of the rows' output towards the table's tool
                                    //     goal (0: the rows alone; no effect on a table without tool_goal:)
  double tool_goal_damping = 0.1;   // [m] their damping (> 0): a larger one moves the joints less near singular poses
                                    //     (both chosen on the tuning recordings, docs/mapping.md "The tool goal")
};

// Bits of MapStatus::flags.
enum MapFlag : std::uint32_t {
  kOutsideHabitual = 1u << 0,  // some master angle was clamped (habitual workspace / table range)
  kAtPositionLimit = 1u << 1,  // a slave joint at a position limit: clamped, within parked_tolerance, or compressed below parked_slope
  kVelocityLimited = 1u << 2,  // the target lags the mapped pose: step bounded by velocity limits
  kEngaging = 1u << 3,         // ramping from the slave's pose to the mapped pose (bounded time)
  kInputRejected = 1u << 4,    // non-finite angle, wrong size or bad dt: the last target is held
  kClutched = 1u << 5,         // clutch pressed: the target is held, master motion ignored
  kNotEngaged = 1u << 6,       // engage() not called yet: the target is held
  kElbowAbove = 1u << 7,       // condition state: elbow above the shoulder (else below; never set
                               // when the table has no elbow condition)
  kInLimitBand = 1u << 8,      // some slave joint's output was compressed towards a position limit
  kToolGoalFailed = 1u << 9,   // the tool-goal steps gave a non-finite pose: the rows' output is used alone
};

// What the mapper did in a cycle (flags and per-joint bits).
struct MapStatus {
  std::uint32_t flags = 0;            // MapFlag bits
  std::uint64_t master_clamped = 0;   // bit j: master joint j clamped
  std::uint64_t position_limited = 0; // bit i: slave joint i at a position limit (as kAtPositionLimit)
  std::uint64_t limit_band = 0;       // bit i: slave joint i compressed towards a position limit
  std::uint64_t velocity_limited = 0; // bit i: slave joint i step-limited
  double elbow_height = 0.0;          // [m] elbow above shoulder (negative: below), master FK
  // Flag f is set.
  bool has(MapFlag f) const { return (flags & f) != 0; }
};

/// The slave target of one cycle. The references point into the mapper and stay valid until
/// the next call on it.
struct MapResult {
  const Eigen::VectorXd& target;  // [rad] slave nq: the command, inside position and velocity limits
  const Eigen::VectorXd& mapped;  // [rad] Eq. 1 output clamped into the position limits (the goal)
  MapStatus status;  // flags of this cycle
};

namespace detail {
/// The table compiled for the cycle (built by the mapper's constructor). Rows of one master
/// joint, segment, weight and condition are linear in that joint: they sum to one slope and one
/// intercept per slave joint (k and d - k q0 added up), a "group".
struct CompiledTable {
  struct Segment {
    int master;
    double lo, hi;   // [rad] active for lo <= x < hi
    int first, end;  // its groups
  };
  std::vector<Segment> segments;
  // Per group, the index into the mapper's weights while the elbow is above / below the
  // shoulder (0: weight 1, 1: weight 0, a row of the other elbow condition; 2 + i: hat i), so
  // that the cycle picks one array for the elbow state and needs no test per group.
  std::vector<int> weight_above, weight_below;
  std::vector<double> coefs;   // per group g at g * 2 * lanes: lanes slopes, then lanes intercepts
  int lanes = 0;               // slave joints padded to 4 or 8 (more joints: their own count)
};
}  // namespace detail

// The joint-group mapper (the header above): per cycle, the operator's angles to the slave target
// through the table, inside the slave's limits. update() allocates and throws nothing.
class JointGroupMapper {
 public:
  /// `master` is the operator's arm model (for the elbow condition), `slave` the robot. Throws
  /// InputError when the table's joints do not match the models or a condition link is missing.
  JointGroupMapper(MappingTable table, kinematics::Model master, const kinematics::Model& slave,
                   const HabitualWorkspace* habitual = nullptr, MapperOptions options = {});

  /// Start teleoperation from the slave's current pose: over engage_time (longer only when a
  /// joint's distance needs it at engage_fraction of its speed limit) the goal blends from that
  /// pose into the moving mapped pose (engageBlend), the command following it within the
  /// velocity limits; then it tracks. kEngaging is set until the blend is complete.
  void engage(const Eigen::Ref<const Eigen::VectorXd>& q_slave_current) noexcept;
  /// Stop following the master (the target holds) until release().
  void clutch() noexcept;
  /// Follow again, re-anchoring q^H_0 by the master's displacement during the clutch, so the
  /// mapped pose continues from the held one without a jump.
  void release() noexcept;
  /// Forget the clutch offset (q^H_0 back to the table's).
  void resetAnchor() noexcept;

  // One cycle: the operator's angles q_human [rad] (master nq) after a time step dt [s] to the
  // slave target (the steps above). Before engage(): the target holds (kNotEngaged).
  MapResult update(const Eigen::Ref<const Eigen::VectorXd>& q_human, double dt) noexcept;

  /// Eq. 1 alone (plus the table's slave_offset) at a given condition state, no clamping of the master, no slave limits,
  /// no tool goal (for tests and tools). `out` must have slave nq entries.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& q_human, bool elbow_above,
                Eigen::Ref<Eigen::VectorXd> out) const noexcept;
  /// Elbow height above the shoulder [m] from the master model's kinematics (the origins of
  /// the two condition links, propagated as points through the joints before them).
  double elbowHeight(const Eigen::Ref<const Eigen::VectorXd>& q_human) noexcept;

  // The table, as loaded.
  const MappingTable& table() const { return table_; }
  // The operator's arm model.
  const kinematics::Model& master() const { return master_; }
  // The slave's limits in use (margin applied).
  const SlaveLimits& limits() const { return limits_; }
  // The options it was built with.
  const MapperOptions& options() const { return options_; }
  const Eigen::VectorXd& masterLower() const { return master_lower_; }  // effective clamp [rad]
  // effective clamp [rad]
  const Eigen::VectorXd& masterUpper() const { return master_upper_; }
  const Eigen::VectorXd& anchorOffset() const { return offset_; }  // [rad] clutch re-anchoring
  // engage() was called (ramping or tracking; also while clutched after it).
  bool engaged() const { return state_ == State::Engaging || state_ == State::Tracking; }
  /// [rad] the slave's home for the table's hand-edited layer: the rows' output at the middle of
  /// the operator's habitual workspace (zero when the table has no `adjust:`).
  const Eigen::VectorXd& adjustCentre() const { return adjust_centre_; }
  /// [rad] the middle of the operator's habitual workspace (of the model's range where a joint has
  /// no habitual bound): the posture whose mapped pose is the slave's home.
  const Eigen::VectorXd& masterCentre() const { return master_centre_; }
  /// [s] the current (or last) engage ramp's duration; 0 before its first update.
  double engageDuration() const { return engage_duration_ > 0.0 ? engage_duration_ : 0.0; }
  // The elbow condition's current state (elbow above the shoulder).
  bool elbowAbove() const { return elbow_above_; }
  /// The table's tool goal is applied (it has one and tool_goal_iterations > 0).
  bool usesToolGoal() const { return goal_ws_.has_value(); }
  /// [m] the tool goal of an operator pose q_human (master nq), in the slave's base frame; zero
  /// without a tool goal. Allocates nothing.
  Eigen::Vector3d toolGoal(const Eigen::Ref<const Eigen::VectorXd>& q_human) noexcept;
  /// Moves `q` (slave nq) towards the tool goal `goal` [m]: tool_goal_iterations damped
  /// least-squares steps. False (q untouched) without a tool goal or when a step is not finite.
  bool stepTowardsToolGoal(const Eigen::Vector3d& goal, Eigen::Ref<Eigen::VectorXd> q) noexcept;

 private:
  enum class State { NotEngaged, Engaging, Tracking, Clutched };
  void startRamp(double min_time) noexcept;
  // A distinct row weight: w = min(1, max(0, min(left_a x + left_b, right_a x + right_b))).
  struct Hat {
    int master;
    double left_a, left_b, right_a, right_b;
  };
  MappingTable table_;
  kinematics::Model master_;
  SlaveLimits limits_;
  MapperOptions options_;
  std::vector<Hat> hats_;
  detail::CompiledTable compiled_;
  // The distinct row weights' values per evaluation: weights_[2 + i] is hats_[i]'s
  // (weights_[0] = 1: rows without a weight; weights_[1] = 0: the other elbow condition).
  mutable std::vector<double> weights_;
  Eigen::VectorXd master_lower_, master_upper_;   // the habitual bounds (knees)
  Eigen::VectorXd master_reach_lo_, master_reach_hi_;  // Compress: how far past them the angle may go [rad]
  Eigen::VectorXd slave_knee_lo_, slave_knee_hi_;  // Compress: where the slave's output starts to be compressed
  Eigen::VectorXd slave_offset_;
  bool has_adjust_ = false;          // the table has a hand-edited layer (adjust:)
  Eigen::VectorXd adjust_centre_;    // [rad] the rows' output at the middle of the habitual workspace
  Eigen::VectorXd master_centre_;    // [rad] the middle of the operator's habitual workspace
  int elbow_link_ = -1, shoulder_link_ = -1;
  bool uses_condition_ = false;

  // State, preallocated.
  State state_ = State::NotEngaged;
  bool elbow_known_ = false;
  bool elbow_above_ = true;
  Eigen::VectorXd q_eff_;       // master after the clutch offset and clamping
  Eigen::VectorXd offset_;      // clutch offset subtracted from q^H
  Eigen::VectorXd q_at_clutch_; // master when the clutch was pressed
  Eigen::VectorXd last_input_;  // last accepted master input
  bool release_pending_ = false;
  Eigen::VectorXd mapped_;
  Eigen::VectorXd target_;
  Eigen::VectorXd goal_;        // what the limiter follows: the mapped pose, or the engage blend
  Eigen::VectorXd prev_goal_;   // ... last cycle's
  Eigen::VectorXd scratch_;
  kinematics::Model slave_;     // Follow: the slave, for the tool's Jacobians
  int tool_link_ = -1;          // ... the link whose origin keeps its direction
  double parked_u2_ = 0.0;      // Compress: the squared depth past a knee at which a joint counts as parked
  std::optional<ToolStepWorkspace> tool_ws_;
  // The tool goal's preallocated workspace (only with one).
  struct ToolGoalWorkspace {
    explicit ToolGoalWorkspace(const kinematics::Model& slave);
    kinematics::Data slave;
    Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian;  // [m/rad] the tool's, at the current step
    Eigen::VectorXd q;                                  // [rad] the steps' pose
  };
  std::optional<ToolGoalWorkspace> goal_ws_;
  int goal_tool_link_ = -1, goal_palm_link_ = -1, goal_shoulder_link_ = -1;
  Eigen::VectorXd engage_from_; // the pose the engage ramp started from
  double engage_min_time_ = 0.0;   // [s] engage_time for engage(), 0 after a release
  double engage_duration_ = -1.0;  // [s] < 0: set on the ramp's first update
  double engage_elapsed_ = 0.0;    // [s]
};

}  // namespace teleomap::mapping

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
#include <vector>

#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/limits.hpp"
#include "teleomap/mapping/mapping_table.hpp"

namespace teleomap::mapping {

struct MapperOptions {
  double velocity_fraction = 1.0;   // [-] share of the slave's velocity limits used while tracking
  double engage_fraction = 0.25;    // [-] share used by the engage ramp (and after a release)
  double max_dt = 0.05;             // [s] a longer gap between frames is credited as this much
  double position_margin = 0.0;     // [rad] kept clear of every position limit
  double engaged_tolerance = 1e-4;  // [rad] the ramp ends when every joint is this close
  bool clamp_to_habitual = true;    // clamp master angles into the habitual ranges (when given)
};

enum MapFlag : std::uint32_t {
  kOutsideHabitual = 1u << 0,  // some master angle was clamped (habitual workspace / table range)
  kAtPositionLimit = 1u << 1,  // the mapped pose was clamped into the slave's position limits
  kVelocityLimited = 1u << 2,  // the target lags the mapped pose: step bounded by velocity limits
  kEngaging = 1u << 3,         // ramping from the slave's pose to the mapped pose
  kInputRejected = 1u << 4,    // non-finite angle, wrong size or bad dt: the last target is held
  kClutched = 1u << 5,         // clutch pressed: the target is held, master motion ignored
  kNotEngaged = 1u << 6,       // engage() not called yet: the target is held
  kElbowAbove = 1u << 7,       // condition state: elbow above the shoulder (else below; never set
                               // when the table has no elbow condition)
};

struct MapStatus {
  std::uint32_t flags = 0;            // MapFlag bits
  std::uint64_t master_clamped = 0;   // bit j: master joint j clamped
  std::uint64_t position_limited = 0; // bit i: slave joint i clamped to a position limit
  std::uint64_t velocity_limited = 0; // bit i: slave joint i step-limited
  double elbow_height = 0.0;          // [m] elbow above shoulder (negative: below), master FK
  bool has(MapFlag f) const { return (flags & f) != 0; }
};

/// The slave target of one cycle. The references point into the mapper and stay valid until
/// the next call on it.
struct MapResult {
  const Eigen::VectorXd& target;  // [rad] slave nq: the command, inside position and velocity limits
  const Eigen::VectorXd& mapped;  // [rad] Eq. 1 output clamped into the position limits (the goal)
  MapStatus status;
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

class JointGroupMapper {
 public:
  /// `master` is the operator's arm model (for the elbow condition), `slave` the robot. Throws
  /// InputError when the table's joints do not match the models or a condition link is missing.
  JointGroupMapper(MappingTable table, kinematics::Model master, const kinematics::Model& slave,
                   const HabitualWorkspace* habitual = nullptr, MapperOptions options = {});

  /// Start teleoperation from the slave's current pose: the target ramps from there to the
  /// mapped pose at engage_fraction of the velocity limits, then tracks.
  void engage(const Eigen::Ref<const Eigen::VectorXd>& q_slave_current) noexcept;
  /// Stop following the master (the target holds) until release().
  void clutch() noexcept;
  /// Follow again, re-anchoring q^H_0 by the master's displacement during the clutch, so the
  /// mapped pose continues from the held one without a jump.
  void release() noexcept;
  /// Forget the clutch offset (q^H_0 back to the table's).
  void resetAnchor() noexcept;

  MapResult update(const Eigen::Ref<const Eigen::VectorXd>& q_human, double dt) noexcept;

  /// Eq. 1 alone (plus the table's slave_offset) at a given condition state, no clamping of the master, no slave limits (for
  /// tests and tools). `out` must have slave nq entries.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& q_human, bool elbow_above,
                Eigen::Ref<Eigen::VectorXd> out) const noexcept;
  /// Elbow height above the shoulder [m] from the master model's kinematics (the origins of
  /// the two condition links, propagated as points through the joints before them).
  double elbowHeight(const Eigen::Ref<const Eigen::VectorXd>& q_human) noexcept;

  const MappingTable& table() const { return table_; }
  const kinematics::Model& master() const { return master_; }
  const SlaveLimits& limits() const { return limits_; }
  const MapperOptions& options() const { return options_; }
  const Eigen::VectorXd& masterLower() const { return master_lower_; }  // effective clamp [rad]
  const Eigen::VectorXd& masterUpper() const { return master_upper_; }
  const Eigen::VectorXd& anchorOffset() const { return offset_; }  // [rad] clutch re-anchoring
  bool engaged() const { return state_ == State::Engaging || state_ == State::Tracking; }
  bool elbowAbove() const { return elbow_above_; }

 private:
  enum class State { NotEngaged, Engaging, Tracking, Clutched };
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
  Eigen::VectorXd master_lower_, master_upper_;
  Eigen::VectorXd slave_offset_;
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
};

}  // namespace teleomap::mapping

#pragma once
// A joint-group mapping table (paper section 3, Eq. 1, Table 1): rows of
//   q^R_slave += w * (k * (q^H_master - q0) + d)      [rad]
// with an optional condition (elbow above/below the shoulder), an optional range of the master
// joint that selects a piecewise segment, and an optional weight w in [0, 1] that another master
// joint sets (a hat: 0 at lo, 1 at peak, 0 at hi; w = 1 without one). The weight is the
// paper's elbow condition made continuous: a row's gain fades in and out as the arm's posture
// changes (the effect of upper-arm roll on the hand depends on the shoulder pitch), with no jump. Loaded from YAML and validated as a whole; any
// number of master and slave joints (nothing assumes 7 or 5).
#include <filesystem>
#include <Eigen/Core>
#include <string>
#include <vector>

#include "teleomap/kinematics/model.hpp"

namespace teleomap::mapping {

// A row's condition on the elbow's height (None: always active).
enum class Condition { None, ElbowAboveShoulder, ElbowBelowShoulder };

// "none", "elbow_above_shoulder", "elbow_below_shoulder" (the YAML values).
const char* toString(Condition c);

// One row of Eq. 1 (the header above).
struct MappingRow {
  int master = 0;        // index into q^H (0-based)
  int slave = 0;         // index into q^R (0-based)
  double k = 1.0;        // [-] gain
  double d = 0.0;        // [rad] offset on the slave side
  double q0 = 0.0;       // [rad] master anchor q^H_0
  Condition condition = Condition::None;  // when the row is active
  bool has_range = false;  // active only on [range_lower, range_upper)
  double range_lower = 0.0;  // [rad] segment of the master joint (when has_range)
  double range_upper = 0.0;  // [rad]
  int weight_master = -1;    // master joint whose angle sets the weight (-1: none, w = 1)
  double weight_lo = 0.0;    // [rad] hat: w = 0 at lo (w = 1 below lo when lo == peak)
  double weight_peak = 0.0;  // [rad] w = 1
  double weight_hi = 0.0;    // [rad] w = 0 at hi (w = 1 above hi when hi == peak)
  std::string motion;        // the operator motion's name, for messages
  int source_row = 0;        // 1-based row number in the file
  int source_line = 0;       // 1-based line in the file
};

// How the elbow condition is judged on the master model.
struct ConditionSettings {
  std::string elbow_link = "elbow_link";    // link of the master model whose height is judged
  std::string shoulder_link = "shoulder";   // reference link
  double hysteresis = 0.02;                 // [m] total band around equal height
};

/// A discontinuity where two segments of one master joint meet (a warning, not an error).
struct SegmentDiscontinuity {
  int master = 0;       // 0-based
  int slave = 0;        // 0-based
  double at = 0.0;      // [rad] master angle of the boundary
  double size = 0.0;    // [rad] jump of the slave contribution across the boundary
  Condition condition = Condition::None;  // condition state in which it occurs
};

/// The hand-edited layer on one slave joint's output (YAML `adjust: {JOINT: {sign, gain, offset,
/// range}}`), applied after the rows: q = centre + sign * gain * (sum - centre) + offset, where
/// `centre` is what the rows give for the middle of the operator's habitual workspace (so a gain
/// makes the joint's motion larger or smaller about the slave's home pose, and a sign reverses
/// it there); `range` narrows the joint's position limits for this table.
struct SlaveAdjust {
  double sign = 1.0;    // [-] +1 or -1
  double gain = 1.0;    // [-] > 0
  double offset = 0.0;  // [rad] (prismatic: [m])
  bool has_range = false;  // range narrows the position limits
  double range_lower = 0.0;  // [rad]
  double range_upper = 0.0;  // [rad]
  // Changes nothing.
  bool identity() const { return sign == 1.0 && gain == 1.0 && offset == 0.0 && !has_range; }
};

/// The tool goal of a table (YAML `tool_goal: {link, scale, offset, palm, shoulder}`): where the
/// slave's tool should be for an operator's palm, goal = offset + scale (palm - shoulder), the palm
/// and the shoulder from the operator's arm model, the goal in the slave's base frame (the two
/// frames aligned, REP-103). The mapper moves the rows' output towards it in a few damped
/// least-squares steps (MapperOptions::tool_goal_iterations): a static correction of the tool's
/// position that the rows, a sum of one- and two-joint functions, cannot express (docs/mapping.md,
/// "The tool goal"). Written by synthesis; a table without it (Table 1) is used as its rows say.
struct ToolGoal {
  bool enabled = false;            // the table has one
  std::string link;                // slave link whose origin is the tool
  double scale = 1.0;              // [-] > 0
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // [m] slave base frame
  std::string palm = "palm";       // operator's link whose origin is the palm
  std::string shoulder = "shoulder";  // operator's link the palm is measured from
};

// A whole mapping table, validated (loadMappingTable()).
struct MappingTable {
  std::string name;  // the table's name
  std::string source;                      // file it was read from
  std::string master_model = "human_right_arm";  // URDF (or built-in name) of the master
  std::vector<std::string> master_joints;  // names in q^H order
  std::vector<std::string> slave_joints;   // names in q^R order
  std::vector<MappingRow> rows;  // in file order
  /// [rad] per slave joint, added to the sum of the rows: q^R(model) = sum of Eq. 1 + offset.
  /// The zero of the slave joints the table is written for, in the slave model's coordinates
  /// (YAML `slave_offset: {joint: value}`); also the rest value of a joint no row drives.
  std::vector<double> slave_offset;
  /// Per slave joint, the hand-edited layer (identity unless the file's `adjust:` gives one).
  std::vector<SlaveAdjust> adjust;
  ConditionSettings condition;  // how the elbow condition is judged
  ToolGoal tool_goal;           // where the tool should be (disabled unless the file gives one)
  std::vector<SegmentDiscontinuity> discontinuities;  // at segment boundaries
  /// [rad] largest jump between the two elbow-condition states where the elbow passes shoulder
  /// height (0 without a condition); above 1e-6 rad it is also a warning.
  double max_condition_jump = 0.0;
  std::vector<std::string> warnings;       // human-readable, naming file and rows

  // Number of master joints.
  int masterNq() const { return static_cast<int>(master_joints.size()); }
  // Number of slave joints.
  int slaveNq() const { return static_cast<int>(slave_joints.size()); }
  // Some row has an elbow condition.
  bool usesElbowCondition() const;
  double maxDiscontinuity() const;  // [rad] 0 when continuous
  /// Lower/upper end of the master range the rows of joint j cover ([-inf, inf] without ranges).
  double coverageLower(int master) const;
  // (see coverageLower)
  double coverageUpper(int master) const;
};

/// Load a table from a YAML file or a built-in name (data/tables/<name>.yaml) for `slave`.
/// The master model is the table's `master_model` (default human_right_arm). Throws InputError
/// naming the file and row for: unknown joints (by name or 1-based number), non-finite numbers,
/// missing keys, unknown conditions, empty or reversed ranges, gaps or overlaps between the
/// segments of one master joint, rows with and without a range on one master joint. A
/// discontinuity at a segment boundary is a warning with its size (table.warnings).
MappingTable loadMappingTable(const std::string& name_or_path, const kinematics::Model& slave);

/// A mapping table's file: an existing file, or a built-in table name (data/tables/ without the
/// *_habitual workspaces, which share the folder). Throws InputError naming the built-in tables.
std::filesystem::path resolveMappingTable(const std::string& name_or_path);

/// The same from YAML text; `source_name` names it in messages. The master joint names are
/// those of the table's master_model unless `master` is given.
MappingTable loadMappingTableFromString(const std::string& yaml, const std::string& source_name,
                                        const kinematics::Model& slave,
                                        const kinematics::Model* master = nullptr);

/// The weight of a row at master angles q (1 without a weight).
double rowWeight(const MappingRow& r, const double* q) noexcept;
/// Whether two rows carry the same weight (the same master joint and hat, or both none).
bool sameWeight(const MappingRow& a, const MappingRow& b) noexcept;
/// A hat weight: 0 at lo, 1 at peak, 0 at hi, linear between; a half hat (lo == peak or
/// peak == hi) stays 1 beyond its peak. Inline: the mapper calls it per weighted row per cycle.
inline double hatWeight(double x, double lo, double peak, double hi) noexcept {
  if (x <= peak) return peak > lo ? (x <= lo ? 0.0 : (x - lo) / (peak - lo)) : 1.0;
  return hi > peak ? (x >= hi ? 0.0 : (hi - x) / (hi - peak)) : 1.0;
}

/// "0.785", "-pi/4", "3*pi/4", "pi": a YAML scalar to radians; false when not a number.
bool parseAngle(const std::string& text, double& value);

}  // namespace teleomap::mapping

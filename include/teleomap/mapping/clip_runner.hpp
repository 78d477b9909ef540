#pragma once
// A whole motion clip through the joint-group mapper or the Cartesian baseline, with the paths,
// metrics and timing that `teleomap map` reports: one function for the CLI, the report and the
// benchmarks, so all of them measure the same thing.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "teleomap/human/motion_clip.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/mapping/cartesian_baseline.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/mapping/gripper.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/metrics/operator_metrics.hpp"

namespace teleomap::mapping {

// What runClip() runs: the method, its inputs (profile defaults where empty) and how it starts.
struct ClipRunOptions {
  bool baseline = false;                      // false: the joint-group table
  std::string robot;                          // the slave's name or URDF, for its profile's defaults
  std::string table;                          // table file or built-in name; "": the profile's
  std::string habitual;                       // habitual workspace; "": the profile's; "none": table ranges only
  MapperOptions mapper;  // the joint-group mapper's options
  BaselineOptions baseline_options;  // the baseline's options
  bool start_at_mapped = true;  // engage at the first frame's target (else ramp from start_pose)
  Eigen::VectorXd start_pose;   // [rad] where the ramp starts without start_at_mapped (empty: zero, or home)
  bool start_home = false;      // table, without start_at_mapped and start_pose: the ramp starts at the
                                // slave's home, the mapped pose of the middle of the habitual workspace
  int timing_repeat = 20;       // passes over the clip for the mean cycle time
  std::string hand_link = "palm";    // master link compared with ...
  std::string tip_link;              // ... the slave's end effector; "": the profile's
};

/// A baseline run whose IK fails on more than this share of the frames says nothing about the
/// baseline's geometry (it holds one pose): `map` refuses to report it (exit 2).
inline constexpr double kBaselineMaxFailureShare = 0.5;

// Frames of a run with each flag (MapFlag / BaselineFlag) set.
struct ClipRunCounts {
  long ik_failures = 0;  // baseline: IK did not converge
  long ik_position_only = 0;  // baseline frames solved on position alone (arms with < 6 joints)
  long outside_habitual = 0;  // a master angle clamped
  long at_position_limit = 0;  // the mapped pose at a position limit
  long velocity_limited = 0;  // the step bounded by the velocity limits
  long input_rejected = 0;  // non-finite input or dt: target held
  long engaging = 0;  // during the engage ramp
  std::vector<long> master_clamped;  // per master joint: frames it was clamped (habitual workspace)
  std::vector<long> slave_at_limit;  // per slave joint: frames the mapped pose was at its position limit
};

// A clip run through the mapper or the baseline: per-frame paths and flags, and the metrics on
// them.
struct ClipRun {
  std::string method;                        // e.g. "joint-group table"
  std::vector<Eigen::VectorXd> target;       // [rad] per frame: the command (inside the limits)
  std::vector<Eigen::VectorXd> goal;         // [rad] per frame: mapped pose / IK solution before the velocity limits
  std::vector<std::uint32_t> flags;          // MapFlag or BaselineFlag bits per frame
  std::vector<Eigen::Vector3d> hand;         // [m] master hand point per frame (shoulder frame)
  std::vector<Eigen::Vector3d> ee;           // [m] slave end effector at the target (base frame)
  std::vector<Eigen::Vector3d> ee_goal;      // [m] ... at the goal
  std::vector<double> frame_time;            // [s] per update call, including the clock reads
  double mean_cycle = 0.0;                   // [s] per frame, repeated passes without clock reads
  ClipRunCounts counts;  // frames per flag
  metrics::PathSimilarity similarity;            // hand vs ee
  metrics::PathSimilarity similarity_goal;       // hand vs ee_goal
  metrics::JointSmoothness smoothness;           // of target
  metrics::TimingStats timing;                   // of frame_time
  metrics::RunMetrics metrics;                   // operator-felt: mapped = goal, commanded = target
  RobotProfile profile;                          // the slave's, as used
  /// The gripper per frame (empty when the profile has none): the clip's aperture through the
  /// profile's gripper (limits, speed, engage ramp; it holds where the clip has no aperture).
  std::vector<GripStep> grip;
  std::vector<std::string> warnings;         // the import's (clip.import_warnings), table warnings, first-frame IK failure
  // the table and habitual workspace used (files or built-in names)
  std::string table_source, habitual_source;
  double max_discontinuity = 0.0;            // [rad] of the table
  bool tool_goal = false;                    // the table's tool goal was applied (mapping/tool_goal.hpp)
  double baseline_scale = 0.0;               // [-] of the baseline
  /// [s] time of the first frame after the engage ramp (0 when started at the mapped pose);
  /// nullopt when the ramp never reached the operator.
  metrics::Maybe engage_time;
};

/// Throws InputError for bad tables, workspaces, links or a clip with fewer than 2 frames.
ClipRun runClip(const human::MotionClip& clip, const kinematics::Model& master,
                const kinematics::Model& slave, const ClipRunOptions& options = {});

}  // namespace teleomap::mapping

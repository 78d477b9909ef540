#pragma once
// A slave arm's defaults for mapping: its tool link, its default table and habitual workspace,
// and which of its links stand for the operator's upper arm and forearm (for posture error and
// for table synthesis). Read from `<robot>.profile.yaml` beside the robot's URDF (built-ins in
// data/robots/); without a profile, everything is derived from the URDF alone (documented in
// docs/mapping.md, "Robot profiles").
//
//   robot: ur5
//   tip: tool0
//   table: ur5_synth            # default mapping table (built-in name or file)
//   habitual: ur5_habitual      # default habitual workspace
//   upper_arm: [upper_arm_link, forearm_link]   # link origins: from, to
//   forearm: [forearm_link, wrist_1_link]
//   gripper: {joint: finger, type: prismatic, closed: 0, open: 0.04, speed: 0.08, engage_time: 0.5}
#include <string>

#include "teleomap/kinematics/model.hpp"
#include "teleomap/mapping/gripper.hpp"
#include "teleomap/metrics/operator_metrics.hpp"

namespace teleomap::mapping {

// A slave arm's mapping defaults (the profile file above).
struct RobotProfile {
  std::string robot;     // the model's name
  std::string source;    // profile file; "" when derived from the URDF
  std::string tip_link;  // end effector compared with the operator's palm
  std::string table;     // default table; "" when the robot has none (synthesize one)
  std::string habitual;  // default habitual workspace; "" = the operator's ranges only
  std::string rig;       // default sensor rig (file or name, data/rigs/); "" = the built-in designed one
  std::string upper_arm_from, upper_arm_to;  // link origins spanning the upper-arm counterpart
  std::string forearm_from, forearm_to;      // ... and the forearm counterpart
  bool derived_counterparts = false;         // true when guessed from the URDF (no profile)
  GripperSpec gripper;                       // the end effector's gripper; joint "" = none
  // `synthesis:` the weights `teleomap synthesize` uses for this arm unless told otherwise
  // (docs/mapping.md, "Choosing the synthesis settings": how they were chosen).
  double posture_weight = 0.05;      // [-] target: upper arm and forearm alignment with the operator's
  double orientation_weight = 0.05;  // [-] target: tool orientation following the hand's
  double joint_weight = 0.02;        // [-] fit: joint-space share, in (0, 1); the rest is tool position
  double derivative_weight = 1.0;    // [-] fit: the tool's response to each operator joint
};

/// The profile of `robot` (a built-in name or a URDF path; `model` is that robot loaded).
/// Throws InputError naming the file and key for unknown keys, links absent from the model,
/// or a malformed value.
RobotProfile loadRobotProfile(const std::string& robot, const kinematics::Model& model);

/// The profile's counterpart links as indices into `model`, for the posture metrics.
metrics::Counterparts counterpartLinks(const RobotProfile& profile, const kinematics::Model& model);

/// The same from YAML text; `source` names it in messages.
RobotProfile loadRobotProfileFromString(const std::string& yaml, const std::string& source,
                                        const kinematics::Model& model);

/// Counterparts and tip from the URDF alone: the tip is the last link; the shoulder is the
/// origin of the first joint whose axis is not parallel to the first joint's; elbow and wrist
/// are the joint origins that split the remaining chain length closest to the operator's
/// proportions (upper arm : forearm : half hand).
RobotProfile deriveRobotProfile(const kinematics::Model& model, const std::string& tip_link = "");

}  // namespace teleomap::mapping

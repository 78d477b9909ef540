#pragma once
// Runs a scenario through the same per-cycle pipeline as `teleomap serve` (TeleopPipeline),
// at the scenario's control rate, sampling the motion like the runtime's replay does (the newest
// frame not later than the cycle time), and records everything a report needs.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "teleomap/cycle/pipeline.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/human/motion_clip.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/mapping/gripper.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/metrics/operator_metrics.hpp"
#include "teleomap/sim/rig_coverage.hpp"
#include "teleomap/sim/scenario.hpp"

namespace teleomap::sim {

// One alarm event of a run, as alarms.jsonl writes it.
struct AlarmRecord {
  double t = 0.0;            // [s]
  std::string level;         // caution | stop
  std::string event;         // raise | clear
  int sensor = -1;  // index into the rig
  std::string link;  // the sensor's link
  double distance = 0.0;     // [m]
  std::string human_place;   // where the operator's wearable buzzes
};

// The metrics of a scenario run (metrics.json).
struct SimMetrics {
  metrics::RunMetrics run;          // what the operator feels: mapped target and command paths,
                                    // posture, freeze, lag, shares of limited frames, cycle time
  long ik_failures = 0;             // baseline only
  // [m] smallest signed link-surface-to-obstacle clearance over the run; negative: the links went
  // into an obstacle (a contact, that deep). Empty: the scenario has no scene.
  std::optional<double> min_obstacle_distance;
  int contact_frames = 0;           // frames with a negative clearance (links inside an obstacle)
  double first_contact_t = -1;      // [s] the first of them; < 0: none
  int alarms = 0;                   // raise events
  int frames = 0;  // cycles run
  int clamped_frames = 0;           // master outside its habitual workspace
};

// Everything a scenario run records, per cycle (a report's data and `sim`'s outputs).
struct SimResult {
  Scenario scenario;  // as run
  std::string motion_source;  // the motion's file or built-in name
  std::string method;                                // "baseline" or the table's name (file stem)
  std::vector<double> time;                          // [s]
  std::vector<human::ArmAngles> human;               // [rad]
  std::vector<std::array<Eigen::Vector3d, human::kDrawPoints>> human_points;  // human::kDrawLinks [m]
  std::vector<std::vector<Eigen::Vector3d>> slave_points;    // every slave link origin [m]
  std::vector<Eigen::Vector3d> hand, ee;             // [m] palm; tool at the command
  std::vector<Eigen::Vector3d> ee_target;            // [m] tool at the mapped target (before safety)
  std::vector<Eigen::VectorXd> target, command;      // [rad] mapper output (velocity-limited), command
  std::vector<Eigen::VectorXd> mapped;               // [rad] mapped pose before velocity limits and safety
  std::vector<cycle::PipelineStatus> status;       // alarms span cleared
  std::vector<Eigen::VectorXd> scale;                // per joint increment factor (safety on)
  std::vector<std::vector<int>> fired;               // sensors seeing something, per frame
  std::vector<std::vector<Eigen::Vector3d>> fired_positions;  // [m] their positions
  std::vector<double> clearance;                     // [m] true link-to-scene clearance (scene only)
  bool has_safety = false;  // the safety layer was on
  bool has_scene = false;  // a scene was given
  // [m] C, [m] stop margin, [-] kappa of the run's safety layer (0 without)
  double caution_distance = 0, stop_distance = 0, kappa = 0;
  /// Where the rig is blind (sim::analyseCoverage of the run's rig on its robot at the rig's declared
  /// obstacle size, or 0.05 m; safety on only) and each link's orientation per frame, so that the
  /// report draws the blind regions (kept in the link frames) on the moving arm.
  std::optional<RigCoverage> coverage;
  std::string coverage_rig;                          // the rig's name
  double coverage_size = 0.0;                        // [m] obstacle size analysed
  std::string coverage_note;                         // why there is no coverage (safety on)
  std::vector<std::vector<Eigen::Quaterniond>> slave_rotations;  // per frame, every slave link
  // the slave's link names (slave_points' order) and joint names (command's order)
  std::vector<std::string> slave_link_names, slave_joint_names;
  double slave_radius = 0.05;                        // [m] for drawing
  std::vector<AlarmRecord> alarms;  // raise and clear events, in time order
  SimMetrics metrics;  // metrics.json's content
  /// The gripper (status[f].grip per frame): its joint and spec ("" without a gripper), and where
  /// the operator's aperture came from (or why there is none: the gripper then holds).
  mapping::GripperSpec gripper;
  std::string grip_source;  // see gripper
  /// The recording's own skeleton per frame (human::MotionClip::skeleton), empty for other
  /// motions: the report draws it over the model arm (human_points) to check the import.
  std::vector<std::string> skeleton_names;
  std::vector<std::vector<Eigen::Vector3d>> skeleton;  // (see skeleton_names)
  /// What the motion's import could not tell (human::MotionClip::import_warnings); in metrics.json.
  std::vector<std::string> warnings;
};

/// Append one frame's arm poses to `r`: the master's drawn points (`draw`, human::kDrawLinks;
/// the last is the palm, the hand point), every slave link origin, and the slave's `tool` link as
/// the end effector. Shared by the sim runner and the serve-log reader.
void recordArmPoses(SimResult& r, const kinematics::Data& master,
                    const std::array<int, human::kDrawPoints>& draw, const kinematics::Data& slave, int tool);

/// The run metrics of a filled result: palm vs the tool at the target (mapped) and at the
/// command, posture against the profile's counterparts, shares of limited frames. `slave` is the
/// slave model, `profile` its profile; `cycle_seconds` may be empty (no timing).
void computeRunMetrics(SimResult& r, const kinematics::Model& slave, const mapping::RobotProfile& profile,
                       const std::vector<double>& cycle_seconds);

/// Run a scenario. Throws InputError for anything its files contain that is unusable.
SimResult runScenario(const Scenario& scenario);

/// Write `dir`/cycles.csv, alarms.jsonl, metrics.json (`dir` is created). Every write is checked:
/// InputError naming the file. Output folders go through core/output.hpp (sim::writeReport).
void writeSimOutputs(const SimResult& result, const std::filesystem::path& dir);

/// The run's metrics.json (docs/scenarios.md, "Output"): min_obstacle_distance_m is the signed
/// clearance (negative: a contact, null: no scene), obstacle_contact its frames and depth.
nlohmann::json simMetricsJson(const SimResult& result);

}  // namespace teleomap::sim

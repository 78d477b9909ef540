#pragma once
// What the control loop runs once per cycle: mapping and safety (TeleopPipeline), or anything
// else with the same contract. step() is the real-time path: no allocation, no exception.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string_view>

#include "teleomap/human/motion_clip.hpp"
#include "teleomap/mapping/gripper.hpp"
#include "teleomap/safety/sensor_rig.hpp"

namespace teleomap::cycle {

/// The safety layer's graded status (safety::SafetyStatus; a fault is reported as Stop): the worst
/// zone the sensors see, or that some (PartlyBlind) or all (Blind) of them have no valid reading
/// (docs/safety.md, "Blind sensors").
enum class SafetyLevel : std::uint8_t { Free, Caution, Stop, PartlyBlind, Blind };
// "free", "caution", "stop", "partly_blind", "blind".
std::string_view toString(SafetyLevel level);

/// A compact alarm as the loop forwards it (the safety layer has the full event).
struct AlarmNotice {
  double t = 0.0;              // [s]
  SafetyLevel level = SafetyLevel::Free;  // Caution, Stop, or Blind: the sensor has no valid reading
  bool raised = true;          // false: cleared
  int sensor = -1;  // index into the rig
  double distance = 0.0;       // [m]
  const char* link = "";       // static strings owned by the pipeline's model
  const char* human_place = "";  // where the operator's wearable shows it
};

// What a cycle of the pipeline did.
struct PipelineStatus {
  bool engaging = false;        // still ramping from the slave's pose to the mapped pose
  bool clamped = false;         // master outside its habitual workspace, mapping clamped
  bool limited = false;         // a slave position or velocity limit was active
  bool position_limited = false;  // ... a position limit (the mapped pose was clamped)
  bool velocity_limited = false;  // ... a velocity limit (the step was bounded)
  SafetyLevel safety = SafetyLevel::Free;  // worst zone over the sensors
  double min_distance = -1.0;   // [m] nearest sensed obstacle, < 0 when nothing is sensed
  int blind_sensors = 0;        // sensors without a valid reading beyond the drop-out hold
  std::uint32_t slowed_joints = 0;  // bit j (j < 32): the sensors slowed joint j below what was
                                    //     asked of the safety layer this cycle (Eq. 2 scale)
  std::span<const AlarmNotice> alarms;  // raised or cleared this cycle; valid until next step()
  mapping::GripStep grip;       // the gripper's command (mode None: the slave has no gripper)
};

// What the control loop runs once per cycle (the header above); TeleopPipeline is the one.
class CyclePipeline {
 public:
  virtual ~CyclePipeline() = default;
  // Number of slave joints.
  virtual int slaveDof() const = 0;
  /// Joint limits of the slave, for the loop's own stop ramp.
  virtual const Eigen::VectorXd& slaveLower() const = 0;
  // (see slaveLower())
  virtual const Eigen::VectorXd& slaveUpper() const = 0;
  /// Start a fresh engage ramp from the slave's current command (teleoperation starts or
  /// restarts after a watchdog stop).
  virtual void engage(const Eigen::VectorXd& q_slave) = 0;
  /// Clutch: while on, the slave holds; on release the mapping re-anchors q^H_0 so there is no
  /// jump.
  virtual void setClutch(bool on) = 0;
  /// Number of proximity sensors (the ids of the robot stream's readings: the rig's indices).
  virtual int numSensors() const { return 0; }
  /// Robot feedback for the following step()/guard() calls (docs/runtime.md, "Robot stream"):
  /// the measured pose (empty: none; the safety layer then senses at the previous command) and
  /// one reading per sensor (empty: the pipeline's own, simulated or none). Not copied: the spans
  /// must stay valid until the next call. No allocation.
  virtual void setFeedback(std::span<const double> /*measured_q*/, std::span<const safety::Reading> /*readings*/) {}
  /// The operator's grasp aperture for the next step() calls: [0, 1], or NaN for none (the
  /// gripper holds). The default (no gripper) ignores it.
  virtual void setAperture(double /*aperture*/) noexcept {}
  /// The gripper holding where it is (the loop does not teleoperate: waiting, watchdog hold).
  virtual mapping::GripStep holdGripper() noexcept { return {}; }
  /// The last cycle's mapped target before the speed limits and safety (the log's map columns).
  /// The default (a pipeline without a separate mapping stage): empty, the command stands for it.
  virtual const Eigen::VectorXd& mapped() const {
    static const Eigen::VectorXd none;
    return none;
  }
  /// One cycle: newest valid master angles in, slave command out.
  virtual PipelineStatus step(const human::ArmAngles& q_human, double t, double dt,
                              Eigen::Ref<Eigen::VectorXd> q_command) noexcept = 0;
  /// [rad per joint] What the last step() asked of its safety layer, before the layer scaled it
  /// (the mapped increment and the catch-up within the limits); the loop's stop ramp starts from it
  /// where the layer was slowing a joint (stop_ramp.hpp). Empty: no safety layer (the ramp starts
  /// from the command's own velocity).
  virtual std::span<const double> requestedStep() const { return {}; }
  /// The safety layer alone on the loop's stop ramp (watchdog, robot loss): the command moves from
  /// where it is (`q_command` in) by `step` [rad], each joint by at most max_step[j] [rad], and only
  /// as far as the safety layer lets it (`q_command` out). The default (no safety layer) takes the
  /// step within max_step.
  virtual PipelineStatus guard(const Eigen::VectorXd& step, const Eigen::VectorXd& max_step, double /*t*/,
                               double /*dt*/, Eigen::Ref<Eigen::VectorXd> q_command) noexcept {
    for (Eigen::Index j = 0; j < q_command.size() && j < step.size() && j < max_step.size(); ++j) {
      q_command[j] += step[j] < -max_step[j] ? -max_step[j] : (step[j] > max_step[j] ? max_step[j] : step[j]);
    }
    return {};
  }
};

}  // namespace teleomap::cycle

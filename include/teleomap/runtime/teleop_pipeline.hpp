#pragma once
// The teleoperation pipeline of one control cycle, shared by `teleomap sim` and `teleomap serve`
// so that both produce the same commands from the same master angles: mapping (the joint-group
// table, or the Cartesian forward-inverse baseline for comparison), then the safety layer.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/mapping/cartesian_baseline.hpp"
#include "teleomap/mapping/joint_group_mapper.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/runtime/pipeline.hpp"
#include "teleomap/runtime/safety_settings.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/sim/geometric_guard.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene.hpp"

namespace teleomap::runtime {

// The mapping of a pipeline: the joint-group table, or the Cartesian baseline (comparison).
enum class MappingKind { Table, Baseline };

// What a TeleopPipeline maps and protects (a scenario's or `serve`'s settings).
struct TeleopConfig {
  std::string robot = "lingxi5";      // slave URDF or built-in name
  MappingKind mapping = MappingKind::Table;  // table or baseline
  std::string table;                  // table file or name; empty = the robot profile's default
  std::string habitual;               // habitual workspace; empty = the profile's; "none" = none
  double stature = 1.70;              // [m] operator
  mapping::MapperOptions mapper;  // the table mapper's options
  mapping::BaselineOptions baseline;  // the baseline's options
  std::string scene;                  // scene file or name for simulated proximity; empty = none
  SafetySettings safety;              // the safety layer (on by default; sensors see nothing without a scene)
};

// The per-cycle pipeline of `sim` and `serve` (the header above): mapping, then safety.
class TeleopPipeline : public CyclePipeline {
 public:
  /// Loads and validates everything (throws InputError naming the file/key).
  explicit TeleopPipeline(const TeleopConfig& config);
  ~TeleopPipeline() override;

  // Number of slave joints.
  int slaveDof() const override { return slave_.nq(); }
  const Eigen::VectorXd& slaveLower() const override { return lower_; }
  // (see slaveLower())
  const Eigen::VectorXd& slaveUpper() const override { return upper_; }
  void engage(const Eigen::VectorXd& q_slave) override;
  void setClutch(bool on) override;
  int numSensors() const override { return filter_ ? filter_->rig().numSensors() : 0; }
  void setFeedback(std::span<const double> measured_q, std::span<const safety::Reading> readings) override;
  void setAperture(double aperture) noexcept override { aperture_ = aperture; }
  mapping::GripStep holdGripper() noexcept override { return gripper_.hold(); }
  PipelineStatus step(const human::ArmAngles& q_human, double t, double dt,
                      Eigen::Ref<Eigen::VectorXd> q_command) noexcept override;
  /// The safety filter's request of the last step() (SafetyResult::requested); empty without it.
  std::span<const double> requestedStep() const override;
  /// The safety filter alone on the loop's stop ramp (SafetyFilter::stopStep).
  PipelineStatus guard(const Eigen::VectorXd& step, const Eigen::VectorXd& max_step, double t, double dt,
                       Eigen::Ref<Eigen::VectorXd> q_command) noexcept override;
  /// Simulation only (`start: engaged`): the slave *starts* at the mapped pose of `q_human`, as if
  /// placed there before the recording; nothing moves it there (no ramp, no cycle through the
  /// safety filter that a log would not show). The table: Eq. 1 of this frame within the position
  /// limits; the baseline: its IK solved from several guesses (kept at `q_command` if none
  /// converges). `q_command` receives that pose; the mapper then tracks from it. Not for the
  /// real-time loop.
  void startEngagedAt(const human::ArmAngles& q_human, double dt, Eigen::VectorXd& q_command);

  // What the last step() saw and did, for logs and reports.
  const kinematics::Model& master() const { return master_; }
  // The slave's model.
  const kinematics::Model& slave() const { return slave_; }
  const Eigen::VectorXd& target() const { return target_; }   // [rad] mapped target (before safety)
  /// FK of the master at the last input. Computed on first use after a step, not in the cycle:
  /// only reports and logs need the operator's arm poses.
  const kinematics::Data& masterData() const;
  /// FK of the slave at the last command, computed on first use (the simulated sensors use it
  /// at the start of the next cycle; without a scene only reports do).
  const kinematics::Data& slaveData() const;
  const Eigen::Vector3d& handPoint() const;   // [m] palm centre, shoulder frame
  const Eigen::Vector3d& endEffector() const; // [m] slave tool point, base frame
  /// The master's drawn points (human::kDrawLinks) as link indices.
  const std::array<int, human::kDrawPoints>& masterDrawLinks() const { return master_draw_; }
  // Table or baseline.
  MappingKind mappingKind() const { return kind_; }
  // Baseline: IK failures so far (0 for the table).
  long ikFailures() const;
  // The table's file or built-in name (empty for the baseline).
  const std::string& tableSource() const { return table_source_; }
  /// The slave's profile: tool link, defaults, upper-arm and forearm counterparts.
  const mapping::RobotProfile& profile() const { return profile_; }
  // The slave's tool link (end effector) index.
  int toolLink() const { return tool_link_; }
  /// The gripper of the profile (present() false when the robot has none).
  const mapping::Gripper& gripper() const { return gripper_; }
  /// The last mapped pose before velocity limits and safety (Eq. 1 clamped into the position
  /// limits; the baseline's IK solution), for the "mapped target" metrics.
  const Eigen::VectorXd& mapped() const override { return mapped_; }
  /// The safety layer's last result (nullptr when safety is disabled), the simulated scene
  /// (nullptr without one), the rig, and the readings the last step used.
  const safety::SafetyResult* safetyResult() const { return safety_result_; }
  // (see safetyResult())
  const sim::Scene* scene() const { return scene_ ? &*scene_ : nullptr; }
  /// The hierarchy over the scene's obstacles, built with it (nullptr without a scene); the
  /// simulated sensors and the geometric guard use it.
  const sim::SceneIndex* sceneIndex() const { return scene_index_ ? &*scene_index_ : nullptr; }
  /// The simulated sensors (nullptr unless safety and a scene).
  const sim::ProximitySimulator* proximity() const { return proximity_ ? &*proximity_ : nullptr; }
  // (see safetyResult())
  const safety::SensorRig* rig() const { return filter_ ? &filter_->rig() : nullptr; }
  // (see safetyResult())
  const std::vector<safety::Reading>& readings() const { return readings_; }
  /// The geometric guard (nullptr unless safety.geometric_guard and a scene).
  const sim::GeometricGuard* geometricGuard() const { return geometric_guard_ ? &*geometric_guard_ : nullptr; }

 private:
  /// The filter on a target (update), or on the stop ramp's step with its caps (`ramp_cap`: stopStep).
  void applySafety(const Eigen::VectorXd& target, const Eigen::VectorXd* ramp_cap, double t, double dt,
                   Eigen::Ref<Eigen::VectorXd> q_command, PipelineStatus& status) noexcept;
  MappingKind kind_;
  kinematics::Model master_;
  kinematics::Model slave_;
  mutable kinematics::Data master_data_;
  mutable bool master_fk_current_ = false;
  human::ArmAngles last_human_ = human::ArmAngles::Zero();
  mutable kinematics::Data slave_data_;
  mutable bool slave_fk_current_ = false;
  Eigen::VectorXd last_command_;
  std::optional<mapping::JointGroupMapper> mapper_;
  std::optional<mapping::CartesianBaseline> baseline_;
  Eigen::VectorXd lower_, upper_, target_;
  std::array<int, human::kDrawPoints> master_draw_{};
  int palm_link_ = -1, tool_link_ = -1;
  bool clutched_ = false;
  mapping::Gripper gripper_;
  double aperture_ = std::numeric_limits<double>::quiet_NaN();  // none until the operator gives one
  std::string table_source_;
  mapping::RobotProfile profile_;
  Eigen::VectorXd mapped_;
  std::optional<sim::Scene> scene_;
  std::optional<sim::SceneIndex> scene_index_;  // built from scene_, never changed after
  std::optional<safety::SafetyFilter> filter_;
  std::optional<sim::ProximitySimulator> proximity_;
  std::optional<sim::GeometricGuard> geometric_guard_;  // safety.geometric_guard with a scene
  Eigen::VectorXd guard_previous_;
  Eigen::VectorXd ramp_cap_;  // the stop ramp's per-joint caps as scales of its step
  std::vector<safety::Reading> readings_;
  std::vector<std::string> sensor_places_;  // per sensor, for alarm notices
  std::vector<AlarmNotice> notices_;
  const safety::SafetyResult* safety_result_ = nullptr;
  std::span<const double> measured_;              // robot feedback (setFeedback), may be empty
  std::span<const safety::Reading> real_readings_;
};

}  // namespace teleomap::runtime

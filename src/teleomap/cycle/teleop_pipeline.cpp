#include "teleomap/cycle/teleop_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/mapping_table.hpp"

namespace teleomap::cycle {

namespace {

kinematics::Model loadSlave(const std::string& robot) {
  return kinematics::loadUrdfModel(kinematics::resolveRobot(robot));
}

}  // namespace

TeleopPipeline::TeleopPipeline(const TeleopConfig& config, std::unique_ptr<Simulation> simulation)
    : kind_(config.mapping),
      master_(human::loadHumanArm(config.stature)),
      slave_(loadSlave(config.robot)),
      master_data_(master_),
      slave_data_(slave_) {
  lower_ = slave_.lowerLimits();
  upper_ = slave_.upperLimits();
  target_ = Eigen::VectorXd::Zero(slave_.nq()).cwiseMax(lower_).cwiseMin(upper_);
  mapped_ = target_;
  last_command_ = target_;
  master_draw_ = human::drawLinkIndices(master_);
  palm_link_ = master_draw_.back();
  profile_ = mapping::loadRobotProfile(config.robot, slave_);
  tool_link_ = slave_.linkIndex(profile_.tip_link);
  if (profile_.gripper.present()) gripper_ = mapping::Gripper(profile_.gripper);
  if (kind_ == MappingKind::Table) {
    // The robot's own defaults (its profile), never another robot's.
    const std::string table = config.table.empty() ? profile_.table : config.table;
    if (table.empty()) {
      throw InputError("no default mapping table for robot '" + config.robot + "': write one with `teleomap synthesize " +
                       config.robot + " --out TABLE.yaml` and give it as the table");
    }
    mapping::MappingTable t = mapping::loadMappingTable(table, slave_);
    table_source_ = t.source;
    std::optional<mapping::HabitualWorkspace> habitual;
    const std::string hab = config.habitual.empty() ? profile_.habitual : config.habitual;
    if (!hab.empty() && hab != "none") habitual = mapping::loadHabitualWorkspace(hab, &master_, &slave_);
    mapping::MapperOptions mo = config.mapper;
    if (mo.tool_link.empty()) mo.tool_link = profile_.tip_link;  // the tool whose direction the command keeps
    mapper_.emplace(std::move(t), master_, slave_, habitual ? &*habitual : nullptr, mo);
  } else {
    mapping::BaselineOptions bo = config.baseline;
    bo.slave_tip = profile_.tip_link;  // the same end effector as the table's metrics
    baseline_.emplace(master_, slave_, bo);
  }
  simulation_ = std::move(simulation);
  ramp_cap_ = Eigen::VectorXd::Ones(slave_.nq());
  if (config.safety.enabled) {
    filter_.emplace(slave_, safety::makeSensorRig(slave_, config.safety.rig), config.safety.filter);
    const safety::SensorRig& rig = filter_->rig();
    readings_.assign(static_cast<size_t>(rig.numSensors()), safety::Reading{});
    for (const auto& sensor : rig.sensors) {
      sensor_places_.push_back(std::string(safety::toString(sensor.place.segment)) + ", " +
                               safety::toString(sensor.place.position) + ", " + safety::toString(sensor.place.side));
    }
    notices_.resize(static_cast<size_t>(2 * rig.numSensors() + 8));
    if (simulation_) simulated_ = simulation_->makeReadings(slave_, rig, config.safety.proximity);
    if (simulation_ && config.safety.geometric_guard) {
      guard_ = simulation_->makeGuard(slave_, config.safety.guard_margin);
      guard_previous_.resize(slave_.nq());
    }
  }
}

TeleopPipeline::~TeleopPipeline() = default;

void TeleopPipeline::engage(const Eigen::VectorXd& q_slave) {
  target_ = q_slave;
  if (filter_) filter_->reset(q_slave);
  if (mapper_) mapper_->engage(q_slave);
  if (baseline_) baseline_->reset(q_slave);
  last_command_ = q_slave;
  slave_fk_current_ = false;
  gripper_.engage();
}

void TeleopPipeline::setClutch(bool on) {
  if (on == clutched_) return;
  clutched_ = on;
  gripper_.setClutch(on);
  if (mapper_) {
    if (on) {
      mapper_->clutch();
    } else {
      mapper_->release();
    }
  }
}

void TeleopPipeline::setFeedback(std::span<const double> measured_q, std::span<const safety::Reading> readings) {
  measured_ = measured_q;
  reported_.set(readings);
}

PipelineStatus TeleopPipeline::step(const human::ArmAngles& q_human, double t, double dt,
                                    Eigen::Ref<Eigen::VectorXd> q_command) noexcept {
  PipelineStatus status;
  last_human_ = q_human;
  master_fk_current_ = false;
  if (mapper_) {
    const mapping::MapResult r = mapper_->update(q_human, dt);
    target_ = r.target;
    status.engaging = r.status.has(mapping::kEngaging);
    status.clamped = r.status.has(mapping::kOutsideHabitual);
    status.position_limited = r.status.has(mapping::kAtPositionLimit);
    status.velocity_limited = r.status.has(mapping::kVelocityLimited);
    status.limited = status.position_limited || status.velocity_limited;
    mapped_ = r.mapped;
  } else if (baseline_ && !clutched_) {
    try {
      const mapping::BaselineResult r = baseline_->update(q_human, dt);
      target_ = r.target;
      status.velocity_limited = (r.flags & mapping::kBaselineVelocityLimited) != 0;
      status.limited = status.velocity_limited;
      status.clamped = (r.flags & mapping::kIkFailed) != 0;
      mapped_ = r.solution;
    } catch (...) {
      // The baseline is a comparison path built on KDL; a failure holds the last target.
      status.clamped = true;
    }
  }
  applySafety(target_, nullptr, t, dt, q_command, status);
  // Not held by a proximity stop: what the sensors see near the tool is often the object to grasp.
  status.grip = gripper_.step(aperture_, dt);
  last_command_ = q_command;
  slave_fk_current_ = false;
  return status;
}

void TeleopPipeline::applySafety(const Eigen::VectorXd& target, const Eigen::VectorXd* ramp_cap, double t, double dt,
                                 Eigen::Ref<Eigen::VectorXd> q_command, PipelineStatus& status) noexcept {
  if (filter_) {
    // The sensors read at the pose the slave is in: the measured one when the robot reports it,
    // else the previous command. Real readings, when the robot sends them, replace the simulated.
    const bool measured = measured_.size() == static_cast<std::size_t>(slave_.nq());
    if (measured) {
      filter_->setSensingPose(Eigen::Map<const Eigen::VectorXd>(measured_.data(), slave_.nq()));
    } else {
      filter_->clearSensingPose();
    }
    ReadingSource* source = reported_.covers(readings_.size()) ? &reported_ : simulated_.get();
    if (source) {
      if (measured) {
        source->read(Eigen::Map<const Eigen::VectorXd>(measured_.data(), slave_.nq()), nullptr, t, readings_);
      } else {
        source->read(last_command_, &slaveData(), t, readings_);
      }
    }
    const safety::SafetyResult& sr = ramp_cap ? filter_->stopStep(q_command, target, *ramp_cap, readings_, dt)
                                              : filter_->update(q_command, target, readings_, dt);
    safety_result_ = &sr;
    if (guard_) guard_previous_ = q_command;
    q_command = sr.command;
    if (guard_) guard_->limit(guard_previous_, q_command, t);
    switch (sr.status) {
      case safety::SafetyStatus::Free: status.safety = SafetyLevel::Free; break;
      case safety::SafetyStatus::Caution: status.safety = SafetyLevel::Caution; break;
      case safety::SafetyStatus::PartlyBlind: status.safety = SafetyLevel::PartlyBlind; break;
      case safety::SafetyStatus::Blind: status.safety = SafetyLevel::Blind; break;
      default: status.safety = SafetyLevel::Stop; break;  // Stop, or Fault (command held)
    }
    status.blind_sensors = sr.blind_sensors;
    // Slowed by the sensors: the scale below what was asked (1, or the stop ramp's own cap).
    for (int j = 0; j < std::min(slave_.nq(), 32); ++j) {
      const double asked = ramp_cap ? (*ramp_cap)[j] : 1.0;
      if (sr.scale[j] < asked) status.slowed_joints |= std::uint32_t{1} << j;
    }
    status.min_distance = std::isfinite(sr.min_distance) ? sr.min_distance : -1.0;
    status.position_limited = status.position_limited || sr.position_limited;
    status.velocity_limited = status.velocity_limited || sr.velocity_limited;
    status.limited = status.limited || sr.velocity_limited || sr.position_limited;
    std::size_t n = 0;
    for (const safety::AlarmEvent& e : sr.events) {
      if (n >= notices_.size()) break;
      AlarmNotice& a = notices_[n++];
      a.t = t;
      a.raised = e.level != safety::Zone::Free;
      a.level = e.blind ? SafetyLevel::Blind
                : e.level == safety::Zone::Stop ? SafetyLevel::Stop
                : e.level == safety::Zone::Caution ? SafetyLevel::Caution
                : (e.previous == safety::Zone::Stop ? SafetyLevel::Stop : SafetyLevel::Caution);
      a.sensor = e.sensor;
      a.distance = std::isfinite(e.distance) ? e.distance : -1.0;
      a.link = slave_.link(e.link).name.c_str();
      a.human_place = sensor_places_[static_cast<size_t>(e.sensor)].c_str();
    }
    status.alarms = std::span<const AlarmNotice>(notices_.data(), n);
  } else {
    q_command = target;  // step() only: guard() moves by the step itself without a filter
  }
}

std::span<const double> TeleopPipeline::requestedStep() const {
  if (!safety_result_) return {};
  return {safety_result_->requested.data(), static_cast<std::size_t>(safety_result_->requested.size())};
}

PipelineStatus TeleopPipeline::guard(const Eigen::VectorXd& step, const Eigen::VectorXd& max_step, double t, double dt,
                                     Eigen::Ref<Eigen::VectorXd> q_command) noexcept {
  PipelineStatus status;
  const bool sizes = step.size() == slave_.nq() && max_step.size() == slave_.nq() && q_command.size() == slave_.nq();
  if (!sizes) {
    status.safety = SafetyLevel::Stop;  // hold: nothing usable to move by
  } else if (filter_) {
    // The caps as scales of the step: the filter lowers scales only, so Eq. 2 holds with them.
    for (int j = 0; j < slave_.nq(); ++j) {
      const double s = std::abs(step[j]);
      ramp_cap_[j] = s > 0.0 ? std::min(1.0, std::abs(max_step[j]) / s) : 1.0;
    }
    applySafety(step, &ramp_cap_, t, dt, q_command, status);
  } else {
    for (int j = 0; j < slave_.nq(); ++j) q_command[j] += std::clamp(step[j], -std::abs(max_step[j]), std::abs(max_step[j]));
  }
  status.grip = gripper_.hold();  // the watchdog stops the arm: the gripper holds
  last_command_ = q_command;
  slave_fk_current_ = false;
  return status;
}


void TeleopPipeline::startEngagedAt(const human::ArmAngles& q_human, double dt, Eigen::VectorXd& q_command) {
  if (baseline_) {
    if (baseline_->initialize(q_human)) {
      // initialize() starts the baseline at its solution: one update reads it out.
      q_command = baseline_->update(q_human, dt).target;
    }
    engage(q_command);
    baseline_->reset(q_command);
    return;
  }
  // The mapped pose of this frame (Eq. 1 within the position limits): one mapper update reads it
  // without moving anything; then every part starts there at rest, so the first logged cycle's
  // command is this pose and the mapper tracks from it (its engage ramp ends at once).
  const mapping::MapResult r = mapper_->update(q_human, dt);
  if (r.mapped.size() == q_command.size() && r.mapped.allFinite()) q_command = r.mapped;
  engage(q_command);
  // ... and the gripper at the operator's aperture (it holds where it starts without one).
  if (aperture_ >= 0.0) gripper_.reset(gripper_.positionFor(aperture_));
}

const kinematics::Data& TeleopPipeline::masterData() const {
  if (!master_fk_current_) {
    kinematics::forwardKinematics(master_, master_data_, last_human_);
    master_fk_current_ = true;
  }
  return master_data_;
}

const Eigen::Vector3d& TeleopPipeline::handPoint() const {
  return masterData().link_pose[static_cast<size_t>(palm_link_)].p;
}

const kinematics::Data& TeleopPipeline::slaveData() const {
  if (!slave_fk_current_) {
    kinematics::forwardKinematics(slave_, slave_data_, last_command_);
    slave_fk_current_ = true;
  }
  return slave_data_;
}

const Eigen::Vector3d& TeleopPipeline::endEffector() const {
  return slaveData().link_pose[static_cast<size_t>(tool_link_)].p;
}

long TeleopPipeline::ikFailures() const { return baseline_ ? baseline_->failures() : 0; }

}  // namespace teleomap::cycle

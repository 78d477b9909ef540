#include "teleomap/runtime/teleop_pipeline.hpp"

#include <filesystem>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/mapping_table.hpp"

namespace teleomap::runtime {

namespace {

kinematics::Model loadSlave(const std::string& robot) {
  return kinematics::loadUrdfModel(kinematics::resolveRobot(robot));
}

std::string robotStem(const std::string& robot) {
  return std::filesystem::path(robot).stem().string();
}

bool builtinExists(const std::string& name, const char* category) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dataDir() / category / (name + ".yaml"), ec);
}

}  // namespace

TeleopPipeline::TeleopPipeline(const TeleopConfig& config)
    : kind_(config.mapping),
      master_(human::loadHumanArm(config.stature)),
      slave_(loadSlave(config.robot)),
      master_data_(master_),
      slave_data_(slave_) {
  lower_ = slave_.lowerLimits();
  upper_ = slave_.upperLimits();
  target_ = Eigen::VectorXd::Zero(slave_.nq()).cwiseMax(lower_).cwiseMin(upper_);
  human_vec_ = Eigen::VectorXd::Zero(master_.nq());
  for (const char* name : {"shoulder", "elbow_link", "wrist_link", "palm"}) {
    const int i = master_.linkIndex(name);
    if (i < 0) throw InputError(std::string("the human arm model has no link '") + name + "'");
    master_draw_.push_back(i);
  }
  palm_link_ = master_.linkIndex("palm");
  tool_link_ = slave_.numLinks() - 1;
  if (kind_ == MappingKind::Table) {
    std::string table = config.table;
    if (table.empty()) {
      table = robotStem(config.robot) + "_table1";
      if (!builtinExists(table, "tables")) {
        throw InputError("no default mapping table for robot '" + config.robot +
                         "': give one (data/tables/<robot>_table1.yaml is looked for)");
      }
    }
    mapping::MappingTable t = mapping::loadMappingTable(table, slave_);
    table_source_ = t.source;
    std::optional<mapping::HabitualWorkspace> habitual;
    std::string hab = config.habitual;
    if (hab.empty() && builtinExists(robotStem(config.robot) + "_habitual", "tables")) {
      hab = robotStem(config.robot) + "_habitual";
    }
    if (!hab.empty()) habitual = mapping::loadHabitualWorkspace(hab, &master_, &slave_);
    mapper_.emplace(std::move(t), master_, slave_, habitual ? &*habitual : nullptr, config.mapper);
  } else {
    baseline_.emplace(master_, slave_, config.baseline);
  }
}

TeleopPipeline::~TeleopPipeline() = default;

void TeleopPipeline::engage(const Eigen::VectorXd& q_slave) {
  target_ = q_slave;
  if (mapper_) mapper_->engage(q_slave);
  if (baseline_) baseline_->reset(q_slave);
  kinematics::forwardKinematics(slave_, slave_data_, q_slave);
}

void TeleopPipeline::setClutch(bool on) {
  if (on == clutched_) return;
  clutched_ = on;
  if (mapper_) {
    if (on) {
      mapper_->clutch();
    } else {
      mapper_->release();
    }
  }
}

PipelineStatus TeleopPipeline::step(const human::ArmAngles& q_human, double /*t*/, double dt,
                                    Eigen::Ref<Eigen::VectorXd> q_command) noexcept {
  PipelineStatus status;
  for (int k = 0; k < master_.nq() && k < 7; ++k) human_vec_[k] = q_human[k];
  kinematics::forwardKinematics(master_, master_data_, human_vec_);
  if (mapper_) {
    const mapping::MapResult r = mapper_->update(human_vec_, dt);
    target_ = r.target;
    status.engaging = r.status.has(mapping::kEngaging);
    status.clamped = r.status.has(mapping::kOutsideHabitual);
    status.limited = r.status.has(mapping::kAtPositionLimit) || r.status.has(mapping::kVelocityLimited);
  } else if (baseline_ && !clutched_) {
    try {
      const mapping::BaselineResult r = baseline_->update(human_vec_, dt);
      target_ = r.target;
      status.limited = (r.flags & mapping::kBaselineVelocityLimited) != 0;
      status.clamped = (r.flags & mapping::kIkFailed) != 0;
    } catch (...) {
      // The baseline is a comparison path built on KDL; a failure holds the last target.
      status.clamped = true;
    }
  }
  q_command = target_;
  kinematics::forwardKinematics(slave_, slave_data_, q_command);
  return status;
}

const Eigen::Vector3d& TeleopPipeline::handPoint() const {
  return master_data_.link_pose[static_cast<size_t>(palm_link_)].p;
}

const Eigen::Vector3d& TeleopPipeline::endEffector() const {
  return slave_data_.link_pose[static_cast<size_t>(tool_link_)].p;
}

long TeleopPipeline::ikFailures() const { return baseline_ ? baseline_->failures() : 0; }

}  // namespace teleomap::runtime

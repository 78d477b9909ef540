#pragma once
// Where the cycle's proximity readings come from, and what a simulation may add to the cycle. The
// pipeline's safety layer reads every cycle through one interface, ReadingSource: a real robot's
// readings (ReportedReadings, what its stream reports) and simulated ones (sim::SceneSimulation's
// ray casting against a scene) alike, so that the cycle depends on no simulation (docs/architecture.md).
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>

#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/safety/proximity_config.hpp"
#include "teleomap/safety/sensor_rig.hpp"

namespace teleomap::cycle {

/// One reading per sensor of a rig for the cycle. Called in the real-time cycle: no allocation,
/// no exception.
class ReadingSource {
 public:
  virtual ~ReadingSource() = default;
  /// The readings with the slave at joint angles `q` [rad] at time `t` [s], into `out` (one entry
  /// per sensor of the rig). `poses`: the link poses at `q` when the caller has them (forward
  /// kinematics done), else nullptr (the source computes what it needs).
  virtual void read(const Eigen::Ref<const Eigen::VectorXd>& q, const kinematics::Data* poses, double t,
                    std::span<safety::Reading> out) noexcept = 0;
};

/// The readings a robot reported (its stream's, CyclePipeline::setFeedback): passed on as they
/// are. Not copied when set: the span must stay valid until the next set().
class ReportedReadings final : public ReadingSource {
 public:
  /// The robot's newest readings (empty: it reported none).
  void set(std::span<const safety::Reading> readings) noexcept { readings_ = readings; }
  /// Whether the report has one reading for each of `sensors` (> 0) sensors.
  bool covers(std::size_t sensors) const noexcept { return sensors > 0 && readings_.size() == sensors; }
  /// Copies the report (as many as both hold); the pose and time are the robot's own.
  void read(const Eigen::Ref<const Eigen::VectorXd>& /*q*/, const kinematics::Data* /*poses*/, double /*t*/,
            std::span<safety::Reading> out) noexcept override {
    std::copy_n(readings_.begin(), std::min(readings_.size(), out.size()), out.begin());
  }

 private:
  std::span<const safety::Reading> readings_;
};

/// A second limit on the command after the safety filter (sim::SceneSimulation's geometric guard:
/// the exact clearance to a known scene). In the real-time cycle: no allocation, no exception.
class CommandGuard {
 public:
  virtual ~CommandGuard() = default;
  /// Shortens `command` [rad] (in place), the step from `previous` [rad], at time `t` [s].
  virtual void limit(const Eigen::Ref<const Eigen::VectorXd>& previous, Eigen::Ref<Eigen::VectorXd> command,
                     double t) noexcept = 0;
};

/// What a simulated world gives the pipeline (sim::SceneSimulation): readings for its rig when the
/// robot reports none, and a guard on the command. Built once, when the pipeline knows its slave
/// and rig; the pipeline owns it, and it outlives what it makes.
class Simulation {
 public:
  virtual ~Simulation() = default;
  /// The simulated readings of `rig` on `slave` (both outlive the source), with `config`'s noise
  /// and drop-outs. Throws InputError for an invalid config.
  virtual std::unique_ptr<ReadingSource> makeReadings(const kinematics::Model& slave, const safety::SensorRig& rig,
                                                      const safety::ProximityConfig& config) const = 0;
  /// The guard keeping at least `margin` [m] of clearance (SafetySettings::geometric_guard);
  /// nullptr when this simulation has none.
  virtual std::unique_ptr<CommandGuard> makeGuard(const kinematics::Model& slave, double margin) const = 0;
};

}  // namespace teleomap::cycle

#pragma once
// A scene as the cycle's simulated world (cycle::Simulation): the rig's proximity sensors ray cast
// against it (ProximitySimulator) when the robot reports no readings, and the geometric guard on
// the command (GeometricGuard). `teleomap sim` and `teleomap serve --scene` plug it into the
// pipeline: cycle::TeleopPipeline(config, sim::sceneSimulation(scene)).
#include <memory>
#include <string>

#include "teleomap/cycle/reading_source.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene.hpp"
#include "teleomap/sim/scene_index.hpp"

namespace teleomap::sim {

// A scene as the cycle's simulated world (the header above).
class SceneSimulation final : public cycle::Simulation {
 public:
  /// The scene the sensors and the guard see, and its index, built once here: a cycle then costs
  /// what is near the arm, not the scene's size (issue 23).
  explicit SceneSimulation(Scene scene) : scene_(std::move(scene)), index_(scene_) {}
  SceneSimulation(const SceneSimulation&) = delete;  // the index refers to this scene
  SceneSimulation& operator=(const SceneSimulation&) = delete;
  /// ProximitySimulator on this scene.
  std::unique_ptr<cycle::ReadingSource> makeReadings(const kinematics::Model& slave, const safety::SensorRig& rig,
                                                     const safety::ProximityConfig& config) const override;
  /// GeometricGuard on this scene.
  std::unique_ptr<cycle::CommandGuard> makeGuard(const kinematics::Model& slave, double margin) const override;
  /// The scene (reports draw it and measure the clearance to it).
  const Scene& scene() const { return scene_; }
  /// The hierarchy over the scene's obstacles that the sensors, the guard and the clearance use.
  const SceneIndex& index() const { return index_; }

 private:
  Scene scene_;
  SceneIndex index_;  // after scene_: built from it
};

/// What makeReadings() returns: the rig's readings ray cast against the scene through its index,
/// at `q` or at the poses given.
class SceneReadings final : public cycle::ReadingSource {
 public:
  /// `scene` and `index` must outlive the readings.
  SceneReadings(const kinematics::Model& slave, const safety::SensorRig& rig, const safety::ProximityConfig& config,
                const Scene& scene, const SceneIndex& index);
  /// Ray cast (allocates and throws nothing).
  void read(const Eigen::Ref<const Eigen::VectorXd>& q, const kinematics::Data* poses, double t,
            std::span<safety::Reading> out) noexcept override;
  /// The simulated sensors (for tests and benchmarks: what the last read visited).
  const ProximitySimulator& proximity() const { return proximity_; }

 private:
  ProximitySimulator proximity_;
  const Scene& scene_;
};

/// The scene file or built-in name `scene` as a simulation (throws InputError naming the file);
/// nullptr for an empty name (free space: no simulated readings).
std::unique_ptr<SceneSimulation> sceneSimulation(const std::string& scene);

}  // namespace teleomap::sim

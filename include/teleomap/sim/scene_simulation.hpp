#pragma once
// A scene as the cycle's simulated world (cycle::Simulation): the rig's proximity sensors ray cast
// against it (ProximitySimulator) when the robot reports no readings, and the geometric guard on
// the command (GeometricGuard). `teleomap sim` and `teleomap serve --scene` plug it into the
// pipeline: cycle::TeleopPipeline(config, sim::sceneSimulation(scene)).
#include <memory>
#include <string>

#include "teleomap/cycle/reading_source.hpp"
#include "teleomap/sim/scene.hpp"

namespace teleomap::sim {

// A scene as the cycle's simulated world (the header above).
class SceneSimulation final : public cycle::Simulation {
 public:
  /// The scene the sensors and the guard see.
  explicit SceneSimulation(Scene scene) : scene_(std::move(scene)) {}
  /// ProximitySimulator on this scene.
  std::unique_ptr<cycle::ReadingSource> makeReadings(const kinematics::Model& slave, const safety::SensorRig& rig,
                                                     const safety::ProximityConfig& config) const override;
  /// GeometricGuard on this scene.
  std::unique_ptr<cycle::CommandGuard> makeGuard(const kinematics::Model& slave, double margin) const override;
  /// The scene (reports draw it and measure the clearance to it).
  const Scene& scene() const { return scene_; }

 private:
  Scene scene_;
};

/// The scene file or built-in name `scene` as a simulation (throws InputError naming the file);
/// nullptr for an empty name (free space: no simulated readings).
std::unique_ptr<SceneSimulation> sceneSimulation(const std::string& scene);

}  // namespace teleomap::sim

#include "teleomap/sim/scene_simulation.hpp"

#include "teleomap/sim/geometric_guard.hpp"
#include "teleomap/sim/proximity.hpp"

namespace teleomap::sim {

namespace {

// The geometric guard against the scene.
class SceneGuard final : public cycle::CommandGuard {
 public:
  SceneGuard(const kinematics::Model& slave, double margin, const Scene& scene, const SceneIndex& index)
      : guard_(slave, margin), scene_(scene) {
    guard_.setSceneIndex(&index);
  }
  void limit(const Eigen::Ref<const Eigen::VectorXd>& previous, Eigen::Ref<Eigen::VectorXd> command,
             double t) noexcept override {
    guard_.limit(previous, command, scene_, t);
  }

 private:
  GeometricGuard guard_;
  const Scene& scene_;
};

}  // namespace

SceneReadings::SceneReadings(const kinematics::Model& slave, const safety::SensorRig& rig,
                             const safety::ProximityConfig& config, const Scene& scene, const SceneIndex& index)
    : proximity_(slave, rig, config), scene_(scene) {
  proximity_.setSceneIndex(&index);
}

void SceneReadings::read(const Eigen::Ref<const Eigen::VectorXd>& q, const kinematics::Data* poses, double t,
                         std::span<safety::Reading> out) noexcept {
  if (poses) {
    proximity_.readFromPoses(*poses, scene_, t, out);
  } else {
    proximity_.read(q, scene_, t, out);
  }
}

std::unique_ptr<cycle::ReadingSource> SceneSimulation::makeReadings(const kinematics::Model& slave,
                                                                    const safety::SensorRig& rig,
                                                                    const safety::ProximityConfig& config) const {
  return std::make_unique<SceneReadings>(slave, rig, config, scene_, index_);
}

std::unique_ptr<cycle::CommandGuard> SceneSimulation::makeGuard(const kinematics::Model& slave, double margin) const {
  return std::make_unique<SceneGuard>(slave, margin, scene_, index_);
}

std::unique_ptr<SceneSimulation> sceneSimulation(const std::string& scene) {
  if (scene.empty()) return nullptr;
  return std::make_unique<SceneSimulation>(loadScene(scene));
}

}  // namespace teleomap::sim

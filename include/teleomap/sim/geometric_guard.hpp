#pragma once
// A second safety layer for simulation, when the scene is known: the exact clearance of the
// slave's link capsules to the scene (sim::minimumClearance) holds the command back. A step that
// would bring the arm closer than `margin` (and closer than it already is) is shortened along its
// own direction, by bisection, to the longest part that keeps min(margin, clearance now). The
// proximity sensors and Eq. 2 remain the first layer; this one exists for what a rig cannot see
// (a real slave does not know its scene, so it is off by default). Allocation-free, throw-free.
#include <Eigen/Core>
#include <vector>

#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/sim/scene.hpp"
#include "teleomap/sim/scene_index.hpp"

namespace teleomap::sim {

// The second safety layer for simulation (the header above).
class GeometricGuard {
 public:
  /// The model must outlive the guard. margin [m] >= 0.
  GeometricGuard(const kinematics::Model& model, double margin);

  /// Shortens `command` (in place) so that the clearance at it is at least min(margin,
  /// clearance at `previous`); returns the share of the step kept (1 = untouched). Scene at `time`.
  double limit(const Eigen::Ref<const Eigen::VectorXd>& previous, Eigen::Ref<Eigen::VectorXd> command,
               const Scene& scene, double time) noexcept;

  /// A hierarchy over the scene's obstacles (built from the scene passed to limit, outliving its
  /// use): the clearances then visit only the obstacles near the arm (the same results). Sizes its
  /// buffer here, so limit() allocates nothing. nullptr: every obstacle.
  void setSceneIndex(const SceneIndex* index) {
    index_ = index;
    candidates_.assign(index ? static_cast<size_t>(index->size()) : 0u, 0);
  }

  /// Clearance [m] at the last pose checked (the command returned), up to the broad-phase cut-off.
  double lastClearance() const { return last_clearance_; }
  // Commands shortened so far.
  int interventions() const { return interventions_; }

 private:
  double clearance(const Eigen::Ref<const Eigen::VectorXd>& q, const Scene& scene, double time) noexcept;
  const kinematics::Model& model_;
  double margin_;
  kinematics::Data data_;
  Eigen::VectorXd step_, trial_;
  double last_clearance_ = 0.0;
  int interventions_ = 0;
  const SceneIndex* index_ = nullptr;
  std::vector<int> candidates_;
};

}  // namespace teleomap::sim

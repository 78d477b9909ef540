#pragma once
// Simulated proximity sensors: each sensor of a rig casts a few rays (its axis and a cone around
// it) from the link surface against the scene; its reading is the nearest hit within range, with
// optional Gaussian noise and random drop-outs. The safety layer sees only the readings.
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/safety/proximity_config.hpp"
#include "teleomap/safety/sensor_rig.hpp"
#include "teleomap/sim/scene.hpp"
#include "teleomap/sim/scene_index.hpp"

namespace teleomap::sim {

// Simulated proximity sensors (the header above): a rig's readings in a scene.
class ProximitySimulator {
 public:
  static constexpr int kMaxRays = 32;  // per sensor

  /// The model and rig must outlive the simulator. Precomputes the ray pattern of every sensor.
  ProximitySimulator(const kinematics::Model& model, const safety::SensorRig& rig,
                     const safety::ProximityConfig& config = {});

  /// Readings of every sensor at joint configuration q and time t [s]. `out` must have one entry
  /// per sensor. `hit_obstacle`, if not empty (one per sensor), receives the index of the
  /// obstacle each reading comes from (-1: nothing) — ground truth for tests, no real sensor has
  /// it. Allocates nothing.
  void read(const Eigen::Ref<const Eigen::VectorXd>& q, const Scene& scene, double time,
            std::span<safety::Reading> out, std::span<int> hit_obstacle = {});

  /// The same from link poses already computed (data after forwardKinematics at q).
  void readFromPoses(const kinematics::Data& data, const Scene& scene, double time,
                     std::span<safety::Reading> out, std::span<int> hit_obstacle = {});

  // The link poses of the last read().
  const kinematics::Data& data() const { return data_; }

  /// A hierarchy over the scene's obstacles (built from the scene passed to read; it must outlive
  /// its use): each link then visits only the obstacles whose boxes come within its sensors'
  /// reach, not every obstacle. Ignored for a scene of another size; nullptr: every obstacle.
  /// The readings are the same either way (tested). The first read with an index sizes a buffer.
  void setSceneIndex(const SceneIndex* index) { index_ = index; }
  // The index set (nullptr: none).
  const SceneIndex* sceneIndex() const { return index_; }

  /// Pairs of a sensor-carrying link and an obstacle the last read tested (every pair without an
  /// index; with one, those near): what the index saves, observable (tests, benchmarks).
  long pairsVisited() const { return visited_; }

  /// Meshes by brute force: every ray of every sensor near a mesh against every triangle, none of
  /// the culls, hierarchy or state carried between reads (the tests' reference and the benchmark's
  /// baseline; the readings must be the same bit for bit).
  void setBruteForceMeshes(bool on) { brute_force_meshes_ = on; }

  /// Restart the noise and drop-out sequence (comparisons give each run the same realisation).
  void reseed(std::uint64_t seed) { rng_.seed(seed); noise_.reset(); }

 private:
  // The narrow phase of one obstacle (in the link frame) for the sensors of one link.
  void castPlane(int s_begin, int s_end, const Obstacle& plane, int obstacle);
  void castBox(int s_begin, int s_end, const Obstacle& box, int obstacle);
  void castRound(int s_begin, int s_end, const Obstacle& sphere_or_capsule, int obstacle);
  void castMesh(int s_begin, int s_end, const Obstacle& local, const TriangleMesh& mesh, int obstacle);
  // Sensor s's rays (link frame) through hit(direction, reach) -> distance or kNoHit, where reach
  // is the nearer of the range and the best hit so far; keeps the nearest with its obstacle.
  template <class Hit>
  void castRays(size_t s, int obstacle, const Hit& hit) {
    const int end = ray_begin_[s + 1];
    for (int k = ray_begin_[s]; k < end; ++k) {
      const double reach = std::min(best_[s], sensor_range_[s]);
      const double t = hit(ray_dirs_[static_cast<size_t>(k)], reach);
      if (t < best_[s] && t <= reach) {
        best_[s] = t;
        best_obstacle_[s] = obstacle;
      }
    }
  }

  const SceneIndex* index_ = nullptr;
  bool brute_force_meshes_ = false;
  long visited_ = 0;                       // pairs tested by the last read
  std::vector<int> candidates_;            // obstacles near a link (from the index)
  const kinematics::Model& model_;
  const safety::SensorRig& rig_;
  safety::ProximityConfig config_;
  kinematics::Data data_;
  std::vector<Eigen::Vector3d> ray_dirs_;  // link frame, rays of sensor s at ray_begin_[s]...
  std::vector<Eigen::Vector3d> sensor_pos_, sensor_axis_;  // link frame, per sensor
  std::vector<double> sensor_range_;
  std::vector<Eigen::Vector3d> cone_centre_;  // link frame, per sensor: bounding sphere of what it
  std::vector<double> cone_radius_;           // can see (the cone out to its range)
  std::vector<int> link_sensors_, link_sensor_begin_;  // sensors of links_[i] at [begin[i], begin[i+1])
  std::vector<double> best_;                // per sensor this cycle: nearest hit so far [m] ...
  std::vector<int> best_obstacle_;          // ... and its obstacle
  Obstacle local_;                          // the obstacle being cast against, in the link frame
  std::vector<int> ray_begin_;
  std::vector<std::pair<int, int>> ray_hint_;  // per ray: the mesh obstacle and triangle it hit last
  struct LeadRay {
    int obstacle = -1;  // the mesh obstacle ...
    int ray = -1;       // ... and the sensor's ray that gave its nearest hit on it last
    bool seen = false;  // whether the sensor saw that mesh the last time it was cast against it
  };
  std::vector<LeadRay> lead_ray_;  // per sensor (castMesh: cast first, and no sphere cull while seen)
  std::vector<double> cone_cos_, cone_sin_;  // of each sensor's half angle
  std::vector<int> links_;                 // links that carry sensors
  std::vector<Eigen::Vector3d> link_a_, link_b_;  // per link: axis segment (link frame) ...
  std::vector<double> link_reach_;         // ... and the capsule radius holding every sensor's reach
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

/// Segment (in the base frame) and radius of a link's collision capsule (the cylinder's axis and
/// radius); false when the link has no collision geometry.
bool linkCapsule(const kinematics::Model& model, const kinematics::Data& data, int link,
                 Eigen::Vector3d& a, Eigen::Vector3d& b, double& radius);

/// Smallest clearance [m] between the moving links' capsules and the scene (negative = inside);
/// `link`/`obstacle` receive the pair (-1 if none). Links no joint moves are skipped. Pairs
/// provably farther than `ignore_beyond` [m] are not computed exactly: the result is then
/// `ignore_beyond` (a lower bound), which makes contact checks cheap. With `index` (built from
/// `scene`) and a `buffer` for its candidates (sized on first use), only the obstacles near the
/// capsules are visited: the same result and pair (tested against the loop), at the cost of what
/// is near. Allocates nothing once the buffer has the scene's size.
double minimumClearance(const kinematics::Model& model, const kinematics::Data& data,
                        const Scene& scene, double time, int* link = nullptr, int* obstacle = nullptr,
                        double ignore_beyond = kNoHit, const SceneIndex* index = nullptr,
                        std::vector<int>* buffer = nullptr);

}  // namespace teleomap::sim

// Mesh scenes (docs/safety.md, "Mesh scenes"): the kitchen's table as one box, and the same table
// as a mesh of 10,000+ triangles (each face a fine grid, as a scan would give it), at the same
// place. In the same run:
//  - mesh/raycast: the rays of the designed rig's sensors (Lingxi, over the sweep near the table)
//    against the mesh through the hierarchy (teleomap) and against every triangle (brute_force);
//  - mesh/distance: the link capsules' axis segments to the mesh (the clearance query), the same;
//  - scene/cycle_near_table: one simulated safety cycle (ray casting of the designed rig and the
//    filter) on the sweep with the single box (teleomap) and with the mesh (mesh_10k).
// Targets (issue 23): the mesh cycle within 3x of the single-box cycle; brute force at least 10x
// slower than the hierarchy.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/sim/mesh.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene.hpp"
#include "teleomap/sim/scene_index.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
using Eigen::Vector3d;

namespace {

// A box's surface as a grid of triangles, `step` apart on every face (in the box's frame).
std::shared_ptr<const tsim::TriangleMesh> tessellatedBox(const Vector3d& size, double step) {
  std::vector<Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      const int nu = std::max(1, static_cast<int>(std::ceil(size[u] / step))), nw = std::max(1, static_cast<int>(std::ceil(size[w] / step)));
      const int base = static_cast<int>(v.size());
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nw; ++j) {
          Vector3d p;
          p[axis] = 0.5 * side * size[axis];
          p[u] = size[u] * (static_cast<double>(i) / nu - 0.5);
          p[w] = size[w] * (static_cast<double>(j) / nw - 0.5);
          v.push_back(p);
        }
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nw; ++j) {
          const int a = base + i * (nw + 1) + j, b = a + nw + 1;
          t.emplace_back(a, b, a + 1);
          t.emplace_back(a + 1, b, b + 1);
        }
    }
  return std::make_shared<const tsim::TriangleMesh>(std::move(v), std::move(t), "tessellated table");
}

struct Fixture {
  tk::Model slave = tk::loadUrdfModel(tk::resolveRobot("lingxi5"));
  ts::SensorRig rig = ts::makeSensorRig(slave, ts::designedRigConfig());
  Vector3d centre{0.85, 0.1, -0.1}, size{0.6, 0.9, 0.04};
  std::shared_ptr<const tsim::TriangleMesh> mesh = tessellatedBox(size, 0.0155);
  tsim::Scene box_scene, mesh_scene, crowded;  // crowded: the table and 1,000 boxes out of reach
  std::unique_ptr<tsim::SceneIndex> crowded_index;
  std::vector<Eigen::VectorXd> near;  // the joint-space sweep of bench_safety over the table
  std::vector<std::pair<Vector3d, Vector3d>> rays;      // mesh frame: origin, direction
  std::vector<std::pair<Vector3d, Vector3d>> segments;  // mesh frame: link capsule axes
  Fixture() {
    box_scene.obstacles.push_back(tsim::Obstacle::box("table", centre, size));
    mesh_scene.obstacles.push_back(tsim::Obstacle::triangleMesh("table", mesh, centre));
    crowded = box_scene;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 1000; ++i) {  // a room around the arm, 2-4 m away
      const Vector3d dir = Vector3d(u(rng), u(rng), 0.3 * u(rng)).normalized();
      crowded.obstacles.push_back(tsim::Obstacle::box("b", (2.0 + 2.0 * std::abs(u(rng))) * dir, Vector3d(0.2, 0.3, 0.4)));
    }
    crowded_index = std::make_unique<tsim::SceneIndex>(crowded);
    for (int k = 0; k < 2000; ++k) {
      const double t = 0.01 * k;
      Eigen::VectorXd q(slave.nq());
      q << 0.5 * std::sin(0.9 * t), -0.35 + 0.2 * std::sin(0.7 * t), 0.5 + 0.4 * std::sin(0.5 * t), 0.3 * std::sin(1.1 * t), 0.0;
      near.push_back(q);
    }
    tk::Data d(slave);
    for (size_t k = 0; k < near.size(); k += 40) {
      tk::forwardKinematics(slave, d, near[k]);
      for (const auto& s : rig.sensors) {
        const auto& T = d.link_pose[static_cast<size_t>(s.link)];
        rays.emplace_back(T * s.position - centre, T.R * s.direction);
      }
      for (int l = 0; l < slave.numLinks(); ++l) {
        Vector3d a, b;
        double r = 0;
        if (slave.coordinatesMovingLink(l) > 0 && tsim::linkCapsule(slave, d, l, a, b, r))
          segments.emplace_back(a - centre, b - centre);
      }
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void rayCast(benchmark::State& state, bool brute) {
  const Fixture& f = fixture();
  size_t i = 0;
  long hits = 0;
  for (auto _ : state) {
    const auto& [o, d] = f.rays[i];
    const double s = brute ? f.mesh->rayCastBruteForce(o, d, 0.5) : f.mesh->rayCast(o, d, 0.5);
    hits += s < 1.0;
    benchmark::DoNotOptimize(s);
    if (++i == f.rays.size()) i = 0;
  }
  state.counters["triangles"] = f.mesh->numTriangles();
  state.counters["hit_share"] = static_cast<double>(hits) / static_cast<double>(std::max<int64_t>(1, state.iterations()));
}

void distance(benchmark::State& state, bool brute) {
  const Fixture& f = fixture();
  size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = f.segments[i];
    const double s = brute ? f.mesh->segmentDistanceBruteForce(a, b) : f.mesh->segmentDistance(a, b);
    benchmark::DoNotOptimize(s);
    if (++i == f.segments.size()) i = 0;
  }
  state.counters["triangles"] = f.mesh->numTriangles();
}

void cycle(benchmark::State& state, int which) {
  const Fixture& f = fixture();
  const tsim::Scene& scene = which == 1 ? f.mesh_scene : (which >= 2 ? f.crowded : f.box_scene);
  ts::SafetyFilter sf(f.slave, f.rig);
  tsim::ProximitySimulator prox(f.slave, f.rig);
  if (which == 2) prox.setSceneIndex(f.crowded_index.get());
  std::vector<ts::Reading> readings(static_cast<size_t>(f.rig.numSensors()));
  Eigen::VectorXd q = f.near[0];
  sf.reset(q);
  size_t i = 0;
  long near = 0, cycles = 0;
  for (auto _ : state) {
    prox.read(q, scene, 0.0, readings);
    const ts::SafetyResult& r = sf.update(q, f.near[i], readings, 0.01);
    q = r.command;
    near += r.status != ts::SafetyStatus::Free;
    ++cycles;
    benchmark::DoNotOptimize(r.command.data());
    if (++i == f.near.size()) {
      i = 0;
      q = f.near[0];
      sf.reset(q);
    }
  }
  state.counters["rays"] = f.rig.numRays();
  state.counters["pairs"] = static_cast<double>(prox.pairsVisited());  // link-obstacle pairs, last read
  state.counters["not_free_share"] = static_cast<double>(near) / static_cast<double>(std::max(1L, cycles));
}

// minimumClearance (the oracle, the geometric guard) on the table and 1,000 boxes out of reach, over
// the sweep: through the index (teleomap) and the loop over every obstacle.
void clearance(benchmark::State& state, bool indexed) {
  const Fixture& f = fixture();
  tk::Data d(f.slave);
  std::vector<int> buffer;
  size_t i = 0;
  for (auto _ : state) {
    tk::forwardKinematics(f.slave, d, f.near[i]);
    const double c = indexed ? tsim::minimumClearance(f.slave, d, f.crowded, 0.0, nullptr, nullptr, tsim::kNoHit,
                                                      f.crowded_index.get(), &buffer)
                             : tsim::minimumClearance(f.slave, d, f.crowded, 0.0);
    benchmark::DoNotOptimize(c);
    if (++i == f.near.size()) i = 0;
  }
}

}  // namespace

BENCHMARK_CAPTURE(clearance, "index", true)->Name("scene/clearance_1000_boxes/teleomap");
BENCHMARK_CAPTURE(clearance, "loop", false)->Name("scene/clearance_1000_boxes/loop");
BENCHMARK_CAPTURE(rayCast, "bvh", false)->Name("mesh/raycast/teleomap");
BENCHMARK_CAPTURE(rayCast, "brute", true)->Name("mesh/raycast/brute_force");
BENCHMARK_CAPTURE(distance, "bvh", false)->Name("mesh/distance/teleomap");
BENCHMARK_CAPTURE(distance, "brute", true)->Name("mesh/distance/brute_force");
BENCHMARK_CAPTURE(cycle, "box", 0)->Name("scene/cycle_near_table/teleomap");
BENCHMARK_CAPTURE(cycle, "mesh", 1)->Name("scene/cycle_near_table/mesh_10k");
// The table and 1,000 boxes out of reach: with the scene index (teleomap) and every obstacle tested
// by every link (loop); beside it, the table alone.
BENCHMARK_CAPTURE(cycle, "crowded_index", 2)->Name("scene/cycle_1000_boxes/teleomap");
BENCHMARK_CAPTURE(cycle, "crowded_loop", 3)->Name("scene/cycle_1000_boxes/loop");
BENCHMARK_CAPTURE(cycle, "table_alone", 0)->Name("scene/cycle_1000_boxes/table_alone");

// Mesh obstacles and their hierarchy (sim/mesh.hpp): every query against brute force over the
// triangles, the distance against FCL (tests/support/fcl_oracle.cpp), the simulated sensors and
// clearances of a mesh against the same solid as a box, scene files with meshes (STL, OBJ, PLY
// through Assimp), and a safety cycle in a mesh scene allocates nothing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "support/alloc_counter.hpp"
#include "support/fcl_oracle.hpp"
#include "support/kdl_oracle.hpp"
#include "support/scratch.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/sim/mesh.hpp"
#include "teleomap/sim/proximity.hpp"
#include "teleomap/sim/scene.hpp"
#include "teleomap/sim/scene_index.hpp"
#include "teleomap/sim/scene_simulation.hpp"
#include "teleomap/sim/sim_runner.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/sim/scenario.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

// A box's surface as a grid of triangles, `step` apart on every face (box frame), outward wound.
std::shared_ptr<const tsim::TriangleMesh> tessellatedBox(const Vector3d& size, double step) {
  std::vector<Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      const int nu = std::max(1, static_cast<int>(std::ceil(size[u] / step)));
      const int nw = std::max(1, static_cast<int>(std::ceil(size[w] / step)));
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
  return std::make_shared<const tsim::TriangleMesh>(std::move(v), std::move(t), "box mesh");
}

// A random triangle soup (a "scan" of no particular shape).
std::shared_ptr<const tsim::TriangleMesh> soup(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  for (int i = 0; i < n; ++i) {
    const Vector3d c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) v.push_back(c + 0.1 * Vector3d(u(rng), u(rng), u(rng)));
    t.emplace_back(3 * i, 3 * i + 1, 3 * i + 2);
  }
  return std::make_shared<const tsim::TriangleMesh>(std::move(v), std::move(t), "soup");
}

}  // namespace

TEST(MeshScene, HierarchyQueriesEqualBruteForce) {
  std::mt19937_64 rng(teleomap::test::testSeed(2323));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto mesh = soup(rng, 2000);
  const int n = teleomap::test::testCount(5000);
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    const Vector3d o(u(rng), u(rng), u(rng)), d = Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double range = 0.2 + u(rng) * 0.0 + 0.6 * std::abs(u(rng));
    const double a = mesh->rayCast(o, d, range), b = mesh->rayCastBruteForce(o, d, range);
    if (std::isfinite(b)) ++hits;
    ASSERT_EQ(std::isfinite(a), std::isfinite(b)) << i;
    if (std::isfinite(a)) {
      ASSERT_NEAR(a, b, 1e-12) << i;
    }
    const Vector3d p = o, q = o + 0.3 * Vector3d(u(rng), u(rng), u(rng));
    const double da = mesh->segmentDistance(p, q), db = mesh->segmentDistanceBruteForce(p, q);
    ASSERT_NEAR(da, db, 1e-12) << i;
    // With a cut-off: exact below it, the cut-off (a lower bound) above.
    const double cut = 0.05;
    const double dc = mesh->segmentDistance(p, q, cut);
    if (db < cut) {
      ASSERT_NEAR(dc, db, 1e-12);
    } else {
      ASSERT_DOUBLE_EQ(dc, cut);
    }
  }
  EXPECT_GT(hits, n / 20);  // the rays must hit often enough for the comparison to mean something
}

// The 4-wide hierarchy's float slab tests (widened above rounding) and the ray hint against brute
// force, bit for bit, on the rays that stress them: along the grid's faces and edges, parallel to an
// axis (an inverse of +-inf), from vertices and grid lines, far from the frame's origin.
TEST(MeshScene, RayCastsEqualBruteForceOnAxisParallelAndGridRays) {
  std::mt19937_64 rng(teleomap::test::testSeed(2324));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3d size(0.6, 0.9, 0.04);
  const double step = 0.05;
  for (const Vector3d& shift : {Vector3d(0, 0, 0), Vector3d(1000.0, -500.0, 3.0)}) {
    // The box surface with its vertices moved by `shift` (the hierarchy is relative to its centre).
    const auto box = tessellatedBox(size, step);
    std::vector<Vector3d> v = box->vertices();
    for (auto& p : v) p += shift;
    const tsim::TriangleMesh mesh(v, box->triangles(), "shifted box");
    const int n = teleomap::test::testCount(20000);
    int hits = 0;
    for (int i = 0; i < n; ++i) {
      // Origins on the grid (a face's plane, a grid line, a vertex) or anywhere near the box.
      Vector3d o;
      for (int k = 0; k < 3; ++k) {
        const double h = 0.5 * size[k];
        switch (i % 4) {
          case 0: o[k] = std::round(u(rng) * 1.5 * h / step) * step; break;
          case 1: o[k] = (u(rng) < 0 ? -h : h); break;
          default: o[k] = 1.5 * h * u(rng);
        }
      }
      Vector3d d;
      switch ((i / 4) % 3) {
        case 0: d = Vector3d::Unit(static_cast<int>(i / 12) % 3) * (u(rng) < 0 ? -1.0 : 1.0); break;
        case 1: d = Vector3d(u(rng), u(rng), 0.0); d[static_cast<int>(i / 12) % 3] = 0.0; break;
        default: d = Vector3d(u(rng), u(rng), u(rng));
      }
      if (d.squaredNorm() == 0.0) d = Vector3d::UnitX();
      d.normalize();
      o += shift;
      const double range = i % 7 == 0 ? tsim::kNoHit : 0.05 + std::abs(u(rng));
      const double b = mesh.rayCastBruteForce(o, d, range);
      ASSERT_EQ(mesh.rayCast(o, d, range), b) << i << " shift " << shift.x();
      int hint = static_cast<int>((u(rng) + 1.0) * 0.5 * mesh.numTriangles());  // any hint: the same
      ASSERT_EQ(mesh.rayCast(o, d, range, hint), b) << i;
      ASSERT_EQ(mesh.rayCast(o, d, range, hint), b) << i;  // the hint it left: the same again
      hits += std::isfinite(b);
    }
    EXPECT_GT(hits, n / 4);
  }
}

// The box tests before a cast (mayHit, and mayHitMask for up to 32 rays from one origin) never
// turn away a ray that brute force sees hit within the reach: rays through the vertices, along the
// faces and grid lines, grazing the faces, parallel to an axis, ending on the surface, near and
// far from the frame's origin; and they do turn most of the others away.
TEST(MeshScene, BoxTestsBeforeACastNeverRejectARayThatHits) {
  std::mt19937_64 rng(teleomap::test::testSeed(2326));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3d size(0.6, 0.9, 0.04);
  for (const Vector3d& shift : {Vector3d(0, 0, 0), Vector3d(-800.0, 300.0, 1000.0)}) {
    const auto box = tessellatedBox(size, 0.05);
    std::vector<Vector3d> v = box->vertices();
    for (auto& p : v) p += shift;
    const tsim::TriangleMesh mesh(v, box->triangles(), "shifted box");
    const int n = teleomap::test::testCount(1500);
    int hits = 0, rejected = 0;
    for (int i = 0; i < n; ++i) {
      Vector3d o;
      for (int k = 0; k < 3; ++k) {
        const double h = 0.5 * size[k];
        o[k] = i % 3 == 0 ? (u(rng) < 0 ? -h : h) : 1.6 * h * u(rng);  // on a face's plane, or near the box
      }
      o += shift;
      double dx[32], dy[32], dz[32], range[2];
      for (int k = 0; k < 32; ++k) {
        Vector3d d;
        const Vector3d& p = v[static_cast<size_t>((u(rng) + 1.0) * 0.5 * static_cast<double>(v.size() - 1))];
        switch (k % 4) {
          case 0: d = p - o; break;  // through a vertex
          case 1: d = Vector3d::Unit(k / 4 % 3) * (u(rng) < 0 ? -1.0 : 1.0); break;
          case 2: d = p - o; d[k / 4 % 3] *= 1e-9 * u(rng); break;  // grazing, or in a face's plane
          default: d = Vector3d(u(rng), u(rng), u(rng));
        }
        if (d.squaredNorm() == 0.0) d = Vector3d::UnitZ();
        d.normalize();
        dx[k] = d.x(), dy[k] = d.y(), dz[k] = d.z();
      }
      // A reach that ends on the surface (the first ray's hit, when it has one), or any.
      const double hit0 = mesh.rayCastBruteForce(o, Vector3d(dx[0], dy[0], dz[0]), tsim::kNoHit);
      range[0] = std::isfinite(hit0) ? hit0 : 0.3;
      range[1] = 0.02 + 0.5 * std::abs(u(rng));
      for (const double r : range) {
        const std::uint32_t mask = mesh.mayHitMask(o, dx, dy, dz, 32, r);
        for (int k = 0; k < 32; ++k) {
          const Vector3d d(dx[k], dy[k], dz[k]);
          const bool hit = std::isfinite(mesh.rayCastBruteForce(o, d, r));
          hits += hit;
          if (hit) {
            ASSERT_TRUE(mask >> k & 1u) << i << " ray " << k << " reach " << r << " shift " << shift.z();
            ASSERT_TRUE(mesh.mayHit(o, d, r)) << i << " ray " << k;
          } else {
            rejected += (mask >> k & 1u) == 0;
          }
        }
        ASSERT_EQ(mesh.mayHitMask(o, dx, dy, dz, 5, r), mask & 31u) << i;  // fewer rays: the first of them
      }
    }
    EXPECT_GT(hits, n * 4);
    EXPECT_GT(rejected, n * 16);
  }
}

// nearSphere (the 4-wide float hierarchy) is conservative: every sphere that holds a point of the
// surface is near; and it does prune.
TEST(MeshScene, NearSphereNeverMissesATriangleWithinTheRadius) {
  std::mt19937_64 rng(teleomap::test::testSeed(2325));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto mesh = soup(rng, 500);
  const int n = teleomap::test::testCount(3000);
  int near = 0, pruned = 0;
  for (int i = 0; i < n; ++i) {
    const Vector3d c(0.8 * u(rng), 0.8 * u(rng), 0.8 * u(rng));
    const double exact = mesh->segmentDistanceBruteForce(c, c);
    // A radius at the distance (rounded either way), or above or below it.
    const double r = i % 3 == 0 ? exact : exact * (1.0 + 0.3 * u(rng));
    if (exact <= r) {
      ASSERT_TRUE(mesh->nearSphere(c, r)) << i << " distance " << exact << " radius " << r;
      ++near;
    } else if (!mesh->nearSphere(c, r)) {
      ++pruned;
    }
  }
  EXPECT_GT(near, n / 4);
  EXPECT_GT(pruned, n / 20);
}

TEST(MeshScene, DistanceAgreesWithFclAndTheBoxItTessellates) {
  const tk::Model m = tk::loadUrdfModel(teleomap::test::dataPath("robots/lingxi5.urdf"));
  tk::Data d(m);
  const Vector3d size(0.3, 0.5, 0.2), centre(0.55, -0.1, 0.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  tsim::Scene box, mesh;
  box.obstacles.push_back(tsim::Obstacle::box("b", centre, size, R));
  mesh.obstacles.push_back(tsim::Obstacle::triangleMesh("m", tessellatedBox(size, 0.02), centre, R));
  teleomap::test::FclOracle oracle(teleomap::test::dataPath("robots/lingxi5.urdf"), m);
  oracle.setScene(mesh);
  std::mt19937_64 rng(teleomap::test::testSeed(99));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = teleomap::test::testCount(300);
  int near = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q(m.nq());
    for (int j = 0; j < m.nq(); ++j) q[j] = std::clamp(1.2 * u(rng), m.lowerLimits()[j], m.upperLimits()[j]);
    tk::forwardKinematics(m, d, q);
    const double cb = tsim::minimumClearance(m, d, box, 0.0), cm = tsim::minimumClearance(m, d, mesh, 0.0);
    if (cb > 0.0) {
      // Outside the solid the surface's distance is the solid's.
      EXPECT_NEAR(cm, cb, 1e-7) << i;
      // FCL between the URDF's cylinders and the mesh: never closer than our capsules.
      const auto f = oracle.clearance(d, 0.0);
      EXPECT_LE(cm, f.clearance + 1e-5) << i;
      if (cb < 0.1) ++near;
    } else {
      EXPECT_LE(cm, 0.0 + 1e-12) << i;  // a capsule through the surface or inside: a contact either way...
    }
  }
  EXPECT_GT(near, 5);
}

TEST(MeshScene, SensorsReadAMeshAsTheBoxItTessellates) {
  const tk::Model m = tk::loadUrdfModel(teleomap::test::dataPath("robots/lingxi5.urdf"));
  const ts::SensorRig rig = ts::makeSensorRig(m, ts::designedRigConfig());
  tsim::ProximitySimulator pb(m, rig), pm(m, rig);
  const Vector3d size(0.6, 0.9, 0.04), centre(0.6, 0.1, -0.05);
  tsim::Scene box, mesh;
  box.obstacles.push_back(tsim::Obstacle::box("table", centre, size));
  mesh.obstacles.push_back(tsim::Obstacle::triangleMesh("table", tessellatedBox(size, 0.01), centre));
  ASSERT_GT(mesh.obstacles[0].mesh->numTriangles(), 10000);
  std::vector<ts::Reading> rb(static_cast<size_t>(rig.numSensors())), rm(rb.size());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int seen = 0;
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd q(m.nq());
    q << 0.5 * u(rng), -0.35 + 0.2 * u(rng), 0.5 + 0.4 * u(rng), 0.3 * u(rng), 0.0;
    pb.read(q, box, 0.0, rb);
    pm.read(q, mesh, 0.0, rm);
    for (size_t s = 0; s < rb.size(); ++s) {
      if (rb[s].distance == 0.0) continue;  // a sensor inside the solid: the surface is elsewhere
      ASSERT_EQ(std::isfinite(rb[s].distance), std::isfinite(rm[s].distance)) << i << " " << rig.sensors[s].name;
      if (std::isfinite(rb[s].distance)) {
        ASSERT_NEAR(rm[s].distance, rb[s].distance, 1e-9) << i << " " << rig.sensors[s].name;
        ++seen;
      }
    }
  }
  EXPECT_GT(seen, 1000);
}

// The simulator's mesh path (the culls, the hierarchy, and what it carries from one read to the
// next: per ray the triangle hit last, per sensor the ray cast first and whether the mesh was seen,
// which skips the sphere cull) gives the readings of brute force (every ray against every
// triangle), bit for bit, obstacle included: a sweep that comes near two meshes and a box and
// leaves them, read by one simulator, against a brute-force one at every step.
TEST(MeshScene, MeshReadingsEqualBruteForceAlongASweep) {
  const tk::Model m = tk::loadUrdfModel(teleomap::test::dataPath("robots/lingxi5.urdf"));
  const ts::SensorRig rig = ts::makeSensorRig(m, ts::designedRigConfig());
  tsim::Scene scene;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  scene.obstacles.push_back(
      tsim::Obstacle::triangleMesh("table", tessellatedBox(Vector3d(0.6, 0.9, 0.04), 0.04), Vector3d(0.85, 0.1, -0.1)));
  scene.obstacles.push_back(tsim::Obstacle::box("post", Vector3d(0.45, -0.35, 0.1), Vector3d(0.08, 0.08, 0.5)));
  scene.obstacles.push_back(
      tsim::Obstacle::triangleMesh("crate", tessellatedBox(Vector3d(0.2, 0.25, 0.3), 0.04), Vector3d(0.5, 0.4, 0.15), R));
  tsim::ProximitySimulator warm(m, rig), brute(m, rig);
  brute.setBruteForceMeshes(true);
  std::vector<ts::Reading> rw(static_cast<size_t>(rig.numSensors())), rf(rw.size());
  std::vector<int> hw(rw.size()), hf(rw.size());
  const int n = teleomap::test::testCount(400);
  int seen[3] = {0, 0, 0}, changed = 0;
  std::vector<int> last(rw.size(), -2);
  for (int k = 0; k < n; ++k) {
    const double t = 0.02 * k;
    Eigen::VectorXd q(m.nq());
    q << 1.2 * std::sin(0.7 * t), -0.35 + 0.3 * std::sin(0.9 * t), 0.5 + 0.5 * std::sin(0.5 * t), 0.6 * std::sin(1.3 * t), 0.0;
    warm.read(q, scene, 0.0, rw, hw);
    if (k % 4 != 0) continue;  // brute force is slow; the simulator carries its state across these
    brute.read(q, scene, 0.0, rf, hf);
    for (size_t s = 0; s < rw.size(); ++s) {
      ASSERT_EQ(rw[s].distance, rf[s].distance) << k << " " << rig.sensors[s].name;
      ASSERT_EQ(hw[s], hf[s]) << k << " " << rig.sensors[s].name;
      if (hw[s] >= 0) ++seen[hw[s]];
      changed += last[s] != -2 && last[s] != hw[s];
      last[s] = hw[s];
    }
  }
  // The sweep must see every obstacle and move the sensors from one to another or to nothing.
  EXPECT_GT(seen[0], n);
  EXPECT_GT(seen[1], n);
  EXPECT_GT(seen[2], n);
  EXPECT_GT(changed, n);
}

TEST(MeshScene, SceneFilesHoldMeshesAndBadOnesNameTheFileAndKey) {
  const fs::path dir = fs::temp_directory_path() / ("teleomap_mesh_scene_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream stl(dir / "tri.stl");
    stl << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
           "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    std::ofstream obj(dir / "quad.obj");
    obj << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    std::ofstream ply(dir / "tri.ply");
    ply << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  }
  std::ofstream(dir / "scene.yaml") << "obstacles:\n"
                                       "  - {name: floor, type: mesh, file: tri.stl, origin: [0, 0, -0.2], scale: 2}\n"
                                       "  - {type: mesh, file: quad.obj, rpy: [0, 0, 0.5]}\n"
                                       "  - {type: mesh, file: tri.ply}\n";
  const tsim::Scene s = tsim::loadScene((dir / "scene.yaml").string());
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].type, tsim::ShapeType::Mesh);
  EXPECT_EQ(s.obstacles[0].mesh->numTriangles(), 2);
  EXPECT_EQ(s.obstacles[1].mesh->numTriangles(), 2);  // the quad, triangulated
  EXPECT_EQ(s.obstacles[2].mesh->numTriangles(), 1);
  // The 2 m square floor 0.2 m below: a ray straight down from (0.5, 0.5, 0) hits it at 0.2 m.
  EXPECT_NEAR(tsim::rayCast(s.obstacles[0], Vector3d(0.5, 0.5, 0), -Vector3d::UnitZ(), 1.0), 0.2, 1e-12);
  EXPECT_NEAR(tsim::signedDistance(s.obstacles[0], Vector3d(1.5, 1.5, 0)), 0.2, 1e-12);
  auto expectError = [&](const std::string& yaml, const std::string& part) {
    std::ofstream(dir / "bad.yaml") << yaml;
    try {
      tsim::loadScene((dir / "bad.yaml").string());
      ADD_FAILURE() << "no error for " << yaml;
    } catch (const teleomap::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml:2"), std::string::npos) << e.what();
    }
  };
  expectError("obstacles:\n  - {type: mesh, file: none.stl}\n", "obstacles[0].file: no such mesh file");
  expectError("obstacles:\n  - {type: mesh, file: tri.stl, scale: 0}\n", "obstacles[0].scale: must be > 0");
  expectError("obstacles:\n  - {type: mesh, file: tri.stl, size: [1, 1, 1]}\n", "unknown key");
  expectError("obstacles:\n  - {type: mesh}\n", "missing key 'file'");
  std::ofstream(dir / "junk.stl") << "this is not a mesh";
  expectError("obstacles:\n  - {type: mesh, file: junk.stl}\n", "obstacles[0].file");
  fs::remove_all(dir);
}

TEST(MeshScene, ASafetyCycleInAMeshSceneAllocatesNothing) {
  const tk::Model m = tk::loadUrdfModel(teleomap::test::dataPath("robots/lingxi5.urdf"));
  const ts::SensorRig rig = ts::makeSensorRig(m, ts::designedRigConfig());
  ts::SafetyFilter f(m, rig);
  tsim::ProximitySimulator prox(m, rig);
  tsim::Scene scene = tsim::loadScene("kitchen");
  scene.obstacles.push_back(tsim::Obstacle::triangleMesh("scan", tessellatedBox(Vector3d(0.6, 0.9, 0.04), 0.01),
                                                         Vector3d(0.6, 0.1, -0.05)));
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  Eigen::VectorXd q = m.neutralConfiguration(), t = q;
  f.reset(q);
  prox.read(q, scene, 0.0, readings);
  tk::Data d(m);
  std::size_t ops = 0;
  int near = 0;
  {
    teleomap::test::AllocationCounter counter;
    for (int k = 0; k < 300; ++k) {
      t[1] = -0.35 + 0.2 * std::sin(0.02 * k);
      t[2] = 0.5 + 0.4 * std::sin(0.013 * k);
      prox.read(q, scene, 0.01 * k, readings);
      const ts::SafetyResult& r = f.update(q, t, readings, 0.01);
      near += r.status != ts::SafetyStatus::Free;
      q = r.command;
      tk::forwardKinematics(m, d, q);
      (void)tsim::minimumClearance(m, d, scene, 0.0);
    }
    ops = counter.count();
  }
  EXPECT_EQ(ops, 0u);
  EXPECT_GT(near, 10);  // the sensors saw the mesh
}

// The scene index (sim/scene_index.hpp): with a thousand boxes, hundreds of them near the arm,
// the readings are those of the loop over every obstacle, sensor by sensor and obstacle by obstacle.
TEST(SceneIndex, ReadingsWithTheIndexEqualTheLoopOverEveryObstacle) {
  const tk::Model m = tk::loadUrdfModel(teleomap::test::dataPath("robots/lingxi5.urdf"));
  const ts::SensorRig rig = ts::makeSensorRig(m, ts::designedRigConfig());
  std::mt19937_64 rng(teleomap::test::testSeed(11));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  tsim::Scene scene = tsim::loadScene("kitchen");  // planes too (always visited)
  for (int i = 0; i < 1000; ++i) {
    const Vector3d c(1.5 * u(rng), 1.5 * u(rng), 0.8 * u(rng));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(3.0 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    if (i % 3 == 0) scene.obstacles.push_back(tsim::Obstacle::sphere("s", c, 0.02 + 0.03 * std::abs(u(rng))));
    else scene.obstacles.push_back(tsim::Obstacle::box("b", c, Vector3d(0.05, 0.08, 0.03) * (1.5 + u(rng)), R));
  }
  scene.obstacles.push_back(tsim::Obstacle::capsule("moving", Vector3d(0.4, 0, 0.5), Vector3d(0.4, 0.2, 0.5), 0.03));
  scene.obstacles.back().velocity = Vector3d(0, 0, -0.3);
  const tsim::SceneIndex index(scene);
  ASSERT_EQ(index.size(), static_cast<int>(scene.obstacles.size()));
  tsim::ProximitySimulator plain(m, rig), indexed(m, rig);
  indexed.setSceneIndex(&index);
  std::vector<ts::Reading> ra(static_cast<size_t>(rig.numSensors())), rb(ra.size());
  std::vector<int> ha(ra.size()), hb(ra.size());
  const int n = teleomap::test::testCount(200);
  int seen = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q(m.nq());
    for (int j = 0; j < m.nq(); ++j) q[j] = std::clamp(1.5 * u(rng), m.lowerLimits()[j], m.upperLimits()[j]);
    const double t = 0.5 * std::abs(u(rng));
    plain.read(q, scene, t, ra, ha);
    indexed.read(q, scene, t, rb, hb);
    for (size_t s = 0; s < ra.size(); ++s) {
      ASSERT_EQ(ra[s].distance, rb[s].distance) << i << " " << rig.sensors[s].name;
      ASSERT_EQ(ha[s], hb[s]) << i << " " << rig.sensors[s].name;
      seen += std::isfinite(ra[s].distance);
    }
  }
  EXPECT_GT(seen, n * 20);
  // After the first read sized its buffer, a read with the index allocates nothing.
  Eigen::VectorXd q = m.neutralConfiguration();
  teleomap::test::AllocationCounter counter;
  for (int k = 0; k < 50; ++k) indexed.read(q, scene, 0.01 * k, rb, hb);
  EXPECT_EQ(counter.count(), 0u);
}

// minimumClearance (the oracle and the geometric guard) through the index: the loop's clearance and
// pair, bit for bit, on random scenes of boxes, spheres, capsules, meshes, planes and a moving
// obstacle, near and far (the search radius grows from 0.5 m), with and without a cut-off.
TEST(SceneIndex, ClearanceWithTheIndexEqualsTheLoopOverEveryObstacle) {
  const tk::Model m = tk::loadUrdfModel(teleomap::test::dataPath("robots/lingxi5.urdf"));
  tk::Data d(m);
  std::mt19937_64 rng(teleomap::test::testSeed(2326));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto mesh = tessellatedBox(Vector3d(0.2, 0.3, 0.1), 0.05);
  const int n = teleomap::test::testCount(300);
  int compared = 0, far = 0;
  std::vector<int> buffer;
  for (int i = 0; i < n; ++i) {
    tsim::Scene scene;
    const double spread = i % 4 == 0 ? 6.0 : 1.5;  // a quarter: everything may be metres away
    const int count = 1 + static_cast<int>((u(rng) + 1.0) * 40.0);
    for (int k = 0; k < count; ++k) {
      const Vector3d c(spread * u(rng), spread * u(rng), spread * u(rng));
      const Eigen::Matrix3d R = Eigen::AngleAxisd(3.0 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
      switch (k % 5) {
        case 0: scene.obstacles.push_back(tsim::Obstacle::box("b", c, Vector3d(0.1, 0.2, 0.05) * (1.5 + u(rng)), R)); break;
        case 1: scene.obstacles.push_back(tsim::Obstacle::sphere("s", c, 0.02 + 0.05 * std::abs(u(rng)))); break;
        case 2: scene.obstacles.push_back(tsim::Obstacle::capsule("c", c, c + 0.2 * Vector3d(u(rng), u(rng), u(rng)), 0.03)); break;
        case 3: scene.obstacles.push_back(tsim::Obstacle::triangleMesh("m", mesh, c, R)); break;
        default:
          if (k == 4 && i % 3 == 0) {
            scene.obstacles.push_back(tsim::Obstacle::plane("p", Vector3d(0, 0, -0.5 - std::abs(u(rng))), Vector3d(0, 0, 1)));
          } else {
            scene.obstacles.push_back(tsim::Obstacle::sphere("v", c, 0.05));
            if (k == 9) scene.obstacles.back().velocity = Vector3d(u(rng), u(rng), u(rng));
          }
      }
    }
    const tsim::SceneIndex index(scene);
    Eigen::VectorXd q(m.nq());
    for (int j = 0; j < m.nq(); ++j) q[j] = std::clamp(1.5 * u(rng), m.lowerLimits()[j], m.upperLimits()[j]);
    tk::forwardKinematics(m, d, q);
    const double t = 0.3 * std::abs(u(rng));
    for (const double cut : {tsim::kNoHit, 1.0, 0.1}) {
      int la = -2, oa = -2, lb = -2, ob = -2;
      const double a = tsim::minimumClearance(m, d, scene, t, &la, &oa, cut);
      const double b = tsim::minimumClearance(m, d, scene, t, &lb, &ob, cut, &index, &buffer);
      ASSERT_EQ(a, b) << i << " cut " << cut;
      ASSERT_EQ(la, lb) << i;
      ASSERT_EQ(oa, ob) << i;
      ++compared;
      far += cut == tsim::kNoHit && a > 0.5;
    }
  }
  EXPECT_EQ(compared, 3 * n);
  EXPECT_GT(far, n / 20);  // the radius had to grow in some scenes
}

// sim (the pipeline) builds the index once per scene and hands it to its sensors and guard: a
// thousand boxes 2-4 m away change nothing of a run (commands, clearances, alarms, bit for bit),
// and the sensors visit a few of them, not all.
TEST(SceneIndex, SimWithAThousandFarBoxesRunsAsWithoutThem) {
  const teleomap::test::Scratch dir("scene_index_sim");
  tsim::Scenario plain = tsim::loadScenario("kite_wall_table");
  plain.duration = 4.0;
  plain.teleop.safety.geometric_guard = true;
  // The scenario's own wall (data/scenes/fig8b_wall_left.yaml), then the far boxes.
  std::string yaml = "obstacles:\n  - {name: wall, type: box, center: [0.65, 0.372, 1.03], size: [0.4, 0.4, 0.4]}\n";
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Vector3d c = (2.0 + 2.0 * std::abs(u(rng))) * Vector3d(u(rng), u(rng), 0.3 * u(rng)).normalized();
    yaml += "  - {type: box, center: [" + std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " +
            std::to_string(c.z()) + "], size: [0.2, 0.3, 0.4]}\n";
  }
  tsim::Scenario crowded = plain;
  crowded.scene = dir.write("crowded.yaml", yaml);
  const tsim::SimResult a = tsim::runScenario(plain), b = tsim::runScenario(crowded);
  ASSERT_EQ(a.command.size(), b.command.size());
  ASSERT_GT(a.command.size(), 100u);
  for (size_t f = 0; f < a.command.size(); ++f) {
    ASSERT_EQ(a.command[f], b.command[f]) << f;
    ASSERT_EQ(a.clearance[f], b.clearance[f]) << f;
    ASSERT_EQ(a.status[f].safety, b.status[f].safety) << f;
    ASSERT_EQ(a.status[f].min_distance, b.status[f].min_distance) << f;
  }
  EXPECT_LT(*std::min_element(a.clearance.begin(), a.clearance.end()), 0.2);  // the wall was near
  // The scene's simulation builds its index once, and the sensors it makes for the pipeline use
  // it; with it, a read visits a few dozen of the 1,001 obstacles.
  const auto world = tsim::sceneSimulation(crowded.scene);
  ASSERT_NE(world, nullptr);
  EXPECT_EQ(world->index().size(), 1001);
  const teleomap::cycle::TeleopPipeline pipeline(crowded.teleop);
  const ts::SensorRig rig = ts::makeSensorRig(pipeline.slave(), crowded.teleop.safety.rig);
  const auto made = world->makeReadings(pipeline.slave(), rig, crowded.teleop.safety.proximity);
  const auto* readings = dynamic_cast<const tsim::SceneReadings*>(made.get());
  ASSERT_NE(readings, nullptr);
  EXPECT_EQ(readings->proximity().sceneIndex(), &world->index());
  tsim::ProximitySimulator with(pipeline.slave(), rig), without(pipeline.slave(), rig);
  with.setSceneIndex(&world->index());
  std::vector<ts::Reading> ra(static_cast<size_t>(rig.numSensors())), rb(ra.size());
  const Eigen::VectorXd q = b.command[b.command.size() / 2];
  with.read(q, world->scene(), 0.0, ra);
  without.read(q, world->scene(), 0.0, rb);
  for (size_t s = 0; s < ra.size(); ++s) ASSERT_EQ(ra[s].distance, rb[s].distance) << s;
  EXPECT_EQ(without.pairsVisited(), 1001L * 5);  // every obstacle, for each of the 5 links with sensors
  EXPECT_LT(with.pairsVisited(), 1001L * 5 / 50);
}

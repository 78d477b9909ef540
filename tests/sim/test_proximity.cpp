// Simulated proximity readings: exact distances along the sensor axis, the cone, range, noise and
// drop-out statistics, the broad phase being exact (same readings as brute force).
#include <gtest/gtest.h>

#include "support/models.hpp"

#include <Eigen/Geometry>
#include <random>

#include "support/kdl_oracle.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/sim/proximity.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
using Eigen::Vector3d;

namespace {
const tk::Model& lingxi() { return teleomap::test::builtinSlave(); }
int sensorNamed(const ts::SensorRig& rig, const std::string& name) {
  for (int s = 0; s < rig.numSensors(); ++s)
    if (rig.sensors[static_cast<size_t>(s)].name == name) return s;
  return -1;
}
}  // namespace

TEST(Proximity, AWallAheadIsSeenAtItsExactDistanceByTheTipSensor) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  tsim::ProximitySimulator prox(m, rig);
  tsim::Scene scene;
  // Zero pose: the tool at x = 1.38 m, z = 0.2 m; a wall at x = 1.6 m.
  scene.obstacles.push_back(tsim::Obstacle::plane("wall", Vector3d(1.6, 0, 0), Vector3d(-1, 0, 0)));
  std::vector<ts::Reading> r(static_cast<size_t>(rig.numSensors()));
  std::vector<int> hit(r.size());
  prox.read(Eigen::VectorXd::Zero(m.nq()), scene, 0.0, r, hit);
  const int tip = sensorNamed(rig, "gripper_link/tip/0");
  ASSERT_GE(tip, 0);
  EXPECT_NEAR(r[static_cast<size_t>(tip)].distance, 0.22, 1e-12);
  EXPECT_EQ(hit[static_cast<size_t>(tip)], 0);
  // Ring sensors look sideways: their cones (15 deg) never reach a wall parallel to them.
  EXPECT_EQ(r[static_cast<size_t>(sensorNamed(rig, "forearm_link/middle/0"))].distance, ts::Reading::kNothing);
  // Out of range: wall at 2 m is 0.62 m from the tip (range 0.5 m).
  scene.obstacles[0].position.x() = 2.0;
  prox.read(Eigen::VectorXd::Zero(m.nq()), scene, 0.0, r);
  EXPECT_EQ(r[static_cast<size_t>(tip)].distance, ts::Reading::kNothing);
  // A moving wall coming closer at 0.1 m/s.
  scene.obstacles[0].velocity = Vector3d(-0.1, 0, 0);
  prox.read(Eigen::VectorXd::Zero(m.nq()), scene, 2.0, r);
  EXPECT_NEAR(r[static_cast<size_t>(tip)].distance, 0.42, 1e-12);
}

TEST(Proximity, TheConeSeesOffAxisObjectsTheAxisMisses) {
  const tk::Model& m = lingxi();
  ts::RigConfig c;
  c.rays_per_sensor = 1;
  const ts::SensorRig axis_only = ts::makeSensorRig(m, c);
  const ts::SensorRig cone = ts::makeSensorRig(m);
  tsim::Scene scene;
  // A small ball 0.3 m above the forearm's middle ring, 0.06 m along the arm: 11 deg off the
  // upward sensor's axis, inside its 15 deg cone.
  scene.obstacles.push_back(tsim::Obstacle::sphere("ball", Vector3d(0.875 + 0.06, 0, 0.25 + 0.30), 0.02));
  for (const ts::SensorRig* rig : {&axis_only, &cone}) {
    tsim::ProximitySimulator prox(m, *rig);
    std::vector<ts::Reading> r(static_cast<size_t>(rig->numSensors()));
    prox.read(Eigen::VectorXd::Zero(m.nq()), scene, 0.0, r);
    const double dist = r[static_cast<size_t>(sensorNamed(*rig, "forearm_link/middle/2"))].distance;
    if (rig == &axis_only) {
      EXPECT_EQ(dist, ts::Reading::kNothing);
    } else {
      EXPECT_LT(dist, 0.31);
    }
  }
}

TEST(Proximity, BroadPhaseIsExactAgainstBruteForce) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  tsim::ProximitySimulator prox(m, rig);
  const tsim::Scene scene = tsim::loadScene("kitchen");
  std::mt19937_64 rng(teleomap::test::testSeed(21));
  std::vector<ts::Reading> r(static_cast<size_t>(rig.numSensors()));
  tk::Data d(m);
  const int n = teleomap::test::testCount(300);
  int seen = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd q = teleomap::test::randomConfiguration(m, rng);
    prox.read(q, scene, 0.0, r);
    tk::forwardKinematics(m, d, q);
    for (int s = 0; s < rig.numSensors(); ++s) {
      const ts::Sensor& se = rig.sensors[static_cast<size_t>(s)];
      const auto& T = d.link_pose[static_cast<size_t>(se.link)];
      const Vector3d o = T * se.position, a = T.R * se.direction;
      const Vector3d u = T.R * se.cone_u, v = a.cross(u);
      double best = tsim::kNoHit;
      for (int k = 0; k < se.rays; ++k) {
        const double phi = 2.0 * M_PI * (k - 1) / (se.rays - 1);
        const Vector3d dir = k == 0 ? a
                                    : Vector3d(std::cos(se.cone_half_angle) * a +
                                               std::sin(se.cone_half_angle) * (std::cos(phi) * u + std::sin(phi) * v));
        for (const auto& ob : scene.obstacles) best = std::min(best, tsim::rayCast(ob, o, dir.normalized(), se.range));
      }
      const double got = r[static_cast<size_t>(s)].distance;
      if (best == tsim::kNoHit) {
        EXPECT_EQ(got, ts::Reading::kNothing);
      } else {
        EXPECT_NEAR(got, best, 1e-12);
        ++seen;
      }
    }
  }
  EXPECT_GT(seen, n);
}

TEST(Proximity, NoiseAndDropoutHaveTheConfiguredStatistics) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  teleomap::safety::ProximityConfig pc;
  pc.noise_stddev = 0.01;
  pc.dropout_probability = 0.1;
  tsim::ProximitySimulator prox(m, rig, pc);
  tsim::Scene scene;
  scene.obstacles.push_back(tsim::Obstacle::plane("wall", Vector3d(1.6, 0, 0), Vector3d(-1, 0, 0)));
  const int tip = sensorNamed(rig, "gripper_link/tip/0");
  std::vector<ts::Reading> r(static_cast<size_t>(rig.numSensors()));
  double sum = 0.0, sum2 = 0.0;
  int valid = 0, total = 0, lost = 0;
  for (int k = 0; k < 20000; ++k) {
    prox.read(Eigen::VectorXd::Zero(m.nq()), scene, 0.0, r);
    for (const auto& x : r) {
      ++total;
      if (!x.valid) ++lost;
    }
    const auto& t = r[static_cast<size_t>(tip)];
    if (!t.valid) continue;
    ++valid;
    sum += t.distance - 0.22;
    sum2 += (t.distance - 0.22) * (t.distance - 0.22);
  }
  EXPECT_NEAR(sum / valid, 0.0, 5 * 0.01 / std::sqrt(valid));
  EXPECT_NEAR(std::sqrt(sum2 / valid), 0.01, 0.0005);
  EXPECT_NEAR(static_cast<double>(lost) / total, 0.1, 0.005);
  EXPECT_THROW(teleomap::safety::validate(teleomap::safety::ProximityConfig{0.0, 1.5, 1}), teleomap::InputError);
  // A hand-made rig with a cone the culling cannot bound is refused up front.
  ts::SensorRig wide = rig;
  wide.sensors[3].cone_half_angle = 1.6;
  try {
    tsim::ProximitySimulator bad(m, wide);
    ADD_FAILURE() << "a cone wider than 90 degrees was accepted";
  } catch (const teleomap::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(wide.sensors[3].name), std::string::npos) << e.what();
  }
}

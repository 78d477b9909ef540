// Scene primitives: exact ray casts against sphere tracing of the exact signed distance (an
// independent method), signed distances against their definitions, moving obstacles, and the
// YAML loader's validation (file, line and key in every error).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "support/kdl_oracle.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/sim/scene.hpp"

namespace tsim = teleomap::sim;
using Eigen::Vector3d;

namespace {

Vector3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Vector3d(g(rng), g(rng), g(rng)).normalized();
}

tsim::Obstacle randomObstacle(std::mt19937_64& rng, int type) {
  std::uniform_real_distribution<double> u(-0.5, 0.5), pos(0.05, 0.4);
  const Vector3d c(u(rng), u(rng), u(rng));
  switch (type) {
    case 0: return tsim::Obstacle::plane("p", c, randomUnit(rng));
    case 1: {
      Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
      q.normalize();
      return tsim::Obstacle::box("b", c, Vector3d(pos(rng), pos(rng), pos(rng)), q.toRotationMatrix());
    }
    case 2: return tsim::Obstacle::sphere("s", c, pos(rng));
    default: return tsim::Obstacle::capsule("c", c, c + 0.6 * randomUnit(rng), pos(rng) * 0.5);
  }
}

// Sphere tracing: step by the signed distance until the surface is reached.
double sphereTrace(const tsim::Obstacle& o, const Vector3d& origin, const Vector3d& dir, double range) {
  double s = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double d = tsim::signedDistance(o, origin + s * dir);
    if (d <= 1e-11) return s;
    s += d;
    if (s > range) return tsim::kNoHit;
  }
  return tsim::kNoHit;
}

}  // namespace

TEST(Scene, RayCastsEqualSphereTracingForEveryPrimitive) {
  std::mt19937_64 rng(teleomap::test::testSeed(3));
  const int n = teleomap::test::testCount(20000);
  int hits[4] = {0, 0, 0, 0}, inside = 0;
  for (int i = 0; i < n; ++i) {
    const int type = i % 4;
    const tsim::Obstacle o = randomObstacle(rng, type);
    const Vector3d origin = 1.5 * randomUnit(rng) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    // Aim roughly at the obstacle half of the time so that hits are common.
    Vector3d dir = randomUnit(rng);
    if ((i / 4) % 2 == 0) dir = (o.position - origin + 0.1 * randomUnit(rng)).normalized();
    const double range = 3.0;
    const double s = tsim::rayCast(o, origin, dir, range);
    const double ref = sphereTrace(o, origin, dir, range);
    if (tsim::signedDistance(o, origin) <= 0.0) {
      EXPECT_EQ(s, 0.0) << "origin inside";
      ++inside;
      continue;
    }
    if (ref == tsim::kNoHit) {
      // Grazing rays: sphere tracing may stall short of a tangent hit; accept a hit only if it is
      // really on the surface.
      if (s != tsim::kNoHit) {
        EXPECT_NEAR(tsim::signedDistance(o, origin + s * dir), 0.0, 1e-9);
      }
      continue;
    }
    ASSERT_NE(s, tsim::kNoHit) << tsim::toString(o.type) << " case " << i;
    EXPECT_NEAR(s, ref, 1e-7) << tsim::toString(o.type) << " case " << i;
    EXPECT_NEAR(tsim::signedDistance(o, origin + s * dir), 0.0, 1e-9);
    ++hits[type];
  }
  for (int t = 0; t < 4; ++t) EXPECT_GT(hits[t], n / 200) << "type " << t;
  EXPECT_GT(inside, 0);
}

TEST(Scene, RangeLimitsTheRayAndMovingObstaclesTranslate) {
  const auto s = tsim::Obstacle::sphere("s", Vector3d(1.0, 0, 0), 0.2);
  EXPECT_NEAR(tsim::rayCast(s, Vector3d::Zero(), Vector3d::UnitX(), 1.0), 0.8, 1e-15);
  EXPECT_EQ(tsim::rayCast(s, Vector3d::Zero(), Vector3d::UnitX(), 0.79), tsim::kNoHit);
  EXPECT_EQ(tsim::rayCast(s, Vector3d::Zero(), -Vector3d::UnitX(), 5.0), tsim::kNoHit);
  auto m = s;
  m.velocity = Vector3d(-0.5, 0, 0);
  EXPECT_NEAR(tsim::rayCast(m, Vector3d::Zero(), Vector3d::UnitX(), 1.0, 1.0), 0.3, 1e-15);
  EXPECT_NEAR(tsim::signedDistance(m, Vector3d::Zero(), 1.0), 0.3, 1e-15);
  const auto wall = tsim::Obstacle::plane("w", Vector3d(2, 0, 0), Vector3d(-1, 0, 0));
  EXPECT_NEAR(tsim::rayCast(wall, Vector3d::Zero(), Vector3d(1, 1, 0).normalized(), 5.0), 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(tsim::rayCast(wall, Vector3d::Zero(), Vector3d::UnitY(), 5.0), tsim::kNoHit);
}

TEST(Scene, BoxSignedDistanceAndSegmentDistanceMatchTheirDefinitions) {
  std::mt19937_64 rng(teleomap::test::testSeed(4));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = teleomap::test::testCount(2000);
  for (int i = 0; i < n; ++i) {
    const tsim::Obstacle o = randomObstacle(rng, i % 4);
    const Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    // Dense sampling of the point distance along the segment bounds the exact minimum from above.
    double sampled = 1e9;
    for (int k = 0; k <= 4000; ++k) sampled = std::min(sampled, tsim::signedDistance(o, a + (k / 4000.0) * (b - a)));
    const double exact = tsim::segmentSignedDistance(o, a, b);
    EXPECT_LE(exact, sampled + 1e-9) << tsim::toString(o.type);
    EXPECT_GE(exact, sampled - (b - a).norm() / 4000.0 - 1e-9) << tsim::toString(o.type);
  }
  // Box distance from its definition: outside the nearest-point distance, inside minus the depth.
  const auto box = tsim::Obstacle::box("b", Vector3d(1, 2, 3), Vector3d(0.2, 0.4, 0.6));
  EXPECT_NEAR(tsim::signedDistance(box, Vector3d(1, 2, 3)), -0.1, 1e-15);
  EXPECT_NEAR(tsim::signedDistance(box, Vector3d(1.4, 2, 3)), 0.3, 1e-15);
  EXPECT_NEAR(tsim::signedDistance(box, Vector3d(1.4, 2.6, 3)), std::hypot(0.3, 0.4), 1e-15);
}

TEST(Scene, LoadsTheBuiltInScenes) {
  for (const char* name : {"fig8b_wall", "kitchen"}) {
    const tsim::Scene s = tsim::loadScene(name);
    EXPECT_FALSE(s.obstacles.empty()) << name;
  }
  const tsim::Scene k = tsim::loadScene("kitchen");
  EXPECT_EQ(k.obstacles.size(), 10u);
}

TEST(Scene, YamlOfEveryTypeIsReadInSIUnits) {
  const tsim::Scene s = tsim::loadSceneFromString(R"(
name: test
obstacles:
  - {name: wall, type: plane, point: [1, 0, 0], normal: [-2, 0, 0]}
  - {name: table, type: box, center: [0.5, 0, -0.2], size: [0.4, 0.6, 0.02], rpy: [0, 0, 1.5707963267948966]}
  - {name: ball, type: sphere, center: [0, 1, 0], radius: 0.1, velocity: [0, -0.1, 0]}
  - {name: pole, type: capsule, a: [0, 0, 0], b: [0, 0, 1], radius: 0.03}
)", "inline.yaml");
  ASSERT_EQ(s.obstacles.size(), 4u);
  EXPECT_EQ(s.name, "test");
  EXPECT_TRUE(s.obstacles[0].normal.isApprox(Vector3d(-1, 0, 0)));
  EXPECT_TRUE(s.obstacles[1].half_extents.isApprox(Vector3d(0.2, 0.3, 0.01)));
  EXPECT_TRUE((s.obstacles[1].rotation * Vector3d::UnitX()).isApprox(Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(s.obstacles[2].velocity.isApprox(Vector3d(0, -0.1, 0)));
  EXPECT_EQ(s.obstacles[3].type, tsim::ShapeType::Capsule);
}

TEST(Scene, InvalidYamlNamesFileLineAndKey) {
  struct Bad {
    const char* yaml;
    const char* expected;
  };
  const Bad cases[] = {
      {"obstacles:\n  - {type: sphere, center: [0, 0, 0], radius: 0}\n", "obstacles[0].radius"},
      {"obstacles:\n  - {type: sphere, center: [0, .nan, 0], radius: 1}\n", "obstacles[0].center[1]"},
      {"obstacles:\n  - {type: box, center: [0, 0, 0], size: [1, 0, 1]}\n", "obstacles[0].size"},
      {"obstacles:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 0]}\n", "obstacles[0].normal"},
      {"obstacles:\n  - {type: capsule, a: [0, 0, 0], b: [0, 0, 0], radius: 1}\n", "obstacles[0].b"},
      {"obstacles:\n  - {type: sphere, center: [0, 0, 0], radius: 1, colour: red}\n", "obstacles[0].colour"},
      {"obstacles:\n  - {type: cone, center: [0, 0, 0]}\n", "obstacles[0].type"},
      {"obstacles:\n  - {type: sphere, radius: 1}\n", "missing key 'center'"},
      {"obstacles:\n  - {type: sphere, center: [0, 0], radius: 1}\n", "obstacles[0].center"},
      {"obstacles:\n  - {type: sphere, center: [0, 0, 0], radius: abc}\n", "expected a number"},
      {"obstacle: []\n", "obstacle"},
      {"obstacles: [\n", "malformed YAML"},
  };
  for (const Bad& b : cases) {
    try {
      tsim::loadSceneFromString(b.yaml, "bad.yaml");
      ADD_FAILURE() << "accepted: " << b.yaml;
    } catch (const teleomap::InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << msg;
      EXPECT_NE(msg.find(b.expected), std::string::npos) << msg;
    }
  }
  // The line is named: the bad radius is on line 3.
  try {
    tsim::loadSceneFromString("obstacles:\n  - {type: sphere, center: [0, 0, 0], radius: 1}\n  - {type: sphere, center: [0, 0, 0], radius: -1}\n", "f.yaml");
    ADD_FAILURE();
  } catch (const teleomap::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.yaml:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tsim::loadScene("no_such_scene"), teleomap::InputError);
}

TEST(Scene, ProgrammaticScenesAreValidatedToo) {
  tsim::Scene s;
  s.obstacles.push_back(tsim::Obstacle::sphere("s", Vector3d::Zero(), -1.0));
  EXPECT_THROW(tsim::validateScene(s, "code"), teleomap::InputError);
  s.obstacles[0] = tsim::Obstacle::box("b", Vector3d::Zero(), Vector3d::Ones(), 2.0 * Eigen::Matrix3d::Identity());
  EXPECT_THROW(tsim::validateScene(s, "code"), teleomap::InputError);
  s.obstacles[0] = tsim::Obstacle::box("b", Vector3d::Zero(), Vector3d::Ones());
  EXPECT_NO_THROW(tsim::validateScene(s, "code"));
}

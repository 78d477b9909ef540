// The safety layer's parts, each against an independent expectation: the rig layout (geometry of
// the model), Eq. 3 zones and factors, Eq. 2 terms against finite differences of the forward
// kinematics, joint selection, approach-speed filter, alarm hysteresis and JSON, and the filter's
// per-cycle contract (limits, convergence, faults, no allocation).
#include <gtest/gtest.h>

#include "support/models.hpp"

#include <nlohmann/json.hpp>
#include <random>

#include "support/alloc_counter.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/sim/geometric_guard.hpp"
#include "teleomap/sim/proximity.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
using Eigen::Vector3d;

namespace {
const tk::Model& lingxi() { return teleomap::test::builtinSlave(); }
std::vector<ts::Reading> nothing(const ts::SensorRig& rig) {
  return std::vector<ts::Reading>(static_cast<size_t>(rig.numSensors()));
}
}  // namespace

TEST(SensorRig, DefaultLayoutFollowsTheLinkGeometry) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  // 5 moving links with cylinders x 3 rings x 8 + 5 on the gripper's end face.
  EXPECT_EQ(rig.numSensors(), 5 * 3 * 8 + 5);
  EXPECT_EQ(rig.numRays(), rig.numSensors() * 5);
  for (const ts::Sensor& s : rig.sensors) {
    const auto& g = m.link(s.link).geometry;
    const Vector3d local = g.origin.inverse() * s.position;     // in the cylinder frame
    const Vector3d dir = g.origin.R.transpose() * s.direction;
    EXPECT_NEAR(s.direction.norm(), 1.0, 1e-12);
    EXPECT_NEAR(s.cone_u.dot(s.direction), 0.0, 1e-12);
    if (!s.axial) {
      EXPECT_NEAR(std::hypot(local.x(), local.y()), g.radius, 1e-12) << s.name;  // on the surface
      EXPECT_NEAR(dir.z(), 0.0, 1e-12) << s.name;  // perpendicular to the axis
      EXPECT_NEAR(Vector3d(local.x(), local.y(), 0).normalized().dot(dir), 1.0, 1e-12) << s.name;  // outward
      EXPECT_TRUE(std::abs(std::abs(local.z()) - 0.5 * g.length) < 1e-12 || std::abs(local.z()) < 1e-12) << s.name;
      // End rings stand for the capsule's rounded end beyond them, 45 degrees round it; the
      // middle ring for nothing more.
      EXPECT_EQ(s.covers_end, std::abs(local.z()) > 1e-12) << s.name;
    } else {
      EXPECT_EQ(s.covers_end, local.head<2>().norm() > 1e-12) << s.name;  // the off-axis end-face sensors
    }
    if (s.covers_end) {
      const Vector3d e = g.origin.inverse() * s.end_position, n = g.origin.R.transpose() * s.end_direction;
      const Vector3d cap(0, 0, std::copysign(0.5 * g.length, e.z()));  // centre of the rounded end
      EXPECT_NEAR((e - cap).norm(), g.radius, 1e-12) << s.name;          // on the capsule surface
      EXPECT_NEAR(n.dot((e - cap).normalized()), 1.0, 1e-12) << s.name;  // outward
      EXPECT_NEAR(std::abs(n.z()), std::sqrt(0.5), 1e-12) << s.name;     // 45 degrees round the end
      EXPECT_GT(n.dot(dir), 0.5) << s.name;                              // next to the sensor's view
    }
    if (s.axial) {
      EXPECT_EQ(m.link(s.link).name, "gripper_link");
      EXPECT_NEAR(std::abs(local.z()), 0.5 * g.length, 1e-12);
      EXPECT_NEAR(std::abs(dir.z()), 1.0, 1e-12);
      // Looking away from the wrist, along the link.
      EXPECT_GT(s.direction.dot(s.position), 0.0);
    }
  }
  // Human places by the joint-group analogy.
  auto segmentOf = [&](const std::string& link) {
    for (const auto& s : rig.sensors)
      if (m.link(s.link).name == link) return s.place.segment;
    return ts::HumanSegment::Hand;
  };
  EXPECT_EQ(segmentOf("turret_link"), ts::HumanSegment::Shoulder);
  EXPECT_EQ(segmentOf("upper_arm_link"), ts::HumanSegment::UpperArm);
  EXPECT_EQ(segmentOf("forearm_link"), ts::HumanSegment::Forearm);
  EXPECT_EQ(segmentOf("wrist_link"), ts::HumanSegment::Hand);
  EXPECT_EQ(segmentOf("gripper_link"), ts::HumanSegment::Hand);
  for (const auto& s : rig.sensors) {
    if (s.name == "upper_arm_link/proximal/0") {
      EXPECT_EQ(s.place.position, ts::SegmentPosition::Proximal);
    }
    if (s.name == "upper_arm_link/middle/0") {
      EXPECT_EQ(s.place.position, ts::SegmentPosition::Middle);
    }
    if (s.name == "upper_arm_link/distal/0") {
      EXPECT_EQ(s.place.position, ts::SegmentPosition::Distal);
    }
    if (s.axial) {
      EXPECT_EQ(s.place.side, ts::Side::Front);
    }
  }
  // Sides at the zero pose: the sensor pointing left (+y) says left.
  int left = 0, right = 0, top = 0, bottom = 0;
  for (const auto& s : rig.sensors) {
    if (s.axial || m.link(s.link).name != "forearm_link") continue;
    if (s.direction.y() > 0.99) { EXPECT_EQ(s.place.side, ts::Side::Left); ++left; }
    if (s.direction.y() < -0.99) { EXPECT_EQ(s.place.side, ts::Side::Right); ++right; }
    if (s.direction.z() > 0.99) { EXPECT_EQ(s.place.side, ts::Side::Top); ++top; }
    if (s.direction.z() < -0.99) { EXPECT_EQ(s.place.side, ts::Side::Bottom); ++bottom; }
  }
  EXPECT_EQ(left, 3);
  EXPECT_EQ(right, 3);
  EXPECT_EQ(top, 3);
  EXPECT_EQ(bottom, 3);
}

TEST(SensorRig, ATipRingReplacesTheStandInPointsOnTheLastLinksTip) {
  // With real sensors on the gripper's rounded tip, the distal ring and the end-face sensors of
  // the last link stand for nothing more; every other end ring still covers its rounded end.
  const tk::Model& m = lingxi();
  ts::RigConfig with_tip;
  with_tip.tip_ring_sensors = 8;
  const ts::SensorRig plain = ts::makeSensorRig(m), tipped = ts::makeSensorRig(m, with_tip);
  ASSERT_EQ(tipped.numSensors(), plain.numSensors() + 8);
  const int last = plain.sensors.back().link;
  int dropped = 0, kept = 0;
  for (size_t k = 0; k < plain.sensors.size(); ++k) {
    const ts::Sensor &a = plain.sensors[k], &b = tipped.sensors[k];
    ASSERT_EQ(a.name, b.name);
    const bool distal_tip = a.link == last && a.covers_end &&
                            (a.axial || (m.link(a.link).geometry.origin.inverse() * a.position).z() *
                                                (m.link(a.link).geometry.origin.inverse() * a.end_position).z() > 0.0);
    if (distal_tip && (a.axial || a.axial_fraction > 0.5)) {
      EXPECT_FALSE(b.covers_end) << b.name;
      ++dropped;
    } else {
      EXPECT_EQ(b.covers_end, a.covers_end) << b.name;
      if (b.covers_end) ++kept;
    }
  }
  EXPECT_EQ(dropped, 8 + 4);  // the gripper's distal ring and its four off-axis end-face sensors
  EXPECT_GT(kept, 0);
  for (size_t k = plain.sensors.size(); k < tipped.sensors.size(); ++k) EXPECT_FALSE(tipped.sensors[k].covers_end);
}

TEST(SensorRig, ConfigurableAndValidated) {
  const tk::Model& m = lingxi();
  ts::RigConfig c;
  c.sensors_per_ring = 6;
  c.rings_per_link = 5;
  c.axial_sensors = 0;
  c.include_fixed_links = true;  // the base too
  EXPECT_EQ(ts::makeSensorRig(m, c).numSensors(), 6 * 6 * 5);
  c = {};
  c.link_segments = {{"forearm_link", ts::HumanSegment::Hand}};
  for (const auto& s : ts::makeSensorRig(m, c).sensors)
    if (m.link(s.link).name == "forearm_link") {
      EXPECT_EQ(s.place.segment, ts::HumanSegment::Hand);
    }
  using RigEdit = void (*)(ts::RigConfig&);
  for (RigEdit bad : std::initializer_list<RigEdit>{[](ts::RigConfig& r) { r.sensors_per_ring = 0; }, [](ts::RigConfig& r) { r.range = 0; },
                   [](ts::RigConfig& r) { r.cone_half_angle = 2.0; }, [](ts::RigConfig& r) { r.rays_per_sensor = 0; },
                   [](ts::RigConfig& r) { r.rings_per_link = 0; },
                   [](ts::RigConfig& r) { r.link_segments = {{"nope", ts::HumanSegment::Hand}}; }}) {
    ts::RigConfig r;
    bad(r);
    EXPECT_THROW(ts::makeSensorRig(m, r), teleomap::InputError);
  }
}

TEST(Avoidance, Eq3ZonesAndFactors) {
  ts::ZoneConfig z;  // C = 0.20, stop = 0.06, kappa = 4, step
  EXPECT_EQ(ts::classifyZone(ts::Reading::kNothing, z), ts::Zone::Free);
  EXPECT_EQ(ts::classifyZone(0.25, z), ts::Zone::Free);
  EXPECT_EQ(ts::classifyZone(0.20, z), ts::Zone::Free);
  EXPECT_EQ(ts::classifyZone(0.1999, z), ts::Zone::Caution);
  EXPECT_EQ(ts::classifyZone(0.06, z), ts::Zone::Caution);
  EXPECT_EQ(ts::classifyZone(0.0599, z), ts::Zone::Stop);
  EXPECT_DOUBLE_EQ(ts::zoneScale(0.5, z), 1.0);
  EXPECT_DOUBLE_EQ(ts::zoneScale(0.1, z), 0.25);
  EXPECT_DOUBLE_EQ(ts::zoneScale(0.01, z), 0.0);
  z.law = ts::ScalingLaw::Ramp;
  EXPECT_DOUBLE_EQ(ts::zoneScale(0.20, z), 1.0);
  EXPECT_NEAR(ts::zoneScale(0.13, z), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(ts::zoneScale(0.06, z), 0.0);
  using ZoneEdit = void (*)(ts::ZoneConfig&);
  for (ZoneEdit bad : std::initializer_list<ZoneEdit>{[](ts::ZoneConfig& c) { c.kappa = 1.0; }, [](ts::ZoneConfig& c) { c.stop_distance = 0.3; },
                   [](ts::ZoneConfig& c) { c.stop_distance = -0.1; }, [](ts::ZoneConfig& c) { c.caution_distance = NAN; }}) {
    ts::ZoneConfig c;
    bad(c);
    EXPECT_THROW(ts::validate(c), teleomap::InputError);
  }
}

TEST(Avoidance, Eq2TermsEqualFiniteDifferencesOfTheSensorPoint) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  tk::Data d(m), d2(m);
  std::mt19937_64 rng(teleomap::test::testSeed(11));
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, m.nq());
  Eigen::VectorXd c(m.nq());
  const int n = teleomap::test::testCount(2000);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd q = teleomap::test::randomConfiguration(m, rng);
    const Eigen::VectorXd dq = 1e-6 * Eigen::VectorXd::Random(m.nq());
    const ts::Sensor& s = rig.sensors[static_cast<size_t>(i) % rig.sensors.size()];
    tk::forwardKinematics(m, d, q);
    const Vector3d p = d.link_pose[static_cast<size_t>(s.link)] * s.position;
    const Vector3d nrm = d.link_pose[static_cast<size_t>(s.link)].R * s.direction;
    tk::pointLinearJacobian(m, d, s.link, p, J);
    ts::approachContributions(J, nrm, dq, c);
    for (int j = 0; j < m.nq(); ++j) {
      Eigen::VectorXd qj = q;
      qj[j] += dq[j];
      tk::forwardKinematics(m, d2, qj);
      const Vector3d pj = d2.link_pose[static_cast<size_t>(s.link)] * s.position;
      EXPECT_NEAR(c[j], nrm.dot(pj - p), 1e-11) << s.name << " joint " << j;
      // Joints past the sensor's link never move it.
      if (j >= m.coordinatesMovingLink(s.link)) {
        EXPECT_EQ(c[j], 0.0);
      }
    }
  }
}

TEST(Avoidance, OnlyApproachingJointsAreSlowedAndNeverBelowTheirFactor) {
  Eigen::VectorXd c(4), scale = Eigen::VectorXd::Ones(4);
  c << 0.3, -0.1, 0.0, 0.2;  // joints 0 and 3 move the point towards the obstacle
  EXPECT_TRUE(ts::limitApproachingJoints(c, 0.25, scale));
  EXPECT_EQ(scale, (Eigen::VectorXd(4) << 0.25, 1.0, 1.0, 0.25).finished());
  EXPECT_FALSE(ts::limitApproachingJoints(c, 0.25, scale));  // idempotent
  // The point moves away in total: nothing is slowed.
  c << 0.1, -0.3, 0.0, 0.0;
  scale.setOnes();
  EXPECT_FALSE(ts::limitApproachingJoints(c, 0.0, scale));
  EXPECT_EQ(scale, Eigen::VectorXd::Ones(4));
  // Stop: the scaled approach is no longer positive.
  c << 0.3, -0.1, 0.05, 0.2;
  scale.setOnes();
  ts::limitApproachingJoints(c, 0.0, scale);
  EXPECT_LE(scale.dot(c), 0.0);
  // The uniform baseline slows every joint.
  scale.setOnes();
  ts::limitAllJoints(c, 0.25, scale);
  EXPECT_EQ(scale, Eigen::VectorXd::Constant(4, 0.25));
}

TEST(Avoidance, ApproachSpeedIsFilteredAndResetByNothing) {
  ts::ApproachState st;
  const double dt = 0.01, v = 0.3;
  for (int k = 0; k < 200; ++k) ts::updateApproachSpeed(st, 0.5 - v * k * dt, dt, 0.05);
  EXPECT_NEAR(st.speed, v, 1e-9);
  // Noise is attenuated: alternating +-1 mm readings at standstill.
  ts::ApproachState noisy;
  double peak = 0.0;
  for (int k = 0; k < 200; ++k) peak = std::max(peak, std::abs(ts::updateApproachSpeed(noisy, 0.3 + (k % 2 ? 1e-3 : -1e-3), dt, 0.05)));
  EXPECT_LT(peak, 0.2 * 0.2 / dt);  // raw differences would be 0.2 m/s; filtered well below
  ts::updateApproachSpeed(st, ts::Reading::kNothing, dt, 0.05);
  EXPECT_FALSE(st.has_last);
  EXPECT_EQ(st.speed, 0.0);
}

TEST(Alarms, HysteresisRaisesAtOnceAndLowersOnlyBeyondTheMargin) {
  const ts::ZoneConfig z;
  const ts::AlarmConfig a;  // 0.02 m
  ts::Zone l = ts::Zone::Free;
  l = ts::nextAlarmLevel(l, 0.19, z, a);
  EXPECT_EQ(l, ts::Zone::Caution);
  l = ts::nextAlarmLevel(l, 0.21, z, a);
  EXPECT_EQ(l, ts::Zone::Caution);  // within the hysteresis
  l = ts::nextAlarmLevel(l, 0.05, z, a);
  EXPECT_EQ(l, ts::Zone::Stop);
  l = ts::nextAlarmLevel(l, 0.07, z, a);
  EXPECT_EQ(l, ts::Zone::Stop);
  l = ts::nextAlarmLevel(l, 0.09, z, a);
  EXPECT_EQ(l, ts::Zone::Caution);
  l = ts::nextAlarmLevel(l, 0.5, z, a);
  EXPECT_EQ(l, ts::Zone::Free);
  EXPECT_EQ(ts::nextAlarmLevel(ts::Zone::Stop, ts::Reading::kNothing, z, a), ts::Zone::Free);
}

TEST(Alarms, EventsNameSensorLinkDistanceAndTheOperatorsArm) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyFilter f(m, rig);
  auto readings = nothing(rig);
  int sensor = -1;
  for (int s = 0; s < rig.numSensors(); ++s)
    if (rig.sensors[static_cast<size_t>(s)].name == "forearm_link/distal/2") sensor = s;
  ASSERT_GE(sensor, 0);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  f.reset(q);
  readings[static_cast<size_t>(sensor)].distance = 0.15;
  const ts::SafetyResult& r = f.update(q, q, readings, 0.01);
  ASSERT_EQ(r.events.size(), 1u);
  const auto j = nlohmann::json::parse(ts::alarmEventJson(r.events[0], rig, m));
  EXPECT_EQ(j["level"], "caution");
  EXPECT_EQ(j["previous"], "free");
  EXPECT_EQ(j["sensor"], "forearm_link/distal/2");
  EXPECT_EQ(j["link"], "forearm_link");
  EXPECT_DOUBLE_EQ(j["distance"].get<double>(), 0.15);
  EXPECT_EQ(j["human"]["segment"], "forearm");
  EXPECT_EQ(j["human"]["position"], "distal");
  EXPECT_EQ(j["human"]["side"], "top");  // ring sensor 2 of 8 points up at the zero pose
  // Same level next cycle: no event; cleared when nothing is seen.
  EXPECT_TRUE(f.update(q, q, readings, 0.01).events.empty());
  readings[static_cast<size_t>(sensor)] = ts::Reading{};
  const ts::SafetyResult& r2 = f.update(q, q, readings, 0.01);
  ASSERT_EQ(r2.events.size(), 1u);
  const auto j2 = nlohmann::json::parse(ts::alarmEventJson(r2.events[0], rig, m));
  EXPECT_EQ(j2["level"], "free");
  EXPECT_TRUE(j2["distance"].is_null());
}

TEST(SafetyFilter, FreeFollowsTheTargetWithinVelocityAndPositionLimits) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyFilter f(m, rig);
  const auto readings = nothing(rig);
  const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits(), vmax = m.velocityLimits();
  std::mt19937_64 rng(teleomap::test::testSeed(12));
  const double dt = 0.01;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  f.reset(q);
  // Slow targets are followed exactly.
  for (int k = 1; k <= 100; ++k) {
    const Eigen::VectorXd t = Eigen::VectorXd::Constant(m.nq(), 0.3 * std::sin(0.02 * k));
    const ts::SafetyResult& r = f.update(q, t, readings, dt);
    EXPECT_EQ(r.status, ts::SafetyStatus::Free);
    EXPECT_LT((r.command - t).cwiseAbs().maxCoeff(), 1e-12);
    q = r.command;
  }
  // Random jumping targets, also outside the limits: every command inside the limits, every step
  // within the velocity limits, and a held target is reached.
  for (int k = 0; k < 2000; ++k) {
    Eigen::VectorXd t = teleomap::test::randomConfiguration(m, rng) * 1.3;
    for (int rep = 0; rep < (k % 50 == 0 ? 3000 : 1); ++rep) {
      const ts::SafetyResult& r = f.update(q, t, readings, dt);
      for (int j = 0; j < m.nq(); ++j) {
        ASSERT_LE(std::abs(r.command[j] - q[j]), vmax[j] * dt * (1 + 1e-12));
        ASSERT_GE(r.command[j], lo[j] - 1e-12);
        ASSERT_LE(r.command[j], hi[j] + 1e-12);
      }
      q = r.command;
    }
    if (k % 50 == 0) {
      const Eigen::VectorXd reachable = t.cwiseMax(lo).cwiseMin(hi);
      EXPECT_LT((q - reachable).cwiseAbs().maxCoeff(), 1e-6) << "held target not reached";
    }
  }
}

TEST(SafetyFilter, CautionSlowsOnlyTheApproachingJointsAndStopHoldsThem) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyFilter f(m, rig);
  auto readings = nothing(rig);
  // Zero pose: arm straight ahead. The upper arm's middle sensor pointing down (-z) sees a table.
  int sensor = -1;
  for (int s = 0; s < rig.numSensors(); ++s) {
    const auto& se = rig.sensors[static_cast<size_t>(s)];
    if (m.link(se.link).name == "upper_arm_link" && se.direction.z() < -0.99 && se.place.position == ts::SegmentPosition::Middle) sensor = s;
  }
  ASSERT_GE(sensor, 0);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  // Increment: shoulder down (towards the table), base yaw (sideways), elbow and wrist moves.
  Eigen::VectorXd dq(m.nq());
  dq << 0.004, -0.004, 0.004, 0.004, 0.004;
  for (double d : {0.30, 0.10, 0.03}) {
    readings[static_cast<size_t>(sensor)].distance = d;
    f.reset(q);
    const ts::SafetyResult& r = f.update(q, q + dq, readings, 0.01);
    const double expected = d > 0.2 ? 1.0 : (d > 0.06 ? 0.25 : 0.0);
    EXPECT_DOUBLE_EQ(r.scale[1], expected) << "shoulder pitch down, d = " << d;
    // Base yaw moves the point sideways, the elbow and wrist are past the link: untouched.
    EXPECT_DOUBLE_EQ(r.scale[0], 1.0);
    EXPECT_DOUBLE_EQ(r.scale[2], 1.0);
    EXPECT_DOUBLE_EQ(r.scale[3], 1.0);
    EXPECT_DOUBLE_EQ(r.scale[4], 1.0);
    EXPECT_NEAR(r.command[1], q[1] + expected * dq[1], 1e-15);
    EXPECT_EQ(r.joint_status[1], d > 0.2 ? ts::Zone::Free : (d > 0.06 ? ts::Zone::Caution : ts::Zone::Stop));
    EXPECT_EQ(r.status, d > 0.2 ? ts::SafetyStatus::Free : (d > 0.06 ? ts::SafetyStatus::Caution : ts::SafetyStatus::Stop));
    // Lifting the shoulder (away from the table) is never slowed, even at the stop margin.
    Eigen::VectorXd up = dq;
    up[1] = 0.004;
    f.reset(q);
    EXPECT_DOUBLE_EQ(f.update(q, q + up, readings, 0.01).scale[1], 1.0);
  }
  // The uniform baseline slows everything, lifting included.
  ts::SafetyConfig uc;
  uc.selection = ts::JointSelection::Uniform;
  ts::SafetyFilter u(m, rig, uc);
  readings[static_cast<size_t>(sensor)].distance = 0.10;
  u.reset(q);
  EXPECT_EQ(u.update(q, q - dq, readings, 0.01).scale, Eigen::VectorXd::Constant(m.nq(), 0.25));
}

TEST(SafetyFilter, AReadingAlsoHoldsBackTheRoundedEndItStandsFor) {
  // A gripper end-ring sensor sees something at 3 cm (stop zone). Increments that keep its own
  // point from approaching along its axis but drive the rounded end next to it (Sensor::
  // end_position) towards the obstacle: with cover_end that end does not approach; without (the
  // paper's sensor points only) they pass unscaled. An end inside the neighbouring link's capsule
  // (where links meet) cannot be touched and holds nothing back: those pass unscaled too.
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  std::mt19937_64 rng(teleomap::test::testSeed(5));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  tk::Data d(m);
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, m.nq()), Je(3, m.nq());
  int tested = 0, tested_hidden = 0;
  for (int trial = 0; trial < teleomap::test::testCount(2000); ++trial) {
    const int sensor = static_cast<int>(rng() % static_cast<std::uint64_t>(rig.numSensors()));
    const auto& se = rig.sensors[static_cast<size_t>(sensor)];
    if (!se.covers_end) continue;
    const Eigen::VectorXd q = 0.8 * teleomap::test::randomConfiguration(m, rng);
    Eigen::VectorXd dq(m.nq());
    for (int j = 0; j < m.nq(); ++j) dq[j] = 0.004 * u(rng);
    tk::forwardKinematics(m, d, q);
    const auto& T = d.link_pose[static_cast<size_t>(se.link)];
    tk::pointLinearJacobian(m, d, se.link, T * se.position, Jp);
    tk::pointLinearJacobian(m, d, se.link, T * se.end_position, Je);
    const Vector3d np = T.R * se.direction, ne = T.R * se.end_direction;
    if (!(np.dot(Jp * dq) < 0.0) || !(ne.dot(Je * dq) > 1e-5)) continue;
    if (((q + dq).array() < m.lowerLimits().array()).any() || ((q + dq).array() > m.upperLimits().array()).any()) continue;
    bool hidden = false;
    for (int l = 0; l < m.numLinks() && !hidden; ++l) {
      Vector3d a, b;
      double r = 0.0;
      if (l == se.link || !tsim::linkCapsule(m, d, l, a, b, r)) continue;
      const Vector3d p = T * se.end_position, ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      hidden = (p - (a + t * ab)).norm() < r - 1e-9;
    }
    ++(hidden ? tested_hidden : tested);
    auto readings = nothing(rig);
    readings[static_cast<size_t>(sensor)].distance = 0.03;
    for (bool cover : {true, false}) {
      ts::SafetyConfig cfg;
      cfg.cover_end = cover;
      ts::SafetyFilter f(m, rig, cfg);
      f.reset(q);
      const ts::SafetyResult& r = f.update(q, q + dq, readings, 0.01);
      ASSERT_EQ(r.status, ts::SafetyStatus::Stop);
      if (cover && !hidden) {
        ASSERT_LE(ne.dot(Je * (r.command - q)), 1e-12) << "trial " << trial << ": the end still approaches";
        ASSERT_LE(np.dot(Jp * (r.command - q)), 1e-12) << "trial " << trial;
      } else {
        ASSERT_LT((r.command - (q + dq)).cwiseAbs().maxCoeff(), 1e-15) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(tested, 20);
  EXPECT_GT(tested_hidden, 0);
}

TEST(SafetyFilter, LagsNearAnObstacleThenConvergesBackAtBoundedSpeed) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyFilter f(m, rig);
  tsim::ProximitySimulator prox(m, rig);
  // A table under the upper arm; the target pushes the shoulder down into it, then lifts it away.
  tsim::Scene scene;
  scene.obstacles.push_back(tsim::Obstacle::box("table", Vector3d(0.5, 0, -0.05), Vector3d(0.6, 0.6, 0.1)));
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  tk::Data d(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  q[1] = 0.5;
  f.reset(q);
  const double dt = 0.01;
  double max_lag = 0.0;
  for (int k = 1; k <= 800; ++k) {
    Eigen::VectorXd t = Eigen::VectorXd::Zero(m.nq());
    t[1] = k < 200 ? 0.5 - 0.8 * k / 200.0 : (k < 300 ? -0.3 : 0.4);
    t[0] = 0.3 * std::sin(0.01 * k);  // sideways motion all along
    prox.read(q, scene, 0.0, readings);
    const ts::SafetyResult& r = f.update(q, t, readings, dt);
    q = r.command;
    tk::forwardKinematics(m, d, q);
    ASSERT_GE(tsim::minimumClearance(m, d, scene, 0.0), 0.0) << "cycle " << k;
    max_lag = std::max(max_lag, std::abs(q[1] - t[1]));
    if (k > 700) {
      EXPECT_NE(r.status, ts::SafetyStatus::Stop);
      EXPECT_LT((q - t).cwiseAbs().maxCoeff(), 1e-3) << "cycle " << k;
    }
  }
  EXPECT_GT(max_lag, 0.2);  // the table held the shoulder back
}

TEST(SafetyFilter, DropoutsHoldTheLastReadingAndBadInputIsAFault) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyFilter f(m, rig);
  auto readings = nothing(rig);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  f.reset(q);
  readings[0].distance = 0.03;
  f.update(q, q, readings, 0.01);
  readings[0].valid = false;
  for (int k = 0; k < 5; ++k) {
    const ts::SafetyResult& r = f.update(q, q, readings, 0.01);
    EXPECT_EQ(r.status, ts::SafetyStatus::Stop) << "held reading, cycle " << k;
    EXPECT_EQ(r.invalid_readings, 1);
  }
  // Hold expired: the sensor is blind, never free space (issue 22, item 8).
  {
    const ts::SafetyResult& r = f.update(q, q, readings, 0.01);
    EXPECT_EQ(r.status, ts::SafetyStatus::PartlyBlind);
    EXPECT_EQ(r.invalid_readings, 1);
    EXPECT_EQ(r.blind_sensors, 1);
    EXPECT_EQ(r.zone, ts::Zone::Free);  // the others see nothing
    ASSERT_EQ(r.events.size(), 1u);     // the blind alarm of sensor 0
    EXPECT_TRUE(r.events[0].blind);
    EXPECT_EQ(r.events[0].sensor, 0);
    EXPECT_EQ(r.events[0].level, ts::Zone::Stop);
    EXPECT_TRUE(std::isnan(r.events[0].distance));
  }
  // Seeing again: the blind alarm is replaced by what the reading says (nothing: cleared).
  readings[0] = ts::Reading{};
  {
    const ts::SafetyResult& r = f.update(q, q, readings, 0.01);
    EXPECT_EQ(r.status, ts::SafetyStatus::Free);
    EXPECT_EQ(r.blind_sensors, 0);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events[0].level, ts::Zone::Free);
    EXPECT_FALSE(r.events[0].blind);
  }
  readings[0].valid = false;
  // Faults: wrong sizes, NaN, bad dt: hold still, no throw.
  EXPECT_EQ(f.update(q, Eigen::VectorXd::Zero(3), readings, 0.01).status, ts::SafetyStatus::Fault);
  Eigen::VectorXd bad = q;
  bad[2] = NAN;
  const ts::SafetyResult& r = f.update(q, bad, readings, 0.01);
  EXPECT_EQ(r.status, ts::SafetyStatus::Fault);
  EXPECT_EQ(r.command, q);
  EXPECT_EQ(f.update(q, q, readings, 0.0).status, ts::SafetyStatus::Fault);
  EXPECT_EQ(f.update(q, q, std::span<const ts::Reading>(readings.data(), 3), 0.01).status, ts::SafetyStatus::Fault);
  // Bad configs throw up front.
  ts::SafetyConfig c;
  c.catchup_speed = 0.0;
  EXPECT_THROW(ts::SafetyFilter(m, rig, c), teleomap::InputError);
  c = {};
  c.zones.kappa = 0.5;
  EXPECT_THROW(ts::SafetyFilter(m, rig, c), teleomap::InputError);
}

// Issue 22, item 8: a rig whose every reading is invalid. The filter counts them, says Blind, and
// slows a moving arm to a stop over blind_stop_time (after the drop-out hold); motion that moves
// no sensing point along its axis (here: none of the tested ones) is not free of it.
TEST(SafetyFilter, ABlindRigSlowsAndStopsAMovingArm) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyConfig config;
  ts::SafetyFilter f(m, rig, config);
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()), ts::Reading{ts::Reading::kNothing, false});
  const double dt = 0.01;
  const Eigen::VectorXd vmax = m.velocityLimits();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  q[1] = 0.4;
  q[2] = 0.6;
  f.reset(q);
  // The operator moves the shoulder and elbow at 0.3 rad/s (Table 1 speeds), all the while.
  Eigen::VectorXd target = q, step(m.nq());
  std::vector<double> speed;
  for (int k = 1; k <= 80; ++k) {
    target[1] += 0.3 * dt;
    target[2] -= 0.3 * dt;
    const ts::SafetyResult& r = f.update(q, target, readings, dt);
    EXPECT_EQ(r.invalid_readings, rig.numSensors());
    if (k <= config.dropout_hold_cycles) {
      EXPECT_EQ(r.status, ts::SafetyStatus::Free) << k;  // the last valid reading (nothing) holds
      EXPECT_EQ(r.blind_sensors, 0);
    } else {
      EXPECT_EQ(r.status, ts::SafetyStatus::Blind) << k;
      EXPECT_EQ(r.blind_sensors, rig.numSensors());
    }
    if (k == config.dropout_hold_cycles + 1) {
      EXPECT_EQ(static_cast<int>(r.events.size()), rig.numSensors());
    }
    step = r.command - q;
    speed.push_back(step.norm() / dt);
    // Blind for tau: every joint within (1 - tau / blind_stop_time) of its velocity limit (the
    // increment and the catch-up together are within the limit, and both are scaled).
    if (k > config.dropout_hold_cycles) {
      const double tau = (k - config.dropout_hold_cycles) * dt;
      const double factor = std::max(0.0, 1.0 - tau / config.blind_stop_time);
      for (int j = 0; j < m.nq(); ++j) EXPECT_LE(std::abs(step[j]), factor * vmax[j] * dt + 1e-12) << k << " " << j;
    }
    q = r.command;
  }
  const int hold = config.dropout_hold_cycles;
  const int stop = hold + static_cast<int>(std::ceil(config.blind_stop_time / dt));
  EXPECT_NEAR(speed[static_cast<size_t>(hold - 1)], 0.3 * std::sqrt(2.0), 1e-9);  // followed while held
  EXPECT_LT(speed[static_cast<size_t>(hold + 30)], 0.5 * speed[static_cast<size_t>(hold - 1)]);
  for (int k = stop - 1; k < 80; ++k) EXPECT_LT(speed[static_cast<size_t>(k)], 1e-9) << k;  // at rest
  // The readings come back: the arm catches up with the operator again.
  std::fill(readings.begin(), readings.end(), ts::Reading{});
  const ts::SafetyResult& r = f.update(q, target, readings, dt);
  EXPECT_EQ(r.status, ts::SafetyStatus::Free);
  EXPECT_GT((r.command - q).norm(), 1e-3);
}

namespace {
// The paper's rig and the designed one (the default of sim and serve), with the geometric guard.
void expectCycleAllocatesNothing(const ts::RigConfig& rig_config) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m, rig_config);
  tsim::GeometricGuard guard(m, 0.01);
  Eigen::VectorXd guarded(m.nq());
  ts::SafetyFilter f(m, rig);
  teleomap::safety::ProximityConfig pc;
  pc.noise_stddev = 0.002;
  pc.dropout_probability = 0.05;
  tsim::ProximitySimulator prox(m, rig, pc);
  const tsim::Scene scene = tsim::loadScene("kitchen");
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  std::vector<int> hits(readings.size());
  Eigen::VectorXd q = m.neutralConfiguration(), t = q;
  f.reset(q);
  prox.read(q, scene, 0.0, readings, hits);  // sizes the per-scene scratch once
  std::size_t allocations = 0;
  int events = 0;
  {
    teleomap::test::AllocationCounter counter;
    for (int k = 0; k < 500; ++k) {
      t[1] = 0.5 * std::sin(0.02 * k);
      t[2] = 0.8 * std::sin(0.013 * k);
      prox.read(q, scene, 0.01 * k, readings, hits);
      const ts::SafetyResult& r = f.update(q, t, readings, 0.01);
      events += static_cast<int>(r.events.size());
      guarded = r.command;
      guard.limit(q, guarded, scene, 0.01 * k);
      q = guarded;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(events, 0);
}
}  // namespace

TEST(SafetyFilter, ACycleWithRayCastingAllocatesNothing) {
  expectCycleAllocatesNothing(ts::paperRigConfig());
  expectCycleAllocatesNothing(ts::designedRigConfig());
}

// Blind sensors (every one, then some) and the stop ramp's cycles: no allocation either.
TEST(SafetyFilter, BlindCyclesAndStopStepsAllocateNothing) {
  const tk::Model& m = lingxi();
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyFilter f(m, rig);
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  Eigen::VectorXd q = m.neutralConfiguration(), t = q, step = Eigen::VectorXd::Zero(m.nq());
  const Eigen::VectorXd cap = Eigen::VectorXd::Constant(m.nq(), 0.7);
  f.reset(q);
  std::size_t allocations = 0;
  int blind = 0, events = 0;
  {
    teleomap::test::AllocationCounter counter;
    for (int k = 0; k < 300; ++k) {
      for (std::size_t s = 0; s < readings.size(); ++s) {
        readings[s] = k < 100 ? ts::Reading{ts::Reading::kNothing, false}  // all blind
                              : ts::Reading{s % 3 == 0 ? 0.1 : ts::Reading::kNothing, s % 2 == 0};  // half
      }
      t[1] = 0.5 * std::sin(0.02 * k);
      t[2] = 0.8 * std::sin(0.013 * k);
      const ts::SafetyResult& r = k % 2 == 0 ? f.update(q, t, readings, 0.01) : f.stopStep(q, step, cap, readings, 0.01);
      blind += r.blind_sensors;
      events += static_cast<int>(r.events.size());
      step = 0.5 * (t - q);
      q = r.command;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(blind, 0);
  EXPECT_GT(events, 0);
}

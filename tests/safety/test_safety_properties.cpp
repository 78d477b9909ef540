// Property tests of the safety layer over random scenes of walls and boxes with random master
// motions (fixed seed; `--count N` scales them):
//  1. the slave's link capsules never enter an obstacle the rig sees from the link that would hit
//     it; contacts with obstacles the rig does not see are counted and explained (10,000 cases);
//  2. motion directly away from every obstacle the rig sees is never scaled;
//  3. against one factor for all joints (the MoveIt Servo way) on the same cases: equally safe,
//     and more of the operator's motion kept.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <map>

#include "random_cases.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

namespace tk = teleomap::kinematics;
namespace ts = teleomap::safety;
namespace tsim = teleomap::sim;
using teleomap::test::dataPath;

namespace {

tk::Model lingxi() { return tk::loadUrdfModel(dataPath("robots/lingxi5.urdf")); }

// Where on the link a contact happened, as a reason why the rig did not see it.
std::string explainUnseen(const tk::Model& m, tk::Data& d, const ts::SensorRig& rig,
                          const tsim::Obstacle& ob, int link, double t) {
  Eigen::Vector3d a, b;
  double r = 0.0;
  tsim::linkCapsule(m, d, link, a, b, r);
  // Closest point of the axis to the obstacle (sampled).
  double best = 1e9, f = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double u = i / 200.0;
    const double sd = tsim::signedDistance(ob, a + u * (b - a), t);
    if (sd < best) {
      best = sd;
      f = u;
    }
  }
  const double L = (b - a).norm();
  double ring_gap = 1e9;
  for (const auto& s : rig.sensors)
    if (s.link == link && !s.axial) ring_gap = std::min(ring_gap, std::abs(s.axial_fraction - f) * L);
  std::string kind = std::string(tsim::toString(ob.type));
  if (f <= 0.0 || f >= 1.0) return kind + ": contact at the capsule's rounded end, beyond the end ring";
  if (ring_gap > 0.03) return kind + ": contact between rings (>3 cm from the nearest ring)";
  return kind + ": contact at a ring, between its sensors' cones";
}

struct Totals {
  int cases = 0, entered = 0, entered_seen = 0, scaled_cases = 0;
  double tracking = 0.0, target_path = 0.0, kept_path = 0.0, min_clearance = 1e9;
  double kept_beside = 0.0, target_beside = 0.0;  // the cases whose unconstrained path is free
  double tracking_beside = 0.0, joint = 0.0, joint_beside = 0.0;
  int cycles = 0, cycles_beside = 0;
  std::map<std::string, int> unseen;
};

}  // namespace

TEST(SafetyProperties, RandomScenesNoEntryIntoSeenObstaclesAndEq2KeepsMoreThanUniform) {
  const tk::Model m = lingxi();
  tk::Data d(m);
  teleomap::test::FclOracle oracle(dataPath("robots/lingxi5.urdf"), m);
  int urdf_contacts = 0, capsule_contacts = 0;
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyConfig eq2_cfg;
  ts::SafetyConfig uni_cfg, una_cfg;
  uni_cfg.selection = ts::JointSelection::Uniform;
  una_cfg.selection = ts::JointSelection::UniformApproaching;
  ts::SafetyFilter eq2(m, rig, eq2_cfg), uni(m, rig, uni_cfg), una(m, rig, una_cfg);
  teleomap::safety::ProximityConfig pc;
  pc.noise_stddev = 0.002;
  pc.dropout_probability = 0.02;
  tsim::ProximitySimulator prox(m, rig, pc);
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  std::vector<int> hits(readings.size());
  std::mt19937_64 rng(teleomap::test::testSeed(20261214));
  const int n = teleomap::test::testCount(10000);
  Totals te, tu, ta;
  int worse_cases = 0, compared = 0;
  for (int i = 0; i < n; ++i) {
    const teleomap::test::RandomCase c = teleomap::test::makeRandomCase(m, d, rng);
    // The same sensor noise and drop-outs for the three methods.
    const std::uint64_t noise_seed = rng();
    prox.reseed(noise_seed);
    const auto se = teleomap::test::runCase(c, m, eq2, prox, d, readings, hits, 2, 0.015, nullptr, &oracle);
    urdf_contacts += se.urdf_entered;
    capsule_contacts += se.entered;
    prox.reseed(noise_seed);
    const auto su = teleomap::test::runCase(c, m, uni, prox, d, readings, hits);
    prox.reseed(noise_seed);
    const auto sa = teleomap::test::runCase(c, m, una, prox, d, readings, hits);
    for (auto [st, tot] : {std::pair{&se, &te}, std::pair{&su, &tu}, std::pair{&sa, &ta}}) {
      ++tot->cases;
      tot->cycles += st->cycles;
      tot->tracking += st->tracking_error_sum;
      tot->joint += st->joint_error_sum;
      tot->target_path += st->target_path;
      tot->kept_path += st->kept_path;
      if (!c.crossing) {
        tot->kept_beside += st->kept_path;
        tot->target_beside += st->target_path;
        tot->tracking_beside += st->tracking_error_sum;
        tot->joint_beside += st->joint_error_sum;
        tot->cycles_beside += st->cycles;
      }
      tot->min_clearance = std::min(tot->min_clearance, st->min_clearance);
      if (st->scaled_cycles > 0) ++tot->scaled_cases;
      EXPECT_TRUE(st->position_ok) << "case " << i;
      EXPECT_LE(st->max_joint_speed_ratio, 1.0 + 1e-9) << "case " << i;
      if (st->entered) {
        ++tot->entered;
        if (st->entered_seen) {
          ++tot->entered_seen;
          std::cout << "case " << i << ": link " << m.link(st->entered_link).name << " entered "
                        << c.scene.obstacles[static_cast<size_t>(st->entered_obstacle)].name
                        << " (seen) at cycle " << st->entered_cycle
                        << (tot == &te ? " [Eq. 2]" : (tot == &tu ? " [uniform]" : " [uniform approaching]")) << "\n";
        } else {
          tk::forwardKinematics(m, d, st->entered_q);
          const std::string seen = st->entered_glimpsed
                                       ? "seen only farther than it was (its nearest part outside every cone); "
                                       : "not seen from that link; ";
          ++tot->unseen[seen + explainUnseen(m, d, rig, c.scene.obstacles[static_cast<size_t>(st->entered_obstacle)],
                                             st->entered_link, st->entered_cycle * c.dt)];
        }
      }
    }
    if (se.scaled_cycles > 0 || sa.scaled_cycles > 0) {
      ++compared;
      if (se.tracking_error_sum > 1.01 * sa.tracking_error_sum + 0.001 * se.cycles) ++worse_cases;
    }
  }
  auto report = [&](const char* name, const Totals& t) {
    std::printf("[%s] cases %d, slowed in %d; entered %d (seen %d); min clearance %.4f m\n"
                "    mean joint tracking error %.4f rad (%.4f where the unconstrained path is free); "
                "mean tool tracking error %.4f m (%.4f); tool path kept %.1f %% (%.1f %%)\n",
                name, t.cases, t.scaled_cases, t.entered, t.entered_seen, t.min_clearance,
                t.joint / std::max(1, t.cycles), t.joint_beside / std::max(1, t.cycles_beside),
                t.tracking / std::max(1, t.cycles), t.tracking_beside / std::max(1, t.cycles_beside),
                100.0 * t.kept_path / std::max(1e-12, t.target_path),
                100.0 * t.kept_beside / std::max(1e-12, t.target_beside));
    for (const auto& [why, count] : t.unseen) std::printf("    unseen contact: %s: %d\n", why.c_str(), count);
  };
  report("Eq. 2 ", te);
  report("uniform (MoveIt Servo)", tu);
  report("uniform when approaching", ta);
  std::printf("Eq. 2 has a larger tool tracking error than uniform-when-approaching in %d of %d cases where either slowed (partial joint motion bends the tool path)\n",
              worse_cases, compared);
  std::printf("Eq. 2: %d contacts with the capsules, %d with the URDF's cylinders (FCL, also between cycles)\n",
              capsule_contacts, urdf_contacts);
  // The oracle (FCL on the URDF's shapes) never sees more contacts than the capsules, which hold
  // them (between-cycle poses may add a few).
  EXPECT_LE(urdf_contacts, capsule_contacts + n / 100);
  // No method lets a link enter an obstacle that its sensors saw accurately.
  EXPECT_EQ(te.entered_seen, 0);
  EXPECT_EQ(tu.entered_seen, 0);
  EXPECT_EQ(ta.entered_seen, 0);
  // Equally safe: blind-spot contacts (box edges and corners no cone covers) are a property of
  // the rig; Eq. 2 must not have more of them than one factor for all joints. With the default
  // seed it has fewer (docs/safety.md); the margin of 5 % + 2 absorbs other seeds and counts.
  EXPECT_LE(te.entered, (105 * std::min(tu.entered, ta.entered)) / 100 + 2);
  // More of the operator's motion kept. The measure: the mean joint-space distance between the
  // command and the mapped target (the mapping is in joint space), over all cases and over the
  // cases whose unconstrained path is free; and the mean tool-position tracking error.
  for (const Totals* base : {&tu, &ta}) {
    EXPECT_LT(te.joint, 0.9 * base->joint);
    EXPECT_LT(te.joint_beside, 0.9 * base->joint_beside);
    EXPECT_LT(te.tracking, base->tracking);
    EXPECT_GT(te.kept_path, base->kept_path);
  }
}

TEST(SafetyProperties, MotionDirectlyAwayFromEveryObstacleIsNeverScaled) {
  const tk::Model m = lingxi();
  tk::Data d(m);
  const ts::SensorRig rig = ts::makeSensorRig(m);
  ts::SafetyFilter filter(m, rig);
  tsim::ProximitySimulator prox(m, rig);
  std::vector<ts::Reading> readings(static_cast<size_t>(rig.numSensors()));
  std::mt19937_64 rng(teleomap::test::testSeed(7));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int n = teleomap::test::testCount(10000);
  const double dt = 0.01;
  const Eigen::VectorXd vmax = m.velocityLimits();
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, m.nq());
  int tested = 0, with_obstacle = 0;
  for (int i = 0; i < n; ++i) {
    // A pose where the rig sees something: the random case's obstacle, at the pose of closest
    // approach of the unconstrained path, pushed back to a random clearance.
    const auto c = teleomap::test::makeRandomCase(m, d, rng, 0.0);
    Eigen::VectorXd q = c.target(c.move_time * u01(rng));
    if (teleomap::test::clearanceAll(m, d, c.scene, q) < 0.0) q = c.q0;
    prox.read(q, c.scene, 0.0, readings);
    tk::forwardKinematics(m, d, q);
    std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix<double, 3, Eigen::Dynamic>>> active;
    for (int s = 0; s < rig.numSensors(); ++s) {
      if (!(readings[static_cast<size_t>(s)].distance < filter.config().zones.caution_distance)) continue;
      const auto& sensor = rig.sensors[static_cast<size_t>(s)];
      const auto& T = d.link_pose[static_cast<size_t>(sensor.link)];
      tk::pointLinearJacobian(m, d, sensor.link, T * sensor.position, J);
      active.emplace_back(T.R * sensor.direction, J);
      // Away from what it sees also for the rounded link end the sensor stands for.
      if (sensor.covers_end) {
        tk::pointLinearJacobian(m, d, sensor.link, T * sensor.end_position, J);
        active.emplace_back(T.R * sensor.end_direction, J);
      }
    }
    if (active.empty()) continue;
    ++with_obstacle;
    // Look for an increment that moves every sensing point that sees something away from it
    // (along its axis; and the rounded end it stands for, along that end's normal).
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m.nq());
    for (const auto& [nrm, Js] : active) g -= Js.transpose() * nrm;
    Eigen::VectorXd dq(m.nq());
    bool found = false;
    for (int attempt = 0; attempt < 64 && !found; ++attempt) {
      if (attempt == 0) {
        dq = g;
      } else {
        for (int j = 0; j < m.nq(); ++j) dq[j] = u01(rng) - 0.5;
      }
      if (dq.norm() < 1e-12) continue;
      dq *= 0.5 * vmax.minCoeff() * dt / dq.cwiseAbs().maxCoeff();
      found = true;
      for (const auto& [nrm, Js] : active)
        if (!(nrm.dot(Js * dq) < -1e-9)) found = false;
      const Eigen::VectorXd qn = q + dq;
      if ((qn.array() < m.lowerLimits().array()).any() || (qn.array() > m.upperLimits().array()).any()) found = false;
    }
    if (!found) continue;
    ++tested;
    filter.reset(q);
    const ts::SafetyResult& r = filter.update(q, q + dq, readings, dt);
    ASSERT_TRUE((r.scale.array() == 1.0).all()) << "case " << i << ": scale " << r.scale.transpose();
    ASSERT_LT((r.command - (q + dq)).cwiseAbs().maxCoeff(), 1e-15) << "case " << i;
    EXPECT_NE(r.status, ts::SafetyStatus::Fault);
  }
  std::printf("poses with a sensor inside the caution distance: %d; increments away from all found and tested: %d\n",
              with_obstacle, tested);
  EXPECT_GT(tested, with_obstacle / 4);
}

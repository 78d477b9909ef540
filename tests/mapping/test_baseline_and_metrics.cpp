// The Cartesian forward-inverse baseline (against our FK and KDL's own solvers) and the path
// similarity metrics (against brute force over rotations).
#include <gtest/gtest.h>

#include "support/models.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "support/kdl_oracle.hpp"
#include "support/scratch.hpp"
#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/human/synthetic_motion.hpp"
#include "teleomap/mapping/cartesian_baseline.hpp"
#include "teleomap/mapping/clip_runner.hpp"
#include "teleomap/metrics/path_metrics.hpp"

namespace tmap = teleomap::mapping;
namespace tk = teleomap::kinematics;
namespace ts = teleomap::metrics;

namespace {
const tk::Model& slave() { return teleomap::test::builtinSlave(); }
const tk::Model& human() { return teleomap::test::builtinHuman(); }
Eigen::Vector3d tool(const Eigen::VectorXd& q) {
  tk::Data d(slave());
  tk::forwardKinematics(slave(), d, q);
  return d.link_pose[static_cast<size_t>(slave().linkIndex("tool_link"))].p;
}
}  // namespace

class BaselineSolvers : public ::testing::TestWithParam<tmap::IkSolver> {};

TEST_P(BaselineSolvers, ReachesTheScaledHandOnASmoothMotion) {
  tmap::BaselineOptions opt;
  opt.solver = GetParam();
  opt.velocity_fraction = 1e6;  // judge the IK, not the limiter
  tmap::CartesianBaseline b(human(), slave(), opt);
  EXPECT_NEAR(b.scale(), 0.9 * 1.38 / (0.186 + 0.146 + 0.054) / 1.70, 1e-3);
  // Start from the IK of the first frame's neighbourhood: the slave's elbow-up pose.
  Eigen::VectorXd q0(5);
  q0 << 0, 0.5, 1.0, -0.5, 0;
  b.reset(q0);
  int ok = 0;
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd qh = Eigen::VectorXd::Zero(7);
    qh[0] = 0.2 + 0.2 * std::sin(0.03 * i);
    qh[1] = 0.3 * std::sin(0.02 * i);
    qh[3] = 1.0 + 0.3 * std::cos(0.025 * i);
    const tmap::BaselineResult r = b.update(qh, 0.01);
    if (!(r.flags & tmap::kIkFailed)) {
      ++ok;
      EXPECT_LT((tool(r.target) - b.desiredPosition()).norm(), opt.position_tolerance + 1e-9);
    }
  }
  EXPECT_GT(ok, 190);
  EXPECT_EQ(b.failures(), 200 - ok);
}

INSTANTIATE_TEST_SUITE_P(Kdl, BaselineSolvers, ::testing::Values(tmap::IkSolver::NrJl, tmap::IkSolver::Lma));

TEST(Baseline, UnreachableTargetsAreCountedAndTheLastGoodHeld) {
  tmap::BaselineOptions opt;
  opt.scale = 5.0;  // the scaled hand lands far outside the slave's reach
  opt.velocity_fraction = 1e6;
  tmap::CartesianBaseline b(human(), slave(), opt);
  const Eigen::VectorXd start = Eigen::VectorXd::Zero(5);
  b.reset(start);
  const tmap::BaselineResult r = b.update(Eigen::VectorXd::Zero(7), 0.01);
  EXPECT_TRUE(r.flags & tmap::kIkFailed);
  EXPECT_EQ(b.failures(), 1);
  EXPECT_EQ(r.target, start);
  Eigen::VectorXd nan = Eigen::VectorXd::Zero(7);
  nan[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(b.update(nan, 0.01).flags & tmap::kBaselineInputRejected);
}

TEST(Metrics, SimilarityIsInvariantToTheAllowedTransforms) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  std::vector<Eigen::Vector3d> a, b, c, mirrored;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p(std::sin(0.1 * i), std::cos(0.13 * i), 0.3 * std::sin(0.05 * i));
    a.push_back(p);
    b.push_back(2.5 * R * p + Eigen::Vector3d(1, -2, 3));
    c.push_back(0.4 * p + Eigen::Vector3d(0.1, 0.2, 0.3));
    mirrored.push_back(Eigen::Vector3d(p.x(), -p.y(), p.z()));
  }
  const ts::PathSimilarity sb = ts::pathSimilarity(a, b);
  ASSERT_TRUE(sb.valid);
  EXPECT_LT(sb.shape_distance, 1e-7);
  EXPECT_NEAR(sb.rotation_angle, 0.7, 1e-6);
  EXPECT_NEAR(sb.shape_scale, 1 / 2.5, 1e-9);
  EXPECT_GT(sb.intuitive_distance, 0.1);  // a rotated copy is not intuitive
  const ts::PathSimilarity sc = ts::pathSimilarity(a, c);
  EXPECT_LT(sc.shape_distance, 1e-7);
  EXPECT_LT(sc.intuitive_distance, 1e-7);
  EXPECT_NEAR(sc.intuitive_scale, 1 / 0.4, 1e-9);
  // A mirror image is not a rotation: the shape distance sees it.
  EXPECT_GT(ts::pathSimilarity(a, mirrored).shape_distance, 0.1);
  EXPECT_FALSE(ts::pathSimilarity(a, std::vector<Eigen::Vector3d>(100, Eigen::Vector3d::Zero())).valid);
}

TEST(Metrics, ProcrustesIsTheBestOverRotationsAndScales) {
  // Brute force oracle: no random rotation (with its best scale) fits better than the
  // closed form, and the best of many is close to it.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  std::vector<Eigen::Vector3d> a, b;
  for (int i = 0; i < 60; ++i) {
    a.emplace_back(g(rng), g(rng), 0.5 * g(rng));
    b.push_back(Eigen::Vector3d(a.back().y(), -a.back().x(), a.back().z()) + 0.3 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  }
  const ts::PathSimilarity s = ts::pathSimilarity(a, b);
  const auto normalised = [](std::vector<Eigen::Vector3d> p) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (auto& x : p) m += x;
    m /= static_cast<double>(p.size());
    double n2 = 0;
    for (auto& x : p) { x -= m; n2 += x.squaredNorm(); }
    for (auto& x : p) x /= std::sqrt(n2);
    return p;
  };
  const auto X = normalised(a), Y = normalised(b);
  double best = 1e9;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
    const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
    double dot = 0;
    for (size_t i = 0; i < X.size(); ++i) dot += X[i].dot(R * Y[i]);
    const double sc = std::max(0.0, dot);
    double r2 = 0;
    for (size_t i = 0; i < X.size(); ++i) r2 += (X[i] - sc * R * Y[i]).squaredNorm();
    ASSERT_GE(std::sqrt(r2), s.shape_distance - 1e-12);
    best = std::min(best, std::sqrt(r2));
  }
  EXPECT_NEAR(best, s.shape_distance, 0.02);
  // Intuitive distance = the identity rotation's residual.
  double dot = 0;
  for (size_t i = 0; i < X.size(); ++i) dot += X[i].dot(Y[i]);
  double r2 = 0;
  for (size_t i = 0; i < X.size(); ++i) r2 += (X[i] - std::max(0.0, dot) * Y[i]).squaredNorm();
  EXPECT_NEAR(s.intuitive_distance, std::sqrt(r2), 1e-12);
}

TEST(Metrics, JointSmoothnessOfAKnownPolynomial) {
  // q = t^3: speed 3t^2, jerk 6 everywhere.
  std::vector<Eigen::VectorXd> q;
  std::vector<double> t;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(0.01 * i);
    q.push_back(Eigen::VectorXd::Constant(2, std::pow(0.01 * i, 3)));
    q.back()[1] = 0;
  }
  const ts::JointSmoothness s = ts::jointSmoothness(q, t);
  EXPECT_NEAR(s.peak_speed, 3.0, 0.05);
  EXPECT_NEAR(s.peak_jerk, 6.0, 1e-6);
  EXPECT_EQ(s.peak_speed_joint, 0);
  const ts::TimingStats ts1 = ts::timingStats({3, 1, 2});
  EXPECT_DOUBLE_EQ(ts1.mean, 2);
  EXPECT_DOUBLE_EQ(ts1.max, 3);
}

// The baseline passes the same limits: random frames (jumps, NaN, out of reach) never give a
// target outside the position limits or a step beyond the velocity limits.
TEST(BaselineProperty, NoLimitViolationsOnRandomFrames) {
  const int n = teleomap::test::testCount(2000);  // IK is ~1000x slower than the mapper (10^6 frames there)
  std::mt19937_64 rng(teleomap::test::testSeed(5));
  tmap::CartesianBaseline b(human(), slave());
  const Eigen::VectorXd lo = slave().lowerLimits(), hi = slave().upperLimits(), v = slave().velocityLimits();
  Eigen::VectorXd prev = slave().neutralConfiguration();
  b.reset(prev);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::VectorXd q = teleomap::test::randomConfiguration(human(), rng);
  long violations = 0;
  for (int i = 0; i < n; ++i) {
    if (u(rng) < 0.05) q = teleomap::test::randomConfiguration(human(), rng);
    else q += 0.02 * Eigen::VectorXd::Random(7);
    if (u(rng) < 0.01) q[0] = std::numeric_limits<double>::quiet_NaN();
    const double dt = 0.001 + 0.02 * u(rng);
    const tmap::BaselineResult r = b.update(q, dt);
    for (int k = 0; k < 5; ++k) {
      if (!(r.target[k] >= lo[k] && r.target[k] <= hi[k])) ++violations;
      if (std::abs(r.target[k] - prev[k]) > v[k] * std::min(dt, 0.05) + 1e-12) ++violations;
    }
    prev = r.target;
    if (!std::isfinite(q[0])) q[0] = 0;
  }
  EXPECT_EQ(violations, 0);
}

// Issue 21 (at most 10 % of frames at a position limit): a run that parks a slave joint at its
// limit says so, naming the joint, its share and limits; a run that does not, does not.
TEST(ClipRunner, AJointParkedAtItsLimitIsNamed) {
  const auto clip = teleomap::human::makeSyntheticMotion("wrist_wrestling");
  tmap::ClipRunOptions o;
  o.timing_repeat = 1;
  o.table = "lingxi5_table1";
  const auto parkedWarning = [](const tmap::ClipRun& run) {
    for (const auto& w : run.warnings) {
      if (w.find("at a position limit") != std::string::npos) return w;
    }
    return std::string();
  };
  EXPECT_EQ(parkedWarning(tmap::runClip(clip, human(), slave(), o)), "");
  // The same table with the base turned 10 rad past its limit, clamped (the paper's reading; the
  // default compression holds it 0.02 rad short, outside the 0.01 rad that counts as parked):
  // parked on every frame.
  o.mapper.beyond_habitual = tmap::BeyondHabitual::Clamp;
  std::string yaml = teleomap::readTextFile(teleomap::resolveDataFile("lingxi5_table1", "tables", {".yaml"}), "table");
  const std::string offset = "slave_offset:\n  elbow_pitch: -pi/2\n";
  ASSERT_NE(yaml.find(offset), std::string::npos);
  yaml.replace(yaml.find(offset), offset.size(), offset + "  base_yaw: 10\n");
  const teleomap::test::Scratch dir("parked_table");
  o.table = dir.write("parked.yaml", yaml);
  const tmap::ClipRun parked = tmap::runClip(clip, human(), slave(), o);
  EXPECT_GT(parked.counts.at_position_limit, static_cast<long>(clip.size()) * 9 / 10);
  ASSERT_EQ(parked.counts.slave_at_limit.size(), 5u);
  EXPECT_GT(parked.counts.slave_at_limit[0], static_cast<long>(clip.size()) * 9 / 10);
  const std::string w = parkedWarning(parked);
  EXPECT_NE(w.find("base_yaw 100 % (limits"), std::string::npos) << w;
  EXPECT_NE(w.find("--auto-scale"), std::string::npos) << w;
}

// The finding of docs/mapping.md, pinned: Table 1 with the Lingxi elbow zero reproduces the
// paper's roll demonstrations; applied literally to lingxi5.urdf it folds the forearm back.
TEST(ClipRunner, ElbowZeroFixesThePapersRollDemonstrations) {
  const auto clip = teleomap::human::makeSyntheticMotion("wrist_wrestling");
  tmap::ClipRunOptions o;
  o.timing_repeat = 1;
  o.table = "lingxi5_table1";
  const tmap::ClipRun fixed = tmap::runClip(clip, human(), slave(), o);
  EXPECT_LT(fixed.similarity.intuitive_distance, 0.12);
  EXPECT_LT(fixed.similarity.shape_distance, 0.09);
  EXPECT_EQ(fixed.counts.at_position_limit, 0);
  o.table = "lingxi5_table1_no_offset";
  const tmap::ClipRun literal = tmap::runClip(clip, human(), slave(), o);
  EXPECT_GT(literal.similarity.intuitive_distance, 0.8);
  EXPECT_LT(literal.ee.front().x(), 0.0);  // the tool starts behind the shoulder
  o.baseline = true;
  const tmap::ClipRun base = tmap::runClip(clip, human(), slave(), o);
  EXPECT_EQ(base.counts.ik_failures, 0);
  EXPECT_LT(base.similarity.shape_distance, 1e-3);
  EXPECT_EQ(base.target.size(), clip.size());
}

// The operator-felt metrics on paths whose answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "teleomap/metrics/metrics_json.hpp"
#include "teleomap/metrics/operator_metrics.hpp"

namespace mx = teleomap::metrics;
using Eigen::Vector3d;

namespace {
// A palm path: a circle of radius 0.2 m in the y-z plane, 100 Hz, 4 s.
std::vector<Vector3d> circle(int n = 400, double r = 0.2) {
  std::vector<Vector3d> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / 200.0;
    p.emplace_back(0.3, r * std::cos(a), r * std::sin(a));
  }
  return p;
}
std::vector<double> times(size_t n, double dt = 0.01) {
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt;
  return t;
}
std::vector<Vector3d> transform(const std::vector<Vector3d>& p, const Eigen::Matrix3d& R, double s, const Vector3d& off) {
  std::vector<Vector3d> q;
  for (const auto& x : p) q.push_back(s * (R * x) + off);
  return q;
}
}  // namespace

TEST(DirectionAgreement, ScaledAndShiftedCopyAgreesEverywhere) {
  const auto palm = circle();
  const auto tool = transform(palm, Eigen::Matrix3d::Identity(), 2.5, Vector3d(1, -2, 0.5));
  const mx::DirectionAgreement d = mx::directionAgreement(palm, tool);
  ASSERT_TRUE(d.mean_cosine.has_value());
  EXPECT_NEAR(*d.mean_cosine, 1.0, 1e-12);
  EXPECT_EQ(*d.reversed_share, 0.0);
  EXPECT_EQ(d.windows, 395);  // every sliding 5-sample window moves 2 pi 0.2 5 / 200 = 3 cm
}

TEST(DirectionAgreement, MirroredAndRotatedPathsAreSeen) {
  const auto palm = circle();
  const auto reversed = transform(palm, -Eigen::Matrix3d::Identity(), 1.0, Vector3d::Zero());
  const mx::DirectionAgreement r = mx::directionAgreement(palm, reversed);
  EXPECT_NEAR(*r.mean_cosine, -1.0, 1e-12);
  EXPECT_EQ(*r.reversed_share, 1.0);
  // Turned 90 degrees about the normal of the circle: perpendicular motion, mean cosine 0.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
  const mx::DirectionAgreement q = mx::directionAgreement(palm, transform(palm, R, 1.0, Vector3d::Zero()));
  EXPECT_NEAR(*q.mean_cosine, 0.0, 1e-9);
  // Left-right mirror (y flipped): the motion up and down agrees, sideways it is reversed.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(1, 1) = -1;
  const mx::DirectionAgreement m = mx::directionAgreement(palm, transform(palm, M, 1.0, Vector3d::Zero()));
  EXPECT_LT(std::abs(*m.mean_cosine), 0.05);
  EXPECT_NEAR(*m.reversed_share, 0.5, 0.03);
}

TEST(DirectionAgreement, UndefinedWhenThePalmDoesNotMove) {
  const std::vector<Vector3d> still(100, Vector3d(0.3, 0, 0));
  const mx::DirectionAgreement d = mx::directionAgreement(still, circle(100));
  EXPECT_FALSE(d.mean_cosine.has_value());
  EXPECT_FALSE(d.reversed_share.has_value());
  EXPECT_EQ(d.windows, 0);
  EXPECT_FALSE(mx::longestFreeze(still, circle(100), times(100)).has_value());
  EXPECT_FALSE(mx::velocityLag(still, circle(100), times(100)).has_value());
  // Different lengths or too few samples: undefined, never 0.
  EXPECT_FALSE(mx::directionAgreement(circle(100), circle(99)).mean_cosine.has_value());
  EXPECT_FALSE(mx::directionAgreement(circle(4), circle(4)).mean_cosine.has_value());
}

TEST(DirectionAgreement, AStillToolScoresZeroAndFreezesForTheWholeRun) {
  const auto palm = circle();
  const std::vector<Vector3d> tool(palm.size(), Vector3d(1, 1, 1));
  EXPECT_NEAR(*mx::directionAgreement(palm, tool).mean_cosine, 0.0, 1e-15);
  const auto t = times(palm.size());
  EXPECT_NEAR(*mx::longestFreeze(palm, tool, t), t.back(), 1e-12);
}

TEST(LongestFreeze, MeasuresTheStallAndNothingElse) {
  const auto palm = circle();
  auto tool = palm;
  for (size_t i = 150; i < 200; ++i) tool[i] = tool[149];  // stalls for 0.5 s, then jumps on
  const auto t = times(palm.size());
  const double f = *mx::longestFreeze(palm, tool, t);
  // Windows whose end is still inside the stall: 0.49 s of starts plus the 5-sample window.
  EXPECT_NEAR(f, 0.49, 0.06);
  EXPECT_EQ(*mx::longestFreeze(palm, palm, t), 0.0);
}

TEST(VelocityLag, FindsAKnownDelayOfEitherSign) {
  const auto palm = circle(600);
  const auto t = times(palm.size());
  for (const int shift : {0, 7, 23, -11}) {
    std::vector<Vector3d> tool(palm.size());
    for (size_t i = 0; i < palm.size(); ++i) {
      const long k = std::clamp(static_cast<long>(i) - shift, 0L, static_cast<long>(palm.size()) - 1);
      tool[i] = 3.0 * palm[static_cast<size_t>(k)];
    }
    const mx::Maybe lag = mx::velocityLag(palm, tool, t);
    ASSERT_TRUE(lag.has_value());
    EXPECT_NEAR(*lag, shift * 0.01, 0.0101) << "shift " << shift;
  }
}

TEST(PostureError, AnglesBetweenDirections) {
  const std::vector<Vector3d> a{Vector3d::UnitX(), Vector3d::UnitX(), Vector3d::UnitZ()};
  const std::vector<Vector3d> b{2 * Vector3d::UnitX(), Vector3d::UnitY(), -Vector3d::UnitZ()};
  const mx::SegmentError e = mx::directionError(a, b);
  EXPECT_NEAR(*e.mean, (0 + M_PI / 2 + M_PI) / 3, 1e-12);
  EXPECT_NEAR(*e.max, M_PI, 1e-12);
  EXPECT_FALSE(mx::directionError({}, {}).mean.has_value());
  EXPECT_FALSE(mx::directionError(a, {Vector3d::UnitX()}).mean.has_value());
  // Counterparts from link origins.
  const std::vector<std::vector<Vector3d>> pts{{Vector3d::Zero(), Vector3d(1, 0, 0), Vector3d(1, 1, 0)}};
  const mx::ArmDirections d = mx::armDirections(pts, {0, 1, 1, 2});
  ASSERT_EQ(d.upper_arm.size(), 1u);
  EXPECT_TRUE(d.upper_arm[0].isApprox(Vector3d::UnitX()));
  EXPECT_TRUE(d.forearm[0].isApprox(Vector3d::UnitY()));
  EXPECT_TRUE(mx::armDirections(pts, {0, 1, 1, 5}).upper_arm.empty());  // link beyond the model
  EXPECT_TRUE(mx::armDirections(pts, {}).upper_arm.empty());            // no counterparts declared
}

TEST(MetricsJson, UndefinedIsNullAndNeverZero) {
  mx::RunMetrics r;
  r.frames = 0;
  const nlohmann::json j = mx::toJson(r);
  EXPECT_TRUE(j["mapped"]["direction_cosine"].is_null());
  EXPECT_TRUE(j["mapped"]["intuitive_distance"].is_null());
  EXPECT_TRUE(j["commanded"]["lag_s"].is_null());
  EXPECT_TRUE(j["clamped_share"].is_null());
  EXPECT_TRUE(j["time_per_frame_us"]["p99"].is_null());
  EXPECT_EQ(mx::formatMaybe(std::nullopt), "n/a");
  EXPECT_EQ(mx::formatMaybe(std::numeric_limits<double>::quiet_NaN()), "n/a");
  EXPECT_EQ(mx::formatMaybe(0.8123), "0.812");
  EXPECT_EQ(mx::formatMaybe(0.25, 1, 100), "25.0");
  EXPECT_FALSE(mx::share(3, 0).has_value());
  EXPECT_DOUBLE_EQ(*mx::share(3, 4), 0.75);
  const auto palm = circle();
  const mx::PathFeel f = mx::pathFeel(palm, palm, times(palm.size()), {}, {});
  const nlohmann::json jf = mx::toJson(f);
  EXPECT_NEAR(jf["direction_cosine"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(jf["intuitive_distance"].get<double>(), 0.0, 1e-6);
  EXPECT_TRUE(jf["posture_error_deg"]["upper_arm_mean"].is_null());  // no counterparts given
}

TEST(PathFeel, TheWindowIsATimeSoEveryRateCountsTheSameMotion) {
  // The same circle sampled at 100 Hz and at 500 Hz: the same windows in time, the same answer.
  std::vector<Vector3d> slow, fast;
  for (int i = 0; i < 400; ++i) slow.emplace_back(0.3, 0.2 * std::cos(2 * M_PI * i / 200.0), 0.2 * std::sin(2 * M_PI * i / 200.0));
  for (int i = 0; i < 2000; ++i) fast.emplace_back(0.3, 0.2 * std::cos(2 * M_PI * i / 1000.0), 0.2 * std::sin(2 * M_PI * i / 1000.0));
  const auto half = [](const std::vector<Vector3d>& p) {  // the tool lags by a quarter turn: cosine 0
    std::vector<Vector3d> q;
    for (const auto& x : p) q.emplace_back(x.x(), -x.z(), x.y());
    return q;
  };
  const mx::PathFeel a = mx::pathFeel(slow, half(slow), times(slow.size(), 0.01), {}, {});
  const mx::PathFeel b = mx::pathFeel(fast, half(fast), times(fast.size(), 0.002), {}, {});
  EXPECT_EQ(a.direction.windows, 395);
  EXPECT_EQ(b.direction.windows, 1975);  // 25-sample windows at 500 Hz: 50 ms each
  EXPECT_NEAR(*a.direction.mean_cosine, *b.direction.mean_cosine, 1e-9);
}

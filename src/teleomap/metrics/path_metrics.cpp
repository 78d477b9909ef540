#include "teleomap/metrics/path_metrics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace teleomap::metrics {

PathSimilarity pathSimilarity(const std::vector<Eigen::Vector3d>& hand,
                              const std::vector<Eigen::Vector3d>& robot) {
  PathSimilarity out;
  const auto n = static_cast<Eigen::Index>(hand.size());
  if (n < 2 || hand.size() != robot.size()) return out;
  Eigen::Matrix<double, 3, Eigen::Dynamic> X(3, n), Y(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    X.col(i) = hand[static_cast<size_t>(i)];
    Y.col(i) = robot[static_cast<size_t>(i)];
  }
  if (!X.allFinite() || !Y.allFinite()) return out;
  X.colwise() -= X.rowwise().mean();
  Y.colwise() -= Y.rowwise().mean();
  const double nx = X.norm();
  const double ny = Y.norm();
  out.points = static_cast<int>(n);
  out.hand_rms_size = nx / std::sqrt(static_cast<double>(n));
  out.robot_rms_size = ny / std::sqrt(static_cast<double>(n));
  if (nx < 1e-12 || ny < 1e-12) return out;
  X /= nx;
  Y /= ny;
  // Procrustes: maximise tr(R^T X Y^T) over proper rotations.
  const Eigen::Matrix3d M = X * Y.transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double d = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Vector3d s = svd.singularValues();
  const double t = s[0] + s[1] + d * s[2];
  out.shape_distance = std::sqrt(std::max(0.0, 1.0 - t * t));
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = d;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  out.rotation_angle = std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));
  out.shape_scale = t * nx / ny;
  const double c = std::max(0.0, (X.array() * Y.array()).sum());
  out.intuitive_distance = std::sqrt(std::max(0.0, 1.0 - c * c));
  out.intuitive_scale = c * nx / ny;
  out.valid = true;
  return out;
}

JointSmoothness jointSmoothness(const std::vector<Eigen::VectorXd>& q, const std::vector<double>& t) {
  JointSmoothness out;
  const size_t n = std::min(q.size(), t.size());
  if (n < 2) return out;
  const Eigen::Index nq = q[0].size();
  std::vector<Eigen::VectorXd> v, a, j;
  std::vector<double> tv, ta;
  for (size_t i = 1; i < n; ++i) {
    const double h = t[i] - t[i - 1];
    if (!(h > 0)) continue;
    v.push_back((q[i] - q[i - 1]) / h);
    tv.push_back(0.5 * (t[i] + t[i - 1]));
  }
  for (size_t i = 1; i < v.size(); ++i) {
    const double h = tv[i] - tv[i - 1];
    a.push_back((v[i] - v[i - 1]) / h);
    ta.push_back(0.5 * (tv[i] + tv[i - 1]));
  }
  for (size_t i = 1; i < a.size(); ++i) j.push_back((a[i] - a[i - 1]) / (ta[i] - ta[i - 1]));
  Eigen::Index arg = 0;
  for (const auto& x : v) {
    const double m = x.cwiseAbs().maxCoeff(&arg);
    if (m > out.peak_speed) { out.peak_speed = m; out.peak_speed_joint = static_cast<int>(arg); }
  }
  for (const auto& x : a) out.peak_accel = std::max(out.peak_accel, x.cwiseAbs().maxCoeff());
  double sum = 0.0;
  for (const auto& x : j) {
    const double m = x.cwiseAbs().maxCoeff(&arg);
    if (m > out.peak_jerk) { out.peak_jerk = m; out.peak_jerk_joint = static_cast<int>(arg); }
    sum += x.squaredNorm();
  }
  if (!j.empty()) out.rms_jerk = std::sqrt(sum / static_cast<double>(j.size() * static_cast<size_t>(nq)));
  return out;
}

TimingStats timingStats(std::vector<double> s) {
  TimingStats out;
  if (s.empty()) return out;
  std::sort(s.begin(), s.end());
  double sum = 0.0;
  for (double x : s) sum += x;
  out.samples = static_cast<int>(s.size());
  out.mean = sum / static_cast<double>(s.size());
  out.p50 = s[s.size() / 2];
  out.p99 = s[std::min(s.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(s.size())))];
  out.max = s.back();
  return out;
}

}  // namespace teleomap::metrics

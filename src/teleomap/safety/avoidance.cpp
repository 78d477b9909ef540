// Eq. 2 joint selection, Eq. 3 zone scaling, approach speeds: pure functions.
#include "teleomap/safety/avoidance.hpp"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "teleomap/core/error.hpp"

namespace teleomap::safety {

const char* toString(Zone zone) {
  switch (zone) {
    case Zone::Free: return "free";
    case Zone::Caution: return "caution";
    case Zone::Stop: return "stop";
  }
  return "?";
}

void validate(const ZoneConfig& c) {
  auto bad = [](const std::string& field, const std::string& why) {
    throw InputError("safety config: " + field + ": " + why);
  };
  if (!std::isfinite(c.stop_distance) || c.stop_distance < 0.0) bad("stop_distance", "must be finite and >= 0 [m]");
  if (!std::isfinite(c.caution_distance) || !(c.caution_distance > c.stop_distance))
    bad("caution_distance", "must be finite and > stop_distance [m]");
  if (!std::isfinite(c.kappa) || !(c.kappa > 1.0)) bad("kappa", "must be finite and > 1 (Eq. 3)");
}

Zone classifyZone(double d, const ZoneConfig& c) {
  if (d < c.stop_distance) return Zone::Stop;
  if (d < c.caution_distance) return Zone::Caution;
  return Zone::Free;  // also +inf (nothing) and NaN
}

double zoneScale(double d, const ZoneConfig& c) {
  switch (classifyZone(d, c)) {
    case Zone::Free: return 1.0;
    case Zone::Stop: return 0.0;
    case Zone::Caution:
      if (c.law == ScalingLaw::Step) return 1.0 / c.kappa;
      return std::clamp((d - c.stop_distance) / (c.caution_distance - c.stop_distance), 0.0, 1.0);
  }
  return 0.0;
}

void approachContributions(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J,
                           const Eigen::Vector3d& n, const Eigen::Ref<const Eigen::VectorXd>& dq,
                           Eigen::Ref<Eigen::VectorXd> out) {
  for (Eigen::Index j = 0; j < dq.size(); ++j) out[j] = n.dot(J.col(j)) * dq[j];
}

bool limitApproachingJoints(const Eigen::Ref<const Eigen::VectorXd>& c, double factor,
                            Eigen::Ref<Eigen::VectorXd> scale) {
  if (scale.dot(c) <= kApproachEpsilon) return false;  // moving away or along: never slowed
  bool changed = false;
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    if (c[j] > kApproachEpsilon && scale[j] > factor) {
      scale[j] = factor;
      changed = true;
    }
  }
  return changed;
}

bool limitAllJoints(const Eigen::Ref<const Eigen::VectorXd>& c, double factor,
                    Eigen::Ref<Eigen::VectorXd> scale) {
  if (scale.dot(c) <= kApproachEpsilon) return false;
  bool changed = false;
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    if (scale[j] > factor) {
      scale[j] = factor;
      changed = true;
    }
  }
  return changed;
}

double updateApproachSpeed(ApproachState& s, double distance, double dt, double tau) {
  if (!std::isfinite(distance) || !(dt > 0.0)) {
    if (!std::isfinite(distance)) s = ApproachState{};
    return s.speed;
  }
  if (s.has_last) {
    const double raw = (s.last_distance - distance) / dt;
    const double alpha = dt / (tau + dt);
    s.speed += alpha * (raw - s.speed);
  }
  s.last_distance = distance;
  s.has_last = true;
  return s.speed;
}

}  // namespace teleomap::safety

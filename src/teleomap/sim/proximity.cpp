// Simulated proximity readings by exact ray casting, with a per-link broad phase so that only
// obstacles within reach of a link's sensors are ray cast.
#include "teleomap/sim/proximity.hpp"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace teleomap::sim {

using Eigen::Vector3d;

void validate(const ProximityConfig& c) {
  if (!std::isfinite(c.noise_stddev) || c.noise_stddev < 0.0)
    throw InputError("proximity config: noise_stddev: must be finite and >= 0 [m]");
  if (!std::isfinite(c.dropout_probability) || c.dropout_probability < 0.0 || c.dropout_probability > 1.0)
    throw InputError("proximity config: dropout_probability: must be in [0, 1]");
}

ProximitySimulator::ProximitySimulator(const kinematics::Model& model, const safety::SensorRig& rig,
                                       const ProximityConfig& config)
    : model_(model), rig_(rig), config_(config), data_(model), rng_(config.seed) {
  validate(config_);
  for (const auto& s : rig.sensors) {
    if (s.link < 0 || s.link >= model.numLinks())
      throw InputError("proximity simulator: sensor " + s.name + " is on a link the model does not have");
    if (s.rays > kMaxRays)
      throw InputError("proximity simulator: sensor " + s.name + ": at most " + std::to_string(kMaxRays) + " rays per sensor");
    ray_begin_.push_back(static_cast<int>(ray_dirs_.size()));
    cone_cos_.push_back(std::cos(s.cone_half_angle));
    cone_sin_.push_back(std::sin(s.cone_half_angle));
    const Vector3d a = s.direction.normalized();
    ray_dirs_.push_back(a);
    const Vector3d u = (s.cone_u - s.cone_u.dot(a) * a).normalized();
    const Vector3d v = a.cross(u);
    const double ch = std::cos(s.cone_half_angle), sh = std::sin(s.cone_half_angle);
    for (int k = 0; k + 1 < s.rays; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / (s.rays - 1);
      ray_dirs_.push_back((ch * a + sh * (std::cos(phi) * u + std::sin(phi) * v)).normalized());
    }
    if (std::find(links_.begin(), links_.end(), s.link) == links_.end()) links_.push_back(s.link);
  }
  ray_begin_.push_back(static_cast<int>(ray_dirs_.size()));
  // Per link, a capsule around all its sensors' reach: the cylinder axis (or the sensors'
  // centroid) and the largest sensor distance from it plus the range.
  for (int l : links_) {
    const auto& g = model.link(l).geometry;
    Vector3d a = Vector3d::Zero(), b = Vector3d::Zero();
    if (g.present) {
      a = g.origin * Vector3d(0, 0, -0.5 * g.length);
      b = g.origin * Vector3d(0, 0, 0.5 * g.length);
    } else {
      int n = 0;
      for (const auto& s : rig.sensors)
        if (s.link == l) {
          a += s.position;
          ++n;
        }
      a /= std::max(1, n);
      b = a;
    }
    double reach = 0.0;
    for (const auto& s : rig.sensors) {
      if (s.link != l) continue;
      const Vector3d ab = b - a;
      const double t = ab.squaredNorm() > 0.0 ? std::clamp((s.position - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      reach = std::max(reach, (s.position - (a + t * ab)).norm() + s.range);
    }
    link_a_.push_back(a);
    link_b_.push_back(b);
    link_reach_.push_back(reach);
  }
}

void ProximitySimulator::read(const Eigen::Ref<const Eigen::VectorXd>& q, const Scene& scene,
                              double time, std::span<safety::Reading> out, std::span<int> hit) {
  kinematics::forwardKinematics(model_, data_, q);
  readFromPoses(data_, scene, time, out, hit);
}

void ProximitySimulator::readFromPoses(const kinematics::Data& data, const Scene& scene, double time,
                                       std::span<safety::Reading> out, std::span<int> hit) {
  const size_t no = scene.obstacles.size();
  const size_t nl = links_.size();
  if (near_.size() < nl * no) near_.resize(nl * no);  // grows only when the scene grows
  if (obstacle_centre_.size() < no) {
    obstacle_centre_.resize(no);
    obstacle_radius_.resize(no);
  }
  for (size_t o = 0; o < no; ++o) boundingSphere(scene.obstacles[o], time, obstacle_centre_[o], obstacle_radius_[o]);
  // Broad phase: which obstacles can a link's sensors reach at all (capsule around the link).
  for (size_t li = 0; li < nl; ++li) {
    const kinematics::Pose& T = data.link_pose[static_cast<size_t>(links_[li])];
    const Vector3d a = T * link_a_[li], b = T * link_b_[li];
    const Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    for (size_t o = 0; o < no; ++o) {
      const Obstacle& ob = scene.obstacles[o];
      bool near = true;
      if (ob.type == ShapeType::Plane) {
        near = std::min(signedDistance(ob, a, time), signedDistance(ob, b, time)) <= link_reach_[li];
      } else {
        const Vector3d& c = obstacle_centre_[o];
        const double t = len2 > 0.0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double reach = link_reach_[li] + obstacle_radius_[o];
        near = (a + t * ab - c).squaredNorm() <= reach * reach;
      }
      near_[li * no + o] = near ? 1 : 0;
    }
  }
  const size_t ns = rig_.sensors.size();
  const size_t n = std::min(ns, out.size());
  size_t li = 0;
  for (size_t s = 0; s < n; ++s) {
    const safety::Sensor& sensor = rig_.sensors[s];
    if (links_[li] != sensor.link) {
      li = static_cast<size_t>(std::find(links_.begin(), links_.end(), sensor.link) - links_.begin());
    }
    const kinematics::Pose& T = data.link_pose[static_cast<size_t>(sensor.link)];
    const Vector3d origin = T * sensor.position;
    const Vector3d axis = T.R * sensor.direction;
    const int r0 = ray_begin_[s], nr = ray_begin_[s + 1] - r0;
    Vector3d dirs[kMaxRays];
    bool have_dirs = false;  // the rays in the base frame, computed for the first candidate
    const double cos_h = cone_cos_[s], sin_h = cone_sin_[s];
    double best = kNoHit;
    int best_o = -1;
    for (size_t o = 0; o < no; ++o) {
      if (!near_[li * no + o]) continue;
      const Obstacle& ob = scene.obstacles[o];
      // Narrow phase per sensor, all exact: farther than the range (or than the best hit so
      // far) cannot be seen; inside is 0; a plane whose normal the whole cone faces away from,
      // or a bounding sphere outside the cone (angle to the axis larger than the half angle
      // plus the sphere's angular radius), cannot be hit.
      const double reach = std::min(best, sensor.range);
      if (ob.type != ShapeType::Plane) {
        const double lim = reach + obstacle_radius_[o];
        if ((obstacle_centre_[o] - origin).squaredNorm() > lim * lim) continue;  // cheap first
      }
      const double sd = signedDistance(ob, origin, time);
      if (sd > reach) continue;
      if (sd <= 0.0) {
        best = 0.0;
        best_o = static_cast<int>(o);
        break;
      }
      if (ob.type == ShapeType::Plane) {
        if (axis.dot(ob.normal) >= sin_h) continue;
      } else {
        const double orad = obstacle_radius_[o];
        const Vector3d v = obstacle_centre_[o] - origin;
        const double dist2 = v.squaredNorm();
        if (dist2 > orad * orad) {
          const double dist = std::sqrt(dist2);
          const double sin_b = orad / dist, cos_b = std::sqrt(std::max(0.0, 1.0 - sin_b * sin_b));
          // cos(h + b) = cos h cos b - sin h sin b; h + b < pi here or the test is moot.
          const double cos_hb = cos_h * cos_b - sin_h * sin_b;
          if (cos_hb > -1.0 && v.dot(axis) < cos_hb * dist) continue;
        }
      }
      if (!have_dirs) {
        for (int k = 0; k < nr; ++k) dirs[k].noalias() = T.R * ray_dirs_[static_cast<size_t>(r0 + k)];
        have_dirs = true;
      }
      if (ob.type == ShapeType::Box) {
        // The origin into the box frame once for all rays.
        const Eigen::Matrix3d Rt = ob.rotation.transpose();
        const Vector3d lo = Rt * (origin - time * ob.velocity - ob.position);
        for (int k = 0; k < nr; ++k) {
          const double h = rayCastBoxLocal(ob.half_extents, lo, Rt * dirs[k], std::min(best, sensor.range));
          if (h < best) {
            best = h;
            best_o = static_cast<int>(o);
          }
        }
        continue;
      }
      for (int k = 0; k < nr; ++k) {
        const double h = rayCastFromOutside(ob, origin, dirs[k], std::min(best, sensor.range), time);
        if (h < best) {
          best = h;
          best_o = static_cast<int>(o);
        }
      }
    }
    safety::Reading rd;
    if (config_.dropout_probability > 0.0 && uniform_(rng_) < config_.dropout_probability) {
      rd.valid = false;
      rd.distance = safety::Reading::kNothing;
    } else if (best < kNoHit) {
      double d = best;
      if (config_.noise_stddev > 0.0) d = std::max(0.0, d + config_.noise_stddev * noise_(rng_));
      rd.distance = d <= sensor.range ? d : safety::Reading::kNothing;
      if (rd.distance == safety::Reading::kNothing) best_o = -1;
    }
    out[s] = rd;
    if (s < hit.size()) hit[s] = rd.valid ? best_o : -1;
  }
}

bool linkCapsule(const kinematics::Model& model, const kinematics::Data& data, int link,
                 Vector3d& a, Vector3d& b, double& radius) {
  const auto& g = model.link(link).geometry;
  if (!g.present || !(g.radius > 0.0)) return false;
  const kinematics::Pose T = data.link_pose[static_cast<size_t>(link)] * g.origin;
  a = T * Vector3d(0, 0, -0.5 * g.length);
  b = T * Vector3d(0, 0, 0.5 * g.length);
  radius = g.radius;
  return true;
}

double minimumClearance(const kinematics::Model& model, const kinematics::Data& data,
                        const Scene& scene, double time, int* link, int* obstacle,
                        double ignore_beyond) {
  double best = ignore_beyond;
  if (link) *link = -1;
  if (obstacle) *obstacle = -1;
  for (int l = 0; l < model.numLinks(); ++l) {
    if (model.coordinatesMovingLink(l) == 0) continue;
    Vector3d a, b;
    double r = 0.0;
    if (!linkCapsule(model, data, l, a, b, r)) continue;
    const Vector3d mid = 0.5 * (a + b);
    const double half = 0.5 * (b - a).norm() + r;
    for (size_t o = 0; o < scene.obstacles.size(); ++o) {
      const Obstacle& ob = scene.obstacles[o];
      if (ob.type != ShapeType::Plane) {
        // Cheap lower bound first: the exact box distance is an iterative search.
        Vector3d oc;
        double orad = 0.0;
        boundingSphere(ob, time, oc, orad);
        if ((oc - mid).norm() - orad - half >= best) continue;
      }
      const double d = segmentSignedDistance(ob, a, b, time) - r;
      if (d < best) {
        best = d;
        if (link) *link = l;
        if (obstacle) *obstacle = static_cast<int>(o);
      }
    }
  }
  return best;
}

}  // namespace teleomap::sim

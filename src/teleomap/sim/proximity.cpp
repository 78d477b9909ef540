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

ProximitySimulator::ProximitySimulator(const kinematics::Model& model, const safety::SensorRig& rig,
                                       const safety::ProximityConfig& config)
    : model_(model), rig_(rig), config_(config), data_(model), rng_(config.seed) {
  safety::validate(config_);
  for (const auto& s : rig.sensors) {
    if (s.link < 0 || s.link >= model.numLinks())
      throw InputError("proximity simulator: sensor " + s.name + " is on a link the model does not have");
    if (!(s.cone_half_angle >= 0.0) || !(s.cone_half_angle < std::numbers::pi / 2))
      throw InputError("proximity simulator: sensor " + s.name + ": cone half angle must be in [0, pi/2) rad");
    if (s.rays > kMaxRays)
      throw InputError("proximity simulator: sensor " + s.name + ": at most " + std::to_string(kMaxRays) + " rays per sensor");
    const double ch = std::cos(s.cone_half_angle), sh = std::sin(s.cone_half_angle);
    const Vector3d a = s.direction.normalized();
    cone_cos_.push_back(ch);
    cone_sin_.push_back(sh);
    sensor_pos_.push_back(s.position);
    sensor_axis_.push_back(a);
    sensor_range_.push_back(s.range);
    // The smallest sphere on the axis holding the sensed volume (rays of length range within the
    // half angle): centred range / (2 cos h) ahead, through the apex and the rim. Wide cones
    // (h >= 60 degrees): the sphere of radius range around the sensor.
    const double t_c = ch > 0.5 ? s.range / (2.0 * ch) : 0.0;
    cone_centre_.push_back(s.position + t_c * a);
    cone_radius_.push_back(ch > 0.5 ? t_c : s.range);
    ray_begin_.push_back(static_cast<int>(ray_dirs_.size()));
    ray_dirs_.push_back(a);
    const Vector3d u = (s.cone_u - s.cone_u.dot(a) * a).normalized();
    const Vector3d v = a.cross(u);
    // Up to 9 rays: the axis and a ring on the rim; more: a third of the rest on an inner ring at
    // half the half angle (offset by half a step), the others on the rim.
    const int rest = s.rays - 1, inner = s.rays > 9 ? rest / 3 : 0, outer = rest - inner;
    for (int k = 0; k < outer; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / outer;
      ray_dirs_.push_back((ch * a + sh * (std::cos(phi) * u + std::sin(phi) * v)).normalized());
    }
    const double ci = std::cos(0.5 * s.cone_half_angle), si = std::sin(0.5 * s.cone_half_angle);
    for (int k = 0; k < inner; ++k) {
      const double phi = 2.0 * std::numbers::pi * (k + 0.5) / inner;
      ray_dirs_.push_back((ci * a + si * (std::cos(phi) * u + std::sin(phi) * v)).normalized());
    }
    if (std::find(links_.begin(), links_.end(), s.link) == links_.end()) links_.push_back(s.link);
  }
  ray_begin_.push_back(static_cast<int>(ray_dirs_.size()));
  ray_hint_.assign(ray_dirs_.size(), {-1, -1});
  lead_ray_.assign(rig.sensors.size(), LeadRay{});
  // The sensors of each link, in rig order (the per-link loop visits obstacles in scene order for
  // every sensor, as a per-sensor loop would: ties resolve the same way).
  for (int l : links_) {
    link_sensor_begin_.push_back(static_cast<int>(link_sensors_.size()));
    for (size_t s = 0; s < rig.sensors.size(); ++s)
      if (rig.sensors[s].link == l) link_sensors_.push_back(static_cast<int>(s));
  }
  link_sensor_begin_.push_back(static_cast<int>(link_sensors_.size()));
  best_.assign(rig.sensors.size(), kNoHit);
  best_obstacle_.assign(rig.sensors.size(), -1);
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

namespace {

// The obstacle at `time`, moved into a link's frame (T: link pose in the base frame), so that the
// link's sensors and rays need no transform. Fields are assigned one by one: no allocation.
void toLinkFrame(const Obstacle& ob, double time, const kinematics::Pose& T, Obstacle& out) {
  const Eigen::Matrix3d Rt = T.R.transpose();
  out.type = ob.type;
  out.position = Rt * (ob.position + time * ob.velocity - T.p);
  out.velocity.setZero();
  switch (ob.type) {
    case ShapeType::Plane: out.normal = Rt * ob.normal; break;
    case ShapeType::Box:
      out.rotation = Rt * ob.rotation;
      out.half_extents = ob.half_extents;
      break;
    case ShapeType::Capsule:
      out.end = Rt * (ob.end + time * ob.velocity - T.p);
      out.radius = ob.radius;
      break;
    case ShapeType::Sphere: out.radius = ob.radius; break;
    case ShapeType::Mesh: out.rotation = Rt * ob.rotation; break;
  }
}

}  // namespace

void ProximitySimulator::readFromPoses(const kinematics::Data& data, const Scene& scene, double time,
                                       std::span<safety::Reading> out, std::span<int> hit) {
  const size_t no = scene.obstacles.size();
  const size_t nl = links_.size();
  const size_t ns = rig_.sensors.size();
  std::fill(best_.begin(), best_.end(), kNoHit);
  std::fill(best_obstacle_.begin(), best_obstacle_.end(), -1);
  visited_ = 0;
  for (size_t li = 0; li < nl; ++li) {
    const kinematics::Pose& T = data.link_pose[static_cast<size_t>(links_[li])];
    // Broad phase: which obstacles can this link's sensors reach at all (capsule around the link).
    const Vector3d a = T * link_a_[li], b = T * link_b_[li];
    const Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    const int s_begin = link_sensor_begin_[li], s_end = link_sensor_begin_[li + 1];
    // With an index, only the obstacles whose boxes come within the link's reach (in scene order).
    const bool indexed = index_ != nullptr && index_->size() == static_cast<int>(no);
    size_t n_candidates = no;
    if (indexed) {
      if (candidates_.size() < no) candidates_.resize(no);  // once per scene size
      n_candidates = static_cast<size_t>(index_->query(a, b, link_reach_[li], candidates_));
    }
    visited_ += static_cast<long>(n_candidates);
    for (size_t k = 0; k < n_candidates; ++k) {
      const size_t o = indexed ? static_cast<size_t>(candidates_[k]) : k;
      const Obstacle& ob = scene.obstacles[o];
      if (ob.type == ShapeType::Box || ob.type == ShapeType::Mesh) {
        Vector3d c;
        double radius = 0.0;
        boundingSphere(ob, time, c, radius);
        const double t = len2 > 0.0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double reach = link_reach_[li] + radius;
        if ((a + t * ab - c).squaredNorm() > reach * reach) continue;
        if (ob.type == ShapeType::Mesh) {
          // Through the hierarchy: no triangle within the link's reach -> nothing to cast.
          const Eigen::Matrix3d Rt = ob.rotation.transpose();
          const Vector3d shift = ob.position + time * ob.velocity;
          if (!brute_force_meshes_ && !ob.mesh->nearSegment(Rt * (a - shift), Rt * (b - shift), link_reach_[li])) continue;
        }
      } else if (segmentSignedDistance(ob, a, b, time) > link_reach_[li]) {  // exact, closed form
        continue;
      }
      // Narrow phase per sensor, in the link frame (no per-sensor or per-ray transform).
      toLinkFrame(ob, time, T, local_);
      const int oi = static_cast<int>(o);
      switch (ob.type) {
        case ShapeType::Plane: castPlane(s_begin, s_end, local_, oi); break;
        case ShapeType::Box: castBox(s_begin, s_end, local_, oi); break;
        case ShapeType::Sphere:
        case ShapeType::Capsule: castRound(s_begin, s_end, local_, oi); break;
        case ShapeType::Mesh: castMesh(s_begin, s_end, local_, *ob.mesh, oi); break;
      }
    }
  }
  const size_t n = std::min(ns, out.size());
  for (size_t s = 0; s < n; ++s) {
    const safety::Sensor& sensor = rig_.sensors[s];
    int best_o = best_obstacle_[s];
    safety::Reading rd;
    if (config_.dropout_probability > 0.0 && uniform_(rng_) < config_.dropout_probability) {
      rd.valid = false;
      rd.distance = safety::Reading::kNothing;
    } else if (best_[s] < kNoHit) {
      double d = best_[s];
      if (config_.noise_stddev > 0.0) d = std::max(0.0, d + config_.noise_stddev * noise_(rng_));
      rd.distance = d <= sensor.range ? d : safety::Reading::kNothing;
      if (rd.distance == safety::Reading::kNothing) best_o = -1;
    }
    out[s] = rd;
    if (s < hit.size()) hit[s] = rd.valid ? best_o : -1;
  }
}

// Narrow phases: every test exact, cheapest first. What a sensor can hit lies in the bounding
// sphere of its sensed volume (cone_centre_, cone_radius_), which follows its direction; then
// farther than the range or the best hit so far cannot be seen; an origin inside is 0.

void ProximitySimulator::castPlane(int s_begin, int s_end, const Obstacle& p, int oi) {
  for (int si = s_begin; si < s_end; ++si) {
    const size_t s = static_cast<size_t>(link_sensors_[static_cast<size_t>(si)]);
    double& best = best_[s];
    if (p.normal.dot(cone_centre_[s] - p.position) > cone_radius_[s]) continue;
    const double h = p.normal.dot(sensor_pos_[s] - p.position);
    if (!(h <= std::min(best, sensor_range_[s]))) continue;
    if (h <= 0.0) {
      if (best > 0.0) {
        best = 0.0;
        best_obstacle_[s] = oi;
      }
      continue;
    }
    if (sensor_axis_[s].dot(p.normal) >= cone_sin_[s]) continue;  // the whole cone faces away
    castRays(s, oi, [&](const Vector3d& d, double) {
      const double dn = p.normal.dot(d);
      return dn < 0.0 ? -h / dn : kNoHit;
    });
  }
}

void ProximitySimulator::castBox(int s_begin, int s_end, const Obstacle& box, int oi) {
  const Eigen::Matrix3d Ut = box.rotation.transpose();  // link frame -> box frame
  const Vector3d& h = box.half_extents;
  for (int si = s_begin; si < s_end; ++si) {
    const size_t s = static_cast<size_t>(link_sensors_[static_cast<size_t>(si)]);
    double& best = best_[s];
    const double reach = std::min(best, sensor_range_[s]);
    if (!(reach > 0.0)) continue;
    const double cr = cone_radius_[s];
    if (((Ut * (cone_centre_[s] - box.position)).cwiseAbs() - h).cwiseMax(0.0).squaredNorm() > cr * cr) continue;
    const Vector3d ol = Ut * (sensor_pos_[s] - box.position);
    const Vector3d q = ol.cwiseAbs() - h;
    if ((q.array() <= 0.0).all()) {
      best = 0.0;
      best_obstacle_[s] = oi;
      continue;
    }
    if (q.cwiseMax(0.0).squaredNorm() > reach * reach) continue;
    // A ray from outside enters through a face turned towards the origin, so along every axis on
    // which the origin is outside the slab it must move towards the box; if the whole cone moves
    // away (or parallel) along one such axis, nothing can be hit: the plane test per face.
    const Vector3d al = Ut * sensor_axis_[s];
    bool cone_misses = false;
    for (int i = 0; i < 3 && !cone_misses; ++i) {
      if (q[i] <= 0.0) continue;
      const double towards = ol[i] > 0.0 ? -al[i] : al[i];  // cos of the axis to the inward face normal
      cone_misses = towards <= -cone_sin_[s];
    }
    if (cone_misses) continue;
    castRays(s, oi, [&](const Vector3d& d, double reach_now) { return rayCastBoxLocal(h, ol, Ut * d, reach_now); });
  }
}

void ProximitySimulator::castMesh(int s_begin, int s_end, const Obstacle& local, const TriangleMesh& mesh, int oi) {
  const Eigen::Matrix3d Ut = local.rotation.transpose();  // link frame -> mesh frame
  for (int si = s_begin; si < s_end; ++si) {
    const size_t s = static_cast<size_t>(link_sensors_[static_cast<size_t>(si)]);
    if (brute_force_meshes_) {  // the reference: every ray, every triangle
      const Vector3d o = Ut * (sensor_pos_[s] - local.position);
      castRays(s, oi, [&](const Vector3d& d, double reach_now) { return mesh.rayCastBruteForce(o, Ut * d, reach_now); });
      continue;
    }
    const double reach = std::min(best_[s], sensor_range_[s]);
    if (!(reach > 0.0)) continue;
    // Cheapest first. The mesh's bounding box as castBox treats a box: farther from the origin
    // than the reach, or a cone that moves away from a face the sensor is outside of, sees nothing.
    const Vector3d ol = Ut * (sensor_pos_[s] - local.position);
    const Vector3d& lo = mesh.boxMin();
    const Vector3d& hi = mesh.boxMax();
    if ((lo - ol).cwiseMax(ol - hi).cwiseMax(0.0).squaredNorm() > reach * reach) continue;
    const Vector3d al = Ut * sensor_axis_[s];
    bool cone_misses = false;
    for (int i = 0; i < 3 && !cone_misses; ++i) {
      if (ol[i] > hi[i]) cone_misses = -al[i] <= -cone_sin_[s];
      else if (ol[i] < lo[i]) cone_misses = al[i] <= -cone_sin_[s];
    }
    if (cone_misses) continue;
    // What the sensor can see lies in its sensed volume's sphere: outside the mesh's box, nothing
    // (a sensor that saw this mesh last time almost surely still does: its culls are skipped).
    LeadRay& lead = lead_ray_[s];
    const bool seen = lead.obstacle == oi && lead.seen;
    const Vector3d cc = Ut * (cone_centre_[s] - local.position);
    const double cr = cone_radius_[s];
    if (!seen && (lo - cc).cwiseMax(cc - hi).cwiseMax(0.0).squaredNorm() > cr * cr) continue;
    // The rays in the mesh frame, side by side (mayHitMask tests them together).
    const int begin = ray_begin_[s], n = ray_begin_[s + 1] - begin;
    double dx[kMaxRays], dy[kMaxRays], dz[kMaxRays];
    for (int k = 0; k < n; ++k) {
      const Vector3d dm = Ut * ray_dirs_[static_cast<size_t>(begin + k)];
      dx[k] = dm.x();
      dy[k] = dm.y();
      dz[k] = dm.z();
    }
    // As castRays, each ray starting from the triangle it hit last (ray_hint_: per ray, the
    // obstacle and triangle; the same readings, a shorter traversal from cycle to cycle).
    int nearest = -1;
    auto cast = [&](int k) {
      const double reach_now = std::min(best_[s], sensor_range_[s]);
      auto& [hint_obstacle, hint] = ray_hint_[static_cast<size_t>(begin + k)];
      if (hint_obstacle != oi) hint = -1;
      hint_obstacle = oi;
      const double t = mesh.rayCast(ol, Vector3d(dx[k], dy[k], dz[k]), reach_now, hint);
      if (t < best_[s] && t <= reach_now) {
        best_[s] = t;
        best_obstacle_[s] = oi;
        nearest = begin + k;
      }
    };
    // The ray that gave the sensor's nearest hit on this mesh last is cast first: the reading is
    // the minimum over the rays (ties keep the same obstacle), so the order changes nothing, but
    // the others then run with the shorter reach, and most of them can no longer reach the mesh's
    // box (rayCast's first step, for all of them at once).
    const int led = seen && lead.ray >= begin && lead.ray < begin + n ? lead.ray - begin : -1;
    std::uint32_t may = 0;
    if (led >= 0) {
      cast(led);
      may = mesh.mayHitMask(ol, dx, dy, dz, n, std::min(best_[s], sensor_range_[s])) & ~(1u << led);
    } else {
      // The sensor did not see the mesh last time: which rays can reach the box at all (none,
      // nothing to cast), then the hierarchy (no triangle in the sphere, no ray), then the first
      // ray that can, and the others with what it left.
      may = mesh.mayHitMask(ol, dx, dy, dz, n, reach);
      if (may == 0) {
        if (lead.obstacle == oi) lead.seen = false;
        continue;
      }
      if (!seen && !mesh.nearSphere(cc, cr)) continue;
      const int first = __builtin_ctz(may);
      cast(first);
      may &= ~(1u << first);
      if (may != 0 && nearest >= 0) may &= mesh.mayHitMask(ol, dx, dy, dz, n, std::min(best_[s], sensor_range_[s]));
    }
    for (; may != 0; may &= may - 1) cast(__builtin_ctz(may));
    if (nearest >= 0) {
      lead = {oi, nearest, true};
    } else if (lead.obstacle == oi) {
      lead.seen = false;
    }
  }
}

void ProximitySimulator::castRound(int s_begin, int s_end, const Obstacle& ob, int oi) {
  // Sphere: the segment [position, position]; capsule: [position, end].
  const Vector3d a = ob.position, ab = ob.type == ShapeType::Capsule ? Vector3d(ob.end - ob.position) : Vector3d::Zero();
  const double len2 = ab.squaredNorm(), inv_len2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
  auto axisDistance2 = [&](const Vector3d& x) {
    const double t = std::clamp((x - a).dot(ab) * inv_len2, 0.0, 1.0);
    return (a + t * ab - x).squaredNorm();
  };
  Vector3d centre;
  double orad = 0.0;
  boundingSphere(ob, 0.0, centre, orad);
  for (int si = s_begin; si < s_end; ++si) {
    const size_t s = static_cast<size_t>(link_sensors_[static_cast<size_t>(si)]);
    double& best = best_[s];
    const double reach = std::min(best, sensor_range_[s]);
    if (!(reach > 0.0)) continue;
    const double lim = cone_radius_[s] + ob.radius;
    if (axisDistance2(cone_centre_[s]) > lim * lim) continue;
    const Vector3d& origin = sensor_pos_[s];
    // The bounding sphere outside the cone: its angle to the axis exceeds the half angle h plus
    // the sphere's angular radius b, i.e. v . axis < |v| cos(h + b) = cos h sqrt(|v|^2 - r^2) -
    // sin h r (h < pi/2 by validation, b < pi/2). An origin inside the sphere is not tested.
    const Vector3d v = centre - origin;
    const double dist2 = v.squaredNorm();
    if (dist2 > orad * orad &&
        v.dot(sensor_axis_[s]) < cone_cos_[s] * std::sqrt(dist2 - orad * orad) - cone_sin_[s] * orad)
      continue;
    const double sd = std::sqrt(axisDistance2(origin)) - ob.radius;
    if (sd > reach) continue;
    if (sd <= 0.0) {
      best = 0.0;
      best_obstacle_[s] = oi;
      continue;
    }
    castRays(s, oi, [&](const Vector3d& d, double reach_now) {
      return rayCastFromOutside(ob, origin, d, reach_now, 0.0);
    });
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
                        double ignore_beyond, const SceneIndex* index, std::vector<int>* buffer) {
  const bool indexed = index != nullptr && buffer != nullptr && index->size() == static_cast<int>(scene.obstacles.size());
  if (indexed && buffer->size() < scene.obstacles.size()) buffer->resize(scene.obstacles.size());  // once per scene size
  // With an index: only the obstacles whose boxes come within rho of a capsule, rho growing from
  // 0.5 m (x4) until the best clearance found is within rho (an obstacle not visited is farther
  // than rho) or rho passes ignore_beyond. Per link the candidates come in scene order, so the
  // minimum and its pair are the loop's (tested against it).
  double rho = indexed ? std::min(ignore_beyond, 0.5) : kNoHit;
  for (;;) {
    double best = ignore_beyond;
    int best_link = -1, best_obstacle = -1;
    bool every_obstacle = true;  // every link's candidates were the whole scene: the loop itself
    for (int l = 0; l < model.numLinks(); ++l) {
      if (model.coordinatesMovingLink(l) == 0) continue;
      Vector3d a, b;
      double r = 0.0;
      if (!linkCapsule(model, data, l, a, b, r)) continue;
      const Vector3d mid = 0.5 * (a + b);
      const double half = 0.5 * (b - a).norm() + r;
      const size_t n = indexed ? static_cast<size_t>(index->query(a, b, rho + r, *buffer)) : scene.obstacles.size();
      every_obstacle = every_obstacle && n == scene.obstacles.size();
      for (size_t k = 0; k < n; ++k) {
        const size_t o = indexed ? static_cast<size_t>((*buffer)[k]) : k;
        const Obstacle& ob = scene.obstacles[o];
        if (ob.type != ShapeType::Plane) {
          // Cheap lower bound first: the exact box distance is an iterative search.
          Vector3d oc;
          double orad = 0.0;
          boundingSphere(ob, time, oc, orad);
          if ((oc - mid).norm() - orad - half >= best) continue;
        }
        double d = 0.0;
        if (ob.type == ShapeType::Mesh) {  // through the hierarchy, cut off at the best so far
          const Eigen::Matrix3d Rt = ob.rotation.transpose();
          const Vector3d shift = ob.position + time * ob.velocity;
          d = ob.mesh->segmentDistance(Rt * (a - shift), Rt * (b - shift), std::max(0.0, best + r)) - r;
        } else {
          d = segmentSignedDistance(ob, a, b, time) - r;
        }
        if (d < best) {
          best = d;
          best_link = l;
          best_obstacle = static_cast<int>(o);
        }
      }
    }
    if (!indexed || every_obstacle || best <= rho || rho >= ignore_beyond) {
      if (link) *link = best_link;
      if (obstacle) *obstacle = best_obstacle;
      return best;
    }
    rho = std::min(ignore_beyond, 4.0 * rho);
  }
}

}  // namespace teleomap::sim

#include "teleomap/human/synthetic_motion.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "teleomap/core/error.hpp"
#include "teleomap/human/arm_decomposition.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace teleomap::human {

namespace {

constexpr double kDeg = M_PI / 180.0;

void requirePositive(double v, const char* what) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw InputError(fmt::format("synthetic motion: {} must be positive and finite, got {}", what, v));
  }
}
void requireFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw InputError(fmt::format("synthetic motion: {} must be finite", what));
}

/// A piecewise timeline of minimum-jerk moves between key values, with holds.
struct Segment {
  double duration;  // [s]
  int from, to;     // key indices
};

struct ArmModel {
  kinematics::Model model;
  kinematics::Data data;
  ArmAngles lower, upper;
  ArmLengths lengths;
  int palm = -1;
  explicit ArmModel(double stature) : model(loadHumanArm(stature)), data(model) {
    lower = model.lowerLimits();
    upper = model.upperLimits();
    palm = model.linkIndex("palm");
    kinematics::forwardKinematics(model, data, ArmAngles::Zero());
    const auto pos = [&](const char* link) { return data.link_pose[static_cast<size_t>(model.linkIndex(link))].p; };
    lengths.upper_arm = pos("elbow_link").norm();
    lengths.forearm = (pos("wrist_link") - pos("elbow_link")).norm();
    lengths.palm = (pos("palm") - pos("wrist_link")).norm();
  }
  Eigen::Vector3d palmAt(const ArmAngles& q) {
    kinematics::forwardKinematics(model, data, q);
    return data.link_pose[static_cast<size_t>(palm)].p;
  }
};

int frameCount(double total, double rate) {
  const double n = std::floor(total * rate + 1e-9);
  if (n > 1e7) throw InputError("synthetic motion: more than 10 million frames; lower the rate or durations");
  return static_cast<int>(n) + 1;
}

/// Sample a path of keys (values of type T) joined by minimum-jerk moves, holds at both ends.
template <class T>
std::vector<T> sampleKeys(const std::vector<T>& keys, double hold, double move, double rate,
                          std::vector<double>& time) {
  const double total = 2.0 * hold + move * static_cast<double>(keys.size() - 1);
  const int n = frameCount(total, rate);
  std::vector<T> out;
  out.reserve(static_cast<size_t>(n));
  time.clear();
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate;
    time.push_back(t);
    const double tm = std::clamp(t - hold, 0.0, move * static_cast<double>(keys.size() - 1));
    size_t k = static_cast<size_t>(std::floor(tm / move));
    if (k >= keys.size() - 1) k = keys.size() - 2;
    const double s = minimumJerk((tm - move * static_cast<double>(k)) / move);
    out.push_back(keys[k] + s * (keys[k + 1] - keys[k]));
  }
  return out;
}

MotionClip rollMotion(const std::string& name, const SyntheticOptions& o, double yaw) {
  requirePositive(o.roll_duration, "roll_duration");
  requireFinite(o.roll_end, "roll_end");
  requireFinite(o.elbow, "elbow");
  ArmModel arm(o.stature);
  ArmAngles start = ArmAngles::Zero();
  start[1] = yaw;
  start[3] = o.elbow;
  ArmAngles end = start;
  end[2] = o.roll_end;
  std::vector<ArmAngles> keys{start};
  for (int c = 0; c < o.cycles; ++c) {
    keys.push_back(end);
    if (o.roll_back) keys.push_back(start);
  }
  MotionClip clip;
  clip.name = name;
  clip.source = "builtin:" + name;
  clip.rate = o.rate;
  clip.q = sampleKeys(keys, o.hold, o.roll_duration, o.rate, clip.time);
  for (const ArmAngles& q : clip.q) clip.reference_hand.push_back(arm.palmAt(q));
  return clip;
}

MotionClip kiteMotion(const SyntheticOptions& o) {
  requirePositive(o.kite_edge_duration, "kite_edge_duration");
  requireFinite(o.swivel, "swivel");
  ArmModel arm(o.stature);
  std::vector<Eigen::Vector3d> corners = kiteCorners(o);
  std::vector<Eigen::Vector3d> keys{corners[0]};
  for (int c = 0; c < o.cycles; ++c) keys.insert(keys.end(), corners.begin() + 1, corners.end());
  MotionClip clip;
  clip.name = "kite";
  clip.source = "builtin:kite";
  clip.rate = o.rate;
  clip.reference_hand = sampleKeys(keys, o.hold, o.kite_edge_duration, o.rate, clip.time);
  clip.q.reserve(clip.reference_hand.size());
  for (size_t i = 0; i < clip.reference_hand.size(); ++i) {
    const Eigen::Vector3d& p = clip.reference_hand[i];
    const ArmAngles* prev = clip.q.empty() ? nullptr : &clip.q.back();
    auto q = palmPositionIk(p, arm.lengths, o.swivel, prev, arm.lower, arm.upper);
    if (!q) {
      throw InputError(fmt::format("synthetic motion kite: the point ({:.3f}, {:.3f}, {:.3f}) m is out of "
                                   "the arm's reach (stature {} m)", p.x(), p.y(), p.z(), o.stature));
    }
    for (int k = 0; k < kArmJoints; ++k) {
      if ((*q)[k] < arm.lower[k] - 1e-9 || (*q)[k] > arm.upper[k] + 1e-9) {
        throw InputError(fmt::format(
            "synthetic motion kite: at ({:.3f}, {:.3f}, {:.3f}) m q{} = {:.1f} deg is outside its "
            "limits [{:.1f}, {:.1f}] deg; move the kite or change the swivel",
            p.x(), p.y(), p.z(), k + 1, (*q)[k] / kDeg, arm.lower[k] / kDeg, arm.upper[k] / kDeg));
      }
    }
    clip.q.push_back(*q);
  }
  return clip;
}

}  // namespace

double minimumJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

std::vector<std::string> syntheticMotionNames() { return {"kite", "lucky_cat", "still", "wrist_wrestling"}; }

std::vector<Eigen::Vector3d> kiteCorners(const SyntheticOptions& o) {
  requireFinite(o.kite_distance, "kite_distance");
  requireFinite(o.kite_center_y, "kite_center_y");
  requireFinite(o.kite_center_z, "kite_center_z");
  requirePositive(o.kite_width, "kite_width");
  requirePositive(o.kite_top, "kite_top");
  requirePositive(o.kite_bottom, "kite_bottom");
  const double x = o.kite_distance, y = o.kite_center_y, z = o.kite_center_z;
  // Drawing order as the operator sees it: top, left (+y), bottom, right, back to the top.
  return {{x, y, z + o.kite_top}, {x, y + 0.5 * o.kite_width, z}, {x, y, z - o.kite_bottom},
          {x, y - 0.5 * o.kite_width, z}, {x, y, z + o.kite_top}};
}

std::vector<Eigen::Vector3d> kitePath(const SyntheticOptions& o, int per_edge) {
  if (per_edge < 1) throw InputError("kitePath: per_edge must be at least 1");
  const auto c = kiteCorners(o);
  std::vector<Eigen::Vector3d> path;
  for (size_t e = 0; e + 1 < c.size(); ++e) {
    for (int i = 0; i < per_edge; ++i) {
      const double s = static_cast<double>(i) / per_edge;
      path.push_back(c[e] + s * (c[e + 1] - c[e]));
    }
  }
  path.push_back(c.back());
  return path;
}

MotionClip makeSyntheticMotion(const std::string& name, const SyntheticOptions& o) {
  requirePositive(o.rate, "rate");
  if (!std::isfinite(o.hold) || o.hold < 0.0) throw InputError("synthetic motion: hold must be >= 0");
  if (o.cycles < 1 || o.cycles > 1000) throw InputError("synthetic motion: cycles must be in [1, 1000]");
  if (name == "wrist_wrestling") return rollMotion(name, o, 0.0);
  if (name == "lucky_cat") {
    requireFinite(o.lucky_cat_yaw, "lucky_cat_yaw");
    return rollMotion(name, o, o.lucky_cat_yaw);
  }
  if (name == "kite") return kiteMotion(o);
  if (name == "still") {
    ArmModel arm(o.stature);
    MotionClip clip;
    clip.name = name;
    clip.source = "builtin:still";
    clip.rate = o.rate;
    const int n = frameCount(std::max(2.0 * o.hold, 1.0), o.rate);
    for (int i = 0; i < n; ++i) {
      clip.time.push_back(static_cast<double>(i) / o.rate);
      clip.q.push_back(ArmAngles::Zero());
      clip.reference_hand.push_back(arm.palmAt(ArmAngles::Zero()));
    }
    return clip;
  }
  std::string known;
  for (const auto& n : syntheticMotionNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown synthetic motion '" + name + "' (built-in: " + known + ")");
}

}  // namespace teleomap::human

#include "teleomap/io/skeleton_animation.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "teleomap/core/error.hpp"
#include "teleomap/human/arm_decomposition.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/model.hpp"

namespace teleomap::io {

namespace {

/// Lower case, without a namespace prefix ("mixamorig:") and without ' ', '_', '.', '-'.
std::string normalizeName(const std::string& name) {
  const size_t colon = name.rfind(':');
  const std::string base = colon == std::string::npos ? name : name.substr(colon + 1);
  std::string out;
  for (char ch : base) {
    if (ch == ' ' || ch == '_' || ch == '.' || ch == '-') continue;
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
  }
  return out;
}

/// Common naming conventions of the four arm joints; "S" = Right/Left, "s" = r/l.
const std::vector<std::array<const char*, 4>> kConventions = {
    {"Sshoulder", "Sarm", "Sforearm", "Shand"},                      // CMU, Mixamo, HumanIK, Kinect
    {"claviclesx", "upperarmsx", "lowerarmsx", "handsx"},            // Unreal/Unity: clavicle_r (x = suffix)
    {"sxclavicle", "sxupperarm", "sxforearm", "sxhand"},             // R_Clavicle, R_UpperArm ...
    {"sxclavicle", "sxupperarm", "sxlowerarm", "sxhand"},
    {"bip01sxclavicle", "bip01sxupperarm", "bip01sxforearm", "bip01sxhand"},  // 3ds Max Biped
    {"sxcollar", "sxshldr", "sxforearm", "sxhand"},                  // Poser/Daz rCollar, rShldr
    {"Scollar", "Supperarm", "Sforearm", "Shand"},
    {"Scollar", "Sshoulder", "Selbow", "Swrist"},                     // older BVH exports
    {"sxcollar", "sxshoulder", "sxelbow", "sxwrist"},                // SMPL R_Collar, R_Shoulder ...
    {"shoulders", "upperarms", "lowerarms", "hands"},                // ShoulderR? (s = suffix)
};

std::string instantiate(const char* pattern, bool left) {
  // "S" -> right/left, "sx" -> r/l (single letter side), trailing lone "s" -> r/l.
  std::string p = pattern, out;
  const std::string side_word = left ? "left" : "right";
  const char side_letter = left ? 'l' : 'r';
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i] == 'S') {
      out += side_word;
    } else if (p[i] == 's' && i + 1 < p.size() && p[i + 1] == 'x') {
      out.push_back(side_letter);
      ++i;
    } else if (p[i] == 's' && i + 1 == p.size()) {
      out.push_back(side_letter);
    } else {
      out.push_back(p[i]);
    }
  }
  return out;
}

/// A bone's model-equivalent frame in the rest pose (shoulder-frame coordinates): x along the
/// bone, z as close to `z_hint` as the bone allows, or to `z_fallback` when the bone points
/// (nearly) along the hint.
Eigen::Matrix3d restFrame(const Eigen::Vector3d& x_dir, const Eigen::Vector3d& z_hint,
                          const Eigen::Vector3d& z_fallback) {
  const Eigen::Vector3d x = x_dir.normalized();
  Eigen::Vector3d z = z_hint - z_hint.dot(x) * x;
  if (z.norm() < 0.3) z = z_fallback - z_fallback.dot(x) * x;
  z.normalize();
  Eigen::Matrix3d f;
  f.col(0) = x;
  f.col(1) = z.cross(x);
  f.col(2) = z;
  return f;
}

}  // namespace

int SkeletonAnimation::jointIndex(const std::string& name) const {
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

void globalPose(const SkeletonAnimation& anim, int frame, std::vector<Eigen::Quaterniond>& rotation,
                std::vector<Eigen::Vector3d>& position) {
  const size_t nj = anim.joints.size();
  rotation.resize(nj);
  position.resize(nj);
  const size_t base = frame < 0 ? 0 : static_cast<size_t>(frame) * nj;
  for (size_t j = 0; j < nj; ++j) {
    const SkeletonJoint& jt = anim.joints[j];
    const Eigen::Quaterniond& r = frame < 0 ? jt.rest_rotation : anim.rotation[base + j];
    const Eigen::Vector3d& p = frame < 0 ? jt.rest_translation : anim.translation[base + j];
    if (jt.parent < 0) {
      rotation[j] = r;
      position[j] = p;
    } else {
      const size_t pa = static_cast<size_t>(jt.parent);
      rotation[j] = rotation[pa] * r;
      position[j] = position[pa] + rotation[pa] * p;
    }
  }
}

std::array<int, 4> findArmJoints(const SkeletonAnimation& anim, bool left, const std::array<std::string, 4>& names) {
  std::array<int, 4> idx{-1, -1, -1, -1};
  const bool given = std::any_of(names.begin(), names.end(), [](const std::string& s) { return !s.empty(); });
  static const char* kRole[4] = {"shoulder (clavicle)", "upper arm", "forearm", "hand"};
  if (given) {
    std::string missing;
    for (int k = 0; k < 4; ++k) {
      if (names[static_cast<size_t>(k)].empty()) {
        throw InputError(fmt::format("{}: give all four joint names (shoulder, upper arm, forearm, hand); the {} is empty",
                                     anim.source, kRole[k]));
      }
      idx[static_cast<size_t>(k)] = anim.jointIndex(names[static_cast<size_t>(k)]);
      if (idx[static_cast<size_t>(k)] < 0) missing += fmt::format(" {} '{}'", kRole[k], names[static_cast<size_t>(k)]);
    }
    if (!missing.empty()) throw InputError(anim.source + ": the skeleton has no joint named:" + missing);
  } else {
    std::vector<std::string> norm;
    for (const auto& j : anim.joints) norm.push_back(j.end_site ? std::string() : normalizeName(j.name));
    bool found = false;
    for (const auto& conv : kConventions) {
      std::array<int, 4> cand{-1, -1, -1, -1};
      for (int k = 0; k < 4; ++k) {
        const std::string want = instantiate(conv[static_cast<size_t>(k)], left);
        for (size_t j = 0; j < norm.size(); ++j) {
          if (norm[j] == want) {
            cand[static_cast<size_t>(k)] = static_cast<int>(j);
            break;
          }
        }
      }
      if (std::all_of(cand.begin(), cand.end(), [](int i) { return i >= 0; })) {
        idx = cand;
        found = true;
        break;
      }
    }
    if (!found) {
      throw InputError(fmt::format(
          "{}: cannot find the {} arm's joints (shoulder, upper arm, forearm, hand) under any common naming "
          "(e.g. {}Shoulder/{}Arm/{}ForeArm/{}Hand); name them with --joints", anim.source, left ? "left" : "right",
          left ? "Left" : "Right", left ? "Left" : "Right", left ? "Left" : "Right", left ? "Left" : "Right"));
    }
  }
  // They must form a chain: each is below the previous one.
  for (int k = 1; k < 4; ++k) {
    int j = idx[static_cast<size_t>(k)];
    while (j >= 0 && j != idx[static_cast<size_t>(k - 1)]) j = anim.joints[static_cast<size_t>(j)].parent;
    if (j < 0) {
      throw InputError(fmt::format("{}: joint '{}' ({}) is not below '{}' ({})", anim.source,
                                   anim.joints[static_cast<size_t>(idx[static_cast<size_t>(k)])].name, kRole[k],
                                   anim.joints[static_cast<size_t>(idx[static_cast<size_t>(k - 1)])].name, kRole[k - 1]));
    }
  }
  return idx;
}

human::MotionClip extractArmMotion(const SkeletonAnimation& anim, const human::MotionLoadOptions& o,
                                   ExtractionReport* report) {
  if (anim.frames() < 1) throw InputError(anim.source + ": the animation has no frames");
  const size_t nj = anim.joints.size();
  if (anim.rotation.size() != nj * anim.time.size() || anim.translation.size() != nj * anim.time.size()) {
    throw InputError(anim.source + ": inconsistent animation data");
  }
  ExtractionReport rep;
  rep.joints = findArmJoints(anim, o.left_arm, o.joint_names);
  const size_t sh = static_cast<size_t>(rep.joints[0]), ua = static_cast<size_t>(rep.joints[1]),
               fa = static_cast<size_t>(rep.joints[2]), hd = static_cast<size_t>(rep.joints[3]);
  rep.body = anim.joints[sh].parent >= 0 ? anim.joints[sh].parent : static_cast<int>(sh);
  const size_t body = static_cast<size_t>(rep.body);
  // The hand's direction: a finger-like child, else its first child (BVH End Site included).
  {
    int first = -1, finger = -1;
    for (size_t j = 0; j < nj; ++j) {
      if (anim.joints[j].parent != static_cast<int>(hd)) continue;
      if (first < 0) first = static_cast<int>(j);
      const std::string nm = normalizeName(anim.joints[j].name);
      const bool fingery = nm.find("middle") != std::string::npos || nm.find("index") != std::string::npos ||
                           nm.find("finger") != std::string::npos;
      if (finger < 0 && fingery && nm.find("thumb") == std::string::npos) finger = static_cast<int>(j);
    }
    rep.hand_end = finger >= 0 ? finger : first;
  }
  std::vector<Eigen::Quaterniond> rr, gr;
  std::vector<Eigen::Vector3d> rp, gp;
  globalPose(anim, -1, rr, rp);
  // A finger base may sit on the wrist (CMU RightFingerBase, offset 0): go down to the first
  // joint away from it.
  const double scale = std::max(1e-6, (rp[hd] - rp[fa]).norm());
  for (int guard = 0; rep.hand_end >= 0 && guard < 100; ++guard) {
    if ((rp[static_cast<size_t>(rep.hand_end)] - rp[hd]).norm() > 1e-6 * scale) break;
    int next = -1;
    for (size_t j = 0; j < nj && next < 0; ++j) {
      if (anim.joints[j].parent == rep.hand_end) next = static_cast<int>(j);
    }
    rep.hand_end = next;
  }

  // The shoulder frame in the rest pose: up = file +Y; left = from this arm's upper-arm joint to
  // the other one's (or away from the arm); forward = left x up.
  const Eigen::Vector3d up(0, 1, 0);
  Eigen::Vector3d left_dir;
  int other = -1;
  try {
    other = findArmJoints(anim, !o.left_arm, {})[1];
  } catch (const InputError&) {
    other = -1;
  }
  if (other >= 0) {
    left_dir = rp[static_cast<size_t>(other)] - rp[ua];
    if (o.left_arm) left_dir = -left_dir;
  } else {
    left_dir = rp[body] - rp[ua];
    if (o.left_arm) left_dir = -left_dir;
  }
  left_dir -= left_dir.dot(up) * up;
  if (left_dir.norm() < 1e-9 * std::max(1.0, rp[ua].norm())) {
    throw InputError(anim.source + ": cannot tell left from right in the rest pose (the shoulders coincide)");
  }
  left_dir.normalize();
  Eigen::Matrix3d b_rest;
  b_rest.col(0) = left_dir.cross(up);
  b_rest.col(1) = left_dir;
  b_rest.col(2) = up;
  const Eigen::Matrix3d mirror = o.left_arm ? Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix()
                                            : Eigen::Matrix3d::Identity();
  auto toBodyRest = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d { return mirror * b_rest.transpose() * v; };
  auto bone = [&](const std::vector<Eigen::Vector3d>& p, size_t a, size_t b, const char* what) {
    const Eigen::Vector3d d = p[b] - p[a];
    if (!(d.norm() > 1e-9)) {
      throw InputError(fmt::format("{}: the {} bone ('{}' to '{}') has zero length", anim.source, what,
                                   anim.joints[a].name, anim.joints[b].name));
    }
    return d;
  };
  // Rest-pose assumptions (docs/motion-sources.md): the elbow pit faces forward, as in the
  // anatomical position and in a T-pose reached by abduction (so positive elbow flexion moves the
  // forearm forward); the palm faces down in a T-pose (back of the hand up), or towards the thigh
  // when the arm hangs.
  const Eigen::Vector3d fwd(1, 0, 0), upb(0, 0, 1), outward(0, -1, 0);
  const Eigen::Matrix3d f_ua_rest = restFrame(toBodyRest(bone(rp, ua, fa, "upper-arm")), fwd, upb);
  const Eigen::Matrix3d f_hd_rest =
      restFrame(rep.hand_end >= 0 && (rp[static_cast<size_t>(rep.hand_end)] - rp[hd]).norm() > 1e-9
                    ? toBodyRest(rp[static_cast<size_t>(rep.hand_end)] - rp[hd])
                    : toBodyRest(bone(rp, fa, hd, "forearm")),
                upb, outward);

  if (!std::isfinite(o.stature) || o.stature < 1.0 || o.stature > 2.5) {
    throw InputError(fmt::format("stature {} m is outside [1.0, 2.5] m", o.stature));
  }
  // The joint limits do not depend on the stature: read them once (also keeps fuzzing fast).
  static const std::pair<human::ArmAngles, human::ArmAngles> kLimits = [] {
    const kinematics::Model m = human::loadHumanArm();
    return std::make_pair(human::ArmAngles(m.lowerLimits()), human::ArmAngles(m.upperLimits()));
  }();
  const human::ArmAngles& lo = kLimits.first;
  const human::ArmAngles& hi = kLimits.second;
  const double l1 = human::SegmentRatios::upper_arm * o.stature, l2 = human::SegmentRatios::forearm * o.stature,
               lp = 0.5 * human::SegmentRatios::hand * o.stature;

  human::MotionClip clip;
  clip.source = anim.source;
  clip.name = std::filesystem::path(anim.source).stem().string();
  const double dt = o.frame_rate_override > 0 ? 1.0 / o.frame_rate_override : 0.0;
  clip.rate = o.frame_rate_override > 0 ? o.frame_rate_override : anim.rate;
  const int n = anim.frames();
  clip.time.reserve(static_cast<size_t>(n));
  clip.q.reserve(static_cast<size_t>(n));
  clip.reference_hand.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    globalPose(anim, i, gr, gp);
    // Body frame now; rotations relative to the rest pose, in (mirrored) body coordinates.
    const Eigen::Matrix3d b = (gr[body] * rr[body].conjugate()).toRotationMatrix() * b_rest;
    const Eigen::Matrix3d to_body = mirror * b.transpose();
    auto relative = [&](size_t j) -> Eigen::Matrix3d {
      return to_body * (gr[j] * rr[j].conjugate()).toRotationMatrix() * b_rest * mirror;
    };
    human::ArmSegments seg;
    seg.upper_arm = to_body * (gp[fa] - gp[ua]);
    seg.forearm = to_body * (gp[hd] - gp[fa]);
    if (!seg.upper_arm.allFinite() || !seg.forearm.allFinite() || seg.upper_arm.norm() < 1e-12 ||
        seg.forearm.norm() < 1e-12) {
      throw InputError(fmt::format("{}: frame {}: degenerate arm (zero or non-finite bone)", anim.source, i));
    }
    seg.upper_arm_frame = relative(ua) * f_ua_rest;
    Eigen::Matrix3d hand = relative(hd) * f_hd_rest;
    if (rep.hand_end >= 0) {
      // x exactly towards the hand's end point (through any finger-base joints), the roll from
      // the hand bone.
      const Eigen::Vector3d x = to_body * (gp[static_cast<size_t>(rep.hand_end)] - gp[hd]);
      if (x.norm() > 1e-12 && x.allFinite()) {
        const Eigen::Vector3d xn = x.normalized();
        Eigen::Vector3d z = hand.col(2) - hand.col(2).dot(xn) * xn;
        if (z.norm() < 1e-6) z = hand.col(1).cross(xn);
        z.normalize();
        hand.col(0) = xn;
        hand.col(1) = z.cross(xn);
        hand.col(2) = z;
      }
    }
    seg.hand_frame = hand;
    human::DecompositionInfo info;
    const human::ArmAngles* prev = clip.q.empty() ? nullptr : &clip.q.back();
    const human::ArmAngles q = human::decomposeArm(seg, prev, lo, hi, {}, &info);
    rep.gimbal_frames += info.gimbal;
    rep.straight_elbow_frames += info.straight_elbow;
    clip.q.push_back(q);
    clip.time.push_back(o.frame_rate_override > 0 ? static_cast<double>(i) * dt : anim.time[static_cast<size_t>(i)]);
    clip.reference_hand.push_back(l1 * seg.upper_arm.normalized() + l2 * seg.forearm.normalized() +
                                  lp * seg.hand_frame->col(0));
  }
  if (report) *report = rep;
  return clip;
}

}  // namespace teleomap::io

#include "teleomap/io/skeleton_overlay.hpp"

#include <cmath>

#include "teleomap/human/human_arm.hpp"

namespace teleomap::io {

void attachSkeletonPoints(const SkeletonAnimation& anim, const ExtractionReport& rep, const MotionLoadOptions& o,
                          int thumb_tip, int index_tip, human::MotionClip& clip) {
  std::vector<std::pair<std::string, int>> pts = {{"torso", rep.body},
                                                  {"clavicle", rep.joints[0]},
                                                  {"shoulder", rep.joints[1]},
                                                  {"elbow", rep.joints[2]},
                                                  {"wrist", rep.joints[3]}};
  if (rep.hand_end >= 0) pts.emplace_back("hand_end", rep.hand_end);
  if (thumb_tip >= 0) pts.emplace_back("thumb_tip", thumb_tip);
  if (index_tip >= 0) pts.emplace_back("index_tip", index_tip);
  try {
    pts.emplace_back("other_shoulder", findArmJoints(anim, !o.left_arm, {})[1]);
  } catch (const std::exception&) {
    // A one-armed rig: nothing to draw there.
  }
  const int n = anim.frames();
  const size_t ua = static_cast<size_t>(rep.joints[1]), fa = static_cast<size_t>(rep.joints[2]),
               hd = static_cast<size_t>(rep.joints[3]), body = static_cast<size_t>(rep.body);
  std::vector<Eigen::Quaterniond> gr;
  std::vector<Eigen::Vector3d> gp;
  globalPose(anim, 0, gr, gp);
  const double skeleton_arm = (gp[fa] - gp[ua]).norm() + (gp[hd] - gp[fa]).norm();
  const double model_arm = (human::SegmentRatios::upper_arm + human::SegmentRatios::forearm) * o.stature;
  const double scale = skeleton_arm > 0 ? model_arm / skeleton_arm : 1.0;
  const Eigen::Matrix3d mirror = o.left_arm ? Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix()
                                            : Eigen::Matrix3d::Identity();
  // The extraction's torso frame B = (S R_body S) L in the (reflected) file, S the reflection
  // (identity unless mirrored): a file vector v is mirror B^T S v = mirror L^T S R_body^T v.
  const Eigen::Matrix3d pre = mirror * rep.torso_offset.transpose() * rep.reflection;
  clip.skeleton_names.clear();
  for (const auto& p : pts) clip.skeleton_names.push_back(p.first);
  clip.skeleton.assign(static_cast<size_t>(n), {});
  for (int i = 0; i < n; ++i) {
    globalPose(anim, i, gr, gp);
    const Eigen::Matrix3d to_body = pre * gr[body].toRotationMatrix().transpose();
    auto& out = clip.skeleton[static_cast<size_t>(i)];
    out.reserve(pts.size());
    for (const auto& p : pts) out.push_back(scale * (to_body * (gp[static_cast<size_t>(p.second)] - gp[ua])));
  }
}

}  // namespace teleomap::io

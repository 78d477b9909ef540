#pragma once
// The general check of an import: the human model's FK of the extracted angles, rotated into the
// file's world by the importer's torso frame, points where the skeleton's own upper arm, forearm
// and hand point, on every frame. Shared by the real-clip and the re-rigged-clip tests.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "teleomap/human/human_arm.hpp"
#include "teleomap/human/motion_clip.hpp"
#include "teleomap/io/skeleton_animation.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace teleomap::test {

struct DirectionErrors {
  std::array<double, 3> worst{0, 0, 0};  // [rad] upper arm, forearm, hand
  std::array<int, 3> worst_frame{-1, -1, -1};
  double torso_up_error = 0;   // [rad] worst angle between the torso frame's z and the world up
};

inline DirectionErrors skeletonDirectionErrors(const io::SkeletonAnimation& anim, const human::MotionClip& clip,
                                               const io::ExtractionReport& rep, bool left_arm) {
  static const kinematics::Model model = human::loadHumanArm();
  kinematics::Data data(model);
  const int il[4] = {0, model.linkIndex("elbow_link"), model.linkIndex("wrist_link"), model.linkIndex("palm")};
  const Eigen::Matrix3d mirror = left_arm ? Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix()
                                          : Eigen::Matrix3d::Identity();
  const size_t pts[4] = {static_cast<size_t>(rep.joints[1]), static_cast<size_t>(rep.joints[2]),
                         static_cast<size_t>(rep.joints[3]), static_cast<size_t>(rep.hand_end)};
  std::vector<Eigen::Quaterniond> gr;
  std::vector<Eigen::Vector3d> gp;
  DirectionErrors e;
  for (int i = 0; i < anim.frames(); ++i) {
    io::globalPose(anim, i, gr, gp);
    // (For a mirrored file the importer worked in the reflected world S p, S R S.)
    const Eigen::Matrix3d& refl = rep.reflection;
    const Eigen::Matrix3d b = refl * (refl * gr[static_cast<size_t>(rep.body)].toRotationMatrix() * refl) * rep.torso_offset;
    e.torso_up_error = std::max(e.torso_up_error, std::acos(std::clamp(b.col(2).dot(rep.up), -1.0, 1.0)));
    kinematics::forwardKinematics(model, data, clip.q[static_cast<size_t>(i)]);
    for (int s = 0; s < 3; ++s) {
      if (s == 2 && rep.hand_end < 0) continue;
      const Eigen::Vector3d clip_dir = (gp[pts[s + 1]] - gp[pts[s]]).normalized();
      const Eigen::Vector3d model_dir =
          b * mirror *
          (data.link_pose[static_cast<size_t>(il[s + 1])].p - data.link_pose[static_cast<size_t>(il[s])].p).normalized();
      const double err = std::acos(std::clamp(clip_dir.dot(model_dir), -1.0, 1.0));
      if (err > e.worst[static_cast<size_t>(s)]) {
        e.worst[static_cast<size_t>(s)] = err;
        e.worst_frame[static_cast<size_t>(s)] = i;
      }
    }
  }
  return e;
}

}  // namespace teleomap::test

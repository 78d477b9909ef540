// The recording's skeleton as the report overlays it on the model arm (io/skeleton_overlay.hpp):
// on the shipped CMU clips (both arms) the model arm driven by the decomposed angles points where
// the overlaid skeleton does on every frame, and a deliberately wrong import shows up in it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "support/paths.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/io/mocap_import.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace io = teleomap::io;
namespace th = teleomap::human;

namespace {

constexpr double kDeg = M_PI / 180.0;

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

struct Worst {
  double upper = 0, fore = 0;
};

Worst compare(const th::MotionClip& clip, double stature) {
  const auto model = th::loadHumanArm(stature);
  teleomap::kinematics::Data d(model);
  const auto draw = th::drawLinkIndices(model);
  const auto idx = [&](const char* n) {
    for (size_t k = 0; k < clip.skeleton_names.size(); ++k) {
      if (clip.skeleton_names[k] == n) return k;
    }
    ADD_FAILURE() << "no skeleton point " << n;
    return size_t{0};
  };
  const size_t sh = idx("shoulder"), el = idx("elbow"), wr = idx("wrist");
  Worst w;
  for (size_t i = 0; i < clip.size(); ++i) {
    teleomap::kinematics::forwardKinematics(model, d, clip.q[i]);
    const auto& p = clip.skeleton[i];
    EXPECT_LT(p[sh].norm(), 1e-12);  // the upper-arm joint is the origin
    const Eigen::Vector3d m_ua = d.link_pose[static_cast<size_t>(draw[1])].p - d.link_pose[static_cast<size_t>(draw[0])].p;
    const Eigen::Vector3d m_fa = d.link_pose[static_cast<size_t>(draw[2])].p - d.link_pose[static_cast<size_t>(draw[1])].p;
    w.upper = std::max(w.upper, angle(p[el] - p[sh], m_ua));
    w.fore = std::max(w.fore, angle(p[wr] - p[el], m_fa));
  }
  return w;
}

}  // namespace

TEST(SkeletonOverlay, ModelArmCoversTheSkeletonOnEveryFrameOfTheCmuClips) {
  for (const char* file : {"cmu_13_26_direct_traffic_wave.bvh", "cmu_141_16_wave_hello.bvh", "cmu_16_11_walk_veer_left.bvh"}) {
    for (bool left : {false, true}) {
      io::MotionLoadOptions o;
      o.left_arm = left;
      o.stature = 1.6;
      const th::MotionClip clip = io::loadMocapMotion(teleomap::test::testDataDir() + "/mocap/" + file, o);
      ASSERT_EQ(clip.skeleton.size(), clip.size()) << file;
      ASSERT_EQ(clip.skeleton.front().size(), clip.skeleton_names.size());
      const Worst w = compare(clip, o.stature);
      EXPECT_LT(w.upper, 3 * kDeg) << file << (left ? " left" : "");
      EXPECT_LT(w.fore, 3 * kDeg) << file << (left ? " left" : "");
      // Scaled to the model's arm: the skeleton's upper arm + forearm is the model's length.
      const auto& p = clip.skeleton.front();
      const double arm = (p[3] - p[2]).norm() + (p[4] - p[3]).norm();
      EXPECT_NEAR(arm, (th::SegmentRatios::upper_arm + th::SegmentRatios::forearm) * o.stature, 1e-9) << file;
    }
  }
}

TEST(SkeletonOverlay, AWrongImportIsVisible) {
  // Read the right arm's skeleton but the left arm's angles: the overlay must disagree.
  const std::string f = teleomap::test::testDataDir() + "/mocap/cmu_13_26_direct_traffic_wave.bvh";
  th::MotionClip right = io::loadMocapMotion(f);
  io::MotionLoadOptions lo;
  lo.left_arm = true;
  const th::MotionClip left = io::loadMocapMotion(f, lo);
  right.q = left.q;
  const Worst w = compare(right, 1.7);
  EXPECT_GT(w.upper, 20 * kDeg);
}

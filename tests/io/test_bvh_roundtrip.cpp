// (1) angles -> BVH written by us -> our importer -> the same angles; (2) on the real CMU clips,
// the human model's FK of the extracted angles points where the clip's own skeleton points.
#include <gtest/gtest.h>
#include "support/paths.hpp"

#include <filesystem>
#include <fstream>
#include <random>

#include "io/skeleton_checks.hpp"
#include "support/kdl_oracle.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/human/arm_decomposition.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/human/synthetic_motion.hpp"
#include "teleomap/io/skeleton_animation.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"

namespace th = teleomap::human;
namespace ti = teleomap::io;
namespace tk = teleomap::kinematics;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("teleomap_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string mocapDir() { return teleomap::test::testDataDir() + "/mocap"; }
}  // namespace

TEST(BvhRoundTrip, RandomPosesInsideLimitsComeBackWithin1e6Rad) {
  const tk::Model model = th::loadHumanArm();
  std::mt19937_64 rng(teleomap::test::testSeed(21));
  th::MotionClip clip;
  clip.name = "random";
  clip.source = "test";
  clip.rate = 100;
  const int n = teleomap::test::testCount(2000);
  while (static_cast<int>(clip.size()) < n) {
    const th::ArmAngles q = teleomap::test::randomConfiguration(model, rng);
    // Within 3 deg of the gimbal (upper arm straight sideways) the importer deliberately trades
    // exactness for a continuous q1 (DecompositionSettings::gimbal_blend_band): leave those out;
    // SyntheticMotionsIncludingTheLuckyCatGimbal covers them.
    if (std::abs(q[1] - M_PI / 2) < 3.5 * kDeg) continue;
    // Near a straight elbow, q3 comes from the bone roll, which is exact too; keep them.
    clip.time.push_back(static_cast<double>(clip.size()) / clip.rate);
    clip.q.push_back(q);
  }
  const std::string path = tempPath("roundtrip.bvh");
  ti::writeMotionBvh(clip, path);
  // Each frame separately (no continuity help): feed frames one at a time via the skeleton.
  const ti::SkeletonAnimation anim = ti::readBvhFile(path);
  ASSERT_EQ(anim.frames(), n);
  ti::MotionLoadOptions o;
  // Frame by frame, without continuity (unrelated random poses): the angles come back exactly.
  const size_t nj = anim.joints.size();
  double worst = 0;
  for (size_t i = 0; i < clip.size(); ++i) {
    ti::SkeletonAnimation one = anim;
    one.time = {0.0};
    one.rotation.assign(anim.rotation.begin() + static_cast<long>(i * nj), anim.rotation.begin() + static_cast<long>((i + 1) * nj));
    one.translation.assign(anim.translation.begin() + static_cast<long>(i * nj),
                           anim.translation.begin() + static_cast<long>((i + 1) * nj));
    const th::MotionClip b1 = ti::extractArmMotion(one, o);
    for (int k = 0; k < 7; ++k) {
      worst = std::max(worst, std::abs(b1.q[0][k] - clip.q[i][k]));
      EXPECT_NEAR(b1.q[0][k], clip.q[i][k], 1e-6) << "frame " << i << " q" << k + 1;
    }
  }
  // As one clip, continuity keeps the shoulder branch of the previous frame while it is less than
  // 20 deg outside the limits: only poses with q3 within 20 deg of a limit may come back as the
  // other branch, and then as the same arm.
  const th::MotionClip back = ti::extractArmMotion(anim, o);
  ASSERT_EQ(back.size(), clip.size());
  int other_branch = 0;
  for (size_t i = 0; i < clip.size(); ++i) {
    if ((back.q[i] - clip.q[i]).cwiseAbs().maxCoeff() < 1e-6) continue;
    ++other_branch;
    const double q3 = clip.q[i][2];
    EXPECT_TRUE(q3 < -80 * kDeg + 20 * kDeg || q3 > 95 * kDeg - 20 * kDeg) << "frame " << i;
    EXPECT_LT((th::handFrame(back.q[i]) - th::handFrame(clip.q[i])).norm(), 1e-6) << "frame " << i;
  }
  EXPECT_LT(other_branch, n / 5);
  EXPECT_NEAR(back.rate, 100.0, 1e-6);
  std::cout << "worst round-trip error " << worst << " rad over " << n << " poses\n";
  // Through loadMotion as well.
  const th::MotionClip via = ti::loadMotion(path);
  EXPECT_NEAR((via.q[5] - clip.q[5]).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  std::filesystem::remove(path);
}

TEST(BvhRoundTrip, SyntheticMotionsIncludingTheLuckyCatGimbal) {
  for (const char* name : {"wrist_wrestling", "lucky_cat", "kite"}) {
    const th::MotionClip clip = th::makeSyntheticMotion(name);
    const std::string path = tempPath(std::string(name) + ".bvh");
    ti::writeMotionBvh(clip, path);
    const th::MotionClip back = ti::loadMotion(path);
    ASSERT_EQ(back.size(), clip.size());
    for (size_t i = 0; i < clip.size(); ++i) {
      // The same arm: hand frames and palm points agree even where the angles are not unique.
      EXPECT_LT((th::handFrame(back.q[i]) - th::handFrame(clip.q[i])).norm(), 1e-6) << name << " frame " << i;
      EXPECT_LT((back.reference_hand[i] - clip.reference_hand[i]).norm(), 1e-6) << name << " frame " << i;
    }
    if (std::string(name) != "lucky_cat") {
      for (size_t i = 0; i < clip.size(); ++i) EXPECT_LT((back.q[i] - clip.q[i]).cwiseAbs().maxCoeff(), 1e-6);
    }
    std::filesystem::remove(path);
  }
}

TEST(BvhRoundTrip, LeftArmIsMirrored) {
  // Mirror a written right-arm clip through the sagittal plane (BVH x -> -x: offsets' x negated,
  // rotations S R S with S = diag(-1, 1, 1), i.e. quaternion (w, x, -y, -z)) and swap the side
  // names: its left arm, mirrored back by the importer, must give the original angles.
  const th::MotionClip clip = th::makeSyntheticMotion("kite");
  ti::SkeletonAnimation anim = ti::parseBvh(ti::motionBvhToString(clip), "mirrored.bvh");
  auto swap = [](std::string& n) {
    if (n.rfind("Left", 0) == 0) n = "Right" + n.substr(4);
    else if (n.rfind("Right", 0) == 0) n = "Left" + n.substr(5);
  };
  auto mirrorQ = [](Eigen::Quaterniond& q) { q = Eigen::Quaterniond(q.w(), q.x(), -q.y(), -q.z()); };
  for (auto& j : anim.joints) {
    swap(j.name);
    j.rest_translation.x() = -j.rest_translation.x();
    mirrorQ(j.rest_rotation);
  }
  for (auto& q : anim.rotation) mirrorQ(q);
  for (auto& t : anim.translation) t.x() = -t.x();
  ti::MotionLoadOptions o;
  o.left_arm = true;
  const th::MotionClip back = ti::extractArmMotion(anim, o);
  ASSERT_EQ(back.size(), clip.size());
  for (size_t i = 0; i < clip.size(); ++i) EXPECT_LT((back.q[i] - clip.q[i]).cwiseAbs().maxCoeff(), 1e-6) << i;
  // Without the option the (static) right arm is read: the rest T-pose, upper arm sideways.
  const th::MotionClip right = ti::extractArmMotion(anim, {});
  EXPECT_NEAR(right.q[0][1], M_PI / 2, 1e-6);
}

TEST(RealClips, ModelDirectionsMatchTheSkeletonOnEveryFrame) {
  ASSERT_TRUE(std::filesystem::exists(mocapDir())) << "no " << mocapDir();
  const tk::Model model = th::loadHumanArm();
  const Eigen::VectorXd lo = model.lowerLimits(), hi = model.upperLimits();
  for (const char* file : {"cmu_13_26_direct_traffic_wave.bvh", "cmu_141_16_wave_hello.bvh", "cmu_16_11_walk_veer_left.bvh"}) {
   for (bool left_arm : {false, true}) {
    const ti::SkeletonAnimation anim = ti::readBvhFile(mocapDir() + "/" + file);
    ti::ExtractionReport rep;
    ti::MotionLoadOptions lo_opt;
    lo_opt.left_arm = left_arm;
    const th::MotionClip clip = ti::extractArmMotion(anim, lo_opt, &rep);
    ASSERT_EQ(static_cast<int>(clip.size()), anim.frames());
    // The general check (io/skeleton_checks.hpp): the model's FK of the angles, rotated into the
    // file's world by the importer's torso frame, against the clip's own joint positions. The
    // angles are not clamped, so it holds outside the limits too.
    const auto e = teleomap::test::skeletonDirectionErrors(anim, clip, rep, left_arm);
    for (size_t s = 0; s < 3; ++s) {
      EXPECT_LT(e.worst[s], 3.0 * kDeg) << file << (left_arm ? " left" : "") << " segment " << s << " frame " << e.worst_frame[s];
    }
    int representable = 0;
    for (const th::ArmAngles& q : clip.q) {
      bool inside = true;
      for (int k = 0; k < 7; ++k) inside = inside && q[k] >= lo[k] && q[k] <= hi[k];
      representable += inside;
    }
    // The torso frame found without assumptions is the one the CMU skeleton's conventions give
    // (Y up, upright in the rest pose, the CMU rest rotations being the identity) up to the
    // chest's mean lean in the clip.
    std::vector<Eigen::Quaterniond> rr, gr;
    std::vector<Eigen::Vector3d> rp, gp;
    ti::globalPose(anim, -1, rr, rp);
    const size_t ua = static_cast<size_t>(rep.joints[1]);
    const size_t other = static_cast<size_t>(anim.jointIndex(left_arm ? "RightArm" : "LeftArm"));
    const size_t body = static_cast<size_t>(rep.body);
    const Eigen::Vector3d up(0, 1, 0);
    Eigen::Vector3d left = left_arm ? Eigen::Vector3d(rp[ua] - rp[other]) : Eigen::Vector3d(rp[other] - rp[ua]);
    left = (left - left.dot(up) * up).normalized();
    Eigen::Matrix3d b_rest;
    b_rest << left.cross(up), left, up;
    double worst_torso = 0;
    for (int i = 0; i < anim.frames(); ++i) {
      ti::globalPose(anim, i, gr, gp);
      const Eigen::Matrix3d b_old = (gr[body] * rr[body].conjugate()).toRotationMatrix() * b_rest;
      const Eigen::Matrix3d b = gr[body].toRotationMatrix() * rep.torso_offset;
      worst_torso = std::max(worst_torso, Eigen::AngleAxisd(b_old.transpose() * b).angle());
    }
    EXPECT_LT(worst_torso, 10 * kDeg) << file;
    // The opt-in torso_reference "rest" is exactly that old frame (and so the old q1..q4).
    ti::MotionLoadOptions rest_opt = lo_opt;
    rest_opt.torso_reference = "rest";
    ti::ExtractionReport rep_rest;
    ti::extractArmMotion(anim, rest_opt, &rep_rest);
    EXPECT_LT((rep_rest.torso_offset - rr[body].toRotationMatrix().transpose() * b_rest).norm(), 1e-9) << file;
    EXPECT_EQ(rep.up, Eigen::Vector3d::UnitY()) << file;
    EXPECT_EQ(rep.unit, "cmu") << file;
    EXPECT_FALSE(rep.mirrored) << file;
    EXPECT_GT(rep.hinge_frames, anim.frames() / 2) << file;
    std::cout << file << (left_arm ? " (left arm)" : "") << ": " << anim.frames() << " frames, " << representable
              << " inside the limits; gimbal frames " << rep.gimbal_frames << ", straight-elbow frames "
              << rep.straight_elbow_frames << "; worst upper-arm " << e.worst[0] / kDeg << " deg (frame "
              << e.worst_frame[0] << "), forearm " << e.worst[1] / kDeg << " deg (frame " << e.worst_frame[1]
              << "), hand " << e.worst[2] / kDeg << " deg (frame " << e.worst_frame[2]
              << "); torso frame vs the rest-pose Y-up one: " << worst_torso / kDeg
              << " deg, its z from the vertical up to " << e.torso_up_error / kDeg << " deg (the chest leans); up " << rep.up_source
              << ", unit " << rep.unit << ", arm " << rep.arm_length << " m; roll: " << rep.roll_reference << "\n";
    // (The left arm of 141_16 hangs with the wrist turned past q7's 30 deg, all along.)
    if (!left_arm) {
      EXPECT_GT(representable, 0);
    }
   }
  }
}

TEST(RealClips, OurBvhParserAgreesWithAssimp) {
  ASSERT_TRUE(std::filesystem::exists(mocapDir())) << "no " << mocapDir();
  const std::string path = mocapDir() + "/cmu_141_16_wave_hello.bvh";
  const ti::SkeletonAnimation ours = ti::readBvhFile(path);
  const ti::SkeletonAnimation theirs = ti::readWithAssimp(path);
  ASSERT_EQ(ours.frames(), theirs.frames());
  std::vector<Eigen::Quaterniond> r1, r2;
  std::vector<Eigen::Vector3d> p1, p2;
  for (const char* joint : {"RightArm", "RightForeArm", "RightHand", "RightFingerBase"}) {
    const int a = ours.jointIndex(joint), b = theirs.jointIndex(joint);
    ASSERT_GE(a, 0) << joint;
    ASSERT_GE(b, 0) << joint;
    for (int i = 0; i < ours.frames(); i += 7) {
      ti::globalPose(ours, i, r1, p1);
      ti::globalPose(theirs, i, r2, p2);
      EXPECT_LT((p1[static_cast<size_t>(a)] - p2[static_cast<size_t>(b)]).norm(), 1e-3) << joint << " frame " << i;
      EXPECT_LT(r1[static_cast<size_t>(a)].angularDistance(r2[static_cast<size_t>(b)]), 1e-4) << joint << " frame " << i;
    }
  }
}

TEST(RealClips, FrameRateOverride) {
  ASSERT_TRUE(std::filesystem::exists(mocapDir())) << "no " << mocapDir();
  ti::MotionLoadOptions o;
  o.frame_rate_override = 60;
  const th::MotionClip c = ti::loadMotion(mocapDir() + "/cmu_141_16_wave_hello.bvh", o);
  EXPECT_EQ(c.size(), 299u);
  EXPECT_EQ(c.rate, 60.0);
  EXPECT_NEAR(c.duration(), 298.0 / 60.0, 1e-9);
  const th::MotionClip d = ti::loadMotion(mocapDir() + "/cmu_141_16_wave_hello.bvh");
  EXPECT_NEAR(d.rate, 120.0, 0.01);
}

// The grasp aperture from a skeleton's thumb and index bones (io/grasp_aperture.hpp), checked
// against the bone geometry of the shipped CMU clips and of a copy whose thumb opens and closes
// by a known angle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "support/paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/io/grasp_aperture.hpp"
#include "teleomap/io/mocap_import.hpp"
#include "teleomap/io/motion_csv.hpp"
#include "teleomap/io/skeleton_animation.hpp"

namespace io = teleomap::io;

namespace {

std::string clip(const std::string& name) { return teleomap::test::testDataDir() + "/mocap/" + name; }

/// The thumb-index angle at the hand, straight from the global joint positions of named joints.
double boneAngle(const io::SkeletonAnimation& a, int frame, int hand, int thumb_tip, int index_tip) {
  std::vector<Eigen::Quaterniond> r;
  std::vector<Eigen::Vector3d> p;
  io::globalPose(a, frame, r, p);
  const Eigen::Vector3d t = p[static_cast<size_t>(thumb_tip)] - p[static_cast<size_t>(hand)];
  const Eigen::Vector3d x = p[static_cast<size_t>(index_tip)] - p[static_cast<size_t>(hand)];
  return std::acos(std::clamp(t.normalized().dot(x.normalized()), -1.0, 1.0));
}

/// The child of `j` (the BVH End Site of a finger).
int childOf(const io::SkeletonAnimation& a, int j) {
  for (size_t k = 0; k < a.joints.size(); ++k) {
    if (a.joints[k].parent == j) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace

TEST(GraspAperture, CmuClipFollowsTheThumbAndIndexBones) {
  const io::SkeletonAnimation a = io::readBvhFile(clip("cmu_13_26_direct_traffic_wave.bvh"));
  const int hand = a.jointIndex("RightHand");
  const int thumb_tip = childOf(a, a.jointIndex("RThumb"));
  const int index_tip = childOf(a, a.jointIndex("RightHandIndex1"));
  ASSERT_GE(hand, 0);
  ASSERT_GE(thumb_tip, 0);
  ASSERT_GE(index_tip, 0);
  const io::GraspAperture g = io::graspAperture(a, hand);
  ASSERT_EQ(g.aperture.size(), static_cast<size_t>(a.frames())) << g.missing;
  EXPECT_EQ(g.thumb_tip, thumb_tip);
  EXPECT_EQ(g.index_tip, index_tip);
  for (int i = 0; i < a.frames(); ++i) {
    const double angle = boneAngle(a, i, hand, thumb_tip, index_tip);
    ASSERT_NEAR(g.angle[static_cast<size_t>(i)], angle, 1e-9) << "frame " << i;
    ASSERT_NEAR(g.aperture[static_cast<size_t>(i)], std::clamp((angle * 180 / M_PI - 10.0) / 50.0, 0.0, 1.0), 1e-9);
  }
  // Frame 0 is the converter's T-pose: the rest offsets put the thumb tip (-a, 0, a) and the index
  // tip (-b, 0, 0) of the hand, 45 deg apart. The capture itself keeps thumb and index at one
  // angle (CMU's hand markers do not resolve a pinch): the hand is more closed from frame 1 on
  // and stays so; the aperture says exactly that.
  EXPECT_NEAR(g.angle[0] * 180 / M_PI, 45.0, 1e-6);
  EXPECT_NEAR(g.aperture[0], 0.7, 1e-6);
  for (int i = 1; i < a.frames(); ++i) {
    ASSERT_NEAR(g.angle[static_cast<size_t>(i)], g.angle[1], 1e-3) << "frame " << i;
  }
  EXPECT_LT(g.aperture[1], g.aperture[0] - 0.2);
}

TEST(GraspAperture, OpensAndClosesWhereTheThumbDoes) {
  // The same clip with the thumb swung away from the index finger (about the normal of their
  // plane, through the hand joint where the thumb starts) by delta(t): the angle between them
  // grows by exactly delta, so the aperture must open and close with it, frame by frame.
  io::SkeletonAnimation a = io::readBvhFile(clip("cmu_13_26_direct_traffic_wave.bvh"));
  const int hand = a.jointIndex("RightHand"), thumb = a.jointIndex("RThumb");
  const int thumb_tip = childOf(a, thumb), index_tip = childOf(a, a.jointIndex("RightHandIndex1"));
  const size_t nj = a.joints.size();
  std::vector<double> base(static_cast<size_t>(a.frames())), delta(base.size());
  std::vector<Eigen::Quaterniond> r;
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < a.frames(); ++i) {
    io::globalPose(a, i, r, p);
    base[static_cast<size_t>(i)] = boneAngle(a, i, hand, thumb_tip, index_tip);
    const Eigen::Vector3d t = p[static_cast<size_t>(thumb_tip)] - p[static_cast<size_t>(hand)];
    const Eigen::Vector3d x = p[static_cast<size_t>(index_tip)] - p[static_cast<size_t>(hand)];
    const Eigen::Vector3d n = x.cross(t).normalized();  // rotating t about n moves it away from x
    const double d = 0.5 * (1.0 - std::cos(2.0 * M_PI * i / 400.0)) * 50.0 * M_PI / 180.0;  // 0..50 deg, 400-frame period
    delta[static_cast<size_t>(i)] = d;
    // New global thumb rotation G' = Rot(n, d) G; its local one is parent^-1 G'.
    const Eigen::Quaterniond g_new = Eigen::Quaterniond(Eigen::AngleAxisd(d, n)) * r[static_cast<size_t>(thumb)];
    a.rotation[static_cast<size_t>(i) * nj + static_cast<size_t>(thumb)] = r[static_cast<size_t>(hand)].conjugate() * g_new;
  }
  const io::GraspAperture g = io::graspAperture(a, hand, {10.0, 90.0});
  ASSERT_EQ(g.aperture.size(), base.size()) << g.missing;
  for (size_t i = 0; i < base.size(); ++i) {
    const double want = base[i] + delta[i];
    ASSERT_NEAR(g.angle[i], want, 1e-9) << "frame " << i;
    ASSERT_NEAR(g.aperture[i], std::clamp((want * 180 / M_PI - 10.0) / 80.0, 0.0, 1.0), 1e-9) << "frame " << i;
  }
  // Open at the peaks of delta (frames 200, 600 ...), closed again at its troughs (400, 800 ...).
  EXPECT_GT(g.aperture[200], g.aperture[400] + 0.5);
  EXPECT_GT(g.aperture[600], g.aperture[400] + 0.5);
  EXPECT_GT(g.aperture[600], g.aperture[800] + 0.5);
}

TEST(GraspAperture, ZeroLengthFingersGiveNoApertureAndTheImportSaysSo) {
  // Two of the shipped clips were re-saved with the finger offsets dropped (End Site 0 0 0).
  for (const char* name : {"cmu_141_16_wave_hello.bvh", "cmu_16_11_walk_veer_left.bvh"}) {
    const io::SkeletonAnimation a = io::readBvhFile(clip(name));
    const io::GraspAperture g = io::graspAperture(a, a.jointIndex("RightHand"));
    EXPECT_TRUE(g.aperture.empty()) << name;
    EXPECT_NE(g.missing.find("zero length"), std::string::npos) << g.missing;
    io::ExtractionReport rep;
    const teleomap::human::MotionClip c = io::loadMocapMotion(clip(name), {}, &rep);
    EXPECT_TRUE(c.grip.empty());
    EXPECT_EQ(c.grip_source.rfind("none: ", 0), 0u) << c.grip_source;
    bool warned = false;
    for (const auto& w : rep.warnings) warned = warned || w.find("no grasp aperture") != std::string::npos;
    EXPECT_TRUE(warned) << name;
  }
  const teleomap::human::MotionClip c = io::loadMocapMotion(clip("cmu_13_26_direct_traffic_wave.bvh"));
  EXPECT_EQ(c.grip.size(), c.size());
  EXPECT_NE(c.grip_source.find("RThumb"), std::string::npos) << c.grip_source;
}

TEST(GraspAperture, MissingFingersAndBadRanges) {
  io::SkeletonAnimation a = io::readBvhFile(clip("cmu_13_26_direct_traffic_wave.bvh"));
  const int hand = a.jointIndex("RightHand");
  EXPECT_THROW(io::graspAperture(a, hand, {60.0, 10.0}), teleomap::InputError);
  EXPECT_THROW(io::graspAperture(a, hand, {std::nan(""), 60.0}), teleomap::InputError);
  EXPECT_THROW(io::graspAperture(a, hand, {10.0, 200.0}), teleomap::InputError);
  a.joints[static_cast<size_t>(a.jointIndex("RThumb"))].name = "RPinky";
  const io::GraspAperture g = io::graspAperture(a, hand);
  EXPECT_TRUE(g.aperture.empty());
  EXPECT_NE(g.missing.find("no thumb"), std::string::npos) << g.missing;
}

TEST(GraspAperture, CsvGripColumnRoundTripsAndIsValidated) {
  teleomap::human::MotionClip c = io::loadMocapMotion(clip("cmu_13_26_direct_traffic_wave.bvh"));
  const std::string text = io::motionCsvToString(c);
  const teleomap::human::MotionClip back = io::readMotionCsvFromString(text, "mem.csv");
  ASSERT_EQ(back.grip.size(), c.size());
  for (size_t i = 0; i < c.size(); ++i) ASSERT_NEAR(back.grip[i], c.grip[i], 1e-12);
  const std::string head = "time_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,q7_rad,grip\n";
  try {
    io::readMotionCsvFromString(head + "0,0,0,0,0,0,0,0,0.5\n0.1,0,0,0,0,0,0,0,1.5\n", "bad.csv");
    FAIL() << "grip 1.5 accepted";
  } catch (const teleomap::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("grip"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::readMotionCsvFromString(head + "0,0,0,0,0,0,0,0,nan\n", "nan.csv"), teleomap::InputError);
}

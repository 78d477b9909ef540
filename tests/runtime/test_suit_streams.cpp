// The suit stream decoders (runtime/suit_streams.hpp): a shipped CMU clip streamed as an Xsens
// MVN suit and as Axis Neuron (binary and ASCII) would stream it decodes, frame by frame, to the
// file importer's angles of the same motion; damaged datagrams are rejected by reason; decoding
// allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <cstring>
#include <filesystem>

#include "io/synthetic_rig.hpp"
#include "support/alloc_counter.hpp"
#include "support/loop_fixtures.hpp"
#include "support/paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/calibration.hpp"
#include "teleomap/io/grasp_aperture.hpp"
#include "teleomap/io/live_skeleton.hpp"
#include "teleomap/io/mocap_import.hpp"
#include "teleomap/runtime/control_loop.hpp"
#include "teleomap/runtime/suit_streams.hpp"

namespace {

namespace fs = std::filesystem;
namespace tr = teleomap::runtime;
namespace tio = teleomap::io;
using teleomap::human::ArmAngles;

std::string clipPath(const char* name) { return (fs::path(teleomap::test::testDataDir()) / "mocap" / name).string(); }

double maxDiff(const ArmAngles& a, const std::array<double, teleomap::runtime::kMaxAngles>& b, int from, int to) {
  double d = 0;
  for (int k = from; k < to; ++k) d = std::max(d, std::abs(a[k] - b[static_cast<std::size_t>(k)]));
  return d;
}

struct MvnFixture {
  tio::SkeletonAnimation mvn;
  teleomap::human::MotionClip expected;
  std::string calibration;  // file
};

MvnFixture mvnFixture(const char* clip) {
  MvnFixture f;
  f.mvn = tio::asMvnSegments(tio::readBvhFile(clipPath(clip)));
  tio::ExtractionReport rep;
  f.expected = tio::extractArmMotion(f.mvn, {}, &rep);
  f.calibration = (fs::temp_directory_path() / (std::string("teleomap_mvn_") + clip + ".json")).string();
  tio::writeCalibration(tio::calibrationFromReport(rep, "test", false), f.calibration);
  return f;
}

TEST(SuitStreams, XsensPoseStreamGivesTheImportersAnglesFrameByFrame) {
  for (const char* clip : {"cmu_141_16_wave_hello.bvh", "cmu_13_26_direct_traffic_wave.bvh"}) {
    const MvnFixture f = mvnFixture(clip);
    tio::MotionLoadOptions o;
    o.calibration_file = f.calibration;
    auto dec = tr::SuitDecoder::xsens(o);
    std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
    std::array<std::uint8_t, 2048> buf{};
    double worst14 = 0, worst57 = 0;
    for (int i = 0; i < f.mvn.frames(); ++i) {
      tr::mvnSegmentPoses(f.mvn, i, seg);
      tr::MvnHeader h;
      h.sample_counter = static_cast<std::uint32_t>(i);
      h.time_code = static_cast<std::uint32_t>(std::lround(1000 * f.mvn.time[static_cast<std::size_t>(i)]));
      const std::size_t n = tr::encodeMvnPose(h, seg, buf);
      ASSERT_EQ(n, tr::kMvnHeaderBytes + 23 * tr::kMvnPoseItemBytes);
      tr::InputMessage m;
      ASSERT_EQ(dec->decode({buf.data(), n}, 0.0, m), tr::SuitError::None) << clip << " frame " << i;
      ASSERT_EQ(m.count, 7);
      EXPECT_EQ(m.seq, static_cast<std::uint64_t>(i));
      worst14 = std::max(worst14, maxDiff(f.expected.q[static_cast<std::size_t>(i)], m.q, 0, 4));
      worst57 = std::max(worst57, maxDiff(f.expected.q[static_cast<std::size_t>(i)], m.q, 4, 7));
    }
    // The stream carries float32 (positions to ~1e-7 m, quaternions to ~6e-8): the angles agree
    // to that (measured: 3e-6 rad at most).
    EXPECT_LT(worst14, 1e-4) << clip;
    EXPECT_LT(worst57, 1e-4) << clip;
    EXPECT_EQ(dec->counters().by_reason[0], static_cast<std::uint64_t>(f.mvn.frames()));
    RecordProperty(std::string("xsens_max_q1_q4_rad_") + clip, std::to_string(worst14));
  }
}

TEST(SuitStreams, XsensWithoutCalibrationUsesTheTPoseConvention) {
  // The sender's segment axes follow MVN's convention (identity = the T-pose of a CMU rest pose):
  // the built-in model's references then give q1..q4 of the file import (positions alone).
  // The file import compared with is the one whose torso frame is upright in the rest pose (as
  // the built-in model's is): the upper-arm direction then depends on the positions alone.
  MvnFixture f = mvnFixture("cmu_141_16_wave_hello.bvh");
  tio::MotionLoadOptions rest;
  rest.torso_reference = "rest";
  f.expected = tio::extractArmMotion(f.mvn, rest);
  auto dec = tr::SuitDecoder::xsens({});
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  std::array<std::uint8_t, 2048> buf{};
  std::vector<double> d;
  for (int i = 0; i < f.mvn.frames(); i += 5) {
    tr::mvnSegmentPoses(f.mvn, i, seg);
    tr::MvnHeader h;
    h.sample_counter = static_cast<std::uint32_t>(i);
    const std::size_t n = tr::encodeMvnPose(h, seg, buf);
    tr::InputMessage m;
    ASSERT_EQ(dec->decode({buf.data(), n}, 0.0, m), tr::SuitError::None);
    // The upper-arm direction (q1, q2) is the positions' alone.
    const auto& e = f.expected.q[static_cast<std::size_t>(i)];
    const Eigen::Vector3d a(std::cos(e[1]) * std::cos(e[0]), std::sin(e[1]), std::cos(e[1]) * std::sin(e[0]));
    const Eigen::Vector3d b(std::cos(m.q[1]) * std::cos(m.q[0]), std::sin(m.q[1]), std::cos(m.q[1]) * std::sin(m.q[0]));
    d.push_back(std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
  }
  std::sort(d.begin(), d.end());
  EXPECT_LT(d.back(), 0.03) << "largest upper-arm direction difference [rad]";
  RecordProperty("xsens_uncalibrated_upper_arm_max_rad", std::to_string(d.back()));
}

TEST(SuitStreams, XsensDamagedDatagramsAreRejectedByReason) {
  const MvnFixture f = mvnFixture("cmu_141_16_wave_hello.bvh");
  auto dec = tr::SuitDecoder::xsens({});
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  tr::mvnSegmentPoses(f.mvn, 10, seg);
  std::array<std::uint8_t, 4096> good{};
  const std::size_t n = tr::encodeMvnPose({}, seg, good);
  tr::InputMessage m;
  auto decode = [&](std::vector<std::uint8_t> b) { return dec->decode(b, 0.0, m); };
  const std::vector<std::uint8_t> base(good.begin(), good.begin() + static_cast<long>(n));
  EXPECT_EQ(decode(base), tr::SuitError::None);
  EXPECT_EQ(decode({base.begin(), base.begin() + 20}), tr::SuitError::Truncated);
  EXPECT_EQ(decode({base.begin(), base.end() - 8}), tr::SuitError::Truncated);
  auto longer = base;
  longer.resize(base.size() + 32);
  EXPECT_EQ(decode(longer), tr::SuitError::Oversized);
  EXPECT_EQ(decode(std::vector<std::uint8_t>(tr::kMaxSuitDatagram + 1, 0)), tr::SuitError::Oversized);
  auto magic = base;
  magic[1] = 'Y';
  EXPECT_EQ(decode(magic), tr::SuitError::BadMagic);
  auto type = base;
  type[5] = '1';  // MXTP01: Euler
  EXPECT_EQ(decode(type), tr::SuitError::WrongType);
  type[4] = '2';  // MXTP21
  EXPECT_EQ(decode(type), tr::SuitError::WrongType);
  auto segments = base;
  segments[17] = 22;  // the header's body-segment count
  EXPECT_EQ(decode(segments), tr::SuitError::WrongSegmentCount);
  // 22 segments in the payload, header consistent with it.
  std::array<std::uint8_t, 4096> fewer{};
  const std::size_t nf = tr::encodeMvnPose({}, std::span(seg).first(22), fewer);
  EXPECT_EQ(dec->decode({fewer.data(), nf}, 0.0, m), tr::SuitError::WrongSegmentCount);
  auto nan = base;
  const float qnan = std::numeric_limits<float>::quiet_NaN();
  std::uint32_t bits;
  std::memcpy(&bits, &qnan, 4);
  for (int k = 0; k < 4; ++k) nan[24 + 8 * 32 + 4 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(bits >> (24 - 8 * k));
  EXPECT_EQ(decode(nan), tr::SuitError::NotFinite);
  auto zero_q = base;
  for (int k = 0; k < 16; ++k) zero_q[24 + 3 * 32 + 16 + static_cast<std::size_t>(k)] = 0;
  EXPECT_EQ(decode(zero_q), tr::SuitError::BadRotation);
  auto dup = base;
  dup[24 + 32 + 3] = 1;  // segment 2 claims to be segment 1
  EXPECT_EQ(decode(dup), tr::SuitError::BadSegment);
  auto later = base;
  later[10] = 0x81;  // the second datagram of a split sample
  EXPECT_EQ(decode(later), tr::SuitError::Continuation);
  auto other = base;
  other[16] = 3;  // character 3, after character 0 was followed
  EXPECT_EQ(decode(other), tr::SuitError::OtherCharacter);
  const auto& c = dec->counters().by_reason;
  EXPECT_EQ(c[0], 1u);
  EXPECT_EQ(c[static_cast<std::size_t>(tr::SuitError::Truncated)], 2u);
  EXPECT_EQ(c[static_cast<std::size_t>(tr::SuitError::Oversized)], 2u);
  EXPECT_EQ(c[static_cast<std::size_t>(tr::SuitError::WrongType)], 2u);
  EXPECT_EQ(c[static_cast<std::size_t>(tr::SuitError::WrongSegmentCount)], 2u);
  EXPECT_EQ(c[static_cast<std::size_t>(tr::SuitError::NotFinite)], 1u);
}

// ---- Xsens joint angles (type 20)

TEST(SuitStreams, XsensJointAngleConventionRoundTripsAndFlexesForward) {
  // The ZXY decomposition and its inverse agree on random rotations (the y angle kept within
  // +-90 deg, where the sequence is unique).
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const auto a = tr::mvnJointAnglesOf(q);
    EXPECT_LE(std::abs(a[0]), 90.0 + 1e-9);
    worst = std::max(worst, q.angularDistance(tr::mvnJointRotation(a[0], a[1], a[2])));
  }
  EXPECT_LT(worst, 1e-9);
  // Meaning of the axes (ISB: z flexion about the lateral axis, x abduction about the forward
  // axis, y axial rotation about the segment's own long axis), on a segment hanging down (-z):
  const Eigen::Vector3d down(0, 0, -1);
  EXPECT_TRUE((tr::mvnJointRotation(0, 0, 90) * down).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));  // flexion: forward
  EXPECT_TRUE((tr::mvnJointRotation(90, 0, 0) * down).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));  // x: sideways (+y)
  EXPECT_TRUE((tr::mvnJointRotation(0, 90, 0) * down).isApprox(down, 1e-12));                      // y: about the segment
  // Order: z first (outermost), then x, then y.
  const Eigen::Quaterniond zxy = Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ());
  const double deg = 180.0 / M_PI;
  EXPECT_LT(zxy.angularDistance(tr::mvnJointRotation(0.2 * deg, 0.1 * deg, 0.3 * deg)), 1e-12);
}

// A clip streamed as joint angles decodes to the file import of what those angles convey (the
// clip's segment rotations on the MVN model's segment lengths, io::mvnOnModel), frame by frame;
// and to the pose stream's angles of that same skeleton.
TEST(SuitStreams, XsensJointAngleStreamGivesThePoseStreamsAnglesOnTheModel) {
  for (const char* clip : {"cmu_141_16_wave_hello.bvh", "cmu_13_26_direct_traffic_wave.bvh"}) {
    const MvnFixture f = mvnFixture(clip);
    const tio::SkeletonAnimation model = tio::mvnOnModel(f.mvn);
    tio::MotionLoadOptions o;
    o.calibration_file = f.calibration;
    const teleomap::human::MotionClip expected = tio::extractArmMotion(model, o);
    auto joint_dec = tr::SuitDecoder::xsens(o);
    auto pose_dec = tr::SuitDecoder::xsens(o);
    std::array<tr::MvnJointAngle, tr::kMvnJoints> joints;
    std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
    std::array<std::uint8_t, 2048> buf{};
    double worst_file = 0, worst_pose = 0;
    for (int i = 0; i < f.mvn.frames(); ++i) {
      tr::mvnJointAngles(f.mvn, i, joints);
      tr::MvnHeader h;
      h.sample_counter = static_cast<std::uint32_t>(i);
      h.time_code = static_cast<std::uint32_t>(std::lround(1000 * f.mvn.time[static_cast<std::size_t>(i)]));
      const std::size_t n = tr::encodeMvnJointAngles(h, joints, buf);
      ASSERT_EQ(n, tr::kMvnHeaderBytes + 22 * tr::kMvnJointItemBytes);
      ASSERT_EQ(std::string(reinterpret_cast<const char*>(buf.data()), 6), "MXTP20");
      tr::InputMessage jm, pm;
      ASSERT_EQ(joint_dec->decode({buf.data(), n}, 0.0, jm), tr::SuitError::None) << clip << " frame " << i;
      EXPECT_EQ(jm.seq, static_cast<std::uint64_t>(i));
      EXPECT_NEAR(jm.t, f.mvn.time[static_cast<std::size_t>(i)], 1e-3);
      tr::mvnSegmentPoses(model, i, seg);
      const std::size_t pn = tr::encodeMvnPose(h, seg, buf);
      ASSERT_EQ(pose_dec->decode({buf.data(), pn}, 0.0, pm), tr::SuitError::None);
      worst_file = std::max(worst_file, maxDiff(expected.q[static_cast<std::size_t>(i)], jm.q, 0, 7));
      double d = 0;
      for (std::size_t k = 0; k < 7; ++k) d = std::max(d, std::abs(jm.q[k] - pm.q[k]));
      worst_pose = std::max(worst_pose, d);
    }
    // float32 degrees on the wire (~1e-7 rad per angle, chained over 8 joints from the pelvis),
    // float32 positions and quaternions on the pose stream: both agree to 1e-4 rad.
    EXPECT_LT(worst_file, 1e-4) << clip;
    EXPECT_LT(worst_pose, 1e-4) << clip;
    RecordProperty(std::string("xsens_joint_angles_vs_file_rad_") + clip, std::to_string(worst_file));
    RecordProperty(std::string("xsens_joint_angles_vs_pose_rad_") + clip, std::to_string(worst_pose));
  }
}

// The same clip as the suit records it (its own segment lengths and shoulder geometry, which the
// pose stream sends and the joint angles do not). CMU's arm bones lie along their segments' axes in
// the rest pose as the model's do (only the clavicle differs, and it moves the shoulder, not the
// arm's direction): the two streams give the same angles. A rig whose upper-arm bone is tilted in
// its segment (here by 0.1 rad) gives upper-arm directions that differ by that tilt.
TEST(SuitStreams, XsensJointAnglesAgainstThePoseStreamOfTheRecording) {
  const MvnFixture f = mvnFixture("cmu_141_16_wave_hello.bvh");
  const tio::SkeletonAnimation model = tio::mvnSkeleton();
  for (const char* name : {"RightForeArm", "RightHand"}) {  // the upper arm's and the forearm's bone
    const std::size_t j = static_cast<std::size_t>(f.mvn.jointIndex(name));
    const Eigen::Vector3d a = f.mvn.joints[j].rest_translation, b = model.joints[j].rest_translation;
    EXPECT_LT(std::acos(std::min(1.0, a.normalized().dot(b.normalized()))), 1e-6) << name;
  }
  auto upperArm = [](const std::array<double, tr::kMaxAngles>& q) {
    return Eigen::Vector3d(std::cos(q[1]) * std::cos(q[0]), std::sin(q[1]), std::cos(q[1]) * std::sin(q[0]));
  };
  for (const double tilt : {0.0, 0.1}) {
    tio::SkeletonAnimation rec = f.mvn;
    const std::size_t fa = static_cast<std::size_t>(rec.jointIndex("RightForeArm"));
    const Eigen::AngleAxisd turn(tilt, Eigen::Vector3d::UnitX());
    for (int i = 0; i < rec.frames(); ++i) {
      Eigen::Vector3d& t = rec.translation[static_cast<std::size_t>(i) * rec.joints.size() + fa];
      t = turn * t;
    }
    tio::MotionLoadOptions o;
    o.calibration_file = f.calibration;
    auto joint_dec = tr::SuitDecoder::xsens(o);
    auto pose_dec = tr::SuitDecoder::xsens(o);
    std::array<tr::MvnJointAngle, tr::kMvnJoints> joints;
    std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
    std::array<std::uint8_t, 2048> buf{};
    std::array<double, 7> worst{};
    double direction = 0;
    for (int i = 0; i < rec.frames(); ++i) {
      tr::mvnJointAngles(rec, i, joints);
      tr::InputMessage jm, pm;
      ASSERT_EQ(joint_dec->decode({buf.data(), tr::encodeMvnJointAngles({}, joints, buf)}, 0.0, jm), tr::SuitError::None);
      tr::mvnSegmentPoses(rec, i, seg);
      ASSERT_EQ(pose_dec->decode({buf.data(), tr::encodeMvnPose({}, seg, buf)}, 0.0, pm), tr::SuitError::None);
      for (std::size_t k = 0; k < 7; ++k) worst[k] = std::max(worst[k], std::abs(jm.q[k] - pm.q[k]));
      direction = std::max(direction, std::acos(std::min(1.0, upperArm(jm.q).dot(upperArm(pm.q)))));
    }
    const double q14 = std::max({worst[0], worst[1], worst[2], worst[3]});
    const double q57 = std::max({worst[4], worst[5], worst[6]});
    if (tilt == 0.0) {
      EXPECT_LT(q14, 1e-4);
      EXPECT_LT(q57, 1e-4);
      RecordProperty("xsens_joint_vs_pose_q1_q4_rad", std::to_string(q14));
      RecordProperty("xsens_joint_vs_pose_q5_q7_rad", std::to_string(q57));
    } else {
      EXPECT_NEAR(direction, tilt, 0.01) << "upper-arm direction difference";
      RecordProperty("xsens_tilted_bone_direction_rad", std::to_string(direction));
      RecordProperty("xsens_tilted_bone_q1_q7_rad", std::to_string(std::max(q14, q57)));
    }
  }
}

// The angles' zero pose: the model's T-pose reads as zero everywhere but at the shoulders (npose,
// the default: arms held out 90 deg about the forward axis, -x on the right, +x on the left), as
// zero everywhere with tpose. A stream sent with one zero and read with the other puts the arms
// elsewhere (the error a wrong --mvn-joint-zero makes).
TEST(SuitStreams, XsensJointAngleZeroPose) {
  const tio::SkeletonAnimation model = tio::mvnSkeleton();
  std::array<tr::MvnJointAngle, tr::kMvnJoints> n, t;
  tr::mvnJointAngles(model, 0, n, tr::MvnJointZero::NPose);
  tr::mvnJointAngles(model, 0, t, tr::MvnJointZero::TPose);
  for (std::size_t j = 0; j < tr::kMvnJoints; ++j) {
    const std::uint32_t child = n[j].child_point / 256;
    const double x = child == 9 ? -90.0 : child == 13 ? 90.0 : 0.0;  // RightUpperArm, LeftUpperArm
    EXPECT_NEAR(n[j].angles[0], x, 1e-4) << "joint to segment " << child;
    EXPECT_NEAR(n[j].angles[1], 0.0, 1e-4) << "joint to segment " << child;
    EXPECT_NEAR(n[j].angles[2], 0.0, 1e-4) << "joint to segment " << child;
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(t[j].angles[k], 0.0, 1e-4);
  }
  EXPECT_EQ(tr::parseMvnJointZero("tpose"), tr::MvnJointZero::TPose);
  EXPECT_THROW(tr::parseMvnJointZero("apose"), teleomap::InputError);
  const MvnFixture f = mvnFixture("cmu_141_16_wave_hello.bvh");
  tio::MotionLoadOptions o;
  o.calibration_file = f.calibration;
  std::array<std::uint8_t, 2048> buf{};
  double same = 0, crossed = 0;
  for (const auto zero : {tr::MvnJointZero::NPose, tr::MvnJointZero::TPose}) {
    auto right = tr::SuitDecoder::xsens(o, zero);
    const auto other_zero = zero == tr::MvnJointZero::NPose ? tr::MvnJointZero::TPose : tr::MvnJointZero::NPose;
    auto wrong = tr::SuitDecoder::xsens(o, other_zero);
    for (int i = 0; i < f.mvn.frames(); i += 7) {
      tr::mvnJointAngles(f.mvn, i, n, zero);
      const std::size_t len = tr::encodeMvnJointAngles({}, n, buf);
      tr::InputMessage a, b;
      ASSERT_EQ(right->decode({buf.data(), len}, 0, a), tr::SuitError::None);
      ASSERT_EQ(wrong->decode({buf.data(), len}, 0, b), tr::SuitError::None);
      same = std::max(same, maxDiff(f.expected.q[static_cast<std::size_t>(i)], a.q, 0, 7));
      crossed = std::max(crossed, maxDiff(f.expected.q[static_cast<std::size_t>(i)], b.q, 0, 4));
    }
  }
  EXPECT_LT(same, 1e-4);
  EXPECT_GT(crossed, 0.5);
  RecordProperty("xsens_wrong_joint_zero_q1_q4_rad", std::to_string(crossed));
}

TEST(SuitStreams, XsensDamagedJointAngleDatagramsAreRejectedByReason) {
  const MvnFixture f = mvnFixture("cmu_141_16_wave_hello.bvh");
  auto dec = tr::SuitDecoder::xsens({});
  std::array<tr::MvnJointAngle, tr::kMvnJoints> joints;
  tr::mvnJointAngles(f.mvn, 10, joints);
  std::array<std::uint8_t, 4096> good{};
  const std::size_t n = tr::encodeMvnJointAngles({}, joints, good);
  tr::InputMessage m;
  auto decode = [&](const std::vector<std::uint8_t>& b) { return dec->decode(b, 0.0, m); };
  const std::vector<std::uint8_t> base(good.begin(), good.begin() + static_cast<long>(n));
  constexpr std::size_t H = tr::kMvnHeaderBytes, J = tr::kMvnJointItemBytes;
  EXPECT_EQ(decode(base), tr::SuitError::None);
  tr::InputMessage first = m;
  EXPECT_EQ(decode({base.begin(), base.end() - 6}), tr::SuitError::Truncated);
  auto longer = base;
  longer.resize(base.size() + J);
  EXPECT_EQ(decode(longer), tr::SuitError::Oversized);
  // 21 joints, header consistent: the right wrist is missing.
  std::array<tr::MvnJointAngle, 21> fewer_joints;
  std::copy_n(joints.begin(), 21, fewer_joints.begin());
  std::array<std::uint8_t, 4096> fewer{};
  EXPECT_EQ(dec->decode({fewer.data(), tr::encodeMvnJointAngles({}, fewer_joints, fewer)}, 0.0, m), tr::SuitError::WrongSegmentCount);
  auto dup = base;  // the L4L3 item claims to be L5S1 again (parent 1, child 2)
  std::copy_n(base.begin() + H, 8, dup.begin() + H + J);
  EXPECT_EQ(decode(dup), tr::SuitError::BadSegment);
  auto bad_id = base;
  bad_id[H + 4 + 2] = 99;  // child segment 99 of 23
  EXPECT_EQ(decode(bad_id), tr::SuitError::BadSegment);
  auto nan = base;
  for (std::size_t k = 0; k < 4; ++k) nan[H + 9 * J + 8 + k] = 0xFF;  // a NaN angle of the right elbow
  EXPECT_EQ(decode(nan), tr::SuitError::NotFinite);
  auto huge = base;
  const float big = 1e6f;
  std::uint32_t bits;
  std::memcpy(&bits, &big, 4);
  for (int k = 0; k < 4; ++k) huge[H + 8 * J + 12 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(bits >> (24 - 8 * k));
  EXPECT_EQ(decode(huge), tr::SuitError::BadRotation);
  EXPECT_EQ(dec->counters().by_reason[0], 1u);
  // Items that are no joint of the model (an ergonomic angle T8 -> Head; a finger joint when the
  // header announces finger segments) are skipped: the same frame's angles.
  std::array<tr::MvnJointAngle, tr::kMvnJoints + 2> more;
  std::copy(joints.begin(), joints.end(), more.begin());
  more[22] = {256 * 5, 256 * 7, {10, 20, 30}};
  more[23] = {256 * 11, 256 * 24, {1, 2, 3}};
  tr::MvnHeader h;
  h.finger_segments = 40;
  std::array<std::uint8_t, 4096> extra{};
  ASSERT_EQ(dec->decode({extra.data(), tr::encodeMvnJointAngles(h, more, extra)}, 0.0, m), tr::SuitError::None);
  for (std::size_t k = 0; k < 7; ++k) EXPECT_NEAR(m.q[k], first.q[k], 1e-12);
}

TEST(SuitStreams, NoitomBroadcastGivesTheImportersAnglesFrameByFrame) {
  for (const bool ascii : {false, true}) {
    const std::string path = clipPath("cmu_141_16_wave_hello.bvh");
    const std::string text = teleomap::readTextFile(path);
    tio::BvhLayout layout;
    tio::parseBvhWithLayout(text, path, layout);
    const teleomap::human::MotionClip expected = tio::loadMocapMotion(path);
    auto dec = tr::SuitDecoder::noitomFromText(text, path, ascii, {});
    const std::size_t nv = static_cast<std::size_t>(layout.total);
    std::array<std::uint8_t, tr::kMaxSuitDatagram> buf{};
    double worst = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const std::span<const float> v(layout.frame_values.data() + i * nv, nv);
      const std::size_t n = ascii ? tr::encodeNeuronAscii(0, "Avatar00", v, {reinterpret_cast<char*>(buf.data()), buf.size()})
                                  : tr::encodeNeuronBinary(static_cast<std::uint32_t>(i), v, false, false, buf);
      ASSERT_GT(n, 0u);
      tr::InputMessage m;
      ASSERT_EQ(dec->decode({buf.data(), n}, 0.0, m), tr::SuitError::None) << i;
      worst = std::max(worst, maxDiff(expected.q[i], m.q, 0, 7));
    }
    // The broadcast carries the file's values as float32 (~1e-5 deg): the angles agree to that.
    EXPECT_LT(worst, 1e-5) << (ascii ? "ascii" : "binary");
    RecordProperty(ascii ? "noitom_ascii_max_rad" : "noitom_binary_max_rad", std::to_string(worst));
  }
}

// The broadcast of a skeleton with finger bones carries the grasp aperture of the file import
// (io::graspAperture on the same thumb and index tips), frame by frame; one without finger
// geometry carries none (the gripper holds).
TEST(SuitStreams, NoitomBroadcastCarriesTheGraspAperture) {
  for (const char* clip : {"cmu_13_26_direct_traffic_wave.bvh", "cmu_141_16_wave_hello.bvh"}) {
    const std::string path = clipPath(clip);
    const std::string text = teleomap::readTextFile(path);
    tio::BvhLayout layout;
    tio::parseBvhWithLayout(text, path, layout);
    const teleomap::human::MotionClip expected = tio::loadMocapMotion(path);
    auto dec = tr::SuitDecoder::noitomFromText(text, path, false, {});
    EXPECT_EQ(dec->hasGrip(), !expected.grip.empty()) << clip << ": " << dec->gripSource();
    const std::size_t nv = static_cast<std::size_t>(layout.total);
    std::array<std::uint8_t, tr::kMaxSuitDatagram> buf{};
    double worst = 0;
    std::size_t with_grip = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const std::span<const float> v(layout.frame_values.data() + i * nv, nv);
      tr::InputMessage m;
      ASSERT_EQ(dec->decode({buf.data(), tr::encodeNeuronBinary(static_cast<std::uint32_t>(i), v, false, false, buf)}, 0.0, m),
                tr::SuitError::None);
      if (!m.has_grip) continue;
      ++with_grip;
      ASSERT_FALSE(expected.grip.empty());
      worst = std::max(worst, std::abs(m.grip - expected.grip[i]));
    }
    if (expected.grip.empty()) {
      EXPECT_EQ(with_grip, 0u) << clip;
    } else {
      EXPECT_EQ(with_grip, expected.size()) << clip;
      EXPECT_LT(worst, 1e-5) << clip;  // float32 channel values
      RecordProperty(std::string("noitom_grip_max_diff_") + clip, std::to_string(worst));
    }
  }
}

// A gloved MVN suit's pose stream (the 40 finger-tracking segments after the body segments, MVN's
// order and ids) carries the grasp aperture of the file import of the same clip (io::graspAperture
// on the recording's thumb and index tips), frame by frame: in one datagram per sample, split over
// two (then one sample late), after props (ids shifted). A clip without finger geometry, or a
// stream without finger tracking, gives none (the gripper holds).
TEST(SuitStreams, XsensFingerSegmentsCarryTheFileImportsGraspAperture) {
  int clips_with_fingers = 0;
  for (const char* clip : {"cmu_13_26_direct_traffic_wave.bvh", "cmu_141_16_wave_hello.bvh"}) {
    const std::string path = clipPath(clip);
    const teleomap::human::MotionClip expected = tio::loadMocapMotion(path);
    const tio::SkeletonAnimation mvn = tio::asMvnSegments(tio::readBvhFile(path), {}, true);
    ASSERT_EQ(mvn.joints.size(), tio::kMvnSegments + tio::kMvnFingerSegments);
    clips_with_fingers += expected.grip.empty() ? 0 : 1;
    for (const int mode : {0, 1, 2}) {  // 0: one datagram; 1: split (fingers in a continuation); 2: two props first
      auto dec = tr::SuitDecoder::xsens({});
      EXPECT_NE(dec->gripSource().find("right carpus"), std::string::npos) << dec->gripSource();
      const int props = mode == 2 ? 2 : 0;
      std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
      std::array<tr::MvnSegmentPose, tio::kMvnFingerSegments> fingers;
      std::vector<tr::MvnSegmentPose> all;
      std::array<std::uint8_t, tr::kMaxSuitDatagram> buf{};
      double worst = 0;
      std::size_t with_grip = 0;
      for (int i = 0; i < mvn.frames(); ++i) {
        tr::mvnSegmentPoses(mvn, i, seg);
        tr::mvnFingerPoses(mvn, i, fingers, props);
        tr::MvnHeader h;
        h.sample_counter = static_cast<std::uint32_t>(i);
        h.finger_segments = 40;
        h.props = static_cast<std::uint8_t>(props);
        all.assign(seg.begin(), seg.end());
        for (int k = 0; k < props; ++k) {  // a prop: id 24 + k, at the origin
          tr::MvnSegmentPose pr;
          pr.id = 24 + k;
          all.push_back(pr);
        }
        tr::InputMessage m;
        if (mode == 1) {
          h.datagram_counter = 0x00;
          ASSERT_EQ(dec->decode({buf.data(), tr::encodeMvnPose(h, seg, buf)}, 0.0, m), tr::SuitError::None);
          tr::InputMessage c;
          h.datagram_counter = 0x81;
          ASSERT_EQ(dec->decode({buf.data(), tr::encodeMvnPose(h, fingers, buf)}, 0.0, c), tr::SuitError::Continuation);
        } else {
          all.insert(all.end(), fingers.begin(), fingers.end());
          const std::size_t n = tr::encodeMvnPose(h, all, buf);
          ASSERT_EQ(n, tr::kMvnHeaderBytes + (63u + static_cast<std::size_t>(props)) * tr::kMvnPoseItemBytes);
          ASSERT_EQ(dec->decode({buf.data(), n}, 0.0, m), tr::SuitError::None) << clip << " frame " << i;
        }
        ASSERT_EQ(m.count, 7);
        if (!m.has_grip) continue;
        ++with_grip;
        ASSERT_FALSE(expected.grip.empty()) << clip;
        const std::size_t of = mode == 1 ? static_cast<std::size_t>(i - 1) : static_cast<std::size_t>(i);  // split: one sample late
        ASSERT_LT(of, expected.grip.size());
        worst = std::max(worst, std::abs(m.grip - expected.grip[of]));
      }
      if (expected.grip.empty()) {
        EXPECT_EQ(with_grip, 0u) << clip << " mode " << mode;
        EXPECT_FALSE(dec->hasGrip());
      } else {
        EXPECT_EQ(with_grip, static_cast<std::size_t>(mvn.frames() - (mode == 1 ? 1 : 0))) << clip << " mode " << mode;
        EXPECT_EQ(dec->xsensGripFrames(), with_grip);
        EXPECT_TRUE(dec->hasGrip());
        // float32 positions in metres (~1e-7 m on finger vectors of a few cm): the angle to ~1e-5
        // rad, the aperture (50 deg = 0.87 rad wide) to ~1e-5.
        EXPECT_LT(worst, 2e-5) << clip << " mode " << mode;  // measured 3e-6
        RecordProperty(std::string("xsens_grip_max_diff_mode") + std::to_string(mode) + "_" + clip, std::to_string(worst));
      }
    }
  }
  EXPECT_EQ(clips_with_fingers, 1);  // cmu_13_26 has thumb and index geometry, cmu_141_16 not (grasp_aperture.cpp)
  // A stream without finger tracking (header 0 finger segments) carries no aperture.
  const MvnFixture f = mvnFixture("cmu_141_16_wave_hello.bvh");
  auto dec = tr::SuitDecoder::xsens({});
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  tr::mvnSegmentPoses(f.mvn, 10, seg);
  std::array<std::uint8_t, 2048> buf{};
  tr::InputMessage m;
  ASSERT_EQ(dec->decode({buf.data(), tr::encodeMvnPose({}, seg, buf)}, 0.0, m), tr::SuitError::None);
  EXPECT_FALSE(m.has_grip);
  EXPECT_FALSE(dec->hasGrip());
}

// CMU 13_26's thumb and index never move relative to each other after frame 0 (its aperture is
// 0.35 throughout, docs/motion-sources.md): the same clip with its thumb swung back and forth (a
// pinch opening and closing every 2 s) checks that the streamed aperture follows the file's
// frame by frame over the whole range.
TEST(SuitStreams, XsensFingerSegmentsFollowAPinch) {
  tio::SkeletonAnimation rec = tio::readBvhFile(clipPath("cmu_13_26_direct_traffic_wave.bvh"));
  const int hand = tio::findArmJoints(rec, false)[3];
  const tio::GraspAperture g0 = tio::graspAperture(rec, hand);
  ASSERT_TRUE(g0.missing.empty()) << g0.missing;
  const int thumb = rec.joints[static_cast<std::size_t>(g0.thumb_tip)].parent;  // the bone to the tip
  ASSERT_GE(thumb, 0);
  const Eigen::Vector3d bone = rec.joints[static_cast<std::size_t>(g0.thumb_tip)].rest_translation;
  const Eigen::Vector3d axis = bone.cross(bone.unitOrthogonal()).normalized();  // across the thumb
  const std::size_t nj = rec.joints.size();
  for (int i = 0; i < rec.frames(); ++i) {
    const double t = rec.time[static_cast<std::size_t>(i)];
    Eigen::Quaterniond& r = rec.rotation[static_cast<std::size_t>(i) * nj + static_cast<std::size_t>(thumb)];
    r = (r * Eigen::Quaterniond(Eigen::AngleAxisd(0.7 * std::sin(M_PI * t), axis))).normalized();
  }
  const tio::GraspAperture g = tio::graspAperture(rec, hand);
  ASSERT_EQ(g.aperture.size(), static_cast<std::size_t>(rec.frames()));
  const auto [lo, hi] = std::minmax_element(g.aperture.begin(), g.aperture.end());
  EXPECT_LT(*lo, 0.05);  // closes
  EXPECT_GT(*hi, 0.95);  // and opens
  const tio::SkeletonAnimation mvn = tio::asMvnSegments(rec, {}, true);
  auto dec = tr::SuitDecoder::xsens({});
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  std::array<tr::MvnSegmentPose, tio::kMvnFingerSegments> fingers;
  std::array<tr::MvnSegmentPose, tio::kMvnSegments + tio::kMvnFingerSegments> all;
  std::array<std::uint8_t, tr::kMaxSuitDatagram> buf{};
  double worst = 0;
  for (int i = 0; i < mvn.frames(); ++i) {
    tr::mvnSegmentPoses(mvn, i, seg);
    tr::mvnFingerPoses(mvn, i, fingers);
    std::copy(seg.begin(), seg.end(), all.begin());
    std::copy(fingers.begin(), fingers.end(), all.begin() + tio::kMvnSegments);
    tr::MvnHeader h;
    h.sample_counter = static_cast<std::uint32_t>(i);
    h.finger_segments = 40;
    tr::InputMessage m;
    ASSERT_EQ(dec->decode({buf.data(), tr::encodeMvnPose(h, all, buf)}, 0.0, m), tr::SuitError::None) << i;
    ASSERT_TRUE(m.has_grip) << i;
    worst = std::max(worst, std::abs(m.grip - g.aperture[static_cast<std::size_t>(i)]));
  }
  EXPECT_LT(worst, 2e-5);
  RecordProperty("xsens_pinch_grip_max_diff", std::to_string(worst));
}

// Damaged or unusual finger tracking: a NaN finger item rejects the datagram (as a body item
// would); a NaN in a continuation only loses that sample's aperture; a finger count other than 40
// and a late continuation give none; the body's angles are decoded throughout.
TEST(SuitStreams, XsensDamagedFingerSegments) {
  const tio::SkeletonAnimation mvn =
      tio::asMvnSegments(tio::readBvhFile(clipPath("cmu_13_26_direct_traffic_wave.bvh")), {}, true);
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  std::array<tr::MvnSegmentPose, tio::kMvnFingerSegments> fingers;
  tr::mvnSegmentPoses(mvn, 50, seg);
  tr::mvnFingerPoses(mvn, 50, fingers);
  std::vector<tr::MvnSegmentPose> all(seg.begin(), seg.end());
  all.insert(all.end(), fingers.begin(), fingers.end());
  std::array<std::uint8_t, tr::kMaxSuitDatagram> buf{};
  auto dec = tr::SuitDecoder::xsens({});
  tr::InputMessage m;
  auto send = [&](std::uint32_t sample, std::uint8_t counter, std::uint8_t finger_count, std::span<const tr::MvnSegmentPose> items) {
    tr::MvnHeader h;
    h.sample_counter = sample;
    h.datagram_counter = counter;
    h.finger_segments = finger_count;
    return dec->decode({buf.data(), tr::encodeMvnPose(h, items, buf)}, 0.0, m);
  };
  ASSERT_EQ(send(1, 0x80, 40, all), tr::SuitError::None);
  EXPECT_TRUE(m.has_grip);
  std::vector<tr::MvnSegmentPose> bad = all;
  bad[tio::kMvnSegments + 20 + 3].position[1] = std::numeric_limits<float>::quiet_NaN();  // right thumb distal
  EXPECT_EQ(send(2, 0x80, 40, bad), tr::SuitError::NotFinite);
  // Split, with a NaN in the continuation: this sample's aperture is lost, the body decodes.
  ASSERT_EQ(send(3, 0x00, 40, seg), tr::SuitError::None);
  std::vector<tr::MvnSegmentPose> bad_fingers(bad.begin() + tio::kMvnSegments, bad.end());
  EXPECT_EQ(send(3, 0x81, 40, bad_fingers), tr::SuitError::Continuation);
  ASSERT_EQ(send(4, 0x00, 40, seg), tr::SuitError::None);
  EXPECT_FALSE(m.has_grip);
  // A continuation that arrives after a later sample was decoded is too old.
  ASSERT_EQ(send(5, 0x00, 40, seg), tr::SuitError::None);
  EXPECT_EQ(send(4, 0x81, 40, fingers), tr::SuitError::Continuation);
  ASSERT_EQ(send(6, 0x00, 40, seg), tr::SuitError::None);
  EXPECT_FALSE(m.has_grip);
  // The one just before is used, one sample late.
  EXPECT_EQ(send(6, 0x81, 40, fingers), tr::SuitError::Continuation);
  ASSERT_EQ(send(7, 0x00, 40, seg), tr::SuitError::None);
  EXPECT_TRUE(m.has_grip);
  // 20 finger segments (not the specification's 0 or 40): the body decodes, the fingers are not read.
  std::vector<tr::MvnSegmentPose> twenty(seg.begin(), seg.end());
  twenty.insert(twenty.end(), fingers.begin(), fingers.begin() + 20);
  ASSERT_EQ(send(8, 0x80, 20, twenty), tr::SuitError::None);
  EXPECT_FALSE(m.has_grip);
  // Finger ids beyond what the header announces are bad segments, as props would be.
  EXPECT_EQ(send(9, 0x80, 0, all), tr::SuitError::BadSegment);
}

// The streamed arm's hand: with --left-arm the left hand's finger segments (ids 24..43) are read.
TEST(SuitStreams, XsensLeftArmReadsTheLeftHandsFingers) {
  const std::string path = clipPath("cmu_13_26_direct_traffic_wave.bvh");
  const tio::SkeletonAnimation mvn = tio::asMvnSegments(tio::readBvhFile(path), {}, true);
  tio::MotionLoadOptions lo;
  lo.left_arm = true;
  const teleomap::human::MotionClip expected = tio::loadMocapMotion(path, lo);
  auto dec = tr::SuitDecoder::xsens(lo);
  EXPECT_NE(dec->gripSource().find("left carpus"), std::string::npos) << dec->gripSource();
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  std::array<tr::MvnSegmentPose, tio::kMvnFingerSegments> fingers;
  std::array<tr::MvnSegmentPose, tio::kMvnSegments + tio::kMvnFingerSegments> all;
  std::array<std::uint8_t, tr::kMaxSuitDatagram> buf{};
  std::size_t with_grip = 0;
  double worst = 0;
  for (int i = 0; i < mvn.frames(); i += 7) {
    tr::mvnSegmentPoses(mvn, i, seg);
    tr::mvnFingerPoses(mvn, i, fingers);
    std::copy(seg.begin(), seg.end(), all.begin());
    std::copy(fingers.begin(), fingers.end(), all.begin() + tio::kMvnSegments);
    tr::MvnHeader h;
    h.sample_counter = static_cast<std::uint32_t>(i);
    h.finger_segments = 40;
    tr::InputMessage m;
    if (dec->decode({buf.data(), tr::encodeMvnPose(h, all, buf)}, 0.0, m) != tr::SuitError::None || !m.has_grip) continue;
    ++with_grip;
    if (!expected.grip.empty()) worst = std::max(worst, std::abs(m.grip - expected.grip[static_cast<std::size_t>(i)]));
  }
  ASSERT_FALSE(expected.grip.empty());  // the clip's left hand has thumb and index geometry too
  EXPECT_GT(with_grip, 0u);
  EXPECT_LT(worst, 2e-5);
}

TEST(SuitStreams, NoitomDamagedDatagramsAreRejectedByReason) {
  const std::string path = clipPath("cmu_141_16_wave_hello.bvh");
  const std::string text = teleomap::readTextFile(path);
  tio::BvhLayout layout;
  tio::parseBvhWithLayout(text, path, layout);
  const std::size_t nv = static_cast<std::size_t>(layout.total);
  std::vector<float> v(layout.frame_values.begin(), layout.frame_values.begin() + static_cast<long>(nv));
  auto bin = tr::SuitDecoder::noitomFromText(text, path, false, {});
  auto asc = tr::SuitDecoder::noitomFromText(text, path, true, {});
  std::array<std::uint8_t, tr::kMaxSuitDatagram> buf{};
  const std::size_t n = tr::encodeNeuronBinary(1, v, false, false, buf);
  const std::vector<std::uint8_t> base(buf.begin(), buf.begin() + static_cast<long>(n));
  tr::InputMessage m;
  EXPECT_EQ(bin->decode(base, 0, m), tr::SuitError::None);
  EXPECT_EQ(bin->decode({base.begin(), base.begin() + 40}, 0, m), tr::SuitError::Truncated);
  EXPECT_EQ(bin->decode({base.begin(), base.end() - 4}, 0, m), tr::SuitError::Truncated);
  auto longer = base;
  longer.resize(base.size() + 4);
  EXPECT_EQ(bin->decode(longer, 0, m), tr::SuitError::Oversized);
  auto magic = base;
  magic[0] = 0;
  EXPECT_EQ(bin->decode(magic, 0, m), tr::SuitError::BadMagic);
  auto tail = base;
  tail[62] = 0;
  EXPECT_EQ(bin->decode(tail, 0, m), tr::SuitError::BadMagic);
  auto version = base;
  version[5] = 2;  // DataVersion major 2
  EXPECT_EQ(bin->decode(version, 0, m), tr::SuitError::WrongVersion);
  version[5] = 1;
  version[2] = 7;  // build 7 of version 1: fine
  EXPECT_EQ(bin->decode(version, 0, m), tr::SuitError::None);
  std::vector<float> fewer(v.begin(), v.end() - 3);
  const std::size_t nf = tr::encodeNeuronBinary(2, fewer, false, false, buf);
  EXPECT_EQ(bin->decode({buf.data(), nf}, 0, m), tr::SuitError::WrongSegmentCount);
  auto nanv = v;
  nanv[10] = std::numeric_limits<float>::quiet_NaN();
  const std::size_t nn = tr::encodeNeuronBinary(3, nanv, false, false, buf);
  EXPECT_EQ(bin->decode({buf.data(), nn}, 0, m), tr::SuitError::NotFinite);
  // With a reference bone first (6 more values), the same frame.
  std::vector<float> ref(6, 0.0f);
  ref.insert(ref.end(), v.begin(), v.end());
  const std::size_t nr = tr::encodeNeuronBinary(4, ref, false, true, buf);
  tr::InputMessage with_ref;
  EXPECT_EQ(bin->decode({buf.data(), nr}, 0, with_ref), tr::SuitError::None);

  char text_buf[tr::kMaxSuitDatagram];
  const std::size_t na = tr::encodeNeuronAscii(0, "Avatar00", v, text_buf);
  auto ascii = [&](const std::string& s) { return asc->decode({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}, 0, m); };
  const std::string line(text_buf, na);
  EXPECT_EQ(ascii(line), tr::SuitError::None);
  EXPECT_EQ(ascii(line.substr(0, line.size() / 2)), tr::SuitError::Truncated);
  EXPECT_EQ(ascii(line + "0 Avatar00 1 2 ||"), tr::SuitError::Oversized);
  EXPECT_EQ(ascii("hello world"), tr::SuitError::BadMagic);
  EXPECT_EQ(ascii("0 Avatar00 1 2 3 ||"), tr::SuitError::WrongSegmentCount);
  std::string with_nan = line;
  with_nan.replace(with_nan.find(' ', 12), 1, " nan ");
  EXPECT_EQ(ascii(with_nan), tr::SuitError::NotFinite);
  EXPECT_EQ(ascii(line.substr(0, 12) + "x1.5" + line.substr(12)), tr::SuitError::BadMagic);
}

TEST(SuitStreams, DecodingAllocatesNothing) {
  const MvnFixture f = mvnFixture("cmu_141_16_wave_hello.bvh");
  auto x = tr::SuitDecoder::xsens({});
  std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
  tr::mvnSegmentPoses(f.mvn, 100, seg);
  std::array<std::uint8_t, 2048> xb{};
  const std::size_t xn = tr::encodeMvnPose({}, seg, xb);
  const std::string path = clipPath("cmu_141_16_wave_hello.bvh");
  const std::string text = teleomap::readTextFile(path);
  tio::BvhLayout layout;
  tio::parseBvhWithLayout(text, path, layout);
  const std::span<const float> v(layout.frame_values.data(), static_cast<std::size_t>(layout.total));
  auto nb = tr::SuitDecoder::noitomFromText(text, path, false, {});
  auto na = tr::SuitDecoder::noitomFromText(text, path, true, {});
  std::array<std::uint8_t, tr::kMaxSuitDatagram> bb{};
  const std::size_t bn = tr::encodeNeuronBinary(1, v, false, false, bb);
  char ab[tr::kMaxSuitDatagram];
  const std::size_t an = tr::encodeNeuronAscii(0, "Avatar00", v, ab);
  std::array<tr::MvnJointAngle, tr::kMvnJoints> joints;
  tr::mvnJointAngles(f.mvn, 100, joints);
  std::array<std::uint8_t, 2048> jb{};
  const std::size_t jn = tr::encodeMvnJointAngles({}, joints, jb);
  // A gloved suit's sample: body and finger segments in one datagram, and split over two.
  // (cmu_13_26 has thumb and index geometry; its body segments are not those of `seg`, which does not matter here)
  const tio::SkeletonAnimation mvnf = tio::asMvnSegments(tio::readBvhFile(clipPath("cmu_13_26_direct_traffic_wave.bvh")), {}, true);
  std::array<tr::MvnSegmentPose, tio::kMvnFingerSegments> fseg;
  tr::mvnFingerPoses(mvnf, 100, fseg);
  std::vector<tr::MvnSegmentPose> fall(seg.begin(), seg.end());
  fall.insert(fall.end(), fseg.begin(), fseg.end());
  tr::MvnHeader fh;
  fh.finger_segments = 40;
  std::array<std::uint8_t, tr::kMaxSuitDatagram> fb{}, cb{};
  const std::size_t fnb = tr::encodeMvnPose(fh, fall, fb);
  fh.datagram_counter = 0x81;
  const std::size_t cn = tr::encodeMvnPose(fh, fseg, cb);
  tr::InputMessage m;
  teleomap::test::AllocationCounter counter;
  for (int i = 0; i < 50; ++i) {
    ASSERT_EQ(x->decode({xb.data(), xn}, 0, m), tr::SuitError::None);
    ASSERT_EQ(x->decode({jb.data(), jn}, 0, m), tr::SuitError::None);
    ASSERT_EQ(x->decode({jb.data(), jn - 4}, 0, m), tr::SuitError::Truncated);
    ASSERT_EQ(nb->decode({bb.data(), bn}, 0, m), tr::SuitError::None);
    ASSERT_EQ(na->decode({reinterpret_cast<const std::uint8_t*>(ab), an}, 0, m), tr::SuitError::None);
    ASSERT_EQ(x->decode({xb.data(), xn - 3}, 0, m), tr::SuitError::Truncated);
    ASSERT_EQ(x->decode({fb.data(), fnb}, 0, m), tr::SuitError::None);
    ASSERT_TRUE(m.has_grip);
    ASSERT_EQ(x->decode({cb.data(), cn}, 0, m), tr::SuitError::Continuation);
  }
  EXPECT_EQ(counter.count(), 0u);
}

// The loop with an Xsens stream: the real pipeline, a clip streamed with damaged datagrams mixed
// in; each is counted by reason (the loop's verdicts and the decoder's reasons, in the status
// datagram too), tracking goes on, and the cycles allocate nothing.
TEST(SuitStreams, ControlLoopCountsDamagedSuitDatagramsAndAllocatesNothing) {
  const MvnFixture f = mvnFixture("cmu_141_16_wave_hello.bvh");
  auto dec = tr::SuitDecoder::xsens({});
  dec->enableLiveCalibration("tpose", "");
  teleomap::cycle::TeleopPipeline pipeline(teleomap::cycle::TeleopConfig{});
  tr::UdpSocket receiver;
  receiver.bind({"127.0.0.1", 0});
  tr::ServeConfig c;
  c.rate = 500;
  c.listen = {"127.0.0.1", 0};
  c.send_to = tr::Endpoint{"127.0.0.1", receiver.boundPort()};
  c.input_limits.lower.assign(7, -6.0);
  c.input_limits.upper.assign(7, 6.0);
  // The sender's suit clock runs at 5 ms per datagram whatever the scheduler does; on a loaded
  // machine its sleeps run long and the validator would call later datagrams stale (measured: 24
  // and 30 of 80 at load 10). Staleness is not what this test is about.
  c.input_limits.max_age = 10.0;
  c.suit = dec.get();
  tr::ControlLoop loop(c, pipeline);
  const sockaddr_in server = tr::toSockaddr({"127.0.0.1", loop.listenPort()});
  std::atomic<bool> stop{false};
  std::string status;
  std::thread sender([&] {
    tr::UdpSocket s;
    std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
    std::array<std::uint8_t, 2048> buf{};
    for (int i = 0; i < 80; ++i) {
      tr::mvnSegmentPoses(f.mvn, i, seg);
      tr::MvnHeader h;
      h.sample_counter = static_cast<std::uint32_t>(i + 1);
      h.time_code = static_cast<std::uint32_t>(5 * i);
      const std::size_t n = tr::encodeMvnPose(h, seg, buf);
      s.send({buf.data(), n}, server);
      if (i == 40) {
        s.send({buf.data(), n - 5}, server);                                     // truncated
        auto bad = buf;
        bad[17] = 19;                                                             // 19 body segments
        s.send({bad.data(), n}, server);
        bad = buf;
        for (int k = 0; k < 4; ++k) bad[24 + 4 + static_cast<std::size_t>(k)] = 0xFF;  // NaN position
        s.send({bad.data(), n}, server);
        bad = buf;
        bad[5] = '1';                                                             // MXTP01
        s.send({bad.data(), n}, server);
        const std::vector<std::uint8_t> huge(tr::kMaxSuitDatagram + 100, 'M');     // oversized
        s.send(huge, server);
        const std::string angles = R"({"seq":1,"t":0,"q":[0,0,0,0,0,0,0]})";       // not the suit's
        s.send({reinterpret_cast<const std::uint8_t*>(angles.data()), angles.size()}, server);
        const std::string calibrate = R"({"type":"calibrate"})";                  // a live calibration
        s.send({reinterpret_cast<const std::uint8_t*>(calibrate.data()), calibrate.size()}, server);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const std::string req = R"({"type":"status"})";
    s.send({reinterpret_cast<const std::uint8_t*>(req.data()), req.size()}, server);
    if (s.waitReadable(1.0)) {
      std::uint8_t rb[4096];
      sockaddr_in from{};
      bool trunc = false;
      const long n = s.receive(rb, from, trunc);
      if (n > 0) status.assign(reinterpret_cast<char*>(rb), static_cast<std::size_t>(n));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    stop = true;
  });
  const std::size_t allocations = teleomap::test::allocationsOfCycles(loop, stop);
  sender.join();
  EXPECT_EQ(allocations, 0u);
  const auto& in = loop.summary().input;
  std::string verdicts;
  for (std::size_t v = 0; v < tr::kVerdictCount; ++v) verdicts += std::string(tr::toString(static_cast<tr::Verdict>(v))) + "=" + std::to_string(in.by_verdict[v]) + " ";
  EXPECT_GE(in.accepted(), 75u) << verdicts;
  EXPECT_EQ(in.by_verdict[static_cast<std::size_t>(tr::Verdict::WrongCount)], 1u);
  EXPECT_EQ(in.by_verdict[static_cast<std::size_t>(tr::Verdict::NotFinite)], 1u);
  EXPECT_EQ(in.by_verdict[static_cast<std::size_t>(tr::Verdict::Malformed)], 4u);  // truncated, type, oversized, JSON angles
  const auto& r = dec->counters().by_reason;
  EXPECT_EQ(r[static_cast<std::size_t>(tr::SuitError::Truncated)], 1u);
  EXPECT_EQ(r[static_cast<std::size_t>(tr::SuitError::WrongSegmentCount)], 1u);
  EXPECT_EQ(r[static_cast<std::size_t>(tr::SuitError::NotFinite)], 1u);
  EXPECT_EQ(r[static_cast<std::size_t>(tr::SuitError::WrongType)], 1u);
  EXPECT_EQ(r[static_cast<std::size_t>(tr::SuitError::Oversized)], 1u);
  EXPECT_NE(status.find("\"suit\":{\"format\":\"xsens\""), std::string::npos) << status;
  EXPECT_NE(status.find("\"wrong_segment_count\":1"), std::string::npos) << status;
  EXPECT_EQ(loop.summary().limit_violations, 0u);
  EXPECT_GT(loop.summary().commands_sent, 100u);
  EXPECT_EQ(loop.summary().calibration_requests, 1u);
  EXPECT_EQ(dec->calibrations(), 1u);  // fitted off the cycle, applied in it without allocating
  EXPECT_NE(status.find("\"calibrations\":1"), std::string::npos) << status;
}

// Live calibration: a suit whose hand segment's axes are turned away from MVN's convention reads
// the hand wrong in a T-pose; after a {"type":"calibrate"} while the operator holds the T-pose, the
// same posture reads as the model's T-pose (q5..q7 = 0: palm down, straight wrist), the
// references are saved to a file that a decoder made with --calibration reads the same way.
TEST(SuitStreams, LiveCalibrationFixesTheHandReferenceAndIsSaved) {
  const tio::SkeletonAnimation model = tio::mvnSkeleton();
  std::vector<Eigen::Quaterniond> gr;
  std::vector<Eigen::Vector3d> gp;
  tio::globalPose(model, 0, gr, gp);
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  auto datagram = [&](const Eigen::Quaterniond& hand, std::array<std::uint8_t, 2048>& out) {
    std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
    for (std::size_t s = 0; s < tio::kMvnSegments; ++s) {
      seg[s].id = static_cast<std::int32_t>(s + 1);
      const Eigen::Quaterniond q = s == 10 ? hand : gr[s];  // 10: RightHand
      seg[s].quaternion = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
      for (int k = 0; k < 3; ++k) seg[s].position[static_cast<std::size_t>(k)] = static_cast<float>(gp[s][k]);
    }
    return tr::encodeMvnPose({}, seg, out);
  };
  std::array<std::uint8_t, 2048> buf{}, canonical{};
  const std::size_t n = datagram(turned, buf);
  const std::size_t nc = datagram(gr[10], canonical);
  // The T-pose as the model reads it (palm down, elbow pit forward: q5 = 90 deg, straight wrist).
  tr::InputMessage tpose;
  ASSERT_EQ(tr::SuitDecoder::xsens({})->decode({canonical.data(), nc}, 0, tpose), tr::SuitError::None);
  EXPECT_NEAR(tpose.q[4], M_PI / 2, 1e-6);
  EXPECT_NEAR(tpose.q[5], 0.0, 1e-6);
  EXPECT_NEAR(tpose.q[6], 0.0, 1e-6);
  const std::string saved = (fs::temp_directory_path() / "teleomap_live_calibration.json").string();
  fs::remove(saved);
  auto dec = tr::SuitDecoder::xsens({});
  EXPECT_FALSE(dec->requestCalibration());  // not enabled yet
  dec->enableLiveCalibration("tpose", saved);
  tr::InputMessage before, after;
  ASSERT_EQ(dec->decode({buf.data(), n}, 0, before), tr::SuitError::None);
  double wrist_before = 0;
  for (int k = 4; k < 7; ++k) wrist_before = std::max(wrist_before, std::abs(before.q[static_cast<std::size_t>(k)] - tpose.q[static_cast<std::size_t>(k)]));
  EXPECT_GT(wrist_before, 0.3);  // the turned hand axes read as a turned hand
  ASSERT_TRUE(dec->requestCalibration());
  EXPECT_FALSE(dec->requestCalibration());  // one at a time
  for (int i = 0; i < 400 && dec->calibrations() == 0; ++i) {
    ASSERT_EQ(dec->decode({buf.data(), n}, 0, after), tr::SuitError::None);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(dec->calibrations(), 1u);
  ASSERT_EQ(dec->decode({buf.data(), n}, 0, after), tr::SuitError::None);
  for (int k = 4; k < 7; ++k) EXPECT_NEAR(after.q[static_cast<std::size_t>(k)], tpose.q[static_cast<std::size_t>(k)], 1e-5) << "q" << k + 1;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(after.q[static_cast<std::size_t>(k)], before.q[static_cast<std::size_t>(k)], 1e-5) << "q" << k + 1;
  // The saved calibration, loaded at start-up, reads the same posture the same way.
  ASSERT_TRUE(fs::exists(saved));
  tio::MotionLoadOptions o;
  o.calibration_file = saved;
  auto loaded = tr::SuitDecoder::xsens(o);
  tr::InputMessage again;
  ASSERT_EQ(loaded->decode({buf.data(), n}, 0, again), tr::SuitError::None);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(again.q[static_cast<std::size_t>(k)], after.q[static_cast<std::size_t>(k)], 1e-9);
  EXPECT_EQ(dec->calibrationFailures(), 0u);
  EXPECT_THROW(tr::SuitDecoder::xsens({})->enableLiveCalibration("/nonexistent/pose.csv", ""), teleomap::InputError);
}

// The automatic calibration at the start of a stream (serve --auto-calibration on): a suit whose
// hand axes are turned 110 deg from what the references assume (a synthetic rig, its rest pose a
// T-pose), the operator holding an N-pose for the first second. The decoder finds the hold on the
// frame the file import would (frame 30 at 60 Hz), calibrates there, and from then on streams the
// true angles; watching allocates nothing.
TEST(SuitStreams, AutoCalibrationAtTheStartOfAStream) {
  namespace tt = teleomap::test;
  tt::SyntheticRig rig;
  rig.hand_rest_roll = -110 * M_PI / 180;
  const auto truth = tt::holdThenMove(tt::anglesDeg(-90, 0, 0, 10, 90, 0, 0), 1.0, 3.0, rig.rate,
                                      tt::anglesDeg(35, 20, 30, 10, 45, 30, 15), M_PI / 180, {0});
  const std::string text = tt::syntheticBvh(truth, rig);
  tio::BvhLayout layout;
  const tio::SkeletonAnimation clip = tio::parseBvhWithLayout(text, "synthetic.bvh", layout);
  const tio::SkeletonAnimation mvn = tio::asMvnSegments(clip);
  for (const bool xsens : {false, true}) {
    // Noitom: the broadcast's skeleton is the BVH header (its rest pose: the wrong hand reference).
    auto dec = xsens ? tr::SuitDecoder::xsens({})
                     : tr::SuitDecoder::noitomFromText(text.substr(0, text.find("MOTION")), "skeleton.bvh", false, {});
    dec->enableLiveCalibration("tpose", "");
    dec->enableAutoCalibration();
    std::array<tr::MvnSegmentPose, tio::kMvnSegments> seg;
    std::vector<std::array<std::uint8_t, tr::kMaxSuitDatagram>> datagrams(truth.size());
    std::vector<std::size_t> sizes(truth.size());
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (xsens) {
        tr::mvnSegmentPoses(mvn, static_cast<int>(i), seg);
        tr::MvnHeader h;
        h.sample_counter = static_cast<std::uint32_t>(i);
        h.time_code = static_cast<std::uint32_t>(std::lround(1000.0 * static_cast<double>(i) / rig.rate));
        sizes[i] = tr::encodeMvnPose(h, seg, datagrams[i]);
      } else {
        const std::size_t nv = static_cast<std::size_t>(layout.total);
        sizes[i] = tr::encodeNeuronBinary(static_cast<std::uint32_t>(i), {layout.frame_values.data() + i * nv, nv}, false,
                                          false, datagrams[i]);
      }
    }
    auto decode = [&](std::size_t i, tr::InputMessage& m) {
      return dec->decode({datagrams[i].data(), sizes[i]}, static_cast<double>(i) / rig.rate, m);  // Noitom: receive time
    };
    tr::InputMessage m;
    std::size_t allocations = 0;
    {
      teleomap::test::AllocationCounter counter;
      for (std::size_t i = 0; i <= 30; ++i) ASSERT_EQ(decode(i, m), tr::SuitError::None) << i;
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0u) << (xsens ? "xsens" : "noitom");
    EXPECT_GT(std::abs(std::remainder(m.q[4] - truth[30][4], 2 * M_PI)), 1.0);  // read with the wrong hand reference
    const tio::HeldPosture& a = dec->autoCalibration();
    ASSERT_TRUE(a.found);
    EXPECT_EQ(a.frame, 30);
    EXPECT_EQ(a.posture, tio::CalibrationPosture::NPose);
    for (int k = 0; k < 400 && dec->calibrations() == 0; ++k) {  // the worker fits the references off the cycle
      ASSERT_EQ(decode(31, m), tr::SuitError::None);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(dec->calibrations(), 1u);
    double worst = 0;
    for (std::size_t i = 31; i < truth.size(); ++i) {
      ASSERT_EQ(decode(i, m), tr::SuitError::None) << i;
      for (std::size_t k = 0; k < 7; ++k) worst = std::max(worst, std::abs(std::remainder(m.q[k] - truth[i][static_cast<int>(k)], 2 * M_PI)));
    }
    EXPECT_LT(worst, 1e-4) << (xsens ? "xsens" : "noitom");  // float32 on the wire
    EXPECT_FALSE(dec->autoCalibrationSkipped());
  }
}

// The same with joint angles: all joints at zero (the model's calibration pose) but the wrist,
// turned as above; the calibration frame is rebuilt from the joint angles, all segments.
TEST(SuitStreams, LiveCalibrationWorksOnAJointAngleStream) {
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  std::array<tr::MvnJointAngle, tr::kMvnJoints> joints;
  tr::mvnJointAngles(tio::mvnSkeleton(), 0, joints);
  const auto wrist = tr::mvnJointAnglesOf(turned);
  for (std::size_t k = 0; k < 3; ++k) joints[9].angles[k] = static_cast<float>(wrist[k]);  // 9: RightWrist (child 11)
  ASSERT_EQ(joints[9].child_point, 256u * 11);
  std::array<std::uint8_t, 2048> buf{};
  const std::size_t n = tr::encodeMvnJointAngles({}, joints, buf);
  tr::InputMessage tpose, before, after;
  tr::mvnJointAngles(tio::mvnSkeleton(), 0, joints);
  std::array<std::uint8_t, 2048> zero{};
  ASSERT_EQ(tr::SuitDecoder::xsens({})->decode({zero.data(), tr::encodeMvnJointAngles({}, joints, zero)}, 0, tpose), tr::SuitError::None);
  EXPECT_NEAR(tpose.q[4], M_PI / 2, 1e-6);
  auto dec = tr::SuitDecoder::xsens({});
  dec->enableLiveCalibration("tpose", "");
  ASSERT_EQ(dec->decode({buf.data(), n}, 0, before), tr::SuitError::None);
  double wrist_before = 0;
  for (std::size_t k = 4; k < 7; ++k) wrist_before = std::max(wrist_before, std::abs(before.q[k] - tpose.q[k]));
  EXPECT_GT(wrist_before, 0.3);
  ASSERT_TRUE(dec->requestCalibration());
  for (int i = 0; i < 400 && dec->calibrations() == 0; ++i) {
    ASSERT_EQ(dec->decode({buf.data(), n}, 0, after), tr::SuitError::None);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(dec->calibrations(), 1u);
  ASSERT_EQ(dec->decode({buf.data(), n}, 0, after), tr::SuitError::None);
  for (std::size_t k = 4; k < 7; ++k) EXPECT_NEAR(after.q[k], tpose.q[k], 1e-5) << "q" << k + 1;
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(after.q[k], before.q[k], 1e-5) << "q" << k + 1;
  EXPECT_EQ(dec->calibrationFailures(), 0u);
}

TEST(SuitStreams, BadSetUpFailsWithAClearError) {
  EXPECT_THROW(tr::parseInputFormat("mvn"), teleomap::InputError);
  EXPECT_EQ(tr::parseInputFormat("noitom-ascii"), tr::InputFormat::NoitomAscii);
  EXPECT_THROW(tr::SuitDecoder::noitomFromText("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n}\n", "x.bvh", false, {}),
               teleomap::InputError);
  EXPECT_THROW(tr::SuitDecoder::noitom("/nonexistent/skeleton.bvh", false, {}), teleomap::InputError);
  tio::MotionLoadOptions o;
  o.calibration_file = "/nonexistent/cal.json";
  EXPECT_THROW(tr::SuitDecoder::xsens(o), teleomap::InputError);
  // Suits do not sign: a key with a suit stream is refused up front.
  auto dec = tr::SuitDecoder::xsens({});
  teleomap::cycle::TeleopPipeline pipeline(teleomap::cycle::TeleopConfig{});
  tr::ServeConfig c;
  c.listen = {"127.0.0.1", 0};
  c.input_limits.lower.assign(7, -3.0);
  c.input_limits.upper.assign(7, 3.0);
  c.suit = dec.get();
  c.key = tr::AuthKey{};
  EXPECT_THROW(tr::ControlLoop(c, pipeline), teleomap::InputError);
}

}  // namespace

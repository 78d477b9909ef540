// Xsens MVN network streaming (suit_streams.hpp): the pose (MXTP02) and joint-angle (MXTP20)
// datagrams, encoded for senders and tests and decoded by SuitDecoder; big-endian.
#include "teleomap/runtime/suit_streams.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>

#include "fixed_writer.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/io/calibration.hpp"
#include "teleomap/io/grasp_aperture.hpp"

#include "byte_order.hpp"

namespace teleomap::runtime {

using namespace detail;  // the byte order helpers (byte_order.hpp)

std::size_t encodeMvnPose(MvnHeader h, std::span<const MvnSegmentPose> segments, std::span<std::uint8_t> out) {
  const std::size_t payload = segments.size() * kMvnPoseItemBytes;
  if (segments.size() > 255 || kMvnHeaderBytes + payload > out.size()) return 0;
  std::uint8_t* p = out.data();
  std::memcpy(p, "MXTP", 4);
  p[4] = static_cast<std::uint8_t>(h.type[0]);
  p[5] = static_cast<std::uint8_t>(h.type[1]);
  putBe32(p + 6, h.sample_counter);
  p[10] = h.datagram_counter;
  p[11] = static_cast<std::uint8_t>(segments.size());
  putBe32(p + 12, h.time_code);
  p[16] = h.character_id;
  p[17] = h.body_segments;
  p[18] = h.props;
  p[19] = h.finger_segments;
  p[20] = p[21] = 0;
  p[22] = static_cast<std::uint8_t>(payload >> 8);
  p[23] = static_cast<std::uint8_t>(payload);
  std::uint8_t* q = p + kMvnHeaderBytes;
  for (const MvnSegmentPose& s : segments) {
    putBe32(q, static_cast<std::uint32_t>(s.id));
    for (int k = 0; k < 3; ++k) putBe32(q + 4 + 4 * k, std::bit_cast<std::uint32_t>(s.position[static_cast<std::size_t>(k)]));
    for (int k = 0; k < 4; ++k) putBe32(q + 16 + 4 * k, std::bit_cast<std::uint32_t>(s.quaternion[static_cast<std::size_t>(k)]));
    q += kMvnPoseItemBytes;
  }
  return kMvnHeaderBytes + payload;
}

void mvnSegmentPoses(const io::SkeletonAnimation& mvn, int frame, std::array<MvnSegmentPose, io::kMvnSegments>& out) {
  if (mvn.joints.size() != io::kMvnSegments && mvn.joints.size() != io::kMvnSegments + io::kMvnFingerSegments) throw InputError(mvn.source + ": not an animation of the 23 MVN segments");
  std::vector<Eigen::Quaterniond> r;
  std::vector<Eigen::Vector3d> p;
  io::globalPose(mvn, frame, r, p);
  for (std::size_t s = 0; s < io::kMvnSegments; ++s) {
    out[s].id = static_cast<std::int32_t>(s + 1);
    const Eigen::Quaterniond q = r[s].normalized();
    out[s].quaternion = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
                         static_cast<float>(q.z())};
    for (int k = 0; k < 3; ++k) out[s].position[static_cast<std::size_t>(k)] = static_cast<float>(p[s][k]);
  }
}

void mvnFingerPoses(const io::SkeletonAnimation& mvn, int frame, std::array<MvnSegmentPose, io::kMvnFingerSegments>& out,
                    int props) {
  if (mvn.joints.size() != io::kMvnSegments + io::kMvnFingerSegments) {
    throw InputError(mvn.source + ": no MVN finger segments (io::asMvnSegments with fingers)");
  }
  std::vector<Eigen::Quaterniond> r;
  std::vector<Eigen::Vector3d> p;
  io::globalPose(mvn, frame, r, p);
  for (std::size_t k = 0; k < io::kMvnFingerSegments; ++k) {
    const std::size_t s = io::kMvnSegments + k;
    out[k].id = static_cast<std::int32_t>(24 + props + static_cast<int>(k));
    const Eigen::Quaterniond q = r[s].normalized();
    out[k].quaternion = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
                         static_cast<float>(q.z())};
    for (int c = 0; c < 3; ++c) out[k].position[static_cast<std::size_t>(c)] = static_cast<float>(p[s][c]);
  }
}

std::string_view toString(MvnJointZero z) { return z == MvnJointZero::NPose ? "npose" : "tpose"; }

MvnJointZero parseMvnJointZero(const std::string& s) {
  if (s == "npose") return MvnJointZero::NPose;
  if (s == "tpose") return MvnJointZero::TPose;
  throw InputError(fmt::format("--mvn-joint-zero: '{}' is not a pose; give npose or tpose", s));
}

namespace {
// D of each MVN segment (above): the arms' upper arm, forearm and hand, from hanging to sideways.
std::array<Eigen::Quaterniond, io::kMvnSegments> zeroTurns(MvnJointZero zero) {
  std::array<Eigen::Quaterniond, io::kMvnSegments> d;
  d.fill(Eigen::Quaterniond::Identity());
  if (zero == MvnJointZero::NPose) {
    for (std::size_t s : {8u, 9u, 10u}) d[s] = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX());  // right
    for (std::size_t s : {12u, 13u, 14u}) d[s] = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());  // left
  }
  return d;
}
}  // namespace

Eigen::Quaterniond mvnJointRotation(double x_deg, double y_deg, double z_deg) noexcept {
  // Ry(-z) Rx(x) Rz(y): the ZXY sequence about the ISB axes Z = -y, X = x, Y = z of the pose
  // datagram's segment axes (half angles, one sin/cos pair each).
  constexpr double kHalf = 0.5 * 3.14159265358979323846 / 180.0;
  const double cz = std::cos(kHalf * z_deg), sz = std::sin(kHalf * z_deg);
  const double cx = std::cos(kHalf * x_deg), sx = std::sin(kHalf * x_deg);
  const double cy = std::cos(kHalf * y_deg), sy = std::sin(kHalf * y_deg);
  return Eigen::Quaterniond(cz, 0, -sz, 0) * Eigen::Quaterniond(cx, sx, 0, 0) * Eigen::Quaterniond(cy, 0, 0, sy);
}

std::array<double, 3> mvnJointAnglesOf(const Eigen::Quaterniond& relative) {
  // C^T R C with C = [x, z, -y] (the ISB axes in the pose datagram's), then R = Rz(a) Rx(b) Ry(c).
  Eigen::Matrix3d c;
  c << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Matrix3d r = c.transpose() * relative.normalized().toRotationMatrix() * c;
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  const double x = std::asin(std::clamp(r(2, 1), -1.0, 1.0));
  const double y = std::atan2(-r(2, 0), r(2, 2));
  const double z = std::atan2(-r(0, 1), r(1, 1));
  return {kDeg * x, kDeg * y, kDeg * z};
}

std::size_t encodeMvnJointAngles(MvnHeader h, std::span<const MvnJointAngle> joints, std::span<std::uint8_t> out) {
  const std::size_t payload = joints.size() * kMvnJointItemBytes;
  if (joints.size() > 255) return 0;
  h.type = {'2', '0'};
  // The header as the pose datagram's (no items), then the joints.
  std::array<std::uint8_t, kMvnHeaderBytes> head{};
  encodeMvnPose(h, {}, head);
  if (kMvnHeaderBytes + payload > out.size()) return 0;
  std::uint8_t* p = out.data();
  std::memcpy(p, head.data(), kMvnHeaderBytes);
  p[11] = static_cast<std::uint8_t>(joints.size());
  p[22] = static_cast<std::uint8_t>(payload >> 8);
  p[23] = static_cast<std::uint8_t>(payload);
  std::uint8_t* q = p + kMvnHeaderBytes;
  for (const MvnJointAngle& j : joints) {
    putBe32(q, j.parent_point);
    putBe32(q + 4, j.child_point);
    for (int k = 0; k < 3; ++k) putBe32(q + 8 + 4 * k, std::bit_cast<std::uint32_t>(j.angles[static_cast<std::size_t>(k)]));
    q += kMvnJointItemBytes;
  }
  return kMvnHeaderBytes + payload;
}

void mvnJointAngles(const io::SkeletonAnimation& mvn, int frame, std::array<MvnJointAngle, kMvnJoints>& out,
                    MvnJointZero zero) {
  if (mvn.joints.size() != io::kMvnSegments) throw InputError(mvn.source + ": not an animation of the 23 MVN segments");
  std::vector<Eigen::Quaterniond> r;
  std::vector<Eigen::Vector3d> p;
  io::globalPose(mvn, frame, r, p);
  const auto& parent = io::mvnSegmentParents();
  const auto d = zeroTurns(zero);
  for (std::size_t s = 1; s < io::kMvnSegments; ++s) {
    const std::size_t pa = static_cast<std::size_t>(parent[s]);
    MvnJointAngle& j = out[s - 1];
    j.parent_point = static_cast<std::uint32_t>(256 * (pa + 1));
    j.child_point = static_cast<std::uint32_t>(256 * (s + 1));
    // R_N = D_parent^T R_T D_child (the inverse of the decoder's turn).
    const auto a = mvnJointAnglesOf(d[pa].conjugate() * (r[pa].conjugate() * r[s]) * d[s]);
    for (std::size_t k = 0; k < 3; ++k) j.angles[k] = static_cast<float>(a[k]);
  }
}

std::unique_ptr<SuitDecoder> SuitDecoder::xsens(const io::MotionLoadOptions& options, MvnJointZero zero) {
  std::unique_ptr<SuitDecoder> d(new SuitDecoder(InputFormat::Xsens, io::mvnSkeleton(), options));
  d->zero_turn_ = zeroTurns(zero);
  d->xsens_left_ = options.left_arm;
  d->grip_closed_ = options.grip_closed_deg * M_PI / 180.0;
  d->grip_open_ = options.grip_open_deg * M_PI / 180.0;
  d->grip_source_ = fmt::format(
      "thumb-index angle at the {0} carpus (MVN finger-tracking segments: {0} carpus, first and second distal "
      "phalange), {1:g}..{2:g} deg = closed..open, when the pose stream carries finger tracking (40 finger segments); "
      "without it the gripper holds",
      options.left_arm ? "left" : "right", options.grip_closed_deg, options.grip_open_deg);
  const io::SkeletonAnimation model = io::mvnSkeleton();
  for (std::size_t s = 0; s < io::kMvnSegments; ++s) {
    d->segment_joint_[s] = d->arm_.jointIndex(io::mvnSegmentNames()[s]);
    d->segment_offset_[s] = model.joints[s].rest_translation;
  }
  for (const int j : d->arm_.chain()) {
    for (std::size_t s = 0; s < io::kMvnSegments; ++s) {
      if (d->segment_joint_[s] == j) d->segment_in_chain_[s] = 1;
    }
  }
  return d;
}

SuitError SuitDecoder::decodeXsens(std::span<const std::uint8_t> b, InputMessage& out) noexcept {
  if (b.size() < kMvnHeaderBytes) return b.size() >= 4 && std::memcmp(b.data(), "MXTP", 4) != 0 ? SuitError::BadMagic : SuitError::Truncated;
  if (std::memcmp(b.data(), "MXTP", 4) != 0) return SuitError::BadMagic;
  const bool pose = b[4] == '0' && b[5] == '2';
  const bool joint_angles = b[4] == '2' && b[5] == '0';
  if (!pose && !joint_angles) return SuitError::WrongType;
  const std::size_t item_bytes = pose ? kMvnPoseItemBytes : kMvnJointItemBytes;
  const std::uint8_t* h = b.data();
  const std::uint32_t sample = be32(h + 6);
  const std::uint8_t datagram = h[10];
  const std::size_t items = h[11];
  const std::uint32_t time_code = be32(h + 12);
  const int character = h[16];
  const std::size_t body = h[17], props = h[18], fingers = h[19];
  const std::size_t payload_field = be16(h + 22);
  const std::size_t payload = b.size() - kMvnHeaderBytes;
  // The payload size (0 from MVN before 2019) and the item count must both match the datagram.
  const std::size_t declared = payload_field != 0 ? payload_field : items * item_bytes;
  if (declared > payload || items * item_bytes > payload) return SuitError::Truncated;
  if (declared < payload || items * item_bytes < payload) return SuitError::Oversized;
  if (character_ >= 0 && character != character_) return SuitError::OtherCharacter;
  const std::size_t max_id = std::max<std::size_t>(io::kMvnSegments + props + fingers, io::kMvnSegments);
  // Finger tracking (header: 40 segments, both hands; the specification allows 0 or 40): the
  // streamed arm's hand, after the body segments, the props and (right arm) the left hand's 20.
  const bool with_fingers = pose && fingers == io::kMvnFingerSegments;
  const std::size_t first_finger = io::kMvnSegments + 1 + props + (xsens_left_ ? 0 : io::kMvnFingersPerHand);
  if ((datagram & 0x7F) != 0) {  // a later datagram of a split sample: only its finger segments are read
    if (with_fingers) xsensFingers(h + kMvnHeaderBytes, items, sample, first_finger);
    return SuitError::Continuation;
  }
  if (body != 0 && body != io::kMvnSegments) return SuitError::WrongSegmentCount;
  const SuitError e = pose ? xsensPose(h + kMvnHeaderBytes, items, max_id) : xsensJointAngles(h + kMvnHeaderBytes, items, max_id);
  if (e != SuitError::None) return e;
  if (with_fingers) xsensFingers(h + kMvnHeaderBytes, items, sample, first_finger);
  if (character_ < 0) character_ = character;
  out.seq = sample;
  out.t = 1e-3 * static_cast<double>(time_code);
  const SuitError f = finish(out);
  if (f != SuitError::None) return f;
  // This sample's aperture, or the previous sample's when its fingers came in a later datagram of
  // it (one sample late); an older one is not used.
  if (grip_ready_ && (grip_sample_ == sample || (have_last_sample_ && grip_sample_ == last_sample_))) {
    out.has_grip = true;
    out.grip = grip_value_;
    grip_ready_ = false;
    ++xsens_grips_;
  }
  last_sample_ = sample;
  have_last_sample_ = true;
  return f;
}

void SuitDecoder::xsensFingers(const std::uint8_t* items, std::size_t count, std::uint32_t sample,
                               std::size_t first_finger_id) noexcept {
  if (finger_seen_ != 0 && finger_sample_ != sample) finger_seen_ = 0;  // a sample left incomplete
  finger_sample_ = sample;
  const std::array<std::size_t, 3> want = {first_finger_id + io::kMvnCarpus, first_finger_id + io::kMvnThumbDistal,
                                           first_finger_id + io::kMvnIndexDistal};
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* q = items + i * kMvnPoseItemBytes;
    const std::uint32_t id = be32(q);
    for (std::size_t k = 0; k < 3; ++k) {
      if (id != want[k]) continue;
      const Eigen::Vector3d v(beFloat(q + 4), beFloat(q + 8), beFloat(q + 12));
      if (!v.allFinite()) return;  // the body's own check rejects such a datagram; a continuation is only skipped
      finger_p_[k] = v;
      finger_seen_ |= 1u << k;
    }
  }
  if (finger_seen_ != 7u) return;
  finger_seen_ = 0;
  // The angle at the carpus between the thumb's and the index finger's distal phalanges, as
  // io::graspAperture measures it at the hand between the tips.
  const Eigen::Vector3d a = finger_p_[1] - finger_p_[0], b = finger_p_[2] - finger_p_[0];
  if (!(a.norm() > 1e-4 && b.norm() > 1e-4)) return;  // [m] a finger at the carpus (no finger tracking): no angle
  const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
  if (!std::isfinite(angle)) return;
  grip_value_ = std::clamp((angle - grip_closed_) / (grip_open_ - grip_closed_), 0.0, 1.0);
  grip_sample_ = sample;
  grip_ready_ = true;
}

SuitError SuitDecoder::xsensPose(const std::uint8_t* items, std::size_t count, std::size_t max_id) noexcept {
  seen_.fill(0);
  auto rot = arm_.globalRotations();
  auto pos = arm_.globalPositions();
  std::size_t body_seen = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* q = items + i * kMvnPoseItemBytes;
    const std::int32_t id = static_cast<std::int32_t>(be32(q));
    if (id < 1 || static_cast<std::size_t>(id) > max_id) return SuitError::BadSegment;
    float v[7];
    for (int k = 0; k < 7; ++k) v[k] = beFloat(q + 4 + 4 * k);
    for (float x : v) {
      if (!std::isfinite(x)) return SuitError::NotFinite;
    }
    if (static_cast<std::size_t>(id) > io::kMvnSegments) continue;  // a prop or finger segment
    const std::size_t s = static_cast<std::size_t>(id - 1);
    if (seen_[s]) return SuitError::BadSegment;
    seen_[s] = 1;
    ++body_seen;
    const Eigen::Quaterniond quat(v[3], v[4], v[5], v[6]);
    const double norm = quat.norm();
    if (!(norm > 0.9 && norm < 1.1)) return SuitError::BadRotation;
    const std::size_t j = static_cast<std::size_t>(segment_joint_[s]);
    rot[j] = quat.normalized();
    pos[j] = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (body_seen != io::kMvnSegments) return SuitError::WrongSegmentCount;
  joint_angle_frame_ = false;
  return SuitError::None;
}

SuitError SuitDecoder::xsensJointAngles(const std::uint8_t* items, std::size_t count, std::size_t max_id) noexcept {
  // A joint is an item whose child segment's parent in the MVN model is its parent segment; other
  // pairs (MVN's ergonomic angles such as T8_Head, finger and prop joints) are checked and skipped.
  const auto& parent = io::mvnSegmentParents();
  seen_.fill(0);
  std::size_t joints = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* q = items + i * kMvnJointItemBytes;
    const std::uint32_t parent_seg = be32(q) >> 8, child_seg = be32(q + 4) >> 8;
    if (parent_seg > max_id || child_seg < 1 || child_seg > max_id) return SuitError::BadSegment;
    float v[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = beFloat(q + 8 + 4 * k);
      if (!std::isfinite(v[k])) return SuitError::NotFinite;
      if (!(std::abs(v[k]) <= 720.0f)) return SuitError::BadRotation;  // Euler angles lie within +-180 deg
    }
    if (child_seg > io::kMvnSegments) continue;
    const std::size_t s = child_seg - 1;
    if (parent[s] < 0 || static_cast<std::uint32_t>(parent[s] + 1) != parent_seg) continue;
    if (seen_[s]) return SuitError::BadSegment;
    seen_[s] = 1;
    ++joints;
    joint_deg_[s] = {v[0], v[1], v[2]};
  }
  if (joints != kMvnJoints) return SuitError::WrongSegmentCount;
  rebuildFromJointAngles(false);
  return SuitError::None;
}

void SuitDecoder::rebuildFromJointAngles(bool all_segments) noexcept {
  // The model's segments from the pelvis (identity, at its rest position) outwards, parents first.
  const auto& parent = io::mvnSegmentParents();
  auto rot = arm_.globalRotations();
  auto pos = arm_.globalPositions();
  for (std::size_t s = 0; s < io::kMvnSegments; ++s) {
    if (!all_segments && !segment_in_chain_[s]) continue;
    const std::size_t j = static_cast<std::size_t>(segment_joint_[s]);
    if (parent[s] < 0) {
      rot[j] = Eigen::Quaterniond::Identity();
      pos[j] = segment_offset_[s];
      continue;
    }
    const std::size_t a = static_cast<std::size_t>(segment_joint_[static_cast<std::size_t>(parent[s])]);
    const auto& d = joint_deg_[s];
    pos[j] = pos[a] + rot[a] * segment_offset_[s];
    const Eigen::Quaterniond relative =
        zero_turn_[static_cast<std::size_t>(parent[s])] * mvnJointRotation(d[0], d[1], d[2]) * zero_turn_[s].conjugate();
    rot[j] = (rot[a] * relative).normalized();
  }
  joint_angle_frame_ = true;
}

}  // namespace teleomap::runtime

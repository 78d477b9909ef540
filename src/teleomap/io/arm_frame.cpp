#include "teleomap/io/arm_frame.hpp"

namespace teleomap::io {

ArmFrameStatus armFrameAngles(const ArmFramePose& f, const ArmFrameReferences& r, const human::ArmAngles* previous,
                              const human::ArmAngles& lo, const human::ArmAngles& hi, human::ArmAngles& q,
                              human::DecompositionInfo* info, human::ArmSegments* segments_out) {
  const Eigen::Matrix3d b = f.r_body * r.torso_offset;  // the shoulder frame in this frame
  // Mirrored torso coordinates of a world vector.
  auto toBody = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d { return r.mirror * b.transpose() * v; };
  auto degenerate = [&](const Eigen::Vector3d& d) { return !d.allFinite() || !(d.norm() > r.tiny); };
  human::ArmSegments seg;
  seg.upper_arm = toBody(f.fa - f.ua);
  seg.forearm = toBody(f.hd - f.fa);
  if (degenerate(seg.upper_arm)) return ArmFrameStatus::DegenerateUpperArm;
  if (degenerate(seg.forearm)) return ArmFrameStatus::DegenerateForearm;
  {
    // x along the upper arm, y = minus the elbow axis (carried by the upper-arm joint).
    const Eigen::Vector3d x = seg.upper_arm.normalized();
    Eigen::Vector3d y = -toBody(f.r_ua * r.elbow_axis);
    y -= y.dot(x) * x;
    if (y.norm() >= 1e-9) {  // else the axis lies along the bone: no roll
      y.normalize();
      Eigen::Matrix3d m;
      m.col(0) = x;
      m.col(1) = y;
      m.col(2) = x.cross(y);
      seg.upper_arm_frame = m;
    }
  }
  Eigen::Matrix3d hand = r.mirror * b.transpose() * f.r_hd * r.hand_reference * r.mirror;
  if (r.has_hand_end) {
    // x exactly towards the hand's end point (through any finger-base joints), the roll from
    // the hand bone.
    const Eigen::Vector3d x = toBody(f.end - f.hd);
    if (x.norm() > r.tiny && x.allFinite()) {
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
  q = human::decomposeArm(seg, previous, lo, hi, {}, info);
  if (segments_out) *segments_out = seg;
  return ArmFrameStatus::Ok;
}

}  // namespace teleomap::io

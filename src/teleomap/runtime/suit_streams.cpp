// The suit decoders' common part: the formats, the reasons a datagram is not used, the decoder's
// set-up, its live and automatic calibration, and decode()/finish() dispatching to the protocol
// (suit_xsens.cpp: Xsens MVN; suit_noitom.cpp: Axis Neuron BVH broadcast).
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

std::string_view toString(InputFormat f) {
  switch (f) {
    case InputFormat::Teleomap: return "teleomap";
    case InputFormat::Xsens: return "xsens";
    case InputFormat::NoitomBinary: return "noitom-binary";
    case InputFormat::NoitomAscii: return "noitom-ascii";
  }
  return "unknown";
}

InputFormat parseInputFormat(const std::string& s) {
  for (InputFormat f : {InputFormat::Teleomap, InputFormat::Xsens, InputFormat::NoitomBinary, InputFormat::NoitomAscii}) {
    if (s == toString(f)) return f;
  }
  throw InputError(fmt::format("--input: '{}' is not a stream format; give teleomap, xsens, noitom-binary or noitom-ascii", s));
}

std::string_view toString(SuitError e) {
  switch (e) {
    case SuitError::None: return "frames";
    case SuitError::Truncated: return "truncated";
    case SuitError::Oversized: return "oversized";
    case SuitError::BadMagic: return "bad_magic";
    case SuitError::WrongType: return "wrong_type";
    case SuitError::WrongSegmentCount: return "wrong_segment_count";
    case SuitError::BadSegment: return "bad_segment";
    case SuitError::NotFinite: return "not_finite";
    case SuitError::BadRotation: return "bad_rotation";
    case SuitError::Degenerate: return "degenerate_arm";
    case SuitError::OtherCharacter: return "other_character";
    case SuitError::Continuation: return "continuation";
    case SuitError::WrongVersion: return "wrong_version";
    case SuitError::Count_: break;
  }
  return "unknown";
}

SuitDecoder::SuitDecoder(InputFormat format, const io::SkeletonAnimation& skeleton, const io::MotionLoadOptions& options)
    : format_(format), arm_(skeleton, options), skeleton_(skeleton), options_(options) {
  snap_r_.assign(arm_.joints(), Eigen::Quaterniond::Identity());
  snap_p_.assign(arm_.joints(), Eigen::Vector3d::Zero());
}

SuitDecoder::~SuitDecoder() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
}

void SuitDecoder::enableLiveCalibration(const std::string& pose, const std::string& save_path) {
  if (worker_.joinable()) throw InputError("live calibration is already enabled");
  pose_ = pose.empty() ? std::string("tpose") : pose;
  save_path_ = save_path;
  // Check the posture and the file now (a bad one is a start-up error, not a silent failure later).
  io::MotionLoadOptions o = options_;
  o.calibration_file.clear();
  o.calibration_frame = 0;
  o.calibration_pose = pose_;
  io::extractArmMotion(calibrationFrame(false), o);
  snap_values_.assign(values_.size(), 0.0f);
  if (!worker_.joinable()) worker_ = std::thread([this] { calibrationWorker(); });
}

bool SuitDecoder::requestCalibration() noexcept {
  if (!worker_.joinable()) return false;
  int idle = 0;  // the next frame that decodes becomes the calibration frame (state 3)
  if (!state_.compare_exchange_strong(idle, 3, std::memory_order_acq_rel)) return false;
  request_posture_ = io::CalibrationPosture::None;  // the --calibration-pose (read by the worker after state 1)
  return true;
}

void SuitDecoder::enableAutoCalibration(const io::HeldPostureSettings& settings) {
  if (!worker_.joinable()) throw InputError("automatic calibration needs live calibration (enableLiveCalibration) first");
  auto_ = io::HeldPostureDetector(settings);
  auto_enabled_ = true;
}

io::SkeletonAnimation SuitDecoder::calibrationFrame(bool snapshot) const {
  io::SkeletonAnimation a;
  a.source = "live calibration";
  a.joints = skeleton_.joints;
  a.rate = skeleton_.rate;
  a.time = {0.0};
  const std::size_t nj = a.joints.size();
  a.rotation.resize(nj);
  a.translation.resize(nj);
  if (!snapshot) {  // at start-up: the skeleton's first frame
    for (std::size_t j = 0; j < nj; ++j) {
      a.rotation[j] = skeleton_.rotation[j];
      a.translation[j] = skeleton_.translation[j];
    }
  } else if (format_ == InputFormat::Xsens) {
    for (std::size_t j = 0; j < nj; ++j) {  // globals to locals
      const int pa = a.joints[j].parent;
      if (pa < 0) {
        a.rotation[j] = snap_r_[j];
        a.translation[j] = snap_p_[j];
      } else {
        const Eigen::Quaterniond inv = snap_r_[static_cast<std::size_t>(pa)].conjugate();
        a.rotation[j] = (inv * snap_r_[j]).normalized();
        a.translation[j] = inv * (snap_p_[j] - snap_p_[static_cast<std::size_t>(pa)]);
      }
    }
  } else {
    for (std::size_t j = 0; j < nj; ++j) {
      io::bvhLocalTransform(layout_.channels[j], snap_values_.data() + offset_[j], rest_[j], a.rotation[j],
                            a.translation[j]);
    }
  }
  return a;
}

void SuitDecoder::calibrationWorker() {
  while (!stop_.load()) {
    if (state_.load(std::memory_order_acquire) != 1) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    try {
      io::MotionLoadOptions o = options_;
      o.calibration_file.clear();
      o.calibration_frame = 0;
      const bool automatic = request_posture_ != io::CalibrationPosture::None;
      o.calibration_pose = automatic ? std::string(io::toString(request_posture_)) : pose_;
      io::ExtractionReport rep;
      io::extractArmMotion(calibrationFrame(true), o, &rep);
      fitted_ = arm_.referencesFrom(rep);
      if (!save_path_.empty()) {
        io::writeCalibration(io::calibrationFromReport(rep, (automatic ? "automatic live calibration (" : "live calibration (") +
                                                                o.calibration_pose + ")", o.left_arm),
                             save_path_);
      }
      state_.store(2, std::memory_order_release);
    } catch (const std::exception&) {  // e.g. a degenerate frame: keep the references in use
      ++calibration_failures_;
      state_.store(0, std::memory_order_release);
    }
  }
}

SuitError SuitDecoder::decode(std::span<const std::uint8_t> bytes, double receive_time, InputMessage& out) noexcept {
  if (state_.load(std::memory_order_acquire) == 2) {  // a live calibration is ready: use it from now on
    arm_.setReferences(fitted_);
    arm_.forgetHistory();
    ++calibrations_;
    state_.store(0, std::memory_order_release);
  }
  SuitError e = SuitError::Oversized;
  out = InputMessage{};
  out.t = receive_time;
  if (bytes.size() <= kMaxSuitDatagram) {
    switch (format_) {
      case InputFormat::Xsens: e = decodeXsens(bytes, out); break;
      case InputFormat::NoitomBinary: e = decodeNeuronBinary(bytes, out); break;
      case InputFormat::NoitomAscii: e = decodeNeuronAscii(bytes, out); break;
      case InputFormat::Teleomap: e = SuitError::BadMagic; break;
    }
  }
  ++counters_.by_reason[static_cast<std::size_t>(e)];
  return e;
}

SuitError SuitDecoder::finish(InputMessage& out) noexcept {
  human::ArmAngles q;
  if (arm_.angles(q) != io::ArmFrameStatus::Ok) return SuitError::Degenerate;
  if (auto_enabled_ && auto_.searching()) {  // the start of the stream: a calibration posture held?
    io::PostureSample sample;
    if (arm_.postureSample(out.t, sample) && auto_.add(sample)) {
      int idle = 0;  // this frame becomes the calibration frame, in the posture found
      if (state_.compare_exchange_strong(idle, 3, std::memory_order_acq_rel)) {
        request_posture_ = auto_.result().posture;
      } else {
        auto_skipped_ = true;  // a requested calibration is running; it stands
      }
    }
  }
  if (state_.load(std::memory_order_acquire) == 3) {  // a calibration was asked for: this frame (a copy)
    if (format_ == InputFormat::Xsens) {
      if (joint_angle_frame_) rebuildFromJointAngles(true);  // the segments the arm does not need, too
      auto r = arm_.globalRotations();
      auto p = arm_.globalPositions();
      std::copy(r.begin(), r.end(), snap_r_.begin());
      std::copy(p.begin(), p.end(), snap_p_.begin());
    } else {
      std::copy(frame_values_, frame_values_ + layout_.total, snap_values_.begin());
    }
    state_.store(1, std::memory_order_release);
  }
  out.kind = MessageKind::Angles;
  out.count = 7;
  for (int k = 0; k < 7; ++k) out.q[static_cast<std::size_t>(k)] = q[k];
  return SuitError::None;
}

}  // namespace teleomap::runtime

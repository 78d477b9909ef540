// Axis Neuron / Axis Studio BVH broadcast (suit_streams.hpp): the binary form (0xDDFF ... 0xEEFF,
// float32 little-endian) and the ASCII form, encoded for senders and tests and decoded by SuitDecoder.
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

std::size_t encodeNeuronBinary(std::uint32_t frame_index, std::span<const float> values, bool with_disp, bool with_ref,
                               std::span<std::uint8_t> out, std::uint32_t avatar_index, std::string_view name) {
  const std::size_t n = kNeuronHeaderBytes + 4 * values.size();
  if (values.size() > 0xFFFF || n > out.size()) return 0;
  std::uint8_t* p = out.data();
  std::memset(p, 0, kNeuronHeaderBytes);
  putLe16(p, kNeuronStartToken);
  p[2] = 0; p[3] = 0; p[4] = 0; p[5] = 1;  // data version (build, revision, minor, major) 1.0.0.0
  putLe16(p + 6, static_cast<std::uint16_t>(values.size()));
  p[8] = with_disp ? 1 : 0;
  p[9] = with_ref ? 1 : 0;
  putLe32(p + 10, avatar_index);
  std::memcpy(p + 14, name.data(), std::min<std::size_t>(name.size(), 31));
  putLe32(p + 46, frame_index);
  putLe16(p + 62, kNeuronEndToken);
  for (std::size_t k = 0; k < values.size(); ++k) putLe32(p + kNeuronHeaderBytes + 4 * k, std::bit_cast<std::uint32_t>(values[k]));
  return n;
}

std::size_t encodeNeuronAscii(std::uint32_t avatar_index, std::string_view name, std::span<const float> values,
                              std::span<char> out) {
  detail::FixedWriter w(out);
  w.digits(avatar_index).put(" ").put(name);
  for (float v : values) w.put(" ").digits(v);  // shortest form that reads back to the same float
  return w.put(" ||\n").size();
}

std::unique_ptr<SuitDecoder> SuitDecoder::noitom(const std::string& bvh_path, bool ascii, const io::MotionLoadOptions& options) {
  return noitomFromText(readTextFile(bvh_path), bvh_path, ascii, options);
}

std::unique_ptr<SuitDecoder> SuitDecoder::noitomFromText(const std::string& text, const std::string& source, bool ascii,
                                                         const io::MotionLoadOptions& options) {
  io::BvhLayout layout;
  const io::SkeletonAnimation anim = io::parseBvhWithLayout(text, source, layout);
  if (layout.total < 1 || layout.total > static_cast<int>((kMaxSuitDatagram - kNeuronHeaderBytes) / 4)) {
    throw InputError(fmt::format("{}: {} channel values per frame; a BVH broadcast carries 1..{}", source, layout.total,
                                 (kMaxSuitDatagram - kNeuronHeaderBytes) / 4));
  }
  std::unique_ptr<SuitDecoder> d(
      new SuitDecoder(ascii ? InputFormat::NoitomAscii : InputFormat::NoitomBinary, anim, options));
  d->layout_ = std::move(layout);
  std::size_t offset = 0;
  for (std::size_t j = 0; j < anim.joints.size(); ++j) {
    d->rest_.push_back(anim.joints[j].rest_translation);
    d->offset_.push_back(offset);
    offset += d->layout_.channels[j].size();
  }
  d->values_.assign(static_cast<std::size_t>(d->layout_.total) + 6, 0.0f);  // + a reference bone
  // The grasp aperture, as the file import reads it (io::graspAperture): Axis Neuron's avatar has
  // finger bones; the thumb and index tips are then forwarded with the arm every frame.
  const io::GraspAperture g = io::graspAperture(anim, d->arm_.report().joints[3], {options.grip_closed_deg, options.grip_open_deg});
  if (g.missing.empty()) {
    d->grip_hand_ = g.hand;
    d->grip_thumb_ = g.thumb_tip;
    d->grip_index_ = g.index_tip;
    d->grip_closed_ = options.grip_closed_deg * M_PI / 180.0;
    d->grip_open_ = options.grip_open_deg * M_PI / 180.0;
    d->grip_source_ = g.source;
    d->arm_.extendChain({g.thumb_tip, g.index_tip});
  } else {
    d->grip_source_ = "none, the gripper holds (" + g.missing + ")";
  }
  return d;
}

SuitError SuitDecoder::neuronFrame(const float* values, InputMessage& out) noexcept {
  frame_values_ = values;
  auto lr = arm_.localRotations();
  auto lp = arm_.localTranslations();
  for (const int ji : arm_.chain()) {  // only the joints the arm's angles depend on
    const std::size_t j = static_cast<std::size_t>(ji);
    io::bvhLocalTransform(layout_.channels[j], values + offset_[j], rest_[j], lr[j], lp[j]);
  }
  arm_.forward();
  const SuitError e = finish(out);
  if (e == SuitError::None && grip_thumb_ >= 0) {
    auto p = arm_.globalPositions();
    const Eigen::Vector3d h = p[static_cast<std::size_t>(grip_hand_)];
    const Eigen::Vector3d a = p[static_cast<std::size_t>(grip_thumb_)] - h, b = p[static_cast<std::size_t>(grip_index_)] - h;
    const double angle = std::atan2(a.cross(b).norm(), a.dot(b));  // as io::graspAperture
    if (std::isfinite(angle)) {
      out.has_grip = true;
      out.grip = std::clamp((angle - grip_closed_) / (grip_open_ - grip_closed_), 0.0, 1.0);
    }
  }
  return e;
}

SuitError SuitDecoder::decodeNeuronBinary(std::span<const std::uint8_t> b, InputMessage& out) noexcept {
  if (b.size() >= 2 && le16(b.data()) != kNeuronStartToken) return SuitError::BadMagic;
  if (b.size() < kNeuronHeaderBytes) return SuitError::Truncated;
  const std::uint8_t* h = b.data();
  if (le16(h + 62) != kNeuronEndToken) return SuitError::BadMagic;
  // DataVersion (build, revision, minor, major): the SDK's header documents 1.x (e.g. 1.0.0.2);
  // another major version may lay the header out otherwise.
  if (h[5] != 1) return SuitError::WrongVersion;
  const std::size_t count = le16(h + 6);
  const bool with_ref = h[9] != 0;
  const std::size_t have = (b.size() - kNeuronHeaderBytes) / 4;
  if ((b.size() - kNeuronHeaderBytes) % 4 != 0 || have < count) return have < count ? SuitError::Truncated : SuitError::Oversized;
  if (have > count) return SuitError::Oversized;
  const std::size_t skip = with_ref ? 6 : 0;
  if (count != static_cast<std::size_t>(layout_.total) + skip) return SuitError::WrongSegmentCount;
  for (std::size_t k = 0; k < count; ++k) {
    values_[k] = leFloat(h + kNeuronHeaderBytes + 4 * k);
    if (!std::isfinite(values_[k])) return SuitError::NotFinite;
  }
  out.seq = le32(h + 46);
  return neuronFrame(values_.data() + skip, out);
}

SuitError SuitDecoder::decodeNeuronAscii(std::span<const std::uint8_t> b, InputMessage& out) noexcept {
  const char* p = reinterpret_cast<const char*>(b.data());
  const char* end = p + b.size();
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  auto skipSpace = [&] {
    while (p < end && space(*p)) ++p;
  };
  skipSpace();
  std::uint32_t avatar = 0;
  const auto r = std::from_chars(p, end, avatar);
  if (r.ec != std::errc() || r.ptr == end || !space(*r.ptr)) return SuitError::BadMagic;
  p = r.ptr;
  skipSpace();
  if (p == end) return SuitError::Truncated;
  while (p < end && !space(*p)) ++p;  // the avatar name
  const std::size_t cap = values_.size();
  std::size_t n = 0;
  bool closed = false;
  while (true) {
    skipSpace();
    if (p == end) break;
    if (end - p >= 2 && p[0] == '|' && p[1] == '|') {
      p += 2;
      closed = true;
      break;
    }
    if (n == cap) return SuitError::WrongSegmentCount;
    float v = 0;
    const auto fr = std::from_chars(p, end, v);
    if (fr.ec == std::errc::result_out_of_range) return SuitError::NotFinite;
    if (fr.ec != std::errc() || (fr.ptr != end && !space(*fr.ptr) && *fr.ptr != '|')) return SuitError::BadMagic;
    if (!std::isfinite(v)) return SuitError::NotFinite;
    values_[n++] = v;
    p = fr.ptr;
  }
  if (!closed) return SuitError::Truncated;
  skipSpace();
  if (p != end) return SuitError::Oversized;
  const std::size_t total = static_cast<std::size_t>(layout_.total);
  if (n != total && n != total + 6) return SuitError::WrongSegmentCount;  // + 6: a reference bone first
  out.seq = ++local_seq_;  // the ASCII form has no frame index: arrival order
  return neuronFrame(values_.data() + (n - total), out);
}

}  // namespace teleomap::runtime

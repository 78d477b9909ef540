#include "teleomap/runtime/protocol.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

#include "fixed_writer.hpp"
#include "json_cursor.hpp"

namespace teleomap::runtime {

std::string_view toString(DecodeError e) {
  switch (e) {
    case DecodeError::None: return "none";
    case DecodeError::Empty: return "empty";
    case DecodeError::Oversized: return "oversized";
    case DecodeError::Truncated: return "truncated";
    case DecodeError::BadMagic: return "bad_magic";
    case DecodeError::BadVersion: return "bad_version";
    case DecodeError::Malformed: return "malformed";
    case DecodeError::TooManyAngles: return "too_many_angles";
    case DecodeError::NotFinite: return "not_finite";
    case DecodeError::OutOfRange: return "out_of_range";
  }
  return "unknown";
}

namespace {

using detail::hexBytes;
using detail::JsonCursor;

DecodeError decodeJson(std::span<const std::uint8_t> bytes, InputMessage& out) {
  const char* begin = reinterpret_cast<const char*>(bytes.data());
  JsonCursor c(begin, begin + bytes.size());
  out = InputMessage{};
  bool have_seq = false, have_t = false, have_q = false, have_units = false, have_type = false;
  bool have_nonce = false, have_session = false;
  bool degrees = false;
  bool not_finite = false;
  bool have_grip = false;
  if (!c.consume('{')) return DecodeError::Malformed;
  if (!c.consume('}')) {
    do {
      std::string_view key;
      if (!c.string(key) || !c.consume(':')) return DecodeError::Malformed;
      if (key == "seq") {
        if (have_seq || !c.unsignedInteger(out.seq)) return DecodeError::Malformed;
        have_seq = true;
        out.has_seq = true;
      } else if (key == "t") {
        if (have_t || !c.number(out.t)) return DecodeError::Malformed;
        not_finite = not_finite || !std::isfinite(out.t);
        have_t = true;
      } else if (key == "q") {
        if (have_q || !c.consume('[')) return DecodeError::Malformed;
        have_q = true;
        if (!c.consume(']')) {
          do {
            if (out.count >= kMaxAngles) return DecodeError::TooManyAngles;
            double v = 0.0;
            if (!c.number(v)) return DecodeError::Malformed;
            not_finite = not_finite || !std::isfinite(v);
            out.q[out.count++] = v;
          } while (c.consume(','));
          if (!c.consume(']')) return DecodeError::Malformed;
        }
      } else if (key == "grip") {
        if (have_grip || !c.number(out.grip)) return DecodeError::Malformed;
        not_finite = not_finite || !std::isfinite(out.grip);
        have_grip = out.has_grip = true;
      } else if (key == "units") {
        std::string_view units;
        if (have_units || !c.string(units)) return DecodeError::Malformed;
        if (units == "deg") {
          degrees = true;
        } else if (units != "rad") {
          return DecodeError::Malformed;
        }
        have_units = true;
      } else if (key == "type") {
        std::string_view type;
        if (have_type || !c.string(type)) return DecodeError::Malformed;
        if (type == "angles") {
          out.kind = MessageKind::Angles;
        } else if (type == "status") {
          out.kind = MessageKind::StatusRequest;
        } else if (type == "clutch") {
          out.kind = MessageKind::Clutch;
        } else if (type == "unclutch") {
          out.kind = MessageKind::Unclutch;
        } else if (type == "hello") {
          out.kind = MessageKind::Hello;
        } else if (type == "welcome") {
          out.kind = MessageKind::Welcome;
        } else {
          return DecodeError::Malformed;
        }
        have_type = true;
      } else if (key == "nonce" || key == "session") {
        std::string_view hex;
        bool& have = key == "nonce" ? have_nonce : have_session;
        if (have || !c.string(hex) || !hexBytes(hex, key == "nonce" ? out.nonce : out.session)) {
          return DecodeError::Malformed;
        }
        have = true;
      } else {
        return DecodeError::Malformed;
      }
    } while (c.consume(','));
    if (!c.consume('}')) return DecodeError::Malformed;
  }
  if (!c.atEnd()) return DecodeError::Malformed;
  if (out.kind == MessageKind::Angles && (!have_seq || !have_t || !have_q || out.count == 0)) {
    return DecodeError::Malformed;
  }
  // Handshake messages carry exactly their nonces; nothing else carries them.
  const bool nonces_ok = out.kind == MessageKind::Hello     ? have_nonce && !have_session
                         : out.kind == MessageKind::Welcome ? have_nonce && have_session
                                                            : !have_nonce && !have_session;
  if (!nonces_ok) return DecodeError::Malformed;
  if (out.kind != MessageKind::Angles && (have_q || have_units)) return DecodeError::Malformed;  // angles only in angles
  if (have_grip && out.kind != MessageKind::Angles) return DecodeError::Malformed;
  if (not_finite) return DecodeError::NotFinite;
  if (have_grip && !(out.grip >= 0.0 && out.grip <= 1.0)) return DecodeError::OutOfRange;
  if (degrees) {
    for (std::size_t i = 0; i < out.count; ++i) out.q[i] *= M_PI / 180.0;
  }
  return DecodeError::None;
}

template <typename T>
T readLittle(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // x86-64 and aarch64 are little-endian; documented as such
  return v;
}

template <typename T>
void writeLittle(std::uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

DecodeError decodeBinary(std::span<const std::uint8_t> bytes, InputMessage& out) {
  out = InputMessage{};
  if (bytes.size() < kBinaryHeaderBytes) return DecodeError::Truncated;
  if (bytes[4] != 1) return DecodeError::BadVersion;
  const std::uint8_t count = bytes[5];
  const auto flags = readLittle<std::uint16_t>(bytes.data() + 6);
  if (count > kMaxAngles) return DecodeError::TooManyAngles;
  if (count == 0 || (flags & ~(kFlagDegrees | kFlagGrip)) != 0) return DecodeError::Malformed;
  const std::size_t size = kBinaryHeaderBytes + 8u * count + ((flags & kFlagGrip) != 0 ? 8u : 0u);
  if (bytes.size() < size) return DecodeError::Truncated;
  if (bytes.size() > size) return DecodeError::Malformed;
  out.kind = MessageKind::Angles;
  out.seq = readLittle<std::uint64_t>(bytes.data() + 8);
  out.has_seq = true;
  out.t = readLittle<double>(bytes.data() + 16);
  out.count = count;
  bool finite = std::isfinite(out.t);
  const double unit = (flags & 1u) != 0 ? M_PI / 180.0 : 1.0;
  for (std::size_t i = 0; i < count; ++i) {
    out.q[i] = readLittle<double>(bytes.data() + kBinaryHeaderBytes + 8 * i);
    finite = finite && std::isfinite(out.q[i]);
    out.q[i] *= unit;
  }
  if ((flags & kFlagGrip) != 0) {
    out.has_grip = true;
    out.grip = readLittle<double>(bytes.data() + kBinaryHeaderBytes + 8 * count);
    finite = finite && std::isfinite(out.grip);
    if (finite && !(out.grip >= 0.0 && out.grip <= 1.0)) return DecodeError::OutOfRange;
  }
  return finite ? DecodeError::None : DecodeError::NotFinite;
}

}  // namespace

DecodeError decodeInput(std::span<const std::uint8_t> bytes, InputMessage& out) {
  if (bytes.empty()) return DecodeError::Empty;
  if (bytes.size() > kMaxDatagram) return DecodeError::Oversized;
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), kBinaryMagic.data(), 4) == 0) {
    return decodeBinary(bytes, out);
  }
  std::size_t i = 0;
  while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\n' || bytes[i] == '\r' || bytes[i] == '\t')) ++i;
  if (i < bytes.size() && bytes[i] == '{') return decodeJson(bytes, out);
  return DecodeError::BadMagic;
}

std::size_t encodeBinaryAngles(std::uint64_t seq, double t, std::span<const double> q,
                               std::span<std::uint8_t> out, double grip) {
  const std::size_t n = q.size();
  const bool with_grip = !(grip < 0.0);  // NaN included: tests send it on purpose
  if (n == 0 || n > kMaxAngles || out.size() < kBinaryHeaderBytes + 8 * n + (with_grip ? 8 : 0)) return 0;
  std::memcpy(out.data(), kBinaryMagic.data(), 4);
  out[4] = 1;
  out[5] = static_cast<std::uint8_t>(n);
  writeLittle<std::uint16_t>(out.data() + 6, with_grip ? kFlagGrip : std::uint16_t{0});
  writeLittle<std::uint64_t>(out.data() + 8, seq);
  writeLittle<double>(out.data() + 16, t);
  for (std::size_t i = 0; i < n; ++i) writeLittle<double>(out.data() + kBinaryHeaderBytes + 8 * i, q[i]);
  if (with_grip) writeLittle<double>(out.data() + kBinaryHeaderBytes + 8 * n, grip);
  return kBinaryHeaderBytes + 8 * n + (with_grip ? 8 : 0);
}

std::size_t encodeJsonAngles(std::uint64_t seq, double t, std::span<const double> q,
                             std::span<char> out, double grip) {
  detail::FixedWriter w(out);
  w.put("{\"seq\":").digits(seq).put(",\"t\":").digits(t).put(",\"q\":[");
  for (std::size_t i = 0; i < q.size(); ++i) (i == 0 ? w : w.put(",")).digits(q[i]);
  w.put("]");
  if (grip >= 0.0) w.put(",\"grip\":").digits(grip);
  return w.put("}").size();
}

}  // namespace teleomap::runtime

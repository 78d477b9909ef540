#include "teleomap/runtime/robot_protocol.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

#include "fixed_writer.hpp"
#include "json_cursor.hpp"

namespace teleomap::runtime {

namespace {

using detail::hexBytes;
using detail::JsonCursor;

template <typename T>
T readLe(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // little-endian hosts only (documented)
  return v;
}

template <typename T>
void writeLe(std::uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

bool numberArray(JsonCursor& c, std::array<double, kMaxRobotJoints>& out, std::uint8_t& count, bool& too_many) {
  count = 0;
  if (!c.consume('[')) return false;
  if (c.consume(']')) return true;
  do {
    if (count >= kMaxRobotJoints) {
      too_many = true;
      return false;
    }
    if (!c.number(out[count])) return false;
    ++count;
  } while (c.consume(','));
  return c.consume(']');
}

DecodeError decodeJson(std::span<const std::uint8_t> bytes, RobotMessage& out) {
  const char* begin = reinterpret_cast<const char*>(bytes.data());
  JsonCursor c(begin, begin + bytes.size());
  bool have_seq = false, have_t = false, have_q = false, have_qd = false, have_prox = false, have_from = false,
       have_type = false, have_nonce = false, too_many = false;
  std::uint8_t nqd = 0;
  std::uint64_t from = 0;
  if (!c.consume('{')) return DecodeError::Malformed;
  if (!c.consume('}')) {
    do {
      std::string_view key;
      if (!c.string(key) || !c.consume(':')) return DecodeError::Malformed;
      if (key == "seq") {
        if (have_seq || !c.unsignedInteger(out.seq)) return DecodeError::Malformed;
        have_seq = true;
      } else if (key == "t") {
        if (have_t || !c.number(out.t)) return DecodeError::Malformed;
        have_t = true;
      } else if (key == "q") {
        if (have_q || !numberArray(c, out.q, out.nq, too_many)) {
          return too_many ? DecodeError::TooManyAngles : DecodeError::Malformed;
        }
        have_q = true;
      } else if (key == "qd") {
        if (have_qd || !numberArray(c, out.qd, nqd, too_many)) {
          return too_many ? DecodeError::TooManyAngles : DecodeError::Malformed;
        }
        have_qd = true;
      } else if (key == "prox") {
        if (have_prox || !c.consume('[')) return DecodeError::Malformed;
        have_prox = true;
        if (!c.consume(']')) {
          do {
            if (out.n_sensors >= kMaxSensors) return DecodeError::TooManyAngles;
            double d = kNothingInRange;
            if (!c.literal("null") && !c.number(d)) return DecodeError::Malformed;
            out.distance[out.n_sensors++] = d;
          } while (c.consume(','));
          if (!c.consume(']')) return DecodeError::Malformed;
        }
      } else if (key == "prox_from") {
        if (have_from || !c.unsignedInteger(from) || from >= kMaxSensors) return DecodeError::Malformed;
        have_from = true;
      } else if (key == "type") {
        std::string_view type;
        if (have_type || !c.string(type)) return DecodeError::Malformed;
        if (type == "hello") {
          out.kind = RobotMessageKind::Hello;
        } else if (type != "state") {
          return DecodeError::Malformed;
        }
        have_type = true;
      } else if (key == "nonce") {
        std::string_view hex;
        if (have_nonce || !c.string(hex) || !hexBytes(hex, out.nonce)) return DecodeError::Malformed;
        have_nonce = true;
      } else {
        return DecodeError::Malformed;
      }
    } while (c.consume(','));
    if (!c.consume('}')) return DecodeError::Malformed;
  }
  if (!c.atEnd()) return DecodeError::Malformed;
  if (out.kind == RobotMessageKind::Hello) {
    const bool only_nonce = have_nonce && !have_seq && !have_t && !have_q && !have_qd && !have_prox && !have_from;
    return only_nonce ? DecodeError::None : DecodeError::Malformed;
  }
  if (have_nonce || !have_seq || !have_t || (!have_q && !have_prox)) return DecodeError::Malformed;
  if (have_q && out.nq == 0) return DecodeError::Malformed;
  if (out.nq == 0 && out.n_sensors == 0) return DecodeError::Malformed;  // "prox":[] alone says nothing (fuzz finding)
  if (have_qd && nqd != out.nq) return DecodeError::Malformed;  // one velocity per position
  if (static_cast<std::size_t>(from) + out.n_sensors > kMaxSensors) return DecodeError::Malformed;
  out.has_velocity = have_qd;
  out.first_sensor = static_cast<std::uint16_t>(from);
  return DecodeError::None;
}

DecodeError decodeBinary(std::span<const std::uint8_t> bytes, RobotMessage& out) {
  if (bytes.size() < kRobotHeaderBytes) return DecodeError::Truncated;
  if (bytes[4] != 1) return DecodeError::BadVersion;
  const std::uint8_t nq = bytes[5];
  const auto flags = readLe<std::uint16_t>(bytes.data() + 6);
  const auto first = readLe<std::uint16_t>(bytes.data() + 24);
  const auto ns = readLe<std::uint16_t>(bytes.data() + 26);
  const auto reserved = readLe<std::uint32_t>(bytes.data() + 28);
  if (nq > kMaxRobotJoints || ns > kMaxSensors) return DecodeError::TooManyAngles;
  if ((flags & ~std::uint16_t{1}) != 0 || reserved != 0 || (nq == 0 && ns == 0) ||
      (nq == 0 && (flags & 1u) != 0) || static_cast<std::size_t>(first) + ns > kMaxSensors) {
    return DecodeError::Malformed;
  }
  const bool vel = (flags & 1u) != 0;
  const std::size_t size = kRobotHeaderBytes + 8u * nq * (vel ? 2u : 1u) + 4u * ns;
  if (bytes.size() < size) return DecodeError::Truncated;
  if (bytes.size() > size) return DecodeError::Malformed;
  out.seq = readLe<std::uint64_t>(bytes.data() + 8);
  out.t = readLe<double>(bytes.data() + 16);
  out.nq = nq;
  out.has_velocity = vel;
  out.first_sensor = first;
  out.n_sensors = ns;
  const std::uint8_t* p = bytes.data() + kRobotHeaderBytes;
  for (std::size_t j = 0; j < nq; ++j, p += 8) out.q[j] = readLe<double>(p);
  if (vel) {
    for (std::size_t j = 0; j < nq; ++j, p += 8) out.qd[j] = readLe<double>(p);
  }
  for (std::size_t i = 0; i < ns; ++i, p += 4) out.distance[i] = static_cast<double>(readLe<float>(p));
  return DecodeError::None;
}

// Every number finite, every distance >= 0 or nothing in range.
DecodeError checkValues(const RobotMessage& m) {
  if (m.kind == RobotMessageKind::Hello) return DecodeError::None;
  bool ok = std::isfinite(m.t);
  for (std::size_t j = 0; j < m.nq; ++j) ok = ok && std::isfinite(m.q[j]) && (!m.has_velocity || std::isfinite(m.qd[j]));
  if (!ok) return DecodeError::NotFinite;
  for (std::size_t i = 0; i < m.n_sensors; ++i) {
    const double d = m.distance[i];
    if (std::isnan(d) || d < 0.0 || (std::isinf(d) && d < 0.0)) return DecodeError::NotFinite;
  }
  return DecodeError::None;
}

}  // namespace

DecodeError decodeRobotState(std::span<const std::uint8_t> bytes, RobotMessage& out) {
  out.kind = RobotMessageKind::State;
  out.seq = 0;
  out.t = 0.0;
  out.nq = 0;
  out.has_velocity = false;
  out.first_sensor = out.n_sensors = 0;  // the arrays are not cleared: counts say what is valid
  if (bytes.empty()) return DecodeError::Empty;
  if (bytes.size() > kMaxRobotDatagram) return DecodeError::Oversized;
  DecodeError e = DecodeError::BadMagic;
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), kRobotMagic.data(), 4) == 0) {
    e = decodeBinary(bytes, out);
  } else {
    std::size_t i = 0;
    while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\n' || bytes[i] == '\r' || bytes[i] == '\t')) ++i;
    if (i < bytes.size() && bytes[i] == '{') e = decodeJson(bytes, out);
  }
  return e == DecodeError::None ? checkValues(out) : e;
}

std::size_t encodeRobotStateJson(const RobotMessage& m, std::span<char> out) {
  if (m.nq > kMaxRobotJoints || m.n_sensors > kMaxSensors || (m.nq == 0 && m.n_sensors == 0)) return 0;
  detail::FixedWriter w(out);
  w.put("{\"seq\":").digits(m.seq).put(",\"t\":").digits(m.t);
  const auto array = [&](std::string_view key, const std::array<double, kMaxRobotJoints>& v) {
    w.put(key);
    for (std::size_t j = 0; j < m.nq; ++j) (j == 0 ? w : w.put(",")).digits(v[j]);
    w.put("]");
  };
  if (m.nq > 0) array(",\"q\":[", m.q);
  if (m.nq > 0 && m.has_velocity) array(",\"qd\":[", m.qd);
  if (m.n_sensors > 0) {
    if (m.first_sensor > 0) w.put(",\"prox_from\":").digits(m.first_sensor);
    w.put(",\"prox\":[");
    // Nothing in range (a non-finite distance) is null.
    for (std::size_t i = 0; i < m.n_sensors; ++i) (i == 0 ? w : w.put(",")).num(m.distance[i]);
    w.put("]");
  }
  return w.put("}").size();
}

std::size_t encodeRobotStateBinary(const RobotMessage& m, std::span<std::uint8_t> out) {
  if (m.nq > kMaxRobotJoints || m.n_sensors > kMaxSensors || (m.nq == 0 && m.n_sensors == 0)) return 0;
  const bool vel = m.has_velocity && m.nq > 0;
  const std::size_t size = kRobotHeaderBytes + 8u * m.nq * (vel ? 2u : 1u) + 4u * m.n_sensors;
  if (out.size() < size) return 0;
  std::memcpy(out.data(), kRobotMagic.data(), 4);
  out[4] = 1;
  out[5] = m.nq;
  writeLe<std::uint16_t>(out.data() + 6, vel ? 1 : 0);
  writeLe<std::uint64_t>(out.data() + 8, m.seq);
  writeLe<double>(out.data() + 16, m.t);
  writeLe<std::uint16_t>(out.data() + 24, m.first_sensor);
  writeLe<std::uint16_t>(out.data() + 26, m.n_sensors);
  writeLe<std::uint32_t>(out.data() + 28, 0);
  std::uint8_t* p = out.data() + kRobotHeaderBytes;
  for (std::size_t j = 0; j < m.nq; ++j, p += 8) writeLe<double>(p, m.q[j]);
  if (vel) {
    for (std::size_t j = 0; j < m.nq; ++j, p += 8) writeLe<double>(p, m.qd[j]);
  }
  for (std::size_t i = 0; i < m.n_sensors; ++i, p += 4) {
    const double d = m.distance[i];  // beyond float's range (a cast would be undefined): nothing in range
    writeLe<float>(p, d > static_cast<double>(std::numeric_limits<float>::max()) ? std::numeric_limits<float>::infinity()
                                                                                 : static_cast<float>(d));
  }
  return size;
}

}  // namespace teleomap::runtime

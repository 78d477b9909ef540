// libFuzzer target: the robot-stream decoder (JSON and binary, docs/runtime.md "Robot stream")
// must return a decode error or a consistent message: counts within their bounds, sensor ids
// inside the 512 a datagram may carry, finite positions and velocities, distances >= 0 (+inf =
// nothing in range); and what it accepts re-encodes and decodes to the same counts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "teleomap/runtime/robot_protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace tr = teleomap::runtime;
  static tr::RobotMessage m, again;  // 4 KB each: off the fuzzer's stack
  if (tr::decodeRobotState(std::span<const std::uint8_t>(data, size), m) != tr::DecodeError::None) return 0;
  if (m.kind == tr::RobotMessageKind::Hello) return 0;
  if (m.nq > tr::kMaxRobotJoints || static_cast<std::size_t>(m.first_sensor) + m.n_sensors > tr::kMaxSensors) std::abort();
  if (m.nq == 0 && m.n_sensors == 0) std::abort();
  if (!std::isfinite(m.t)) std::abort();
  for (std::size_t j = 0; j < m.nq; ++j) {
    if (!std::isfinite(m.q[j]) || (m.has_velocity && !std::isfinite(m.qd[j]))) std::abort();
  }
  for (std::size_t k = 0; k < m.n_sensors; ++k) {
    if (!(m.distance[k] >= 0.0)) std::abort();
  }
  static std::uint8_t buf[tr::kMaxRobotDatagram];
  const std::size_t n = tr::encodeRobotStateBinary(m, buf);
  if (n == 0) return 0;  // a full rig with 16 joints may exceed the datagram size
  if (tr::decodeRobotState({buf, n}, again) != tr::DecodeError::None) {
    // float32 rounds a huge finite distance to +inf (nothing in range): still valid; anything else is a bug
    std::abort();
  }
  if (again.nq != m.nq || again.n_sensors != m.n_sensors || again.first_sensor != m.first_sensor) std::abort();
  return 0;
}

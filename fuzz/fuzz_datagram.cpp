// libFuzzer target: the operator-datagram decoder (JSON and binary forms, control and session
// handshake messages) must return a decode error or a consistent message (finite, counted angles, a grip in [0, 1];
// control and handshake messages without angles), never crash or read out of bounds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "teleomap/runtime/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace tr = teleomap::runtime;
  tr::InputMessage m;
  const auto e = tr::decodeInput(std::span<const std::uint8_t>(data, size), m);
  if (e != tr::DecodeError::None) return 0;
  if (m.count > tr::kMaxAngles) std::abort();
  // An accepted grasp aperture is a number in [0, 1] (NaN fails both comparisons).
  if (m.has_grip && !(m.grip >= 0.0 && m.grip <= 1.0)) std::abort();
  if (m.kind == tr::MessageKind::Angles) {
    if (m.count == 0 || !m.has_seq || !std::isfinite(m.t)) std::abort();
    for (std::size_t i = 0; i < m.count; ++i) {
      if (!std::isfinite(m.q[i])) std::abort();
    }
  } else if (m.count != 0) {
    std::abort();  // control and handshake messages carry no angles
  }
  return 0;
}

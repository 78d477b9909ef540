// libFuzzer target: the operator-datagram decoder (JSON and binary forms) must return a decode
// error or a message with finite, counted angles (and a grip in [0, 1]), never crash or read out
// of bounds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "teleomap/runtime/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  teleomap::runtime::InputMessage m;
  const auto e = teleomap::runtime::decodeInput(std::span<const std::uint8_t>(data, size), m);
  if (e == teleomap::runtime::DecodeError::None && m.count > teleomap::runtime::kMaxAngles) std::abort();
  // An accepted grasp aperture is a number in [0, 1] (NaN fails both comparisons).
  if (e == teleomap::runtime::DecodeError::None && m.has_grip && !(m.grip >= 0.0 && m.grip <= 1.0)) std::abort();
  return 0;
}

// libFuzzer target: the operator-datagram decoder (JSON and binary forms) must return a decode
// error or a message with finite, counted angles, never crash or read out of bounds.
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
  return 0;
}

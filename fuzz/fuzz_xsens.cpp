// libFuzzer target: the Xsens MVN decoder (pose datagrams "MXTP02" with or without finger-tracking
// segments, split samples' continuations, joint-angle datagrams "MXTP20"; big-endian) must return a reason or seven finite angles (and an aperture in [0, 1]),
// never crash, read out of bounds or allocate (the decoder runs inside the control cycle).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>
#include <string>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/runtime/suit_streams.hpp"

namespace {
std::string dataDir() { return teleomap::dataDir().string(); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::unique_ptr<teleomap::runtime::SuitDecoder> decoder = teleomap::runtime::SuitDecoder::xsens({});
  teleomap::runtime::InputMessage m;
  const auto e = decoder->decode(std::span<const std::uint8_t>(data, size), 0.0, m);
  if (e == teleomap::runtime::SuitError::None) {
    if (m.count != 7) std::abort();
    for (int k = 0; k < 7; ++k) {
      if (!std::isfinite(m.q[static_cast<std::size_t>(k)])) std::abort();
    }
    // The grasp aperture from finger-tracking segments, when there is one: within [0, 1].
    if (m.has_grip && !(m.grip >= 0.0 && m.grip <= 1.0)) std::abort();
  }
  return 0;
}

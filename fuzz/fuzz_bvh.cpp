// libFuzzer target: our BVH path (parser + arm extraction) must throw InputError or return a
// valid clip, never crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "teleomap/core/error.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/io/skeleton_animation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto anim = teleomap::io::parseBvh(text, "fuzz.bvh");
    teleomap::io::MotionLoadOptions o;
    o.left_arm = size % 2 == 1;  // both arms get exercised
    const auto clip = teleomap::io::extractArmMotion(anim, o);
    teleomap::human::validateMotionClip(clip, "fuzz.bvh");
  } catch (const teleomap::InputError&) {
  }
  return 0;
}

// libFuzzer target: the motion CSV reader must throw InputError or return a valid clip, never crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "teleomap/core/error.hpp"
#include "teleomap/io/motion_source.hpp"
#include "teleomap/io/motion_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto clip = teleomap::io::readMotionCsvFromString(text, "fuzz.csv");
    teleomap::human::validateMotionClip(clip, "fuzz.csv");  // what it returns must be valid
    (void)teleomap::io::motionCsvToString(clip);
  } catch (const teleomap::InputError&) {
  }
  return 0;
}

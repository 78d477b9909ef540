// libFuzzer target: the scenario loader, the `safety:` settings block and rig files must throw
// InputError or return a valid object, never crash, hang or leak. The first byte picks the loader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0:
        (void)teleomap::sim::loadScenarioFromString(text, "fuzz_scenario.yaml", teleomap::dataDir() / "scenarios");
        break;
      case 1: (void)teleomap::cycle::parseSafetySettings(text, "fuzz_scenario.yaml"); break;
      default: {
        const teleomap::safety::RigFile rig = teleomap::safety::loadRigFromString(text, "fuzz_rig.yaml");
        // What the rig file says must also make a rig (or a clear error) on a real arm.
        (void)teleomap::cycle::parseSafetySettings("", "fuzz_rig.yaml", &rig);
        break;
      }
    }
  } catch (const teleomap::InputError&) {
  }
  return 0;
}

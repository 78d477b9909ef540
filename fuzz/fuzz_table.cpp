// libFuzzer target: the mapping-table loader (YAML, Eq. 1 rows, segment and condition checks)
// must throw InputError or return a table, never crash, hang or leak.
#include <cstddef>
#include <cstdint>
#include <string>

#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/mapping_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const teleomap::kinematics::Model slave =
      teleomap::kinematics::loadUrdfModel(teleomap::kinematics::resolveRobot("lingxi5"));
  static const teleomap::kinematics::Model master = teleomap::human::loadHumanArm();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)teleomap::mapping::loadMappingTableFromString(text, "fuzz.yaml", slave, &master);
  } catch (const teleomap::InputError&) {
  }
  return 0;
}

// libFuzzer target: the YAML loaders of scenes, habitual workspaces and robot profiles must throw
// InputError or return a valid object, never crash, hang or leak. The first byte picks the loader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "teleomap/core/error.hpp"
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/sim/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const teleomap::kinematics::Model slave =
      teleomap::kinematics::loadUrdfModel(teleomap::kinematics::resolveRobot("lingxi5"));
  static const teleomap::kinematics::Model master = teleomap::human::loadHumanArm();
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0: (void)teleomap::sim::loadSceneFromString(text, "fuzz_scene.yaml"); break;
      case 1: (void)teleomap::mapping::loadHabitualWorkspaceFromString(text, "fuzz_habitual.yaml", &master, &slave); break;
      default: (void)teleomap::mapping::loadRobotProfileFromString(text, "fuzz.profile.yaml", slave); break;
    }
  } catch (const teleomap::InputError&) {
  }
  return 0;
}

// libFuzzer target: the URDF loader (urdfdom + our chain extraction and checks) must throw
// InputError or return a valid model, never crash, hang or leak.
#include <cstddef>
#include <cstdint>
#include <string>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const teleomap::kinematics::Model m = teleomap::kinematics::loadUrdfModelFromString(text, "fuzz.urdf");
    // A model that loads must also run: FK at its neutral configuration.
    teleomap::kinematics::Data d(m);
    teleomap::kinematics::forwardKinematics(m, d, m.neutralConfiguration());
  } catch (const teleomap::InputError&) {
  }
  return 0;
}

#pragma once
// The built-in models, loaded once per test program.
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/model.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

namespace teleomap::test {

inline const kinematics::Model& builtinSlave() {
  static const kinematics::Model m = kinematics::loadUrdfModel(kinematics::resolveRobot("lingxi5"));
  return m;
}

inline const kinematics::Model& builtinHuman() {
  static const kinematics::Model m = human::loadHumanArm();
  return m;
}

}  // namespace teleomap::test

#pragma once
// The built-in master, slave, habitual workspace, Table 1 and the synthesized table, loaded once, for the benchmarks
// that run the mapping.
#include "teleomap/human/human_arm.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/mapping_table.hpp"

namespace teleomap::bench {

struct MappingFixture {
  kinematics::Model master = human::loadHumanArm();
  kinematics::Model slave = kinematics::loadUrdfModel(kinematics::resolveRobot("lingxi5"));
  mapping::HabitualWorkspace habitual = mapping::loadHabitualWorkspace("lingxi5_habitual");
  mapping::MappingTable table = mapping::loadMappingTable("lingxi5_table1", slave);
  mapping::MappingTable synth = mapping::loadMappingTable("lingxi5_synth", slave);  // the default
};

}  // namespace teleomap::bench

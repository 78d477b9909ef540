#pragma once
// The tool goal a synthesized table carries (MappingTable::tool_goal, docs/mapping.md "The tool
// goal"): goal = offset + scale (palm - shoulder). Fitted to the table's own rows, so that the
// mapper's correction pulls the tool onto the affine copy of the palm that the rows already make
// on average, shrunk by `share` about its centre (a smaller copy asks less of the slave's reach
// and speed).
#include <cstdint>
#include <string>

#include "teleomap/kinematics/model.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/mapping_table.hpp"

namespace teleomap::mapping {

// How fitToolGoal() samples and shrinks.
struct ToolGoalFitOptions {
  double share = 0.8;       // [-] the goal's scale as a share of the rows' own palm -> tool scale (in (0, 2]);
                            //     chosen on the tuning recordings (0.7, 0.8, 0.9, 1 tried)
  int samples = 2000;       // [-] operator poses, around the middle of the habitual workspace (sd a quarter
                            //     of each range, inside it), as synthesis samples its targets
  std::uint64_t seed = 1;   // [-]
};

/// The least-squares affine fit tool = offset + s palm of the table's rows (elbow condition and
/// position limits applied) over operator poses of the habitual workspace; then scale = share s and
/// the offset moved so that the mean pose's goal stays where it was. `tool_link` is the slave's
/// tool. Throws InputError for an unknown link or bad options, or when the palm does not move.
ToolGoal fitToolGoal(const MappingTable& table, const kinematics::Model& master, const kinematics::Model& slave,
                     const HabitualWorkspace* habitual, const std::string& tool_link,
                     const ToolGoalFitOptions& options = {});

/// The `tool_goal: {...}` line of a table file (with its newline).
std::string toolGoalYaml(const ToolGoal& goal);

}  // namespace teleomap::mapping

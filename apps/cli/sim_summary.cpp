#include "sim_summary.hpp"

#include <fmt/core.h>

namespace teleomap::cli {

void printSimSummary(const std::vector<sim::SimResult>& results) {
  fmt::print("{:<28} {:<9} {:>7} {:>9} {:>10} {:>7} {:>6} {:>9}\n", "scenario", "mapping", "shape",
             "intuitive", "min obst.", "alarms", "IK", "us/frame");
  fmt::print("{:<28} {:<9} {:>7} {:>9} {:>10} {:>7} {:>6} {:>9}\n", "", "", "dist.", "dist.",
             "dist. [m]", "", "fails", "");
  for (const auto& r : results) {
    const auto& m = r.metrics;
    const std::string obst = m.min_obstacle_distance >= 0 ? fmt::format("{:.3f}", m.min_obstacle_distance) : "-";
    fmt::print("{:<28} {:<9} {:>7.3f} {:>9.3f} {:>10} {:>7} {:>6} {:>9.2f}\n", r.scenario.name,
               r.scenario.teleop.mapping == runtime::MappingKind::Table ? "table" : "baseline",
               m.similarity.shape_distance, m.similarity.intuitive_distance, obst, m.alarms,
               m.ik_failures, m.cycle_time.mean * 1e6);
  }
  fmt::print("shape distance: Procrustes (rotation, scale, translation); intuitive: scale and "
             "translation only; 0 = same path, 1 = nothing in common.\n");
}

}  // namespace teleomap::cli

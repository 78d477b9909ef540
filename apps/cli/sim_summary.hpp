#pragma once
// The one-screen summary table of sim and demo runs.
#include <vector>

#include "teleomap/sim/sim_runner.hpp"

namespace teleomap::cli {

void printSimSummary(const std::vector<sim::SimResult>& results);

}  // namespace teleomap::cli

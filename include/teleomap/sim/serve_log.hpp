#pragma once
// Reading the cycle log of `teleomap serve --log` back into a run, so that a live session can be
// looked at in the same report as a simulation (`teleomap report LOG`).
#include <filesystem>
#include <string>

#include "teleomap/sim/sim_runner.hpp"

namespace teleomap::sim {

/// Parse a serve log (docs/runtime.md) recorded with the slave `robot` (file or built-in) and an
/// operator of `stature` [m]; arm poses are recomputed by forward kinematics. Throws InputError
/// naming the file and line for a malformed log.
SimResult readServeLog(const std::filesystem::path& log, const std::string& robot = "lingxi5",
                       double stature = 1.70);

}  // namespace teleomap::sim

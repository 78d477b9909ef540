#pragma once
// The imperfections of simulated proximity readings (sim::ProximitySimulator). Here, below the
// cycle stage, because a scenario's `safety:` block sets them (cycle::SafetySettings) and the
// cycle must not depend on the simulation that reads them.
#include <cstdint>

namespace teleomap::safety {

// Imperfections of the simulated readings.
struct ProximityConfig {
  double noise_stddev = 0.0;          // [m] Gaussian noise added to every hit distance
  double dropout_probability = 0.0;   // per sensor and cycle: the reading is lost (valid = false)
  std::uint64_t seed = 1;             // of the noise and drop-outs
};

/// Throws InputError naming the field.
void validate(const ProximityConfig& config);

}  // namespace teleomap::safety

#include "teleomap/safety/proximity_config.hpp"

#include <cmath>

#include "teleomap/core/error.hpp"

namespace teleomap::safety {

void validate(const ProximityConfig& c) {
  if (!std::isfinite(c.noise_stddev) || c.noise_stddev < 0.0)
    throw InputError("proximity config: noise_stddev: must be finite and >= 0 [m]");
  if (!std::isfinite(c.dropout_probability) || c.dropout_probability < 0.0 || c.dropout_probability > 1.0)
    throw InputError("proximity config: dropout_probability: must be in [0, 1]");
}

}  // namespace teleomap::safety

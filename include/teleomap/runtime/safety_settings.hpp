#pragma once
// The safety parameters of a scenario (`safety:` block) or of `teleomap serve`: one declarative
// table of every parameter with its type, default, unit, bounds and meaning; a block is validated
// as a whole against it (unknown keys, wrong types, values out of bounds, all reported with the
// file and key) and then by the safety layer's own validate() functions.
#include <string>
#include <vector>

#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/safety/sensor_rig.hpp"
#include "teleomap/sim/proximity.hpp"

namespace teleomap::runtime {

struct SafetySettings {
  bool enabled = true;                 // false: no safety layer (mapping only)
  safety::SafetyConfig filter;
  safety::RigConfig rig;
  sim::ProximityConfig proximity;
};

struct ParameterInfo {
  std::string key;
  std::string type;       // number, integer, bool, choice
  std::string default_value;
  std::string unit;
  std::string bounds;
  std::string meaning;
};

/// Every parameter, in the order docs/scenarios.md lists them.
const std::vector<ParameterInfo>& safetyParameters();

/// Parse a `safety:` YAML block (may be empty: all defaults). Throws InputError "<source>:
/// safety.<key>: ..." for anything not in the table or out of bounds.
SafetySettings parseSafetySettings(const std::string& yaml, const std::string& source);

}  // namespace teleomap::runtime

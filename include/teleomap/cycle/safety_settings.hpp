#pragma once
// The safety parameters of a scenario (`safety:` block) or of `teleomap serve`: one declarative
// table of every parameter with its type, default, unit, bounds and meaning; a block is validated
// as a whole against it (unknown keys, wrong types, values out of bounds, all reported with the
// file and key) and then by the safety layer's own validate() functions.
#include <optional>
#include <string>
#include <vector>

#include "teleomap/safety/proximity_config.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/safety/safety_filter.hpp"
#include "teleomap/safety/sensor_rig.hpp"

namespace teleomap::cycle {

// A scenario's or `serve`'s safety settings, validated (the header above).
struct SafetySettings {
  bool enabled = true;                 // false: no safety layer (mapping only)
  safety::SafetyConfig filter;  // the safety filter's configuration
  /// The sensor layout: a rig file's (scenario key `rig:`, `--rig`), then the block's rig keys
  /// on top. Default: the designed rig (safety::designedRigConfig()), not the paper's layout.
  safety::RigConfig rig = safety::designedRigConfig();
  /// Second layer, simulation only (needs the scene): the command is also held back by the exact
  /// clearance of the link capsules to the known scene (sim::GeometricGuard). Off by default: a
  /// real slave does not know its scene, and the sensors alone must keep it clear.
  bool geometric_guard = false;
  double guard_margin = 0.01;  // [m] the guard keeps at least this clearance (or what there is)
  safety::ProximityConfig proximity;  // simulated sensors: noise, drop-outs
};

// One row of the parameter table (docs/scenarios.md).
struct ParameterInfo {
  std::string key;  // key in the `safety:` block
  std::string type;       // number, integer, bool, choice
  std::string default_value;  // as text
  std::string unit;  // e.g. "m", "s"; empty for none
  std::string bounds;  // as text, e.g. "> 0"
  std::string meaning;  // one sentence
};

/// Every parameter, in the order docs/scenarios.md lists them.
const std::vector<ParameterInfo>& safetyParameters();

/// Parse a `safety:` YAML block (may be empty: all defaults). Throws InputError "<source>:
/// safety.<key>: ..." for anything not in the table or out of bounds.
/// `base_rig`, if given, is the rig the block's rig keys change (a scenario's `rig:` file).
SafetySettings parseSafetySettings(const std::string& yaml, const std::string& source,
                                   const safety::RigFile* base_rig = nullptr);

/// A rig as a robot profile names it, and the rig loaded.
struct NamedRig {
  std::string name;    // as the profile gives it (`rig: ur5`)
  safety::RigFile rig;  // that rig, loaded
};

/// The sensor rig `robot` (a built-in name or a URDF) uses when none is given: the one its robot
/// profile names (`rig:`, e.g. UR5's data/rigs/ur5.yaml), loaded; nullopt for the built-in
/// designed rig. Throws InputError naming the profile when that rig does not load.
std::optional<NamedRig> defaultRig(const std::string& robot);

}  // namespace teleomap::cycle

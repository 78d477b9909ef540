#pragma once
// Rig files: the layout of the proximity sensors as YAML (docs/safety.md, "Rig files"), what
// `teleomap rig` writes and `sim` (scenario key `rig:`, `--rig`) and `serve` (`--rig`) read. The
// layout is parametric (rings, sensors per ring, cones) and placed on the robot's collision
// capsules by makeSensorRig, so one file fits every arm. Built-in names: `paper` (the paper's
// three rings per link) and `designed` (the default: what `teleomap rig lingxi5` proposes).
#include <filesystem>
#include <string>
#include <vector>

#include "teleomap/safety/sensor_rig.hpp"

namespace teleomap::safety {

// A rig file (the header above): a named layout and what it claims.
struct RigFile {
  std::string name;            // default: the file stem or the built-in name
  std::string source;          // the file, or "built-in rig NAME"
  std::string robot;           // the robot it was designed for (informative; empty = any)
  double obstacle_size = 0.0;  // [m] declared: every obstacle larger than this is seen in time
                               //     (0 = nothing declared)
  RigConfig config;  // the layout
};

/// The paper's layout (three rings per link: both ends and the middle, 8 sensors each, 15 deg
/// cones, 5 end-face sensors): RigConfig{}.
RigConfig paperRigConfig();
/// The default of `sim` and `serve`: what `teleomap rig lingxi5 --obstacle-size 0.05` proposes
/// (docs/safety.md, "Sensor coverage"): rings at most 0.1 m apart close the gaps between rings,
/// an 8-sensor ring on the chamfered tip the rounded gripper end, and 26 deg cones sampled by 9
/// rays the gaps around a ring. Inline: it initialises SafetySettings.
inline RigConfig designedRigConfig() {
  RigConfig c;
  c.ring_spacing = 0.10;
  c.tip_ring_sensors = 8;
  c.cone_half_angle = 0.45;
  c.rays_per_sensor = 9;
  return c;
}

/// `designed`, `paper`, then the rigs shipped in data/rigs/ (by file stem, e.g. `ur5`).
std::vector<std::string> builtinRigNames();

/// A built-in name or a YAML file. Unknown keys, wrong types, values out of bounds, malformed
/// YAML: InputError naming the file, the line and the key.
RigFile loadRig(const std::string& name_or_path);
// The same from YAML text; `source` names it in errors.
RigFile loadRigFromString(const std::string& yaml, const std::string& source);

/// The file's text (every key, with its unit in a comment); loadRigFromString reads it back.
std::string rigYaml(const RigFile& rig);

}  // namespace teleomap::safety

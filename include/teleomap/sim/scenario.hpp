#pragma once
// A scenario file (YAML) makes the whole pipeline runnable from one file: motion source, slave,
// mapping, scene, safety settings, control rate, duration. docs/scenarios.md lists every key.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "teleomap/cycle/teleop_pipeline.hpp"
#include "teleomap/io/motion_source.hpp"

namespace teleomap::sim {

/// The longest run a scenario may ask for [s], whether from `duration` or from the motion's own
/// length plus `settle` (the runner keeps every cycle in memory).
inline constexpr double kMaxScenarioDuration = 3600.0;

// A scenario (the file's keys, docs/scenarios.md), validated and with its paths resolved.
struct Scenario {
  std::string name;                 // default: the file stem
  std::string description;  // free text
  std::string source;               // the scenario file
  std::string motion;               // built-in motion name or file (resolved)
  io::MotionLoadOptions motion_options;  // how the motion is read
  cycle::TeleopConfig teleop;     // robot, mapping, table, habitual, stature
  std::string scene;                // scene file or built-in name; empty = free space
  std::string rig;                  // rig file or built-in name (`rig:`); empty = the designed rig
  std::string safety_yaml;          // the `safety:` block as YAML text (validated by the safety layer)
  double rate = 100.0;              // [Hz] control rate
  double duration = 0.0;            // [s] 0 = the motion's length plus `settle`
  double settle = 0.5;              // [s] simulated after the motion ends
  bool start_engaged = true;        // true: the slave starts at the mapped pose of the first frame
  Eigen::VectorXd initial_slave;    // [rad] slave pose before the engage ramp (`start: ramp` only)
  int initial_slave_line = 0;       // its line in the file (1-based; 0: not from a file)
};

/// Read and validate a scenario (a file or a built-in name, data/scenarios/<name>.yaml). Relative
/// paths inside are relative to the scenario's folder. Throws InputError naming the file and the
/// key: unknown keys, wrong types, missing files, impossible settings (rate outside [1, 1000] Hz,
/// negative duration, a mapping that is neither table nor baseline ...).
Scenario loadScenario(const std::string& name_or_path);
// The same from YAML text; `source` names it in errors, `base_dir` resolves relative paths.
Scenario loadScenarioFromString(const std::string& yaml, const std::string& source,
                                const std::filesystem::path& base_dir);

/// Replace the scenario's rig (`sim --rig`): the rig file's layout, then the scenario's `safety:`
/// rig keys on top. Throws InputError naming the rig file.
void setScenarioRig(Scenario& scenario, const std::string& rig_name_or_file);

/// The built-in scenario names, sorted.
std::vector<std::string> builtinScenarioNames();

}  // namespace teleomap::sim

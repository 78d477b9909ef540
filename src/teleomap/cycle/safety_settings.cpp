#include "teleomap/cycle/safety_settings.hpp"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <limits>

#include "teleomap/core/error.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "../core/yaml_text.hpp"
#include "safety_settings_yaml.hpp"

namespace teleomap::cycle {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Param {
  ParameterInfo info;
  double lo = -kInf, hi = kInf;  // numbers and integers
  std::vector<std::string> choices;
  // Errors name the file, the line and `key` ("safety.KEY": yamlWhere).
  std::function<void(SafetySettings&, const YAML::Node&, const std::string& source, const std::string& key)> apply;
};

// The shortest text that reads back as v: 0.2, 1000, 1e+300 (std::to_string gave 1e300 as 301
// digits and 1e-300 as "0", issue 22 item 18).
std::string fmtNum(double v) { return fmt::format("{}", v); }

double number(const YAML::Node& n, const std::string& source, const std::string& key, double lo, double hi) {
  const double v = yamlNumber(n, source, key);
  const std::string where = yamlWhere(n, source, key);
  if (v < lo || v > hi) {
    throw InputError(fmt::format("{}: {} is outside [{}, {}]", where, fmtNum(v), fmtNum(lo),
                                 std::isinf(hi) ? std::string("inf") : fmtNum(hi)));
  }
  return v;
}

Param num(std::string key, double def, std::string unit, double lo, double hi, std::string meaning,
          std::function<void(SafetySettings&, double)> set) {
  Param p;
  p.info = {key, "number", fmtNum(def), std::move(unit),
            fmt::format("[{}, {}]", fmtNum(lo), std::isinf(hi) ? std::string("inf") : fmtNum(hi)), std::move(meaning)};
  p.lo = lo;
  p.hi = hi;
  p.apply = [lo, hi, set](SafetySettings& s, const YAML::Node& n, const std::string& source, const std::string& name) {
    set(s, number(n, source, name, lo, hi));
  };
  return p;
}

Param integer(std::string key, int def, int lo, int hi, std::string meaning,
              std::function<void(SafetySettings&, int)> set) {
  Param p;
  p.info = {key, "integer", std::to_string(def), "", fmt::format("[{}, {}]", lo, hi), std::move(meaning)};
  p.apply = [lo, hi, set](SafetySettings& s, const YAML::Node& n, const std::string& source, const std::string& name) {
    const double v = number(n, source, name, lo, hi);
    if (v != std::floor(v)) throw InputError(yamlWhere(n, source, name) + ": expected a whole number");
    set(s, static_cast<int>(v));
  };
  return p;
}

Param choice(std::string key, std::string def, std::vector<std::string> choices, std::string meaning,
             std::function<void(SafetySettings&, const std::string&)> set) {
  Param p;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : " | ") + c;
  p.info = {key, "choice", def, "", list, std::move(meaning)};
  p.apply = [choices, list, set](SafetySettings& s, const YAML::Node& n, const std::string& source,
                                 const std::string& name) {
    const std::string& v = yamlScalar(n, source, name);
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
      throw InputError(yamlWhere(n, source, name) + ": '" + v + "' is not one of " + list);
    }
    set(s, v);
  };
  return p;
}

Param flag(std::string key, bool def, std::string meaning, std::function<void(SafetySettings&, bool)> set) {
  Param p;
  p.info = {std::move(key), "bool", def ? "true" : "false", "", "true | false", std::move(meaning)};
  p.apply = [set = std::move(set)](SafetySettings& s, const YAML::Node& n, const std::string& source,
                                   const std::string& name) { set(s, yamlBool(n, source, name)); };
  return p;
}

const std::vector<Param>& params() {
  static const std::vector<Param> table = [] {
    const SafetySettings d;
    std::vector<Param> t;
    t.push_back(flag("enabled", true, "run the safety layer at all",
                     [](SafetySettings& s, bool v) { s.enabled = v; }));
    t.push_back(choice("selection", "jacobian", {"jacobian", "uniform", "uniform_approaching"},
                       "which joints a sensor slows: the paper's Eq. 2 (jacobian), or one factor for all (MoveIt Servo way)",
                       [](SafetySettings& s, const std::string& v) {
                         s.filter.selection = v == "jacobian" ? safety::JointSelection::Jacobian
                                              : v == "uniform" ? safety::JointSelection::Uniform
                                                               : safety::JointSelection::UniformApproaching;
                       }));
    t.push_back(choice("law", "step", {"step", "ramp"},
                       "Eq. 3 factor in the cautious zone: the paper's step 1/kappa, or a continuous ramp",
                       [](SafetySettings& s, const std::string& v) {
                         s.filter.zones.law = v == "step" ? safety::ScalingLaw::Step : safety::ScalingLaw::Ramp;
                       }));
    t.push_back(flag("cover_end", d.filter.cover_end,
                     "end-ring sensors also hold back the rounded link end beyond them (false = the paper's sensor points only)",
                     [](SafetySettings& s, bool v) { s.filter.cover_end = v; }));
    t.push_back(num("caution_distance", d.filter.zones.caution_distance, "m", 0.001, 5.0,
                    "C: beyond it increments pass with factor 1",
                    [](SafetySettings& s, double v) { s.filter.zones.caution_distance = v; }));
    t.push_back(num("stop_distance", d.filter.zones.stop_distance, "m", 0.0, 5.0,
                    "stop margin: no motion towards the obstacle inside it",
                    [](SafetySettings& s, double v) { s.filter.zones.stop_distance = v; }));
    t.push_back(num("kappa", d.filter.zones.kappa, "", 1.0001, 1000.0,
                    "Eq. 3: increments towards the obstacle divided by kappa in the cautious zone",
                    [](SafetySettings& s, double v) { s.filter.zones.kappa = v; }));
    t.push_back(num("alarm_hysteresis", d.filter.alarms.hysteresis, "m", 0.0, 1.0,
                    "an alarm level is left only this far beyond the distance that raised it",
                    [](SafetySettings& s, double v) { s.filter.alarms.hysteresis = v; }));
    t.push_back(num("catchup_time", d.filter.catchup_time, "s", 0.001, 60.0,
                    "time constant of the convergence back to the mapped target",
                    [](SafetySettings& s, double v) { s.filter.catchup_time = v; }));
    t.push_back(num("catchup_speed", d.filter.catchup_speed, "", 0.0, 1.0,
                    "share of each joint's velocity limit the catch-up may use",
                    [](SafetySettings& s, double v) { s.filter.catchup_speed = v; }));
    t.push_back(num("velocity_scale", d.filter.velocity_scale, "", 0.001, 1.0,
                    "share of the model's velocity limits used",
                    [](SafetySettings& s, double v) { s.filter.velocity_scale = v; }));
    t.push_back(num("approach_filter_time", d.filter.approach_filter_time, "s", 0.0, 10.0,
                    "low-pass time constant of the approach speed per sensor",
                    [](SafetySettings& s, double v) { s.filter.approach_filter_time = v; }));
    t.push_back(num("anticipation_time", d.filter.anticipation_time, "s", 0.0, 10.0,
                    "distance reduced by approach speed x this (0 = off)",
                    [](SafetySettings& s, double v) { s.filter.anticipation_time = v; }));
    t.push_back(integer("dropout_hold_cycles", d.filter.dropout_hold_cycles, 0, 1000,
                        "an invalid reading repeats the last valid one this many cycles, then the sensor is blind",
                        [](SafetySettings& s, int v) { s.filter.dropout_hold_cycles = v; }));
    t.push_back(num("blind_stop_time", d.filter.blind_stop_time, "s", 0.001, 60.0,
                    "a sensor invalid beyond the hold is blind: motion towards what it cannot see falls to 0 over this time",
                    [](SafetySettings& s, double v) { s.filter.blind_stop_time = v; }));
    t.push_back(integer("sensors_per_ring", d.rig.sensors_per_ring, 1, 64, "sensors evenly around each ring",
                        [](SafetySettings& s, int v) { s.rig.sensors_per_ring = v; }));
    t.push_back(integer("rings_per_link", d.rig.rings_per_link, 1, 16,
                        "rings from end to end of each link (3 = both ends and the middle, the paper); replaces ring_spacing",
                        [](SafetySettings& s, int v) { s.rig.rings_per_link = v; s.rig.ring_spacing = 0.0; }));
    t.push_back(num("ring_spacing", d.rig.ring_spacing, "m", 0.0, 10.0,
                    "rings at most this far apart on every link (0 = rings_per_link)",
                    [](SafetySettings& s, double v) { s.rig.ring_spacing = v; }));
    t.push_back(integer("tip_ring_sensors", d.rig.tip_ring_sensors, 0, 64,
                        "sensors on the distal link's rounded tip, 45 deg off its axis (0 = none, the paper)",
                        [](SafetySettings& s, int v) { s.rig.tip_ring_sensors = v; }));
    t.push_back(integer("axial_sensors", d.rig.axial_sensors, 0, 32,
                        "sensors on the distal link's end face looking along its axis",
                        [](SafetySettings& s, int v) { s.rig.axial_sensors = v; }));
    t.push_back(num("range", d.rig.range, "m", 0.01, 5.0, "maximum distance a sensor reports",
                    [](SafetySettings& s, double v) { s.rig.range = v; }));
    t.push_back(num("cone_half_angle", d.rig.cone_half_angle, "rad", 0.0, 1.5, "half opening of a sensor's cone",
                    [](SafetySettings& s, double v) { s.rig.cone_half_angle = v; }));
    t.push_back(integer("rays_per_sensor", d.rig.rays_per_sensor, 1, 32, "rays the simulator casts per sensor",
                        [](SafetySettings& s, int v) { s.rig.rays_per_sensor = v; }));
    t.push_back(flag("geometric_guard", d.geometric_guard,
                     "simulation only: also hold the command back by the exact clearance to the known scene (second layer)",
                     [](SafetySettings& s, bool v) { s.geometric_guard = v; }));
    t.push_back(num("guard_margin", d.guard_margin, "m", 0.0, 1.0,
                    "the geometric guard keeps at least this clearance to the scene",
                    [](SafetySettings& s, double v) { s.guard_margin = v; }));
    t.push_back(num("noise_stddev", d.proximity.noise_stddev, "m", 0.0, 1.0, "simulated Gaussian noise of a reading",
                    [](SafetySettings& s, double v) { s.proximity.noise_stddev = v; }));
    t.push_back(num("dropout_probability", d.proximity.dropout_probability, "", 0.0, 1.0,
                    "simulated chance that a reading is lost, per sensor and cycle",
                    [](SafetySettings& s, double v) { s.proximity.dropout_probability = v; }));
    t.push_back(integer("seed", 1, 0, 2147483647, "seed of the simulated noise and drop-outs",
                        [](SafetySettings& s, int v) { s.proximity.seed = static_cast<std::uint64_t>(v); }));
    return t;
  }();
  return table;
}

}  // namespace

const std::vector<ParameterInfo>& safetyParameters() {
  static const std::vector<ParameterInfo> infos = [] {
    std::vector<ParameterInfo> v;
    for (const auto& p : params()) v.push_back(p.info);
    return v;
  }();
  return infos;
}

SafetySettings parseSafetySettingsNode(const YAML::Node& root, const std::string& source,
                                       const safety::RigFile* base_rig) {
  SafetySettings s;
  if (base_rig) {
    s.rig = base_rig->config;
  }
  if (!root || root.IsNull()) return s;
  std::string known;
  for (const auto& p : params()) known += (known.empty() ? "" : ", ") + p.info.key;
  yamlRequireMap(root, source, "safety", known);
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();  // parseYamlText refused keys that are not plain names
    const auto& table = params();
    const auto it = std::find_if(table.begin(), table.end(), [&](const Param& p) { return p.info.key == key; });
    if (it == table.end()) {
      throw InputError(yamlWhere(kv.first, source, "safety." + key) + ": unknown parameter (known: " + known + ")");
    }
    it->apply(s, kv.second, source, "safety." + key);
  }
  // The relations between parameters, checked by the safety layer itself.
  try {
    safety::validate(s.filter);
    safety::validate(s.proximity);
  } catch (const InputError& e) {
    throw InputError(source + ": safety: " + e.what());
  }
  return s;
}

SafetySettings parseSafetySettings(const std::string& yaml, const std::string& source,
                                   const safety::RigFile* base_rig) {
  if (yaml.empty()) return parseSafetySettingsNode(YAML::Node(), source, base_rig);
  return parseSafetySettingsNode(parseYamlText(yaml, source), source, base_rig);
}

std::optional<NamedRig> defaultRig(const std::string& robot) {
  const kinematics::Model slave = kinematics::loadUrdfModel(kinematics::resolveRobot(robot));
  const mapping::RobotProfile profile = mapping::loadRobotProfile(robot, slave);
  if (profile.rig.empty()) return std::nullopt;
  try {
    return NamedRig{profile.rig, safety::loadRig(profile.rig)};
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: rig: {}", profile.source, e.what()));
  }
}

}  // namespace teleomap::cycle

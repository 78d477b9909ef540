#include "teleomap/sim/scenario.hpp"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "../core/yaml_text.hpp"
#include "../cycle/safety_settings_yaml.hpp"

namespace teleomap::sim {

namespace {

struct Ctx {
  std::string source;
  std::filesystem::path base;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source + ": " + key + ": " + what);
  }
  /// As fail(), with the line of `node` ("SOURCE:LINE: KEY: WHAT").
  [[noreturn]] void failAt(const YAML::Node& node, const std::string& key, const std::string& what) const {
    throw InputError(yamlWhere(node, source, key) + ": " + what);
  }
};

void checkKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where,
               const Ctx& ctx) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  yamlRequireMap(node, ctx.source, where.empty() ? "(top level)" : where, list);
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();  // parseYamlText refused keys that are not plain names
    if (allowed.count(key) == 0) {
      ctx.failAt(kv.first, (where.empty() ? "" : where + ".") + key, "unknown key (known: " + list + ")");
    }
  }
}

// The accessors name the file, the line and the key (`prefix` + key) of a value of the wrong kind.
std::string getText(const YAML::Node& node, const std::string& key, const std::string& fallback, const Ctx& ctx,
                    const std::string& prefix = "") {
  const YAML::Node v = node[key];
  return v ? yamlScalar(v, ctx.source, prefix + key) : fallback;
}

bool getBool(const YAML::Node& node, const std::string& key, bool fallback, const Ctx& ctx,
             const std::string& prefix = "") {
  const YAML::Node v = node[key];
  return v ? yamlBool(v, ctx.source, prefix + key) : fallback;
}

double getNumber(const YAML::Node& node, const std::string& key, double fallback, const Ctx& ctx,
                 const std::string& prefix = "") {
  const YAML::Node v = node[key];
  return v ? yamlNumber(v, ctx.source, prefix + key) : fallback;
}

// A file named in the scenario: relative to the scenario's folder; otherwise a built-in name.
std::string resolveRelative(const std::string& value, const Ctx& ctx) {
  const std::filesystem::path p(value);
  if (p.is_relative() && (p.has_parent_path() || p.has_extension())) {
    const auto candidate = ctx.base / p;
    std::error_code ec;
    if (std::filesystem::exists(candidate, ec)) return candidate.string();
  }
  return value;
}

}  // namespace

Scenario loadScenarioFromString(const std::string& yaml, const std::string& source,
                                const std::filesystem::path& base_dir) {
  const Ctx ctx{source, base_dir};
  const YAML::Node root = parseYamlText(yaml, source);
  if (!root || root.IsNull()) throw InputError(source + ": empty scenario");
  checkKeys(root,
            {"name", "description", "motion", "motion_options", "robot", "mapping", "table",
             "habitual", "stature", "scene", "rig", "safety", "rate", "duration", "settle", "start",
             "initial_slave"},
            "", ctx);
  Scenario s;
  s.source = source;
  s.name = getText(root, "name", std::filesystem::path(source).stem().string(), ctx);
  s.description = getText(root, "description", "", ctx);
  if (!root["motion"]) ctx.fail("motion", "missing (a built-in motion name or a BVH/FBX/CSV file)");
  s.motion = resolveRelative(getText(root, "motion", "", ctx), ctx);
  {
    std::error_code ec;
    const auto names = io::builtinMotionNames();
    if (!std::filesystem::is_regular_file(s.motion, ec) &&
        std::find(names.begin(), names.end(), s.motion) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      ctx.failAt(root["motion"], "motion", "'" + s.motion + "' is neither a file nor a built-in motion (" + list + ")");
    }
  }

  if (const YAML::Node mo = root["motion_options"]) {
    checkKeys(mo, {"frame_rate", "left_arm", "joint_names", "degrees", "units", "up_axis", "calibration_frame",
                   "calibration_pose", "calibration", "torso_reference", "auto_calibration"}, "motion_options", ctx);
    s.motion_options.frame_rate_override = getNumber(mo, "frame_rate", 0.0, ctx, "motion_options.");
    if (s.motion_options.frame_rate_override < 0) ctx.failAt(mo["frame_rate"], "motion_options.frame_rate", "must be positive");
    s.motion_options.left_arm = getBool(mo, "left_arm", false, ctx, "motion_options.");
    s.motion_options.degrees = getBool(mo, "degrees", false, ctx, "motion_options.");
    // The skeleton-import options (docs/motion-sources.md); checked when the motion is loaded.
    s.motion_options.units = getText(mo, "units", "", ctx, "motion_options.");
    s.motion_options.up_axis = getText(mo, "up_axis", "", ctx, "motion_options.");
    s.motion_options.torso_reference = getText(mo, "torso_reference", "", ctx, "motion_options.");
    if (!s.motion_options.torso_reference.empty() && s.motion_options.torso_reference != "clip" &&
        s.motion_options.torso_reference != "rest") {
      ctx.failAt(mo["torso_reference"], "motion_options.torso_reference", "clip or rest");
    }
    s.motion_options.auto_calibration = getText(mo, "auto_calibration", "", ctx, "motion_options.");
    if (!s.motion_options.auto_calibration.empty() && s.motion_options.auto_calibration != "fallback" &&
        s.motion_options.auto_calibration != "on" && s.motion_options.auto_calibration != "off") {
      ctx.failAt(mo["auto_calibration"], "motion_options.auto_calibration", "fallback, on or off");
    }
    if (!s.motion_options.units.empty()) {
      try {
        io::parseLengthUnit(s.motion_options.units);
      } catch (const InputError& e) {
        ctx.failAt(mo["units"], "motion_options.units", e.what());
      }
    }
    static const std::vector<std::string> kAxes = {"x", "y", "z", "+x", "+y", "+z", "-x", "-y", "-z"};
    if (!s.motion_options.up_axis.empty() &&
        std::find(kAxes.begin(), kAxes.end(), s.motion_options.up_axis) == kAxes.end()) {
      ctx.failAt(mo["up_axis"], "motion_options.up_axis", "x, y, z, -x, -y or -z");
    }
    const double cal = getNumber(mo, "calibration_frame", -1.0, ctx, "motion_options.");
    if (cal != std::floor(cal) || cal < -1 || cal > 1e9) ctx.failAt(mo["calibration_frame"], "motion_options.calibration_frame", "a frame number");
    s.motion_options.calibration_frame = static_cast<int>(cal);
    const std::string pose = getText(mo, "calibration_pose", "", ctx, "motion_options.");
    s.motion_options.calibration_pose =
        (pose.empty() || pose == "tpose" || pose == "npose") ? pose : resolveRelative(pose, ctx);
    const std::string cal_file = getText(mo, "calibration", "", ctx, "motion_options.");
    s.motion_options.calibration_file = cal_file.empty() ? cal_file : resolveRelative(cal_file, ctx);
    if (const YAML::Node jn = mo["joint_names"]) {
      if (!jn.IsSequence() || jn.size() != 4) {
        ctx.failAt(jn, "motion_options.joint_names", "four names: shoulder, upper arm, forearm, hand");
      }
      for (std::size_t i = 0; i < 4; ++i) {
        s.motion_options.joint_names[i] =
            yamlScalar(jn[i], ctx.source, "motion_options.joint_names[" + std::to_string(i) + "]");
      }
    }
  }

  s.teleop.robot = resolveRelative(getText(root, "robot", "lingxi5", ctx), ctx);
  try {
    kinematics::resolveRobot(s.teleop.robot);
  } catch (const InputError& e) {
    ctx.failAt(root["robot"], "robot", e.what());
  }
  const std::string mapping = getText(root, "mapping", "table", ctx);
  if (mapping == "table") {
    s.teleop.mapping = cycle::MappingKind::Table;
  } else if (mapping == "baseline") {
    s.teleop.mapping = cycle::MappingKind::Baseline;
  } else {
    ctx.failAt(root["mapping"], "mapping", "'" + mapping + "' is neither 'table' nor 'baseline' (name a table with `table:`)");
  }
  s.teleop.table = resolveRelative(getText(root, "table", "", ctx), ctx);
  s.teleop.habitual = resolveRelative(getText(root, "habitual", "", ctx), ctx);
  s.teleop.stature = getNumber(root, "stature", 1.70, ctx);
  if (s.teleop.stature < 1.0 || s.teleop.stature > 2.5) ctx.failAt(root["stature"], "stature", "must be in [1.0, 2.5] m");
  s.motion_options.stature = s.teleop.stature;

  s.scene = resolveRelative(getText(root, "scene", "", ctx), ctx);
  auto mustResolve = [&](const std::string& value, const char* key, const auto& resolve) {
    if (value.empty()) return;
    try {
      resolve(value);
    } catch (const InputError& e) {
      ctx.failAt(root[key], key, e.what());
    }
  };
  // Tables and habitual workspaces share data/tables/: each key names only its own kind.
  mustResolve(s.teleop.table, "table", mapping::resolveMappingTable);
  mustResolve(s.teleop.habitual, "habitual", mapping::resolveHabitualWorkspace);
  mustResolve(s.scene, "scene", [](const std::string& v) { resolveDataFile(v, "scenes", {".yaml", ".yml"}); });
  if (const YAML::Node safety = root["safety"]) {
    YAML::Emitter out;
    out << safety;
    s.safety_yaml = out.c_str();
  }
  {
    const std::string rig = getText(root, "rig", "", ctx);
    const auto names = safety::builtinRigNames();
    s.rig = rig.empty() || std::find(names.begin(), names.end(), rig) != names.end() ? rig : resolveRelative(rig, ctx);
  }
  // No rig named: the robot's own (its profile's `rig:`, loaded here), else the built-in designed one.
  std::optional<cycle::NamedRig> own;
  if (s.rig.empty() && (own = cycle::defaultRig(s.teleop.robot))) s.rig = own->name;
  // The block as a node of this file, so that its errors name the scenario's lines.
  if (s.rig.empty()) {
    s.teleop.safety = cycle::parseSafetySettingsNode(root["safety"], source);
  } else {
    safety::RigFile rig;
    if (own) {
      rig = own->rig;
    } else {
      try {
        rig = safety::loadRig(s.rig);
      } catch (const InputError& e) {
        ctx.failAt(root["rig"], "rig", e.what());
      }
    }
    s.teleop.safety = cycle::parseSafetySettingsNode(root["safety"], source, &rig);
  }
  s.rate = getNumber(root, "rate", 100.0, ctx);
  if (s.rate < 1.0 || s.rate > 1000.0) ctx.failAt(root["rate"], "rate", "must be in [1, 1000] Hz");
  s.duration = getNumber(root, "duration", 0.0, ctx);
  if (s.duration < 0.0 || s.duration > kMaxScenarioDuration) {
    ctx.failAt(root["duration"], "duration", fmt::format("must be in [0, {}] s (0 = the motion's length)", kMaxScenarioDuration));
  }
  s.settle = getNumber(root, "settle", 0.5, ctx);
  if (s.settle < 0.0 || s.settle > 60.0) ctx.failAt(root["settle"], "settle", "must be in [0, 60] s");
  const std::string start = getText(root, "start", "engaged", ctx);
  if (start == "engaged") {
    s.start_engaged = true;
  } else if (start == "ramp") {
    s.start_engaged = false;
  } else {
    ctx.failAt(root["start"], "start", "'engaged' (slave starts at the mapped pose) or 'ramp' (engage ramp from initial_slave)");
  }
  if (const YAML::Node init = root["initial_slave"]) {
    yamlRequireSequence(init, ctx.source, "initial_slave", "joint angles [rad]");
    s.initial_slave.resize(static_cast<Eigen::Index>(init.size()));
    for (std::size_t i = 0; i < init.size(); ++i) {
      s.initial_slave[static_cast<Eigen::Index>(i)] =
          yamlNumber(init[i], ctx.source, "initial_slave[" + std::to_string(i) + "]");
    }
    s.initial_slave_line = init.Mark().line + 1;
    // With `start: engaged` the slave starts at the mapped pose: a start pose would be ignored.
    if (s.start_engaged) {
      ctx.failAt(init, "initial_slave",
                 "only with `start: ramp` (with `start: engaged` the slave starts at the mapped pose of frame 0)");
    }
  }
  return s;
}

void setScenarioRig(Scenario& scenario, const std::string& rig_name_or_file) {
  const safety::RigFile rig = safety::loadRig(rig_name_or_file);
  const bool enabled = scenario.teleop.safety.enabled;
  scenario.rig = rig_name_or_file;
  scenario.teleop.safety = cycle::parseSafetySettings(scenario.safety_yaml, scenario.source, &rig);
  scenario.teleop.safety.enabled = enabled;
}

Scenario loadScenario(const std::string& name_or_path) {
  const auto path = resolveDataFile(name_or_path, "scenarios", {".yaml", ".yml"});
  return loadScenarioFromString(readTextFile(path, "scenario"), path.string(), path.parent_path());
}

std::vector<std::string> builtinScenarioNames() { return builtinNames("scenarios", {".yaml"}); }

}  // namespace teleomap::sim

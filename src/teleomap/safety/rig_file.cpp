// Rig files: strict YAML (every error names the file, the line and the key), and the two
// built-in layouts.
#include "teleomap/safety/rig_file.hpp"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../core/yaml_text.hpp"
#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"

namespace teleomap::safety {

RigConfig paperRigConfig() { return RigConfig{}; }


std::vector<std::string> builtinRigNames() {
  std::vector<std::string> names = {"designed", "paper"};
  for (const auto& n : builtinNames("rigs", {".yaml"})) names.push_back(n);
  return names;
}

namespace {

struct Ctx {
  const std::string& source;
  std::string at(const YAML::Node& n, const std::string& key) const {
    const int line = n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
    return line > 0 ? fmt::format("{}:{}: {}", source, line, key) : fmt::format("{}: {}", source, key);
  }
};

double readNumber(const Ctx& c, const YAML::Node& n, const std::string& key, double lo, double hi) {
  double v = 0.0;
  if (!n.IsScalar()) throw InputError(c.at(n, key) + ": expected a number");
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(c.at(n, key) + ": expected a number (got '" + n.Scalar() + "')");
  }
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InputError(c.at(n, key) + fmt::format(": {} is outside [{}, {}]", n.Scalar(), lo, hi));
  return v;
}

int readInt(const Ctx& c, const YAML::Node& n, const std::string& key, int lo, int hi) {
  const double v = readNumber(c, n, key, lo, hi);
  if (v != std::floor(v)) throw InputError(c.at(n, key) + ": expected a whole number (got " + n.Scalar() + ")");
  return static_cast<int>(v);
}

std::string readName(const Ctx& c, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) throw InputError(c.at(n, key) + ": expected a plain name, not a list or a mapping");
  return n.Scalar();
}

HumanSegment readSegment(const Ctx& c, const YAML::Node& n, const std::string& key) {
  const std::string v = readName(c, n, key);
  for (HumanSegment s : {HumanSegment::Shoulder, HumanSegment::UpperArm, HumanSegment::Forearm, HumanSegment::Hand})
    if (v == toString(s)) return s;
  throw InputError(c.at(n, key) + ": '" + v + "' is not one of shoulder, upper_arm, forearm, hand");
}

}  // namespace

RigFile loadRigFromString(const std::string& yaml, const std::string& source) {
  const Ctx c{source};
  const YAML::Node root = parseYamlText(yaml, source);
  if (!root.IsMap()) throw InputError(source + ": expected a mapping of rig keys (docs/safety.md, \"Rig files\")");
  RigFile rig;
  rig.source = source;
  rig.name = std::filesystem::path(source).stem().string();
  // The base is the paper's layout: a file states what it changes (rigYaml writes every key).
  RigConfig& r = rig.config;
  bool spacing = false, rings = false;
  for (const auto& kv : root) {
    if (!kv.first.IsScalar())
      throw InputError(c.at(kv.first, "(key)") + ": a key must be a plain name, not a list or a mapping");
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (key == "name") rig.name = readName(c, v, key);
    else if (key == "robot") rig.robot = readName(c, v, key);
    else if (key == "obstacle_size") rig.obstacle_size = readNumber(c, v, key, 0.0, 10.0);
    else if (key == "sensors_per_ring") r.sensors_per_ring = readInt(c, v, key, 1, 64);
    else if (key == "rings_per_link") { r.rings_per_link = readInt(c, v, key, 1, 64); rings = true; }
    else if (key == "ring_spacing") { r.ring_spacing = readNumber(c, v, key, 0.005, 10.0); spacing = true; }
    else if (key == "end_inset") r.end_inset = readNumber(c, v, key, 0.0, 10.0);
    else if (key == "axial_sensors") r.axial_sensors = readInt(c, v, key, 0, 32);
    else if (key == "tip_ring_sensors") r.tip_ring_sensors = readInt(c, v, key, 0, 64);
    else if (key == "end_ring_sensors") r.end_ring_sensors = readInt(c, v, key, 0, 64);
    else if (key == "min_rings") r.min_rings = readInt(c, v, key, 1, 64);
    else if (key == "range") r.range = readNumber(c, v, key, 0.01, 5.0);
    else if (key == "cone_half_angle") r.cone_half_angle = readNumber(c, v, key, 0.0, 1.5);
    else if (key == "rays_per_sensor") r.rays_per_sensor = readInt(c, v, key, 1, 32);
    else if (key == "include_fixed_links") r.include_fixed_links = yamlBool(v, source, key);
    else if (key == "link_segments") {
      if (!v.IsMap()) throw InputError(c.at(v, key) + ": expected a mapping LINK: shoulder|upper_arm|forearm|hand");
      for (const auto& ls : v) {
        const std::string link = readName(c, ls.first, key);
        r.link_segments.emplace_back(link, readSegment(c, ls.second, key + "." + link));
      }
    } else {
      throw InputError(c.at(kv.first, key) +
                       ": unknown key (known: name, robot, obstacle_size, sensors_per_ring, rings_per_link, "
                       "ring_spacing, min_rings, end_inset, axial_sensors, tip_ring_sensors, end_ring_sensors, range, cone_half_angle, "
                       "rays_per_sensor, include_fixed_links, link_segments)");
    }
  }
  if (spacing && rings)
    throw InputError(source + ": rings_per_link and ring_spacing: give one of them (ring_spacing decides the rings)");
  return rig;
}

RigFile loadRig(const std::string& name_or_path) {
  if (name_or_path == "paper" || name_or_path == "designed") {
    RigFile rig;
    rig.name = name_or_path;
    rig.source = "built-in rig " + name_or_path;
    rig.config = name_or_path == "paper" ? paperRigConfig() : designedRigConfig();
    if (name_or_path == "designed") {
      rig.robot = "lingxi5";
      rig.obstacle_size = 0.05;
    }
    return rig;
  }
  std::filesystem::path file(name_or_path);
  if (!std::filesystem::exists(file)) {
    // A rig shipped in data/rigs/ by its name, as robots, tables and scenes are.
    const std::vector<std::string> shipped = builtinNames("rigs", {".yaml"});
    if (std::find(shipped.begin(), shipped.end(), name_or_path) == shipped.end()) {
      std::string names = "paper, designed";
      for (const auto& n : shipped) names += ", " + n;
      throw InputError("rig '" + name_or_path + "': no such file, and not a built-in rig (" + names + ")");
    }
    file = resolveDataFile(name_or_path, "rigs", {".yaml"});
  }
  return loadRigFromString(readTextFile(file, "rig"), file.string());
}

std::string rigYaml(const RigFile& rig) {
  const RigConfig& r = rig.config;
  std::string s = "# teleomap sensor rig (docs/safety.md, \"Rig files\"); lengths in m, angles in rad\n";
  if (!rig.name.empty()) s += fmt::format("name: {}\n", rig.name);
  if (!rig.robot.empty()) s += fmt::format("robot: {}\n", rig.robot);
  s += fmt::format("obstacle_size: {}       # every obstacle larger than this is seen in time\n", rig.obstacle_size);
  s += fmt::format("sensors_per_ring: {}\n", r.sensors_per_ring);
  if (r.ring_spacing > 0.0) s += fmt::format("ring_spacing: {}        # rings at most this far apart on every link\n", r.ring_spacing);
  else s += fmt::format("rings_per_link: {}\n", r.rings_per_link);
  if (r.min_rings != 2) s += fmt::format("min_rings: {}           # at least this many rings on every link\n", r.min_rings);
  s += fmt::format("end_inset: {}\naxial_sensors: {}\ntip_ring_sensors: {}\n", r.end_inset, r.axial_sensors, r.tip_ring_sensors);
  if (r.end_ring_sensors > 0) s += fmt::format("end_ring_sensors: {}    # on both rounded ends of every link\n", r.end_ring_sensors);
  s += fmt::format("range: {}\ncone_half_angle: {}\nrays_per_sensor: {}\ninclude_fixed_links: {}\n", r.range,
                   r.cone_half_angle, r.rays_per_sensor, r.include_fixed_links ? "true" : "false");
  if (!r.link_segments.empty()) {
    s += "link_segments:\n";
    for (const auto& [link, seg] : r.link_segments) s += fmt::format("  {}: {}\n", link, toString(seg));
  }
  return s;
}

}  // namespace teleomap::safety

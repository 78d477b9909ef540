#include "teleomap/mapping/robot_profile.hpp"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "teleomap/core/error.hpp"
#include "../core/yaml_text.hpp"
#include "teleomap/core/file_io.hpp"
#include "teleomap/kinematics/data.hpp"
#include "teleomap/kinematics/forward_kinematics.hpp"
#include "teleomap/kinematics/urdf_loader.hpp"

namespace teleomap::mapping {

namespace fs = std::filesystem;

namespace {

// The operator's proportions (SPEC 1: upper arm 0.186 H, forearm 0.146 H, palm at half of the
// hand 0.108 H): the share of the shoulder-to-palm length taken by the upper arm, and the share
// of the elbow-to-palm length taken by the forearm.
constexpr double kUpperShare = 0.186 / (0.186 + 0.146 + 0.054);
constexpr double kForeShare = 0.146 / (0.146 + 0.054);

// The chain's distinct points at q = 0 (joint origins and the tip), with the link whose frame
// sits there: the first link whose origin is that point (a joint's child link).
struct ChainPoint {
  Eigen::Vector3d p;
  int link = -1;
  int joint = -1;  // the joint whose origin it is (-1 for the tip)
};

/// The `gripper:` map of a profile. Its joint is not part of the URDF chain (the arm's mapping
/// and kinematics stay as they are): a finger joint at the tool, commanded beside the arm.
template <typename At>
GripperSpec parseGripper(const YAML::Node& n, const At& at) {
  if (!n.IsMap()) throw InputError(fmt::format("{}: gripper must be a map (joint, type, closed, open, speed, ...)", at(n)));
  GripperSpec g;
  bool have_lower = false, have_upper = false, have_initial = false;
  for (const auto& kv : n) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(not a name)");
    const YAML::Node& v = kv.second;
    const auto number = [&]() {
      if (!v.IsScalar()) throw InputError(fmt::format("{}: gripper.{} must be a number", at(v), key));
      try {
        return v.as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(fmt::format("{}: gripper.{}: '{}' is not a number", at(v), key, v.Scalar()));
      }
    };
    if (key == "joint" || key == "type") {
      if (!v.IsScalar() || v.Scalar().empty()) throw InputError(fmt::format("{}: gripper.{} must be a name", at(v), key));
      (key == "joint" ? g.joint : g.type) = v.Scalar();
    } else if (key == "closed") {
      g.closed = number();
    } else if (key == "open") {
      g.open = number();
    } else if (key == "lower") {
      g.lower = number(), have_lower = true;
    } else if (key == "upper") {
      g.upper = number(), have_upper = true;
    } else if (key == "speed") {
      g.speed = number();
    } else if (key == "engage_time") {
      g.engage_time = number();
    } else if (key == "initial") {
      g.initial = number(), have_initial = true;
    } else {
      throw InputError(fmt::format("{}: gripper: unknown key '{}' (known: joint, type, closed, open, lower, upper, "
                                   "speed, engage_time, initial)", at(kv.first), key));
    }
  }
  if (g.joint.empty()) throw InputError(fmt::format("{}: gripper.joint is missing", at(n)));
  // Limits default to the closed..open span; the gripper starts open unless told otherwise.
  if (!have_lower) g.lower = std::min(g.closed, g.open);
  if (!have_upper) g.upper = std::max(g.closed, g.open);
  if (!have_initial) g.initial = g.open;
  validateGripperSpec(g, at(n));
  return g;
}

// The gripper joint is declared by the profile, not read from the URDF (docs/mapping.md,
// "Gripper"): any name will do that cannot be mistaken. It becomes a column of slave.csv and
// cycles.csv (`grip_<joint>`) and a JSON value, so only plain characters; and it must not be a
// joint or link of the arm's chain, whose names the tables, logs and commands already use for the
// arm (a chain joint would then be commanded twice, as an arm coordinate and as the gripper).
void checkGripperJointName(const std::string& joint, const kinematics::Model& model, const std::string& at) {
  const bool plain = joint.size() <= 64 && std::all_of(joint.begin(), joint.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!plain) {
    throw InputError(fmt::format("{}: gripper.joint '{}': use at most 64 letters, digits, '_', '-' or '.' (it names "
                                 "a CSV column)", at, joint));
  }
  if (model.jointIndex(joint) >= 0 || model.linkIndex(joint) >= 0) {
    throw InputError(fmt::format("{}: gripper.joint '{}' is a {} of {}'s arm chain; the gripper is commanded beside "
                                 "the arm and needs a name of its own", at, joint,
                                 model.jointIndex(joint) >= 0 ? "joint" : "link", model.name()));
  }
}

}  // namespace

RobotProfile deriveRobotProfile(const kinematics::Model& model, const std::string& tip_link) {
  RobotProfile p;
  p.robot = model.name();
  p.tip_link = tip_link.empty() ? model.links().back().name : tip_link;
  const int tip = model.linkIndex(p.tip_link);
  if (tip < 0) throw InputError(fmt::format("{}: no link '{}'", model.name(), p.tip_link));
  kinematics::Data d(model);
  kinematics::forwardKinematics(model, d, Eigen::VectorXd::Zero(model.nq()));
  // Movable joints before the tip (joint i moves link i + 1).
  std::vector<int> movable;
  for (int j = 0; j < tip && j < model.numJoints(); ++j) {
    if (model.joint(j).type != kinematics::JointType::Fixed) movable.push_back(j);
  }
  if (movable.size() < 2) {
    throw InputError(fmt::format("{}: {} movable joint(s) before '{}'; a slave arm needs at least 2", model.name(),
                                 movable.size(), p.tip_link));
  }
  // The shoulder: the first joint whose axis is not parallel to the first joint's.
  const Eigen::Vector3d a0 = d.joint_axis[static_cast<size_t>(movable.front())];
  size_t shoulder = 1;
  for (size_t k = 1; k < movable.size(); ++k) {
    if (std::abs(d.joint_axis[static_cast<size_t>(movable[k])].dot(a0)) < 0.9) {
      shoulder = k;
      break;
    }
  }
  std::vector<ChainPoint> pts;
  for (size_t k = shoulder; k < movable.size(); ++k) {
    const int j = movable[k];
    const Eigen::Vector3d x = d.joint_position[static_cast<size_t>(j)];
    if (!pts.empty() && (x - pts.back().p).norm() < 1e-6) continue;
    pts.push_back({x, j + 1, j});
  }
  const Eigen::Vector3d tip_p = d.link_pose[static_cast<size_t>(tip)].p;
  if (pts.empty() || (tip_p - pts.back().p).norm() > 1e-6) pts.push_back({tip_p, tip, -1});
  if (pts.size() < 3) {
    throw InputError(fmt::format("{}: the chain from its shoulder to '{}' has fewer than 3 distinct joint points; "
                                 "declare upper_arm and forearm in a profile file", model.name(), p.tip_link));
  }
  // Cumulative length along the chain from the shoulder.
  std::vector<double> s(pts.size(), 0.0);
  for (size_t k = 1; k < pts.size(); ++k) s[k] = s[k - 1] + (pts[k].p - pts[k - 1].p).norm();
  const double total = s.back();
  size_t elbow = 1;
  double best = 1e300;
  for (size_t k = 1; k + 1 < pts.size(); ++k) {
    const double e = std::abs(s[k] / total - kUpperShare);
    if (e < best) best = e, elbow = k;
  }
  size_t wrist = elbow + 1;
  best = 1e300;
  for (size_t k = elbow + 1; k + 1 < pts.size(); ++k) {
    const double e = std::abs((s[k] - s[elbow]) / (total - s[elbow]) - kForeShare);
    if (e < best) best = e, wrist = k;
  }
  const auto name = [&](size_t k) { return model.link(pts[k].link).name; };
  p.upper_arm_from = name(0);
  p.upper_arm_to = name(elbow);
  p.forearm_from = name(elbow);
  p.forearm_to = name(wrist);
  p.derived_counterparts = true;
  return p;
}

metrics::Counterparts counterpartLinks(const RobotProfile& p, const kinematics::Model& model) {
  return {model.linkIndex(p.upper_arm_from), model.linkIndex(p.upper_arm_to), model.linkIndex(p.forearm_from),
          model.linkIndex(p.forearm_to)};
}

RobotProfile loadRobotProfile(const std::string& robot, const kinematics::Model& model) {
  const fs::path urdf = kinematics::resolveRobot(robot);
  fs::path file = urdf;
  file.replace_extension(".profile.yaml");
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return deriveRobotProfile(model);
  return loadRobotProfileFromString(readTextFile(file, "robot profile"), file.string(), model);
}

RobotProfile loadRobotProfileFromString(const std::string& yaml, const std::string& src, const kinematics::Model& model) {
  YAML::Node root = parseYamlText(yaml, src);
  if (!root.IsMap()) throw InputError(src + ": a robot profile must be a YAML map");
  RobotProfile p;
  p.robot = model.name();
  p.source = src;
  const auto at = [&](const YAML::Node& n) { return fmt::format("{}:{}", src, n.Mark().line + 1); };
  const auto link = [&](const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) throw InputError(fmt::format("{}: {} must be a link name", at(n), key));
    const std::string name = n.Scalar();
    if (model.linkIndex(name) < 0) {
      throw InputError(fmt::format("{}: {}: no link '{}' in {}", at(n), key, name, model.name()));
    }
    return name;
  };
  const auto pair = [&](const YAML::Node& n, const std::string& key, std::string& from, std::string& to) {
    if (!n.IsSequence() || n.size() != 2) throw InputError(fmt::format("{}: {} must be [from_link, to_link]", at(n), key));
    from = link(n[0], key);
    to = link(n[1], key);
    if (from == to) throw InputError(fmt::format("{}: {}: the two links must differ", at(n), key));
  };
  bool have_upper = false, have_fore = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(not a name)");
    const YAML::Node& v = kv.second;
    if (key == "robot" || key == "description") continue;
    if (key == "tip") {
      p.tip_link = link(v, key);
    } else if (key == "table" || key == "habitual" || key == "rig") {
      if (!v.IsScalar() || v.Scalar().empty()) throw InputError(fmt::format("{}: {} must be a built-in name or a file", at(v), key));
      (key == "table" ? p.table : key == "habitual" ? p.habitual : p.rig) = v.Scalar();
    } else if (key == "upper_arm") {
      pair(v, key, p.upper_arm_from, p.upper_arm_to);
      have_upper = true;
    } else if (key == "forearm") {
      pair(v, key, p.forearm_from, p.forearm_to);
      have_fore = true;
    } else if (key == "gripper") {
      p.gripper = parseGripper(v, at);
      checkGripperJointName(p.gripper.joint, model, at(v["joint"]));
    } else if (key == "synthesis") {
      if (!v.IsMap()) throw InputError(fmt::format("{}: synthesis must be a map (posture_weight, orientation_weight, joint_weight, derivative_weight)", at(v)));
      for (const auto& sv : v) {
        const std::string sk = sv.first.IsScalar() ? sv.first.Scalar() : std::string("(not a name)");
        double* field = sk == "posture_weight"      ? &p.posture_weight
                        : sk == "orientation_weight"  ? &p.orientation_weight
                        : sk == "joint_weight"        ? &p.joint_weight
                        : sk == "derivative_weight"   ? &p.derivative_weight
                                                      : nullptr;
        if (field == nullptr) {
          throw InputError(fmt::format("{}: synthesis: unknown key '{}' (known: posture_weight, orientation_weight, "
                                       "joint_weight, derivative_weight)",
                                       at(sv.first), sk));
        }
        double x = -1.0;
        if (sv.second.IsScalar()) {
          try {
            x = sv.second.as<double>();
          } catch (const YAML::Exception&) {
            x = -1.0;
          }
        }
        if (!std::isfinite(x) || x < 0) {
          throw InputError(fmt::format("{}: synthesis: {} must be a finite number >= 0", at(sv.second), sk));
        }
        if (field == &p.joint_weight && !(x > 0 && x < 1)) {
          throw InputError(fmt::format("{}: synthesis: joint_weight {} must be in (0, 1)", at(sv.second), x));
        }
        *field = x;
      }
    } else {
      throw InputError(fmt::format("{}: unknown key '{}' (known: robot, description, tip, table, habitual, rig, upper_arm, "
                                   "forearm, gripper, synthesis)", at(kv.first), key));
    }
  }
  if (p.tip_link.empty()) p.tip_link = model.links().back().name;
  if (!have_upper || !have_fore) {
    const RobotProfile derived = deriveRobotProfile(model, p.tip_link);
    if (!have_upper) p.upper_arm_from = derived.upper_arm_from, p.upper_arm_to = derived.upper_arm_to;
    if (!have_fore) p.forearm_from = derived.forearm_from, p.forearm_to = derived.forearm_to;
    p.derived_counterparts = true;
  }
  return p;
}

}  // namespace teleomap::mapping

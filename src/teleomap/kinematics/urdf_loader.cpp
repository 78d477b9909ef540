#include "teleomap/kinematics/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <fmt/core.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

#include "teleomap/core/data_paths.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"

namespace teleomap::kinematics {

namespace {

// urdfdom reports parse errors through console_bridge; capture them so that the error we throw
// says what was wrong instead of printing to stderr behind our back.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

std::mutex& parserMutex() {
  static std::mutex m;
  return m;
}

Pose toPose(const urdf::Pose& pose, double scale) {
  Pose out;
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  out.R = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  out.p = scale * Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return out;
}

// A size of a collision shape: finite and not negative (a negative radius would put the slave's
// surface inside its own axis and every clearance off by twice the radius).
double shapeSize(double v, const urdf::Link& link, const char* what, const std::string& source) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw InputError(fmt::format("{}: link '{}': collision {} must be a finite number >= 0, got {}", source,
                                 link.name, what, v));
  }
  return v;
}

LinkGeometry toGeometry(const urdf::Link& link, double scale, const std::string& source) {
  LinkGeometry g;
  if (!link.collision || !link.collision->geometry) return g;
  g.origin = toPose(link.collision->origin, scale);
  const auto& geom = link.collision->geometry;
  if (auto cyl = std::dynamic_pointer_cast<urdf::Cylinder>(geom)) {
    g.radius = scale * shapeSize(cyl->radius, link, "cylinder radius", source);
    g.length = scale * shapeSize(cyl->length, link, "cylinder length", source);
    g.present = true;
  } else if (auto sph = std::dynamic_pointer_cast<urdf::Sphere>(geom)) {
    g.radius = scale * shapeSize(sph->radius, link, "sphere radius", source);
    g.present = true;
  } else if (auto box = std::dynamic_pointer_cast<urdf::Box>(geom)) {
    // A box is treated as the cylinder around its z axis that contains it.
    g.radius = scale * 0.5 * std::hypot(shapeSize(box->dim.x, link, "box size x", source),
                                         shapeSize(box->dim.y, link, "box size y", source));
    g.length = scale * shapeSize(box->dim.z, link, "box size z", source);
    g.present = true;
  }
  return g;
}

std::string urdfJointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

Joint toJoint(const urdf::Joint& uj, const std::string& source, double scale) {
  Joint j;
  j.name = uj.name;
  j.origin = toPose(uj.parent_to_joint_origin_transform, scale);
  j.axis = Eigen::Vector3d(uj.axis.x, uj.axis.y, uj.axis.z);
  switch (uj.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: j.type = JointType::Revolute; break;
    case urdf::Joint::PRISMATIC: j.type = JointType::Prismatic; break;
    case urdf::Joint::FIXED: j.type = JointType::Fixed; break;
    default:
      throw InputError(source + ": joint '" + uj.name + "' has type '" + urdfJointTypeName(uj.type) +
                       "', which a serial chain does not support (revolute, continuous, prismatic "
                       "and fixed are)");
  }
  if (uj.mimic) {
    throw InputError(source + ": joint '" + uj.name + "' mimics '" + uj.mimic->joint_name +
                     "'; mimic joints are not supported in a chain");
  }
  if (j.type != JointType::Fixed) {
    if (!(j.axis.norm() > 1e-12)) {
      throw InputError(source + ": joint '" + uj.name + "' has a zero axis");
    }
    if (uj.limits) {
      const double lin = j.type == JointType::Prismatic ? scale : 1.0;
      j.limits.lower = lin * uj.limits->lower;
      j.limits.upper = lin * uj.limits->upper;
      j.limits.velocity = lin * uj.limits->velocity;
      j.limits.effort = uj.limits->effort;
      j.limits.has_position_limits = uj.type != urdf::Joint::CONTINUOUS;
      // A negative speed or effort would turn the velocity bound of every cycle inside out.
      if (!(uj.limits->velocity >= 0.0) || !std::isfinite(uj.limits->velocity)) {
        throw InputError(fmt::format("{}: joint '{}': <limit velocity> must be a finite number >= 0, got {}", source,
                                     uj.name, uj.limits->velocity));
      }
      if (!(uj.limits->effort >= 0.0) || !std::isfinite(uj.limits->effort)) {
        throw InputError(fmt::format("{}: joint '{}': <limit effort> must be a finite number >= 0, got {}", source,
                                     uj.name, uj.limits->effort));
      }
      if (j.limits.has_position_limits && !(j.limits.lower <= j.limits.upper)) {
        throw InputError(source + ": joint '" + uj.name + "' has lower limit above upper limit");
      }
    }
  }
  return j;
}

void collectLeaves(const urdf::Link& link, std::vector<std::string>& leaves) {
  if (link.child_links.empty()) {
    leaves.push_back(link.name);
    return;
  }
  for (const auto& child : link.child_links) collectLeaves(*child, leaves);
}

}  // namespace

Model loadUrdfModelFromString(const std::string& xml, const std::string& source,
                              const ChainSelection& selection) {
  if (!(selection.length_scale > 0.0) || !std::isfinite(selection.length_scale)) {
    throw InputError(source + ": length scale must be a positive number");
  }
  urdf::ModelInterfaceSharedPtr urdf_model;
  std::string messages;
  {
    std::lock_guard<std::mutex> lock(parserMutex());
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.messages += e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    messages = handler.messages;
  }
  if (!urdf_model) {
    throw InputError(source + ": not a valid URDF" + (messages.empty() ? "" : ": " + messages));
  }

  const std::string base_name =
      selection.base_link.empty() ? urdf_model->getRoot()->name : selection.base_link;
  urdf::LinkConstSharedPtr base = urdf_model->getLink(base_name);
  if (!base) throw InputError(source + ": no link named '" + base_name + "' (base link)");

  std::string tip_name = selection.tip_link;
  if (tip_name.empty()) {
    std::vector<std::string> leaves;
    collectLeaves(*base, leaves);
    if (leaves.size() != 1) {
      std::string list;
      for (const auto& l : leaves) list += (list.empty() ? "" : ", ") + l;
      throw InputError(source + ": the tree branches below '" + base_name + "' into " +
                       std::to_string(leaves.size()) + " tips (" + list +
                       "); choose the tip link of the chain");
    }
    tip_name = leaves.front();
  }
  urdf::LinkConstSharedPtr tip = urdf_model->getLink(tip_name);
  if (!tip) throw InputError(source + ": no link named '" + tip_name + "' (tip link)");

  // Walk up from the tip to the base.
  std::vector<urdf::LinkConstSharedPtr> chain_links{tip};
  while (chain_links.back()->name != base_name) {
    urdf::LinkConstSharedPtr parent = chain_links.back()->getParent();
    if (!parent) {
      throw InputError(source + ": tip link '" + tip_name + "' is not below base link '" +
                       base_name + "'");
    }
    chain_links.push_back(parent);
  }
  std::reverse(chain_links.begin(), chain_links.end());

  const double scale = selection.length_scale;
  std::vector<Link> links;
  std::vector<Joint> joints;
  for (size_t i = 0; i < chain_links.size(); ++i) {
    links.push_back(Link{chain_links[i]->name, toGeometry(*chain_links[i], scale, source)});
    if (i > 0) joints.push_back(toJoint(*chain_links[i]->parent_joint, source, scale));
  }
  return Model(urdf_model->getName(), std::move(links), std::move(joints));
}

Model loadUrdfModel(const std::filesystem::path& file, const ChainSelection& selection) {
  const std::string text = readTextFile(file, "URDF");
  if (text.empty()) throw InputError(file.string() + ": empty file");
  return loadUrdfModelFromString(text, file.string(), selection);
}

std::filesystem::path resolveRobot(const std::string& name_or_path) {
  return resolveDataFile(name_or_path, "robots", {".urdf"});
}

}  // namespace teleomap::kinematics

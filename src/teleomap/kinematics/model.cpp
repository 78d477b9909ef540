#include "teleomap/kinematics/model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "teleomap/kinematics/data.hpp"

namespace teleomap::kinematics {

std::string_view toString(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::Fixed: return "fixed";
  }
  return "unknown";
}

namespace {

// Classify an axis as a signed coordinate axis so that forward kinematics can use the cheap
// elementary rotation (most URDF axes are of this kind).
void classifyAxis(const Eigen::Vector3d& axis, Model::AxisKind& kind, double& sign) {
  constexpr double kTol = 1e-15;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3;
    const int b = (k + 2) % 3;
    if (std::abs(axis[a]) <= kTol && std::abs(axis[b]) <= kTol && std::abs(std::abs(axis[k]) - 1.0) <= kTol) {
      kind = static_cast<Model::AxisKind>(k + 1);
      sign = axis[k] > 0 ? 1.0 : -1.0;
      return;
    }
  }
  kind = Model::AxisKind::General;
  sign = 1.0;
}

}  // namespace

Model::Model(std::string name, std::vector<Link> links, std::vector<Joint> joints)
    : name_(std::move(name)), links_(std::move(links)), joints_(std::move(joints)) {
  if (links_.size() != joints_.size() + 1) {
    throw std::invalid_argument("kinematics::Model: a chain needs one link more than joints");
  }
  link_nq_.assign(links_.size(), 0);
  for (size_t i = 0; i < joints_.size(); ++i) {
    Joint& j = joints_[i];
    if (j.type != JointType::Fixed) {
      const double n = j.axis.norm();
      if (!(n > 0.0) || !std::isfinite(n)) {
        throw std::invalid_argument("kinematics::Model: joint '" + j.name + "' has a zero axis");
      }
      j.axis /= n;
      j.q_index = nq_++;
      coordinate_joint_.push_back(static_cast<int>(i));
    } else {
      j.q_index = -1;
    }
    link_nq_[i + 1] = nq_;

    Step s;
    s.origin = j.origin;
    s.axis = j.axis;
    s.type = j.type;
    s.q_index = j.q_index;
    classifyAxis(j.axis, s.axis_kind, s.axis_sign);
    s.origin_rotation_is_identity =
                                    (j.origin.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.0;
    steps_.push_back(s);
  }
}

int Model::linkIndex(std::string_view name) const {
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Model::jointIndex(std::string_view name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::VectorXd Model::lowerLimits() const {
  Eigen::VectorXd v(nq_);
  for (int k = 0; k < nq_; ++k) {
    const Joint& j = joint(jointOfCoordinate(k));
    v[k] = j.limits.has_position_limits ? j.limits.lower : -std::numeric_limits<double>::infinity();
  }
  return v;
}

Eigen::VectorXd Model::upperLimits() const {
  Eigen::VectorXd v(nq_);
  for (int k = 0; k < nq_; ++k) {
    const Joint& j = joint(jointOfCoordinate(k));
    v[k] = j.limits.has_position_limits ? j.limits.upper : std::numeric_limits<double>::infinity();
  }
  return v;
}

Eigen::VectorXd Model::velocityLimits() const {
  Eigen::VectorXd v(nq_);
  for (int k = 0; k < nq_; ++k) {
    const Joint& j = joint(jointOfCoordinate(k));
    v[k] = j.limits.velocity > 0.0 ? j.limits.velocity : std::numeric_limits<double>::infinity();
  }
  return v;
}

Eigen::VectorXd Model::neutralConfiguration() const {
  Eigen::VectorXd v(nq_);
  for (int k = 0; k < nq_; ++k) {
    const Joint& j = joint(jointOfCoordinate(k));
    v[k] = j.limits.has_position_limits ? 0.5 * (j.limits.lower + j.limits.upper) : 0.0;
  }
  return v;
}

Data::Data(const Model& model)
    : link_pose(static_cast<size_t>(model.numLinks())),
      joint_axis(static_cast<size_t>(model.numJoints()), Eigen::Vector3d::Zero()),
      joint_position(static_cast<size_t>(model.numJoints()), Eigen::Vector3d::Zero()),
      link_jacobian(static_cast<size_t>(model.numLinks()), Matrix6Xd::Zero(6, model.nq())) {}

}  // namespace teleomap::kinematics

#include "support/urdf_kdl.hpp"

#include <stdexcept>
#include <urdf_parser/urdf_parser.h>

namespace teleomap::test {

namespace {

KDL::Vector toKdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame toKdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z,
                                              p.rotation.w),
                    toKdl(p.position));
}

// As kdl_parser: revolute and continuous joints rotate, prismatic ones translate, both about the
// axis expressed in the parent link's frame; every other type (fixed, floating, planar) is rigid.
KDL::Joint toKdl(const urdf::Joint& j) {
  const KDL::Frame origin = toKdl(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(j.name, origin.p, origin.M * toKdl(j.axis), KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(j.name, origin.p, origin.M * toKdl(j.axis), KDL::Joint::TransAxis);
    default:
      return KDL::Joint(j.name, KDL::Joint::None);
  }
}

void addChildren(const urdf::Link& link, KDL::Tree& tree) {
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    const urdf::Joint& j = *child->parent_joint;
    // Inertia is left out: the oracle checks kinematics only.
    const KDL::Segment segment(child->name, toKdl(j), toKdl(j.parent_to_joint_origin_transform));
    if (!tree.addSegment(segment, link.name)) {
      throw std::runtime_error("KDL refused segment " + child->name);
    }
    addChildren(*child, tree);
  }
}

}  // namespace

KDL::Tree kdlTreeFromUrdf(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model || !model->getRoot()) throw std::runtime_error("urdfdom could not parse the URDF");
  KDL::Tree tree(model->getRoot()->name);
  addChildren(*model->getRoot(), tree);
  return tree;
}

KDL::Chain kdlChainFromUrdf(const std::string& urdf_xml, const std::string& base,
                            const std::string& tip) {
  const KDL::Tree tree = kdlTreeFromUrdf(urdf_xml);
  KDL::Chain chain;
  if (!tree.getChain(base, tip, chain)) {
    throw std::runtime_error("KDL getChain failed from " + base + " to " + tip);
  }
  return chain;
}

}  // namespace teleomap::test
